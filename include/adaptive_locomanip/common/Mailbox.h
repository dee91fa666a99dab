#pragma once
// A value handed from one thread to another, newest wins: a settings change from a ROS service thread to
// the 1 kHz loop. post() copies under a lock; take() only try-locks, so the loop never waits for the
// poster and holds the lock no longer than one copy (a value posted while the poster holds the lock is
// taken at the next call). Nothing is queued: two posts between takes deliver the second.
#include <mutex>

namespace adaptive_locomanip {

template <class T>
class Mailbox {
 public:
  void post(const T& value) {
    std::lock_guard<std::mutex> lock(mutex_);
    value_ = value;
    pending_ = true;
  }
  // True (and *out the newest value) when a value was posted since the last successful take.
  bool take(T* out) {
    std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock() || !pending_) return false;
    *out = value_;
    pending_ = false;
    return true;
  }

 private:
  std::mutex mutex_;
  T value_{};            // guarded by mutex_
  bool pending_ = false;  // guarded by mutex_
};

}  // namespace adaptive_locomanip
