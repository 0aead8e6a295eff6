#pragma once
// What a pour writes: batches.csv (one row per measured state) and summary.json (the last
// state), both rewritten atomically after every batch so an interrupted run leaves valid files.
#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "common/csv_table.hpp"
#include "dem/protocol/pour_protocol.hpp"

namespace hscell::dem {

// The contract's columns first (docs/outputs.md), then extras.
const std::vector<std::string>& batch_columns();
std::vector<double> batch_row(const BatchRecord& r);
nlohmann::json batch_json(const BatchRecord& r);

class PourOutputs {
 public:
  explicit PourOutputs(std::filesystem::path dir) : dir_(std::move(dir)), table_(batch_columns()) {}
  // Continues a run folder: the first `rows` rows of its batches.csv (a later row was written
  // after the checkpoint and will be measured again), and the last of them.
  void resume(std::size_t rows, const std::optional<BatchRecord>& last);
  std::size_t rows() const { return table_.rows(); }
  const std::optional<BatchRecord>& last_record() const { return last_; }
  void add(const BatchRecord& r);
  // summary.json: the last batch, the engine's counters, completion.
  void write_summary(const nlohmann::json& engine, bool complete) const;
  bool empty() const { return !last_; }
  const BatchRecord& last() const { return *last_; }
  const CsvTable& table() const { return table_; }

 private:
  std::filesystem::path dir_;
  CsvTable table_;
  std::optional<BatchRecord> last_;
};

}  // namespace hscell::dem
