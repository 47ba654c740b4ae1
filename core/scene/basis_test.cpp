#include "core/scene/basis.h"

#include <gtest/gtest.h>

namespace reyes {
namespace {

TEST(Basis, MatricesAreTheSpecs) {
  const Basis b = Basis::bezier();
  const double bez[4][4] = {{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_EQ(b.m[r][c], bez[r][c]);
  EXPECT_DOUBLE_EQ(Basis::bspline().m[3][1], 4.0 / 6.0);
  EXPECT_DOUBLE_EQ(Basis::bspline().m[2][0], -0.5);
  EXPECT_DOUBLE_EQ(Basis::catmullRom().m[1][1], -2.5);
  EXPECT_DOUBLE_EQ(Basis::catmullRom().m[3][1], 1.0);
  EXPECT_EQ(Basis::hermite().m[0][1], 1.0);
  EXPECT_EQ(Basis::hermite().m[1][3], -1.0);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_EQ(Basis::power().m[r][c], r == c ? 1.0 : 0.0);
}

TEST(Basis, StepsAndNames) {
  EXPECT_EQ(Basis::standardStep("bezier"), 3);
  EXPECT_EQ(Basis::standardStep("b-spline"), 1);
  EXPECT_EQ(Basis::standardStep("catmull-rom"), 1);
  EXPECT_EQ(Basis::standardStep("hermite"), 2);
  EXPECT_EQ(Basis::standardStep("power"), 4);
  EXPECT_EQ(Basis::standardStep("mine"), 0);
  Basis b;
  EXPECT_TRUE(Basis::byName("catmull-rom", &b));
  EXPECT_EQ(b.name, "catmull-rom");
  EXPECT_TRUE(Basis::byName("b-spline", &b));
  EXPECT_EQ(b.m[3][1], Basis::bspline().m[3][1]);
  EXPECT_FALSE(Basis::byName("nurbs", &b));
  EXPECT_EQ(b.name, "b-spline");  // untouched on failure
}

TEST(Basis, WeightsPartitionUnityAndInterpolate) {
  for (const Basis& b : {Basis::bezier(), Basis::bspline(), Basis::catmullRom()}) {
    for (double t : {0.0, 0.25, 0.5, 0.9, 1.0}) {
      double w[4], dw[4];
      b.weights(t, w, dw);
      EXPECT_NEAR(w[0] + w[1] + w[2] + w[3], 1.0, 1e-15) << b.name;
      EXPECT_NEAR(dw[0] + dw[1] + dw[2] + dw[3], 0.0, 1e-14) << b.name;
    }
  }
  double w[4];
  Basis::bezier().weights(0, w);
  EXPECT_EQ(w[0], 1.0);
  Basis::bezier().weights(1, w);
  EXPECT_EQ(w[3], 1.0);
  Basis::catmullRom().weights(0, w);  // interpolates P1 at t = 0
  EXPECT_EQ(w[1], 1.0);
  // Hermite: P(0) = P0, P(1) = P1 (slots 0 and 2), P'(0) = R0 (slot 1).
  double dw[4];
  Basis::hermite().weights(1, w, dw);
  EXPECT_EQ(w[2], 1.0);
  Basis::hermite().weights(0, w, dw);
  EXPECT_EQ(w[0], 1.0);
  EXPECT_EQ(dw[1], 1.0);
  // Power: P(t) = t^3 P0 + t^2 P1 + t P2 + P3.
  Basis::power().weights(2, w);
  EXPECT_EQ(w[0], 8.0);
  EXPECT_EQ(w[1], 4.0);
  EXPECT_EQ(w[3], 1.0);
}

}  // namespace
}  // namespace reyes
