#include "adaptive_locomanip/scenario/MetricsRecorder.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace adaptive_locomanip {

namespace {
constexpr double kFallHeight = 0.15;      // m, CONTRACT.md
constexpr double kFallTilt = 0.8;         // rad, CONTRACT.md
constexpr double kMovingMeanWindow = 0.5; // s, CONTRACT.md
constexpr double kTeleportStep = 0.05;    // m per tick: larger jumps are scenario events, not pushing

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream os;
  os << std::setprecision(6) << v;
  return os.str();
}
}  // namespace

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double idx = p * (v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(idx));
  const std::size_t hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (v[hi] - v[lo]) * (idx - lo);
}

std::string Metrics::toJson() const {
  std::ostringstream os;
  writeJson(os, "");
  return os.str();
}

// One level of keys at `indent` + two spaces, in braces; the robots section nests one level deeper.
void Metrics::writeJson(std::ostream& os, const std::string& indent) const {
  const std::string in = indent + "  ";
  os << "{\n";
  os << in << "\"scenario\": \"" << scenario << "\",\n";
  os << in << "\"controller\": \"" << controller << "\",\n";
  os << in << "\"completed\": " << (completed ? "true" : "false") << ",\n";
  os << in << "\"fell\": " << (fell ? "true" : "false") << ",\n";
  os << in << "\"fell_time_s\": " << (fell ? num(fell_time) : "null") << ",\n";
  os << in << "\"sim_time_s\": " << num(sim_time_s) << ",\n";
  os << in << "\"wall_time_s\": " << num(wall_time_s) << ",\n";
  os << in << "\"realtime_factor\": " << num(realtime_factor) << ",\n";
  os << in << "\"window\": [" << num(window_start) << ", " << num(window_end) << "],\n";
  os << in << "\"vx_des\": " << num(vx_des) << ",\n";
  os << in << "\"vx_rmse\": " << num(vx_rmse) << ",\n";
  os << in << "\"vx_mean\": " << num(vx_mean) << ",\n";
  os << in << "\"pos_err_rmse\": " << num(pos_err_rmse) << ",\n";
  os << in << "\"est_vx_rmse\": " << num(est_vx_rmse) << ",\n";
  os << in << "\"lateral_vel_rmse\": " << num(lateral_vel_rmse) << ",\n";
  os << in << "\"yaw_rate_rmse\": " << num(yaw_rate_rmse) << ",\n";
  os << in << "\"object_displacement_m\": " << (has_object ? num(object_displacement_m) : "0") << ",\n";
  if (has_object) os << in << "\"object_contact_fraction\": " << num(object_contact_fraction) << ",\n";
  os << in << "\"mass_hat_final\": " << num(mass_hat_final) << ",\n";
  os << in << "\"theta_hat_final\": [";
  for (std::size_t i = 0; i < theta_hat_final.size(); ++i) os << (i ? ", " : "") << num(theta_hat_final[i]);
  os << "],\n";
  os << in << "\"events\": [";
  for (std::size_t i = 0; i < events.size(); ++i) {
    const EventMetric& e = events[i];
    os << (i ? ",\n" : "\n") << in << "  {\"t\": " << num(e.t) << ", \"kind\": \"" << e.kind << "\", \"vx_min\": " << num(e.vx_min)
       << ", \"vx_max\": " << num(e.vx_max) << ", \"recovery_time_s\": " << num(e.recovery_time_s) << "}";
  }
  os << (events.empty() ? "],\n" : "\n" + in + "],\n");
  os << in << "\"mpc_solves\": " << mpc_solves << ",\n";
  os << in << "\"mpc_solve_ms_p50\": " << num(mpc_solve_ms_p50) << ",\n";
  os << in << "\"mpc_solve_ms_p99\": " << num(mpc_solve_ms_p99) << ",\n";
  os << in << "\"mpc_solve_ms_max\": " << num(mpc_solve_ms_max) << ",\n";
  os << in << "\"mpc_iters_mean\": " << num(mpc_iters_mean) << ",\n";
  os << in << "\"mpc_failures\": " << mpc_failures << ",\n";
  os << in << "\"robot_mass_sim_kg\": " << num(robot_mass_sim_kg);
  for (const auto& kv : extra) os << ",\n" << in << "\"" << kv.first << "\": " << num(kv.second);
  if (!error.empty()) os << ",\n" << in << "\"error\": \"" << error << "\"";
  if (!robots.empty()) {
    os << ",\n" << in << "\"robots\": {";
    for (std::size_t i = 0; i < robots.size(); ++i) {
      os << (i ? ",\n" : "\n") << in << "  \"" << robots[i].robot << "\": ";
      robots[i].writeJson(os, in + "  ");
    }
    os << "\n" << in << "}";
  }
  os << "\n" << indent << "}";
  if (indent.empty()) os << "\n";
}

MetricsRecorder::MetricsRecorder(const TerrainSpec& terrain, double window_start, double window_end, double dt,
                                 const ObjectSpec& object)
    : terrain_(terrain),
      window_start_(window_start),
      window_end_(window_end),
      dt_(dt),
      window_len_(std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(kMovingMeanWindow / dt)))),
      fwd_(window_len_),
      lat_(window_len_),
      yaw_rate_(window_len_),
      events_(terrain, object.enabled ? object.events : std::vector<ObjectEvent>{},
              object.enabled && !object.friction_given),
      object_size_(object.size) {
  if (!object.enabled) return;
  for (std::size_t i = 0; i < object.events.size(); ++i) {
    if (object.events[i].type != ObjectEvent::Type::Remove) continue;
    double back = std::numeric_limits<double>::infinity();
    for (std::size_t j = i + 1; j < object.events.size(); ++j) {
      if (object.events[j].type == ObjectEvent::Type::PlaceAhead) {
        back = object.events[j].t;
        break;
      }
    }
    object_away_.emplace_back(object.events[i].t, back);
  }
}

bool MetricsRecorder::objectAway(double t) const {
  for (const auto& a : object_away_) {
    if (t + 1e-9 >= a.first && t + 1e-9 < a.second) return true;
  }
  return false;
}

Vec3 MetricsRecorder::forwardDirection(double yaw, const VelocityCommand& cmd, double x, double y,
                                       double* speed) const {
  Vec3 d_heading;
  if (cmd.vy == 0.0) {
    d_heading = Vec3::UnitX();
    *speed = cmd.vx;
  } else if (cmd.vx == 0.0) {
    d_heading = Vec3::UnitY();
    *speed = cmd.vy;
  } else {
    d_heading = Vec3(cmd.vx, cmd.vy, 0.0).normalized();
    *speed = std::hypot(cmd.vx, cmd.vy);
  }
  Vec3 d = Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * d_heading;
  d.z() = std::tan(terrain_.slopeAngleAt(x, y)) * d.x();  // the slope rises along +x
  return d.normalized();
}

Vec3 MetricsRecorder::objectFront(const GroundTruth& truth, const Vec3& d) const {
  const Mat3 R = truth.object_quat.toRotationMatrix();
  int axis = 0;
  for (int i = 1; i < 3; ++i) {
    if (std::abs(R.col(i).dot(d)) > std::abs(R.col(axis).dot(d))) axis = i;
  }
  const double sign = R.col(axis).dot(d) >= 0.0 ? 1.0 : -1.0;
  return truth.object_pos + sign * 0.5 * object_size_[axis] * R.col(axis);
}

double MetricsRecorder::MovingMean::add(double v) {
  sum += v;
  if (count == values.size()) {
    sum -= values[next];  // the oldest leaves
  } else {
    ++count;
  }
  values[next] = v;
  next = (next + 1) % values.size();
  return sum / static_cast<double>(count);
}

bool MetricsRecorder::isFallen(const GroundTruth& truth) const {
  const double ground = terrain_.heightAt(truth.pos.x(), truth.pos.y());
  if (truth.pos.z() - ground < kFallHeight) return true;
  const double a = terrain_.slopeAngleAt(truth.pos.x(), truth.pos.y());
  const Vec3 n_world(-std::sin(a), 0.0, std::cos(a));
  const Vec3 n = truth.quat.toRotationMatrix().transpose() * n_world;
  const double roll = std::atan2(n.y(), n.z());
  const double pitch = std::atan2(-n.x(), std::hypot(n.y(), n.z()));
  return std::abs(roll) > kFallTilt || std::abs(pitch) > kFallTilt;
}

void MetricsRecorder::record(const MetricsSample& s) {
  double v_cmd = 0.0;
  const Vec3 d = forwardDirection(s.desired_yaw, s.command, s.truth.pos.x(), s.truth.pos.y(), &v_cmd);
  const Vec3 across = Vec3::UnitZ().cross(d).normalized();
  fwd_mean_ = fwd_.add(s.truth.vel.dot(d));
  const double lat_mean = lat_.add(s.truth.vel.dot(across));
  const double yaw_rate = (s.truth.quat.toRotationMatrix() * s.truth.omega_body).z();
  const double yaw_rate_mean = yaw_rate_.add(yaw_rate);

  const Vec3 front = objectFront(s.truth, d);
  events_.record(s.t, fwd_mean_, v_cmd, s.truth.pos, s.truth.has_object, s.truth.object_pos, &front);

  if (!fell_ && isFallen(s.truth)) {
    fell_ = true;
    fell_time_ = s.t;
  }
  if (s.truth.has_object) {
    if (have_prev_object_) {
      const double step = (s.truth.object_pos - prev_object_).head<2>().norm();
      if (step < kTeleportStep) object_path_ += step;
    }
    prev_object_ = s.truth.object_pos;
    have_prev_object_ = true;
  }

  if (s.t + 1e-9 < window_start_ || s.t > window_end_ + 1e-9) return;
  const double cos_a = std::cos(terrain_.slopeAngleAt(s.truth.pos.x(), s.truth.pos.y()));
  const double pos_err = (s.truth.pos - s.desired_pos).head<2>().dot(d.head<2>().normalized()) / cos_a;
  const double est_err = (s.estimate.vel - s.truth.vel).dot(d);
  n_ += 1;
  if (!objectAway(s.t)) {
    n_object_in_play_ += 1;
    if (s.truth.object_contact) n_contact_ += 1;
  }
  if (s.truth.has_push_force) {
    n_push_ += 1;
    sum_push_ += s.truth.object_push_force.dot(d);
  }
  sum_v_err2_ += (fwd_mean_ - v_cmd) * (fwd_mean_ - v_cmd);
  sum_v_ += fwd_mean_;
  sum_v_des_ += v_cmd;
  sum_lat2_ += lat_mean * lat_mean;
  sum_yaw_rate_err2_ += (yaw_rate_mean - s.command.yaw_rate) * (yaw_rate_mean - s.command.yaw_rate);
  sum_pos_err2_ += pos_err * pos_err;
  sum_est_err2_ += est_err * est_err;
}

void MetricsRecorder::finish(Metrics* m) const {
  m->window_start = window_start_;
  m->window_end = window_end_;
  m->fell = fell_;
  m->fell_time = fell_time_;
  m->object_displacement_m = object_path_;
  m->events = events_.finish();
  if (events_.droppedEvents() > 0) m->extra.emplace_back("events_dropped", static_cast<double>(events_.droppedEvents()));
  if (n_ > 0) {
    m->vx_rmse = std::sqrt(sum_v_err2_ / n_);
    m->vx_mean = sum_v_ / n_;
    m->vx_des = sum_v_des_ / n_;
    m->pos_err_rmse = std::sqrt(sum_pos_err2_ / n_);
    m->est_vx_rmse = std::sqrt(sum_est_err2_ / n_);
    m->lateral_vel_rmse = std::sqrt(sum_lat2_ / n_);
    m->yaw_rate_rmse = std::sqrt(sum_yaw_rate_err2_ / n_);
    m->object_contact_fraction = n_object_in_play_ > 0 ? n_contact_ / n_object_in_play_ : 0.0;
    m->has_push_force = n_push_ > 0;
    m->object_push_force_n = n_push_ > 0 ? sum_push_ / n_push_ : 0.0;
  } else {
    m->vx_rmse = m->vx_mean = m->pos_err_rmse = m->est_vx_rmse = std::nan("");
  }
}

}  // namespace adaptive_locomanip
