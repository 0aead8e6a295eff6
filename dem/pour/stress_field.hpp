#pragma once
// Coarse-grained fields over the cell's x-z plane, averaged over its thickness y in [0, w], as
// MercuryCG defines them (Goldhirsch, Granular Matter 12, 2010; Weinhart et al., Granular
// Matter 14, 2012) with a Gaussian kernel phi(x, z) of standard deviation `width` in x-z, cut
// off at `cutoff` widths from its centre (a disc, as MercuryCG's cut Gaussian):
//   number n(r)  = 1/w sum_i phi(r - r_i)             density rho(r) = 1/w sum_i m_i phi(r - r_i)
//   momentum p   = 1/w sum_i m_i v_i phi(r - r_i)     velocity V = p / rho
//   kinetic sigma^k = 1/w sum_i m_i v_i v_i phi(r - r_i) - rho V V
//   contact sigma^c = 1/w sum_c f_c (a_c - b_c) int_0^1 phi(r - b_c - s (a_c - b_c)) ds
// A contact's force f_c acts on the grain at a_c; between two grains b_c is the other centre, so
// the product is spread along the line between the centres (MercuryCG's line integral); at a
// wall b_c is the contact point, from the grain's centre to it. Compression is positive, and the
// contact part is symmetrised (its antisymmetric part is the grains' net torque, nothing at rest).
// The rough bottom's fixed grains are the bottom, not grains: they carry no density, and a
// moving grain's contact with one is spread from its centre to the contact point (the middle of
// the overlap), like a contact with the plate. So the fields are those of the poured grains.
//
// Normalisation: the kernel of each point is normalised on the grid (its node weights sum to
// 1/h^2), so the grid sums times h^2 w are the totals exactly: the mass N m, the contact virial
// sum_c f_c (x) (a_c - b_c), each wall's load. With h = width the grid sum of the cut Gaussian
// differs from its integral by a few 1e-3 (the cut's jump, exp(-4.5), seen by a coarse grid);
// normalising on the grid moves that difference into the field's values, not its totals.
// The grid covers every grain and contact point plus the cutoff, so no kernel is cut by it.
#include <cstddef>
#include <vector>

#include "dem/world.hpp"

namespace hscell::dem {

struct StressFieldSpec {
  double thickness = 6.0;    // the cell's w: the fields are y-averages over [0, w]
  double spacing = 1.0;      // grid step h in x and z (nodes at multiples of h)
  double width = 1.0;        // the Gaussian's standard deviation
  double cutoff = 3.0;       // in widths
  double ratio_depth = 1.0;  // ratios only where sigma_zz >= rho |g| ratio_depth (below that, nan)
  // Which of World::walls() are the cell's (-1: none); the cell's order is scene_world.hpp's.
  int bottom = 0, front = 1, rear = 2, spacer = 3;
};

struct SymTensor {
  double xx = 0, yy = 0, zz = 0, xy = 0, xz = 0, yz = 0;
};

struct StressField {
  double x0 = 0, z0 = 0, spacing = 1;  // node (i, k) at (x0 + i h, z0 + k h), index k nx + i
  std::size_t nx = 0, nz = 0;
  double gravity = 0;      // |g|, for the ratios' threshold
  double ratio_depth = 1;  // StressFieldSpec's
  std::vector<double> number, mass;       // per d^3
  std::vector<Vec3> momentum;             // per d^3
  std::vector<SymTensor> flux, contact;   // sum m v v phi / w, and sigma^c
  // Wall loads as maps over x-z. The side walls' (front and rear, their mean): normal stress and
  // vertical friction per wall area, so that their integral over x-z is the wall's force. The
  // bottom's vertical and the spacer's horizontal force per volume (y-averaged as the rest),
  // whose integral over x-z times w is F_b and F_s.
  std::vector<double> side_normal, side_shear_z, bottom_fz, spacer_fx;

  std::size_t size() const { return nx * nz; }
  double x(std::size_t n) const { return x0 + static_cast<double>(n % nx) * spacing; }
  double z(std::size_t n) const { return z0 + static_cast<double>(n / nx) * spacing; }
  Vec3 velocity(std::size_t n) const;      // nan where no grain reaches
  SymTensor kinetic(std::size_t n) const;  // flux - rho V V
  SymTensor stress(std::size_t n) const;   // contact + kinetic
  // sigma_yy / sigma_zz and sigma_xx / sigma_zz, nan where sigma_zz < rho |g| ratio_depth.
  double ratio_yy_zz(std::size_t n) const;
  double ratio_xx_zz(std::size_t n) const;
};

// The fields of the world's current state, from the forces its last step computed: the pair
// force buffer and the walls' record (World::record_wall_contacts must have been on for that
// step; a logic_error otherwise). Reads only.
StressField stress_field(const World& w, const StressFieldSpec& spec);

}  // namespace hscell::dem
