#include "trial/start_clearance.h"

#include <algorithm>
#include <cmath>

#include "control/home_pose.h"
#include "control/platform_geometry.h"
#include "core/error.h"
#include "sim/geom_extents.h"
#include "sim/platform_map.h"
#include "sim/scene_builder.h"
#include "trial/controller_factory.h"

namespace rg {
namespace {

// [m] the object's forward steps when swept past the hand: the thinnest robot geom, a finger
// link, is 20 mm thick
constexpr double kSweepStep = 0.005;

struct Box {
  double lo[3] = {INFINITY, INFINITY, INFINITY};
  double hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  void add(const double l[3], const double h[3]) {
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], l[i]);
      hi[i] = std::max(hi[i], h[i]);
    }
  }
  // the largest and smallest projection onto the horizontal direction a
  double max_along(const double a[2]) const {
    return std::max(lo[0] * a[0], hi[0] * a[0]) + std::max(lo[1] * a[1], hi[1] * a[1]);
  }
  double min_along(const double a[2]) const {
    return std::min(lo[0] * a[0], hi[0] * a[0]) + std::min(lo[1] * a[1], hi[1] * a[1]);
  }
};

bool is_robot_geom(const mjModel* m, int g) { return (m->geom_contype[g] & 2) != 0; }

bool in_subtree(const mjModel* m, int body, int root) {
  for (; body > 0; body = m->body_parentid[body]) {
    if (body == root) return true;
  }
  return body == root;
}

}  // namespace

StartClearance::StartClearance(const mjModel* model, const Scenario& scenario,
                               const std::array<double, kArmJoints>& start_q)
    : m_(model),
      d_(mj_makeData(model)),
      map_(map_platform(model, "the trial's model")),
      s_(scenario),
      start_q_(start_q) {
  RG_CHECK(d_ != nullptr, "mj_makeData failed");
  object_body_ = mj_name2id(m_, mjOBJ_BODY, "object");
  RG_CHECK(object_body_ >= 0 && m_->body_jntnum[object_body_] == 1,
           "the trial's model has no free body 'object'");
  object_qpos_ = m_->jnt_qposadr[m_->body_jntadr[object_body_]];
}

StartClearance::~StartClearance() { mj_deleteData(d_); }

void StartClearance::place(double x, double y) {
  mjtNum* q = d_->qpos + object_qpos_;
  q[0] = x;
  q[1] = y;
  q[2] = s_.scene.surface_z + object_bottom_depth(m_, object_body_) + 1e-4;
  q[3] = std::cos(s_.object.yaw / 2);
  q[4] = q[5] = 0;
  q[6] = std::sin(s_.object.yaw / 2);
  mj_kinematics(m_, d_);
}

bool StartClearance::touches_robot() {
  mj_collision(m_, d_);
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    const bool first = m_->geom_bodyid[c.geom1] == object_body_;
    const bool second = m_->geom_bodyid[c.geom2] == object_body_;
    if (first && is_robot_geom(m_, c.geom2)) return true;
    if (second && is_robot_geom(m_, c.geom1)) return true;
  }
  return false;
}

bool StartClearance::inside_hand(ControllerKind kind, const std::array<double, 2>& offset) {
  const PlatformGeometry geometry;
  const std::array<double, kFingerJoints> open =
      open_hand_q(geometry.finger, make_controller_config(s_, kind).nominal_tip);
  mju_copy(d_->qpos, m_->qpos0, m_->nq);
  for (int i = 0; i < kArmJoints; ++i) d_->qpos[map_.arm_qpos[i]] = start_q_[i];
  for (int i = 0; i < kFingerJoints; ++i) d_->qpos[map_.finger_qpos[i]] = open[i];
  const double x0 = s_.task.target_xy[0] + offset[0], y0 = s_.task.target_xy[1] + offset[1];
  place(x0, y0);
  if (touches_robot()) return true;

  // where the robot and the object reach, world
  Box robot, hand, object;
  for (int g = 0; g < m_->ngeom; ++g) {
    double lo[3], hi[3];
    geom_world_aabb(m_, d_, g, lo, hi);
    if (m_->geom_bodyid[g] == object_body_) object.add(lo, hi);
    if (!is_robot_geom(m_, g)) continue;
    robot.add(lo, hi);
    if (in_subtree(m_, m_->geom_bodyid[g], map_.gripper_body)) hand.add(lo, hi);
  }

  // inside the open hand: the footprint circle against the palm-frame rectangle between the
  // finger bases' line, the tips' front and the two tip centres, where the heights overlap
  const bool level = object.lo[2] < hand.hi[2] && object.hi[2] > hand.lo[2];
  if (level) {
    const mjtNum* o = d_->site_xpos + 3 * map_.palm_site;
    const mjtNum* R = d_->site_xmat + 9 * map_.palm_site;  // palm -> world, row-major
    auto local = [&](const double w[3], double out[2]) {
      for (int i = 0; i < 2; ++i) {
        out[i] = 0;
        for (int k = 0; k < 3; ++k) out[i] += R[3 * k + i] * (w[k] - o[k]);
      }
    };
    double tips[2][2];
    for (int f = 0; f < 2; ++f) local(d_->site_xpos + 3 * map_.tip_site[f], tips[f]);
    const double front = std::max(tips[0][0], tips[1][0]) + geometry.finger.tip_radius;
    const double y_lo = std::min(tips[0][1], tips[1][1]), y_hi = std::max(tips[0][1], tips[1][1]);
    const double centre[3] = {0.5 * (object.lo[0] + object.hi[0]),
                              0.5 * (object.lo[1] + object.hi[1]), 0.0};
    const double radius = 0.5 * std::max(object.hi[0] - object.lo[0], object.hi[1] - object.lo[1]);
    double c[2];
    local(centre, c);
    const double ex = std::max({0.0 - c[0], 0.0, c[0] - front});
    const double ey = std::max({y_lo - c[1], 0.0, c[1] - y_hi});
    if (ex * ex + ey * ey < radius * radius) return true;
  }

  // swept from behind: forward along the heading until the object is past the robot's front
  const double a[2] = {std::cos(s_.task.approach_yaw), std::sin(s_.task.approach_yaw)};
  const double gap = robot.max_along(a) - object.min_along(a);
  for (double t = kSweepStep; t <= gap + kSweepStep; t += kSweepStep) {
    place(x0 + t * a[0], y0 + t * a[1]);
    if (touches_robot()) return true;
  }
  return false;
}

}  // namespace rg
