# Mirrors unitree_legged_msgs (unitreerobotics/unitree_ros_to_real, tag v3.2.1, the A1 release), whose
# low-level structs are those of unitree_legged_sdk 3.3.x's comm.h (unchanged from v3.2 to 3.3.4): the same
# field names, types and order. Named Unitree* because the core library already has the C++ types
# adaptive_locomanip::LowCmd, LowState and MotorCmd, and generated messages share that namespace.
# Motors in SDK order: FR_0 FR_1 FR_2 FL_0 ... RR_0 ... RL_2 (0 hip, 1 thigh, 2 calf) in motorCmd[0..11];
# [12..19] unused on the A1.
uint8 levelFlag                 # 0xff: LOWLEVEL
uint16 commVersion
uint16 robotID
uint32 SN
uint8 bandWidth
UnitreeMotorCmd[20] motorCmd
UnitreeLED[4] led
uint8[40] wirelessRemote
uint32 reserve
uint32 crc

UnitreeCartesian[4] ff         # (v3.2.1: "will delete"; not in the SDK struct)
