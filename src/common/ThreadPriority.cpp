#include "adaptive_locomanip/common/ThreadPriority.h"

#include <pthread.h>
#include <sched.h>

#include <cstring>

namespace adaptive_locomanip {

bool setRealtimePriority(int priority, std::string* why) {
  sched_param param{};
  param.sched_priority = priority;
  const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  if (err == 0) return true;
  if (why) *why = std::strerror(err);
  return false;
}

}  // namespace adaptive_locomanip
