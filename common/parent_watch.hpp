#pragma once
// A child run that ends with the process that started it. A campaign killed with kill -9 left
// its cases running as orphans, and a rerun started at once wrote into the same case folders.
// The campaign names itself in the environment of each child; the child asks the kernel for a
// SIGTERM when that parent dies (PR_SET_PDEATHSIG), which stops it as Ctrl-C does, with a
// checkpoint, and so frees its folder's lock.
#include <string>
#include <vector>

namespace hscell {

inline constexpr const char* kParentPidVariable = "HSCELL_PARENT_PID";

// The environment for a child that should die with this process: this one's, with
// HSCELL_PARENT_PID set to our pid.
std::vector<std::string> environment_for_child();

// In the child: when HSCELL_PARENT_PID is set, arranges the SIGTERM; returns false when that
// parent is already gone (the child should not start its work).
bool end_with_parent_if_asked();

}  // namespace hscell
