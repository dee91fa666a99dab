// Frames::withPrefix: robot_state_publisher's tf_prefix rule (ROS 1's prefix_frame) on the graph's frames.
#include <gtest/gtest.h>

#include "adaptive_locomanip/ros/Frames.h"

using adaptive_locomanip::ros_nodes::Frames;

TEST(Frames, NoPrefixKeepsThePlainNames) {
  const Frames f = Frames::withPrefix("");
  EXPECT_EQ(f.odom, "odom");
  EXPECT_EQ(f.base, "base");
  EXPECT_EQ(f.imu, "imu_link");
}

TEST(Frames, PrefixIsJoinedWithASlashAndALeadingSlashDropped) {
  for (const char* prefix : {"a1", "/a1"}) {
    const Frames f = Frames::withPrefix(prefix);
    EXPECT_EQ(f.odom, "a1/odom") << prefix;
    EXPECT_EQ(f.base, "a1/base") << prefix;
    EXPECT_EQ(f.imu, "a1/imu_link") << prefix;
  }
  EXPECT_EQ(Frames::prefixed("robots/a1_left", "base"), "robots/a1_left/base");
}
