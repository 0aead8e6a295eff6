#pragma once
// Side views of a pour (the `side` and `movie` figures): from each batch's rest snapshot
// (snapshots/batch_NNNNN.dump with its _contacts.dump and _wall_contacts.dump, written when
// output.snapshot_every > 0), the files the scripts draw, in `view`/side/:
//   frame_KKK.grains  x y z r fixed p   one line per grain, the rear (large y) first so that
//                                        the front grains are drawn over it
//   frame_KKK.chains  x1 z1 x2 z2 f     grain pairs whose normal force is above the frame's
//                                        mean, f = |fn| / mean |fn|: the strong force network
//   frames.gp         frames = K; batch(k), grains(k), chains(k), N(k); the common frame
//                     (xmax, zmax) and colour scale (pmax) of every frame
// p is the grain's pressure, the mean normal stress its contacts put on it:
//   p_i = sum_c (x_i - x_c) . f_c / (3 V_i),  V_i = 4/3 pi r_i^3   (m g / d^2; compression > 0)
// with x_c the contact point and f_c the contact's force on grain i (grains and walls alike).
// Summed over the moving grains, 3 p_i V_i is the trace of the pile's contact virial, which the
// coarse-grained fields hold too (a test compares the two).
#include <filesystem>

namespace hscell::campaign {

namespace fs = std::filesystem;

// False, and no side/ in `view`, when the run wrote no snapshots.
bool write_side_view(const fs::path& run, const fs::path& view);

}  // namespace hscell::campaign
