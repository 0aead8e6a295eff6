#include "dem/pour/batch_eta.hpp"

#include <algorithm>
#include <cmath>

namespace hscell::dem {

void BatchEta::add(double N, double seconds) {
  if (!(N > 0) || !(seconds > 0)) return;  // a batch too quick for the clock says nothing
  log_level_.push_back(std::log(seconds) - exponent_ * std::log(N));
  if (log_level_.size() > kWindow) log_level_.erase(log_level_.begin());
  mean_log_level_ = 0;
  for (double l : log_level_) mean_log_level_ += l;
  mean_log_level_ /= static_cast<double>(log_level_.size());
}

double BatchEta::cost(double N) const {
  if (log_level_.empty()) return -1.0;
  return std::exp(mean_log_level_ + exponent_ * std::log(N));
}

double BatchEta::remaining(double N_now, double batch, double N_total) const {
  if (log_level_.empty()) return -1.0;
  // Called at every look at the pile: summed batch by batch, 10^12 grains in batches of 200 hung
  // the run here (deaf to Ctrl-C). Past kExactBatches the sum is its integral (midpoint rule,
  // relative error ~ a(a+1)/(24 n^2)), plus the last, smaller batch.
  const double full = batch > 0 ? std::floor((N_total - N_now) / batch) : 0.0;
  if (full > static_cast<double>(kExactBatches)) {
    const double a1 = exponent_ + 1.0, lo = N_now + 0.5 * batch, hi = N_now + (full + 0.5) * batch;
    const double sum = std::exp(mean_log_level_) * (std::pow(hi, a1) - std::pow(lo, a1)) / (a1 * batch);
    return N_now + full * batch < N_total ? sum + cost(N_total) : sum;
  }
  double sum = 0;
  for (double N = N_now; N < N_total && batch > 0;) {
    N = std::min(N + batch, N_total);
    sum += cost(N);
  }
  return sum;
}

}  // namespace hscell::dem
