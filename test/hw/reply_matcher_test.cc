#include "hw/reply_matcher.h"

#include <gtest/gtest.h>

#include <vector>

namespace rg::hw {
namespace {

constexpr double kTimeout = 0.25;

ReplyMatcher matcher() { return ReplyMatcher({1, 2, 3, 4, 5, 6, 7}); }

// The motors whose replies were used, in arrival order.
std::vector<int> match(ReplyMatcher& m, const std::vector<int>& arrivals, double stamp = 0.0) {
  std::vector<int> used;
  for (int motor : arrivals) {
    m.receive(motor, MotorReply{}, stamp,
              [&](int u, const MotorReply&, double) { used.push_back(u); });
  }
  m.match([&](int u, const MotorReply&, double) { used.push_back(u); });
  return used;
}

TEST(ReplyMatcher, RepliesInRequestOrderAreAllUsed) {
  ReplyMatcher m = matcher();
  m.expect_all(0.0, kTimeout);
  EXPECT_EQ(match(m, {0, 1, 2, 3, 4, 5, 6}), (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(m.wrong_motor(), 0u);
  for (int i = 0; i < kArmJoints; ++i) {
    EXPECT_EQ(m.missing()[i], 0u) << i;
    EXPECT_EQ(m.outstanding(i), 0) << i;
  }
}

TEST(ReplyMatcher, AReplyThatFitsNoRequestIsFromTheWrongMotor) {
  ReplyMatcher m = matcher();
  m.expect_all(0.0, kTimeout);
  // j3's request answered by "j5", then j4..j7 in order: the extra j5 reply fits nothing
  EXPECT_EQ(match(m, {0, 1, 4, 3, 4, 5, 6}), (std::vector<int>{0, 1, 3, 4, 5, 6}));
  EXPECT_EQ(m.wrong_motor(), 1u);
  EXPECT_EQ(m.last_wrong_motor(), "reply from motor 5 where 3 expected");
  EXPECT_EQ(m.missing()[2], 1u);  // j3's reply never came
}

TEST(ReplyMatcher, ARequestSkippedOverIsMissingOnceALaterReplyIsMatched) {
  ReplyMatcher m = matcher();
  m.expect_all(0.0, kTimeout);
  EXPECT_EQ(match(m, {0, 2}), (std::vector<int>{0, 2}));
  EXPECT_EQ(m.missing()[1], 1u);
  EXPECT_EQ(m.outstanding(1), 0);
  EXPECT_EQ(m.outstanding(3), 1);  // still waiting: not yet lost
}

TEST(ReplyMatcher, ARequestOlderThanTheTimeoutIsLost) {
  ReplyMatcher m = matcher();
  m.expect_all(0.0, kTimeout);
  EXPECT_EQ(m.outstanding(6), 1);
  m.expect_all(kTimeout + 0.01, kTimeout);
  for (int i = 0; i < kArmJoints; ++i) {
    EXPECT_EQ(m.missing()[i], 1u) << i;
    EXPECT_EQ(m.outstanding(i), 1) << i;  // the new request only
  }
}

TEST(ReplyMatcher, AReplyWithNoRequestOutstandingIsFromTheWrongMotor) {
  ReplyMatcher m = matcher();
  EXPECT_TRUE(match(m, {3}).empty());
  EXPECT_EQ(m.wrong_motor(), 1u);
  EXPECT_EQ(m.last_wrong_motor(), "reply from motor 4 with no request outstanding");
}

TEST(ReplyMatcher, AFullBufferIsMatchedBeforeMore) {
  ReplyMatcher m = matcher();
  std::vector<int> arrivals;
  for (int cycle = 0; cycle < 20; ++cycle) {
    m.expect_all(cycle * 1e-3, kTimeout);
    for (int i = 0; i < kArmJoints; ++i) arrivals.push_back(i);
  }
  EXPECT_EQ(match(m, arrivals).size(), arrivals.size());  // 140 > kMaxReceived, all used
  EXPECT_EQ(m.wrong_motor(), 0u);
}

TEST(ReplyMatcher, ResetForgetsEverything) {
  ReplyMatcher m = matcher();
  m.expect_all(0.0, kTimeout);
  match(m, {3, 3});
  m.reset();
  EXPECT_EQ(m.wrong_motor(), 0u);
  EXPECT_TRUE(m.last_wrong_motor().empty());
  EXPECT_EQ(m.outstanding(0), 0);
  for (auto n : m.missing()) EXPECT_EQ(n, 0u);
}

}  // namespace
}  // namespace rg::hw
