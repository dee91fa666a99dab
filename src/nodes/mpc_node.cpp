// mpc_node: the MpcNodelet as a standalone process (the launch files load it into a nodelet manager by default).
#include "adaptive_locomanip/ros/GraphNodelet.h"

int main(int argc, char** argv) {
  return adaptive_locomanip::ros_nodes::runStandalone(argc, argv, "mpc_node", "adaptive_locomanip/MpcNodelet");
}
