#include "campaign/results.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include <toml++/toml.h>
#include <nlohmann/json.hpp>

#include "dem/io/pour_outputs.hpp"

namespace hscell::campaign {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Scene keys every row carries (when not swept), so a table says what it was made of.
const std::vector<std::string>& descriptive_keys() {
  static const std::vector<std::string> k = {"cell.w", "cell.length", "cell.height", "contact.mu",
                                             "wall.mu", "pour.grains", "pour.batch", "pour.box_length"};
  return k;
}

// A number from the resolved scene text of a case (NaN when not a number).
double scene_number(const std::string& scene_text, const std::string& key) {
  toml::table t = toml::parse(scene_text);
  auto n = t.at_path(key);
  if (auto d = n.value<double>()) return *d;
  return kNaN;
}

// A swept value as a number: numbers as themselves, true/false as 1/0, anything else as its
// position along the axis.
double param_number(const CampaignSpec& spec, const Assignment& a) {
  try {
    toml::table t = toml::parse("v = " + a.value);
    if (auto d = t["v"].value<double>()) return *d;
    if (auto b = t["v"].value<bool>()) return *b ? 1.0 : 0.0;
  } catch (const toml::parse_error&) {
  }
  for (const auto& g : spec.sweep)
    for (std::size_t k = 0; k < g.keys.size(); ++k)
      if (g.keys[k] == a.key)
        for (std::size_t i = 0; i < g.values[k].size(); ++i)
          if (g.values[k][i] == a.value) return static_cast<double>(i);
  return kNaN;
}

double json_number(const nlohmann::json& j, const std::string& key) {
  auto it = j.find(key);
  if (it == j.end()) return kNaN;
  if (it->is_number()) return it->get<double>();
  if (it->is_boolean()) return it->get<bool>() ? 1.0 : 0.0;
  return kNaN;
}

}  // namespace

MeanErr mean_err(const std::vector<double>& v) {
  MeanErr r;
  if (v.empty()) return {kNaN, kNaN};
  double s = 0.0;
  for (double x : v) s += x;
  r.mean = s / static_cast<double>(v.size());
  if (v.size() < 2) return r;
  double ss = 0.0;
  for (double x : v) ss += (x - r.mean) * (x - r.mean);
  const double n = static_cast<double>(v.size());
  r.err = std::sqrt(ss / (n - 1.0)) / std::sqrt(n);
  return r;
}

const std::vector<std::string>& result_quantities() {
  // The pour's batch columns (its summary.json holds the last batch under the same names), then
  // what the engine adds to the summary.
  static const std::vector<std::string> q = [] {
    const auto& cols = dem::batch_columns();
    std::vector<std::string> out(cols.begin() + 1, cols.end());
    for (const char* k : {"batch", "steps", "wall_time_s", "ns_per_particle_step"}) out.emplace_back(k);
    return out;
  }();
  return q;
}

namespace {

// A per-case file (batches.csv, profile.csv) of every complete case, by sweep point; the
// columns are those of the first one found. Unreadable files are skipped.
struct PerCaseFiles {
  std::vector<std::string> columns;
  std::map<std::size_t, std::vector<CsvTable>> of_point;
};

PerCaseFiles read_per_case(const std::map<std::size_t, std::vector<const CaseJob*>>& by_point, const char* file) {
  PerCaseFiles out;
  for (const auto& [p, list] : by_point)
    for (const CaseJob* c : list) {
      try {
        CsvTable t = CsvTable::read(c->dir / file);
        if (out.columns.empty()) out.columns = t.columns();
        out.of_point[p].push_back(std::move(t));
      } catch (const std::exception&) {
      }
    }
  return out;
}

std::vector<std::string> row_columns(const std::vector<std::string>& head, const std::vector<std::string>& cols) {
  std::vector<std::string> out = head;
  for (const auto& q : cols) out.push_back(q), out.push_back(q + "_err");
  return out;
}

// Row r of every seed that has it, by row index: mean and standard error of each column; the
// `seeds` column (last of `where`) says how many seeds reached that row.
void add_rows_by_index(CsvTable& table, const std::vector<double>& where, const PerCaseFiles& files, std::size_t point) {
  auto bt = files.of_point.find(point);
  if (bt == files.of_point.end()) return;
  std::size_t rows = 0;
  for (const auto& t : bt->second) rows = std::max(rows, t.rows());
  for (std::size_t r = 0; r < rows; ++r) {
    std::vector<double> row = where;
    std::size_t n = 0;
    std::vector<double> stats;
    for (const auto& col : files.columns) {
      std::vector<double> v;
      for (const auto& t : bt->second)
        if (r < t.rows() && t.has_column(col)) {
          double x = t.at(r, t.column_index(col));
          if (std::isfinite(x)) v.push_back(x);
        }
      n = std::max(n, v.size());
      MeanErr m = mean_err(v);
      stats.push_back(m.mean);
      stats.push_back(m.err);
    }
    row.back() = static_cast<double>(n);
    row.insert(row.end(), stats.begin(), stats.end());
    table.add_row(row);
  }
}

}  // namespace

Tables gather_tables(const CampaignSpec& spec, const std::vector<CaseJob>& cases) {
  // Columns that say where a row is: point, swept keys, descriptive keys not swept.
  std::vector<std::string> keys;
  for (const auto& g : spec.sweep)
    for (const auto& k : g.keys) keys.push_back(k);
  std::vector<std::string> desc;
  for (const auto& k : descriptive_keys())
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) desc.push_back(k);

  std::map<std::size_t, std::vector<const CaseJob*>> by_point;
  std::map<std::size_t, const CaseJob*> first_of_point;
  for (const CaseJob& c : cases) {
    first_of_point.emplace(c.spec.point, &c);
    if (case_state(c.dir, c.scene_text) == CaseState::done) by_point[c.spec.point].push_back(&c);
  }

  std::vector<std::string> head = {"point"};
  head.insert(head.end(), keys.begin(), keys.end());
  head.insert(head.end(), desc.begin(), desc.end());
  head.push_back("seeds");

  std::vector<std::string> rcols = head;
  for (const auto& q : result_quantities()) rcols.push_back(q), rcols.push_back(q + "_err");

  Tables out;
  out.results = CsvTable(rcols);
  PerCaseFiles batches = read_per_case(by_point, "batches.csv");
  PerCaseFiles profiles = read_per_case(by_point, "profile.csv");
  out.curves = CsvTable(row_columns(head, batches.columns));
  out.profiles = CsvTable(row_columns(head, profiles.columns));

  for (const auto& [p, first] : first_of_point) {
    auto it = by_point.find(p);
    if (it == by_point.end()) {
      out.points_without_data.push_back(p);
      continue;
    }
    const auto& list = it->second;
    std::vector<double> where = {static_cast<double>(p)};
    for (const Assignment& a : first->spec.params) where.push_back(param_number(spec, a));
    for (const auto& k : desc) where.push_back(scene_number(first->scene_text, k));
    where.push_back(static_cast<double>(list.size()));

    std::vector<nlohmann::json> summaries;
    for (const CaseJob* c : list) {
      std::ifstream in(c->dir / "summary.json");
      summaries.push_back(nlohmann::json::parse(in, nullptr, false));
    }
    std::vector<double> row = where;
    for (const auto& q : result_quantities()) {
      std::vector<double> v;
      for (const auto& s : summaries) {
        double x = json_number(s, q);
        if (std::isfinite(x)) v.push_back(x);
      }
      MeanErr m = mean_err(v);
      row.push_back(m.mean);
      row.push_back(m.err);
    }
    out.results.add_row(row);

    add_rows_by_index(out.curves, where, batches, p);
    add_rows_by_index(out.profiles, where, profiles, p);
  }
  return out;
}

}  // namespace hscell::campaign
