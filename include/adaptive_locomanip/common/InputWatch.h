#pragma once
// Which input of a node stopped, and when the node's inputs stopped advancing altogether. A node feeds
// every stamped message it gets (its stamp: the robot's or the sim's clock) with the wall time it came;
// stalled() says once per stall that no input has advanced for `timeout` of wall clock, and culprit()
// names the input where the flow broke: among the inputs whose newest stamp is the oldest, the one
// earliest in the tick's order (its `stage`: sim 0, gait 1, estimator 2, adaptive 3, MPC 4, leg 5). In
// lockstep every node waits for all its inputs of one tick, so the nodes downstream of a lost one stop at
// the same stamp as it does: the earliest stage among them is the one the others were waiting for.
#include <limits>
#include <string>
#include <vector>

namespace adaptive_locomanip {

class InputWatch {
 public:
  struct Input {
    std::string name;
    int stage = 0;
    bool seen = false;
    double newest = -std::numeric_limits<double>::infinity();  // s, newest stamp (robot clock)
  };
  struct Culprit {
    int index = -1;         // -1: no input registered
    double last = 0.0;      // s, its newest stamp (-inf: never came)
    double others = 0.0;    // s, the newest stamp over all inputs (-inf: none ever came)
  };

  // Registers an input; returns its index for feed(). Inputs are registered before the first feed.
  int add(const std::string& name, int stage);
  // A message of input `index` stamped `stamp` (s) arrived at wall time `wall` (s).
  void feed(int index, double stamp, double wall);
  // True at the first call with no input advanced (a stamp newer than every one before) for longer than
  // `timeout` (s wall), once the inputs have advanced past their first stamp (a node's first tick may wait
  // for the whole graph to start); false again until the inputs advance and stop once more.
  bool stalled(double wall, double timeout);
  Culprit culprit() const;
  // "NAME (newest t=..., the others reached t=...)"; with every input at one stamp, "... as every input: the
  // stall is here or upstream" (a node that does not see the sim's topics can only name its earliest input);
  // "NAME (never came; the others reached t=...)" or, when no input ever came, "NAME (never came, nor did any
  // other input of this node: none ever reported a time)"; "" without inputs.
  std::string describe(const Culprit& c) const;

  const std::vector<Input>& inputs() const { return inputs_; }
  bool empty() const { return inputs_.empty(); }
  double newest() const { return newest_; }

 private:
  std::vector<Input> inputs_;
  double newest_ = -std::numeric_limits<double>::infinity();
  int advances_ = 0;  // distinct newest stamps seen (capped at 2: only "past the first" matters)
  double last_advance_wall_ = 0.0;
  bool reported_ = false;
};

}  // namespace adaptive_locomanip
