// The diagnostics' verdicts (Health.h) on hand-made states.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "adaptive_locomanip/control/Health.h"

using namespace adaptive_locomanip;

namespace {

using Cov = Eigen::Matrix<double, 18, 18>;

Cov covarianceWithVelocityStd(double std) {
  Cov P = Cov::Identity() * 1e-4;
  P.diagonal().segment<3>(3).setConstant(std * std);
  return P;
}

BodyState moving(double vx) {
  BodyState b;
  b.pos = Vec3(1.0, 0.0, 0.3);
  b.vel = Vec3(vx, 0.0, 0.0);
  return b;
}

}  // namespace

TEST(EstimatorHealth, OkWarnAndErrorCases) {
  EXPECT_EQ(estimatorHealth(moving(0.3), false, covarianceWithVelocityStd(0.01)).level, HealthLevel::Ok);
  EXPECT_EQ(estimatorHealth(moving(0.3), true, covarianceWithVelocityStd(0.01)).level, HealthLevel::Error);
  EXPECT_EQ(estimatorHealth(moving(EstimatorHealthLimits::kMaxPlausibleSpeed + 0.1), false,
                            covarianceWithVelocityStd(0.01)).level,
            HealthLevel::Warn);
  EXPECT_EQ(estimatorHealth(moving(0.3), false,
                            covarianceWithVelocityStd(EstimatorHealthLimits::kMaxVelocityStd * 1.1)).level,
            HealthLevel::Warn);
  // Just inside the velocity std bound (the std is the square root of the largest velocity variance).
  EXPECT_EQ(estimatorHealth(moving(0.3), false,
                            covarianceWithVelocityStd(EstimatorHealthLimits::kMaxVelocityStd * 0.9)).level,
            HealthLevel::Ok);
  BodyState nan = moving(0.3);
  nan.vel.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(estimatorHealth(nan, false, covarianceWithVelocityStd(0.01)).level, HealthLevel::Error);
  Cov P = covarianceWithVelocityStd(0.01);
  P(7, 7) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(estimatorHealth(moving(0.3), false, P).level, HealthLevel::Error);
}

TEST(AdaptiveHealth, SaturationWarns) {
  AdaptiveSettings s;  // force_max 150, mass_hat_max 50, theta_hat_max 150
  AdaptiveState st;
  st.m_hat = 1.0;
  st.theta_hat = Vec3(3.0, -1.0, 0.0);
  st.F_b_unclamped = Vec3(40.0, -5.0, 0.0);
  EXPECT_EQ(adaptiveHealth(st, s).level, HealthLevel::Ok);
  st.F_b_unclamped.y() = -151.0;
  const Health clamped = adaptiveHealth(st, s);
  EXPECT_EQ(clamped.level, HealthLevel::Warn);
  EXPECT_NE(clamped.message.find("saturated on y"), std::string::npos) << clamped.message;
  st.F_b_unclamped.y() = -5.0;
  st.m_hat = s.mass_hat_max;
  EXPECT_EQ(adaptiveHealth(st, s).level, HealthLevel::Warn);
  st.m_hat = 1.0;
  st.theta_hat.x() = -s.theta_hat_max;
  EXPECT_EQ(adaptiveHealth(st, s).level, HealthLevel::Warn);
  st.theta_hat.x() = std::nan("");
  EXPECT_EQ(adaptiveHealth(st, s).level, HealthLevel::Error);
}

TEST(MpcHealth, FailuresInTheWindow) {
  EXPECT_EQ(mpcHealth(100, 0).level, HealthLevel::Ok);
  EXPECT_EQ(mpcHealth(100, 3).level, HealthLevel::Warn);
  EXPECT_EQ(mpcHealth(100, 100).level, HealthLevel::Error);
  EXPECT_EQ(mpcHealth(0, 0).level, HealthLevel::Warn);  // no solve: stalled
}
