// UnifiedMpc::solve() allocates nothing of its own once the QP of a stance-force count exists (the QP
// solver is a stub here: Ipopt allocates internally, inevitably). Counts malloc through glibc's
// __libc_malloc, so it holds for Eigen and operator new alike.
#include <gtest/gtest.h>

#include <cstddef>
#include <memory>

#include "adaptive_locomanip/common/YamlLoad.h"
#include "adaptive_locomanip/mpc/UnifiedMpc.h"

#include "../common/MallocCounter.h"

using namespace adaptive_locomanip;

namespace {

// Returns a fixed interior point with multipliers, without counting its own allocations.
class StubSolver : public QpSolver {
 public:
  QpStatus init(const QpProblem& p) override {
    const bool was_counting = g_counting;
    g_counting = false;
    x_ = VecX::Constant(p.g.size(), 10.0);
    duals_.z_lower = VecX::Constant(p.g.size(), 1e-3);
    duals_.z_upper = VecX::Zero(p.g.size());
    duals_.y = VecX::Zero(p.A.rows());
    g_counting = was_counting;
    return QpStatus::Success;
  }
  QpStatus hotstart(const QpProblem& p, const VecX&) override { return init(p); }
  QpStatus hotstart(const QpProblem& p, const VecX&, const QpDuals&) override { return init(p); }
  const VecX& solution() const override { return x_; }
  int iterations() const override { return 1; }
  double objective() const override { return 0.0; }
  const QpDuals& duals() const override { return duals_; }

 private:
  VecX x_;
  QpDuals duals_;
};

MpcInput trotInput(int horizon, int phase) {
  MpcInput in;
  in.x0.setZero();
  in.x0[2] = 0.3;
  in.x0[6] = 0.3;
  in.x0[12] = 9.81;
  for (int k = 0; k < horizon; ++k) {
    SrbState x = in.x0;
    x[0] = 0.012 * (k + 1);
    in.x_des.push_back(x);
    const bool first = ((k + phase) / (horizon / 2)) % 2 == 0;
    in.contact.push_back({first, !first, !first, first});
  }
  in.foot_rel_world = {Vec3(0.18, -0.13, -0.3), Vec3(0.18, 0.13, -0.3), Vec3(-0.18, -0.13, -0.3),
                       Vec3(-0.18, 0.13, -0.3)};
  in.F_b = Vec3(20.0, 0.0, 0.0);
  return in;
}

}  // namespace

TEST(UnifiedMpcAllocations, SolveAllocatesNothingAfterWarmUp) {
  const YAML::Node root = yaml::loadFile("config/controller.yaml");
  for (const auto pyramid : {FrictionPyramid::Square, FrictionPyramid::Octagon})
  for (bool manipulation : {true, false}) {
    MpcSettings s = MpcSettings::load(yaml::child(root, "", "mpc"), "mpc");
    s.manipulation_states = manipulation;
    s.pyramid = pyramid;  // the octagon's rows and their multipliers too
    SrbModelParams model;
    model.mass = 12.45;
    model.inertia_body = Eigen::Vector3d(0.0168, 0.0565, 0.064).asDiagonal();
    UnifiedMpc mpc(s, model, std::make_unique<StubSolver>());
    std::vector<MpcInput> inputs;
    for (int phase = 0; phase < s.horizon; ++phase) inputs.push_back(trotInput(s.horizon, phase));
    inputs.push_back(trotInput(s.horizon, 0));
    inputs.back().contact[3] = {true, true, true, true};  // another stance-force count
    for (const MpcInput& in : inputs) ASSERT_EQ(mpc.solve(in).status, QpStatus::Success);  // warm-up
    g_allocations = 0;
    g_counting = true;
    for (int round = 0; round < 2; ++round) {
      for (const MpcInput& in : inputs) mpc.solve(in);
    }
    g_counting = false;
    EXPECT_EQ(g_allocations, 0) << "manipulation_states " << manipulation << " octagon "
                                << (pyramid == FrictionPyramid::Octagon);
  }
}
