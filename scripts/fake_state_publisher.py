#!/usr/bin/python3
"""Plausible fake data for looking at rviz without the node graph: the A1 trotting forward at a constant
speed while pushing a box, with made-up ground reaction forces and F_b. Topic names come from
config/topics.yaml. Not a simulation: the feet slide, the numbers only look right.

    roslaunch adaptive_locomanip rviz.launch scenario:=$PWD/config/scenarios/push_5kg.yaml publish_odom_tf:=true &
    scripts/fake_state_publisher.py [--speed 0.3] [--rate 100]
"""
import argparse
import math
import os

import rospy
import yaml
from geometry_msgs.msg import PoseStamped, Vector3, WrenchStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState

from adaptive_locomanip.msg import DesiredState, GroundReactionForces

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LEGS = ["FR", "FL", "RR", "RL"]
STAND = [0.0, 0.9, -1.8]        # rad, hip/thigh/calf, config/a1.yaml a1.joints.stand_pose
TRUNK_HEIGHT = 0.27             # m, trunk origin above the ground in the stand pose
HEAD_FRONT_X = 0.27             # m, head front face ahead of the trunk origin
STANCE_TIME = 0.25              # s per trot half-cycle
SWING_THIGH, SWING_CALF = -0.35, 0.7   # rad at mid-swing, added to the stand pose
ROBOT_WEIGHT = 12.5 * 9.81      # N
PUSH_FORCE = 25.0               # N, F_b along +x
START_DELAY = 1.0               # s standing before walking (as push_5kg)
ESTIMATE_DRIFT = 0.02           # m per m walked: the estimate drifts sideways from the truth
BOX = yaml.safe_load(open(os.path.join(ROOT, "config/scenarios/push_5kg.yaml")))["object"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--speed", type=float, default=0.3, help="m/s")
    parser.add_argument("--rate", type=float, default=100.0, help="Hz")
    args = parser.parse_args(rospy.myargv()[1:])
    topics = yaml.safe_load(open(os.path.join(ROOT, "config/topics.yaml")))["topics"]

    rospy.init_node("fake_state_publisher")
    pub = {key: rospy.Publisher(topics[key], cls, queue_size=1) for key, cls in [
        ("odom", Odometry), ("ground_truth", Odometry), ("object_pose", PoseStamped),
        ("desired_state", DesiredState), ("ground_forces", GroundReactionForces),
        ("manipulation_force", WrenchStamped), ("joint_states", JointState)]}
    names = ["%s_%s_joint" % (leg, j) for leg in LEGS for j in ("hip", "thigh", "calf")]
    t0 = rospy.Time.now()
    rate = rospy.Rate(args.rate)
    while not rospy.is_shutdown():
        now = rospy.Time.now()
        t = (now - t0).to_sec()
        walk = max(0.0, t - START_DELAY)
        x = args.speed * walk
        phase = (walk / STANCE_TIME) % 2.0          # [0, 1): FR+RL stance, [1, 2): FL+RR stance
        first_pair = phase < 1.0
        lift = math.sin(math.pi * (phase % 1.0)) if walk > 0.0 else 0.0
        bob = 0.005 * math.cos(2.0 * math.pi * phase)

        js = JointState(name=names)
        js.header.stamp = now
        contact = []
        for leg in LEGS:
            stance = walk == 0.0 or (leg in ("FR", "RL")) == first_pair
            contact.append(stance)
            s = 0.0 if stance else lift
            js.position += [STAND[0], STAND[1] + SWING_THIGH * s, STAND[2] + SWING_CALF * s]
        pub["joint_states"].publish(js)

        def odometry(y, z):
            m = Odometry()
            m.header.stamp, m.header.frame_id, m.child_frame_id = now, "odom", "trunk"
            m.pose.pose.position.x, m.pose.pose.position.y, m.pose.pose.position.z = x, y, z
            m.pose.pose.orientation.w = 1.0
            m.twist.twist.linear.x = args.speed if walk > 0.0 else 0.0
            return m
        pub["ground_truth"].publish(odometry(0.02 * math.sin(0.5 * t), TRUNK_HEIGHT + bob))
        pub["odom"].publish(odometry(ESTIMATE_DRIFT * x, TRUNK_HEIGHT + bob + 0.003))

        d = DesiredState()
        d.header.stamp, d.header.frame_id = now, "odom"
        d.position.x, d.position.z = args.speed * walk + 0.03, TRUNK_HEIGHT
        d.velocity.x = args.speed if walk > 0.0 else 0.0
        pub["desired_state"].publish(d)

        box = PoseStamped()
        box.header.stamp, box.header.frame_id = now, "odom"
        box.pose.position.x = max(BOX["x"], x + HEAD_FRONT_X + BOX["size"][0] / 2.0)
        box.pose.position.z = BOX["size"][2] / 2.0
        box.pose.orientation.w = 1.0
        pub["object_pose"].publish(box)

        pushing = box.pose.position.x > BOX["x"]
        grf = GroundReactionForces(contact=contact)
        grf.header.stamp, grf.header.frame_id = now, "odom"
        n = sum(contact)
        for i, c in enumerate(contact):
            # the feet carry the weight and, while pushing, the forward force that balances -F_b at the head
            fx = PUSH_FORCE / n if pushing else 0.0
            grf.force[i] = Vector3(fx, 0.0, ROBOT_WEIGHT / n) if c else Vector3()
        grf.fresh = True
        pub["ground_forces"].publish(grf)

        w = WrenchStamped()
        w.header.stamp, w.header.frame_id = now, "odom"
        w.wrench.force.x = PUSH_FORCE if pushing else 0.0
        pub["manipulation_force"].publish(w)
        rate.sleep()


if __name__ == "__main__":
    main()
