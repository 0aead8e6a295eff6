#pragma once
// Everything a run is made of, as one plain struct with the study's defaults (Table 1 of
// docs/study.md). Read and written by dem/io/scene_toml; checked by validate_scene.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dem/contact/models.hpp"
#include "dem/integrator.hpp"
#include "dem/sleep_config.hpp"
#include "dem/sort_order.hpp"
#include "dem/vec3.hpp"

namespace hscell::dem {

struct ContactSpec {
  ContactModel model = ContactModel::hooke;  // grain-grain and grain-wall alike (contact.model)
  double kn = 2000.0;
  double kt = std::numeric_limits<double>::quiet_NaN();  // unset: 2/7 kn
  double gamma_n = 50.0;
  double gamma_t = 50.0;
  double mu = 0.5;
  RollingParams roll;  // mu_roll, k_roll, eta_roll (dem/contact/rolling_epsd.hpp)
};

// A [[plane]]'s own grain-wall law, key by key; a key it does not set is [wall]'s
// (plane_contact() in scene_world.hpp).
struct PlaneContact {
  std::optional<double> kn, kt, gamma_n, gamma_t, mu, mu_roll, k_roll, eta_roll;
  bool any() const { return kn || kt || gamma_n || gamma_t || mu || mu_roll || k_roll || eta_roll; }
};

struct PlaneSpec {
  std::string name;
  Vec3 point;
  Vec3 normal;
  PlaneContact own{};
};

struct ParticleSpec {
  Vec3 x, v, omega;
  double diameter = 1.0;
  double mass = 1.0;
  bool fixed = false;  // never moves (a rough bottom's grains)
};

// Where and how a pour's batches start. follow: a gap above the pile, at the speed of a fall from
// cell.height; rest: there, at rest; box: at rest in a box hanging from cell.height (the
// study's); top: at rest from cell.height - 4 up.
// What a run does: the study's pour, or explicit particles run for run.duration.
enum class Protocol { pour, free };
inline constexpr std::string_view kProtocolNames = "pour|free";
std::string_view protocol_name(Protocol p);  // its name in kProtocolNames (dem/io/scene_keys.cpp)

enum class ReleaseMode { follow, rest, box, top };
inline constexpr std::string_view kReleaseModeNames = "follow|rest|box|top";
std::string_view release_name(ReleaseMode m);  // its name in kReleaseModeNames (dem/io/scene_keys.cpp)

struct Scene {
  Protocol protocol = Protocol::pour;
  Vec3 gravity{0.0, 0.0, -1.0};

  struct Cell {
    double w = 6.0;
    double length = 60.0;
    double height = 30.0;
    // A free run builds the cell's walls (with its [[plane]]s) when its scene names a [cell]
    // key: a pour's final.data run on in its own cell must not fall apart. Set by the loader
    // and by --set; a pour always has its cell.
    bool named = false;
  } cell;

  ContactSpec contact;
  ContactSpec wall;

  struct Run {
    double dt = 0.002;
    IntegratorKind integrator = IntegratorKind::verlet;
    std::int64_t seed = 1;
    double duration = 10.0;  // protocol free
    double skin = 0.3;
    std::int64_t sort_every = 0;  // neighbour rebuilds between sorts for locality; 0: never
    SortOrder sort_order = SortOrder::morton;  // how they sort (dem/sort_order.hpp)
    bool flight_group = true;     // a batch falling in one piece does not rebuild (dem/flight_group.hpp)
  } run;

  SleepConfig sleep;  // off: every grain is stepped every step

  struct Pour {
    std::int64_t grains = 2000;
    std::int64_t batch = 200;
    double settle_ke = 1e-4;
    double min_settle_time = 2.0;
    double max_batch_time = 200.0;
    ReleaseMode release = ReleaseMode::follow;
    double release_gap = 2.0;
    double box_length = 8.0;
    double box_height = 0.0;  // release = box: the box's height; 0: as tall as a batch needs
    double interval = 0.0;  // > 0: continuous pouring, a batch every `interval`
    double measure_window = 0.5;
    double roller_distance = 5.0;  // flat plate: lone grains on it this far beyond the foot are removed
    bool rough_bottom = true;  // the study's "fixed rough walls"; see README "The bottom"
    // The other walls covered with fixed grains too (README "Rough walls"): a layer on the
    // front, rear or spacer wall, up to cell.height.
    bool rough_front = false, rough_rear = false, rough_spacer = false;
    // A pour that loses more than this share of its grains (off the plate's end, or removed as
    // rollers) ends with exit 1: what stays is not the pile that was asked for.
    double max_lost_share = 0.05;
  } pour;

  struct Output {
    std::int64_t trajectory_every = 0;
    std::int64_t walls_every = 0;
    std::vector<std::int64_t> trajectory_ids;  // empty: all particles
    std::int64_t snapshot_every = 0;           // batches between snapshots (pour)
    // Steps between frames of the time series (frames/, docs/outputs.md), either protocol,
    // pours while each batch settles too; 0: none. Frames at steps n, 2n, ...
    std::int64_t dump_every = 0;      // particles: LAMMPS dump and .vtp frames
    std::int64_t contacts_every = 0;  // the contact network: dump local and .vtp of lines
    // The coarse-grained sigma_zz(depth) of each measured state (pour), over the slab
    // x in [profile_x0, profile_x1] with a Gaussian kernel of this width: profile.csv.
    bool profile = true;
    double profile_x0 = 0.0;
    double profile_x1 = 10.0;
    double profile_width = 1.0;
    // The 2-D coarse-grained fields over x-z (pour): every field_every-th batch (0: none), on a
    // grid field_grid apart with a Gaussian kernel of standard deviation field_width.
    std::int64_t field_every = 0;
    double field_grid = 1.0;
    double field_width = 1.0;
  } output;

  std::string particles_from;
  std::vector<ParticleSpec> particles;
  std::vector<PlaneSpec> planes;
};

}  // namespace hscell::dem
