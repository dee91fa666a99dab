#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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

}  // namespace

TEST(AdaptiveForceEstimator, TwoStepsMatchHandComputedLaw) {
  AdaptiveForceEstimator est(allAxes());
  const Vec3 x(0.1, -0.2, 0.0), xd(0.5, 0.0, 0.1);
  const Vec3 x_d(0.2, -0.1, 0.0), xd_d(0.3, 0.2, 0.0), xdd_d(1.0, 0.0, -0.5);
  const double dt = 0.01;
  // e = (-0.1, -0.1, 0), e_dot = (0.2, -0.2, 0.1), s = e_dot + 2 e = (0, -0.4, 0.1),
  // Y_m = x_dd_d - 2 e_dot = (0.6, 0.4, -0.7); estimates 0 -> F_b = -200 s = (0, 80, -20).
  Vec3 F = est.update(x, xd, x_d, xd_d, xdd_d, dt);
  expectVecNear(est.state().e, Vec3(-0.1, -0.1, 0.0), 1e-12);
  expectVecNear(est.state().e_dot, Vec3(0.2, -0.2, 0.1), 1e-12);
  expectVecNear(est.state().s, Vec3(0.0, -0.4, 0.1), 1e-12);
  expectVecNear(est.state().Y_m, Vec3(0.6, 0.4, -0.7), 1e-12);
  expectVecNear(F, Vec3(0.0, 80.0, -20.0), 1e-9);
  expectVecNear(est.state().F_b, F, 0.0);
  // Y_m' s = -0.23: m_hat = 0 + 0.01 * (-10)(-0.23) = 0.023; theta_hat = -0.01 * 10 * s = (0, 0.04, -0.01).
  EXPECT_NEAR(est.state().m_hat, 0.023, 1e-12);
  expectVecNear(est.state().theta_hat, Vec3(0.0, 0.04, -0.01), 1e-12);
  // Second step, same inputs: F_b = 0.023 Y_m + theta_hat - 200 s = (0.0138, 80.0492, -20.0261).
  F = est.update(x, xd, x_d, xd_d, xdd_d, dt);
  expectVecNear(F, Vec3(0.0138, 80.0492, -20.0261), 1e-9);
  EXPECT_NEAR(est.state().m_hat, 0.046, 1e-12);
  expectVecNear(est.state().theta_hat, Vec3(0.0, 0.08, -0.02), 1e-12);
}

TEST(AdaptiveForceEstimator, ScalarRegressorEntersForceAndUpdate) {
  AdaptiveSettings settings = allAxes();
  settings.Y_f = 2.0;
  AdaptiveForceEstimator est(settings);
  const Vec3 x(0.1, -0.2, 0.0), xd(0.5, 0.0, 0.1);
  const Vec3 x_d(0.2, -0.1, 0.0), xd_d(0.3, 0.2, 0.0), xdd_d(1.0, 0.0, -0.5);
  // Same inputs as above, s = (0, -0.4, 0.1): theta_hat = -dt Gamma_f Y_f s = (0, 0.08, -0.02).
  est.update(x, xd, x_d, xd_d, xdd_d, 0.01);
  expectVecNear(est.state().theta_hat, Vec3(0.0, 0.08, -0.02), 1e-12);
  // Second step: F_b = 0.023 Y_m + Y_f theta_hat - 200 s = (0.0138, 80.1692, -20.0561).
  const Vec3 F = est.update(x, xd, x_d, xd_d, xdd_d, 0.01);
  expectVecNear(F, Vec3(0.0138, 80.1692, -20.0561), 1e-9);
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
  const AdaptiveSettings s = AdaptiveSettings::load(adaptiveNode(), "adaptive");
  const double m = 5.0, f_k = 0.6 * 5.0 * 9.81;
  const PlantResult r = runPlant(s, m, f_k, 0.3, 20.0, 1e-4);
  EXPECT_GT(r.v_min_after_start, 0.0);
  EXPECT_LT(r.max_rel_increase, 1e-6);
  EXPECT_GE(r.m_hat_min, 0.0);
  // With the shipped regressor Y_f = g, theta = mu m: the friction force Y_f theta is learnt within 20 s.
  EXPECT_NEAR(s.Y_f * r.theta_final, f_k, 0.01 * f_k);
  EXPECT_LT(r.V_last, r.V_first);
  std::printf("paper gains: s=%.3g e=%.3g theta=%.4f m_hat in [%.4f, %.4f] max dV/V=%.3g V %.4g -> %.4g\n",
              r.s_final, r.e_final, r.theta_final, r.m_hat_min, r.m_hat_max, r.max_rel_increase, r.V_first,
              r.V_last);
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
  s.mass_hat_max = 2.0;
  s.theta_hat_max = 5.0;
  s.force_max = 30.0;
  AdaptiveForceEstimator est(s);
  // s = -2, Y_m = 1 + 2 = 3 per axis: Y_m' s < 0 drives m_hat up, s < 0 drives theta_hat up.
  for (int k = 0; k < 200; ++k) {
    const Vec3 F = est.update(Vec3::Zero(), Vec3::Zero(), Vec3::Constant(0.5), Vec3::Constant(1.0),
                              Vec3::Constant(1.0), 0.01);
    EXPECT_LE(F.cwiseAbs().maxCoeff(), s.force_max);
    EXPECT_LE(est.state().m_hat, s.mass_hat_max);
    EXPECT_LE(est.state().theta_hat.cwiseAbs().maxCoeff(), s.theta_hat_max);
  }
  EXPECT_DOUBLE_EQ(est.state().m_hat, s.mass_hat_max);
  expectVecNear(est.state().theta_hat, Vec3::Constant(s.theta_hat_max), 0.0);
  expectVecNear(est.state().F_b, Vec3::Constant(s.force_max), 0.0);  // the returned (clamped) command
  // s = 2, Y_m = 10 - 2 = 8 per axis: Y_m' s > 0 drives m_hat down from its bound and stops at zero.
  for (int k = 0; k < 200; ++k) {
    est.update(Vec3::Zero(), Vec3::Zero(), Vec3::Constant(-0.5), Vec3::Constant(-1.0), Vec3::Constant(10.0), 0.01);
    EXPECT_GE(est.state().m_hat, 0.0);
  }
  EXPECT_EQ(est.state().m_hat, 0.0);
  expectVecNear(est.state().theta_hat, Vec3::Constant(-s.theta_hat_max), 0.0);
  expectVecNear(est.state().F_b, Vec3::Constant(-s.force_max), 0.0);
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

  // `enabled` belongs to the caller: a node without it still loads.
  YAML::Node n = YAML::Clone(adaptiveNode());
  n.remove("enabled");
  EXPECT_NO_THROW(AdaptiveSettings::load(n, "adaptive"));
}
