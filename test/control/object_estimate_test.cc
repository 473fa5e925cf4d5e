#include "control/object_estimate.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rg {
namespace {

// a contact on a circle (centre c, radius r) at angle a, normal pointing at the centre
ContactGeometry on_circle(const Eigen::Vector3d& c, double r, double a) {
  ContactGeometry g;
  g.in_contact = true;
  const Eigen::Vector3d dir(std::cos(a), std::sin(a), 0.0);
  g.point = c + r * dir;
  g.normal = -dir;
  return g;
}

TEST(ObjectEstimate, RecoversACircleFromTwoContacts) {
  const Eigen::Vector3d c(0.11, 0.01, 0.0);
  for (double r : {0.02, 0.0325, 0.05}) {
    for (double spread : {0.0, 0.3, -0.4}) {
      const ObjectEstimate e = estimate_object(
          {on_circle(c, r, M_PI / 2 + spread), on_circle(c, r, -M_PI / 2 + spread)}, {});
      ASSERT_TRUE(e.valid);
      EXPECT_NEAR(e.radius, r, 1e-9);
      EXPECT_LT((e.centre - c).norm(), 1e-9);
    }
  }
}

TEST(ObjectEstimate, AntipodalErrorMeasuresTheNormals) {
  const Eigen::Vector3d c(0.1, 0, 0);
  const ObjectEstimate straight =
      estimate_object({on_circle(c, 0.03, M_PI / 2), on_circle(c, 0.03, -M_PI / 2)}, {});
  EXPECT_NEAR(straight.antipodal_error[0], 0.0, 1e-9);
  // both contacts 30 degrees towards the back of the object: each normal is 30 degrees off
  const double a = 30.0 * M_PI / 180.0;
  const ObjectEstimate skew =
      estimate_object({on_circle(c, 0.03, M_PI / 2 + a), on_circle(c, 0.03, -M_PI / 2 - a)}, {});
  EXPECT_NEAR(skew.antipodal_error[0], a, 1e-9);
  EXPECT_NEAR(skew.antipodal_error[1], a, 1e-9);
}

TEST(ObjectEstimate, OneContactUsesTheOtherFingersRay) {
  const Eigen::Vector3d c(0.1, 0, 0);
  const ObjectEstimate e = estimate_object({on_circle(c, 0.03, M_PI / 2), ContactGeometry{}},
                                           {ContactGeometry{}, on_circle(c, 0.03, -M_PI / 2)});
  ASSERT_TRUE(e.valid);
  EXPECT_FALSE(e.two_contacts);
  EXPECT_NEAR(e.radius, 0.03, 1e-9);
}

TEST(ObjectEstimate, NoContactNoEstimate) { EXPECT_FALSE(estimate_object({}, {}).valid); }

TEST(SeenCircle, TheInwardRaysPointsGiveTheOffsetAndTheRadius) {
  for (double y : {-0.025, 0.0, 0.01, 0.025}) {
    for (double r : {0.029, 0.0325, 0.04}) {
      const Eigen::Vector3d c(0.1, y, 0.0);
      // the left ray meets the circle's left side, the right ray its right side
      const SeenCircle s =
          circle_between_tips({on_circle(c, r, M_PI / 2), on_circle(c, r, -M_PI / 2)}, 0.01, 0.08);
      EXPECT_NEAR(s.y, y, 1e-12);
      EXPECT_NEAR(s.radius, r, 1e-12);
      // the palm ray (y = 0) meets the circle at x = c.x - sqrt(r^2 - y^2): from there the
      // centre is centre_beyond_palm_hit ahead, and on the axis that is the radius
      const double palm_hit = c.x() - std::sqrt(r * r - y * y);
      EXPECT_NEAR(palm_hit + centre_beyond_palm_hit(s), c.x(), 1e-12);
      if (y == 0.0) {
        EXPECT_NEAR(centre_beyond_palm_hit(s), r, 1e-12);
      }
    }
  }
}

TEST(SeenCircle, AnOffAxisObjectIsNearerThanThePalmReadingPlusItsRadius) {
  // the 58.5 mm cup 25 mm off the palm's axis: d_palm + r would aim the tips 14 mm ahead of
  // its axis, on a chord that squeezes it back into the palm
  const SeenCircle s{0.025, 0.02925};
  EXPECT_NEAR(s.radius - centre_beyond_palm_hit(s), 0.0141, 0.0005);
  // beside the palm ray (|y| >= r) the ray does not meet the circle: no depth beyond the hit
  EXPECT_EQ(centre_beyond_palm_hit({0.04, 0.03}), 0.0);
}

TEST(SeenCircle, AClampAndAPalmRayBesideTheCircleAreFlagged) {
  const Eigen::Vector3d c(0.1, 0.0, 0.0);
  EXPECT_TRUE(
      circle_between_tips({on_circle(c, 0.2, M_PI / 2), on_circle(c, 0.2, -M_PI / 2)}, 0.01, 0.08)
          .radius_clamped);
  EXPECT_FALSE(
      circle_between_tips({on_circle(c, 0.03, M_PI / 2), on_circle(c, 0.03, -M_PI / 2)}, 0.01, 0.08)
          .radius_clamped);
  // a 2 cm circle 3 cm off the palm's axis: the palm ray passes beside it
  const SeenCircle off{0.03, 0.02, false};
  EXPECT_TRUE(palm_ray_beside(off));
  EXPECT_EQ(centre_beyond_palm_hit(off), 0.0);
  EXPECT_FALSE(palm_ray_beside(SeenCircle{0.01, 0.02, false}));
}

TEST(SeenCircle, TheRadiusIsClamped) {
  const Eigen::Vector3d c(0.1, 0.0, 0.0);
  EXPECT_EQ(
      circle_between_tips({on_circle(c, 0.2, M_PI / 2), on_circle(c, 0.2, -M_PI / 2)}, 0.01, 0.08)
          .radius,
      0.08);
  EXPECT_EQ(circle_between_tips({on_circle(c, 0.001, M_PI / 2), on_circle(c, 0.001, -M_PI / 2)},
                                0.01, 0.08)
                .radius,
            0.01);
}

}  // namespace
}  // namespace rg
