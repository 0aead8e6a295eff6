#pragma once
// The campaign's tables, the interface between campaign and plot:
//   results.csv: one row per sweep point: `point`, the swept keys, a few descriptive scene keys,
//                `seeds` (complete seeds averaged), then for every summary quantity Q its mean
//                over seeds as Q and its standard error as Q_err (sample standard deviation /
//                sqrt(n); 0 when there is one seed, i.e. no estimate).
//   curves.csv:  one row per sweep point and batch: `point`, the same keys, `seeds`, then every
//                batches.csv column as mean Q and standard error Q_err over the seeds that
//                reached that batch.
//   profiles.csv: the same for each case's profile.csv (sigma_zz against depth), row by row
//                from the free surface down.
#include <string>
#include <vector>

#include "campaign/runner.hpp"
#include "common/csv_table.hpp"

namespace hscell::campaign {

// Mean and standard error of the mean (0 for one value).
struct MeanErr {
  double mean = 0.0, err = 0.0;
};
MeanErr mean_err(const std::vector<double>& v);

// Summary quantities gathered into results.csv, in this order (those a summary lacks are NaN).
const std::vector<std::string>& result_quantities();

struct Tables {
  CsvTable results, curves, profiles;
  std::vector<std::size_t> points_without_data;  // sweep points none of whose seeds completed
};

// Reads the complete cases' summary.json and batches.csv.
Tables gather_tables(const CampaignSpec& spec, const std::vector<CaseJob>& cases);

}  // namespace hscell::campaign
