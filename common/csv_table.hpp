#pragma once
// A numeric table with named columns: what run, campaign, fit and model exchange.
#include <filesystem>
#include <string>
#include <vector>

namespace hscell {

class CsvTable {
 public:
  CsvTable() = default;
  explicit CsvTable(std::vector<std::string> columns);

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return columns_.empty() ? 0 : data_.size() / columns_.size(); }
  bool has_column(const std::string& name) const;
  // Throws InputError naming the column (with "did you mean") when it does not exist.
  std::size_t column_index(const std::string& name) const;
  std::vector<double> column(const std::string& name) const;
  double at(std::size_t row, std::size_t col) const { return data_[row * columns_.size() + col]; }

  void add_row(const std::vector<double>& values);

  // Header line and rows, full precision (round-trips doubles).
  std::string to_string() const;
  static std::string header_line(const std::vector<std::string>& columns);
  static std::string row_line(const std::vector<double>& values);

  // Parses CSV text; `source` names it in error messages (file:line, column).
  static CsvTable parse(const std::string& text, const std::string& source);
  static CsvTable read(const std::filesystem::path& path);
  void write_atomic(const std::filesystem::path& path) const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> data_;
};

// Shortest text that reads back as the same double.
std::string format_double(double v);

}  // namespace hscell
