#pragma once
// Matches the drives' replies to the requests sent to them. In the loop every drive is sent one
// command per cycle and answers it at once; replies on master id 0 win arbitration, so they
// arrive in the order the requests were sent. The replies of a drain are matched to the
// outstanding requests in that order (their longest common subsequence): a reply that fits is
// used, a reply that fits no request is from the wrong motor and is counted, never used, and a
// request skipped over, or older than the reply timeout, lost its reply. No allocation.

#include <array>
#include <cstdint>
#include <string>

#include "hw/watchdog.h"
#include "wire/mit_motor_codec.h"

namespace rg::hw {

class ReplyMatcher {
 public:
  // a silent drive leaves a request per cycle until the watchdog trips: room for a 250 ms timeout
  // at 1 kHz, beyond that the oldest are dropped as lost; matching looks at the oldest kMatchWindow
  static constexpr int kMaxExpected = 2048;
  static constexpr int kMatchWindow = 64;
  static constexpr int kMaxReceived = 64;

  // `motor_ids`: the drives' CAN ids, for the wrong-motor message.
  explicit ReplyMatcher(const std::array<std::uint32_t, kArmJoints>& motor_ids);

  void reset();
  // One request went to every drive at `now` [s]; requests older than `timeout` [s] are lost.
  void expect_all(double now, double timeout);
  // A reply of drive `motor` (0-based) received at `stamp` [s]. When the buffer is full, what it
  // holds is matched first (on_match as in match()).
  template <typename OnMatch>
  void receive(int motor, const MotorReply& reply, double stamp, OnMatch&& on_match) {
    if (n_received_ == kMaxReceived) match(on_match);
    received_[n_received_++] = {motor, reply, stamp};
  }
  // Matches the replies received since the last call; on_match(motor, reply, stamp) for each
  // reply that fits its request.
  template <typename OnMatch>
  void match(OnMatch&& on_match) {
    const int n = n_received_;
    n_received_ = 0;
    match_all(n);
    for (int i = 0; i < n; ++i) {
      if (used_[i]) on_match(received_[i].motor, received_[i].reply, received_[i].stamp);
    }
  }

  // Since reset(): replies that never came, per device (the board's entry stays 0: it streams,
  // it is not asked), and replies from the wrong motor.
  const std::array<std::uint64_t, kDevices>& missing() const { return missing_; }
  std::uint64_t wrong_motor() const { return wrong_motor_; }
  const std::string& last_wrong_motor() const { return last_wrong_motor_; }  // "reply from ..."
  // requests to `motor` still waiting for their reply
  int outstanding(int motor) const;

 private:
  struct Expected {
    int motor = 0;
    double sent = 0.0;  // [s]
  };
  struct Received {
    int motor = 0;
    MotorReply reply;
    double stamp = 0.0;
  };
  // marks used_[i] for each of the first n received that fits its request
  void match_all(int n);

  std::array<std::uint32_t, kArmJoints> ids_;
  std::array<Expected, kMaxExpected> expected_{};
  std::array<Received, kMaxReceived> received_{};
  std::array<bool, kMaxReceived> used_{};
  int n_expected_ = 0, n_received_ = 0;
  std::uint64_t wrong_motor_ = 0;
  std::string last_wrong_motor_;
  std::array<std::uint64_t, kDevices> missing_{};
};

}  // namespace rg::hw
