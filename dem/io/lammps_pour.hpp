#pragma once
// The whole pour protocol as a LAMMPS input (hscell export-lammps --pour), for the installed
// lmp: the same rough layer (frozen with fix freeze, type 2), the same batches at the same
// places (hscell's random stream: the release box of pour.release = box or top is above the
// pile, so the placements do not depend on it), each left to settle with hscell's rest test
// (kinetic energy per grain, checked every 0.1 t0 after pour.min_settle_time, at most
// pour.max_batch_time), then its wall forces printed every step of pour.measure_window and the
// grains dumped. `hscell` measures the dumps as it measures its own pile (dem/io/lammps_pour_measure.hpp).
#include <string>
#include <vector>

#include "dem/scene.hpp"

namespace hscell::dem {

struct LammpsPourExport {
  std::string input;                 // in.lmp
  std::string bottom_data;           // bottom.data: the box and the rough layer
  std::vector<std::string> batches;  // batches/batch_K.lmp, K = 1, 2, ...: create_atoms lines
};

// Throws InputError for what LAMMPS cannot run as hscell does: release follow or rest (placed
// by the pile's top), run.integrator = gear3, sleeping grains, continuous pouring.
LammpsPourExport export_lammps_pour(const Scene& s);

// The files the input writes, in its folder.
inline constexpr const char* kLammpsPourForces = "forces.txt";  // batch N step F_b F_v_front F_v_rear F_s wall_friction_z
inline constexpr const char* kLammpsPourDumps = "dump";         // dump/batch_K.dump at the end of batch K

}  // namespace hscell::dem
