#include "control/grasp_controller.h"

#include <algorithm>
#include <cmath>

#include "control/arm_reach.h"
#include "control/finger_ik.h"
#include "control/grasp_evaluator.h"
#include "control/joint_move.h"
#include "control/potential_field.h"
#include "core/error.h"

namespace rg {
namespace {
// [m] a palm ray's hit this much beyond a finger link's surface is still taken to be on that
// finger: the ray's noise (3 mm) three times over, and the links' fillets
constexpr double kPalmRayFingerMargin = 0.01;
}  // namespace

const char* to_string(GraspPhase phase) {
  switch (phase) {
    case GraspPhase::kApproach:
      return "approach";
    case GraspPhase::kAim:
      return "aim";
    case GraspPhase::kClosing:
      return "closing";
    case GraspPhase::kRegrasp:
      return "regrasp";
    case GraspPhase::kLift:
      return "lift";
    case GraspPhase::kTransport:
      return "transport";
    case GraspPhase::kPlace:
      return "place";
    case GraspPhase::kRelease:
      return "release";
    case GraspPhase::kRetract:
      return "retract";
    case GraspPhase::kDone:
      return "done";
    case GraspPhase::kFailed:
      break;
  }
  return "failed";
}

const char* to_string(TransitPath path) {
  switch (path) {
    case TransitPath::kNone:
      return "none";
    case TransitPath::kJoint:
      return "joint";
    case TransitPath::kJointOver:
      return "joint_over";
    case TransitPath::kLine:
      return "line";
    case TransitPath::kJointSweeping:
      break;
  }
  return "joint_sweeping";
}

namespace {

Eigen::Vector3d yaw_axis(double yaw) { return {std::cos(yaw), std::sin(yaw), 0.0}; }

}  // namespace

GraspController::GraspController(const PlatformGeometry& geometry,
                                 const GraspControllerConfig& config)
    : geometry_(geometry),
      config_(config),
      tracker_(geometry.arm, config.arm, config.swivel),
      input_guard_(geometry),
      bounds_(geometry) {
  for (Finger f : {kLeft, kRight}) {
    const TipTarget& t = config_.nominal_tip;
    const double y = finger_side(f) * t.y;
    const FingerIkResult r = solve_finger_ik_within_limits(geometry_.finger, f, t.x, y, t.heading);
    nominal_q_[f] = r.q;
    if (!r.reachable) ++nominal_unreachable_;
    const TipTarget& w = config_.release_tip;
    const FingerIkResult open =
        solve_finger_ik_within_limits(geometry_.finger, f, w.x, finger_side(f) * w.y, w.heading);
    release_q_[f] = open.q;
    if (!open.reachable) ++nominal_unreachable_;
  }
  open_q_ = nominal_q_;
}

void GraspController::start(const RobotState& state, const Goal& goal) {
  started_ = true;
  goal_id_ = goal.id;
  goal_ = goal;
  status_ = GraspStatus{};
  status_.ik_unreachable = nominal_unreachable_;
  tracker_.reset(state.arm_q);
  last_update_time_ = -1.0;
  have_object_ = false;
  seen_between_.reset();
  blocked_y_.reset();
  retract_failed_ = false;
  plan_ = RegraspPlan{};
  // approach: from where the palm is, to a point behind the grasp pose, then straight in
  const FramePose palm = palm_pose(geometry_.arm, to_arm_vector(state.arm_q));
  const double yaw0 = std::atan2(palm.R(1, 0), palm.R(0, 0));
  const Eigen::Vector3d axis = yaw_axis(goal.approach_yaw);
  const Eigen::Vector3d target(goal.target.data());
  from_above_ = goal.approach == GraspApproach::kFromAbove;
  grasp_depth_ = from_above_ && goal.palm_depth > 0 ? goal.palm_depth : config_.task.grasp_depth;
  palm_grasp_ = target - grasp_depth_ * axis;
  occlude_answered_ = false;
  triggers_from_ = state.time;
  open_q_ = nominal_q_;
  if (from_above_) {
    // the tips open around the object at its centre line, the gap the planner asked for
    const double tip_y = 0.5 * goal.open_gap + geometry_.finger.tip_radius;
    for (Finger f : {kLeft, kRight}) {
      open_q_[f] = reach(f, grasp_depth_, finger_side(f) * tip_y, 0.0);
    }
  }
  plan_approach(state, {palm.p, yaw0}, state.time);
  finger_mode_ = FingerMode::kOpenWithFields;
  enter(GraspPhase::kApproach, state.time);
}

double GraspController::approach_time(double distance) const {
  return min_jerk_duration(distance, config_.task.approach_speed,
                           config_.task.approach_acceleration);
}

void GraspController::plan_approach(const RobotState& state, const CartesianWaypoint& from,
                                    double time) {
  // side: straight in along the heading; from above: straight down onto the object. The arm
  // reaches the pre-grasp by one of the TransitPath kinds (grasp_phase.h), then goes straight
  // in; the straight segment is shortened in quarters when the arm cannot follow it (the
  // pre-grasp behind a near object leaves the workspace first)
  in_transit_ = false;
  // the fallback: the longest reachable approach whose joint transit sweeps ahead (counted)
  std::optional<ApproachPlan> sweeping;
  for (int quarters = 4; quarters >= 1; --quarters) {
    const std::optional<ApproachPlan> plan =
        straight_approach(0.25 * quarters * config_.task.approach_distance);
    if (!plan) continue;
    status_.approach_distance = plan->distance;
    // the hand may not pass the plane its tips reach at the pre-grasp before the approach
    const Eigen::Vector3d toward =
        from_above_ ? Eigen::Vector3d(0, 0, -1) : yaw_axis(goal_.approach_yaw);
    const double plane = hand_ahead(plan->pre_q, toward) + kTransitMargin;
    if (transit_over_objects(state, *plan, toward, plane, time)) return;
    const JointMove joint(geometry_.arm, to_arm_vector(state.arm_q), plan->pre_q,
                          config_.arm_speed_fraction);
    // else straight there in joint space, if the hand stays behind the plane
    if (joint_move_clear(joint, toward, plane)) {
      begin_transit(joint, plan->pre_q, plan->approach, time, TransitPath::kJoint);
      return;
    }
    if (transit_along_palm_line(from, *plan, time)) return;
    if (!sweeping) sweeping = plan;
  }
  if (sweeping && sweeping->distance > 0) {
    const JointMove joint(geometry_.arm, to_arm_vector(state.arm_q), sweeping->pre_q,
                          config_.arm_speed_fraction);
    begin_transit(joint, sweeping->pre_q, sweeping->approach, time, TransitPath::kJointSweeping);
    status_.approach_distance = sweeping->distance;
    ++status_.plans_unreachable;
    return;
  }
  approach_unplanned(from, time);
}

std::optional<GraspController::ApproachPlan> GraspController::straight_approach(
    double distance) const {
  const Eigen::Vector3d pre =
      from_above_ ? Eigen::Vector3d(palm_grasp_ + Eigen::Vector3d(0, 0, distance))
                  : Eigen::Vector3d(palm_grasp_ - distance * yaw_axis(goal_.approach_yaw));
  SwivelSelector at_pre(config_.swivel);
  const ArmIkResult pre_q = at_pre.solve(geometry_.arm, pre, goal_.approach_yaw, 0.0);
  if (!pre_q.success) return std::nullopt;
  CartesianTrajectory approach({pre, goal_.approach_yaw});
  approach.add({palm_grasp_, goal_.approach_yaw}, approach_time(distance));
  TrajectoryReach r;
  const CartesianTrajectory fitted = fit_joint_speeds(
      geometry_.arm, approach, config_.control_period, at_pre, config_.arm_speed_fraction, r);
  if (!r.reachable) return std::nullopt;
  return ApproachPlan{distance, pre, pre_q.q, fitted};
}

bool GraspController::transit_over_objects(const RobotState& state, const ApproachPlan& plan,
                                           const Eigen::Vector3d& toward, double plane,
                                           double time) {
  // over the objects: in joint space to above the pre-grasp at the planner's clearance
  // height, straight down to it, then the approach (the hand travels high, clear of the
  // objects and of the bin it waited by, and comes down where nothing is)
  if (!std::isfinite(goal_.transit_clear_z) || from_above_) return false;
  // a joint move sags between its ends: the first of a few heights it clears all the way
  for (double extra : kOverHeights) {
    const Eigen::Vector3d up(
        plan.pre.x(), plan.pre.y(),
        std::max(plan.pre.z(), goal_.transit_clear_z + kHandBelowPalm + extra));
    SwivelSelector at_up(config_.swivel);
    const ArmIkResult up_q = at_up.solve(geometry_.arm, up, goal_.approach_yaw, 0.0);
    if (!up_q.success) continue;
    const JointMove over(geometry_.arm, to_arm_vector(state.arm_q), up_q.q,
                         config_.arm_speed_fraction);
    if (!joint_move_clear(over, toward, plane)) continue;
    CartesianTrajectory down({up, goal_.approach_yaw});
    down.add({plan.pre, goal_.approach_yaw}, 0.0, config_.task.transport);
    down.add({palm_grasp_, goal_.approach_yaw}, approach_time(plan.distance));
    TrajectoryReach dr;
    const CartesianTrajectory down_fitted = fit_joint_speeds(
        geometry_.arm, down, config_.control_period, at_up, config_.arm_speed_fraction, dr);
    if (!dr.reachable) continue;
    begin_transit(over, up_q.q, down_fitted, time, TransitPath::kJointOver);
    triggers_from_ = trajectory_t0_ + down_fitted.segment_start_time(1);
    return true;
  }
  return false;
}

bool GraspController::transit_along_palm_line(const CartesianWaypoint& from,
                                              const ApproachPlan& plan, double time) {
  // a straight palm line from where the palm is, then the approach, no trigger before its end
  CartesianTrajectory line(from);
  line.add({plan.pre, goal_.approach_yaw}, 0.0, config_.task.transport);
  line.add({palm_grasp_, goal_.approach_yaw}, approach_time(plan.distance));
  TrajectoryReach lr;
  const CartesianTrajectory line_fitted =
      fit_joint_speeds(geometry_.arm, line, config_.control_period, tracker_.swivel_selector(),
                       config_.arm_speed_fraction, lr);
  // (a line past the shoulder's axis swings the elbow over: a swivel jump the arm lags behind)
  if (!lr.reachable || lr.swivel_jumps != 0) return false;
  trajectory_ = line_fitted;
  trajectory_t0_ = time;
  triggers_from_ = time + line_fitted.segment_start_time(1);
  status_.transit = TransitPath::kLine;
  return true;
}

void GraspController::approach_unplanned(const CartesianWaypoint& from, double time) {
  // none is: run the full approach from where the palm is, its held samples counted
  const double distance = config_.task.approach_distance;
  trajectory_.reset(from);
  trajectory_.add(
      {from_above_ ? Eigen::Vector3d(palm_grasp_ + Eigen::Vector3d(0, 0, distance))
                   : Eigen::Vector3d(palm_grasp_ - distance * yaw_axis(goal_.approach_yaw)),
       goal_.approach_yaw},
      0.0, config_.task.transport);
  trajectory_.add({palm_grasp_, goal_.approach_yaw}, approach_time(distance));
  trajectory_t0_ = time;
  status_.approach_distance = distance;
  ++status_.plans_unreachable;
}

void GraspController::begin_transit(const JointMove& move, const ArmVector& end_q,
                                    const CartesianTrajectory& after, double time,
                                    TransitPath path) {
  transit_ = move;
  transit_end_q_ = end_q;
  transit_t0_ = time;
  in_transit_ = true;
  trajectory_ = after;
  trajectory_t0_ = time + move.duration();
  status_.transit = path;
}

bool GraspController::hand_clear(const ArmVector& q, const Eigen::Vector3d& toward,
                                 double plane) const {
  // above the planner's clearance height the hand may cross the plane (over the objects)
  const FramePose palm = palm_pose(geometry_.arm, q);
  const auto clear = [&](const Eigen::Vector3d& p) {
    return p.dot(toward) <= plane || p.z() - kHandBelowPalm > goal_.transit_clear_z;
  };
  if (!clear(palm.p)) return false;
  for (Finger f : {kLeft, kRight}) {
    const Eigen::Vector3d tip = finger_forward_kinematics(geometry_.finger, f, open_q_[f]).tip;
    if (!clear(palm.p + palm.R * tip)) return false;
  }
  return true;
}

double GraspController::hand_ahead(const ArmVector& q, const Eigen::Vector3d& toward) const {
  const FramePose palm = palm_pose(geometry_.arm, q);
  double ahead = palm.p.dot(toward);
  for (Finger f : {kLeft, kRight}) {
    const Eigen::Vector3d tip = finger_forward_kinematics(geometry_.finger, f, open_q_[f]).tip;
    ahead = std::max(ahead, (palm.p + palm.R * tip).dot(toward));
  }
  return ahead;
}

bool GraspController::joint_move_clear(const JointMove& move, const Eigen::Vector3d& toward,
                                       double plane) const {
  ArmVector q, qd;
  const int n = std::max(2, static_cast<int>(std::ceil(move.duration() / kTransitCheckPeriod)));
  for (int i = 0; i <= n; ++i) {
    move.sample(move.duration() * i / n, q, qd);
    if (!hand_clear(q, toward, plane)) return false;
  }
  return true;
}

bool GraspController::check_plan() {
  TrajectoryReach r;
  const CartesianTrajectory fitted =
      fit_joint_speeds(geometry_.arm, trajectory_, config_.control_period,
                       tracker_.swivel_selector(), config_.arm_speed_fraction, r);
  if (!r.reachable) {
    ++status_.plans_unreachable;
  } else {
    trajectory_ = fitted;
  }
  return r.reachable;
}

void GraspController::reopen(double time, RegraspReason reason) {
  // a blocked finger with nothing in the palm's view (grasp.reaim_blocked): the object stands
  // ahead of that finger, not between the tips, and going on would push it; the hand steps
  // sideways first
  const bool reaim = blocked_y_.has_value();
  const RegraspKind kind = reaim ? RegraspKind::kReaim : RegraspKind::kReopen;
  status_.regrasp_kinds[status_.regrasps % status_.regrasp_kinds.size()] = kind;
  status_.regrasp_reasons[status_.regrasps % status_.regrasp_reasons.size()] = reason;
  ++status_.regrasps;
  occlude_answered_ = status_.trigger == TriggerCause::kOcclude || occlude_answered_;
  status_.trigger = TriggerCause::kNone;
  have_object_ = false;
  seen_between_.reset();
  open_q_ = nominal_q_;
  // the hand opens where it is (its closed tips sit in the palm ray: no trigger meanwhile),
  // then goes on to the grasp pose at the approach speed. It opens under its position gains
  // alone, the fields back on once it goes on: a field that acts while a finger is still
  // opening (the blocked finger's forward ray is within d_fwd_thresh of the object) softens its
  // flexion 20-fold (FieldCompliance::kp_scale), and the joints' friction then stalls it short
  // of the open pose (0.04 N m at 0.125 N m/rad: 0.3 rad), its tip ~3 cm inwards
  finger_mode_ = FingerMode::kOpen;
  trajectory_.reset({arm_sample_.p, arm_sample_.yaw});
  trajectory_.add({arm_sample_.p, arm_sample_.yaw}, config_.grasp.regrasp_move_time);
  double sideways_time = 0.0;
  if (reaim) {
    // straight sideways, so the blocked tip passes beside the object, not into it; the grasp
    // pose moves with the hand: the object, not the commanded location, is now the target
    const Eigen::Vector3d axis = yaw_axis(goal_.approach_yaw);
    const Eigen::Vector3d shift = *blocked_y_ * Eigen::Vector3d(-axis.y(), axis.x(), 0.0);
    sideways_time = min_jerk_duration(shift.norm(), config_.task.approach_speed,
                                      config_.task.approach_acceleration);
    trajectory_.add({arm_sample_.p + shift, arm_sample_.yaw}, sideways_time);
    palm_grasp_ += shift;
    blocked_y_.reset();
  }
  triggers_from_ = time + config_.grasp.regrasp_move_time + sideways_time;
  const double distance = (palm_grasp_ - trajectory_.sample(trajectory_.duration()).p).norm();
  trajectory_.add(
      {palm_grasp_, goal_.approach_yaw},
      min_jerk_duration(distance, config_.task.approach_speed, config_.task.approach_acceleration));
  trajectory_t0_ = time;
  check_plan();
  enter(GraspPhase::kApproach, time);
}

void GraspController::enter(GraspPhase phase, double time) {
  status_.phase = phase;
  phase_start_ = time;
}

void GraspController::hold_arm(double time) {
  trajectory_.reset({arm_sample_.p, arm_sample_.yaw});
  trajectory_t0_ = time;
}

JointCommand GraspController::update(const RobotState& measured,
                                     const SensorFrame& measured_sensors, const Goal& goal) {
  // bad readings never reach the state machine, bad commands never leave it
  const RobotState& state = input_guard_.state(measured);
  const SensorFrame& sensors = input_guard_.sensors(measured_sensors);
  if (!started_ || goal.id != goal_id_) start(state, goal);
  for (Finger f : {kLeft, kRight}) {
    q_[f] = finger_joints(state.finger_q, f);
    qd_[f] = finger_joints(state.finger_qd, f);
    frames_[f] = finger_forward_kinematics(geometry_.finger, f, q_[f]);
    jac_[f] = fingertip_jacobian(frames_[f]);
    tip_speed_[f] = (jac_[f] * qd_[f]).norm();
    q_tip_[f] = fingertip_angle(geometry_.finger, f, frames_[f]);
  }
  if (in_transit_ && state.time - transit_t0_ >= transit_.duration()) {
    // at the pre-grasp: the Cartesian approach goes on from the transit's end configuration
    in_transit_ = false;
    std::array<double, kArmJoints> q_end{};
    for (int i = 0; i < kArmJoints; ++i) q_end[i] = transit_end_q_[i];
    tracker_.reset(q_end);
  }
  step_phase(state, sensors);

  JointCommand cmd;
  const double dt = last_update_time_ < 0 ? 0.0 : state.time - last_update_time_;
  last_update_time_ = state.time;
  if (in_transit_) {
    ArmVector q, qd;
    transit_.sample(state.time - transit_t0_, q, qd);
    tracker_.track_joints(q, qd, state.arm_q, {}, cmd);
    const FramePose palm = palm_pose(geometry_.arm, q);
    arm_sample_ = CartesianSample{};
    arm_sample_.p = palm.p;
    arm_sample_.yaw = std::atan2(palm.R(1, 0), palm.R(0, 0));
  } else {
    arm_sample_ = trajectory_.sample(state.time - trajectory_t0_);
    tracker_.track(arm_sample_, state.arm_q, {}, dt, cmd);
  }
  status_.arm_ik_held = tracker_.held();
  status_.arm_swivel_jumps = tracker_.swivel_jumps();
  fingers(state, sensors, cmd);
  bounds_.apply(cmd, state);
  return cmd;
}

void GraspController::trigger(TriggerCause cause, const SensorFrame& sensors, double time) {
  status_.trigger = cause;
  status_.trigger_time = time;
  blocked_y_.reset();
  if (cause == TriggerCause::kOcclude && config_.reflexes.regrasp && config_.grasp.reaim_blocked &&
      sensors.proximity[kPalm] >= config_.reflex.d_far) {
    blocked_y_ = blocked_lateral(sensors);
  }
  hold_arm(time);
  enter(GraspPhase::kClosing, time);
  if (config_.reflexes.contour_following && !from_above_) {
    // aim the close at the object the proximity sensors see: its near surface is d_palm ahead
    // of the palm ToF, its radius is what the inward rays leave of the gap between the tips
    const ReflexParams& p = config_.reflex;
    const double d_palm = sensors.proximity[kPalm];
    if (d_palm < p.d_far) {
      // the widest circle the inward rays saw on this approach, this tick's included, else one
      // of the default radius on the palm's axis
      SeenCircle circle{0.0, config_.grasp.default_radius};
      if (seen_between_) {
        circle = *seen_between_;
        if (circle.radius_clamped || palm_ray_beside(circle)) ++status_.aim_circle_limited;
      } else {
        ++status_.aim_assumed;
      }
      const double x_aim = geometry_.palm.tof_x + d_palm + centre_beyond_palm_hit(circle);
      for (Finger f : {kLeft, kRight}) {
        move_from_[f] = q_[f];
        move_to_[f] = reach(f, x_aim, frames_[f].tip.y(), 0.0);
      }
      move_t0_ = time;
      finger_mode_ = FingerMode::kMove;
      enter(GraspPhase::kAim, time);
      return;
    }
  }
  const bool localised = sensors.proximity[kPalm] < config_.reflex.d_far ||
                         sensors.proximity[kInL] < config_.reflex.d_in_thresh ||
                         sensors.proximity[kInR] < config_.reflex.d_in_thresh;
  if ((!config_.reflexes.evaluation || !localised) && !from_above_) {
    // the baseline: a simple closing maneuver without feedback (Sec. V-A), every flexion joint
    // driven towards the closed pose; the object stops the fingers and the position error
    // under kp_flex is the grip. The reflex controllers close the same way when no sensor
    // places the object (a target trigger with the object beside the palm ray and behind the
    // tips): a squeeze on the tips' line would close in front of it
    for (Finger f : {kLeft, kRight}) {
      move_from_[f] = q_[f];
      move_to_[f] = q_[f];
      for (int j : {static_cast<int>(kMcp), static_cast<int>(kPip), static_cast<int>(kDip)}) {
        move_to_[f][j] = std::min(q_[f][j] + config_.grasp.flex_close, geometry_.finger.q_max[j]);
      }
    }
    move_t0_ = time;
    finger_mode_ = FingerMode::kFlexClose;
    return;
  }
  start_squeeze();
}

FingerVector GraspController::reach(Finger f, double x, double y, double heading) {
  const FingerIkResult r = solve_finger_ik_within_limits(geometry_.finger, f, x, y, heading);
  if (!r.reachable) ++status_.ik_unreachable;
  return r.q;
}

std::array<ContactGeometry, 2> GraspController::inward_surface(const SensorFrame& sensors) const {
  std::array<ContactGeometry, 2> seen;
  for (Finger f : {kLeft, kRight}) {
    // what the inward ray sees: a surface point straight across from the tip
    const double d_in = f == kLeft ? sensors.proximity[kInL] : sensors.proximity[kInR];
    if (d_in < config_.reflex.d_in_thresh) {
      const Eigen::Vector3d e_in = frames_[f].sensor_rotation.col(2);
      seen[f].in_contact = true;
      seen[f].point = frames_[f].tip + (geometry_.finger.tip_radius + d_in) * e_in;
      seen[f].normal = e_in;
    }
  }
  return seen;
}

std::optional<double> GraspController::blocked_lateral(const SensorFrame& sensors) const {
  const FingerGeometry& g = geometry_.finger;
  double sum = 0.0;
  int blocked = 0;
  for (Finger f : {kLeft, kRight}) {
    const double d_fwd = f == kLeft ? sensors.proximity[kFwdL] : sensors.proximity[kFwdR];
    if (!(d_fwd < config_.reflex.d_occlude)) continue;
    const Eigen::Vector3d along = frames_[f].sensor_rotation.col(0);
    const Eigen::Vector3d inward = frames_[f].sensor_rotation.col(2);
    const Eigen::Vector3d origin =
        frames_[f].joint_origin[kDip] + g.fwd_tof_along * along - g.fwd_tof_out * inward;
    // the ray's hit is on the object's near surface; where the ray passes its centre is unknown
    // (within a radius to either side, which the open hand's capture absorbs), so the centre is
    // taken level with the hit, not further along the ray, which leans outwards with the open
    // distal link
    sum += (origin + d_fwd * along).y();
    ++blocked;
  }
  if (blocked == 0) return std::nullopt;
  return sum / blocked;
}

void GraspController::observe_between_tips(const SensorFrame& sensors) {
  const std::array<ContactGeometry, 2> seen = inward_surface(sensors);
  if (seen[kLeft].in_contact && seen[kRight].in_contact) {
    // the tips pass the object's widest line before beta_near fires (that line is then at most
    // 21 + 50 + r = 103.5 mm ahead of the finger bases, the open tips at 123.7 mm): the widest
    // pair is its diameter. The last pair, a chord beyond that line, put the aim short of the
    // centre and the pinch behind it, and the cup crept out on the carry. A hand stopped short
    // of the line has its widest pair last anyway
    const SeenCircle c = circle_between_tips(seen, 0.01, 0.08);
    if (!seen_between_ || c.radius > seen_between_->radius) seen_between_ = c;
  }
}

void GraspController::start_squeeze() {
  still_since_ = -1.0;
  for (Finger f : {kLeft, kRight}) {
    squeeze_heading_[f] = finger_heading(q_[f]);
    squeeze_hold_[f] = frames_[f].tip;
    squeeze_slide_[f].setZero();
  }
  finger_mode_ = FingerMode::kSqueeze;
}

void GraspController::step_phase(const RobotState& state, const SensorFrame& sensors) {
  const double t = state.time;
  switch (status_.phase) {
    case GraspPhase::kApproach:
      step_approach(sensors, t);
      break;
    case GraspPhase::kAim:
      step_aim(t);
      break;
    case GraspPhase::kClosing:
      step_closing(sensors, t);
      break;
    case GraspPhase::kRegrasp:
      step_regrasp(t);
      break;
    case GraspPhase::kLift:
    case GraspPhase::kTransport:
    case GraspPhase::kPlace:
      step_carry(t);
      break;
    case GraspPhase::kRelease: {
      // the hand withdraws once it has opened and neither tip still presses on the object (at
      // most twice the opening time: a tip that reads a force it cannot shed is not waited on)
      const double open_for = t - phase_start_;
      const bool pressed = std::abs(sensors.tip[kLeft].force[2]) > config_.reflex.gamma_f ||
                           std::abs(sensors.tip[kRight].force[2]) > config_.reflex.gamma_f;
      if (open_for >= config_.task.release_time &&
          (!pressed || open_for >= 2.0 * config_.task.release_time)) {
        begin_retract(t, false);
      }
      break;
    }
    case GraspPhase::kRetract:
      if (t - trajectory_t0_ >= trajectory_.duration()) {
        status_.phase = retract_failed_ ? GraspPhase::kFailed : GraspPhase::kDone;
      }
      break;
    case GraspPhase::kDone:
    case GraspPhase::kFailed:
      break;
  }
  if (status_.phase != GraspPhase::kApproach) status_.field_active = {};
}

void GraspController::step_approach(const SensorFrame& sensors, double t) {
  if (finger_mode_ == FingerMode::kOpen && t >= triggers_from_) {
    finger_mode_ = FingerMode::kOpenWithFields;  // re-opened (reopen): the fields act again
  }
  // the triggers of eq. (6) act on the approach to the target, not on the transit there
  if (!in_transit_) observe_between_tips(sensors);
  if (config_.reflexes.triggering && !from_above_ && !in_transit_ && t >= triggers_from_) {
    TriggerConditions conditions = trigger_conditions(sensors, q_tip_, config_.reflex);
    if (occlude_answered_) conditions.occlude = false;
    const TriggerCause cause = trigger_cause(conditions);
    if (cause != TriggerCause::kNone) {
      trigger(cause, sensors, t);
      return;
    }
  }
  if (t - trajectory_t0_ >= trajectory_.duration()) trigger(TriggerCause::kTarget, sensors, t);
}

void GraspController::step_aim(double t) {
  // the open hand moves its tips to the object's widest line, then closes
  if (t - move_t0_ >= config_.grasp.regrasp_move_time) {
    start_squeeze();
    enter(GraspPhase::kClosing, t);
  }
}

void GraspController::step_closing(const SensorFrame& sensors, double t) {
  const double elapsed = t - phase_start_;
  if (!config_.reflexes.evaluation || from_above_) {
    // the baseline: no feedback, lift after a fixed closing time (and the from-above close:
    // eq. (10) expects the side contacts of a horizontal grasp, not a flared wall's)
    if (elapsed >= config_.grasp.baseline_close_time) {
      status_.grasp_time = t;
      begin_transport(t);
    }
    return;
  }
  const GraspEvaluation eval = evaluate_grasp(sensors, tip_speed_, config_.reflex);
  // an attempt has ended when both tips have stopped for settle_time; below gamma_v alone a tip
  // may still be closing on the object, and a re-grasp planned then sees one contact of two
  const double stopped = config_.grasp.stopped_speed;
  if (tip_speed_[0] >= stopped || tip_speed_[1] >= stopped) {
    still_since_ = -1.0;
  } else if (still_since_ < 0) {
    still_since_ = t;
  }
  const bool settled = still_since_ >= 0 && t - still_since_ >= config_.grasp.settle_time;
  const bool accept = eval.success();  // eq. (10), as the paper
  if (accept && elapsed >= config_.grasp.min_close_time) {
    status_.grasp_time = t;
    begin_transport(t);
  } else if (t - status_.trigger_time > config_.reflex.t_fail) {
    begin_retract(t, true);
  } else if (elapsed >= config_.grasp.min_close_time && settled) {
    end_settled_close(sensors, t);
  }
}

void GraspController::end_settled_close(const SensorFrame& sensors, double t) {
  const bool touching = sensors.tip[0].in_contact || sensors.tip[1].in_contact;
  const bool closed =
      q_tip_[0] < config_.grasp.empty_q_tip && q_tip_[1] < config_.grasp.empty_q_tip;
  const bool early = status_.trigger != TriggerCause::kTarget;
  const bool may_regrasp =
      config_.reflexes.regrasp && !from_above_ && status_.regrasps < config_.grasp.max_regrasps;
  if (!touching && closed && early && may_regrasp) {
    reopen(t, RegraspReason::kEmptyEarly);
  } else if (!touching && closed) {
    status_.failed_empty = true;
    begin_retract(t, true);
  } else if (may_regrasp && begin_regrasp(sensors, t) == RegraspStart::kNoPlan && early) {
    // an early close stopped on something the contacts do not place as one object (a
    // neighbour in a finger's lane, the shelf): re-open and go on to the target, as after
    // an empty close
    reopen(t, RegraspReason::kBlockedEarly);
  }
}

void GraspController::step_regrasp(double t) {
  if (t - status_.trigger_time > config_.reflex.t_fail) {
    begin_retract(t, true);
  } else if (t - move_t0_ >= config_.grasp.regrasp_move_time) {
    if (++plan_waypoint_ < plan_.waypoints) {
      start_move(plan_waypoint_, t);
    } else {
      object_.centre = plan_.squeeze_centre;
      have_object_ = true;
      start_squeeze();
      enter(GraspPhase::kClosing, t);
    }
  }
}

void GraspController::step_carry(double t) {
  // one trajectory: the lift's segment, the transport's, the lowering's last
  const double tt = t - trajectory_t0_;
  if (tt >= trajectory_.duration()) {
    finger_mode_ = FingerMode::kOpen;
    open_q_ = release_q_;
    enter(GraspPhase::kRelease, t);
  } else if (tt >= trajectory_.segment_start_time(trajectory_.size() - 1)) {
    status_.phase = GraspPhase::kPlace;
  } else if (tt >= trajectory_.segment_start_time(1)) {
    status_.phase = GraspPhase::kTransport;
  }
}

bool GraspController::palm_ray_on_finger(double d_palm) const {
  // within a link's radius and the ray's noise of one of a finger's segments (base, proximal,
  // middle, distal), the palm ray's hit is on that finger: a link or a tip closed across the
  // palm's axis, not an object
  const Eigen::Vector3d hit(geometry_.palm.tof_x + d_palm, 0.0, 0.0);
  for (Finger f : {kLeft, kRight}) {
    const FingerFrames& fr = frames_[f];
    const std::array<Eigen::Vector3d, 5> chain = {fr.joint_origin[kAbd], fr.joint_origin[kMcp],
                                                  fr.joint_origin[kPip], fr.joint_origin[kDip],
                                                  fr.tip};
    for (int k = 0; k + 1 < static_cast<int>(chain.size()); ++k) {
      const Eigen::Vector3d seg = chain[k + 1] - chain[k];
      const double t = std::clamp((hit - chain[k]).dot(seg) / seg.squaredNorm(), 0.0, 1.0);
      if ((chain[k] + t * seg - hit).norm() < geometry_.finger.tip_radius + kPalmRayFingerMargin) {
        return true;
      }
    }
  }
  return false;
}

GraspController::RegraspStart GraspController::begin_regrasp(const SensorFrame& sensors,
                                                             double time) {
  const ReflexParams& p = config_.reflex;
  std::array<ContactGeometry, 2> contacts;
  for (Finger f : {kLeft, kRight}) {
    contacts[f] = contact_geometry(geometry_.finger, frames_[f], sensors.tip[f]);
  }
  object_ = estimate_object(contacts, inward_surface(sensors));
  const bool untouched = !contacts[kLeft].in_contact && !contacts[kRight].in_contact;
  const double d_palm = sensors.proximity[kPalm];
  bool from_palm = false;
  if (!object_.valid && untouched && seen_between_ && d_palm < p.d_far &&
      !palm_ray_on_finger(d_palm)) {
    // the tips touch nothing, yet the object both inward rays saw between them on this approach
    // is in the palm ray's view: it lies behind them, the tips closed in front of it and caged
    // it against the palm. Sec. IV-C plans from contact frames; with none, the object is that
    // circle beyond the palm ray's hit, as the aim takes it. Without a circle seen between the
    // tips the palm ray may be on the closed fingers' links
    const SeenCircle circle = *seen_between_;
    object_.valid = true;
    object_.radius = circle.radius;
    object_.centre = Eigen::Vector3d(geometry_.palm.tof_x + d_palm + centre_beyond_palm_hit(circle),
                                     circle.y, 0.0);
    from_palm = true;
  }
  if (!object_.valid) return RegraspStart::kNoPlan;
  // antipodal contacts that the palm sees: the grasp is geometrically fine, keep squeezing
  const bool antipodal = object_.two_contacts && object_.antipodal_error[0] < p.gamma_a &&
                         object_.antipodal_error[1] < p.gamma_a;
  if (antipodal && sensors.proximity[kPalm] < p.d_far) return RegraspStart::kKeepSqueezing;
  plan_ =
      plan_regrasp(object_, {frames_[kLeft].tip, frames_[kRight].tip}, p, config_.regrasp_geometry);
  if (plan_.kind == RegraspKind::kNone) return RegraspStart::kNoPlan;
  if (from_palm) {
    // only an object behind both tips is what this estimate is for; one the palm ray puts
    // beyond them is no cage (and may be the other finger), so the close ends as it did
    if (plan_.reason == RegraspReason::kBehindSmall) {
      plan_.reason = RegraspReason::kUntouchedSmall;
    } else if (plan_.reason == RegraspReason::kBehindLarge) {
      plan_.reason = RegraspReason::kUntouchedLarge;
    } else {
      plan_ = RegraspPlan{};
      return RegraspStart::kNoPlan;
    }
  }
  status_.regrasp_kinds[status_.regrasps % status_.regrasp_kinds.size()] = plan_.kind;
  status_.regrasp_reasons[status_.regrasps % status_.regrasp_reasons.size()] = plan_.reason;
  ++status_.regrasps;
  plan_waypoint_ = 0;
  blocked_y_.reset();  // the close touched what it places: no longer a blocked finger
  start_move(0, time);
  enter(GraspPhase::kRegrasp, time);
  return RegraspStart::kPlanned;
}

void GraspController::start_move(int waypoint, double time) {
  move_t0_ = time;
  have_object_ = true;
  object_.centre = plan_.squeeze_centre;
  if (waypoint == plan_.squeeze_waypoint) {
    // pull: keep squeezing while the line the tips are held on slides towards the palm
    start_squeeze();
    for (Finger f : {kLeft, kRight}) {
      const TipTarget& target = plan_.target[waypoint][f];
      squeeze_slide_[f] = Eigen::Vector3d(target.x - frames_[f].tip.x(), 0.0, 0.0);
    }
    return;
  }
  for (Finger f : {kLeft, kRight}) {
    const TipTarget& target = plan_.target[waypoint][f];
    move_from_[f] = q_[f];
    move_to_[f] = reach(f, target.x, target.y, target.heading);
  }
  finger_mode_ = FingerMode::kMove;
}

void GraspController::begin_transport(double time) {
  const TaskMotion& task = config_.task;
  const Eigen::Vector3d axis = yaw_axis(goal_.approach_yaw);
  const Eigen::Vector3d side(-axis.y(), axis.x(), 0.0);
  // where the object sits in the hand: the reflex controllers know it from their contacts,
  // the baseline assumes the commanded grasp depth
  double depth = grasp_depth_, lateral = 0.0;
  if (config_.reflexes.evaluation && have_object_) {
    depth = object_.centre.x();
    lateral = object_.centre.y();
  }
  const Eigen::Vector3d place(goal_.place.data());
  // lifted (and carried) high enough that the object clears the others (Goal::carry_clear_z)
  Eigen::Vector3d lifted = arm_sample_.p + Eigen::Vector3d(0, 0, task.lift_height);
  lifted.z() = std::max(lifted.z(), goal_.carry_clear_z);
  // the quickest reachable of: the hand at the place turned as it was grasped, or pointing
  // away from the shoulder (a place beside the arm is reached from the front); each straight
  // across, or through a point in front of the shoulder
  const double radial = std::atan2(place.y(), place.x());
  CartesianTrajectory best;
  double best_duration = -1.0;
  for (double yaw : {goal_.approach_yaw, radial}) {
    const Eigen::Vector3d a = yaw_axis(yaw), across(-a.y(), a.x(), 0.0);
    Eigen::Vector3d palm_place = place - depth * a - lateral * across;
    palm_place.z() = place.z() + task.place_clearance;
    Eigen::Vector3d above = palm_place + Eigen::Vector3d(0, 0, task.lift_height);
    above.z() = std::max(above.z(), goal_.carry_clear_z);
    // the held object's centre where the carry starts and where it ends
    const Eigen::Vector3d held_start = lifted + depth * axis + lateral * side;
    const Eigen::Vector3d held_end = above + depth * a + lateral * across;
    for (bool via_front : {false, true}) {
      CartesianTrajectory path({arm_sample_.p, arm_sample_.yaw});
      path.add({lifted, goal_.approach_yaw}, 0.0, task.transport);
      if (!via_front) {
        // a palm that moves straight while it turns swings the object ahead of it out on an arc,
        // by depth (1 - cos(turn / 2)): 3.4 cm on the shelf's 88 degree turn to the bin, into
        // the shelf's side wall. Through a via point on the object's way (Goal::carry_via, or
        // half way along its straight line), turned in proportion, each part's bulge is about a
        // quarter of that. (Through the front of the shoulder the palm goes as it did: with the
        // goal's via point too, that path is out of the arm's reach for targets left of it)
        Eigen::Vector3d via = 0.5 * (held_start + held_end);
        double f = 0.5;  // the share of the object's way (and of the turn) done at the via point
        if (std::isfinite(goal_.carry_via[0]) && std::isfinite(goal_.carry_via[1])) {
          via = Eigen::Vector3d(goal_.carry_via[0], goal_.carry_via[1], 0.0);
          const double to = std::hypot(via.x() - held_start.x(), via.y() - held_start.y());
          const double from = std::hypot(held_end.x() - via.x(), held_end.y() - via.y());
          f = to + from > 1e-6 ? to / (to + from) : 0.5;
          via.z() = held_start.z() + f * (held_end.z() - held_start.z());
        }
        const double via_yaw = goal_.approach_yaw + f * (yaw - goal_.approach_yaw);
        const Eigen::Vector3d h = yaw_axis(via_yaw), h_across(-h.y(), h.x(), 0.0);
        path.add({via - depth * h - lateral * h_across, via_yaw}, 0.0, task.transport,
                 task.transport_blend);
      } else {
        path.add({front_of_shoulder(lifted, above, lifted.z()), 0.5 * (goal_.approach_yaw + yaw)},
                 0.0, task.transport, task.transport_blend);
      }
      path.add({above, yaw}, 0.0, task.transport, task.transport_blend);
      path.add({palm_place, yaw}, 0.0, task.transport, task.transport_blend);
      TrajectoryReach r;
      const CartesianTrajectory fitted =
          fit_joint_speeds(geometry_.arm, path, config_.control_period, tracker_.swivel_selector(),
                           config_.arm_speed_fraction, r);
      if (r.reachable && (best_duration < 0 || fitted.duration() < best_duration)) {
        best = fitted;
        best_duration = fitted.duration();
      }
    }
  }
  hold_arm(time);
  if (best_duration >= 0) {
    trajectory_ = best;
  } else {
    // none is: the straight path at the grasp's heading runs, counted
    Eigen::Vector3d palm_place = place - depth * axis - lateral * side;
    palm_place.z() = place.z() + task.place_clearance;
    trajectory_.add({lifted, goal_.approach_yaw}, 0.0, task.transport);
    trajectory_.add({palm_place + Eigen::Vector3d(0, 0, task.lift_height), goal_.approach_yaw}, 0.0,
                    task.transport);
    trajectory_.add({palm_place, goal_.approach_yaw}, 0.0, task.transport);
    ++status_.plans_unreachable;
  }
  trajectory_t0_ = time;
  enter(GraspPhase::kLift, time);
}

void GraspController::begin_retract(double time, bool failed) {
  retract_failed_ = failed;
  finger_mode_ = FingerMode::kOpen;
  const Eigen::Vector3d axis = yaw_axis(goal_.approach_yaw);
  const Eigen::Vector3d back = arm_sample_.p - config_.task.retract_distance * axis +
                               Eigen::Vector3d(0, 0, 0.5 * config_.task.lift_height);
  hold_arm(time);
  trajectory_.add({back, goal_.approach_yaw}, 0.0, config_.task.transport);
  check_plan();
  enter(GraspPhase::kRetract, time);
}

Eigen::Vector3d GraspController::squeeze_direction(int f) const {
  if (have_object_) {
    Eigen::Vector3d d = object_.centre - frames_[f].tip;
    d.z() = 0.0;
    if (d.norm() > 1e-6) return d.normalized();
  }
  return {0.0, f == kLeft ? -1.0 : 1.0, 0.0};
}

void GraspController::finger_pose(int f, const FingerVector& q_des, double kp_scale,
                                  JointCommand& cmd) const {
  const FingerGains& g = config_.finger;
  for (int j = 0; j < kFingerJointsPerFinger; ++j) {
    const double kp = j == kAbd ? g.kp_abd : g.kp_flex * (j == kDip ? 1.0 : kp_scale);
    cmd.finger[f * kFingerJointsPerFinger + j] = {q_des[j], 0.0, kp, g.kd, 0.0};
  }
}

void GraspController::add_force(int f, const Eigen::Vector3d& force, JointCommand& cmd) const {
  // J^T F on MCP and PIP; the abduction holds its pose and DIP the fingertip's heading
  for (int j : {static_cast<int>(kMcp), static_cast<int>(kPip)}) {
    cmd.finger[f * kFingerJointsPerFinger + j].tau_ff += jac_[f].col(j).dot(force);
  }
}

void GraspController::fingers(const RobotState& state, const SensorFrame& sensors,
                              JointCommand& cmd) {
  for (Finger f : {kLeft, kRight}) {
    switch (finger_mode_) {
      case FingerMode::kOpenWithFields:
        finger_open_with_fields(f, sensors, cmd);
        break;
      case FingerMode::kOpen:
        finger_pose(f, open_q_[f], 1.0, cmd);
        break;
      case FingerMode::kSqueeze:
        finger_squeeze(f, state.time, cmd);
        break;
      case FingerMode::kFlexClose: {
        const double s = min_jerk((state.time - move_t0_) / config_.grasp.flex_close_time);
        finger_pose(f, move_from_[f] + s * (move_to_[f] - move_from_[f]), 1.0, cmd);
        break;
      }
      case FingerMode::kMove: {
        const double s = min_jerk((state.time - move_t0_) / config_.grasp.regrasp_move_time);
        finger_pose(f, move_from_[f] + s * (move_to_[f] - move_from_[f]), 1.0, cmd);
        break;
      }
    }
  }
}

void GraspController::finger_open_with_fields(Finger f, const SensorFrame& sensors,
                                              JointCommand& cmd) {
  FingerVector q_des = open_q_[f];
  if (from_above_) {
    // the fields would push the open hand off the object it straddles
    finger_pose(f, q_des, 1.0, cmd);
    return;
  }
  const ReflexSwitches& on = config_.reflexes;
  const FingertipField field =
      potential_field(finger_proximity(sensors, f),
                      {-frames_[f].sensor_rotation.col(2), frames_[f].sensor_rotation.col(0),
                       frames_[f].sensor_rotation.col(2)},
                      config_.reflex, on.collision_avoidance, on.contour_following);
  status_.field_active[f] = field.active;
  if (!field.any()) {
    finger_pose(f, q_des, 1.0, cmd);
    return;
  }
  // compliant fingers that the field pushes around; DIP keeps the nominal heading
  q_des[kDip] = finger_heading(nominal_q_[f]) - q_[f][kMcp] - q_[f][kPip];
  finger_pose(f, q_des, config_.compliance.kp_scale, cmd);
  const Eigen::Vector3d v_tip = jac_[f] * qd_[f];
  add_force(f, field.force - config_.compliance.tip_damping * v_tip, cmd);
}

void GraspController::finger_squeeze(Finger f, double time, JointCommand& cmd) {
  // force-controlled closing: no flexion stiffness on MCP/PIP; the tip pushes along the
  // squeeze direction and is held by a Cartesian spring across it, so it closes on a
  // straight line (an antipodal pinch when the object sits on that line); DIP holds the
  // heading
  FingerVector q_des = q_[f];
  q_des[kAbd] = 0.0;
  q_des[kDip] = squeeze_heading_[f] - q_[f][kMcp] - q_[f][kPip];
  finger_pose(f, q_des, 0.0, cmd);
  const Eigen::Vector3d dir = squeeze_direction(f);
  const Eigen::Vector3d across(-dir.y(), dir.x(), 0.0);
  const Eigen::Vector3d v_tip = jac_[f] * qd_[f];
  // the hold point slides (a pull re-grasp) over the re-grasp move time
  const double slide = min_jerk((time - move_t0_) / config_.grasp.regrasp_move_time);
  const Eigen::Vector3d hold_point = squeeze_hold_[f] + slide * squeeze_slide_[f];
  const double hold = config_.grasp.hold_stiffness * (hold_point - frames_[f].tip).dot(across) -
                      config_.grasp.hold_damping * v_tip.dot(across);
  add_force(f, config_.grasp.squeeze_force * dir + hold * across, cmd);
}

}  // namespace rg
