#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "../common/TestPaths.h"
#include "adaptive_locomanip/adaptive/AdaptiveForceEstimator.h"
#include "adaptive_locomanip/common/YamlLoad.h"

using namespace adaptive_locomanip;

namespace {

YAML::Node adaptiveNode() {
  return yaml::child(yaml::loadFile(test::sourcePath("config/controller.yaml")), "", "adaptive");
}

AdaptiveSettings allAxes() {
  AdaptiveSettings s;  // lambda 2, K_D 200, Gamma_m = Gamma_f = 10
  s.active_axes = Vec3::Ones();
  return s;
}

void expectVecNear(const Vec3& a, const Vec3& b, double tol) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tol) << "component " << i;
}

struct PlantResult {
  double max_rel_increase = 0.0;  // max over steps of (V_{k+1} - V_k) / V_k
  double s_final = 0.0, e_final = 0.0, theta_final = 0.0, m_hat_final = 0.0;
  double m_hat_min = 1e9, m_hat_max = -1e9;
  double v_min_after_start = 1e9;
  double V_first = 0.0, V_last = 0.0;
};

// 1-D plant m x_dd = F_b - f_k sign(x_dot) (Coulomb, sticking while |F_b| <= f_k at rest) following
// x_d = v_d t from rest. Controller and plant advance with the same explicit-Euler step.
PlantResult runPlant(const AdaptiveSettings& settings, double m, double f_k, double v_d, double duration,
                     double dt) {
  AdaptiveForceEstimator est(settings);
  PlantResult r;
  double x = 0.0, v = 0.0, V_prev = -1.0;
  const Vec3 theta_true(f_k / settings.Y_f, 0.0, 0.0);  // f_k = Y_f theta, valid while the plant moves forward
  const int n = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k < n; ++k) {
    const double t = k * dt;
    const Vec3 F = est.update(Vec3(x, 0, 0), Vec3(v, 0, 0), Vec3(v_d * t, 0, 0), Vec3(v_d, 0, 0), Vec3::Zero(), dt);
    const double V = est.lyapunov(m, theta_true);
    if (k == 0) r.V_first = V;
    if (V_prev > 0.0) r.max_rel_increase = std::max(r.max_rel_increase, (V - V_prev) / V_prev);
    V_prev = V;
    double friction = 0.0;
    if (v > 0.0) {
      friction = f_k;
    } else if (v < 0.0) {
      friction = -f_k;
    } else {
      friction = std::clamp(F.x(), -f_k, f_k);
    }
    const double a = (F.x() - friction) / m;
    x += dt * v;
    v += dt * a;
    if (k > 0) r.v_min_after_start = std::min(r.v_min_after_start, v);
    r.m_hat_min = std::min(r.m_hat_min, est.state().m_hat);
    r.m_hat_max = std::max(r.m_hat_max, est.state().m_hat);
    r.s_final = est.state().s.x();
    r.e_final = est.state().e.x();
    r.theta_final = est.state().theta_hat.x();
    r.m_hat_final = est.state().m_hat;
    r.V_last = V;
  }
  return r;
}

// Push axis x and lateral axis y of a mass m: m x_dd = F_x - f_k + d_x(t) (moving forward throughout),
// m y_dd = F_y + d_y(t), x_d = v_d t, y_d = 0. The law sees the velocity through bounded measurement noise:
// uniform white noise plus a gait-like 2.5 Hz ripple; d is a bounded sinusoidal force (|d| <= D).
struct NoisyPlant {
  double m = 5.0, f_k = 0.6 * 5.0 * 9.81, v_d = 0.3;
  double noise = 0.02, ripple = 0.02;  // m/s, bounds of the two velocity-measurement terms
  double D = 4.0;                      // N
  double duration = 600.0, dt = 1e-3;
  double settle = 300.0;  // s, statistics of s are taken after it
};

struct NoisyResult {
  double m_hat_final = 0.0, m_hat_max = 0.0, theta_abs_max = 0.0;
  Vec3 theta_final = Vec3::Zero();
  double s_x_abs_max_settled = 0.0, s_delta_x_rms_settled = 0.0;
  double theta_x_change_settled = 0.0;  // |theta_hat,x(end) - theta_hat,x(settle)|
};

NoisyResult runNoisyPlant(const AdaptiveSettings& settings, const NoisyPlant& p) {
  AdaptiveForceEstimator est(settings);
  std::mt19937 rng(7);  // mt19937's sequence is fixed by the standard, so the run is reproducible
  const auto uniform = [&rng] { return 2.0 * rng() / static_cast<double>(std::mt19937::max()) - 1.0; };
  Vec3 x = Vec3::Zero(), v = Vec3::Zero();
  NoisyResult r;
  double sum_sd2 = 0.0, n_settled = 0.0, theta_settle = 0.0;
  const long n = std::lround(p.duration / p.dt);
  for (long k = 0; k < n; ++k) {
    const double t = k * p.dt;
    Vec3 v_meas = v;
    for (int i = 0; i < 2; ++i) v_meas[i] += p.noise * uniform() + p.ripple * std::sin(2.0 * M_PI * 2.5 * t + i);
    const Vec3 F = est.update(x, v_meas, Vec3(p.v_d * t, 0, 0), Vec3(p.v_d, 0, 0), Vec3::Zero(), p.dt);
    const AdaptiveState& st = est.state();
    if (t >= p.settle) {
      if (n_settled == 0.0) theta_settle = st.theta_hat.x();
      r.s_x_abs_max_settled = std::max(r.s_x_abs_max_settled, std::fabs(st.s.x()));
      sum_sd2 += st.s_delta.x() * st.s_delta.x();
      n_settled += 1.0;
    }
    r.m_hat_max = std::max(r.m_hat_max, st.m_hat);
    r.theta_abs_max = std::max(r.theta_abs_max, st.theta_hat.cwiseAbs().maxCoeff());
    const Vec3 a((F.x() - p.f_k + p.D * std::sin(2.0 * M_PI * 1.3 * t)) / p.m,
                 (F.y() + p.D * std::sin(2.0 * M_PI * 0.7 * t + 1.0)) / p.m, 0.0);
    x += p.dt * v;
    v += p.dt * a;
  }
  r.m_hat_final = est.state().m_hat;
  r.theta_final = est.state().theta_hat;
  r.s_delta_x_rms_settled = std::sqrt(sum_sd2 / n_settled);
  r.theta_x_change_settled = std::fabs(r.theta_final.x() - theta_settle);
  return r;
}

AdaptiveSettings shippedWithLayer(double phi) {
  AdaptiveSettings s = AdaptiveSettings::load(adaptiveNode(), "adaptive");
  s.boundary_layer = phi;
  return s;
}

}  // namespace

TEST(AdaptiveForceEstimator, TwoStepsMatchHandComputedLaw) {
  AdaptiveForceEstimator est(allAxes());  // boundary layer 0: the paper's laws, m_hat from the push axis
  const Vec3 x(0.05, -0.2, 0.0), xd(0.5, 0.0, 0.1);
  const Vec3 x_d(0.2, -0.1, 0.0), xd_d(0.3, 0.2, 0.0), xdd_d(1.0, 0.0, -0.5);
  const double dt = 0.01;
  // e = (-0.15, -0.1, 0), e_dot = (0.2, -0.2, 0.1), s = e_dot + 2 e = (-0.1, -0.4, 0.1),
  // Y_m = x_dd_d - 2 e_dot = (0.6, 0.4, -0.7); estimates 0 -> F_b = -200 s = (20, 80, -20).
  Vec3 F = est.update(x, xd, x_d, xd_d, xdd_d, dt);
  expectVecNear(est.state().e, Vec3(-0.15, -0.1, 0.0), 1e-12);
  expectVecNear(est.state().e_dot, Vec3(0.2, -0.2, 0.1), 1e-12);
  expectVecNear(est.state().s, Vec3(-0.1, -0.4, 0.1), 1e-12);
  expectVecNear(est.state().s_delta, est.state().s, 0.0);
  expectVecNear(est.state().Y_m, Vec3(0.6, 0.4, -0.7), 1e-12);
  expectVecNear(F, Vec3(20.0, 80.0, -20.0), 1e-9);
  expectVecNear(est.state().F_b, F, 0.0);
  // Push axis only: Y_m,x s_x = -0.06, m_hat = 0.01 * (-10)(-0.06) = 0.006 (all axes, Y_m' s = -0.23,
  // would give 0.023); theta_hat = -0.01 * 10 * s = (0.01, 0.04, -0.01).
  EXPECT_NEAR(est.state().m_hat, 0.006, 1e-12);
  expectVecNear(est.state().theta_hat, Vec3(0.01, 0.04, -0.01), 1e-12);
  // Second step, same inputs: F_b = 0.006 Y_m + theta_hat - 200 s = (20.0136, 80.0424, -20.0142).
  F = est.update(x, xd, x_d, xd_d, xdd_d, dt);
  expectVecNear(F, Vec3(20.0136, 80.0424, -20.0142), 1e-9);
  EXPECT_NEAR(est.state().m_hat, 0.012, 1e-12);
  expectVecNear(est.state().theta_hat, Vec3(0.02, 0.08, -0.02), 1e-12);
}

TEST(AdaptiveForceEstimator, ScalarRegressorEntersForceAndUpdate) {
  AdaptiveSettings settings = allAxes();
  settings.Y_f = 2.0;
  AdaptiveForceEstimator est(settings);
  const Vec3 x(0.05, -0.2, 0.0), xd(0.5, 0.0, 0.1);
  const Vec3 x_d(0.2, -0.1, 0.0), xd_d(0.3, 0.2, 0.0), xdd_d(1.0, 0.0, -0.5);
  // Same inputs as above, s = (-0.1, -0.4, 0.1): theta_hat = -dt Gamma_f Y_f s = (0.02, 0.08, -0.02).
  est.update(x, xd, x_d, xd_d, xdd_d, 0.01);
  expectVecNear(est.state().theta_hat, Vec3(0.02, 0.08, -0.02), 1e-12);
  // Second step: F_b = 0.006 Y_m + Y_f theta_hat - 200 s = (20.0436, 80.1624, -20.0442).
  const Vec3 F = est.update(x, xd, x_d, xd_d, xdd_d, 0.01);
  expectVecNear(F, Vec3(20.0436, 80.1624, -20.0442), 1e-9);
}

TEST(AdaptiveForceEstimator, BoundaryLayerHandCase) {
  AdaptiveSettings settings = allAxes();
  settings.boundary_layer = 0.05;
  AdaptiveForceEstimator est(settings);
  // x_d = 0, x_dot_d = 0, x_dd_d = (1, 1, 1): s = e_dot = (-0.03, -0.08, 0.2), Y_m = 1 - 2 e_dot.
  const Vec3 v(-0.03, -0.08, 0.2);
  const Vec3 F = est.update(Vec3::Zero(), v, Vec3::Zero(), Vec3::Zero(), Vec3::Ones(), 0.01);
  // s_delta = s - 0.05 sat(s / 0.05) = (0, -0.03, 0.15): x is inside the layer, so m_hat does not move
  // (Y_m,x s_x alone would move it); theta_hat = -0.01 * 10 * s_delta = (0, 0.003, -0.015).
  expectVecNear(est.state().s_delta, Vec3(0.0, -0.03, 0.15), 1e-12);
  EXPECT_EQ(est.state().m_hat, 0.0);
  expectVecNear(est.state().theta_hat, Vec3(0.0, 0.003, -0.015), 1e-12);
  // The control law still uses s itself: F_b = -200 s.
  expectVecNear(F, -200.0 * v, 1e-12);
  // Outside on the push axis: s_x = -0.09, s_delta,x = -0.04, Y_m,x = 1.18: m_hat = 0.01 * 10 * 1.18 * 0.04.
  est.update(Vec3::Zero(), Vec3(-0.09, 0.0, 0.0), Vec3::Zero(), Vec3::Zero(), Vec3::Ones(), 0.01);
  EXPECT_NEAR(est.state().s_delta.x(), -0.04, 1e-12);
  EXPECT_NEAR(est.state().m_hat, 0.00472, 1e-12);
  // V = 1/2 (m |s_delta|^2 + m_tilde^2 / Gamma_m + |theta_tilde|^2 / Gamma_f), here m = 2, theta = (0.1, 0, 0):
  // theta_hat = (0.004, 0.003, -0.015).
  const double V = 0.5 * (2.0 * 0.04 * 0.04 + (0.00472 - 2.0) * (0.00472 - 2.0) / 10.0 +
                          (0.096 * 0.096 + 0.003 * 0.003 + 0.015 * 0.015) / 10.0);
  EXPECT_NEAR(est.lyapunov(2.0, Vec3(0.1, 0.0, 0.0)), V, 1e-12);
}

TEST(AdaptiveForceEstimator, MassIgnoresLateralAxes) {
  AdaptiveForceEstimator est(allAxes());
  // Push axis on its trajectory, lateral and vertical axes with errors and accelerations: Y_m,y s_y and
  // Y_m,z s_z are nonzero (they drove m_hat through Y_m' s before), the push axis contributes nothing.
  for (int k = 0; k < 100; ++k) {
    const double ripple = 0.2 * std::sin(0.3 * k);
    est.update(Vec3(0.0, 0.01, -0.02), Vec3(0.3, ripple, 0.1), Vec3(0.0, 0.0, 0.0), Vec3(0.3, 0.0, 0.0),
               Vec3(0.0, 0.5, -0.3), 0.01);
    ASSERT_NE(est.state().Y_m.y() * est.state().s.y(), 0.0);
  }
  EXPECT_EQ(est.state().m_hat, 0.0);
  EXPECT_NE(est.state().theta_hat.y(), 0.0);  // the lateral axis does adapt its own theta
}

TEST(AdaptiveForceEstimator, ZeroErrorAndZeroAccelerationDoNotUpdate) {
  AdaptiveForceEstimator est(allAxes());
  const Vec3 x(1.0, 2.0, 0.3), v(0.3, -0.1, 0.0);
  Vec3 F = est.update(x, v, x, v, Vec3::Zero(), 0.01);
  expectVecNear(F, Vec3::Zero(), 0.0);
  EXPECT_EQ(est.state().m_hat, 0.0);
  expectVecNear(est.state().theta_hat, Vec3::Zero(), 0.0);
  EXPECT_EQ(est.lyapunov(0.0, Vec3::Zero()), 0.0);
  // With estimates already adapted, zero error returns theta_hat (Y_m = 0, s = 0) and leaves them alone.
  est.update(x, v + Vec3(0.1, 0.2, -0.1), x, v, Vec3::Zero(), 0.01);
  const double m_hat = est.state().m_hat;
  const Vec3 theta_hat = est.state().theta_hat;
  F = est.update(x, v, x, v, Vec3::Zero(), 0.01);
  expectVecNear(F, theta_hat, 1e-15);
  EXPECT_EQ(est.state().m_hat, m_hat);
  expectVecNear(est.state().theta_hat, theta_hat, 0.0);
  est.reset();
  EXPECT_EQ(est.state().m_hat, 0.0);
  expectVecNear(est.state().theta_hat, Vec3::Zero(), 0.0);
}

TEST(AdaptiveForceEstimator, MassFrictionPlantConvergesAndLyapunovNeverIncreases) {
  // Paper's lambda and K_D; the adaptation gain Gamma_f is raised from 10 so that theta converges within
  // the test (the slow mode of (s, theta_tilde) decays at ~Gamma_f / K_D: 0.05/s at the paper's 10).
  AdaptiveSettings s;
  s.Gamma_m = 10.0;
  s.Gamma_f = 1000.0;
  const double m = 5.0, f_k = 0.6 * 5.0 * 9.81;
  const PlantResult r = runPlant(s, m, f_k, 0.3, 20.0, 1e-4);
  EXPECT_GT(r.v_min_after_start, 0.0);  // moves forward from the first step: friction = f_k all along
  EXPECT_LT(std::fabs(r.s_final), 1e-3);
  EXPECT_LT(std::fabs(r.e_final), 1e-3);
  EXPECT_NEAR(r.theta_final, f_k, 0.01 * f_k);
  EXPECT_GE(r.m_hat_min, 0.0);
  EXPECT_LE(r.m_hat_max, s.mass_hat_max);
  EXPECT_LT(r.max_rel_increase, 1e-6);
  // Without persistent excitation m_hat need not reach m: what is left of V is its m_tilde term alone.
  EXPECT_NEAR(r.V_last, 0.5 * (r.m_hat_final - m) * (r.m_hat_final - m) / s.Gamma_m, 1e-6);
  RecordProperty("s_final", std::to_string(r.s_final));
  RecordProperty("theta_final", std::to_string(r.theta_final));
  RecordProperty("max_rel_increase", std::to_string(r.max_rel_increase));
  std::printf("fast gains: s=%.3g e=%.3g theta=%.4f (f_k %.4f) m_hat in [%.4f, %.4f] max dV/V=%.3g V %.4g -> %.4g\n",
              r.s_final, r.e_final, r.theta_final, f_k, r.m_hat_min, r.m_hat_max, r.max_rel_increase, r.V_first,
              r.V_last);
}

TEST(AdaptiveForceEstimator, PaperGainsKeepLyapunovNonIncreasing) {
  const AdaptiveSettings shipped = AdaptiveSettings::load(adaptiveNode(), "adaptive");
  const double m = 5.0, f_k = 0.6 * 5.0 * 9.81;
  for (const double phi : {0.0, shipped.boundary_layer}) {
    AdaptiveSettings s = shipped;
    s.boundary_layer = phi;
    const PlantResult r = runPlant(s, m, f_k, 0.3, 20.0, 1e-4);
    EXPECT_GT(r.v_min_after_start, 0.0);
    EXPECT_LT(r.max_rel_increase, 1e-6);
    EXPECT_GE(r.m_hat_min, 0.0);
    EXPECT_LT(r.V_last, r.V_first);
    if (phi == 0.0) {
      // With the shipped regressor Y_f = g, theta = mu m: the friction force Y_f theta is learnt within 20 s.
      EXPECT_NEAR(s.Y_f * r.theta_final, f_k, 0.01 * f_k);
    } else {
      // With the layer adaptation stops once |s| <= Phi: the force is learnt to within K_D Phi.
      EXPECT_LE(std::fabs(r.s_final), phi);
      EXPECT_NEAR(s.Y_f * r.theta_final, f_k, s.K_D * phi);
    }
    std::printf("paper gains, Phi %.3f: s=%.3g e=%.3g theta=%.4f m_hat in [%.4f, %.4f] max dV/V=%.3g V %.4g -> %.4g\n",
                phi, r.s_final, r.e_final, r.theta_final, r.m_hat_min, r.m_hat_max, r.max_rel_increase, r.V_first,
                r.V_last);
  }
}

TEST(AdaptiveForceEstimator, InactiveAxesStayZero) {
  AdaptiveSettings s;
  s.active_axes = Vec3(1.0, 0.0, 0.0);
  AdaptiveForceEstimator est(s);
  for (int k = 0; k < 100; ++k) {
    const Vec3 F = est.update(Vec3(0.1, 0.5, -0.3), Vec3(0.2, 1.0, 0.4), Vec3::Zero(), Vec3::Zero(),
                              Vec3(0.5, 2.0, -3.0), 0.01);
    EXPECT_NE(F.x(), 0.0);
    EXPECT_EQ(F.y(), 0.0);
    EXPECT_EQ(F.z(), 0.0);
  }
  const AdaptiveState& st = est.state();
  for (int i = 1; i < 3; ++i) {
    EXPECT_EQ(st.s[i], 0.0);
    EXPECT_EQ(st.e[i], 0.0);
    EXPECT_EQ(st.e_dot[i], 0.0);
    EXPECT_EQ(st.Y_m[i], 0.0);
    EXPECT_EQ(st.theta_hat[i], 0.0);
  }
  EXPECT_NE(st.theta_hat.x(), 0.0);
  // The Lyapunov function ignores the inactive axes: true thetas there do not matter.
  EXPECT_DOUBLE_EQ(est.lyapunov(5.0, Vec3(1.0, 0.0, 0.0)), est.lyapunov(5.0, Vec3(1.0, 99.0, -7.0)));
}

TEST(AdaptiveForceEstimator, ProjectionBoundsHold) {
  AdaptiveSettings s = allAxes();
  s.K_D = 0.0;  // F_b = Y_m m_hat + theta_hat stays below force_max: anti-windup never acts here
  s.mass_hat_max = 2.0;
  s.theta_hat_max = 5.0;
  s.force_max = 30.0;
  AdaptiveForceEstimator est(s);
  // s = -2, Y_m = 1 + 2 = 3 per axis: Y_m,x s_x < 0 drives m_hat up, s < 0 drives theta_hat up.
  for (int k = 0; k < 200; ++k) {
    est.update(Vec3::Zero(), Vec3::Zero(), Vec3::Constant(0.5), Vec3::Constant(1.0), Vec3::Constant(1.0), 0.01);
    EXPECT_LE(est.state().m_hat, s.mass_hat_max);
    EXPECT_LE(est.state().theta_hat.cwiseAbs().maxCoeff(), s.theta_hat_max);
    EXPECT_LT(est.state().F_b_unclamped.cwiseAbs().maxCoeff(), s.force_max);
  }
  EXPECT_DOUBLE_EQ(est.state().m_hat, s.mass_hat_max);
  expectVecNear(est.state().theta_hat, Vec3::Constant(s.theta_hat_max), 0.0);
  // s = 2, Y_m = 10 - 2 = 8 per axis: Y_m,x s_x > 0 drives m_hat down from its bound and stops at zero.
  for (int k = 0; k < 200; ++k) {
    est.update(Vec3::Zero(), Vec3::Zero(), Vec3::Constant(-0.5), Vec3::Constant(-1.0), Vec3::Constant(10.0), 0.01);
    EXPECT_GE(est.state().m_hat, 0.0);
  }
  EXPECT_EQ(est.state().m_hat, 0.0);
  expectVecNear(est.state().theta_hat, Vec3::Constant(-s.theta_hat_max), 0.0);
}

TEST(AdaptiveForceEstimator, AntiWindupFreezesOnlyTheOutwardDirection) {
  AdaptiveSettings s = allAxes();
  s.K_D = 0.0;
  s.Y_f = 1.0;
  s.force_max = 2.0;
  s.theta_hat_max = 2.0;
  AdaptiveForceEstimator est(s);
  // e = -0.05, e_dot = 0: s = -0.1, Y_m = x_dd_d = 1. F_b = m_hat + theta_hat grows by 2 N/s on each axis
  // until it passes force_max; from then on neither estimate may grow.
  const auto behind = [&] {
    return est.update(Vec3::Zero(), Vec3::Zero(), Vec3::Constant(0.05), Vec3::Zero(), Vec3::Ones(), 0.01);
  };
  int k = 0;
  while (est.state().F_b_unclamped.x() <= s.force_max && k < 1000) {
    behind();
    ++k;
  }
  ASSERT_LT(k, 1000);
  EXPECT_EQ(est.state().F_b.x(), s.force_max);
  const double m_sat = est.state().m_hat;
  const Vec3 theta_sat = est.state().theta_hat;
  EXPECT_LT(theta_sat.maxCoeff(), s.theta_hat_max);  // the freeze, not projection, is what holds them
  for (int j = 0; j < 500; ++j) behind();
  EXPECT_EQ(est.state().m_hat, m_sat);
  expectVecNear(est.state().theta_hat, theta_sat, 0.0);
  // Still saturated (F_b unclamped > force_max) but s = +0.1 now pulls F_b back in: that direction adapts.
  est.update(Vec3::Zero(), Vec3::Zero(), Vec3::Constant(-0.05), Vec3::Zero(), Vec3::Ones(), 0.01);
  EXPECT_GT(est.state().F_b_unclamped.x(), s.force_max);
  EXPECT_LT(est.state().m_hat, m_sat);
  EXPECT_LT(est.state().theta_hat.maxCoeff(), theta_sat.minCoeff());
}

TEST(AdaptiveForceEstimator, AntiWindupNegativeSideAndMassFollowsPushAxis) {
  AdaptiveSettings s = allAxes();
  s.force_max = 10.0;
  AdaptiveForceEstimator est(s);
  // Ahead on every axis by 0.1 with zero velocity: s = 0.2, F_b = -200 s = -40 < -force_max. theta_hat
  // would go negative, pushing F_b further out: frozen. Y_m = x_dd_d = -1 on x: m_hat would grow
  // (-Gamma_m Y_m,x s_x > 0) and add Y_m,x dm < 0 to F_b,x, further out: frozen.
  for (int k = 0; k < 100; ++k) {
    const Vec3 F = est.update(Vec3::Constant(0.1), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), -Vec3::Ones(), 0.01);
    expectVecNear(F, Vec3::Constant(-s.force_max), 0.0);
  }
  EXPECT_EQ(est.state().m_hat, 0.0);
  expectVecNear(est.state().theta_hat, Vec3::Zero(), 0.0);
  // Lateral saturation alone does not freeze m_hat: push axis within the bound (small s_x), y saturated.
  AdaptiveForceEstimator est2(s);
  for (int k = 0; k < 100; ++k) {
    est2.update(Vec3(0.01, 0.1, 0.0), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), -Vec3::Ones(), 0.01);
  }
  EXPECT_LT(std::fabs(est2.state().F_b_unclamped.x()), s.force_max);
  EXPECT_GT(est2.state().m_hat, 0.0);
  EXPECT_LT(est2.state().theta_hat.x(), 0.0);
  EXPECT_EQ(est2.state().theta_hat.y(), 0.0);
}

// A bound below force_max (what traction allows), per axis: F_b is clamped to it, the anti-windup acts
// against it, and theta_hat is projected onto |theta_hat| <= bound / Y_f. Hand case: Y_f = 1, K_D = 200,
// theta_hat = 0 at first; behind by e = -0.05 at rest: s = -0.1, F_b unclamped = -K_D s = 20 N on each axis,
// above the x bound of 5 N and below the y bound of 30 N. x: F_b = 5 and theta_x frozen at 0 (the first
// step already is beyond 5); y: F_b = 20 and theta_y = Gamma_f Y_f 0.1 t = 1 t (no projection at 30).
// Then a negative x bound is taken as 0 and a y bound of 0.05 N, below Y_f theta_y = 0.1 (after 0.1 s),
// projects theta_y onto 0.05 (the step itself is frozen: F_b,y unclamped 20.1 > 0.05 and it points out).
TEST(AdaptiveForceEstimator, TractionBoundClampsAndProjects) {
  AdaptiveSettings s = allAxes();
  s.Y_f = 1.0;
  s.Gamma_m = 0.0;
  s.force_max = 150.0;
  s.theta_hat_max = 150.0;
  AdaptiveForceEstimator est(s);
  const Vec3 bound(5.0, 30.0, 150.0);
  Vec3 F;
  for (int k = 0; k < 10; ++k) {
    F = est.update(Vec3::Zero(), Vec3::Zero(), Vec3(0.05, 0.05, 0.0), Vec3::Zero(), Vec3::Zero(), 0.01, bound);
  }
  EXPECT_DOUBLE_EQ(F.x(), 5.0);
  EXPECT_EQ(est.state().theta_hat.x(), 0.0);
  EXPECT_NEAR(F.y(), 20.0 + 0.09, 1e-9);  // -K_D s + Y_f theta_hat of the 9 steps before
  EXPECT_NEAR(est.state().theta_hat.y(), 0.1, 1e-12);
  // A bound above force_max is force_max; a negative one is 0.
  const Vec3 F2 = est.update(Vec3::Zero(), Vec3::Zero(), Vec3(0.05, 0.05, 0.0), Vec3::Zero(), Vec3::Zero(), 0.01,
                             Vec3(-1.0, 0.05, 500.0));
  EXPECT_EQ(F2.x(), 0.0);
  EXPECT_DOUBLE_EQ(F2.y(), 0.05);
  EXPECT_DOUBLE_EQ(est.state().theta_hat.y(), 0.05);
  EXPECT_EQ(est.state().theta_hat.x(), 0.0);
}

// Noise and a bounded disturbance, 600 s: with the boundary layer (K_D Phi = 20 N above D = 4 N and the
// K_D-weighted noise band) the estimates settle and stay bounded; without it m_hat random-walks upwards
// (Y_m s = -lambda e_dot (e_dot + lambda e) has the mean -lambda E[noise^2] < 0 at constant velocity).
TEST(AdaptiveForceEstimator, NoisyPlantBoundaryLayerKeepsEstimatesBounded) {
  const NoisyPlant p;
  const double phi = 0.1;
  const NoisyResult r = runNoisyPlant(shippedWithLayer(phi), p);
  const NoisyResult r0 = runNoisyPlant(shippedWithLayer(0.0), p);
  std::printf("noisy plant 600 s: Phi %.2f m_hat %.3f (max %.3f) theta (%.3f, %.3f) |s_x|max %.4f s_delta rms %.2g; "
              "Phi 0 m_hat %.3f theta (%.3f, %.3f)\n",
              phi, r.m_hat_final, r.m_hat_max, r.theta_final.x(), r.theta_final.y(), r.s_x_abs_max_settled,
              r.s_delta_x_rms_settled, r0.m_hat_final, r0.theta_final.x(), r0.theta_final.y());
  // Bounded, and m_hat barely moves: with no excitation there is nothing to learn it from.
  EXPECT_LT(r.m_hat_max, 0.2);
  EXPECT_LT(r.theta_abs_max, 1.2 * p.f_k / 9.81);
  // theta_x learns the friction to within the layer's force band K_D Phi, and stops there.
  EXPECT_NEAR(9.81 * r.theta_final.x(), p.f_k, 200.0 * phi);
  EXPECT_LT(r.theta_x_change_settled, 0.05);  // kg, 0.5 N in 300 s: rare noise peaks past the edge
  // s has entered the layer and stays in it (noise peaks reach its edge, s_delta is all but zero).
  EXPECT_LT(r.s_x_abs_max_settled, 1.1 * phi);
  EXPECT_LT(r.s_delta_x_rms_settled, 0.01 * phi);
  // The contrast: Phi = 0 lets m_hat climb by ~0.4 kg per minute, and keep climbing.
  EXPECT_GT(r0.m_hat_final, 2.0);
  EXPECT_GT(r0.m_hat_final, 10.0 * r.m_hat_final);
}

// Lateral ripple alone: the push axis follows its trajectory exactly, y carries ripple far beyond the
// layer. Through all axes (Y_m' s) m_hat was pumped by it; from the push axis it stays at zero.
TEST(AdaptiveForceEstimator, LateralRippleDoesNotPumpMass) {
  AdaptiveSettings s = shippedWithLayer(0.0);
  AdaptiveForceEstimator est(s);
  double pumped = 0.0;  // what the all-axes law would have integrated
  for (int k = 0; k < 60000; ++k) {
    const double t = k * 1e-3;
    const double ripple = 0.1 * std::sin(2.0 * M_PI * 2.5 * t);
    est.update(Vec3(0.3 * t, 0.0, 0.0), Vec3(0.3, ripple, 0.0), Vec3(0.3 * t, 0.0, 0.0), Vec3(0.3, 0.0, 0.0),
               Vec3::Zero(), 1e-3);
    pumped -= 1e-3 * s.Gamma_m * est.state().Y_m.dot(est.state().s);
  }
  EXPECT_EQ(est.state().m_hat, 0.0);
  EXPECT_GT(pumped, 1.0);  // kg: the ripple would have moved m_hat this much
}

// A box that does not move (blocked, or heavier than the head can push): F_b saturates at force_max and
// the estimates must not wind up behind it; theta_hat stays where saturation found it.
TEST(AdaptiveForceEstimator, BlockedBoxDoesNotWindUp) {
  AdaptiveSettings s = shippedWithLayer(0.05);
  s.Gamma_f = 1.0;  // slow enough that theta_hat is well inside its bound when F_b saturates
  AdaptiveForceEstimator est(s);
  double theta_at_saturation = -1.0, m_at_saturation = -1.0;
  int saturated_steps = 0;
  for (int k = 0; k < 60000; ++k) {
    const double t = k * 1e-3;
    est.update(Vec3::Zero(), Vec3::Zero(), Vec3(0.3 * t, 0, 0), Vec3(0.3, 0, 0), Vec3::Zero(), 1e-3);
    if (est.state().F_b_unclamped.x() > s.force_max) {
      if (theta_at_saturation < 0.0) {
        theta_at_saturation = est.state().theta_hat.x();
        m_at_saturation = est.state().m_hat;
      }
      ++saturated_steps;
      EXPECT_EQ(est.state().F_b.x(), s.force_max);
    }
  }
  ASSERT_GT(saturated_steps, 50000);
  EXPECT_GT(theta_at_saturation, 0.0);
  EXPECT_EQ(est.state().theta_hat.x(), theta_at_saturation);
  EXPECT_LT(est.state().theta_hat.x(), 0.5 * s.theta_hat_max);
  // Y_m = -lambda e_dot = 0.6 > 0 with s < 0 drives m_hat up too until saturation, then it holds.
  EXPECT_GT(m_at_saturation, 0.0);
  EXPECT_EQ(est.state().m_hat, m_at_saturation);
}

TEST(AdaptiveSettings, LoadsPaperValuesAndRejectsBadOnes) {
  const AdaptiveSettings s = AdaptiveSettings::load(adaptiveNode(), "adaptive");
  EXPECT_DOUBLE_EQ(s.lambda, 2.0);
  EXPECT_DOUBLE_EQ(s.K_D, 200.0);
  EXPECT_DOUBLE_EQ(s.Gamma_m, 10.0);
  EXPECT_DOUBLE_EQ(s.Gamma_f, 10.0);
  expectVecNear(s.active_axes, Vec3(1.0, 1.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(s.Y_f, 9.81);
  EXPECT_DOUBLE_EQ(s.force_max, 150.0);
  EXPECT_GT(s.boundary_layer, 0.0);
  EXPECT_LE(s.Y_f * s.theta_hat_max, s.force_max);

  const auto expectThrowsNaming = [](const std::string& key, const std::string& value, const std::string& field) {
    YAML::Node n = YAML::Clone(adaptiveNode());
    if (value.empty()) {
      n.remove(key);
    } else {
      n[key] = YAML::Load(value);
    }
    try {
      AdaptiveSettings::load(n, "adaptive");
      ADD_FAILURE() << "no ConfigError for " << field;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  expectThrowsNaming("lambda", "-1.0", "adaptive.lambda");
  expectThrowsNaming("lambda", "0.0", "adaptive.lambda");
  expectThrowsNaming("lambda", "", "adaptive.lambda");
  expectThrowsNaming("K_D", "-5", "adaptive.K_D");
  expectThrowsNaming("Gamma_m", "-1", "adaptive.Gamma_m");
  expectThrowsNaming("Gamma_f", "", "adaptive.Gamma_f");
  expectThrowsNaming("active_axes", "[1, 0.5, 0]", "adaptive.active_axes[1]");
  expectThrowsNaming("active_axes", "[1, 0]", "adaptive.active_axes");
  expectThrowsNaming("mass_hat_max", "0", "adaptive.mass_hat_max");
  expectThrowsNaming("force_max", "", "adaptive.force_max");
  expectThrowsNaming("boundary_layer", "-0.01", "adaptive.boundary_layer");
  expectThrowsNaming("boundary_layer", "", "adaptive.boundary_layer");
  expectThrowsNaming("boundary_layer", ".nan", "adaptive.boundary_layer");
  expectThrowsNaming("theta_hat_max", "0", "adaptive.theta_hat_max");
  expectThrowsNaming("theta_hat_max", "300.0", "adaptive.theta_hat_max");  // the old bound, in newtons

  // `enabled` belongs to the caller: a node without it still loads.
  YAML::Node n = YAML::Clone(adaptiveNode());
  n.remove("enabled");
  EXPECT_NO_THROW(AdaptiveSettings::load(n, "adaptive"));
}

// setGains at run time: the estimates are kept, the new gains act from the next update. Gamma_f = 0
// freezes theta_hat while s stays outside the boundary layer (it moved before); K_D changes the PD term
// by exactly (K_D' - K_D) s.
TEST(AdaptiveGainsTest, SetGainsKeepsTheEstimatesAndActsFromTheNextUpdate) {
  AdaptiveSettings s = allAxes();
  s.boundary_layer = 0.01;
  AdaptiveForceEstimator est(s);
  const double dt = 0.001;
  // The robot 0.1 m behind and 0.1 m/s slower than the desired trajectory: s_x = -0.1 + 2 (-0.1) = -0.3.
  const Vec3 x(-0.1, 0, 0), v(0.2, 0, 0), xd(0, 0, 0), vd(0.3, 0, 0);
  for (int k = 0; k < 100; ++k) est.update(x, v, xd, vd, Vec3::Zero(), dt);
  const double theta_before = est.state().theta_hat.x();
  EXPECT_GT(theta_before, 0.0);  // s_x < 0 pushes theta_hat up: -Gamma_f Y_f s_delta dt per step

  AdaptiveGains g = s.gains();
  g.Gamma_f = 0.0;
  g.K_D = 100.0;
  est.setGains(g);
  EXPECT_EQ(est.state().theta_hat.x(), theta_before);  // nothing moved at the change itself
  const double m_before = est.state().m_hat;  // the law uses the estimates, then advances them
  const Vec3 F = est.update(x, v, xd, vd, Vec3::Zero(), dt);
  const AdaptiveState& st = est.state();
  EXPECT_EQ(st.theta_hat.x(), theta_before);  // Gamma_f = 0: frozen
  // F_b = Y_m m_hat + Y_f theta_hat - K_D s with the new K_D (Y_m = -lambda e_dot, e_dot = -0.1).
  const double expected = st.Y_m.x() * m_before + s.Y_f * theta_before - 100.0 * st.s.x();
  EXPECT_NEAR(F.x(), expected, 1e-12);
  EXPECT_NEAR(st.s.x(), -0.3, 1e-12);
  for (int k = 0; k < 100; ++k) est.update(x, v, xd, vd, Vec3::Zero(), dt);
  EXPECT_EQ(est.state().theta_hat.x(), theta_before);
  EXPECT_EQ(est.settings().K_D, 100.0);
}

TEST(AdaptiveGainsTest, SetGainsRefusesABadGainByNameAndKeepsThePrevious) {
  const AdaptiveSettings s = allAxes();
  AdaptiveForceEstimator est(s);
  const auto refused = [&](AdaptiveGains g, const std::string& field, const std::string& reason) {
    try {
      est.setGains(g);
      ADD_FAILURE() << "accepted " << field;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.field(), field);
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
    const AdaptiveGains now = est.settings().gains();
    EXPECT_EQ(now.lambda, s.lambda);
    EXPECT_EQ(now.K_D, s.K_D);
    EXPECT_EQ(now.Gamma_m, s.Gamma_m);
    EXPECT_EQ(now.Gamma_f, s.Gamma_f);
    EXPECT_EQ(now.boundary_layer, s.boundary_layer);
  };
  AdaptiveGains g = s.gains();
  g.lambda = 0.0;
  refused(g, "adaptive.lambda", "must be positive");
  g = s.gains();
  g.K_D = -1.0;
  refused(g, "adaptive.K_D", "out of range");
  g = s.gains();
  g.Gamma_m = std::nan("");
  refused(g, "adaptive.Gamma_m", "NaN");
  g = s.gains();
  g.boundary_layer = std::numeric_limits<double>::infinity();
  refused(g, "adaptive.boundary_layer", "not finite");
  // The loader refuses the same value with the same field and reason.
  YAML::Node node = adaptiveNode();
  node["lambda"] = 0.0;
  try {
    AdaptiveSettings::load(node, "adaptive");
    ADD_FAILURE() << "loaded lambda 0";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "adaptive.lambda: must be positive");
  }
}
