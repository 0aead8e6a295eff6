#pragma once
// Progress of a long run: a bar redrawn in place on a terminal, a plain line per milestone
// otherwise (logs), nothing when quiet.
#include <chrono>
#include <string>

namespace hscell {

class Progress {
 public:
  enum class Mode { bar, lines, quiet };
  // Mode::bar only when stderr is a terminal.
  static Mode detect(bool quiet);
  explicit Progress(Mode mode) : mode_(mode), start_(clock::now()) {}
  ~Progress();

  // fraction in [0, 1]; text after the bar. Redraws at most ten times a second.
  void update(double fraction, const std::string& text);
  // A milestone: printed as a line in lines mode, redraws the bar in bar mode.
  void milestone(double fraction, const std::string& text);
  void finish();
  double elapsed_s() const { return std::chrono::duration<double>(clock::now() - start_).count(); }

 private:
  using clock = std::chrono::steady_clock;
  void draw(double fraction, const std::string& text);
  Mode mode_;
  clock::time_point start_, last_draw_{};
  bool drawn_ = false;
};

}  // namespace hscell
