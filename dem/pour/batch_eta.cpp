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
  double sum = 0;
  for (double N = N_now; N < N_total && batch > 0;) {
    N = std::min(N + batch, N_total);
    sum += cost(N);
  }
  return sum;
}

}  // namespace hscell::dem
