#include "common/csv_table.hpp"

#include <charconv>
#include <fstream>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/did_you_mean.hpp"
#include "common/input_error.hpp"
#include "common/input_file.hpp"

namespace hscell {
namespace {

std::string trim(const std::string& s) {
  std::size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  std::size_t b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(trim(cur));
  return out;
}

// Column names end up as JSON keys and in messages: they must be valid UTF-8, in the strict
// sense JSON writers check (Unicode's table of well-formed sequences: no overlong forms, no
// surrogates, nothing above U+10FFFF), or writing a report of that table would throw.
bool valid_utf8(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t n = 0;
    unsigned char lo = 0x80, hi = 0xbf;  // range of the second byte
    if (c >= 0xc2 && c <= 0xdf) n = 2;
    else if (c == 0xe0) n = 3, lo = 0xa0;
    else if (c == 0xed) n = 3, hi = 0x9f;
    else if (c >= 0xe1 && c <= 0xef) n = 3;
    else if (c == 0xf0) n = 4, lo = 0x90;
    else if (c == 0xf4) n = 4, hi = 0x8f;
    else if (c >= 0xf1 && c <= 0xf3) n = 4;
    if (n == 0 || i + n > s.size()) return false;
    const auto second = static_cast<unsigned char>(s[i + 1]);
    if (second < lo || second > hi) return false;
    for (std::size_t k = 2; k < n; ++k)
      if ((static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) return false;
    i += n;
  }
  return true;
}

bool parse_double(const std::string& s, double& v) {
  if (s.empty()) return false;
  const char* b = s.data();
  const char* e = b + s.size();
  if (*b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec == std::errc::result_out_of_range) return false;
  return ec == std::errc() && p == e;
}

}  // namespace

std::string format_double(double v) {
  char buf[64];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, p);
}

CsvTable::CsvTable(std::vector<std::string> columns) : columns_(std::move(columns)) {}

bool CsvTable::has_column(const std::string& name) const {
  for (const auto& c : columns_)
    if (c == name) return true;
  return false;
}

std::size_t CsvTable::column_index(const std::string& name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i] == name) return i;
  std::string list;
  for (const auto& c : columns_) {
    if (!list.empty()) list += ", ";
    list += c;
  }
  throw InputError("no column '" + name + "'" + did_you_mean(name, columns_) + "; columns are: " + list);
}

std::vector<double> CsvTable::column(const std::string& name) const {
  std::size_t j = column_index(name);
  std::vector<double> out(rows());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = at(i, j);
  return out;
}

void CsvTable::add_row(const std::vector<double>& values) {
  if (values.size() != columns_.size())
    throw std::logic_error("CsvTable::add_row: " + std::to_string(values.size()) + " values for " +
                           std::to_string(columns_.size()) + " columns");
  data_.insert(data_.end(), values.begin(), values.end());
}

std::string CsvTable::header_line(const std::vector<std::string>& columns) {
  std::string s;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i) s += ',';
    s += columns[i];
  }
  return s + "\n";
}

std::string CsvTable::row_line(const std::vector<double>& values) {
  std::string s;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) s += ',';
    s += format_double(values[i]);
  }
  return s + "\n";
}

std::string CsvTable::to_string() const {
  std::string s = header_line(columns_);
  std::vector<double> row(columns_.size());
  for (std::size_t i = 0; i < rows(); ++i) {
    for (std::size_t j = 0; j < columns_.size(); ++j) row[j] = at(i, j);
    s += row_line(row);
  }
  return s;
}

CsvTable CsvTable::parse(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  std::size_t lineno = 0;
  CsvTable t;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++lineno;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    auto fields = split_fields(line);
    std::string where = source + ":" + std::to_string(lineno);
    if (!have_header) {
      for (std::size_t k = 0; k < fields.size(); ++k) {
        if (fields[k].empty()) throw_input_error(where, "empty column name in header");
        if (!valid_utf8(fields[k])) throw_input_error(where, "column " + std::to_string(k + 1) + ": name is not valid UTF-8");
      }
      t.columns_ = fields;
      have_header = true;
      continue;
    }
    if (fields.size() != t.columns_.size())
      throw_input_error(where, std::to_string(fields.size()) + " fields, header has " +
                                   std::to_string(t.columns_.size()));
    for (std::size_t j = 0; j < fields.size(); ++j) {
      double v;
      if (!parse_double(fields[j], v))
        throw_input_error(where, "column '" + t.columns_[j] + "': '" + fields[j] + "' is not a number");
      t.data_.push_back(v);
    }
  }
  if (!have_header) throw_input_error(source, "empty CSV file (no header)");
  return t;
}

CsvTable CsvTable::read(const std::filesystem::path& path) {
  return parse(read_input_file(path, "file"), path.string());
}

void CsvTable::write_atomic(const std::filesystem::path& path) const { write_file_atomic(path, to_string()); }

}  // namespace hscell
