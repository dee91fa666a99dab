// adaptive_force_node: estimate + desired state -> AdaptiveStage -> F_b (WrenchStamped, odom frame) and
// the adaptive law's state (m_hat, theta_hat, s). Live gains: dynamic_reconfigure (cfg/AdaptiveGains.cfg),
// applied at the next tick. F_b's bound from traction and whether the legs stood (the law then holds) come in BodyEstimate. Diagnostics: the input rate and the estimates (saturation).
#include <cstdio>

#include <pluginlib/class_list_macros.hpp>

#include "adaptive_locomanip/AdaptiveGainsConfig.h"
#include "adaptive_locomanip/common/Mailbox.h"
#include "adaptive_locomanip/control/AdaptiveStage.h"
#include "adaptive_locomanip/control/Health.h"
#include "adaptive_locomanip/ros/Conversions.h"
#include "adaptive_locomanip/ros/GraphNodelet.h"
#include "adaptive_locomanip/ros/NodeDiagnostics.h"
#include "adaptive_locomanip/ros/Reconfigure.h"
#include "adaptive_locomanip/ros/TickSync.h"

namespace adaptive_locomanip {
namespace ros_nodes {

namespace {

AdaptiveGainsConfig toConfig(const AdaptiveGains& g) {
  AdaptiveGainsConfig c;
  c.lambda = g.lambda;
  c.K_D = g.K_D;
  c.Gamma_m = g.Gamma_m;
  c.Gamma_f = g.Gamma_f;
  c.boundary_layer = g.boundary_layer;
  return c;
}

AdaptiveGains fromConfig(const AdaptiveGainsConfig& c) {
  return {c.lambda, c.K_D, c.Gamma_m, c.Gamma_f, c.boundary_layer};
}

}  // namespace

class AdaptiveForceNodelet : public GraphNodelet {
 private:
  void init() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    config_ = loadControllerConfig(pnh);
    frames_ = loadFrames(pnh);
    stage_ = std::make_unique<AdaptiveStage>(config_.settings);
    stage_->reset();
    force_pub_ = nh.advertise<geometry_msgs::WrenchStamped>(topic(pnh, "manipulation_force"), kQueueSize);
    state_pub_ = nh.advertise<AdaptiveStateStamped>(topic(pnh, "adaptive_state"), kQueueSize);
    diagnostics_ = std::make_unique<NodeDiagnostics>(nh, pnh, getName(), topic(pnh, "body_estimate"),
                                                     1.0 / config_.settings.dt);
    diagnostics_->updater().add("adaptive estimates", this, &AdaptiveForceNodelet::reportEstimates);
    body_sub_ = subscribe<BodyEstimate>(nh, topic(pnh, "body_estimate"),
                                        [this](const BodyEstimateConstPtr& m) { sync_.add<0>(m); });
    desired_sub_ = subscribe<DesiredState>(nh, topic(pnh, "desired_state"),
                                           [this](const DesiredStateConstPtr& m) { sync_.add<1>(m); });
    reconfigure_ = std::make_unique<ReconfigureServer<AdaptiveGainsConfig>>(
        pnh, toConfig(stage_->settings().gains()), [this](const AdaptiveGainsConfig& c) {
          const AdaptiveGains g = fromConfig(c);
          g.validate("adaptive");
          gains_.post(g);
        });
  }

  void reportEstimates(diagnostic_updater::DiagnosticStatusWrapper& status) {
    if (!stage_->enabled()) {
      status.summary(diagnostic_msgs::DiagnosticStatus::OK, "baseline controller: F_b = 0");
      return;
    }
    const AdaptiveState& st = stage_->output().state;
    summarize(status, adaptiveHealth(st, stage_->settings()));
    const AdaptiveGains g = stage_->settings().gains();
    status.add("m_hat (kg)", st.m_hat);
    char buf[192];
    std::snprintf(buf, sizeof(buf), "%.3f %.3f %.3f", st.theta_hat.x(), st.theta_hat.y(), st.theta_hat.z());
    status.add("theta_hat (heading frame)", buf);
    std::snprintf(buf, sizeof(buf), "%.1f %.1f %.1f", st.F_b.x(), st.F_b.y(), st.F_b.z());
    status.add("F_b (N, heading frame)", buf);
    std::snprintf(buf, sizeof(buf), "%.3f %.3f %.3f", st.s.x(), st.s.y(), st.s.z());
    status.add("s (m/s)", buf);
    std::snprintf(buf, sizeof(buf), "lambda %g, K_D %g, Gamma_m %g, Gamma_f %g, boundary_layer %g", g.lambda, g.K_D,
                  g.Gamma_m, g.Gamma_f, g.boundary_layer);
    status.add("gains", buf);
  }

  void onTick(const BodyEstimateConstPtr& body, const DesiredStateConstPtr& desired, bool repeat) {
    if (!repeat) {
      diagnostics_->tickInput();
      if (gains_.take(&new_gains_)) stage_->setGains(new_gains_);  // validated when posted
      const EstimationOutput est = fromMsg(*body);
      const TractionEstimate traction = tractionFrom(*body);
      const AdaptiveOutput& out =
          stage_->update(est.body, fromMsg(*desired), est.fallen, body->traction_enabled ? &traction : nullptr,
                         body->legs_stood);
      auto force = boost::make_shared<geometry_msgs::WrenchStamped>(toWrench(out, frames_));
      auto state = boost::make_shared<AdaptiveStateStamped>(toMsg(out, stage_->enabled()));
      force->header.stamp = state->header.stamp = body->header.stamp;
      force_ = force;
      state_ = state;
    }
    force_pub_.publish(force_);
    state_pub_.publish(state_);
  }

  ControllerConfig config_;
  Frames frames_;  // the robot's tf prefix applied (loadFrames)
  std::unique_ptr<AdaptiveStage> stage_;
  Mailbox<AdaptiveGains> gains_;  // from the reconfigure callback to the tick
  AdaptiveGains new_gains_;
  std::unique_ptr<ReconfigureServer<AdaptiveGainsConfig>> reconfigure_;
  std::unique_ptr<NodeDiagnostics> diagnostics_;
  // Published as shared pointers: zero-copy between nodelets.
  geometry_msgs::WrenchStampedConstPtr force_;
  AdaptiveStateStampedConstPtr state_;
  ros::Publisher force_pub_, state_pub_;
  ros::Subscriber body_sub_, desired_sub_;
  TickSync<BodyEstimate, DesiredState> sync_{
      [this](const BodyEstimateConstPtr& b, const DesiredStateConstPtr& d, bool r) { onTick(b, d, r); }};
};

}  // namespace ros_nodes
}  // namespace adaptive_locomanip

PLUGINLIB_EXPORT_CLASS(adaptive_locomanip::ros_nodes::AdaptiveForceNodelet, nodelet::Nodelet)
