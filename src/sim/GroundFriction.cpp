#include "adaptive_locomanip/sim/GroundFriction.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

// The stage functions below are MuJoCo 2.2.2's own order (src/engine/engine_forward.c at tag 2.2.2:
// mj_fwdPosition, mj_step1, mj_forwardSkip); another version may order or add stages differently.
static_assert(mjVERSION_HEADER == 222, "GroundFriction replays MuJoCo 2.2.2's position stage; check engine_forward.c");

namespace adaptive_locomanip {

namespace {

// mj_fwdPosition up to and including collision detection.
void positionUntilCollision(const mjModel* m, mjData* d) {
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_camlight(m, d);
  mj_tendon(m, d);
  mj_crb(m, d);
  mj_factorM(m, d);
  mj_collision(m, d);
}

// The rest of mj_fwdPosition: constraints from the contacts, actuator transmission, projection.
void positionAfterCollision(const mjModel* m, mjData* d) {
  mj_makeConstraint(m, d);
  mj_transmission(m, d);
  mj_projectConstraint(m, d);
}

void position(const mjModel* m, mjData* d, const GroundFriction& friction) {
  positionUntilCollision(m, d);
  friction.apply(m, d);
  positionAfterCollision(m, d);
}

}  // namespace

GroundFriction::GroundFriction(const TerrainSpec& terrain, std::vector<int> ground_geoms)
    : terrain_(terrain), ground_geoms_(std::move(ground_geoms)) {
  if (mj_version() != mjVERSION_HEADER)
    throw std::runtime_error("GroundFriction: MuJoCo library version " + std::to_string(mj_version()) +
                             " is not the headers' " + std::to_string(mjVERSION_HEADER));
}

bool GroundFriction::isGround(int geom) const {
  return std::find(ground_geoms_.begin(), ground_geoms_.end(), geom) != ground_geoms_.end();
}

void GroundFriction::apply(const mjModel* m, mjData* d) const {
  if (!active()) return;
  for (int c = 0; c < d->ncon; ++c) {
    mjContact& con = d->contact[c];
    const bool g1 = isGround(con.geom1), g2 = isGround(con.geom2);
    if (g1 == g2) continue;  // not a ground contact (ground against ground does not collide)
    const int ground = g1 ? con.geom1 : con.geom2;
    const int other = g1 ? con.geom2 : con.geom1;
    const int pg = m->geom_priority[ground], po = m->geom_priority[other];
    if (po > pg) continue;  // the other geom's own friction wins, as MuJoCo mixed it
    double mu = terrain_.frictionAt(con.pos[0], con.pos[1]);
    if (po == pg) mu = std::max(mu, static_cast<double>(m->geom_friction[3 * other]));
    mu = std::max(mu, static_cast<double>(mjMINMU));  // MuJoCo's clamp
    con.friction[0] = mu;
    con.friction[1] = mu;
  }
}

void step1WithGroundFriction(const mjModel* m, mjData* d, const GroundFriction& friction) {
  mj_checkPos(m, d);
  mj_checkVel(m, d);
  position(m, d, friction);
  mj_sensorPos(m, d);
  mj_energyPos(m, d);
  mj_fwdVelocity(m, d);
  mj_sensorVel(m, d);
  mj_energyVel(m, d);
  // mj_step1 would call mjcb_control here: the project sets no MuJoCo callback (they are process-wide).
}

void forwardWithGroundFriction(const mjModel* m, mjData* d, const GroundFriction& friction) {
  position(m, d, friction);
  mj_sensorPos(m, d);
  if (mjENABLED(mjENBL_ENERGY)) mj_energyPos(m, d);
  mj_fwdVelocity(m, d);
  mj_sensorVel(m, d);
  if (mjENABLED(mjENBL_ENERGY)) mj_energyVel(m, d);
  mj_fwdActuation(m, d);
  mj_fwdAcceleration(m, d);
  mj_fwdConstraint(m, d);
  mj_sensorAcc(m, d);
}

}  // namespace adaptive_locomanip
