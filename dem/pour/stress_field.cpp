#include "dem/pour/stress_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace hscell::dem {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A grid this large is a state gone wrong (a grain flown far off), not a pile to map.
constexpr std::size_t kMaxNodes = 50'000'000;
// Steps along a branch, in widths: the midpoint rule's error on the kernel's line integral is
// then below 1e-3 of its value, and the grid sums stay exact (each sub-point is normalised).
constexpr double kBranchStep = 0.125;

enum class Role { none, bottom, side, spacer };

// A contact as the fields see it: force f on the grain at a, spread from a to b.
struct Segment {
  Vec3 a, b, f;
  Role role = Role::none;  // whose load it is (the walls', the rough bottom's)
  double side_normal = 0;  // at a side wall: its normal force, positive pushing into the grains
};

// The grid's kernel: node weights of a point, normalised on the grid (stress_field.hpp).
class Kernel {
 public:
  Kernel(const StressField& g, const StressFieldSpec& spec)
      : g_(g), reach_(spec.cutoff * spec.width), inv2w2_(0.5 / (spec.width * spec.width)) {}

  // Calls add(node, weight) for each node within the cutoff of (x, z), the weights summing to
  // share / h^2.
  template <class Add>
  void spread(double x, double z, double share, Add&& add) {
    const double h = g_.spacing;
    const auto lo = [&](double v, double o) { return std::max(0.0, std::ceil((v - reach_ - o) / h)); };
    const auto hi = [&](double v, double o, std::size_t n) {
      return std::min(static_cast<double>(n) - 1.0, std::floor((v + reach_ - o) / h));
    };
    const double i0 = lo(x, g_.x0), i1 = hi(x, g_.x0, g_.nx), k0 = lo(z, g_.z0), k1 = hi(z, g_.z0, g_.nz);
    node_.clear(), weight_.clear();
    double sum = 0;
    for (double k = k0; k <= k1; ++k)
      for (double i = i0; i <= i1; ++i) {
        const double dx = g_.x0 + i * h - x, dz = g_.z0 + k * h - z, d2 = dx * dx + dz * dz;
        if (d2 > reach_ * reach_) continue;
        const double e = std::exp(-d2 * inv2w2_);
        node_.push_back(static_cast<std::size_t>(k) * g_.nx + static_cast<std::size_t>(i));
        weight_.push_back(e);
        sum += e;
      }
    if (!(sum > 0)) return;
    const double scale = share / (sum * h * h);
    for (std::size_t m = 0; m < node_.size(); ++m) add(node_[m], weight_[m] * scale);
  }

 private:
  const StressField& g_;
  double reach_, inv2w2_;
  std::vector<std::size_t> node_;
  std::vector<double> weight_;
};

bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void add_outer(SymTensor& t, Vec3 f, Vec3 b, double s) {
  t.xx += s * f.x * b.x;
  t.yy += s * f.y * b.y;
  t.zz += s * f.z * b.z;
  t.xy += s * 0.5 * (f.x * b.y + f.y * b.x);
  t.xz += s * 0.5 * (f.x * b.z + f.z * b.x);
  t.yz += s * 0.5 * (f.y * b.z + f.z * b.y);
}

Role role_of(int wall, const StressFieldSpec& spec) {
  if (wall == spec.bottom) return Role::bottom;
  if (wall == spec.front || wall == spec.rear) return Role::side;
  if (wall == spec.spacer) return Role::spacer;
  return Role::none;
}

std::vector<Segment> segments(const World& world, const StressFieldSpec& spec) {
  const Particles& p = world.particles();
  const NeighborList& nl = world.neighbors();
  const auto& force = world.pair_forces().force;
  std::vector<Segment> out;
  for (std::size_t k = 0; k < nl.pairs() && k < force.size(); ++k) {
    if (!nl.touching()[k]) continue;
    std::size_t i = nl.owner()[k], j = nl.partner()[k];
    Vec3 f = force[k];  // on i
    if (p.fixed[i] && p.fixed[j]) continue;
    if (!p.fixed[i] && !p.fixed[j]) {
      out.push_back({p.x[i], p.x[j], f});
      continue;
    }
    if (p.fixed[i]) std::swap(i, j), f = -f;
    // Against the rough bottom: to the middle of the overlap, as contact_list.hpp places it.
    const Vec3 del = p.x[i] - p.x[j];
    const double d = norm(del);
    const double overlap = p.radius[i] + p.radius[j] - d;
    out.push_back({p.x[i], p.x[i] - del * ((p.radius[i] - 0.5 * overlap) / d), f, Role::bottom});
  }
  const WallCandidates& cand = world.wall_candidates();
  if (!cand.recording) throw std::logic_error("stress_field: wall contacts are not recorded (World::record_wall_contacts)");
  for (std::size_t k = 0; k < world.walls().size() && k < cand.record.size(); ++k) {
    const Wall& wall = world.walls()[k];
    const Role role = role_of(static_cast<int>(k), spec);
    for (std::size_t m = 0; m < cand.record[k].size(); ++m) {
      const WallCandidates::Kept& c = cand.record[k][m];
      const std::size_t i = cand.of_wall[k][m];
      if (!c.touching || p.fixed[i]) continue;
      const Vec3 point = wall.foot(p.x[i], wall.gap(p.x[i]));
      out.push_back({p.x[i], point, c.normal + c.tangential, role, dot(c.normal, wall.normal)});
    }
  }
  return out;
}

}  // namespace

Vec3 StressField::velocity(std::size_t n) const {
  if (!(mass[n] > 0)) return {kNaN, kNaN, kNaN};
  return momentum[n] * (1.0 / mass[n]);
}

SymTensor StressField::kinetic(std::size_t n) const {
  SymTensor t = flux[n];
  if (mass[n] > 0) add_outer(t, momentum[n], momentum[n], -1.0 / mass[n]);
  return t;
}

SymTensor StressField::stress(std::size_t n) const {
  const SymTensor k = kinetic(n), &c = contact[n];
  return {c.xx + k.xx, c.yy + k.yy, c.zz + k.zz, c.xy + k.xy, c.xz + k.xz, c.yz + k.yz};
}

double StressField::ratio_yy_zz(std::size_t n) const {
  const SymTensor s = stress(n);
  return s.zz > 0 && s.zz >= mass[n] * gravity * ratio_depth ? s.yy / s.zz : kNaN;
}

double StressField::ratio_xx_zz(std::size_t n) const {
  const SymTensor s = stress(n);
  return s.zz > 0 && s.zz >= mass[n] * gravity * ratio_depth ? s.xx / s.zz : kNaN;
}

StressField stress_field(const World& world, const StressFieldSpec& spec) {
  if (!(spec.spacing > 0) || !(spec.width > 0) || !(spec.cutoff > 0) || !(spec.thickness > 0))
    throw std::invalid_argument("stress_field: spacing, width, cutoff and thickness must be positive");
  const Particles& p = world.particles();
  const std::vector<Segment> contacts = segments(world, spec);
  StressField g;
  g.spacing = spec.spacing;
  g.gravity = norm(world.config().gravity);
  g.ratio_depth = spec.ratio_depth;

  // The grid: every point a kernel is centred on, plus the cutoff, on multiples of h.
  double xmin = INFINITY, xmax = -INFINITY, zmin = INFINITY, zmax = -INFINITY;
  auto cover = [&](Vec3 r) {
    if (!finite(r)) return;
    xmin = std::min(xmin, r.x), xmax = std::max(xmax, r.x), zmin = std::min(zmin, r.z), zmax = std::max(zmax, r.z);
  };
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.fixed[i]) cover(p.x[i]);
  for (const Segment& c : contacts) cover(c.a), cover(c.b);
  if (!(xmin <= xmax)) return g;
  const double reach = spec.cutoff * spec.width, h = spec.spacing;
  const double i0 = std::floor((xmin - reach) / h), i1 = std::ceil((xmax + reach) / h);
  const double k0 = std::floor((zmin - reach) / h), k1 = std::ceil((zmax + reach) / h);
  if ((i1 - i0 + 1) * (k1 - k0 + 1) > static_cast<double>(kMaxNodes))
    throw std::runtime_error("stress_field: the grid would have " + std::to_string((i1 - i0 + 1) * (k1 - k0 + 1)) +
                             " nodes (grains spread over x " + std::to_string(xmin) + " to " + std::to_string(xmax) +
                             ", z " + std::to_string(zmin) + " to " + std::to_string(zmax) + ")");
  g.x0 = i0 * h, g.z0 = k0 * h;
  g.nx = static_cast<std::size_t>(i1 - i0) + 1, g.nz = static_cast<std::size_t>(k1 - k0) + 1;
  const std::size_t n = g.size();
  g.number.assign(n, 0.0), g.mass.assign(n, 0.0), g.momentum.assign(n, Vec3{});
  g.flux.assign(n, SymTensor{}), g.contact.assign(n, SymTensor{});
  g.side_normal.assign(n, 0.0), g.side_shear_z.assign(n, 0.0), g.bottom_fz.assign(n, 0.0), g.spacer_fx.assign(n, 0.0);

  const double per_w = 1.0 / spec.thickness;
  Kernel kernel(g, spec);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.fixed[i] || !finite(p.x[i]) || !finite(p.v[i])) continue;
    const double m = p.mass[i];
    const Vec3 v = p.v[i];
    kernel.spread(p.x[i].x, p.x[i].z, per_w, [&](std::size_t a, double wt) {
      g.number[a] += wt;
      g.mass[a] += m * wt;
      g.momentum[a] += v * (m * wt);
      add_outer(g.flux[a], v, v, m * wt);
    });
  }
  for (const Segment& c : contacts) {
    if (!finite(c.a) || !finite(c.b) || !finite(c.f)) continue;
    const Vec3 branch = c.a - c.b;
    const int steps = std::max(1, static_cast<int>(std::ceil(norm(branch) / (kBranchStep * spec.width))));
    for (int s = 0; s < steps; ++s) {
      const Vec3 r = c.b + branch * ((s + 0.5) / steps);
      kernel.spread(r.x, r.z, per_w / steps, [&](std::size_t a, double wt) { add_outer(g.contact[a], c.f, branch, wt); });
    }
    // The wall's own load, at the contact point.
    if (c.role == Role::bottom) kernel.spread(c.b.x, c.b.z, per_w * c.f.z, [&](std::size_t a, double wt) { g.bottom_fz[a] += wt; });
    if (c.role == Role::spacer) kernel.spread(c.b.x, c.b.z, per_w * c.f.x, [&](std::size_t a, double wt) { g.spacer_fx[a] += wt; });
    if (c.role == Role::side)
      kernel.spread(c.b.x, c.b.z, 0.5, [&](std::size_t a, double wt) {
        g.side_normal[a] += c.side_normal * wt;
        g.side_shear_z[a] += c.f.z * wt;
      });
  }
  return g;
}

}  // namespace hscell::dem
