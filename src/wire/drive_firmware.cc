#include "wire/drive_firmware.h"

namespace rg::hw {
namespace {

constexpr double kFixedTorque = 18.0;  // T_MAX of can.h up to 90061ee
constexpr double kSenseBuffer = 0.0;   // SENSE_BUFFER of can.h at 08bfade

// The firmware evaluates I_MAX*KT*GR on its float flash values (can.c), so the range ends are
// those floats: 40 * 0.091 * 6 is 21.8400002, the value the drive's truncation works against.
double float_product(double a, double kt, double gr) {
  return static_cast<double>(static_cast<float>(a) * static_cast<float>(kt) *
                             static_cast<float>(gr));
}

}  // namespace

bool parse_drive_firmware(const std::string& text, DriveFirmware& out) {
  for (DriveFirmware f :
       {DriveFirmware::k90061ee, DriveFirmware::k63b3d11, DriveFirmware::k08bfade}) {
    if (text == to_string(f)) {
      out = f;
      return true;
    }
  }
  return false;
}

const char* to_string(DriveFirmware f) {
  switch (f) {
    case DriveFirmware::k90061ee:
      return "90061ee";
    case DriveFirmware::k63b3d11:
      return "63b3d11";
    case DriveFirmware::k08bfade:
      return "08bfade";
    case DriveFirmware::kUnset:
      break;
  }
  return "unset";
}

int reply_length(DriveFirmware f) {
  switch (f) {
    case DriveFirmware::k90061ee:
    case DriveFirmware::k63b3d11:
      return 6;
    case DriveFirmware::k08bfade:
      return 7;
    case DriveFirmware::kUnset:
      break;
  }
  return 0;
}

Range command_torque_range(DriveFirmware f, const DriveFlash& d) {
  if (f == DriveFirmware::k90061ee) return {-kFixedTorque, kFixedTorque};
  const double t = float_product(d.i_max, d.kt, d.gr);
  return {-t, t};
}

Range kd_range(DriveFirmware f, const DriveFlash& d) {
  return {0.0, f == DriveFirmware::k90061ee ? kFixedKdMax : d.kd_max};
}

Range reply_torque_range(DriveFirmware f, const DriveFlash& d) {
  if (f != DriveFirmware::k08bfade) return command_torque_range(f, d);
  const double t =
      float_product(static_cast<float>(d.i_max) + static_cast<float>(kSenseBuffer), d.kt, d.gr);
  return {-t, t};
}

}  // namespace rg::hw
