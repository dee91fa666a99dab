# Mirrors unitree_legged_msgs (unitreerobotics/unitree_ros_to_real, tag v3.2.1, the A1 release), whose
# low-level structs are those of unitree_legged_sdk 3.3.x's comm.h (unchanged from v3.2 to 3.3.4): the same
# field names, types and order. Named Unitree* because the core library already has the C++ types
# adaptive_locomanip::LowCmd, LowState and MotorCmd, and generated messages share that namespace.
# Motors in SDK order (see UnitreeLowCmd); feet FR FL RR RL.
uint8 levelFlag
uint16 commVersion
uint16 robotID
uint32 SN
uint8 bandWidth
UnitreeIMU imu
UnitreeMotorState[20] motorState
int16[4] footForce              # force sensors, raw (hardware.foot_force calibrates them to N)
int16[4] footForceEst           # force sensors
uint32 tick                     # reference real-time from the motion controller, us
uint8[40] wirelessRemote        # wireless commands
uint32 reserve
uint32 crc

# Not in the SDK struct (v3.2.1 carries them for visualisation):
UnitreeCartesian[4] eeForceRaw
UnitreeCartesian[4] eeForce
UnitreeCartesian position       # (v3.2.1: "will delete")
UnitreeCartesian velocity       # (v3.2.1: "will delete")
UnitreeCartesian velocity_w     # (v3.2.1: "will delete")
