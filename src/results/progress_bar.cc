#include "results/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace rg {

namespace {

constexpr auto kRedrawPeriod = std::chrono::milliseconds(100);
constexpr std::size_t kBarWidth = 24;
constexpr std::size_t kStatusWidth = 32;

std::string clock_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "--:--";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof(buf), "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  } else {
    std::snprintf(buf, sizeof(buf), "%ld:%02ld", s / 60, s % 60);
  }
  return buf;
}

}  // namespace

ProgressBar::ProgressBar(std::size_t total, std::string label, std::size_t already_done,
                         std::FILE* out, Mode mode)
    : total_(total),
      label_(std::move(label)),
      start_done_(std::min(already_done, total)),
      out_(out),
      mode_(mode),
      start_(Clock::now()),
      done_(start_done_) {
  if (mode_ == Mode::kAuto) mode_ = ::isatty(fileno(out_)) ? Mode::kTerminal : Mode::kLines;
  // a resumed study does not repeat the deciles it already passed.
  while (next_decile_ <= 10 && done_ * 10 >= next_decile_ * total_ && total_ > 0) ++next_decile_;
  std::lock_guard<std::mutex> lock(mutex_);
  if (mode_ == Mode::kTerminal) draw_locked(start_, false);
}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::advance(std::size_t n, const std::string& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  done_ = std::min(total_, done_ + n);
  if (!status.empty()) status_ = status;
  const Clock::time_point now = Clock::now();
  if (mode_ == Mode::kTerminal) {
    if (now - last_draw_ >= kRedrawPeriod) draw_locked(now, false);
  } else if (mode_ == Mode::kLines && total_ > 0 && done_ * 10 >= next_decile_ * total_) {
    draw_locked(now, false);
    while (next_decile_ <= 10 && done_ * 10 >= next_decile_ * total_) ++next_decile_;
  }
}

void ProgressBar::set_status(const std::string& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  status_ = status;
}

void ProgressBar::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  // in line mode the 100 % line, when reached, was already printed.
  if (mode_ == Mode::kTerminal || (mode_ == Mode::kLines && next_decile_ <= 10)) {
    draw_locked(Clock::now(), true);
  }
}

std::size_t ProgressBar::done() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return done_;
}

double ProgressBar::elapsed_s() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

double ProgressBar::rate_per_s() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return rate_locked(Clock::now());
}

double ProgressBar::rate_locked(Clock::time_point now) const {
  const double t = std::chrono::duration<double>(now - start_).count();
  return t > 0.0 ? static_cast<double>(done_ - start_done_) / t : 0.0;
}

void ProgressBar::draw_locked(Clock::time_point now, bool final) {
  if (mode_ == Mode::kSilent) return;
  last_draw_ = now;
  const double rate = rate_locked(now);
  const double frac = total_ > 0 ? static_cast<double>(done_) / total_ : 1.0;
  const double eta = rate > 0.0 ? static_cast<double>(total_ - done_) / rate : NAN;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  std::string status = status_.substr(0, kStatusWidth);

  char buf[256];
  if (mode_ == Mode::kTerminal) {
    std::string bar(kBarWidth, '.');
    std::fill_n(bar.begin(), static_cast<std::size_t>(frac * kBarWidth), '#');
    std::snprintf(buf, sizeof(buf), "%s [%s] %zu/%zu %3.0f%%  %.1f trials/s  %s %s  %s",
                  label_.c_str(), bar.c_str(), done_, total_, 100.0 * frac, rate,
                  final ? "took" : "ETA", clock_text(final ? elapsed : eta).c_str(),
                  status.c_str());
    std::string line = buf;
    const std::size_t width = line.size();
    // pad over the previous, longer line instead of relying on terminal escape codes.
    if (width < last_width_) line.append(last_width_ - width, ' ');
    last_width_ = width;
    std::fprintf(out_, "\r%s%s", line.c_str(), final ? "\n" : "");
  } else {
    std::snprintf(buf, sizeof(buf), "%s: %zu/%zu (%.0f%%)  %.1f trials/s  %s %s%s%s\n",
                  label_.c_str(), done_, total_, 100.0 * frac, rate, final ? "took" : "ETA",
                  clock_text(final ? elapsed : eta).c_str(), status.empty() ? "" : "  ",
                  status.c_str());
    std::fputs(buf, out_);
  }
  std::fflush(out_);
}

}  // namespace rg
