# Unitree A1 with the legged_control URDF mass split (trunk 6.0 kg, hip 0.595, thigh 0.888,
# calf 0.211 = 0.151 + 0.06 foot; 12.776 kg in all). Same structure and geometry as config/a1.yaml;
# every link inertia is config/a1.yaml's scaled by the link's mass ratio (same shape, new mass).
# test/models/a1_urdf_split.xml is generated from this file by
#   scripts/gen_models.py --params test/models/a1_urdf_split.yaml --mjcf test/models/a1_urdf_split.xml --no-urdf
# The closed-loop tests run on it to check the controller does not depend on the exact model it ships.
a1:
  gravity: 9.81

  trunk:
    mass: 6.0
    com: [0.0, 0.0041, -0.0005]
    inertia: [0.0201782, 0.0481222, 0.0581158]   # x 6.0 / 4.713
    collision_half_size: [0.1335, 0.097, 0.057]
  head:
    offset_x: 0.25
    half_size: [0.02, 0.09, 0.05]

  legs:
    hip_offset: [0.1805, 0.047]
    thigh_offset_y: 0.0838
    thigh_length: 0.2
    calf_length: 0.2
    foot_radius: 0.02
    hip:
      mass: 0.595
      com: [-0.003311, 0.000635, 0.000031]
      inertia: [0.000401151, 0.000690311, 0.000472691]   # x 0.595 / 0.696
    thigh:
      mass: 0.888
      com: [-0.003237, -0.022327, -0.027326]
      inertia: [0.0048468, 0.00450517, 0.00119901]       # x 0.888 / 1.013
    calf:
      mass: 0.211                                        # 0.151 calf + 0.06 foot
      com: [0.006435, 0.0, -0.107388]
      inertia: [0.00279899, 0.00281398, 0.0000302738]    # x 0.211 / 0.226

  joints:
    hip_range: [-0.802851, 0.802851]
    thigh_range: [-1.0472, 4.18879]
    calf_range: [-2.69653, -0.916298]
    torque_limit: 33.5
    velocity_limit: 21.0
    damping: [1.0, 2.0, 2.0]
    armature: 0.01
    frictionloss: 0.2
    stand_pose: [0.0, 0.9, -1.8]

  srb:
    mass: 12.776                    # 6.0 + 4 (0.595 + 0.888 + 0.211)
    inertia: [0.0172399, 0.0579794, 0.0656758]  # config/a1.yaml's x 12.776 / 12.45
