// bag_recorder_node: the BagRecorderNodelet as a standalone process (sim.launch record:=true loads it into the
// nodelet manager by default; as a process it can drop messages on a loaded machine, as rosbag record does).
#include "adaptive_locomanip/ros/GraphNodelet.h"

int main(int argc, char** argv) {
  return adaptive_locomanip::ros_nodes::runStandalone(argc, argv, "bag_recorder", "adaptive_locomanip/BagRecorderNodelet");
}
