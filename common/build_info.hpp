#pragma once
// What a result can be traced to: the hscell version (CMake's project version) and the git
// commit it was built from (written at build time by cmake/build_info.cmake; "unknown" outside
// a git checkout, "-dirty" appended when tracked files had uncommitted changes).
#include <string_view>

namespace hscell {

std::string_view hscell_version();
std::string_view git_commit();

}  // namespace hscell
