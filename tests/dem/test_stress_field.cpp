// The 2-D coarse-grained fields against what they must be: two grains pressed together (the
// contact's stress spread along the line between the centres, against the cut Gaussian's line
// integral by quadrature), a uniform lattice (uniform fields inside), and a small pour at rest
// (the fields' integrals against the mass, the contact virial summed contact by contact from
// the contact list, and the wall loads the step measured, F_b of the batch among them).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <map>

#include "common/progress.hpp"
#include "dem/io/contact_list.hpp"
#include "dem/protocol/pour_protocol.hpp"
#include "dem/pour/stress_field.hpp"
#include "dem/scene_check.hpp"
#include "dem/scene_world.hpp"
#include "pour_runner.hpp"

using namespace hscell::dem;

namespace {

constexpr double kPi = 3.14159265358979323846;

StressFieldSpec spec_of(double w, double h, double width) {
  StressFieldSpec s;
  s.thickness = w, s.spacing = h, s.width = width;
  s.bottom = s.front = s.rear = s.spacer = -1;
  return s;
}

World no_gravity() {
  WorldConfig cfg;
  cfg.gravity = {0, 0, 0};
  World w(cfg, {});
  w.record_wall_contacts(true);
  return w;
}

SymTensor grid_integral(const StressField& g, const std::vector<SymTensor>& t, double w) {
  SymTensor s;
  const double a = g.spacing * g.spacing * w;
  for (const SymTensor& v : t) s.xx += v.xx * a, s.yy += v.yy * a, s.zz += v.zz * a, s.xy += v.xy * a, s.xz += v.xz * a, s.yz += v.yz * a;
  return s;
}

double grid_integral(const StressField& g, const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s * g.spacing * g.spacing;
}

}  // namespace

TEST(StressField, TwoGrainsSpreadTheirContactAlongTheLineBetweenThem) {
  World w = no_gravity();
  const double gap = 0.99, wth = 4.0;
  w.add_particle({{2.0, 2.0, 3.0}, {}, {}, 1.0, 1.0});
  w.add_particle({{2.0, 2.0, 3.0 + gap}, {}, {}, 1.0, 1.0});
  w.setup();
  ASSERT_EQ(w.pair_forces().force.size(), 1u);
  const Vec3 f = w.pair_forces().force[0];  // on the first grain, from the second: downwards
  ASSERT_LT(f.z, -1.0);
  const double width = 0.5, h = 0.125, cut = 3.0 * width;
  const StressField g = stress_field(w, spec_of(wth, h, width));
  // The contact's f (x) branch = f_z (z_1 - z_2) > 0 (compression), along z only.
  const double virial = f.z * -gap;
  const SymTensor total = grid_integral(g, g.contact, wth);
  EXPECT_NEAR(total.zz, virial, 1e-12 * virial);
  EXPECT_NEAR(total.xx, 0.0, 1e-12 * virial);
  EXPECT_NEAR(total.xz, 0.0, 1e-12 * virial);
  EXPECT_NEAR(grid_integral(g, g.number) * wth, 2.0, 1e-12);
  // Node by node: sigma_zz = virial / w int_0^1 phi(r - r(s)) ds, phi the Gaussian cut at 3
  // widths and normalised over its disc, by quadrature here. The grid's normalisation differs
  // from the disc's by the cut's jump seen by the grid (exp(-4.5) of the peak at the edge):
  // 1e-3 of the peak at h = width / 4.
  const double norm_disc = 2.0 * kPi * width * width * (1.0 - std::exp(-0.5 * 9.0));
  double peak = 0, worst = 0;
  for (std::size_t n = 0; n < g.size(); ++n) {
    double line = 0;
    const int m = 4000;
    for (int s = 0; s < m; ++s) {
      const double zs = 3.0 + gap * (s + 0.5) / m, dx = g.x(n) - 2.0, dz = g.z(n) - zs, d2 = dx * dx + dz * dz;
      if (d2 <= cut * cut) line += std::exp(-0.5 * d2 / (width * width)) / norm_disc / m;
    }
    const double want = virial / wth * line;
    peak = std::max(peak, want);
    worst = std::max(worst, std::abs(g.contact[n].zz - want));
    EXPECT_EQ(g.contact[n].xx, 0.0);
  }
  EXPECT_GT(peak, 0.1 * virial);
  EXPECT_LT(worst, 1e-3 * peak) << "peak " << peak;
  // At rest: nothing kinetic, and the velocity is that of grains at rest.
  for (std::size_t n = 0; n < g.size(); ++n) {
    EXPECT_EQ(g.kinetic(n).zz, 0.0);
    if (g.mass[n] > 0) {
      EXPECT_EQ(g.velocity(n).z, 0.0);
    }
  }
}

TEST(StressField, AUniformLatticeHasUniformFieldsInside) {
  // A square lattice in x-z, a apart, grains slightly wider than a: every neighbour pair pushes
  // with the same force f, so inside sigma_xx = sigma_zz = f a / (a^2 w), sigma_xz = 0 and
  // n = 1 / (a^2 w).
  World w = no_gravity();
  const double a = 1.0, wth = 2.0;
  const int side = 16;
  for (int i = 0; i < side; ++i)
    for (int k = 0; k < side; ++k) w.add_particle({{i * a, 1.0, k * a}, {}, {}, 1.02, 1.0});
  w.setup();
  double f = 0;
  for (std::size_t k = 0; k < w.neighbors().pairs(); ++k)
    if (w.neighbors().touching()[k]) f = std::max(f, norm(w.pair_forces().force[k]));
  ASSERT_GT(f, 1.0);
  const double width = 1.0;
  const StressField g = stress_field(w, spec_of(wth, 0.5, width));
  const double sigma = f * a / (a * a * wth), number = 1.0 / (a * a * wth);
  int inside = 0;
  for (std::size_t n = 0; n < g.size(); ++n) {
    const double margin = 3.0 * width + a;
    if (g.x(n) < margin || g.x(n) > (side - 1) * a - margin || g.z(n) < margin || g.z(n) > (side - 1) * a - margin) continue;
    ++inside;
    const SymTensor s = g.stress(n);
    // What is left is the cut's jump: as the node moves, lattice points enter and leave the
    // kernel's disc, each weighing exp(-4.5) / (2 pi (1 - exp(-4.5))) = 1.8e-3 of the lattice
    // sum; seen here as +-2.7e-3 between nodes on and between the lattice's rows, and +6.6e-3
    // in the density at a node on a grain, whose disc (radius 3 a) has four grains on its rim.
    EXPECT_NEAR(s.zz, sigma, 4e-3 * sigma) << "at x " << g.x(n) << " z " << g.z(n);
    EXPECT_NEAR(s.xx, sigma, 4e-3 * sigma);
    EXPECT_NEAR(s.xz, 0.0, 1e-12 * sigma);
    EXPECT_NEAR(s.yy, 0.0, 1e-12 * sigma);
    EXPECT_NEAR(g.number[n], number, 8e-3 * number);
    EXPECT_NEAR(g.ratio_xx_zz(n), 1.0, 8e-3);
  }
  EXPECT_GT(inside, 20);
}

namespace {

// The rest state of each batch of a small pour, with everything its test needs.
struct PourAtRest {
  BatchRecord rec;
  StressField field;
  double w = 0, mass = 0, weight_moment = 0;
  SymTensor virial;             // sum over contacts of f (x) branch, from contact_list
  double boundary_moment = 0;   // sum over boundary contacts of f_z z at the contact point
  double residual_moment = 0;   // sum over grains of z (f_z total), nothing at rest
  double boundary_moment_y = 0; // sum over boundary contacts of f_y y at the contact point
  double residual_moment_y = 0; // sum over grains of y f_y
  std::vector<WallLoad> loads;  // of the last step
};

std::vector<PourAtRest> pour_at_rest(bool rough_bottom) {
  Scene s = hscell::dem::testing::small_pour(160, 80, 3);
  s.cell.w = 4.0;
  s.pour.rough_bottom = rough_bottom;
  resolve_defaults(s);
  validate_scene(s);
  World world = make_world(s);
  world.record_wall_contacts(true);
  PourProtocol pour(s);
  std::atomic<bool> stop{false};
  hscell::Progress quiet(hscell::Progress::Mode::quiet);
  std::vector<PourAtRest> at_rest;
  pour.run(world, stop, [&](const BatchRecord& r, const World& w) {
    PourAtRest x;
    x.rec = r;
    x.w = s.cell.w;
    StressFieldSpec spec;
    spec.thickness = s.cell.w;
    x.field = stress_field(w, spec);
    const Particles& p = w.particles();
    std::map<std::uint64_t, std::size_t> index;
    for (std::size_t i = 0; i < p.size(); ++i) {
      index[p.id[i] + 1] = i;
      if (p.fixed[i]) continue;
      x.mass += p.mass[i];
      x.weight_moment += p.mass[i] * norm(w.config().gravity) * p.x[i].z;
      x.residual_moment += p.f[i].z * p.x[i].z;
      x.residual_moment_y += p.f[i].y * p.x[i].y;
    }
    for (const ContactRow& c : contact_list(w)) {
      Vec3 f = c.fn + c.ft, a = c.x1, b = c.x2;  // f on id1; b: id2's centre or the wall's point
      bool boundary = c.wall != 0;
      if (c.wall == 0) {
        const bool f1 = p.fixed[index.at(c.id1)], f2 = p.fixed[index.at(c.id2)];
        if (f1 && f2) continue;
        if (f1 || f2) {  // the rough bottom: from the moving grain's centre to the contact point
          boundary = true;
          if (f1) f = -f, a = c.x2;
          b = c.point;
        }
      } else if (p.fixed[index.at(c.id1)]) {
        continue;
      }
      const Vec3 r = a - b;
      x.virial.xx += f.x * r.x, x.virial.yy += f.y * r.y, x.virial.zz += f.z * r.z;
      x.virial.xz += 0.5 * (f.x * r.z + f.z * r.x);
      if (boundary) x.boundary_moment += f.z * b.z;
      if (boundary) x.boundary_moment_y += f.y * b.y;
    }
    x.loads = w.wall_loads();
    at_rest.push_back(std::move(x));
  }, quiet);
  return at_rest;
}

const std::vector<PourAtRest>& small_pour_at_rest() {
  static const std::vector<PourAtRest> out = pour_at_rest(true);
  return out;
}

}  // namespace

TEST(StressField, APourAtRestIntegratesToItsMassVirialAndWallLoads) {
  const auto& batches = small_pour_at_rest();
  ASSERT_EQ(batches.size(), 2u);
  for (const PourAtRest& b : batches) {
    SCOPED_TRACE("batch " + std::to_string(b.rec.batch));
    ASSERT_TRUE(b.rec.at_rest);
    const StressField& g = b.field;
    // Mass: N m.
    EXPECT_NEAR(grid_integral(g, g.mass) * b.w, b.mass, 1e-12 * b.mass);
    EXPECT_NEAR(b.mass, static_cast<double>(b.rec.N) * 1.0, 1e-9);
    // The contact stress: the virial, contact by contact.
    const SymTensor c = grid_integral(g, g.contact, b.w);
    const double scale = b.virial.zz;
    EXPECT_NEAR(c.zz, b.virial.zz, 1e-9 * scale);
    EXPECT_NEAR(c.xx, b.virial.xx, 1e-9 * scale);
    EXPECT_NEAR(c.yy, b.virial.yy, 1e-9 * scale);
    EXPECT_NEAR(c.xz, b.virial.xz, 1e-9 * scale);
    // The bottom's load is F_b of batches.csv (on the rough bottom: the moving grains' push on
    // the fixed ones at the last step of the window), the spacer's and the side walls' the
    // loads of that step.
    EXPECT_NEAR(grid_integral(g, g.bottom_fz) * b.w, b.rec.forces.F_b, 1e-9 * b.rec.forces.F_b);
    const double Fs = b.loads[kSpacer].normal.x, Fv = 0.5 * (b.loads[kFront].normal.y - b.loads[kRear].normal.y);
    EXPECT_NEAR(grid_integral(g, g.spacer_fx) * b.w, Fs, 1e-9 * b.rec.forces.F_b);
    EXPECT_NEAR(grid_integral(g, g.side_normal), Fv, 1e-9 * b.rec.forces.F_b);
    const double friction = 0.5 * (b.loads[kFront].tangential.z + b.loads[kRear].tangential.z);
    EXPECT_NEAR(grid_integral(g, g.side_shear_z), friction, 1e-9 * b.rec.forces.F_b);
    // (F_v and F_s of batches.csv are averages over the measuring window; at this rest the
    // last step's differ from them by up to 5e-3: the fields are of one state, the last.)
    // Vertical momentum balance in its virial form: each grain at rest carries its weight, so
    // int sigma_zz w dA = |g| sum m z - sum over the boundary contacts of f_z z (the bottom's,
    // F_b, at the rough layer's contact points, and the walls' friction), exactly up to
    // sum z f_z (f the grains' total force, gravity in), which rest makes small: 3e-3 of it
    // at pour.settle_ke's rest here.
    const double balance = b.weight_moment - b.boundary_moment;
    EXPECT_NEAR(c.zz, balance + b.residual_moment, 1e-9 * balance);
    EXPECT_NEAR(c.zz + grid_integral(g, g.flux, b.w).zz, balance, 1e-2 * balance) << "residual " << b.residual_moment;
    // Across the thickness the same balance holds: of the side walls the front (y = 0) adds
    // nothing, the rear (y = w) its force times w; the rough bottom's bumps push along y too
    // (their moment is of the rear wall's size: int sigma_yy dA is not F_v, the side_normal
    // map is).
    const double rear = -b.loads[kRear].normal.y;
    EXPECT_NEAR(c.yy, -b.boundary_moment_y + b.residual_moment_y, 1e-9 * b.w * rear);
  }
}

TEST(StressField, APourAtRestHasCompressionAndRatiosOnlyWhereItIsLoaded) {
  const PourAtRest& b = small_pour_at_rest().back();
  const StressField& g = b.field;
  std::size_t loaded = 0, with_ratio = 0;
  double deepest = 0;
  for (std::size_t n = 0; n < g.size(); ++n) {
    const SymTensor s = g.stress(n);
    deepest = std::max(deepest, s.zz);
    const bool meaningful = s.zz > 0 && s.zz >= g.mass[n] * g.gravity * g.ratio_depth;
    EXPECT_EQ(std::isnan(g.ratio_xx_zz(n)), !meaningful);
    EXPECT_EQ(std::isnan(g.ratio_yy_zz(n)), !meaningful);
    if (g.mass[n] > 0.1) ++loaded;
    if (meaningful && g.mass[n] > 0) {
      ++with_ratio;
      EXPECT_GT(g.ratio_xx_zz(n), 0.0);
      EXPECT_LT(g.ratio_xx_zz(n), 5.0);
    }
  }
  // The deepest vertical stress is near the weight of the pile's height over one column:
  // H rho g, rho about 0.6 of the grains' 6/pi.
  EXPECT_GT(deepest, 0.3 * b.rec.shape.H * 0.6 * 6.0 / kPi);
  EXPECT_LT(deepest, 2.0 * b.rec.shape.H * 0.6 * 6.0 / kPi);
  EXPECT_GT(with_ratio, loaded / 4);
}

TEST(StressField, OnAFlatPlateTheBottomsLoadIsThePlatesContacts) {
  // No fixed grains: the plate's contacts (a wall's record) are the bottom's, and their sum is
  // the plate's force of the last step (batches.csv's F_b is the window's mean of it).
  const auto batches = pour_at_rest(false);
  ASSERT_FALSE(batches.empty());
  for (const PourAtRest& b : batches) {
    SCOPED_TRACE("batch " + std::to_string(b.rec.batch));
    const StressField& g = b.field;
    const double Fb = b.loads[kBottom].normal.z;
    EXPECT_GT(Fb, 0.5 * b.mass);
    EXPECT_NEAR(grid_integral(g, g.bottom_fz) * b.w, Fb, 1e-9 * Fb);
    EXPECT_NEAR(grid_integral(g, g.mass) * b.w, b.mass, 1e-12 * b.mass);
    const SymTensor c = grid_integral(g, g.contact, b.w);
    EXPECT_NEAR(c.zz, b.virial.zz, 1e-9 * b.virial.zz);
    EXPECT_NEAR(c.xz, b.virial.xz, 1e-9 * b.virial.zz);
    EXPECT_NEAR(c.zz, b.weight_moment - b.boundary_moment + b.residual_moment, 1e-9 * b.virial.zz);
  }
}
