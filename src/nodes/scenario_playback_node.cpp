// scenario_playback_node: the ScenarioPlaybackNodelet as a standalone process (the launch files load it into a nodelet manager by default).
#include "adaptive_locomanip/ros/GraphNodelet.h"

int main(int argc, char** argv) {
  return adaptive_locomanip::ros_nodes::runStandalone(argc, argv, "scenario_playback_node", "adaptive_locomanip/ScenarioPlaybackNodelet");
}
