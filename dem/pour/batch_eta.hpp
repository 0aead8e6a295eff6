#pragma once
// How long the rest of a pour will take, from the wall time of the batches this process poured.
// A batch costs more the larger the pile, so a constant rate per grain - right for a free run -
// said "1 minute" with six hours to go. Here a batch ending with N grains costs c N^a: the level
// c is the geometric mean over the last batches seen, the exponent is fixed (fitted to a dozen
// noisy batch times it swung the estimate by 3x; see kExponent).
#include <cstddef>
#include <vector>

namespace hscell::dem {

class BatchEta {
 public:
  // A batch's steps grow like the slope it flows down, sqrt(N), and each step like N. Measured
  // in the base pour (results/study_w6_*): 1.3-1.5 up to 10 000 grains with and without sleeping
  // grains, 1.4 with sleeping to 28 000, 2.1 without from 7 000 to 16 000 (out of the caches).
  static constexpr double kExponent = 1.5;
  // Only the recent batches: early ones are set by the minimum settling time, not the pile.
  static constexpr std::size_t kWindow = 12;
  // remaining() sums this many batches one by one, more in closed form.
  static constexpr std::size_t kExactBatches = 10000;

  explicit BatchEta(double exponent = kExponent) : exponent_(exponent) {}
  // A batch that ended with N grains in the cell and took `seconds` of wall time.
  void add(double N, double seconds);
  bool empty() const { return log_level_.empty(); }
  // Expected wall time of a batch that ends with N grains; negative with no batch seen.
  double cost(double N) const;
  // Expected wall time of the batches still to pour after N_now, `batch` grains each, up to
  // N_total (the last one may be smaller); negative with no batch seen.
  double remaining(double N_now, double batch, double N_total) const;

 private:
  double exponent_;
  std::vector<double> log_level_;  // log(seconds / N^a) of the recent batches
  double mean_log_level_ = 0;      // their mean, kept by add(): cost() runs at every look at the pile
};

}  // namespace hscell::dem
