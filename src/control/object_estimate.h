#pragma once
// The object as the contacts see it: a circle in the gripper's x-y plane fitted to the two
// fingertip contacts (points and normals), as Sec. IV-C estimates r_obj and (x_obj, y_obj, z_obj).
//
// Each contact lies on the circle and its normal (into the object) points at the centre, so
// c = p_l + r n_l = p_r + r n_r; r is the least-squares solution, c the mean of the two. With one
// contact the inward ToF reading of the other finger supplies a second surface point.

#include <Eigen/Core>
#include <array>

#include "control/finger_kinematics.h"
#include "core/sensor_frame.h"

namespace rg {

struct ObjectEstimate {
  bool valid = false;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // [m], gripper frame
  double radius = 0.0;                               // [m]
  bool two_contacts = false;
  // angle between each contact normal and the line joining the contacts (0 = antipodal) [rad]
  std::array<double, 2> antipodal_error{};
};

struct ContactGeometry {
  bool in_contact = false;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // on the tip surface, gripper frame
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit, from the tip into the object
};

// A fingertip's contact in the gripper frame from its sensor reading and finger kinematics.
ContactGeometry contact_geometry(const FingerGeometry& g, const FingerFrames& frames,
                                 const FingertipContact& tip);

// `in_surface`: per finger, a surface point seen by the inward ToF ray (or not valid).
ObjectEstimate estimate_object(const std::array<ContactGeometry, 2>& contacts,
                               const std::array<ContactGeometry, 2>& in_surface);

// The object between the open tips as the proximity rays see it before any contact: the circle
// through the two points the inward rays see (its centre's lateral offset and radius, gripper
// frame), and how far its centre lies beyond the point the palm ray sees. The palm ray runs along
// y = 0 and meets a circle centred at lateral offset y at sqrt(r^2 - y^2) before its centre, so an
// object off the palm's axis is nearer than d_palm + r: aimed at d_palm + r, the tips would close
// on a chord ahead of its axis and squeeze it back into the palm.
struct SeenCircle {
  double y = 0.0;               // [m] centre's lateral offset, gripper frame
  double radius = 0.0;          // [m]
  bool radius_clamped = false;  // the rays' radius lay outside [min_radius, max_radius]
};

// The circle through the inward rays' surface points (`point` of each; both must be valid),
// its radius clamped to [min_radius, max_radius] (and `radius_clamped` then set).
SeenCircle circle_between_tips(const std::array<ContactGeometry, 2>& in_surface, double min_radius,
                               double max_radius);

// [m] from the palm ray's surface point to the circle's centre along x; 0 when the palm ray
// passes beside the circle (palm_ray_beside), whose hit is then taken as the centre's depth.
double centre_beyond_palm_hit(const SeenCircle& c);
bool palm_ray_beside(const SeenCircle& c);

}  // namespace rg
