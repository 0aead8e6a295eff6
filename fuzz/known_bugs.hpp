#pragma once
// Inputs that reach bugs already found and reported (fuzz/README.md, "What was found"), skipped
// so that the bounded CI run reports new problems only. Each guard names its bug; delete the
// guard when the bug is fixed (the reproduction under fuzz/repro/ then loads or is refused).
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "dem/scene.hpp"

namespace hscell::fuzz {

// HSCELL_FUZZ_NO_GUARDS=1 turns every guard off: to see a bug with its reproduction
// (HSCELL_FUZZ_NO_GUARDS=1 scripts/fuzz --repro fuzz/repro/FILE TARGET), or to check a fix.
inline bool guards_on() {
  static const bool on = [] {
    const char* e = std::getenv("HSCELL_FUZZ_NO_GUARDS");
    return !(e && *e && std::string(e) != "0");
  }();
  return on;
}

// Bug 1 (dem/cell_grid.cpp, CellGrid::fill; dem/scene_check.cpp, validate_particles):
// explicit particles with a non-finite position, or so far apart for their size that the cell
// count along an axis exceeds INT_MAX, make `static_cast<int>(std::floor(ext / size))` undefined
// behaviour (UBSan: "nan/inf/1e+300 is outside the range of representable values of type int").
inline bool hits_cell_grid_overflow(const dem::Scene& s) {
  if (!guards_on()) return false;
  if (s.particles.size() < 2) return false;
  for (const dem::ParticleSpec& p : s.particles)
    if (!(p.diameter > 0.0 && std::isfinite(p.diameter))) return false;  // refused before the grid
  double rmax = 0.0;
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (const dem::ParticleSpec& p : s.particles) {
    rmax = std::max(rmax, 0.5 * p.diameter);
    const double c[3] = {p.x.x, p.x.y, p.x.z};
    for (int d = 0; d < 3; ++d) {
      if (!std::isfinite(c[d])) return true;
      lo[d] = std::min(lo[d], c[d]);
      hi[d] = std::max(hi[d], c[d]);
    }
  }
  // NeighborList(0.0) in validate_particles: the cell size is 2 rmax.
  const double size = 2.0 * rmax;
  for (int d = 0; d < 3; ++d)
    if (!((hi[d] - lo[d]) / size < 2.0e9)) return true;
  return false;
}

// Bug 3 (dem/io/scene_toml.cpp, quoted()): scene_to_toml escapes only '"' and '\\' in strings,
// so a text value holding a control character (TOML "\u0000", "\n", ... in a plane name or
// particles.from) is written raw and the resolved scene.toml no longer loads ("unescaped control
// characters ... are explicitly prohibited").
inline bool hits_unescaped_control(const dem::Scene& s) {
  if (!guards_on()) return false;
  auto bad = [](const std::string& t) {
    for (unsigned char c : t)
      if ((c < 0x20 && c != '\t') || c == 0x7f) return true;
    return false;
  };
  if (bad(s.protocol) || bad(s.contact.model) || bad(s.wall.model) || bad(s.run.integrator) || bad(s.pour.release) ||
      bad(s.particles_from))
    return true;
  for (const dem::PlaneSpec& p : s.planes)
    if (bad(p.name)) return true;
  return false;
}

// Bug 4 (common/csv_table.cpp, CsvTable::parse; cli/cmd_fit.cpp:58): column names are taken as
// bytes, but `hscell fit --out` writes them into JSON, and nlohmann::json::dump() throws
// type_error 316 ("invalid UTF-8 byte") for a name that is not UTF-8 (a Latin-1 header):
// exit code 1 and no JSON instead of exit code 2 naming the column.
inline bool hits_non_utf8_name(const std::string& name) {
  if (!guards_on()) return false;
  try {
    (void)nlohmann::json(name).dump();
    return false;
  } catch (const nlohmann::json::type_error&) {
    return true;
  }
}

// Bug 5 (fitting/models_theta.cpp:82, courrech's initial guess): log_grid(1e-2 * wmin, ...) with
// a w so small that 1e-2 w underflows to 0 (w = 1e-322) throws std::invalid_argument: `hscell
// fit courrech` says "failed: log_grid: need 0 < lo < hi" with exit code 1, not 2.
inline bool hits_courrech_grid(const std::string& model, const std::vector<double>& x) {
  if (!guards_on()) return false;
  if (model != "courrech" || x.empty()) return false;
  const double lo = 1e-2 * *std::min_element(x.begin(), x.end());
  const double hi = 1e3 * *std::max_element(x.begin(), x.end());
  return !(lo > 0.0) || !(hi > lo);
}

// Bug 2 (campaign/campaign.cpp, range_values and expand): a sweep range with a non-finite
// bound or step casts NaN to int (UBSan), and nothing caps the number of cases: a few ranges
// of `count = 10000` (or seeds = 1000 with a long sweep) expand to 1e8 cases or more and
// exhaust memory (the product of group sizes can also overflow size_t).
// Estimates the case count from the TOML without the campaign loader.
inline bool hits_campaign_size_bug(const std::string& text) {
  if (!guards_on()) return false;
  toml::table root;
  try {
    root = toml::parse(text);
  } catch (const toml::parse_error&) {
    return false;
  }
  bool nonfinite = false;
  auto axis_size = [&](const toml::node& n) -> double {
    if (const toml::array* a = n.as_array()) return static_cast<double>(a->size());
    const toml::table* r = n.as_table();
    if (!r) return 1.0;
    auto num = [&](const char* f) -> double {
      const toml::node* v = r->get(f);
      if (!v) return NAN;
      if (auto d = v->value<double>()) return *d;
      return NAN;
    };
    const double from = num("from"), to = num("to"), step = num("step"), count = num("count");
    if (r->get("from") && r->get("to") && r->get("step")) {
      if (!std::isfinite(from) || !std::isfinite(to) || !std::isfinite(step) || !std::isfinite((to - from) / step)) nonfinite = true;
      return std::isfinite((to - from) / step) ? std::fabs((to - from) / step) + 1.0 : 1.0;
    }
    if (r->get("count") && std::isfinite(count)) return std::max(1.0, std::fabs(count));
    // A nested table of axes ("wall" = {mu = [...]}): the largest of its own.
    double m = 1.0;
    for (const auto& [k, v] : *r)
      if (const toml::array* a = v.as_array()) m = std::max(m, static_cast<double>(a->size()));
      else if (const toml::table* t = v.as_table()) {
        if (t->get("count")) m = std::max(m, std::fabs(t->get("count")->value<double>().value_or(1.0)));
        if (t->get("step")) nonfinite = true;  // nested range: be conservative
      }
    return m;
  };
  auto sweep_cases = [&](const toml::node* sweep) -> double {
    double cases = 1.0;
    if (!sweep || !sweep->as_array()) return cases;
    for (const toml::node& g : *sweep->as_array()) {
      const toml::table* t = g.as_table();
      if (!t) continue;
      double m = 1.0;
      for (const auto& [k, v] : *t) m = std::max(m, axis_size(v));
      cases *= m;
    }
    return cases;
  };
  auto seeds = [](const toml::node* n) -> double {
    if (!n) return 1.0;
    if (auto i = n->value<double>()) return std::fabs(*i);
    if (const toml::array* a = n->as_array()) return static_cast<double>(a->size());
    return 1.0;
  };
  double worst = sweep_cases(root.get("sweep")) * seeds(root.get("seeds"));
  if (const toml::table* scales = root["scale"].as_table())
    for (const auto& [k, v] : *scales)
      if (const toml::table* sc = v.as_table()) {
        const toml::node* sw = sc->get("sweep") ? sc->get("sweep") : root.get("sweep");
        const toml::node* se = sc->get("seeds") ? sc->get("seeds") : root.get("seeds");
        worst = std::max(worst, sweep_cases(sw) * seeds(se));
      }
  return nonfinite || !(worst <= 2000.0);
}

}  // namespace hscell::fuzz
