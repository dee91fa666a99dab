# The desired trajectory (paper Sec. II): the integrated user command, world (odom) frame.
Header header
geometry_msgs/Point position        # z = body height above the ground plane estimate
float64 yaw                         # rad
geometry_msgs/Vector3 velocity      # m/s, world
geometry_msgs/Vector3 acceleration  # m/s^2, world
float64 yaw_rate                    # rad/s
geometry_msgs/Vector3 heading_velocity  # the command after its acceleration limit, heading frame
geometry_msgs/Vector3 command           # the user command being tracked: x = vx, y = vy, z = yaw_rate
