#pragma once
// Wall-clock time per stage of the step (Box2D's b2World_Step profile), so a run can say where
// its time went.
#include <array>
#include <chrono>

namespace hscell::dem {

enum class Stage { integrate, neighbors, pair_forces, gather, walls, protocol, count };

inline const char* stage_name(Stage s) {
  static constexpr const char* names[] = {"integrate", "neighbors", "pair_forces", "gather", "walls", "protocol"};
  return names[static_cast<int>(s)];
}

class StageTimers {
 public:
  using clock = std::chrono::steady_clock;
  double seconds(Stage s) const { return t_[static_cast<int>(s)]; }
  void add(Stage s, clock::time_point since) {
    t_[static_cast<int>(s)] += std::chrono::duration<double>(clock::now() - since).count();
  }

 private:
  std::array<double, static_cast<int>(Stage::count)> t_{};
};

// Adds the time from construction to destruction to one stage.
class StageScope {
 public:
  StageScope(StageTimers& t, Stage s) : t_(t), s_(s), start_(StageTimers::clock::now()) {}
  ~StageScope() { t_.add(s_, start_); }
  StageScope(const StageScope&) = delete;
  StageScope& operator=(const StageScope&) = delete;

 private:
  StageTimers& t_;
  Stage s_;
  StageTimers::clock::time_point start_;
};

}  // namespace hscell::dem
