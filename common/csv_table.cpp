#include "common/csv_table.hpp"

#include <csv.h>

#include <charconv>
#include <new>
#include <string_view>
#include <fstream>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/did_you_mean.hpp"
#include "common/input_error.hpp"
#include "common/input_file.hpp"

namespace hscell {
namespace {

// RFC 4180 records from text, by libcsv (Debian's libcsv-dev): quoted fields, doubled quotes and
// quoted commas or line breaks are its job, not a split on commas. hscell adds two things a CSV
// file may carry: a UTF-8 byte-order mark at the start, and comment lines starting with '#'
// (gnuplot's convention, used for provenance lines) where a record would begin.
struct Record {
  std::vector<std::string> fields;
  std::size_t line = 0;  // where the record ends
};

struct RecordSink {
  std::vector<Record> records;
  Record current;
  std::size_t line = 0;
};

extern "C" void on_csv_field(void* text, std::size_t len, void* data) {
  auto* sink = static_cast<RecordSink*>(data);
  sink->current.fields.emplace_back(text ? static_cast<const char*>(text) : "", text ? len : 0);
}

extern "C" void on_csv_record(int, void* data) {
  auto* sink = static_cast<RecordSink*>(data);
  sink->current.line = sink->line;
  sink->records.push_back(std::move(sink->current));
  sink->current = {};
}

class CsvRecords {
 public:
  CsvRecords() {
    if (csv_init(&parser_, CSV_STRICT | CSV_STRICT_FINI) != 0) throw std::bad_alloc();
  }
  ~CsvRecords() { csv_free(&parser_); }
  CsvRecords(const CsvRecords&) = delete;
  CsvRecords& operator=(const CsvRecords&) = delete;

  std::vector<Record> parse(std::string_view text, const std::string& source) {
    constexpr std::string_view bom = "\xEF\xBB\xBF";
    if (text.substr(0, bom.size()) == bom) text.remove_prefix(bom.size());
    std::size_t pos = 0;
    while (pos < text.size()) {
      std::size_t end = text.find('\n', pos);
      end = end == std::string_view::npos ? text.size() : end + 1;
      std::string_view line = text.substr(pos, end - pos);
      pos = end;
      ++sink_.line;
      // libcsv's state 0 is "no record begun": only there is a '#' line a comment, not data
      // inside a quoted field that spans lines.
      if (parser_.pstate == 0 && sink_.current.fields.empty() && is_comment(line)) continue;
      if (csv_parse(&parser_, line.data(), line.size(), on_csv_field, on_csv_record, &sink_) != line.size())
        fail(source);
    }
    if (csv_fini(&parser_, on_csv_field, on_csv_record, &sink_) != 0) fail(source);
    return std::move(sink_.records);
  }

 private:
  static bool is_comment(std::string_view line) {
    const std::size_t a = line.find_first_not_of(" \t");
    return a != std::string_view::npos && line[a] == '#';
  }
  [[noreturn]] void fail(const std::string& source) {
    throw_input_error(source + ":" + std::to_string(sink_.line),
                      std::string("not valid CSV (RFC 4180): ") + csv_strerror(csv_error(&parser_)) +
                          " (a quote inside an unquoted field, text after a closing quote, or a quote left open)");
  }
  csv_parser parser_{};
  RecordSink sink_;
};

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

namespace {

// A name as an RFC 4180 field that the reader gives back unchanged: quoted (quotes doubled) where
// it holds a separator, a quote or a line break, where the reader would trim it (spaces or tabs
// at either end), or where it would be taken for a comment or a byte-order mark.
std::string csv_field(const std::string& name) {
  const bool plain = !name.empty() && name.find_first_of(",\"\r\n") == std::string::npos && name.front() != '#' &&
                     name.front() != ' ' && name.front() != '\t' && name.back() != ' ' && name.back() != '\t' &&
                     name.rfind("\xEF\xBB\xBF", 0) != 0;
  if (plain) return name;
  std::string q = "\"";
  for (char c : name) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

std::string CsvTable::header_line(const std::vector<std::string>& columns) {
  std::string s;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i) s += ',';
    s += csv_field(columns[i]);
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
  CsvTable t;
  bool have_header = false;
  for (const Record& r : CsvRecords().parse(text, source)) {
    const std::vector<std::string>& fields = r.fields;
    std::string where = source + ":" + std::to_string(r.line);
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
