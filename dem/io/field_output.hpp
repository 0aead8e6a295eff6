#pragma once
// fields/batch_NNNNN.csv and .vti of a pour: the 2-D coarse-grained fields
// (dem/pour/stress_field.hpp) at the rest state of every output.field_every-th batch, each
// written whole under a temporary name and renamed. Columns and units: docs/outputs.md.
#include <filesystem>
#include <string>
#include <vector>

#include "dem/pour/stress_field.hpp"
#include "dem/scene.hpp"
#include "dem/world.hpp"

namespace hscell::dem {

inline constexpr const char* kFieldDir = "fields";

StressFieldSpec field_spec(const Scene& s);
bool writes_fields(const Scene& s, int batch);

// The CSV's columns, in order; field_rows gives a row per node in the grid's order (z-major).
const std::vector<std::string>& field_columns();
std::vector<std::vector<double>> field_rows(const StressField& g);

void write_field_csv(const std::filesystem::path& path, const StressField& g);
// The same grid as VTK ImageData, at y = w/2 (the fields are averages over y), time t.
std::string field_vti(const StressField& g, double w, double t);

// fields/batch_NNNNN.csv and .vti of the world's state (World::record_wall_contacts on).
void write_batch_fields(const std::filesystem::path& dir, int batch, const World& w, const Scene& s);

}  // namespace hscell::dem
