#include "common/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace hscell {
namespace {

std::string eta_text(double elapsed, double fraction) {
  if (fraction <= 1e-6) return "ETA --";
  double rest = elapsed * (1.0 - fraction) / fraction;
  char buf[32];
  if (rest >= 3600) std::snprintf(buf, sizeof buf, "ETA %dh%02dm", int(rest / 3600), int(rest / 60) % 60);
  else std::snprintf(buf, sizeof buf, "ETA %dm%02ds", int(rest / 60), int(rest) % 60);
  return buf;
}

}  // namespace

Progress::Mode Progress::detect(bool quiet) {
  if (quiet) return Mode::quiet;
  return ::isatty(STDERR_FILENO) ? Mode::bar : Mode::lines;
}

Progress::~Progress() { finish(); }

void Progress::draw(double fraction, const std::string& text) {
  fraction = std::clamp(fraction, 0.0, 1.0);
  const int width = 30;
  int filled = static_cast<int>(fraction * width);
  std::string bar(filled, '#');
  bar += std::string(width - filled, '.');
  std::fprintf(stderr, "\r[%s] %3d%% %s  %s\033[K", bar.c_str(), int(fraction * 100), text.c_str(),
               eta_text(elapsed_s(), fraction).c_str());
  std::fflush(stderr);
  drawn_ = true;
  last_draw_ = clock::now();
}

void Progress::update(double fraction, const std::string& text) {
  if (mode_ != Mode::bar) return;
  if (drawn_ && clock::now() - last_draw_ < std::chrono::milliseconds(100)) return;
  draw(fraction, text);
}

void Progress::milestone(double fraction, const std::string& text) {
  if (mode_ == Mode::bar) draw(fraction, text);
  if (mode_ == Mode::lines) {
    std::fprintf(stderr, "%s  (%.0f s, %s)\n", text.c_str(), elapsed_s(), eta_text(elapsed_s(), fraction).c_str());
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
