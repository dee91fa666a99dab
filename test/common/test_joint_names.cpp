// jointIndicesByName: a joint list in any order maps onto SDK motor order by name.
#include <gtest/gtest.h>

#include <algorithm>

#include "adaptive_locomanip/common/ConfigError.h"
#include "adaptive_locomanip/common/JointNames.h"

using namespace adaptive_locomanip;

TEST(JointNames, SdkOrderIsFrFlRrRlHipThighCalf) {
  const auto& n = sdkJointNames();
  ASSERT_EQ(n.size(), static_cast<std::size_t>(kNumJoints));
  EXPECT_EQ(n[0], "FR_hip_joint");
  EXPECT_EQ(n[2], "FR_calf_joint");
  EXPECT_EQ(n[4], "FL_thigh_joint");
  EXPECT_EQ(n[6], "RR_hip_joint");
  EXPECT_EQ(n[11], "RL_calf_joint");
}

TEST(JointNames, IdentityReversedAndWithExtraJoints) {
  const auto& sdk = sdkJointNames();
  const auto same = jointIndicesByName(sdk, "j");
  for (int i = 0; i < kNumJoints; ++i) EXPECT_EQ(same[i], i);

  std::vector<std::string> reversed(sdk.rbegin(), sdk.rend());
  const auto rev = jointIndicesByName(reversed, "j");
  for (int i = 0; i < kNumJoints; ++i) EXPECT_EQ(rev[i], kNumJoints - 1 - i);

  // Another robot's joints around ours: skipped.
  std::vector<std::string> extra = {"arm_joint"};
  extra.insert(extra.end(), sdk.begin(), sdk.end());
  extra.push_back("gripper_joint");
  const auto ex = jointIndicesByName(extra, "j");
  for (int i = 0; i < kNumJoints; ++i) EXPECT_EQ(ex[i], i + 1);
}

TEST(JointNames, MissingOrDuplicateJointNamesTheField) {
  std::vector<std::string> names = sdkJointNames();
  names.erase(names.begin() + 5);  // motor 5 = 3 * FL + calf: FL_calf_joint
  try {
    jointIndicesByName(names, "joint_state");
    FAIL() << "no error for a missing joint";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "joint_state: no joint FL_calf_joint");
  }
  try {
    jointIndicesByName({}, "joint_state");
    FAIL() << "no error for no names";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "joint_state: no joint FR_hip_joint (the message has no joint names)");
  }
  names = sdkJointNames();
  names.push_back("RR_thigh_joint");
  try {
    jointIndicesByName(names, "joint_state");
    FAIL() << "no error for a duplicate";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "joint_state: joint RR_thigh_joint listed twice");
  }
}
