# Unitree A1: the single source of truth for the robot's physical parameters.
# mjcf/a1.xml and urdf/a1.urdf are generated from this file by scripts/gen_models.py, and
# test/model/test_model_consistency.cpp checks that the three agree.
# Where two public sources disagree we take the Unitree A1 URDF (unitree_ros/robots/a1_description)
# for geometry and MuJoCo Menagerie (unitree_a1/a1.xml) for masses; the controller must be robust
# to the other split (legged_control's URDF: 6.0 kg trunk, 12.8 kg in all), and is tested with it.
a1:
  gravity: 9.81                     # m/s^2

  trunk:
    mass: 4.713                     # kg, Menagerie and Unitree URDF
    com: [0.0, 0.0041, -0.0005]     # m, Menagerie
    inertia: [0.01585, 0.0378, 0.04565]  # kg m^2, principal diagonal, Menagerie (rounded)
    collision_half_size: [0.1335, 0.097, 0.057]  # m, Unitree URDF trunk box 0.267 x 0.194 x 0.114
  head:                             # front collision body that pushes objects
    offset_x: 0.25                  # m, centre ahead of trunk origin (Menagerie collision boxes at x = 0.25)
    half_size: [0.02, 0.09, 0.05]   # m, front face at 0.27 m

  legs:
    hip_offset: [0.1805, 0.047]     # m, |x|, |y| of the abduction joint from trunk origin (Unitree URDF;
                                    #    Menagerie: 0.183, 0.047)
    thigh_offset_y: 0.0838          # m, hip joint to thigh joint along y (URDF; Menagerie 0.08505)
    thigh_length: 0.2               # m, both sources
    calf_length: 0.2                # m, both sources
    foot_radius: 0.02               # m, both sources
    hip:
      mass: 0.696                   # kg, Menagerie and Unitree URDF
      com: [-0.003311, 0.000635, 0.000031]    # m, right-leg sign of y; mirrored for left legs
      inertia: [0.000469246, 0.00080749, 0.000552929]
    thigh:
      mass: 1.013                   # kg, Menagerie and Unitree URDF
      com: [-0.003237, -0.022327, -0.027326]  # m, right-leg sign of y
      inertia: [0.005529065, 0.005139339, 0.001367788]
    calf:
      mass: 0.226                   # kg, Menagerie (includes the foot)
      com: [0.006435, 0.0, -0.107388]
      inertia: [0.002997972, 0.003014022, 0.000032426]

  joints:                           # rad; Menagerie and URDF agree
    hip_range: [-0.802851, 0.802851]
    thigh_range: [-1.0472, 4.18879]
    calf_range: [-2.69653, -0.916298]
    torque_limit: 33.5              # N m, every joint (Menagerie forcerange, URDF effort)
    velocity_limit: 21.0            # rad/s (URDF)
    damping: [1.0, 2.0, 2.0]        # N m s/rad, hip/thigh/calf (Menagerie)
    armature: 0.01                  # kg m^2 (Menagerie)
    frictionloss: 0.2               # N m (Menagerie)
    stand_pose: [0.0, 0.9, -1.8]    # rad per leg, Menagerie keyframe `home`

  # The MPC's single-rigid-body mass and inertia are derived from the parts above (RobotParams:
  # total mass, and the composite inertia of trunk and legs in the standing pose about their common
  # centre of mass). The legs make up 60 % of the A1's mass: the trunk-only inertia some codes use
  # (e.g. 0.0168, 0.0565, 0.064) is 5-8x too small and left the MPC unable to hold pitch while trotting.
