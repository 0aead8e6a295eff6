#include "dem/io/batch_digest.hpp"

#include <string>

#include "common/binary_io.hpp"

namespace hscell::dem {

std::uint64_t batch_rows_digest(const CsvTable& table, std::size_t rows) {
  std::string text;
  for (const std::string& c : table.columns()) text += c + ",";
  text += "\n";
  for (std::size_t i = 0; i < rows && i < table.rows(); ++i) {
    for (std::size_t j = 0; j < table.columns().size(); ++j) text += format_double(table.at(i, j)) + ",";
    text += "\n";
  }
  return fnv1a64(text.data(), text.size());
}

}  // namespace hscell::dem
