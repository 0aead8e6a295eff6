#include "common/parent_watch.hpp"

#include <sys/prctl.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <cstring>

extern char** environ;

namespace hscell {

std::vector<std::string> environment_for_child() {
  std::vector<std::string> env;
  const std::string prefix = std::string(kParentPidVariable) + "=";
  for (char** e = environ; e && *e; ++e)
    if (std::strncmp(*e, prefix.c_str(), prefix.size()) != 0) env.emplace_back(*e);
  env.push_back(prefix + std::to_string(::getpid()));
  return env;
}

bool end_with_parent_if_asked() {
  const char* v = std::getenv(kParentPidVariable);
  if (!v || !*v) return true;
  char* end = nullptr;
  const long parent = std::strtol(v, &end, 10);
  if (*end != '\0' || parent <= 1) return true;
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  // The parent may have died between the spawn and the prctl: then we were re-parented.
  return ::getppid() == static_cast<pid_t>(parent);
}

}  // namespace hscell
