#pragma once
// `hscell run --resume DIR --set pour.grains=M`: a pour of N grains continued to M, the LAMMPS
// user's restart-and-run-more. Its batches.csv, final.data and frames are those of a pour asked
// for M from the start (tested), because nothing a pour does before its last batch depends on
// pour.grains, provided every batch of the first pour was a full pour.batch (N a multiple of
// it) and pouring is not continuous (pour.interval = 0, where the last batch is let settle
// longer). Anything else could not keep that promise and is refused.
#include <string>
#include <vector>

#include "dem/scene.hpp"

namespace hscell::cli {

// Whether `sets` (the --set arguments given with --resume) ask for a continuation: they may
// only set pour.grains; throws InputError (exit 2) naming the key otherwise.
bool asks_to_continue(const std::vector<std::string>& sets);

// Throws InputError, naming pour.grains and why, unless the folder's pour `was` can be continued
// to the scene `to`.
void check_continuation(const dem::Scene& was, const dem::Scene& to);

}  // namespace hscell::cli
