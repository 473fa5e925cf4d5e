#pragma once
// A virtual X server (Debian's xvfb) for the viewer's tests: started on a display number it
// picks itself (-displayfd), so tests and other users of the machine never collide; stopped by
// the destructor. available() is false when Xvfb is not installed: the test then skips and says
// why (ctest lists it as skipped).

#include <signal.h>
#include <sys/types.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

namespace rg::testing {

class Xvfb {
 public:
  // `dir`: where the display number and pid files go (the test's temp path).
  explicit Xvfb(const std::string& dir, const std::string& screen = "1280x720x24") {
    if (std::system("command -v Xvfb >/dev/null 2>&1") != 0) {
      why_ = "Xvfb is not installed (Debian package xvfb; scripts/install-deps.sh installs it)";
      return;
    }
    const std::string fd_file = dir + ".display", pid_file = dir + ".pid";
    std::remove(fd_file.c_str());
    const std::string cmd = "Xvfb -displayfd 3 -screen 0 " + screen + " -nolisten tcp -noreset 3>" +
                            fd_file + " 2>" + dir + ".xvfb.log & echo $! >" + pid_file;
    if (std::system(cmd.c_str()) != 0) {
      why_ = "Xvfb did not start";
      return;
    }
    std::ifstream(pid_file) >> pid_;
    for (int i = 0; i < 200 && display_.empty(); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      std::ifstream in(fd_file);
      std::string n;
      if (in >> n) display_ = ":" + n;
    }
    if (display_.empty())
      why_ = "Xvfb gave no display number within 10 s (see " + dir + ".xvfb.log)";
  }
  ~Xvfb() {
    if (pid_ > 0) kill(pid_, SIGTERM);
  }
  Xvfb(const Xvfb&) = delete;
  Xvfb& operator=(const Xvfb&) = delete;

  bool available() const { return !display_.empty(); }
  const std::string& why_not() const { return why_; }
  const std::string& display() const { return display_; }  // ":N"

 private:
  pid_t pid_ = -1;
  std::string display_, why_;
};

}  // namespace rg::testing
