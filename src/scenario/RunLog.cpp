#include "adaptive_locomanip/scenario/RunLog.h"

#include "adaptive_locomanip/common/Rotation.h"

namespace adaptive_locomanip {

void writeRunLogHeader(std::ostream& os) {
  os << "t,x,y,z,roll,pitch,yaw,vx,vy,vz,v_fwd_mean,est_x,est_y,est_z,est_roll,est_pitch,est_yaw,est_vx,est_vy,est_vz,"
        "des_x,des_y,des_yaw,des_vx,des_vy,cmd_vx,cmd_vy,cmd_yaw_rate,m_hat,theta_x,theta_y,theta_z,"
        "F_b_x,F_b_y,F_b_z,s_x,s_y,s_z,grf_x,grf_y,grf_z,obj_x,obj_y,obj_z,obj_contact,contact_FR,contact_FL,contact_RR,"
        "contact_RL,foot_force_FR,foot_force_FL,foot_force_RR,foot_force_RL,mode,traction_mu,slip,slip_drift,true_slip_FR,true_slip_FL,true_slip_RR,true_slip_RL,obj_yaw,terrain_pitch,weight_ratio\n";
}

void writeRunLogRow(std::ostream& os, const RunLogRow& r) {
  const GroundTruth& g = r.truth;
  const Vec3 rpy = rpyFromRotation(g.quat.toRotationMatrix());
  const BodyState& e = r.estimate;
  const AdaptiveState& a = r.adaptive;
  const Vec3& F_b = r.F_b_world;
  Vec3 grf = Vec3::Zero();
  for (const auto& f : r.ground_forces) grf += f;
  const Vec3& p = r.desired.position;
  const Vec3& vd = r.desired.velocity;
  const VelocityCommand& c = r.desired.command;
  os << r.t << ',' << g.pos.x() << ',' << g.pos.y() << ',' << g.pos.z() << ',' << rpy[0] << ',' << rpy[1] << ','
     << rpy[2] << ',' << g.vel.x() << ',' << g.vel.y() << ',' << g.vel.z() << ',' << r.forward_velocity_mean << ','
     << e.pos.x() << ',' << e.pos.y() << ',' << e.pos.z() << ',' << e.rpy.x() << ',' << e.rpy.y() << ','
     << e.rpy.z() << ',' << e.vel.x() << ',' << e.vel.y() << ',' << e.vel.z() << ',' << p.x() << ',' << p.y() << ','
     << r.desired.yaw << ',' << vd.x() << ',' << vd.y() << ',' << c.vx << ',' << c.vy << ',' << c.yaw_rate << ','
     << a.m_hat << ',' << a.theta_hat.x() << ',' << a.theta_hat.y() << ',' << a.theta_hat.z() << ',' << F_b.x()
     << ',' << F_b.y() << ',' << F_b.z() << ',' << a.s.x() << ',' << a.s.y() << ',' << a.s.z() << ',' << grf.x()
     << ',' << grf.y() << ',' << grf.z() << ',' << g.object_pos.x() << ',' << g.object_pos.y() << ','
     << g.object_pos.z() << ',' << (g.object_contact ? 1 : 0);
  for (int leg = 0; leg < kNumLegs; ++leg) os << ',' << (r.contact[leg] ? 1 : 0);
  for (int leg = 0; leg < kNumLegs; ++leg) os << ',' << r.foot_force[leg];
  os << ',' << (r.fallen ? "safe_damping" : "walking") << ',' << r.traction_mu << ',' << r.slip << ',' << r.slip_drift;
  for (int leg = 0; leg < kNumLegs; ++leg) os << ',' << g.foot_slip_speed[leg];
  os << ',' << rpyFromRotation(g.object_quat.toRotationMatrix())[2] << ',' << r.terrain_pitch << ',' << r.weight_ratio
     << '\n';
}

}  // namespace adaptive_locomanip
