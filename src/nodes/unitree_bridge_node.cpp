// unitree_bridge_node: the UnitreeBridgeNodelet as a standalone process (the launch files load it into a nodelet manager by default).
#include "adaptive_locomanip/ros/GraphNodelet.h"

int main(int argc, char** argv) {
  return adaptive_locomanip::ros_nodes::runStandalone(argc, argv, "unitree_bridge_node", "adaptive_locomanip/UnitreeBridgeNodelet");
}
