#include "campaign/campaign.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "common/csv_table.hpp"
#include "common/did_you_mean.hpp"
#include "common/input_error.hpp"
#include "common/input_file.hpp"
#include "common/toml_limits.hpp"
#include "dem/io/scene_keys.hpp"
#include "dem/io/scene_toml.hpp"
#include "dem/scene_check.hpp"

namespace hscell::campaign {
namespace {

std::string place(const std::string& source, const toml::node& n) {
  if (n.source().begin.line == 0) return source;
  return source + ":" + std::to_string(n.source().begin.line);
}

// Rounds away the last bits of from + i * step (0.30000000000000004 -> 0.3).
double tidy(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return std::stod(buf);
}

std::string real_text(double v) {
  std::string s = format_double(v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // stays a TOML float
  return s;
}

// A TOML value as the text `--set key=value` reads back to the same value.
std::string value_text(const toml::node& n) {
  if (auto d = n.value_exact<double>()) return real_text(*d);
  if (auto i = n.value_exact<std::int64_t>()) return std::to_string(*i);
  if (auto b = n.value_exact<bool>()) return *b ? "true" : "false";
  if (auto s = n.value_exact<std::string>()) {
    std::ostringstream o;
    o << toml::value<std::string>(*s);
    return o.str();
  }
  if (const toml::array* a = n.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < a->size(); ++i) out += (i ? ", " : "") + value_text((*a)[i]);
    return out + "]";
  }
  throw_input_error("", "values must be numbers, strings, true/false or arrays of them");
}

void check_scene_key(const std::string& key, const std::string& where) {
  if (key == "run.seed") throw_input_error(where, "'run.seed' is set by the campaign's 'seeds', not swept or set");
  if (!dem::find_scene_key(key))
    throw_input_error(where, "unknown scene key '" + key + "'" + did_you_mean(key, dem::scene_key_names()));
}

// [set] tables: leaves are values; nested tables ("wall.mu = 1" is wall = {mu = 1}) are paths.
void flatten_set(const toml::table& t, const std::string& prefix, const std::string& source,
                 std::vector<Assignment>& out) {
  for (const auto& [k, node] : t) {
    std::string key = prefix + std::string(k.str());
    if (const toml::table* sub = node.as_table()) {
      flatten_set(*sub, key + ".", source, out);
      continue;
    }
    check_scene_key(key, place(source, node));
    out.push_back({key, value_text(node)});
  }
}

std::vector<std::string> range_values(const toml::table& r, const std::string& key, const std::string& where) {
  for (const auto& [k, _] : r)
    if (k != "from" && k != "to" && k != "step" && k != "count")
      throw_input_error(where, "range of '" + key + "' has an unknown field '" + std::string(k.str()) +
                                   "' (fields: from, to, and step or count)");
  auto num = [&](const char* f) -> std::optional<double> {
    const toml::node* n = r.get(f);
    if (!n) return std::nullopt;
    if (auto d = n->value_exact<double>()) return *d;
    if (auto i = n->value_exact<std::int64_t>()) return static_cast<double>(*i);
    throw_input_error(where, "range of '" + key + "': '" + f + "' must be a number");
  };
  auto from = num("from"), to = num("to"), step = num("step"), count = num("count");
  if (!from || !to) throw_input_error(where, "range of '" + key + "' needs 'from' and 'to'");
  for (const auto& b : {from, to, step, count})
    if (b && !std::isfinite(*b)) throw_input_error(where, "range of '" + key + "': bounds must be finite numbers");
  if (step.has_value() == count.has_value())
    throw_input_error(where, "range of '" + key + "' needs exactly one of 'step' and 'count'");
  const bool integral = r.get("from")->is_integer() && r.get("to")->is_integer() &&
                        (step ? r.get("step")->is_integer() : false);
  std::vector<double> v;
  if (step) {
    if (*step == 0.0 || (*to - *from) / *step < 0)
      throw_input_error(where, "range of '" + key + "': step must be nonzero and go from 'from' towards 'to'");
    const double n = std::floor((*to - *from) / *step + 1e-9);
    if (!(n <= 10000)) throw_input_error(where, "range of '" + key + "' has more than 10000 values");
    for (int i = 0; i <= static_cast<int>(n); ++i) v.push_back(tidy(*from + i * *step));
  } else {
    if (*count < 1 || *count != std::floor(*count) || *count > 10000)
      throw_input_error(where, "range of '" + key + "': count must be an integer from 1 to 10000");
    const int n = static_cast<int>(*count);
    for (int i = 0; i < n; ++i) v.push_back(n == 1 ? *from : tidy(*from + (*to - *from) * i / (n - 1)));
  }
  std::vector<std::string> out;
  for (double x : v) out.push_back(integral ? std::to_string(static_cast<std::int64_t>(std::llround(x))) : real_text(x));
  return out;
}

void flatten_sweep(const toml::table& t, const std::string& prefix, const std::string& source, SweepGroup& g) {
  for (const auto& [k, node] : t) {
    std::string key = prefix + std::string(k.str());
    const std::string where = place(source, node);
    std::vector<std::string> values;
    if (const toml::table* sub = node.as_table()) {
      if (!sub->contains("from") && !sub->contains("to")) {
        flatten_sweep(*sub, key + ".", source, g);
        continue;
      }
      check_scene_key(key, where);
      values = range_values(*sub, key, where);
    } else if (const toml::array* a = node.as_array()) {
      check_scene_key(key, where);
      for (const auto& e : *a) values.push_back(value_text(e));
    } else {
      throw_input_error(where, "sweep axis '" + key + "' must be a list of values or a range {from, to, step|count}");
    }
    if (values.empty()) throw_input_error(where, "sweep axis '" + key + "' has no values");
    if (!g.values.empty() && values.size() != g.size())
      throw_input_error(where, "sweep axis '" + key + "' has " + std::to_string(values.size()) +
                                   " values, but the axes it is zipped with (same [[sweep]] group) have " +
                                   std::to_string(g.size()));
    g.keys.push_back(key);
    g.values.push_back(std::move(values));
  }
}

std::vector<SweepGroup> read_sweep(const toml::node& n, const std::string& source) {
  const toml::array* a = n.as_array();
  if (!a) throw_input_error(place(source, n), "'sweep' must be an array of tables ([[sweep]])");
  std::vector<SweepGroup> out;
  for (const auto& e : *a) {
    const toml::table* t = e.as_table();
    if (!t) throw_input_error(place(source, e), "each [[sweep]] must be a table of axes");
    SweepGroup g;
    flatten_sweep(*t, "", source, g);
    if (g.keys.empty()) throw_input_error(place(source, e), "a [[sweep]] group has no axes");
    out.push_back(std::move(g));
  }
  return out;
}

std::vector<std::int64_t> read_seeds(const toml::node& n, const std::string& source) {
  const std::string where = place(source, n);
  std::vector<std::int64_t> out;
  if (auto i = n.value_exact<std::int64_t>()) {
    if (*i < 1 || *i > 1000) throw_input_error(where, "'seeds' must be from 1 to 1000 (or a list of seeds)");
    for (std::int64_t s = 1; s <= *i; ++s) out.push_back(s);
  } else if (const toml::array* a = n.as_array()) {
    std::set<std::int64_t> seen;
    for (const auto& e : *a) {
      auto s = e.value_exact<std::int64_t>();
      if (!s) throw_input_error(where, "'seeds' must be a count or a list of integers");
      if (!seen.insert(*s).second) throw_input_error(where, "seed " + std::to_string(*s) + " is listed twice");
      out.push_back(*s);
    }
    if (out.empty()) throw_input_error(where, "'seeds' is empty");
  } else {
    throw_input_error(where, "'seeds' must be a count or a list of integers");
  }
  return out;
}

std::string req_string(const toml::table& t, const char* key, const std::string& where, const std::string& what) {
  auto v = t[key].value<std::string>();
  if (!v || v->empty()) throw_input_error(where, what + " needs a string '" + key + "'");
  return *v;
}

void check_fields(const toml::table& t, const std::vector<std::string>& allowed, const std::string& source,
                  const std::string& what) {
  for (const auto& [k, node] : t) {
    std::string key(k.str());
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == key;
    if (!ok) throw_input_error(place(source, node), "unknown " + what + " key '" + key + "'" + did_you_mean(key, allowed));
  }
}

// Later assignments of the same key replace earlier ones, in place.
void merge_set(std::vector<Assignment>& into, const std::vector<Assignment>& more) {
  for (const Assignment& a : more) {
    bool found = false;
    for (Assignment& b : into)
      if (b.key == a.key) b.value = a.value, found = true;
    if (!found) into.push_back(a);
  }
}

toml::table parse_toml(const std::string& text, const std::string& source) {
  check_toml_limits(text, source);
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw_input_error(source + ":" + std::to_string(e.source().begin.line), std::string(e.description()));
  }
}

std::string campaign_name(const toml::table& root, const fs::path& file, const std::string& source) {
  std::string name = file.stem().string();
  if (auto n = root["name"].value<std::string>()) name = *n;
  if (name.empty() || name.find_first_of("/\\ ") != std::string::npos)
    throw_input_error(source, "'name' must be a non-empty word (it names the output folder)");
  return name;
}

// One level only: a part that includes is refused before it is loaded (a file that includes
// itself would otherwise recurse for ever).
void refuse_nested_include(const fs::path& part, const std::string& name, const std::string& where) {
  std::string part_text;
  try {
    part_text = read_input_file(part, "campaign file");
  } catch (const InputError& err) {
    throw_input_error(where, err.what());
  }
  check_toml_limits(part_text, part.string());
  try {
    if (toml::parse(part_text, part.string()).contains("include"))
      throw_input_error(where, "'" + name + "' includes campaigns itself (one level only)");
  } catch (const toml::parse_error&) {
    // load_campaign reports the syntax error with its place.
  }
}

std::vector<CampaignSpec> read_parts(const toml::node& inc, const fs::path& dir, const std::string& source,
                                     const std::string& scale, std::size_t max_cases) {
  const toml::array* a = inc.as_array();
  if (!a || a->empty()) throw_input_error(place(source, inc), "'include' must be a non-empty list of campaign files");
  std::vector<CampaignSpec> parts;
  std::set<std::string> names;
  for (const auto& e : *a) {
    auto p = e.value<std::string>();
    if (!p) throw_input_error(place(source, e), "'include' entries must be file names");
    refuse_nested_include(dir / *p, *p, place(source, e));
    CampaignSpec part = load_campaign(dir / *p, scale, max_cases);
    if (!names.insert(part.name).second)
      throw_input_error(place(source, e), "two included campaigns are named '" + part.name + "'");
    parts.push_back(std::move(part));
  }
  return parts;
}

void refuse_cases_beside_include(const toml::table& root, const std::string& source) {
  for (const char* k : {"base", "set", "sweep", "scale", "seeds", "fit", "model"})
    if (root.contains(k)) throw_input_error(source, std::string("a campaign with 'include' has no '") + k + "' of its own");
}

// base, seeds, [set] and [[sweep]]: what the cases are made of before a scale adjusts them.
void read_cases_tables(const toml::table& root, const fs::path& dir, const std::string& source, CampaignSpec& spec) {
  if (auto b = root["base"].value<std::string>()) {
    spec.base = dir / *b;
    if (!fs::exists(spec.base)) throw_input_error(place(source, *root.get("base")), "base scene " + spec.base.string() + " does not exist");
  }
  if (const toml::node* s = root.get("seeds")) spec.seeds = read_seeds(*s, source);
  if (const toml::node* s = root.get("set")) {
    if (!s->as_table()) throw_input_error(place(source, *s), "'set' must be a table of scene keys");
    flatten_set(*s->as_table(), "", source, spec.set);
  }
  if (const toml::node* s = root.get("sweep")) spec.sweep = read_sweep(*s, source);
}

std::vector<std::string> read_figures(const toml::node& f, const std::string& source) {
  if (auto all = f.value<std::string>()) return {*all};
  const toml::array* a = f.as_array();
  if (!a) throw_input_error(place(source, f), "'figures' must be \"all\" or a list of figure names");
  std::vector<std::string> out;
  for (const auto& e : *a) {
    auto v = e.value<std::string>();
    if (!v) throw_input_error(place(source, e), "'figures' entries must be figure names");
    out.push_back(*v);
  }
  return out;
}

// The chosen scale's seeds replace the file's, its set is merged over [set], its sweep replaces.
void apply_scale_table(const toml::table& ct, const std::string& source, CampaignSpec& spec) {
  check_fields(ct, {"seeds", "set", "sweep", "note"}, source, "scale");
  if (const toml::node* s = ct.get("seeds")) spec.seeds = read_seeds(*s, source);
  if (const toml::node* s = ct.get("set")) {
    if (!s->as_table()) throw_input_error(place(source, *s), "scale 'set' must be a table of scene keys");
    std::vector<Assignment> more;
    flatten_set(*s->as_table(), "", source, more);
    merge_set(spec.set, more);
  }
  if (const toml::node* s = ct.get("sweep")) spec.sweep = read_sweep(*s, source);
}

void apply_scale(const toml::node& sc, const std::string& scale, const std::string& source, CampaignSpec& spec) {
  const toml::table* t = sc.as_table();
  if (!t) throw_input_error(place(source, sc), "'scale' must be a table of scales ([scale.quick], ...)");
  for (const auto& [k, _] : *t) spec.scales.emplace_back(k.str());
  if (scale.empty()) return;
  const toml::node* chosen = t->get(scale);
  if (!chosen) {
    std::string list;
    for (const auto& s : spec.scales) list += (list.empty() ? "" : ", ") + s;
    throw_input_error(source, "no scale '" + scale + "' (this campaign has: " + list + ")" + did_you_mean(scale, spec.scales));
  }
  const toml::table* ct = chosen->as_table();
  if (!ct) throw_input_error(place(source, *chosen), "scale '" + scale + "' must be a table");
  apply_scale_table(*ct, source, spec);
}

// The tables of [[key]]; none when the file has no `key`.
std::vector<const toml::table*> array_of_tables(const toml::table& root, const char* key, const std::string& source) {
  std::vector<const toml::table*> out;
  if (const toml::node* n = root.get(key)) {
    const toml::array* a = n->as_array();
    if (!a) throw_input_error(place(source, *n), std::string("'") + key + "' must be an array of tables ([[" + key + "]])");
    for (const auto& e : *a) {
      if (!e.as_table()) throw_input_error(place(source, e), std::string("each [[") + key + "]] must be a table");
      out.push_back(e.as_table());
    }
  }
  return out;
}

FitSpec read_fit(const toml::table& t, const std::string& source) {
  check_fields(t, {"name", "model", "table", "x", "y", "yerr"}, source, "fit");
  const std::string where = place(source, t);
  FitSpec f;
  f.name = req_string(t, "name", where, "[[fit]]");
  f.model = req_string(t, "model", where, "[[fit]]");
  f.x = req_string(t, "x", where, "[[fit]]");
  f.y = req_string(t, "y", where, "[[fit]]");
  f.table = t.get("table") ? req_string(t, "table", where, "[[fit]]") : "results";
  if (f.table != "results" && f.table != "curves")
    throw_input_error(where, "[[fit]] table must be 'results' or 'curves', not '" + f.table + "'");
  f.yerr = t["yerr"].value_or(std::string());
  return f;
}

ModelSpec read_model(const toml::table& t, const std::string& source) {
  check_fields(t, {"name", "model", "case", "args"}, source, "model");
  const std::string where = place(source, t);
  ModelSpec m;
  m.name = req_string(t, "name", where, "[[model]]");
  if (t.get("model")) m.model = req_string(t, "model", where, "[[model]]");
  if (m.model != "heap" && m.model != "slab" && m.model != "hydrostatic")
    throw_input_error(where, "[[model]] model must be 'heap', 'slab' or 'hydrostatic' (those that read a run folder), not '" +
                                 m.model + "'");
  if (auto c = t["case"].value<std::int64_t>()) {
    if (*c < 0) throw_input_error(where, "[[model]] case must be >= 0");
    m.case_index = static_cast<std::size_t>(*c);
  }
  if (const toml::array* a = t["args"].as_array())
    for (const auto& e : *a) m.args.push_back(e.value_or(std::string()));
  return m;
}

// Refused before the list of cases is built (and before size_t wraps): a campaign too large to hold.
void refuse_too_many_cases(const CampaignSpec& spec, const std::string& source, std::size_t max_cases) {
  std::size_t total = std::max<std::size_t>(1, spec.seeds.size());
  if (total > max_cases) throw_input_error(source, "campaign has more than " + std::to_string(max_cases) + " cases");
  for (const auto& g : spec.sweep) {
    if (g.size() != 0 && total > max_cases / g.size())
      throw_input_error(source, "campaign has more than " + std::to_string(max_cases) + " cases");
    total *= g.size();
  }
}

// Every case must build a valid scene: a bad value is caught now, naming the file.
void check_cases(const CampaignSpec& spec, const std::string& source, std::size_t max_cases) {
  std::set<std::string> swept;
  for (const auto& g : spec.sweep)
    for (const auto& k : g.keys)
      if (!swept.insert(k).second) throw_input_error(source, "scene key '" + k + "' is swept twice");
  refuse_too_many_cases(spec, source, max_cases);
  auto cases = expand(spec);
  for (const auto& m : spec.models)
    if (m.case_index >= cases.size())
      throw_input_error(source, "[[model]] '" + m.name + "' asks for case " + std::to_string(m.case_index) + " of " +
                                    std::to_string(cases.size()));
  for (const CaseSpec& c : cases) {
    try {
      case_scene_text(spec, c);
    } catch (const InputError& e) {
      throw_input_error(source, "case " + c.folder + ": " + e.what());
    }
  }
}

}  // namespace

CampaignSpec parse_campaign(const std::string& text, const fs::path& file, const std::string& scale,
                            std::size_t max_cases) {
  const std::string source = file.string();
  const toml::table root = parse_toml(text, source);
  check_fields(root, {"name", "title", "base", "seeds", "figures", "set", "sweep", "scale", "fit", "model", "include"},
               source, "campaign");
  CampaignSpec spec;
  spec.file = file;
  spec.scale = scale;
  const fs::path dir = file.parent_path();
  spec.name = campaign_name(root, file, source);
  if (const toml::node* inc = root.get("include")) {
    spec.parts = read_parts(*inc, dir, source, scale, max_cases);
    refuse_cases_beside_include(root, source);
  }
  read_cases_tables(root, dir, source, spec);
  if (const toml::node* f = root.get("figures")) spec.figures = read_figures(*f, source);
  if (const toml::node* sc = root.get("scale")) apply_scale(*sc, scale, source, spec);
  for (const toml::table* t : array_of_tables(root, "fit", source)) spec.fits.push_back(read_fit(*t, source));
  for (const toml::table* t : array_of_tables(root, "model", source)) spec.models.push_back(read_model(*t, source));
  if (spec.parts.empty()) check_cases(spec, source, max_cases);
  return spec;
}

CampaignSpec load_campaign(const fs::path& file, const std::string& scale, std::size_t max_cases) {
  return parse_campaign(read_input_file(file, "campaign file"), file, scale, max_cases);
}

std::string folder_name(const std::vector<Assignment>& params, std::int64_t seed) {
  std::string out;
  auto clean = [](const std::string& s) {
    std::string r;
    for (char c : s) {
      const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                      c == '+' || c == '-';
      if (ok) r += c;
      else if (c != '"' && c != ' ' && !r.empty() && r.back() != '_') r += '_';
    }
    while (!r.empty() && r.back() == '_') r.pop_back();
    return r;
  };
  for (const Assignment& a : params) out += clean(a.key) + "-" + clean(a.value) + "_";
  return out + "seed-" + std::to_string(seed);
}

std::vector<CaseSpec> expand(const CampaignSpec& spec) {
  std::size_t points = 1;
  for (const auto& g : spec.sweep) points *= g.size();
  std::vector<CaseSpec> out;
  std::set<std::string> folders;
  for (std::size_t p = 0; p < points; ++p) {
    // Mixed radix, the first group most significant (outermost).
    std::vector<std::size_t> idx(spec.sweep.size());
    std::size_t rest = p;
    for (std::size_t g = spec.sweep.size(); g-- > 0;) {
      idx[g] = rest % spec.sweep[g].size();
      rest /= spec.sweep[g].size();
    }
    std::vector<Assignment> params;
    for (std::size_t g = 0; g < spec.sweep.size(); ++g)
      for (std::size_t k = 0; k < spec.sweep[g].keys.size(); ++k)
        params.push_back({spec.sweep[g].keys[k], spec.sweep[g].values[k][idx[g]]});
    for (std::int64_t seed : spec.seeds) {
      CaseSpec c;
      c.index = out.size();
      c.point = p;
      c.params = params;
      c.seed = seed;
      c.folder = folder_name(params, seed);
      if (!folders.insert(c.folder).second)
        throw_input_error(spec.file.string(), "two cases would share the folder '" + c.folder + "' (a value listed twice?)");
      out.push_back(std::move(c));
    }
  }
  return out;
}

std::string case_scene_text(const CampaignSpec& spec, const CaseSpec& c) {
  dem::Scene s = spec.base.empty() ? dem::Scene{} : dem::load_scene_file(spec.base);
  dem::resolve_defaults(s);
  for (const Assignment& a : spec.set) dem::apply_override(s, a.assignment());
  for (const Assignment& a : c.params) dem::apply_override(s, a.assignment());
  s.run.seed = c.seed;
  dem::validate_scene(s);
  return dem::scene_to_toml(s);
}

}  // namespace hscell::campaign
