#include <gtest/gtest.h>

#include <random>

#include "../common/TestPaths.h"
#include "adaptive_locomanip/model/LegKinematics.h"

using namespace adaptive_locomanip;

class LegKinematicsTest : public ::testing::Test {
 protected:
  RobotParams params_ = RobotParams::load(test::sourcePath("config/a1.yaml"));
  LegKinematics kin_{params_};
};

TEST_F(LegKinematicsTest, ZeroPoseIsHipPlusOffsetsStraightDown) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 p = kin_.footPosition(leg, Vec3::Zero());
    EXPECT_NEAR(p.x(), legSideX(leg) * params_.hip_offset_x, 1e-12);
    EXPECT_NEAR(p.y(), legSideY(leg) * (params_.hip_offset_y + params_.thigh_offset_y), 1e-12);
    EXPECT_NEAR(p.z(), -(params_.thigh_length + params_.calf_length), 1e-12);
  }
}

TEST_F(LegKinematicsTest, KneeAtNinetyDegreesPutsFootForward) {
  // thigh vertical, calf rotated -90 deg about y: the foot goes forward by the calf length.
  const Vec3 p = kin_.footPosition(FR, Vec3(0.0, 0.0, -M_PI / 2));
  EXPECT_NEAR(p.x(), params_.hip_offset_x + params_.calf_length, 1e-12);
  EXPECT_NEAR(p.z(), -params_.thigh_length, 1e-12);
}

TEST_F(LegKinematicsTest, JacobianMatchesFiniteDifferences) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 q(0.5 * u(rng), 0.9 + 0.6 * u(rng), -1.8 + 0.6 * u(rng));
      const Mat3 J = kin_.footJacobian(leg, q);
      const double h = 1e-6;
      for (int j = 0; j < 3; ++j) {
        Vec3 dq = Vec3::Zero();
        dq[j] = h;
        const Vec3 fd = (kin_.footPosition(leg, q + dq) - kin_.footPosition(leg, q - dq)) / (2 * h);
        EXPECT_LT((J.col(j) - fd).norm(), 1e-8) << "leg " << leg << " joint " << j;
      }
    }
  }
}

TEST_F(LegKinematicsTest, InverseKinematicsRoundTrip) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 q(0.4 * u(rng), 0.9 + 0.5 * u(rng), -1.6 + 0.5 * u(rng));
      const Vec3 p = kin_.footPosition(leg, q);
      Vec3 q_ik;
      ASSERT_TRUE(kin_.inverseKinematics(leg, p, &q_ik));
      EXPECT_LT((q_ik - q).norm(), 1e-9) << "leg " << leg;
    }
  }
}

TEST_F(LegKinematicsTest, UnreachableTargetIsReported) {
  Vec3 q;
  EXPECT_FALSE(kin_.inverseKinematics(FL, Vec3(0.2, 0.13, -1.0), &q));
  EXPECT_TRUE(q.allFinite());
}
