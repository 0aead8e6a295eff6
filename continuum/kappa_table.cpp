#include "continuum/kappa_table.hpp"

#include <algorithm>

#include "common/csv_table.hpp"
#include "common/input_error.hpp"

namespace hscell::continuum {

KappaTable::KappaTable(KappaArgument argument, std::vector<double> x, std::vector<double> kappa)
    : argument_(argument), x_(std::move(x)), kappa_(std::move(kappa)) {
  if (x_.empty() || x_.size() != kappa_.size())
    throw_input_error("kappa table", "needs one kappa per point and at least one point");
  for (std::size_t i = 0; i < x_.size(); ++i) {
    if (i > 0 && !(x_[i] > x_[i - 1]))
      throw_input_error("kappa table", "the first column must increase strictly (row " +
                                           std::to_string(i + 1) + ")");
    if (!(kappa_[i] >= 0.0))
      throw_input_error("kappa table", "kappa must be >= 0 (row " + std::to_string(i + 1) + ")");
  }
}

KappaTable KappaTable::read_csv(const std::filesystem::path& path) {
  CsvTable t = CsvTable::read(path);
  const std::string src = path.string();
  if (!t.has_column("kappa")) throw_input_error(src, "a kappa table needs a column 'kappa'");
  if (t.has_column("z")) return KappaTable(KappaArgument::depth, t.column("z"), t.column("kappa"));
  if (t.has_column("sigma_zz"))
    return KappaTable(KappaArgument::stress, t.column("sigma_zz"), t.column("kappa"));
  throw_input_error(src, "a kappa table needs a column 'z' (kappa of depth) or 'sigma_zz' (kappa of stress)");
}

double KappaTable::operator()(double z, double sigma_zz) const {
  const double x = argument_ == KappaArgument::depth ? z : sigma_zz;
  if (x <= x_.front()) return kappa_.front();
  if (x >= x_.back()) return kappa_.back();
  const auto hi = static_cast<std::size_t>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin());
  const std::size_t lo = hi - 1;
  const double f = (x - x_[lo]) / (x_[hi] - x_[lo]);
  return kappa_[lo] + f * (kappa_[hi] - kappa_[lo]);
}

}  // namespace hscell::continuum
