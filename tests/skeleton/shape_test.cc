#include "skeleton/shape.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "skeleton/humanoid.h"
#include "skeleton/rigid_body.h"

namespace shaker {
namespace {

// Second moment about the centroid per unit mass, by midpoint integration over a grid.
Mat3 numeric_second_moment(const Shape& s, int n) {
  Mat3 sum(0.0);
  double count = 0.0;
  const Vec3 h = s.extent / double(n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Vec3 p = (Vec3(i, j, k) + 0.5) * h - 0.5 * s.extent;
        const Vec3 q = p / (0.5 * s.extent);
        if (s.kind == ShapeKind::kEllipsoid && glm::dot(q, q) > 1.0) continue;
        if (s.kind == ShapeKind::kCapsule) {
          const double r = 0.5 * s.extent.x, half = 0.5 * s.extent.y - r;
          const double y = std::max(0.0, std::abs(p.y) - half);
          if (p.x * p.x + p.z * p.z + y * y > r * r) continue;
        }
        sum += glm::outerProduct(p, p);
        count += 1.0;
      }
  return sum / count;
}

TEST(Shape, EllipsoidAndBoxSecondMomentsMatchClosedForms) {
  const Shape e{ShapeKind::kEllipsoid, Vec3(0.32, 0.20, 0.20), Vec3(0, -0.03, 0)};
  const Mat3 se = normalised_second_moment(e);
  EXPECT_NEAR(se[0][0], 0.16 * 0.16 / 5.0, 1e-15);
  EXPECT_NEAR(se[1][1], 0.10 * 0.10 / 5.0, 1e-15);
  const Mat3 ne = numeric_second_moment(e, 80);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(se[i][i], ne[i][i], 2e-3 * se[i][i] + 1e-7);
  const Shape b{ShapeKind::kBox, Vec3(0.34, 0.26, 0.21), Vec3(0, 0.13, 0)};
  const Mat3 sb = normalised_second_moment(b);
  EXPECT_NEAR(sb[2][2], 0.21 * 0.21 / 12.0, 1e-15);
  const Mat3 nb = numeric_second_moment(b, 40);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(sb[i][i], nb[i][i], 1e-3 * sb[i][i]);
}

TEST(Shape, CapsuleSecondMomentMatchesIntegration) {
  const Shape c{ShapeKind::kCapsule, Vec3(0.1, 0.4, 0.1), Vec3(0.0)};
  const Mat3 s = normalised_second_moment(c);
  const Mat3 n = numeric_second_moment(c, 100);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s[i][i], n[i][i], 5e-3 * s[i][i]);
}

TEST(Shape, MassTensorAddsTheCentreOffset) {
  // tau = m (S + c c^T), thesis eq. 4.16, for the chest box.
  const Bodypart& chest = humanoid().bodypart(kChest);
  const Mat3 t = mass_tensor(chest.shape, chest.mass);
  EXPECT_NEAR(t[1][1], 15.21 * (0.26 * 0.26 / 12.0 + 0.13 * 0.13), 1e-12);
  EXPECT_NEAR(t[0][0], 15.21 * 0.34 * 0.34 / 12.0, 1e-12);
  EXPECT_NEAR(t[0][1], 0.0, 1e-15);
}

TEST(Shape, InertiaOfABallAndABox) {
  const Mat3 ball = inertia_tensor({ShapeKind::kEllipsoid, Vec3(0.2), Vec3(0.0)}, 2.0);
  EXPECT_NEAR(ball[0][0], 0.4 * 2.0 * 0.1 * 0.1, 1e-15);
  const Mat3 box = inertia_tensor({ShapeKind::kBox, Vec3(1, 2, 3), Vec3(0.0)}, 6.0);
  EXPECT_NEAR(box[0][0], 6.0 * (4 + 9) / 12.0, 1e-12);
  EXPECT_NEAR(box[2][2], 6.0 * (1 + 4) / 12.0, 1e-12);
}

// The lowest world y over points sampled on the solid's surface (a check of the closed form).
double sampled_lowest(const Shape& s, const Transform& world, int n) {
  const Vec3 half = 0.5 * s.extent;
  double lowest = 1e300;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= 2 * n; ++j) {
      const double polar = kPi * i / n, azimuth = kPi * j / n;
      const Vec3 u(std::sin(polar) * std::cos(azimuth), std::cos(polar),
                   std::sin(polar) * std::sin(azimuth));
      Vec3 p;
      if (s.kind == ShapeKind::kEllipsoid) {
        p = u * half;
      } else if (s.kind == ShapeKind::kCapsule) {
        const double r = half.x, segment = half.y - r;
        p = r * u + Vec3(0.0, u.y >= 0.0 ? segment : -segment, 0.0);
      } else {
        p = Vec3(u.x < 0 ? -half.x : half.x, u.y < 0 ? -half.y : half.y,
                 u.z < 0 ? -half.z : half.z);  // the corners
      }
      lowest = std::min(lowest, world.apply(s.centre + p).y);
    }
  }
  return lowest;
}

TEST(Shape, LowestPointOfEachKindMatchesItsSurface) {
  const Transform world{Vec3(0.3, 1.2, -0.4),
                        axis_angle(glm::normalize(Vec3(0.4, -1.0, 0.7)), 1.1)};
  for (const Shape& s : {Shape{ShapeKind::kBox, Vec3(0.34, 0.26, 0.21), Vec3(0, 0.13, 0)},
                         Shape{ShapeKind::kEllipsoid, Vec3(0.17, 0.23, 0.20), Vec3(0, 0.09, 0.01)},
                         Shape{ShapeKind::kCapsule, Vec3(0.06, 0.86, 0.06), Vec3(0, -0.4, 0)}}) {
    const double exact = lowest_point(s, world);
    EXPECT_LE(exact, sampled_lowest(s, world, 200) + 1e-12) << shape_kind_name(s.kind);
    EXPECT_NEAR(exact, sampled_lowest(s, world, 200), 2e-5) << shape_kind_name(s.kind);
  }
}

TEST(Shape, LowestPointAtRest) {
  // The humanoid's Foot box at rest: its sole on the floor under the ankle 7 cm up.
  const Shape& foot = humanoid().bodypart(kLFoot).shape;
  EXPECT_NEAR(lowest_point(foot, Transform{Vec3(0.09, 0.07, 0.0)}), 0.0, 1e-15);
  // A capsule lying along x (its Y axis turned to the horizontal) reaches a radius down.
  const Shape bat{ShapeKind::kCapsule, Vec3(0.06, 0.86, 0.06), Vec3(0.0)};
  EXPECT_NEAR(lowest_point(bat, Transform{Vec3(0, 1, 0), axis_angle(Vec3(0, 0, 1), kPi / 2)}), 0.97,
              1e-15);
  EXPECT_NEAR(lowest_point(bat, Transform{Vec3(0, 1, 0)}), 1.0 - 0.43, 1e-15);
}

TEST(RigidBody, BallBoxAndCapsule) {
  const CharacterModel ball = make_ball("ball", 0.11, 0.45);
  EXPECT_EQ(ball.bodypart_count(), 1);
  EXPECT_EQ(ball.dof_count(), 6);
  EXPECT_DOUBLE_EQ(ball.total_mass(), 0.45);
  EXPECT_DOUBLE_EQ(ball.bodypart(0).shape.extent.x, 0.22);
  const CharacterModel box = make_box("crate", Vec3(0.4, 0.3, 0.2), 5.0);
  EXPECT_EQ(box.bodypart(0).shape.kind, ShapeKind::kBox);
  const CharacterModel cap = make_capsule("bat", 0.03, 0.8, 1.0);
  EXPECT_NEAR(cap.bodypart(0).shape.extent.y, 0.86, 1e-12);
  EXPECT_THROW(make_box("bad", Vec3(0.4, 0.0, 0.2), 5.0), Error);
  EXPECT_THROW(make_ball("bad", 0.1, -1.0), Error);
}

}  // namespace
}  // namespace shaker
