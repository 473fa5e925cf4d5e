#include "core/loop_record_ring.h"

#include <cstdio>
#include <memory>

#include "core/atomic_file.h"
#include "core/error.h"

namespace rg {

LoopRecordRing::LoopRecordRing(int capacity) : records_(capacity > 0 ? capacity : 0) {}

void LoopRecordRing::push(const RobotState& state, const SensorFrame& sensors,
                          const JointCommand& command) {
  if (records_.empty()) return;
  LoopRecord& r = records_[next_];
  r.state = state;
  r.sensors = sensors;
  r.command = command;
  next_ = (next_ + 1) % capacity();
  if (size_ < capacity()) ++size_;
}

const LoopRecord& LoopRecordRing::operator[](int i) const {
  RG_CHECK(i >= 0 && i < size_, "LoopRecordRing index out of range");
  return records_[(next_ - size_ + i + capacity()) % capacity()];
}

namespace {

void header(std::FILE* f) {
  std::fputs("time", f);
  for (const char* v : {"q", "qd", "tau"}) {
    for (int i = 0; i < kArmJoints; ++i) std::fprintf(f, ",arm%d_%s", i + 1, v);
  }
  for (const char* v : {"q", "qd", "tau"}) {
    for (int i = 0; i < kFingerJoints; ++i) std::fprintf(f, ",finger%d_%s", i, v);
  }
  std::fputs(",sensors_timestamp", f);
  for (int i = 0; i < kNumProximity; ++i) std::fprintf(f, ",proximity%d,proximity%d_valid", i, i);
  for (int t = 0; t < 2; ++t) {
    std::fprintf(f, ",tip%d_fx,tip%d_fy,tip%d_fz,tip%d_theta,tip%d_phi,tip%d_contact,tip%d_valid",
                 t, t, t, t, t, t, t);
  }
  // the board's raw extras (SensorExtras; -1: not sent)
  std::fputs(",extras_present,palm_fsr1,palm_fsr2,palm_fsr_may_be_phalanx1", f);
  for (int k = 1; k <= 4; ++k)
    std::fprintf(f, ",phalanx%d_tof,phalanx%d_fsr1,phalanx%d_fsr2", k, k, k);
  auto targets = [f](const char* joint, int n, int first) {
    for (int i = 0; i < n; ++i) {
      for (const char* v : {"q_des", "qd_des", "kp", "kd", "tau_ff"}) {
        std::fprintf(f, ",cmd_%s%d_%s", joint, i + first, v);
      }
    }
  };
  targets("arm", kArmJoints, 1);
  targets("finger", kFingerJoints, 0);
  std::fputc('\n', f);
}

template <std::size_t N>
void values(std::FILE* f, const std::array<double, N>& v) {
  for (double x : v) std::fprintf(f, ",%.9g", x);
}

template <std::size_t N>
void targets(std::FILE* f, const std::array<JointTarget, N>& v) {
  for (const JointTarget& t : v) {
    std::fprintf(f, ",%.9g,%.9g,%.9g,%.9g,%.9g", t.q_des, t.qd_des, t.kp, t.kd, t.tau_ff);
  }
}

void row(std::FILE* f, const LoopRecord& r) {
  std::fprintf(f, "%.9g", r.state.time);
  values(f, r.state.arm_q);
  values(f, r.state.arm_qd);
  values(f, r.state.arm_tau);
  values(f, r.state.finger_q);
  values(f, r.state.finger_qd);
  values(f, r.state.finger_tau);
  std::fprintf(f, ",%.9g", r.sensors.timestamp);
  for (int i = 0; i < kNumProximity; ++i) {
    std::fprintf(f, ",%.9g,%d", r.sensors.proximity[i], r.sensors.proximity_valid[i] ? 1 : 0);
  }
  for (int t = 0; t < 2; ++t) {
    const FingertipContact& c = r.sensors.tip[t];
    std::fprintf(f, ",%.9g,%.9g,%.9g,%.9g,%.9g,%d,%d", c.force[0], c.force[1], c.force[2], c.theta,
                 c.phi, c.in_contact ? 1 : 0, r.sensors.tip_valid[t] ? 1 : 0);
  }
  const SensorExtras& x = r.sensors.extras;
  std::fprintf(f, ",%d,%d,%d,%d", x.present ? 1 : 0, x.palm_fsr[0], x.palm_fsr[1],
               x.palm_fsr_may_be_phalanx1 ? 1 : 0);
  for (int k = 0; k < 4; ++k) {
    std::fprintf(f, ",%d,%d,%d", x.phalanx_tof[k], x.phalanx_fsr[k][0], x.phalanx_fsr[k][1]);
  }
  targets(f, r.command.arm);
  targets(f, r.command.finger);
  std::fputc('\n', f);
}

}  // namespace

void LoopRecordRing::write_csv(const std::string& path) const {
  // atomic: a run that fails while writing leaves the old file (or none), never half of one
  AtomicFile file(path);
  std::FILE* f = nullptr;
  try {
    f = file.open();
  } catch (const IoError& e) {
    throw IoError(std::string(e.what()) + "; fix: choose a writable path");
  }
  header(f);
  for (int i = 0; i < size_; ++i) row(f, (*this)[i]);
  file.commit();
}

}  // namespace rg
