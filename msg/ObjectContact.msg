# Simulator ground truth, for metrics only: whether the robot's head (a geom welded to the trunk) touches
# the scenario object in the state stamped here.
Header header
bool head_contact
