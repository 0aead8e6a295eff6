#include "dem/io/scene_toml.hpp"

#include <toml++/toml.h>

#include <fstream>
#include <sstream>

#include "common/binary_io.hpp"
#include "common/csv_table.hpp"
#include "common/did_you_mean.hpp"
#include "common/input_error.hpp"
#include "common/input_file.hpp"
#include "common/toml_limits.hpp"
#include "dem/io/scene_keys.hpp"
#include "dem/scene_check.hpp"

namespace hscell::dem {
namespace {

std::string place(const std::string& source, const toml::node& n) {
  if (n.source().begin.line == 0) return source;
  return source + ":" + std::to_string(n.source().begin.line);
}

double as_real(const toml::node& n, const std::string& where, const std::string& key) {
  if (auto v = n.value_exact<double>()) return *v;
  if (auto i = n.value_exact<std::int64_t>()) return static_cast<double>(*i);
  throw_input_error(where, "'" + key + "' must be a number");
}

Vec3 as_vec3(const toml::node& n, const std::string& where, const std::string& key) {
  const toml::array* a = n.as_array();
  if (!a || a->size() != 3) throw_input_error(where, "'" + key + "' must be an array of three numbers");
  return {as_real((*a)[0], where, key), as_real((*a)[1], where, key), as_real((*a)[2], where, key)};
}

void assign(Scene& s, const SceneKey& key, const toml::node& n, const std::string& where) {
  const std::string name(key.name);
  std::visit(
      [&](auto ref) {
        using R = decltype(ref);
        if constexpr (std::is_same_v<R, RealRef>) {
          ref(s) = as_real(n, where, name);
        } else if constexpr (std::is_same_v<R, IntRef>) {
          auto i = n.value_exact<std::int64_t>();
          if (!i) throw_input_error(where, "'" + name + "' must be an integer");
          ref(s) = *i;
        } else if constexpr (std::is_same_v<R, TextRef>) {
          auto t = n.value_exact<std::string>();
          if (!t) throw_input_error(where, "'" + name + "' must be a string");
          if (!key.choices.empty()) {
            std::string choices(key.choices);
            std::string padded = "|" + choices + "|";
            if (padded.find("|" + *t + "|") == std::string::npos)
              throw_input_error(where, "'" + name + "' is '" + *t + "', must be one of " + choices);
          }
          ref(s) = *t;
        } else if constexpr (std::is_same_v<R, ChoiceRef>) {
          auto t = n.value_exact<std::string>();
          if (!t) throw_input_error(where, "'" + name + "' must be a string");
          const int index = choice_index(key.choices, *t);
          if (index < 0) throw_input_error(where, "'" + name + "' is '" + *t + "', must be one of " + std::string(key.choices));
          ref.set(s, index);
        } else if constexpr (std::is_same_v<R, BoolRef>) {
          auto b = n.value_exact<bool>();
          if (!b) throw_input_error(where, "'" + name + "' must be true or false");
          ref(s) = *b;
        } else if constexpr (std::is_same_v<R, Vec3Ref>) {
          ref(s) = as_vec3(n, where, name);
        } else {
          const toml::array* a = n.as_array();
          if (!a) throw_input_error(where, "'" + name + "' must be an array of integers");
          std::vector<std::int64_t> out;
          for (const toml::node& e : *a) {
            auto i = e.value_exact<std::int64_t>();
            if (!i) throw_input_error(where, "'" + name + "' must be an array of integers");
            out.push_back(*i);
          }
          ref(s) = out;
        }
      },
      key.ref);
}

void unknown_key(const std::string& key, const std::string& where) {
  std::vector<std::string> names = scene_key_names();
  names.push_back("particle");
  names.push_back("plane");
  throw_input_error(where, "unknown key '" + key + "'" + did_you_mean(key, names));
}

ParticleSpec read_particle(const toml::table& t, const std::string& source, std::size_t index) {
  ParticleSpec p;
  bool has_x = false;
  const std::string what = "particle[" + std::to_string(index) + "]";
  for (auto&& [k, v] : t) {
    std::string key(k.str());
    std::string where = place(source, v);
    if (key == "x") p.x = as_vec3(v, where, what + ".x"), has_x = true;
    else if (key == "v") p.v = as_vec3(v, where, what + ".v");
    else if (key == "omega") p.omega = as_vec3(v, where, what + ".omega");
    else if (key == "diameter") p.diameter = as_real(v, where, what + ".diameter");
    else if (key == "mass") p.mass = as_real(v, where, what + ".mass");
    else if (key == "fixed") {
      auto b = v.value_exact<bool>();
      if (!b) throw_input_error(where, what + ".fixed must be true or false");
      p.fixed = *b;
    }
    else {
      std::vector<std::string> f(std::begin(kParticleFields), std::end(kParticleFields));
      throw_input_error(where, "unknown key '" + key + "' in " + what + did_you_mean(key, f));
    }
  }
  if (!has_x) throw_input_error(place(source, t), what + " needs a position x");
  return p;
}

// The plane's own grain-wall law, by the [wall] key's name; nullptr for another key.
std::optional<double>* plane_contact_key(PlaneContact& c, const std::string& key) {
  if (key == "kn") return &c.kn;
  if (key == "kt") return &c.kt;
  if (key == "gamma_n") return &c.gamma_n;
  if (key == "gamma_t") return &c.gamma_t;
  if (key == "mu") return &c.mu;
  if (key == "mu_roll") return &c.mu_roll;
  if (key == "k_roll") return &c.k_roll;
  if (key == "eta_roll") return &c.eta_roll;
  return nullptr;
}

PlaneSpec read_plane(const toml::table& t, const std::string& source, std::size_t index) {
  PlaneSpec p;
  bool has_point = false, has_normal = false;
  const std::string what = "plane[" + std::to_string(index) + "]";
  p.name = "plane" + std::to_string(index);
  for (auto&& [k, v] : t) {
    std::string key(k.str());
    std::string where = place(source, v);
    if (key == "point") p.point = as_vec3(v, where, what + ".point"), has_point = true;
    else if (key == "normal") p.normal = as_vec3(v, where, what + ".normal"), has_normal = true;
    else if (std::optional<double>* own = plane_contact_key(p.own, key)) *own = as_real(v, where, what + "." + key);
    else if (key == "name") {
      auto s = v.value_exact<std::string>();
      if (!s) throw_input_error(where, what + ".name must be a string");
      p.name = *s;
    } else {
      std::vector<std::string> f(std::begin(kPlaneFields), std::end(kPlaneFields));
      throw_input_error(where, "unknown key '" + key + "' in " + what + did_you_mean(key, f));
    }
  }
  if (!has_point || !has_normal) throw_input_error(place(source, t), what + " needs a point and a normal");
  return p;
}

template <class Fn>
void for_each_table_of(const toml::node& v, const std::string& key, const std::string& where, Fn fn) {
  const toml::array* a = v.as_array();
  if (!a) throw_input_error(where, "'" + key + "' must be an array of tables ([[" + key + "]])");
  std::size_t i = 0;
  for (const toml::node& e : *a) {
    const toml::table* t = e.as_table();
    if (!t) throw_input_error(where, "'" + key + "' must be an array of tables ([[" + key + "]])");
    fn(*t, i++);
  }
}

// A free run builds the cell's walls when its scene names the cell (Scene::Cell::named).
void note_named_section(Scene& s, const std::string& key) {
  if (key.rfind("cell.", 0) == 0) s.cell.named = true;
}

void walk(Scene& s, const toml::table& t, const std::string& prefix, const std::string& source) {
  for (auto&& [k, v] : t) {
    std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    std::string where = place(source, v);
    if (prefix.empty() && key == "particle") {
      for_each_table_of(v, key, where, [&](const toml::table& e, std::size_t i) { s.particles.push_back(read_particle(e, source, i)); });
      continue;
    }
    if (prefix.empty() && key == "plane") {
      for_each_table_of(v, key, where, [&](const toml::table& e, std::size_t i) { s.planes.push_back(read_plane(e, source, i)); });
      continue;
    }
    if (const SceneKey* sk = find_scene_key(key)) {
      assign(s, *sk, v, where);
      note_named_section(s, key);
      continue;
    }
    if (const toml::table* sub = v.as_table()) {
      note_named_section(s, key + ".");
      // A table is known when some key lives below it.
      bool known = false;
      for (const auto& name : scene_key_names())
        if (name.rfind(key + ".", 0) == 0) known = true;
      if (!known) unknown_key(key, where);
      walk(s, *sub, key, source);
      continue;
    }
    unknown_key(key, where);
  }
}

std::string real_text(double v) {
  std::string t = format_double(v);
  if (t.find_first_of(".eEn") == std::string::npos) t += ".0";
  if (t == "inf") return "inf";
  if (t == "-inf") return "-inf";
  return t;
}

std::string vec_text(Vec3 v) {
  std::string out = "[";
  out += real_text(v.x);
  out += ", ";
  out += real_text(v.y);
  out += ", ";
  out += real_text(v.z);
  out += "]";
  return out;
}

// Named apart from std::quoted, which ADL would pick for a non-const std::string (it escapes
// only quotes and backslashes: a control character in a path came out raw).
std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      // TOML forbids raw control characters in strings.
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace

std::string scene_key_value_text(const SceneKey& key, const Scene& scene) {
  Scene& s = const_cast<Scene&>(scene);  // the key table's accessors are not const; nothing is changed
  std::ostringstream out;
  std::visit(
      [&](auto ref) {
        using R = decltype(ref);
        if constexpr (std::is_same_v<R, RealRef>) out << real_text(ref(s));
        else if constexpr (std::is_same_v<R, IntRef>) out << ref(s);
        else if constexpr (std::is_same_v<R, TextRef>) out << toml_string(ref(s));
        else if constexpr (std::is_same_v<R, ChoiceRef>) out << toml_string(std::string(choice_name(key.choices, ref.get(s))));
        else if constexpr (std::is_same_v<R, BoolRef>) out << (ref(s) ? "true" : "false");
        else if constexpr (std::is_same_v<R, Vec3Ref>) out << vec_text(ref(s));
        else {
          out << "[";
          const auto& list = ref(s);
          for (std::size_t i = 0; i < list.size(); ++i) out << (i ? ", " : "") << list[i];
          out << "]";
        }
      },
      key.ref);
  return out.str();
}

std::uint64_t scene_hash(const Scene& s) {
  const std::string text = scene_to_toml(s);
  return fnv1a64(text.data(), text.size());
}

Scene load_scene_text(const std::string& text, const std::string& source) {
  Scene s;
  toml::table t;
  check_toml_limits(text, source);
  try {
    t = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw_input_error(source + ":" + std::to_string(e.source().begin.line), std::string(e.description()));
  }
  walk(s, t, "", source);
  resolve_defaults(s);
  return s;
}

Scene load_scene_file(const std::filesystem::path& path) {
  Scene s = load_scene_text(read_input_file(path, "scene file"), path.string());
  // A file named in a scene is found beside the scene, as LAMMPS's include and CMake do, not in
  // whatever folder the run was started from.
  if (!s.particles_from.empty() && std::filesystem::path(s.particles_from).is_relative())
    s.particles_from = std::filesystem::absolute(path.parent_path() / s.particles_from).lexically_normal().string();
  return s;
}

void apply_override(Scene& scene, const std::string& assignment) {
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw_input_error("--set " + assignment, "expected key=value");
  std::string key = assignment.substr(0, eq);
  std::string value = assignment.substr(eq + 1);
  const SceneKey* sk = find_scene_key(key);
  std::string where = "--set " + assignment;
  if (!sk) unknown_key(key, where);
  toml::table t;
  check_toml_limits("v = " + value, where);
  try {
    t = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    if (!std::holds_alternative<TextRef>(sk->ref) && !std::holds_alternative<ChoiceRef>(sk->ref)) {
      // Say the form that is read, with the default as the example (spaces dropped: one shell word).
      Scene defaults;
      resolve_defaults(defaults);
      std::string example = scene_key_value_text(*sk, defaults);
      std::erase(example, ' ');
      throw_input_error(where, "'" + value + "' is not a valid value for " + key + ", which takes " +
                                   std::string(scene_key_type(*sk)) + " in TOML syntax, e.g. --set " + key + "=" + example);
    }
    t = toml::table{{"v", value}};
  }
  // A kn override carries a defaulted kt with it (kt = 2/7 kn unless set).
  const bool kt_follows = (key == "contact.kn" && scene.contact.kt == scene.contact.kn * 2.0 / 7.0) ||
                          (key == "wall.kn" && scene.wall.kt == scene.wall.kn * 2.0 / 7.0);
  assign(scene, *sk, *t.get("v"), where);
  note_named_section(scene, key);
  if (kt_follows) {
    if (key == "contact.kn") scene.contact.kt = scene.contact.kn * 2.0 / 7.0;
    if (key == "wall.kn") scene.wall.kt = scene.wall.kn * 2.0 / 7.0;
  }
}

std::string scene_to_toml(const Scene& scene_in) {
  Scene s = scene_in;
  resolve_defaults(s);
  std::ostringstream out;
  out << "# hscell scene, every key resolved\n";
  std::string section;
  for (const SceneKey& k : scene_keys()) {
    std::string name(k.name);
    auto dot = name.find('.');
    std::string sec = dot == std::string::npos ? "" : name.substr(0, dot);
    std::string leaf = dot == std::string::npos ? name : name.substr(dot + 1);
    if (sec.empty() && !section.empty()) continue;  // top-level keys come first in the list
    // A free run without the cell's walls says nothing of the cell, so it reads back the same.
    if (sec == "cell" && s.protocol == Protocol::free && !s.cell.named) continue;
    if (sec != section) {
      out << "\n[" << sec << "]\n";
      section = sec;
    }
    out << leaf << " = " << scene_key_value_text(k, s) << "\n";
  }
  for (PlaneSpec p : s.planes) {
    out << "\n[[plane]]\nname = " << toml_string(p.name) << "\npoint = " << vec_text(p.point) << "\nnormal = " << vec_text(p.normal) << "\n";
    for (std::string_view key : kPlaneFields)
      if (const std::optional<double>* own = plane_contact_key(p.own, std::string(key)); own && *own)
        out << key << " = " << real_text(**own) << "\n";
  }
  for (const ParticleSpec& p : s.particles)
    out << "\n[[particle]]\nx = " << vec_text(p.x) << "\nv = " << vec_text(p.v) << "\nomega = " << vec_text(p.omega)
        << "\ndiameter = " << real_text(p.diameter) << "\nmass = " << real_text(p.mass)
        << (p.fixed ? "\nfixed = true\n" : "\n");
  return out.str();
}

}  // namespace hscell::dem
