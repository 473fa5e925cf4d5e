#pragma once
// A simulated clock for the hardware tests that check behaviour (hw/socket_io.h ClockSource): the
// emulator's thread and the control loop's thread run in lockstep on one simulated time, so a
// loaded machine can slow them down but never make a reply late. Time stands still while any
// participant runs; when every participant waits (sleep_until, or a socket wait with a timeout),
// a waiter whose socket became readable is woken at the same instant, else time jumps to the
// earliest deadline. Loopback UDP queues a datagram on the receiver's socket before sendto
// returns, so "readable" is known the moment the sender waits.
//
// Every thread that waits on the clock is a participant for as long as a Participant lives on it
// (the test's thread and the emulator's); a non-participant must not wait on it.

#include <poll.h>

#include <condition_variable>
#include <limits>
#include <list>
#include <mutex>

#include "hw/socket_io.h"

namespace rg::testing {

class SimClock final : public hw::ClockSource {
 public:
  // Installed as hw's clock for the object's lifetime; starts at `start` [s].
  explicit SimClock(double start = 1000.0) : now_(start) { hw::set_clock_source(this); }
  ~SimClock() override { hw::set_clock_source(nullptr); }
  SimClock(const SimClock&) = delete;
  SimClock& operator=(const SimClock&) = delete;

  // RAII: the current thread takes part from construction to destruction.
  class Participant {
   public:
    explicit Participant(SimClock& clock) : clock_(clock) {
      std::lock_guard<std::mutex> lock(clock_.mutex_);
      ++clock_.participants_;
    }
    ~Participant() {
      std::lock_guard<std::mutex> lock(clock_.mutex_);
      --clock_.participants_;
      clock_.schedule();  // the others may all be waiting on this one
    }
    Participant(const Participant&) = delete;
    Participant& operator=(const Participant&) = delete;

   private:
    SimClock& clock_;
  };

  double now() override {
    std::lock_guard<std::mutex> lock(mutex_);
    return now_;
  }
  void sleep_until(double t) override { block(t, -1, -1); }
  bool wait_readable(int fd_a, int fd_b, double timeout) override {
    double deadline;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      deadline = now_ + (timeout > 0 ? timeout : 0.0);
    }
    return block(deadline, fd_a, fd_b);
  }
  // [s] simulated time that passed while a participant waited; and how often time jumped
  std::uint64_t jumps() const { return jumps_; }

 private:
  struct Waiter {
    double deadline;
    int fd_a, fd_b;
    bool woken = false, readable = false;
  };

  static bool readable_now(int fd_a, int fd_b) {
    if (fd_a < 0 && fd_b < 0) return false;
    pollfd p[2] = {{fd_a, POLLIN, 0}, {fd_b, POLLIN, 0}};
    return ::poll(p, 2, 0) > 0;
  }

  bool block(double deadline, int fd_a, int fd_b) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (readable_now(fd_a, fd_b)) return true;
    if (deadline <= now_) return false;
    auto me = waiters_.insert(waiters_.end(), Waiter{deadline, fd_a, fd_b});
    schedule();
    changed_.wait(lock, [&] { return me->woken; });
    const bool readable = me->readable;
    waiters_.erase(me);
    return readable;
  }

  // With the lock held: when every participant waits, wake the readable ones, or else advance
  // time to the earliest deadline and wake those due.
  void schedule() {
    std::size_t waiting = 0;
    for (const Waiter& w : waiters_) waiting += !w.woken;
    if (waiting == 0 || waiting < participants_) return;
    bool any = false;
    for (Waiter& w : waiters_) {
      if (!w.woken && readable_now(w.fd_a, w.fd_b)) w.woken = w.readable = any = true;
    }
    if (!any) {
      double next = std::numeric_limits<double>::infinity();
      for (const Waiter& w : waiters_) {
        if (!w.woken) next = std::min(next, w.deadline);
      }
      now_ = next;
      ++jumps_;
      for (Waiter& w : waiters_) {
        if (!w.woken && w.deadline <= now_) w.woken = true;
      }
    }
    changed_.notify_all();
  }

  std::mutex mutex_;
  std::condition_variable changed_;
  std::list<Waiter> waiters_;
  std::size_t participants_ = 0;
  double now_;
  std::uint64_t jumps_ = 0;
};

}  // namespace rg::testing
