#pragma once
// profile.csv of a pour: the coarse-grained sigma_zz against depth (dem/pour/depth_profile.hpp)
// of the last measured state, rewritten atomically after every batch. Columns: z (depth below
// the free surface, as the continuum models' depth profiles), sigma_zz, then height (above the plate or
// the rough layer) and sigma_zz_kinetic (the part of sigma_zz from the grains' motion).
#include <filesystem>

#include "dem/pour/depth_profile.hpp"
#include "dem/scene.hpp"
#include "dem/world.hpp"

namespace hscell::dem {

inline constexpr const char* kProfileFile = "profile.csv";

DepthProfileSpec profile_spec(const Scene& s);
void write_depth_profile(const std::filesystem::path& path, const DepthProfile& prof);

}  // namespace hscell::dem
