#pragma once
// A seeded random stream whose numbers are the same on every platform and compiler
// (std::uniform_real_distribution is not specified bit for bit; this is).
#include <cstdint>
#include <random>
#include <sstream>
#include <string>

namespace hscell::dem {

class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed) : eng_(seed) {}
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(eng_() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  // The engine's state as text (the standard's exact serialisation).
  std::string state() const {
    std::ostringstream s;
    s << eng_;
    return s.str();
  }
  void set_state(const std::string& text) {
    std::istringstream s(text);
    s >> eng_;
  }

 private:
  std::mt19937_64 eng_;
};

}  // namespace hscell::dem
