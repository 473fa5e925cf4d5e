#include "hw/reply_matcher.h"

#include <algorithm>

namespace rg::hw {

ReplyMatcher::ReplyMatcher(const std::array<std::uint32_t, kArmJoints>& motor_ids)
    : ids_(motor_ids) {}

void ReplyMatcher::reset() {
  n_expected_ = n_received_ = 0;
  wrong_motor_ = 0;
  last_wrong_motor_.clear();
  missing_.fill(0);
}

void ReplyMatcher::expect_all(double now, double timeout) {
  // a request older than the timeout will not be answered any more: its reply was lost
  int keep = 0;
  for (int k = 0; k < n_expected_; ++k) {
    if (now - expected_[k].sent > timeout) {
      ++missing_[expected_[k].motor];
    } else {
      expected_[keep++] = expected_[k];
    }
  }
  n_expected_ = keep;
  for (int i = 0; i < kArmJoints; ++i) {
    if (n_expected_ == kMaxExpected) {  // cannot happen with the expiry above; stay bounded
      ++missing_[expected_[0].motor];
      std::copy(expected_.begin() + 1, expected_.begin() + n_expected_, expected_.begin());
      --n_expected_;
    }
    expected_[n_expected_++] = {i, now};
  }
}

void ReplyMatcher::match_all(int n) {
  const int m = std::min(n_expected_, kMatchWindow);
  used_.fill(false);
  if (n == 0) return;
  // longest common subsequence of the replies (in arrival order) and the requests (in send
  // order): what fits is used, a reply that does not fit is from the wrong motor, a request
  // skipped over lost its reply
  std::array<std::array<std::uint8_t, kMatchWindow + 1>, kMaxReceived + 1> lcs{};
  for (int i = n - 1; i >= 0; --i) {
    for (int j = m - 1; j >= 0; --j) {
      lcs[i][j] = received_[i].motor == expected_[j].motor ? lcs[i + 1][j + 1] + 1
                                                           : std::max(lcs[i + 1][j], lcs[i][j + 1]);
    }
  }
  std::array<bool, kMatchWindow> matched{};
  int i = 0, j = 0, consumed = 0;
  while (i < n) {
    const Received& r = received_[i];
    if (j < m && r.motor == expected_[j].motor && lcs[i][j] == lcs[i + 1][j + 1] + 1) {
      used_[i] = true;
      matched[j] = true;
      consumed = ++j;
      ++i;
    } else if (j >= m || lcs[i][j] == lcs[i + 1][j]) {
      ++wrong_motor_;
      last_wrong_motor_ =
          "reply from motor " + std::to_string(ids_[r.motor]) +
          (j < m ? " where " + std::to_string(ids_[expected_[j].motor]) + " expected"
                 : " with no request outstanding");
      ++i;
    } else {
      ++j;  // skipped: counted as missing once a later reply is matched past it
    }
  }
  // requests up to the last match are done with: answered or lost
  for (int k = 0; k < consumed; ++k) {
    if (!matched[k]) ++missing_[expected_[k].motor];
  }
  std::copy(expected_.begin() + consumed, expected_.begin() + n_expected_, expected_.begin());
  n_expected_ -= consumed;
}

int ReplyMatcher::outstanding(int motor) const {
  int n = 0;
  for (int k = 0; k < n_expected_; ++k) n += expected_[k].motor == motor;
  return n;
}

}  // namespace rg::hw
