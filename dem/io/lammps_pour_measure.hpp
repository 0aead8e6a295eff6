#pragma once
// What hscell measures after each batch, from the files a LAMMPS pour (lammps_pour.hpp) wrote:
// the wall forces of forces.txt averaged over each batch's measuring window, the pile's shape
// from the batch's dump. The pile is every moving grain here (hscell takes the largest contact
// cluster; on a rough bottom, where no grain rolls away, they are the same grains).
#include <filesystem>
#include <vector>

#include "dem/protocol/pour_protocol.hpp"
#include "dem/scene.hpp"

namespace hscell::dem {

std::vector<BatchRecord> measure_lammps_pour(const std::filesystem::path& dir, const Scene& s);

}  // namespace hscell::dem
