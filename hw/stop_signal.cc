#include "hw/stop_signal.h"

#include <signal.h>

#include <atomic>

namespace rg::hw {
namespace {

std::atomic<bool> g_requested{false};
std::atomic<int> g_installs{0};
struct sigaction g_old_int {
}, g_old_term{};

extern "C" void on_stop_signal(int) { g_requested.store(true); }

}  // namespace

void StopSignal::install() {
  g_requested.store(false);
  if (g_installs.fetch_add(1) > 0) return;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGTERM, &sa, &g_old_term);
}

void StopSignal::uninstall() {
  if (g_installs.load() <= 0 || g_installs.fetch_sub(1) != 1) return;
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

bool StopSignal::requested() { return g_requested.load(); }
void StopSignal::request() { g_requested.store(true); }
void StopSignal::clear() { g_requested.store(false); }

}  // namespace rg::hw
