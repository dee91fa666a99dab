#include "adaptive_locomanip/common/InputWatch.h"

#include <cmath>
#include <cstdio>

namespace adaptive_locomanip {

int InputWatch::add(const std::string& name, int stage) {
  Input in;
  in.name = name;
  in.stage = stage;
  inputs_.push_back(in);
  return static_cast<int>(inputs_.size()) - 1;
}

void InputWatch::feed(int index, double stamp, double wall) {
  Input& in = inputs_[index];
  in.seen = true;
  if (stamp > in.newest) in.newest = stamp;
  if (stamp > newest_) {
    newest_ = stamp;
    if (advances_ < 2) ++advances_;
    last_advance_wall_ = wall;
    reported_ = false;
  }
}

bool InputWatch::stalled(double wall, double timeout) {
  if (reported_ || advances_ < 2 || wall - last_advance_wall_ <= timeout) return false;
  reported_ = true;
  return true;
}

InputWatch::Culprit InputWatch::culprit() const {
  Culprit c;
  c.others = newest_;
  for (int i = 0; i < static_cast<int>(inputs_.size()); ++i) {
    const Input& in = inputs_[i];
    if (c.index < 0 || in.newest < c.last || (in.newest == c.last && in.stage < inputs_[c.index].stage)) {
      c.index = i;
      c.last = in.newest;
    }
  }
  return c;
}

std::string InputWatch::describe(const Culprit& c) const {
  if (c.index < 0) return "";
  const Input& in = inputs_[c.index];
  char buf[256];
  if (!in.seen && !std::isfinite(c.others)) {
    std::snprintf(buf, sizeof(buf), "%s (never came, nor did any other input of this node: none ever reported a time)",
                  in.name.c_str());
  } else if (!in.seen) {
    std::snprintf(buf, sizeof(buf), "%s (never came; the others reached t=%.3f)", in.name.c_str(), c.others);
  } else if (c.last == c.others) {
    std::snprintf(buf, sizeof(buf), "%s (newest t=%.3f, as every input: the stall is here or upstream)", in.name.c_str(), c.last);
  } else {
    std::snprintf(buf, sizeof(buf), "%s (newest t=%.3f, the others reached t=%.3f)", in.name.c_str(), c.last,
                  c.others);
  }
  return buf;
}

}  // namespace adaptive_locomanip
