#pragma once
// A digest of the first rows of batches.csv, kept in a pour's checkpoint: a row edited by hand
// (same row count) was once carried on by a resumed run as if measured.
#include <cstddef>
#include <cstdint>

#include "common/csv_table.hpp"

namespace hscell::dem {

// Over the columns' names and the first `rows` rows as batches.csv writes them (shortest
// round-trip text, so a table read back has the digest of the table written).
std::uint64_t batch_rows_digest(const CsvTable& table, std::size_t rows);

}  // namespace hscell::dem
