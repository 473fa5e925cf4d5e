#pragma once
// The typed scenario: every parameter of a run, with its default. scenario_schema.cc registers
// each field under its YAML key (with range and doc); scenarios/*.yaml set the defaults a user
// runs. Units: SI (m, s, kg, N, rad) unless a key's name says otherwise (_hz, _deg).

#include <array>
#include <cstdint>
#include <string>

namespace rg {

struct ModelConfig {
  std::string scene = "models/scenes/table.xml";  // relative to the repo root or absolute
  double timestep = 0.001;                        // [s] physics step (<= 1 ms)
};

struct RatesConfig {
  double arm_pd_hz = 1000.0;     // eq. (1) for the arm, evaluated by the backend
  double finger_pd_hz = 500.0;   // eq. (1) for the fingers
  double sensor_hz = 200.0;      // ToF + fingertip sampling (sample-and-hold)
  double controller_hz = 300.0;  // reflex controller update
};

struct SensorConfig {
  double tof_max_range = 0.2;         // [m] VL6180X-class; a miss reads this
  double tof_noise_std = 0.0;         // [m] Gaussian, seeded
  double tof_latency = 0.0;           // [s] delay from sample to availability
  double force_noise_std = 0.0;       // [N] per component, seeded
  double force_latency = 0.0;         // [s]
  double contact_force_floor = 0.05;  // [N] below this normal force the tip reports no contact
};

struct ObjectConfig {
  std::string kind = "cup";                // models/objects/<kind>.xml
  std::array<double, 2> xy = {0.55, 0.0};  // [m] world x/y of the object centre
  double yaw = 0.0;                        // [rad] about world z
  double mass = 0.0;                       // [kg]; 0 keeps the model file's mass
  double friction = 0.0;                   // sliding friction; 0 keeps the model file's
  double scale = 1.0;                      // uniform size scale of the model file's geometry
};

struct SceneConfig {
  double surface_z = 0.70;  // [m] height of the support surface the object rests on
};

struct ArmConfig {
  std::array<double, 7> kp = {300, 300, 150, 150, 30, 30, 20};  // [N m/rad]
  std::array<double, 7> kd = {12, 12, 6, 6, 1.0, 1.0, 0.6};     // [N m s/rad]
  bool gravity_compensation = true;
  std::array<double, 3> home_palm = {0.40, 0.0, 0.85};  // [m] palm position at start, world
};

struct FingerConfig {
  double kp_abd = 8.0;   // [N m/rad]
  double kp_flex = 2.5;  // [N m/rad]
  double kd = 0.05;      // [N m s/rad]
};

struct RunConfig {
  std::array<double, 3> pregrasp = {0.42, 0.0, 0.76};  // [m] palm target of the demo run
  double duration = 4.0;                               // [s] simulated
  double move_time = 1.5;                              // [s] home -> pre-grasp
};

struct Scenario {
  std::uint64_t seed = 1;
  ModelConfig model;
  RatesConfig rates;
  SensorConfig sensors;
  SceneConfig scene;
  ObjectConfig object;
  ArmConfig arm;
  FingerConfig finger;
  RunConfig run;
};

}  // namespace rg
