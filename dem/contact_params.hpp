#pragma once
// Parameters of one kind of contact (grain-grain or grain-wall), as in LAMMPS
// pair gran/hooke/history and fix wall/gran: Kn Kt gamma_n gamma_t mu.
namespace hscell::dem {

struct ContactParams {
  double kn = 2000.0;
  double kt = 2000.0 * 2.0 / 7.0;
  double gamma_n = 50.0;
  double gamma_t = 50.0;
  double mu = 0.5;

  // Tangential forces can be non-zero only with friction and a tangential spring or dashpot.
  bool has_friction() const { return mu > 0.0 && (kt > 0.0 || gamma_t > 0.0); }
};

enum class ContactModel { hooke, hertz };

}  // namespace hscell::dem
