#include "common/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace hscell {
namespace {

std::string eta_text(double rest) {
  if (!(rest >= 0) || rest > 1e8) return "ETA --";
  char buf[32];
  if (rest >= 3600) std::snprintf(buf, sizeof buf, "ETA %dh%02dm", int(rest / 3600), int(rest / 60) % 60);
  else std::snprintf(buf, sizeof buf, "ETA %dm%02ds", int(rest / 60), int(rest) % 60);
  return buf;
}

}  // namespace

double linear_eta(double elapsed, double start_fraction, double fraction) {
  const double done = fraction - start_fraction;
  if (done <= 1e-6) return -1.0;
  return elapsed * std::max(0.0, 1.0 - fraction) / done;
}

Progress::Mode Progress::detect(bool quiet) {
  if (quiet) return Mode::quiet;
  return ::isatty(STDERR_FILENO) ? Mode::bar : Mode::lines;
}

Progress::~Progress() { finish(); }

void Progress::draw(double fraction, const std::string& text, double eta_s) {
  fraction = std::clamp(fraction, 0.0, 1.0);
  const int width = 30;
  int filled = static_cast<int>(fraction * width);
  std::string bar(filled, '#');
  bar += std::string(width - filled, '.');
  std::fprintf(stderr, "\r[%s] %3d%% %s  %s\033[K", bar.c_str(), int(fraction * 100), text.c_str(),
               eta_text(eta_s).c_str());
  std::fflush(stderr);
  drawn_ = true;
  last_draw_ = clock::now();
}

void Progress::update(double fraction, const std::string& text, std::optional<double> eta_s) {
  if (mode_ != Mode::bar) return;
  if (drawn_ && clock::now() - last_draw_ < std::chrono::milliseconds(100)) return;
  draw(fraction, text, eta_s.value_or(linear_eta(elapsed_s(), start_fraction_, fraction)));
}

void Progress::milestone(double fraction, const std::string& text, std::optional<double> eta_s) {
  const double rest = eta_s.value_or(linear_eta(elapsed_s(), start_fraction_, fraction));
  if (mode_ == Mode::bar) draw(fraction, text, rest);
  if (mode_ == Mode::lines) {
    std::fprintf(stderr, "%s  (%.0f s, %s)\n", text.c_str(), elapsed_s(), eta_text(rest).c_str());
    std::fflush(stderr);
  }
}

void Progress::finish() {
  if (mode_ == Mode::bar && drawn_) {
    std::fprintf(stderr, "\n");
    drawn_ = false;
  }
}

}  // namespace hscell
