#include "dem/io/provenance.hpp"

#include <cstdio>

#include "common/build_info.hpp"
#include "dem/io/scene_toml.hpp"

namespace hscell::dem {

std::string scene_hash_text(const Scene& s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "fnv1a64:%016llx", static_cast<unsigned long long>(scene_hash(s)));
  return buf;
}

nlohmann::json provenance_fields(const Scene& s) {
  return {{"hscell_version", std::string(hscell_version())},
          {"git_commit", std::string(git_commit())},
          {"scene_hash", scene_hash_text(s)}};
}

std::string provenance_comment(const Scene& s) {
  return "# hscell " + std::string(hscell_version()) + ", commit " + std::string(git_commit()) + ", scene " +
         scene_hash_text(s) + "\n";
}

}  // namespace hscell::dem
