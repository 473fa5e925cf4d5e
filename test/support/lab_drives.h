#pragma once
// The drive configuration tests run with (hw/README.md "Configuration"): seven current-firmware
// drives (08bfade, 7-byte replies) with I_MAX 40 A, KT 0.091 N m/A, GR 6 (+-21.84 N m), KD_MAX
// widened to the scenario's arm damping where that is above the firmware's default 5.

#include <algorithm>

#include "scenario/scenario.h"

namespace rg::testing {

inline void configure_lab_drives(Scenario& s) {
  s.hw.drive_firmware = "08bfade,08bfade,08bfade,08bfade,08bfade,08bfade,08bfade";
  for (int i = 0; i < 7; ++i) {
    s.hw.drive_i_max[i] = 40.0;
    s.hw.drive_kt[i] = 0.091;
    s.hw.drive_gr[i] = 6.0;
    s.hw.drive_kd_max[i] = std::max(5.0, s.arm.kd[i]);
  }
}

inline Scenario with_lab_drives(Scenario s) {
  configure_lab_drives(s);
  return s;
}

}  // namespace rg::testing
