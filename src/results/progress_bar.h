#pragma once
// A study's progress on stderr: done/total, trials per wall-second, ETA and a short status. On a
// terminal one line redrawn with '\r' at most 10 times a second; otherwise (a log file, CI) a
// plain line at every 10 % so logs stay short. advance() may be called from any thread.

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <mutex>
#include <string>

namespace rg {

class ProgressBar {
 public:
  enum class Mode {
    kAuto,      // kTerminal when out is a TTY, else kLines
    kTerminal,  // one line redrawn in place
    kLines,     // a line per 10 %
    kSilent,
  };

  // already_done: trials a resumed study finished before; they count towards done but not the
  // rate.
  ProgressBar(std::size_t total, std::string label, std::size_t already_done = 0,
              std::FILE* out = stderr, Mode mode = Mode::kAuto);
  ~ProgressBar();  // finish()
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // n more trials done; a non-empty status replaces the shown one.
  void advance(std::size_t n = 1, const std::string& status = "");
  void set_status(const std::string& status);
  // the last redraw and a newline; later calls do nothing.
  void finish();

  std::size_t done() const;
  double elapsed_s() const;
  double rate_per_s() const;  // trials finished in this run per wall-second
  Mode mode() const { return mode_; }

 private:
  using Clock = std::chrono::steady_clock;
  double rate_locked(Clock::time_point now) const;
  void draw_locked(Clock::time_point now, bool final);

  std::size_t total_;
  std::string label_;
  std::size_t start_done_;
  std::FILE* out_;
  Mode mode_;
  Clock::time_point start_;
  Clock::time_point last_draw_{};
  std::size_t done_;
  int next_decile_ = 1;
  std::size_t last_width_ = 0;
  bool finished_ = false;
  std::string status_;
  mutable std::mutex mutex_;
};

}  // namespace rg
