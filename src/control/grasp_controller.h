#pragma once
// The reflexive grasping controller of Sec. IV and Fig. 4, and the naive baseline, as one state
// machine whose reflexes are switched by the configuration:
//
//   approach --(trigger, eq. 6 | target reached)--> closing --(eq. 10)--> lift -> transport
//     -> place -> release -> retract -> done
//   approach --(palm trigger, contour following)--> aim (tips to the seen object) --> closing
//   closing --(settled, not successful)--> re-grasp (eqs. 7-9) --> closing ...
//   closing --(t_fail | empty hand)--> release -> retract -> failed
//
// The baseline runs the same machine with every reflex off: it approaches in its nominal pose,
// closes when it reaches the target, waits a fixed time and lifts.
//
// Inputs pass InputGuard, commands CommandBounds: NaN, inf, time going backwards and the like
// never produce a non-finite or out-of-limit command.
//
// Pure: update() reads only its arguments, never allocates and never blocks; the only clock is
// RobotState::time. A new Goal (a different id) restarts the machine.

#include <optional>

#include "control/command_bounds.h"
#include "control/finger_kinematics.h"
#include "control/grasp_controller_config.h"
#include "control/grasp_phase.h"
#include "control/input_guard.h"
#include "control/joint_move.h"
#include "control/object_estimate.h"
#include "core/controller.h"

namespace rg {

class GraspController final : public Controller {
 public:
  GraspController(const PlatformGeometry& geometry, const GraspControllerConfig& config);

  JointCommand update(const RobotState& state, const SensorFrame& sensors,
                      const Goal& goal) override;
  const GraspStatus& status() const { return status_; }
  const GraspControllerConfig& config() const { return config_; }
  // command fields CommandBounds clamped or replaced so far (0 in a plausible run)
  long command_corrections() const { return bounds_.corrections(); }

 private:
  // kFlexClose: the baseline's closing maneuver, a flexion of every finger joint towards a
  // closed pose under the position gains, without feedback
  enum class FingerMode { kOpenWithFields, kOpen, kSqueeze, kMove, kFlexClose };

  void start(const RobotState& state, const Goal& goal);
  // to the pre-grasp, then straight in, the straight segment shortened until the arm can follow
  // it (recorded in status_); `from` is where the palm is. The transit to the pre-grasp goes
  // over the objects when the goal gives their height, else in joint space when the hand stays
  // behind the pre-grasp's tips all the way, else along a palm line (TransitPath)
  void plan_approach(const RobotState& state, const CartesianWaypoint& from, double time);
  // the stages of plan_approach: the straight segment of one length (nullopt when the arm
  // cannot reach its pre-grasp or follow it); the transits that start it (false when that
  // kind of transit is not clear or not reachable); the full approach, unplanned and counted
  struct ApproachPlan {
    double distance;               // [m] of the straight segment
    Eigen::Vector3d pre;           // the pre-grasp palm position [world]
    ArmVector pre_q;               // the arm there
    CartesianTrajectory approach;  // pre-grasp to grasp pose, fitted to the joint speeds
  };
  std::optional<ApproachPlan> straight_approach(double distance) const;
  bool transit_over_objects(const RobotState& state, const ApproachPlan& plan,
                            const Eigen::Vector3d& toward, double plane, double time);
  bool transit_along_palm_line(const CartesianWaypoint& from, const ApproachPlan& plan,
                               double time);
  void approach_unplanned(const CartesianWaypoint& from, double time);
  double approach_time(double distance) const;  // [s] of a straight segment at approach_speed
  // true when the arm can follow trajectory_ from its start (then slowed to the joint speed
  // limit of the config); counts it in status_ otherwise
  bool check_plan();
  // the joint move runs from `time`, then `after` (the rest of the way to the grasp pose)
  void begin_transit(const JointMove& move, const ArmVector& end_q,
                     const CartesianTrajectory& after, double time, TransitPath path);
  // the farthest the hand (palm and open fingertips) reaches along `toward` [m, world] with the
  // arm at q; whether every point of it is behind `plane` along `toward` or higher than the
  // goal's transit_clear_z, at q and over a joint move (sampled every kTransitCheckPeriod)
  double hand_ahead(const ArmVector& q, const Eigen::Vector3d& toward) const;
  bool hand_clear(const ArmVector& q, const Eigen::Vector3d& toward, double plane) const;
  bool joint_move_clear(const JointMove& move, const Eigen::Vector3d& toward, double plane) const;
  static constexpr double kTransitMargin = 0.01;       // [m] tolerated past the pre-grasp's tips
  static constexpr double kTransitCheckPeriod = 0.02;  // [s]
  static constexpr double kHandBelowPalm = 0.05;       // [m] the wrist housing under the palm
  // [m] above transit_clear_z + kHandBelowPalm, tried in turn for the transit over the objects
  static constexpr std::array<double, 4> kOverHeights = {0.02, 0.06, 0.10, 0.15};
  // an early-triggered close found nothing (or nothing it can place): open the hand and go on
  // to the grasp pose
  void reopen(double time, RegraspReason reason);
  void enter(GraspPhase phase, double time);
  // one tick of the state machine: the current phase's stage, which may enter the next phase
  void step_phase(const RobotState& state, const SensorFrame& sensors);
  void step_approach(const SensorFrame& sensors, double time);
  void step_aim(double time);
  void step_closing(const SensorFrame& sensors, double time);
  // the tips have stayed still and eq. (10) did not accept: re-open, give up or re-grasp
  void end_settled_close(const SensorFrame& sensors, double time);
  void step_regrasp(double time);
  void step_carry(double time);  // lift, transport and place: one trajectory
  void trigger(TriggerCause cause, const SensorFrame& sensors, double time);
  enum class RegraspStart { kPlanned, kKeepSqueezing, kNoPlan };
  RegraspStart begin_regrasp(const SensorFrame& sensors, double time);
  void start_move(int waypoint, double time);
  void start_squeeze();
  // the surface points the inward rays see (not valid where a ray sees nothing in d_in_thresh)
  std::array<ContactGeometry, 2> inward_surface(const SensorFrame& sensors) const;
  // [m] gripper y of the object the blocked fingers' forward rays see (mean over them); empty
  // when no forward ray is within d_occlude
  std::optional<double> blocked_lateral(const SensorFrame& sensors) const;
  // the palm ray's hit, d_palm ahead of its ToF, lies on one of the fingers (measured joints)
  bool palm_ray_on_finger(double d_palm) const;
  // remembers the widest circle between the tips both inward rays have seen (seen_between_)
  void observe_between_tips(const SensorFrame& sensors);
  // joint angles that put finger f's tip at (x, y) with the heading nearest `heading`; a target
  // out of reach gives the nearest reachable pose and is counted in status_.ik_unreachable
  FingerVector reach(Finger f, double x, double y, double heading);
  void begin_transport(double time);
  void begin_retract(double time, bool failed);
  void hold_arm(double time);
  void fingers(const RobotState& state, const SensorFrame& sensors, JointCommand& cmd);
  // the finger modes that are more than a pose: open under the potential fields (eqs. 2-5),
  // and the force-controlled squeeze
  void finger_open_with_fields(Finger f, const SensorFrame& sensors, JointCommand& cmd);
  void finger_squeeze(Finger f, double time, JointCommand& cmd);
  void finger_pose(int f, const FingerVector& q_des, double kp_scale, JointCommand& cmd) const;
  void add_force(int f, const Eigen::Vector3d& force, JointCommand& cmd) const;
  Eigen::Vector3d squeeze_direction(int f) const;

  PlatformGeometry geometry_;
  GraspControllerConfig config_;
  ArmTracker tracker_;
  InputGuard input_guard_;
  CommandBounds bounds_;
  GraspStatus status_;

  // per-tick kinematics of the measured fingers (gripper frame)
  std::array<FingerFrames, 2> frames_{};
  std::array<FingerVector, 2> q_{}, qd_{};
  std::array<FingerJacobian, 2> jac_{};
  std::array<double, 2> tip_speed_{}, q_tip_{};

  int goal_id_ = -1;
  bool started_ = false;
  Goal goal_{};
  double phase_start_ = 0.0;
  CartesianTrajectory trajectory_;
  double trajectory_t0_ = 0.0;
  CartesianSample arm_sample_{};
  JointMove transit_;  // start pose -> pre-grasp, in joint space
  ArmVector transit_end_q_ = ArmVector::Zero();
  double transit_t0_ = 0.0;
  bool in_transit_ = false;
  double last_update_time_ = -1.0;  // [s] of the previous update (the arm tracker's dt)

  FingerMode finger_mode_ = FingerMode::kOpenWithFields;
  std::array<FingerVector, 2> nominal_q_{};
  std::array<FingerVector, 2> release_q_{};  // the hand opened at the place (config.release_tip)
  int nominal_unreachable_ = 0;              // nominal tips out of reach (counted into every trial)
  // re-grasp execution
  RegraspPlan plan_{};
  int plan_waypoint_ = 0;
  std::array<FingerVector, 2> move_from_{}, move_to_{};
  double move_t0_ = 0.0;
  bool retract_failed_ = false;
  double still_since_ = -1.0;                // [s] since when both tips have stopped (closing)
  std::array<double, 2> squeeze_heading_{};  // DIP holds this fingertip heading while squeezing
  std::array<Eigen::Vector3d, 2> squeeze_hold_{};   // tip position the squeeze line runs through
  std::array<Eigen::Vector3d, 2> squeeze_slide_{};  // how far that line slides (pull re-grasp)
  bool from_above_ = false;                         // GraspApproach::kFromAbove
  // [s] no trigger before: a re-opened hand first opens (its closed tips are in the palm ray)
  double triggers_from_ = 0.0;
  bool occlude_answered_ = false;  // a reopen followed an occluded close: beta_occlude is spent
  Eigen::Vector3d palm_grasp_ = Eigen::Vector3d::Zero();  // [m] palm at the grasp pose, world
  double grasp_depth_ = 0.0;                              // [m] palm -> object centre at the grasp
  std::array<FingerVector, 2> open_q_{};                  // the open hand of this approach
  bool have_object_ = false;                              // an object estimate from the contacts
  ObjectEstimate object_{};
  std::optional<SeenCircle> seen_between_;  // the widest circle both inward rays saw, this approach
  // [m] gripper y of what a blocked finger's forward ray saw when beta_occlude fired with nothing
  // in the palm ray's view (where the reaim re-grasp steps the hand)
  std::optional<double> blocked_y_;
};

}  // namespace rg
