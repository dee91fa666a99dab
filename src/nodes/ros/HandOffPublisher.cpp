#include "adaptive_locomanip/ros/HandOffPublisher.h"

#include <chrono>

#include "adaptive_locomanip/common/ThreadPriority.h"

namespace adaptive_locomanip {
namespace ros_nodes {

HandOffPublisher::HandOffPublisher(std::size_t capacity, double poll_period, int priority)
    : ring_(capacity), poll_period_(poll_period), priority_(priority), thread_([this] { run(); }) {}

HandOffPublisher::~HandOffPublisher() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

bool HandOffPublisher::tryPush(std::function<void()>& publish) {
  const std::size_t head = head_.load(std::memory_order_relaxed);
  if (head - tail_.load(std::memory_order_acquire) >= ring_.size()) return false;
  ring_[head % ring_.size()] = std::move(publish);
  head_.store(head + 1, std::memory_order_release);
  return true;
}

void HandOffPublisher::moveSpill() {
  while (!spill_.empty() && tryPush(spill_.front())) spill_.pop_front();
}

void HandOffPublisher::flush() {
  const auto poll = std::chrono::duration<double>(poll_period_);
  for (;;) {
    moveSpill();
    if (published_.load(std::memory_order_acquire) == pushed_) return;
    std::this_thread::sleep_for(poll);
  }
}

void HandOffPublisher::run() {
  if (priority_ > 0 && !setRealtimePriority(priority_, nullptr)) priority_refused_ = true;
  const auto poll = std::chrono::duration<double>(poll_period_);
  for (;;) {
    const bool last = stop_.load();
    std::size_t tail = tail_.load(std::memory_order_relaxed);
    while (tail != head_.load(std::memory_order_acquire)) {
      std::function<void()> publish = std::move(ring_[tail % ring_.size()]);
      ring_[tail % ring_.size()] = nullptr;
      tail_.store(++tail, std::memory_order_release);
      publish();
      published_.fetch_add(1, std::memory_order_release);
    }
    if (last) return;
    std::this_thread::sleep_for(poll);
  }
}

}  // namespace ros_nodes
}  // namespace adaptive_locomanip
