#pragma once
// Progress of a long run: a bar redrawn in place on a terminal, a plain line per milestone
// otherwise (logs), nothing when quiet.
#include <chrono>
#include <optional>
#include <string>

namespace hscell {

// Seconds left at `fraction` done after `elapsed` seconds, at the rate since `start_fraction`;
// negative when there is no progress to go by.
double linear_eta(double elapsed, double start_fraction, double fraction);

class Progress {
 public:
  enum class Mode { bar, lines, quiet };
  // Mode::bar only when stderr is a terminal.
  static Mode detect(bool quiet);
  explicit Progress(Mode mode) : mode_(mode), start_(clock::now()) {}
  ~Progress();

  // The fraction already done when this process began (a resumed run): the ETA is estimated
  // from the progress made since, not from work an earlier process did.
  void start_at(double fraction) { start_fraction_ = fraction; }
  // fraction in [0, 1]; text after the bar. Redraws at most ten times a second. eta_s: the
  // caller's own estimate of the seconds left (negative: none yet, "ETA --"); without it the
  // rate so far is extrapolated.
  void update(double fraction, const std::string& text, std::optional<double> eta_s = std::nullopt);
  // A milestone: printed as a line in lines mode, redraws the bar in bar mode.
  void milestone(double fraction, const std::string& text, std::optional<double> eta_s = std::nullopt);
  void finish();
  double elapsed_s() const { return std::chrono::duration<double>(clock::now() - start_).count(); }

 private:
  using clock = std::chrono::steady_clock;
  void draw(double fraction, const std::string& text, double eta_s);
  Mode mode_;
  double start_fraction_ = 0.0;
  clock::time_point start_, last_draw_{};
  bool drawn_ = false;
};

}  // namespace hscell
