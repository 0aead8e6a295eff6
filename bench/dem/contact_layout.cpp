// What the frictional step's pair forces and their gather cost in other layouts, on the contacts
// of the plain 10 003-grain pile, one thread (bench/README.md, "Where the time goes, and the
// floor"):
//   BM_StepLayout/layout:0  the engine's kernel (select_pair_kernel and gather_pair_forces).
//                           Before the kept contacts (dem/kept_contacts.hpp) it stored each
//                           contact's history, force and torque by pair and staged 17 values per
//                           contact; now it keeps history and constants by contact (as layout 5)
//                           and the outputs by pair, the partner's side gathered over every pair;
//   BM_StepLayout/layout:M  a prototype of a persistent contact list in structure of arrays: each
//                           contact's two grains by contact, and of three pieces those in the mask
//                           M (1 to 7): 1 the history by contact, read and written by the lanes in
//                           place (else staged from and written to the pair's); 2 the force and
//                           torque by contact, the partner's side gathered over the contacts only
//                           (else written by pair and gathered over every pair); 4 r_i, r_j and
//                           m_eff by contact (else staged from the grains). The same contact test
//                           first (a pass over the pairs, and a look at whether the contacts are
//                           the last step's); what keeping the list costs when they are not is not
//                           in it.
//   BM_StepLayout/layout:8  the prototype with none of the three pieces: only each contact's two
//                           grains by contact, the rest staged and written as today's.
// Before timing, one step of a layout and one of today's kernel from the same state must give the
// same forces, torques and histories bit for bit, or the benchmark fails.
//   BM_ContactChanges       how often the contacts change as the pile is stepped.
//   BM_Staging/gathers:0|1  staging a contact's 12 values (the kinematic differences, r_i, r_j,
//                           m_eff) by scalar loads, as today, or by AVX-512 gathers.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <optional>
#include <omp.h>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#include "dem/forces.hpp"
#include "pile_world.hpp"

using namespace hscell;
using dem::Vec3;

namespace {

struct Pile {
  dem::World world;
  std::vector<std::uint32_t> contacts;  // the touching pairs, in pair order
};

const Pile* plain_pile() {
  static const std::optional<Pile> pile = []() -> std::optional<Pile> {
    std::optional<dem::World> w = bench::load_pile(10000, 0.3, bench::PileKind::plain);
    if (!w) return std::nullopt;
    for (int s = 0; s < 20; ++s) w->step();  // the histories of a pile being stepped
    std::vector<std::uint32_t> c;
    const auto& touching = w->neighbors().touching();
    for (std::uint32_t k = 0; k < touching.size(); ++k)
      if (touching[k]) c.push_back(k);
    return Pile{std::move(*w), std::move(c)};
  }();
  return pile ? &*pile : nullptr;
}

// The persistent list: each contact's particles, constants, history and outputs by contact, and
// for each particle the contacts in which it is the partner (in contact order).
struct ContactList {
  std::vector<std::uint32_t> pair, i, j;
  std::vector<double> ri, rj, meff, ux, uy, uz, fx, fy, fz, tx, ty, tz;
  std::vector<std::uint32_t> rstart, rc;
  std::vector<std::uint32_t> found;  // the contact test's output
  // The layouts that keep a piece by pair: the history, force and torque of every pair.
  std::vector<Vec3> hist_pair, fpair, tpair;
  std::vector<std::uint8_t> touch;  // the shell list's: whether each of its pairs touches
};

// The list of `pairs` (by default the pile's contacts), their histories the pile's.
ContactList make_contact_list(const Pile& pile, const std::vector<std::uint32_t>* pairs = nullptr) {
  const dem::Particles& p = pile.world.particles();
  const dem::NeighborList& nl = pile.world.neighbors();
  ContactList cl;
  cl.pair = pairs ? *pairs : pile.contacts;
  const std::size_t nc = cl.pair.size(), n = p.size();
  for (auto* a : {&cl.ri, &cl.rj, &cl.meff, &cl.ux, &cl.uy, &cl.uz, &cl.fx, &cl.fy, &cl.fz, &cl.tx, &cl.ty, &cl.tz})
    a->assign(nc, 0.0);
  cl.i.resize(nc);
  cl.j.resize(nc);
  cl.rstart.assign(n + 1, 0);
  for (std::size_t c = 0; c < nc; ++c) {
    const std::uint32_t k = cl.pair[c], i = nl.owner()[k], j = nl.partner()[k];
    cl.i[c] = i, cl.j[c] = j;
    cl.ri[c] = p.radius[i], cl.rj[c] = p.radius[j];
    const double mi = p.mass[i], mj = p.mass[j];
    cl.meff[c] = p.fixed[i] ? mj : p.fixed[j] ? mi : mi * mj / (mi + mj);
    const Vec3 u = nl.history()[k];
    cl.ux[c] = u.x, cl.uy[c] = u.y, cl.uz[c] = u.z;
    ++cl.rstart[j + 1];
  }
  for (std::size_t a = 0; a < n; ++a) cl.rstart[a + 1] += cl.rstart[a];
  cl.rc.resize(nc);
  std::vector<std::uint32_t> at(cl.rstart.begin(), cl.rstart.end() - 1);
  for (std::uint32_t c = 0; c < nc; ++c) cl.rc[at[cl.j[c]]++] = c;
  cl.found.resize(nl.pairs());
  cl.touch.assign(nc, 0);
  cl.hist_pair = nl.history();
  cl.fpair.assign(nl.pairs(), Vec3{});
  cl.tpair.assign(nl.pairs(), Vec3{});
  return cl;
}

// The three pieces of the persistent list, each of which a layout may take (a bit mask): the
// history read and written by contact (else by pair, staged), the forces and torques written by
// contact and the partner's side gathered over the contacts (else written by pair and gathered
// over every pair), and r_i, r_j, m_eff kept by contact (else staged from the particles).
enum Piece : int { kHistory = 1, kOutputs = 2, kConstants = 4, kAll = 7 };

// One frictional step's pair forces: the contact test, the law over the contacts, the owner's
// sums, then the partner's side and gravity, as the engine's pair kernel and gather.
template <class E, int Pieces>
bool step_on_contacts(dem::Particles& p, const dem::NeighborList& nl, const dem::ContactParams& prm, double dt, Vec3 g,
                      ContactList& cl, dem::ContactBlock& blk) {
  constexpr bool by_contact_history = Pieces & kHistory, by_contact_outputs = Pieces & kOutputs,
                 by_contact_constants = Pieces & kConstants;
  const Vec3* x = p.x.data();
  const Vec3* v = p.v.data();
  const Vec3* w = p.omega.data();
  const double* rad = p.radius.data();
  const double* mass = p.mass.data();
  const std::uint8_t* fixed = p.fixed.data();
  Vec3* f = p.f.data();
  Vec3* t = p.torque.data();
  const std::uint32_t* partner = nl.partner().data();
  std::uint32_t* found = cl.found.data();
  Vec3* hist = cl.hist_pair.data();
  Vec3* fpair = cl.fpair.data();
  Vec3* tpair = cl.tpair.data();
  const std::size_t n = p.size();
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 xi = x[i];
    const double ri = rad[i];
    f[i] = {};
    t[i] = {};
    for (std::uint32_t k = nl.begin(i); k < nl.end(i); ++k) {
      const std::uint32_t j = partner[k];
      const double dx = xi.x - x[j].x, dy = xi.y - x[j].y, dz = xi.z - x[j].z;
      const double radsum = ri + rad[j];
      found[count] = k;
      count += dx * dx + dy * dy + dz * dz < radsum * radsum;
    }
  }
  const std::size_t nc = cl.pair.size();
  bool same = count == nc;
  for (std::size_t c = 0; c < std::min(count, nc); ++c) same &= found[c] == cl.pair[c];
  for (std::size_t b0 = 0; b0 < nc; b0 += dem::ContactBlock::kSize) {
    const std::size_t nb = std::min(dem::ContactBlock::kSize, nc - b0);
    const std::uint32_t* ci = cl.i.data() + b0;
    const std::uint32_t* cj = cl.j.data() + b0;
    const std::uint32_t* ck = cl.pair.data() + b0;
    const double* cri = by_contact_constants ? cl.ri.data() + b0 : blk.ri;
    const double* crj = by_contact_constants ? cl.rj.data() + b0 : blk.rj;
    const double* meff = by_contact_constants ? cl.meff.data() + b0 : blk.meff;
    double* ux = by_contact_history ? cl.ux.data() + b0 : blk.ux;
    double* uy = by_contact_history ? cl.uy.data() + b0 : blk.uy;
    double* uz = by_contact_history ? cl.uz.data() + b0 : blk.uz;
    double* fx = by_contact_outputs ? cl.fx.data() + b0 : blk.fx;
    double* fy = by_contact_outputs ? cl.fy.data() + b0 : blk.fy;
    double* fz = by_contact_outputs ? cl.fz.data() + b0 : blk.fz;
    double* tx = by_contact_outputs ? cl.tx.data() + b0 : blk.tx;
    double* ty = by_contact_outputs ? cl.ty.data() + b0 : blk.ty;
    double* tz = by_contact_outputs ? cl.tz.data() + b0 : blk.tz;
    for (std::size_t m = 0; m < nb; ++m) {
      const std::uint32_t i = ci[m], j = cj[m];
      if constexpr (!by_contact_constants) {
        blk.ri[m] = rad[i];
        blk.rj[m] = rad[j];
        const double mi = mass[i], mj = mass[j];
        blk.meff[m] = fixed[i] ? mj : fixed[j] ? mi : mi * mj / (mi + mj);
      }
      blk.stage_kinematics(m, x[i], x[j], v[i], v[j], w[i], w[j], cri[m], crj[m]);
      if constexpr (!by_contact_history) {
        const Vec3 u = hist[ck[m]];
        blk.ux[m] = u.x, blk.uy[m] = u.y, blk.uz[m] = u.z;
      }
    }
#pragma omp simd
    for (std::size_t m = 0; m < nb; ++m) {
      const double rsq = blk.dx[m] * blk.dx[m] + blk.dy[m] * blk.dy[m] + blk.dz[m] * blk.dz[m];
      const double radsum = cri[m] + crj[m];
      E::advance_lane(prm, dt, blk.dx[m], blk.dy[m], blk.dz[m], rsq, radsum, cri[m] * crj[m] / radsum, blk.vx[m],
                      blk.vy[m], blk.vz[m], blk.wx[m], blk.wy[m], blk.wz[m], meff[m], ux[m], uy[m], uz[m], fx[m], fy[m],
                      fz[m], tx[m], ty[m], tz[m]);
    }
    for (std::size_t m = 0; m < nb; ++m) {
      const std::uint32_t i = ci[m];
      if constexpr (!by_contact_history) hist[ck[m]] = {ux[m], uy[m], uz[m]};
      if constexpr (!by_contact_outputs) fpair[ck[m]] = {fx[m], fy[m], fz[m]}, tpair[ck[m]] = {tx[m], ty[m], tz[m]};
      f[i] += Vec3{fx[m], fy[m], fz[m]};
      t[i] += Vec3{tx[m], ty[m], tz[m]};
    }
  }
  const std::uint32_t* rpair = nl.rpair().data();
  for (std::size_t j = 0; j < n; ++j) {
    Vec3 fj = f[j], tj = t[j];
    if constexpr (by_contact_outputs) {
      for (std::uint32_t r = cl.rstart[j]; r < cl.rstart[j + 1]; ++r) {
        const std::uint32_t c = cl.rc[r];
        fj -= Vec3{cl.fx[c], cl.fy[c], cl.fz[c]};
        tj += Vec3{cl.tx[c], cl.ty[c], cl.tz[c]};
      }
    } else {
      for (std::uint32_t r = nl.rbegin(j); r < nl.rend(j); ++r) {
        fj -= fpair[rpair[r]];
        tj += tpair[rpair[r]];
      }
    }
    f[j] = fj;
    t[j] = tj * (-rad[j]);
    if (!fixed[j]) f[j] += g * mass[j];
  }
  return same;
}

using StepOnContacts = bool (*)(dem::Particles&, const dem::NeighborList&, const dem::ContactParams&, double, Vec3,
                                ContactList&, dem::ContactBlock&);
// The step of the prototype with the pieces of mask `pieces` (0 to 7).
StepOnContacts step_of(int pieces) {
  static constexpr StepOnContacts steps[] = {step_on_contacts<dem::Hooke, 0>,
                                             step_on_contacts<dem::Hooke, 1>,
                                             step_on_contacts<dem::Hooke, 2>,
                                             step_on_contacts<dem::Hooke, 3>,
                                             step_on_contacts<dem::Hooke, 4>,
                                             step_on_contacts<dem::Hooke, 5>,
                                             step_on_contacts<dem::Hooke, 6>,
                                             step_on_contacts<dem::Hooke, 7>};
  return steps[pieces];
}

// A contact's history after a step of layout `pieces`.
Vec3 history_of(const ContactList& cl, int pieces, std::size_t c) {
  if (pieces & kHistory) return {cl.ux[c], cl.uy[c], cl.uz[c]};
  return cl.hist_pair[cl.pair[c]];
}

// The pairs of the pile's list closer than their radii and `shell`.
std::vector<std::uint32_t> shell_pairs(const Pile& pile, double shell) {
  const dem::Particles& p = pile.world.particles();
  const dem::NeighborList& nl = pile.world.neighbors();
  std::vector<std::uint32_t> out;
  for (std::uint32_t k = 0; k < nl.pairs(); ++k) {
    const std::uint32_t i = nl.owner()[k], j = nl.partner()[k];
    if (norm(p.x[i] - p.x[j]) < p.radius[i] + p.radius[j] + shell) out.push_back(k);
  }
  return out;
}

// One frictional step on a shell list: every pair within a shell of touching, kept until a grain
// has moved half the shell, with no contact test; the lanes compute each pair and keep, by a
// blend, the force and history of those that touch and zero for the others. Everything by
// contact, as layout 7.
template <class E>
void step_on_shell(dem::Particles& p, const dem::ContactParams& prm, double dt, Vec3 g, ContactList& cl,
                   dem::ContactBlock& blk) {
  const Vec3* x = p.x.data();
  const Vec3* v = p.v.data();
  const Vec3* w = p.omega.data();
  const double* rad = p.radius.data();
  Vec3* f = p.f.data();
  Vec3* t = p.torque.data();
  const std::size_t n = p.size(), nc = cl.pair.size();
  for (std::size_t i = 0; i < n; ++i) f[i] = {}, t[i] = {};
  for (std::size_t b0 = 0; b0 < nc; b0 += dem::ContactBlock::kSize) {
    const std::size_t nb = std::min(dem::ContactBlock::kSize, nc - b0);
    const std::uint32_t* ci = cl.i.data() + b0;
    const std::uint32_t* cj = cl.j.data() + b0;
    const double* cri = cl.ri.data() + b0;
    const double* crj = cl.rj.data() + b0;
    for (std::size_t m = 0; m < nb; ++m) {
      const std::uint32_t i = ci[m], j = cj[m];
      blk.stage_kinematics(m, x[i], x[j], v[i], v[j], w[i], w[j], cri[m], crj[m]);
    }
    const double* meff = cl.meff.data() + b0;
    double *ux = cl.ux.data() + b0, *uy = cl.uy.data() + b0, *uz = cl.uz.data() + b0;
    double *fx = cl.fx.data() + b0, *fy = cl.fy.data() + b0, *fz = cl.fz.data() + b0;
    double *tx = cl.tx.data() + b0, *ty = cl.ty.data() + b0, *tz = cl.tz.data() + b0;
    std::uint8_t* touch = cl.touch.data() + b0;
#pragma omp simd
    for (std::size_t m = 0; m < nb; ++m) {
      const double rsq = blk.dx[m] * blk.dx[m] + blk.dy[m] * blk.dy[m] + blk.dz[m] * blk.dz[m];
      const double radsum = cri[m] + crj[m];
      const bool touching = rsq < radsum * radsum;
      double sx = ux[m], sy = uy[m], sz = uz[m], ax, ay, az, bx, by, bz;
      E::advance_lane(prm, dt, blk.dx[m], blk.dy[m], blk.dz[m], rsq, radsum, cri[m] * crj[m] / radsum, blk.vx[m],
                      blk.vy[m], blk.vz[m], blk.wx[m], blk.wy[m], blk.wz[m], meff[m], sx, sy, sz, ax, ay, az, bx, by, bz);
      ux[m] = touching ? sx : 0.0;
      uy[m] = touching ? sy : 0.0;
      uz[m] = touching ? sz : 0.0;
      fx[m] = touching ? ax : 0.0;
      fy[m] = touching ? ay : 0.0;
      fz[m] = touching ? az : 0.0;
      tx[m] = touching ? bx : 0.0;
      ty[m] = touching ? by : 0.0;
      tz[m] = touching ? bz : 0.0;
      touch[m] = touching;
    }
    for (std::size_t m = 0; m < nb; ++m) {
      const std::uint32_t i = ci[m];
      f[i] += Vec3{fx[m], fy[m], fz[m]};
      t[i] += Vec3{tx[m], ty[m], tz[m]};
    }
  }
  for (std::size_t j = 0; j < n; ++j) {
    Vec3 fj = f[j], tj = t[j];
    for (std::uint32_t r = cl.rstart[j]; r < cl.rstart[j + 1]; ++r) {
      const std::uint32_t c = cl.rc[r];
      fj -= Vec3{cl.fx[c], cl.fy[c], cl.fz[c]};
      tj += Vec3{cl.tx[c], cl.ty[c], cl.tz[c]};
    }
    f[j] = fj;
    t[j] = tj * (-rad[j]);
    if (!p.fixed[j]) f[j] += g * p.mass[j];
  }
}

// Today's kernel on a copy of the pile.
struct Engine {
  dem::Particles p;
  dem::NeighborList nl;
  dem::PairForceBuffer buf;
  dem::WorldConfig cfg;
  dem::PairKernel kernel;
  void step() {
    const dem::StepContext ctx{cfg.dt, true, &nl.offsets(), nullptr, nullptr};
    kernel(p, nl, cfg.pair, ctx, buf);
    dem::gather_pair_forces(p, nl, buf, cfg.gravity);
  }
};

Engine make_engine(const Pile& pile) {
  const dem::WorldConfig& cfg = pile.world.config();
  return {pile.world.particles(), pile.world.neighbors(), pile.world.pair_forces(), cfg,
          dem::select_pair_kernel(cfg.model, cfg.pair)};
}

bool same(Vec3 a, Vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

// One step of today's kernel and of layout `pieces` from the pile's state: the same forces,
// torques and histories, bit for bit.
std::string differs(const Pile& pile, int pieces) {
  Engine e = make_engine(pile);
  e.step();
  e.buf.settle(e.nl);  // the kernel's kept contacts into the pair arrays, to be compared
  dem::Particles p = pile.world.particles();
  ContactList cl = make_contact_list(pile);
  auto blk = std::make_unique<dem::ContactBlock>();
  const dem::WorldConfig& cfg = pile.world.config();
  if (!step_of(pieces)(p, pile.world.neighbors(), cfg.pair, cfg.dt, cfg.gravity, cl, *blk))
    return "the contacts found are not the pile's";
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!same(p.f[i], e.p.f[i]) || !same(p.torque[i], e.p.torque[i])) return "force or torque of grain " + std::to_string(i);
  for (std::size_t c = 0; c < cl.pair.size(); ++c)
    if (!same(history_of(cl, pieces, c), e.nl.history()[cl.pair[c]])) return "history of contact " + std::to_string(c);
  return {};
}

void BM_StepLayout(benchmark::State& state) {
  const Pile* pile = plain_pile();
  if (!pile) return state.SkipWithError("no pile: run bench/dem/make_plain_pile.sh 10000");
  if (pile->world.config().model != dem::ContactModel::hooke || pile->world.config().pair.has_rolling())
    return state.SkipWithError("the pile's scene is not Hooke without rolling");
  const int pieces = static_cast<int>(state.range(0));
  if (pieces < 0 || pieces > kAll + 1) return state.SkipWithError("a layout is 0 (today's), a mask 1 to 7, or 8");
  const bool engine = pieces == 0;
  const int mask = pieces & kAll;  // 8: the prototype with none of the pieces
  if (!engine)
    if (const std::string d = differs(*pile, mask); !d.empty()) return state.SkipWithError(("the layouts differ: " + d).c_str());
  const dem::WorldConfig& cfg = pile->world.config();
  Engine e = make_engine(*pile);
  dem::Particles p = pile->world.particles();
  ContactList cl = make_contact_list(*pile);
  auto blk = std::make_unique<dem::ContactBlock>();
  omp_set_num_threads(1);  // the prototype is written for one thread
  for (auto _ : state) {
    if (!engine) benchmark::DoNotOptimize(step_of(mask)(p, e.nl, cfg.pair, cfg.dt, cfg.gravity, cl, *blk));
    else e.step();
  }
  state.counters["ns_per_contact"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * pile->contacts.size(),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["ns_per_particle_step"] = benchmark::Counter(static_cast<double>(state.iterations()) * p.size(),
                                                              benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["contacts_per_grain"] = static_cast<double>(pile->contacts.size()) / p.size();
}

// The shell list of BM_StepLayout's pile, the shell in hundredths of a diameter; checked bit for
// bit against today's kernel first, as the layouts are.
void BM_ShellList(benchmark::State& state) {
  const Pile* pile = plain_pile();
  if (!pile) return state.SkipWithError("no pile: run bench/dem/make_plain_pile.sh 10000");
  if (pile->world.config().model != dem::ContactModel::hooke || pile->world.config().pair.has_rolling())
    return state.SkipWithError("the pile's scene is not Hooke without rolling");
  omp_set_num_threads(1);
  const dem::WorldConfig& cfg = pile->world.config();
  const std::vector<std::uint32_t> shell = shell_pairs(*pile, 0.01 * static_cast<double>(state.range(0)));
  auto blk = std::make_unique<dem::ContactBlock>();
  {
    Engine e = make_engine(*pile);
    e.step();
    e.buf.settle(e.nl);
    dem::Particles p = pile->world.particles();
    ContactList cl = make_contact_list(*pile, &shell);
    step_on_shell<dem::Hooke>(p, cfg.pair, cfg.dt, cfg.gravity, cl, *blk);
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!same(p.f[i], e.p.f[i]) || !same(p.torque[i], e.p.torque[i]))
        return state.SkipWithError(("the shell list differs: force or torque of grain " + std::to_string(i)).c_str());
    for (std::size_t c = 0; c < cl.pair.size(); ++c)
      if (!same({cl.ux[c], cl.uy[c], cl.uz[c]}, e.nl.history()[cl.pair[c]]) || cl.touch[c] != e.nl.touching()[cl.pair[c]])
        return state.SkipWithError(("the shell list differs: history of pair " + std::to_string(cl.pair[c])).c_str());
  }
  dem::Particles p = pile->world.particles();
  ContactList cl = make_contact_list(*pile, &shell);
  for (auto _ : state) step_on_shell<dem::Hooke>(p, cfg.pair, cfg.dt, cfg.gravity, cl, *blk);
  state.counters["ns_per_particle_step"] = benchmark::Counter(static_cast<double>(state.iterations()) * p.size(),
                                                              benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["shell_pairs_per_grain"] = static_cast<double>(shell.size()) / p.size();
}

#if defined(__AVX512F__)
// Eight doubles at base[idx[l]] (the masked form: GCC 12 warns of the plain one's source).
inline __m512d gather(__m256i idx, const double* base) {
  return _mm512_mask_i32gather_pd(_mm512_setzero_pd(), 0xff, idx, base, 8);
}
#endif

void BM_Staging(benchmark::State& state) {
  const Pile* pile = plain_pile();
  if (!pile) return state.SkipWithError("no pile: run bench/dem/make_plain_pile.sh 10000");
  const dem::Particles& p = pile->world.particles();
  const ContactList cl = make_contact_list(*pile);
  auto blk = std::make_unique<dem::ContactBlock>();
  const bool gathers = state.range(0) == 1;
#if !defined(__AVX512F__)
  if (gathers) return state.SkipWithError("built without AVX-512");
#endif
  const std::size_t nc = cl.pair.size();
  const double* x = &p.x[0].x;
  const double* v = &p.v[0].x;
  const double* w = &p.omega[0].x;
  const double* rad = p.radius.data();
  const double* mass = p.mass.data();
  for (auto _ : state) {
    for (std::size_t b0 = 0; b0 < nc; b0 += dem::ContactBlock::kSize) {
      const std::size_t nb = std::min(dem::ContactBlock::kSize, nc - b0);
      const std::uint32_t* ci = cl.i.data() + b0;
      const std::uint32_t* cj = cl.j.data() + b0;
      std::size_t m = 0;
#if defined(__AVX512F__)
      if (gathers) {
        for (; m + 8 <= nb; m += 8) {
          const __m256i vi = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(ci + m));
          const __m256i vj = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(cj + m));
          const __m256i i3 = _mm256_mullo_epi32(vi, _mm256_set1_epi32(3)), j3 = _mm256_mullo_epi32(vj, _mm256_set1_epi32(3));
          const __m512d ri = gather(vi, rad), rj = gather(vj, rad);
          double* d[3] = {blk->dx, blk->dy, blk->dz};
          double* dv[3] = {blk->vx, blk->vy, blk->vz};
          double* dw[3] = {blk->wx, blk->wy, blk->wz};
          for (int c = 0; c < 3; ++c) {
            _mm512_store_pd(d[c] + m, _mm512_sub_pd(gather(i3, x + c), gather(j3, x + c)));
            _mm512_store_pd(dv[c] + m, _mm512_sub_pd(gather(i3, v + c), gather(j3, v + c)));
            _mm512_store_pd(dw[c] + m, _mm512_add_pd(_mm512_mul_pd(gather(i3, w + c), ri),
                                                     _mm512_mul_pd(gather(j3, w + c), rj)));
          }
          _mm512_store_pd(blk->ri + m, ri);
          _mm512_store_pd(blk->rj + m, rj);
          const __m512d mi = gather(vi, mass), mj = gather(vj, mass);
          _mm512_store_pd(blk->meff + m, _mm512_div_pd(_mm512_mul_pd(mi, mj), _mm512_add_pd(mi, mj)));
        }
      }
#endif
      for (; m < nb; ++m) {
        const std::uint32_t i = ci[m], j = cj[m];
        const double ri = rad[i], rj = rad[j];
        blk->dx[m] = p.x[i].x - p.x[j].x;
        blk->dy[m] = p.x[i].y - p.x[j].y;
        blk->dz[m] = p.x[i].z - p.x[j].z;
        blk->ri[m] = ri;
        blk->rj[m] = rj;
        blk->vx[m] = p.v[i].x - p.v[j].x;
        blk->vy[m] = p.v[i].y - p.v[j].y;
        blk->vz[m] = p.v[i].z - p.v[j].z;
        blk->wx[m] = p.omega[i].x * ri + p.omega[j].x * rj;
        blk->wy[m] = p.omega[i].y * ri + p.omega[j].y * rj;
        blk->wz[m] = p.omega[i].z * ri + p.omega[j].z * rj;
        blk->meff[m] = mass[i] * mass[j] / (mass[i] + mass[j]);
      }
      benchmark::DoNotOptimize(blk->dx[0]);
      benchmark::ClobberMemory();
    }
  }
  state.counters["ns_per_contact"] = benchmark::Counter(static_cast<double>(state.iterations()) * nc,
                                                        benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// How often a persistent list would have to change: the pile stepped on one thread, and at each
// step the pairs that began or ended touching counted.
void BM_ContactChanges(benchmark::State& state) {
  const Pile* pile = plain_pile();
  if (!pile) return state.SkipWithError("no pile: run bench/dem/make_plain_pile.sh 10000");
  omp_set_num_threads(1);
  dem::World w = pile->world;
  std::size_t steps = 0, changed_steps = 0, changed_pairs = 0, rebuilds = 0;
  for (auto _ : state) {
    const std::uint64_t generation = w.neighbors().generation();
    const std::vector<std::uint8_t> before = w.neighbors().touching();
    w.step();
    ++steps;
    if (w.neighbors().generation() != generation) {
      ++rebuilds, ++changed_steps;  // a new list: every contact would be laid out anew
      continue;
    }
    std::size_t changed = 0;
    for (std::size_t k = 0; k < before.size(); ++k) changed += before[k] != w.neighbors().touching()[k];
    changed_steps += changed > 0;
    changed_pairs += changed;
  }
  state.counters["share_of_steps_changed"] = static_cast<double>(changed_steps) / steps;
  state.counters["pairs_changed_per_step"] = static_cast<double>(changed_pairs) / steps;
  state.counters["rebuilds_per_step"] = static_cast<double>(rebuilds) / steps;
}

}  // namespace

BENCHMARK(BM_ContactChanges)->Iterations(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StepLayout)->ArgName("layout")->DenseRange(0, 8)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_ShellList)->ArgName("shell_pct")->Arg(2)->Arg(5)->Arg(10)->Arg(30)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_Staging)->ArgName("gathers")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond)->MinTime(1.0);

BENCHMARK_MAIN();
