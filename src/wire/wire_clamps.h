#pragma once
// Command fields past what the wire carries. The encoders saturate such a field to its range end
// (quantize.h's float_to_uint); nothing may be clamped unseen, so every clamp is counted here by
// kind: per field and per call (one call per controller tick). sim.wire_codecs counts what the
// encoders clamp (sim/wire_quantizer.h), CanBackend what CommandLimiter clamps before encoding.
// Pure.

#include <array>
#include <cstdint>
#include <string>

// declared only: trials.csv's record holds the counts and must not pull in the platform
namespace rg {
struct JointCommand;
}

namespace rg::hw {

struct CanConfig;

enum class ClampKind : int {
  kArmTorque,         // a drive's t field
  kArmGain,           // a drive's kp or kd field
  kFingerTorque,      // the board's t field of a finger joint (+-1.44 N m)
  kFingerGain,        // the board's kp or kd field of a finger joint
  kPositionVelocity,  // a p or v field, drive or board
};
inline constexpr int kClampKinds = 5;

struct ClampCounts {
  std::array<std::uint64_t, kClampKinds> n{};

  std::uint64_t& operator[](ClampKind k) { return n[static_cast<int>(k)]; }
  std::uint64_t operator[](ClampKind k) const { return n[static_cast<int>(k)]; }
  std::uint64_t total() const;
  ClampCounts& operator+=(const ClampCounts& other);
};

// "arm_tau", "arm_gain", "finger_tau", "finger_gain", "pos_vel" (trials.csv's wire_clamps_*).
const char* clamp_kind_name(ClampKind kind);

// The fields of `command` (joint units) the encoders would saturate with `config`'s ranges, one
// per field. The wrist slot is ours (held or limp) and never counted.
ClampCounts count_wire_clamps(const JointCommand& command, const CanConfig& config);

// "finger_tau 812, arm_gain 3" (kinds with a count only; empty when none).
std::string clamp_counts_text(const ClampCounts& counts);

}  // namespace rg::hw
