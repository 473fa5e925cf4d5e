#pragma once
// The MuJoCo backend: the platform behind the Backend boundary, multi-rate and deterministic.
//
// One write() latches the controller's command and advances the simulation by one controller
// period. Within it, physics steps at model.timestep; on the steps their schedules fall on, the
// arm PD (eq. 1, default 1 kHz) and finger PD (500 Hz, mapped to motor torques through the cable
// coupling) are evaluated, and the ToF and fingertip sensors are sampled (200 Hz) into a
// SensorPipeline (noise, latency, sample-and-hold). ctrl is written between mj_step1 and
// mj_step2, so sensors and PD see the state at the step's start. Any MuJoCo warning during a run
// is a simulation fault: write() returns kError and fault() names it. With sim.wire_codecs every
// command and reading also makes the round trip through the CAN codecs (sim/wire_quantizer.h).

#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/backend.h"
#include "scenario/scenario.h"
#include "sim/platform_map.h"
#include "sim/rate_schedule.h"
#include "sim/scene_builder.h"
#include "sim/sensor_pipeline.h"
#include "sim/wire_quantizer.h"

namespace rg {

struct Pose3 {
  std::array<double, 3> pos{};
  std::array<double, 4> quat{1, 0, 0, 0};  // w, x, y, z
};

class SimBackend final : public Backend {
 public:
  // `model` is shared and must outlive the backend; the backend owns its mjData.
  SimBackend(const mjModel* model, const Scenario& scenario, std::uint64_t seed);

  void configure() override;
  void activate() override;
  void deactivate() override;
  Status read(RobotState& state, SensorFrame& sensors) override;
  Status write(const JointCommand& command) override;
  double now() const override;

  // --- simulation only: initial conditions, ground truth, observation ---
  // Resets to time 0 with the given joint positions at rest; the object stays where it was put.
  void reset(const std::array<double, kArmJoints>& arm_q,
             const std::array<double, kFingerJoints>& finger_q);
  // Puts body `name`'s free joint at world (x, y) resting on `surface_z`, turned by yaw.
  void place_object(const std::string& name, double x, double y, double yaw, double surface_z);
  Pose3 body_pose(const std::string& name) const;
  Pose3 body_pose(int body_id) const;  // for per-tick use: no name lookup
  const std::string& fault() const { return fault_; }
  // The command the PDs evaluate: the last write()'s, clamped (and through the wire codecs).
  const JointCommand& latched_command() const { return command_; }
  double peak_tip_force() const { return peak_tip_force_; }
  // [N] the largest force one finger (or the palm) has exerted on body "object", over every
  // physics step since reset (ground truth, for the safety bound; 0 without an object).
  double peak_grip_force() const { return peak_grip_force_; }
  // [s] start of the first physics step since reset with a contact between a finger geom (a body
  // under l_base or r_base) and body "object"; -1 while there has been none (ground truth).
  double first_finger_contact_time() const { return first_finger_contact_time_; }
  // Command fields the wire codecs saturated since reset, by kind (sim.wire_codecs; all zero
  // without it): one per field per write().
  const hw::ClampCounts& wire_clamps() const { return wire_clamps_; }
  // Contacts between a finger geom and body "object" in the current contact list (the last
  // physics step's): the hand holds the object, ground truth.
  int finger_object_contacts() const;
  // contacts of any robot geom (contype bit 1, models/README.md) with the object, palm and arm
  // links included: the early stop of a trial waits until the robot has let go entirely
  int robot_object_contacts() const;
  const PlatformMap& map() const { return map_; }
  const mjModel* model() const { return m_; }
  const mjData* data() const { return d_.get(); }
  // For fault injection in tests: changes made here are simulated from the next write().
  mjData* mutable_data() { return d_.get(); }
  // Called at `hz` of simulated time with the current state (rendering, logging). Does not
  // change the simulation.
  void set_observer(double hz, std::function<void(const mjModel*, const mjData*)> observer);

 private:
  void apply_arm_pd();
  void apply_finger_pd();
  void sample_sensors(double time);  // `time`: when the data in mjData was valid
  bool check_warnings();
  void track_object_contacts(double time);  // `time`: the step's start, when they were found
  // grip_part_ of the body an object contact touches (-1: not the object, or not the hand)
  int object_contact_part(const mjContact& c) const;

  const mjModel* m_;
  DataPtr d_;
  Scenario scenario_;
  PlatformMap map_;
  SensorPipeline pipeline_;
  std::uint64_t seed_;
  RateSchedule controller_, arm_pd_, finger_pd_, sensors_, observer_schedule_;
  std::function<void(const mjModel*, const mjData*)> observer_;
  std::int64_t step_ = 0;
  JointCommand command_{};
  bool active_ = false;
  std::array<int, mjNWARNING> warnings_at_reset_{};
  std::string fault_;
  double peak_tip_force_ = 0.0;
  double peak_grip_force_ = 0.0;
  double first_finger_contact_time_ = -1.0;
  int object_body_ = -1;
  std::vector<int> grip_part_;  // per body: 0 left finger, 1 right finger, 2 palm, -1 other
  SensorFrame ideal_{};
  std::array<double, kFingerJoints> motor_tau_{};
  std::optional<WireQuantizer> wire_;  // set by sim.wire_codecs
  hw::ClampCounts wire_clamps_;
};

}  // namespace rg
