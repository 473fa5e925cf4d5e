#pragma once
// An in-memory Transport (as ros2_control's mock components): no socket, no thread, no
// simulation. What the backend sends goes to `on_send`, where a fake device answers by
// deliver()ing frames; received frames wait in a queue, stamped when delivered.

#include <algorithm>
#include <deque>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "hw/socket_io.h"
#include "hw/transport.h"

namespace rg::hw::testing {

class FakeTransport final : public Transport {
 public:
  explicit FakeTransport(std::string name = "fake0") : Transport(std::move(name)) {}

  std::function<void(const CanFrame&)> on_send;

  void deliver(const CanFrame& frame) { inbox_.push_back({frame, monotonic_now()}); }
  // From now on every call fails, as a bus-off would.
  void fail(const std::string& why) { error_ = name_ + ": " + why; }
  const std::vector<CanFrame>& sent() const { return sent_; }

  void set_filter(const std::vector<std::uint32_t>& ids) override { filter_ = ids; }
  Status send(const CanFrame& frame) override {
    if (!error_.empty()) {
      ++stats_.send_errors;
      return Status::kError;
    }
    sent_.push_back(frame);
    ++stats_.sent;
    if (on_send) on_send(frame);
    return Status::kOk;
  }
  RxResult receive(RxFrame& out) override {
    if (!error_.empty()) return RxResult::kError;
    while (!inbox_.empty()) {
      out = inbox_.front();
      inbox_.pop_front();
      if (passes(out.frame.id)) {
        ++stats_.received;
        return RxResult::kFrame;
      }
      ++stats_.filtered;
    }
    return RxResult::kEmpty;
  }
  bool wait(double timeout) override {
    // nothing arrives while we wait (no other thread): only a short nap, so that awaiting a
    // silent device does not spin
    if (inbox_.empty()) sleep_until(monotonic_now() + std::min(timeout, 1e-4));
    return !inbox_.empty();
  }

 private:
  bool passes(std::uint32_t id) const {
    if (filter_.empty()) return true;
    for (std::uint32_t f : filter_) {
      if (f == id) return true;
    }
    return false;
  }

  std::deque<RxFrame> inbox_;
  std::vector<CanFrame> sent_;
  std::vector<std::uint32_t> filter_;
};

}  // namespace rg::hw::testing
