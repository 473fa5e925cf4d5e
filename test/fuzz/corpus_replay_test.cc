// Replays every committed fuzz input (seeds and the regression cases of fixed findings) through
// the fuzz targets' own entry points, so the normal g++ build catches a regression without clang
// or libFuzzer. A violated property aborts the test binary with the target's message.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz/can_frame_input.h"
#include "fuzz/fuzz_check.h"
#include "hw/udp_framing.h"
#include "wire/gripper_codec.h"
#include "wire/mit_motor_codec.h"

namespace rg::fuzz {
namespace {

namespace fs = std::filesystem;

struct Input {
  std::string name;
  std::vector<std::uint8_t> bytes;
};

std::vector<Input> corpus(const std::string& target) {
  std::vector<Input> inputs;
  const fs::path dir = fs::path(RG_SOURCE_DIR) / "test/fuzz/corpus" / target;
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::ifstream in(entry.path(), std::ios::binary);
    inputs.push_back({entry.path().filename().string(),
                      {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()}});
  }
  return inputs;
}

int replay(const std::string& target, int (*one_input)(const std::uint8_t*, std::size_t)) {
  int n = 0;
  for (const Input& input : corpus(target)) {
    SCOPED_TRACE(input.name);
    one_input(input.bytes.data(), input.bytes.size());
    ++n;
  }
  return n;
}

bool is_seed(const Input& input) { return input.name.rfind("seed-", 0) == 0; }

TEST(FuzzCorpus, ScenarioInputsKeepTheirProperties) {
  EXPECT_GE(replay("scenario", scenario_one_input), 5);
}
TEST(FuzzCorpus, MitMotorInputsKeepTheirProperties) {
  EXPECT_GE(replay("mit_motor", mit_motor_one_input), 6);
}
TEST(FuzzCorpus, GripperInputsKeepTheirProperties) {
  EXPECT_GE(replay("gripper", gripper_one_input), 6);
}
TEST(FuzzCorpus, UdpFramingInputsKeepTheirProperties) {
  EXPECT_GE(replay("udp_framing", udp_framing_one_input), 4);
}

// The seeds are valid frames, so fuzzing starts from the accepting paths of each decoder.
TEST(FuzzCorpus, CodecSeedsAreFramesTheirDecoderAccepts) {
  for (const Input& input : corpus("mit_motor")) {
    if (!is_seed(input)) continue;
    const hw::CanFrame f = can_frame_of(input.bytes.data(), input.bytes.size());
    hw::DecodeStats stats;
    hw::MotorFrameKind kind;
    hw::MotorCommand c;
    hw::MotorReply r;
    const bool command = hw::decode_motor_frame(f, 1, {}, kind, c, stats) == hw::DecodeResult::kOk;
    const bool reply = hw::decode_motor_reply(f, 0, 1, {}, r, stats) == hw::DecodeResult::kOk;
    EXPECT_TRUE(command || reply) << input.name;
  }
  for (const Input& input : corpus("gripper")) {
    if (!is_seed(input)) continue;
    const hw::CanFrame f = can_frame_of(input.bytes.data(), input.bytes.size());
    hw::DecodeStats stats;
    const hw::BoardIds ids;
    hw::BoardFrameKind kind;
    hw::BoardMode mode;
    hw::GripperCommand c;
    JointTarget wrist;
    hw::GripperJoints joints;
    hw::GripperSensors sensors;
    const bool board =
        hw::decode_board_frame(f, ids, {}, kind, mode, c, wrist, stats) == hw::DecodeResult::kOk;
    const bool state =
        hw::decode_gripper_joints(f, ids, {}, joints, stats) == hw::DecodeResult::kOk ||
        hw::decode_gripper_sensors(f, ids, {}, sensors, stats) == hw::DecodeResult::kOk;
    EXPECT_TRUE(board || state) << input.name;
  }
  for (const Input& input : corpus("udp_framing")) {
    if (!is_seed(input)) continue;
    hw::CanFrame f;
    EXPECT_EQ(hw::parse_udp_datagram(input.bytes.data(), input.bytes.size(), f),
              hw::UdpParseResult::kOk)
        << input.name;
  }
}

}  // namespace
}  // namespace rg::fuzz
