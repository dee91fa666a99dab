#pragma once
// Publication off a real-time thread: the loop hands a message over (push: no lock, no system call, one
// allocation for the closure) and a thread of normal scheduling publishes it within a poll period. What the
// loop does not publish itself never puts roscpp's locks in its path: a topic with a TCP subscriber (e.g. a
// Python script on ground_truth/odom) shares its outbox's mutex with roscpp's poll thread, which at normal
// scheduling can be preempted while holding it; the bridge loop then blocked in publish for 7 ms (measured,
// README "Real-time mode"). Single producer (the one loop thread), single consumer; order is kept.
#include <atomic>
#include <cstddef>
#include <functional>
#include <thread>
#include <vector>

#include <ros/publisher.h>

namespace adaptive_locomanip {
namespace ros_nodes {

class HandOffPublisher {
 public:
  // `capacity` messages in flight at most; the publisher thread looks every `poll_period` s (wall).
  HandOffPublisher(std::size_t capacity, double poll_period);
  ~HandOffPublisher();  // publishes what is left, then joins
  HandOffPublisher(const HandOffPublisher&) = delete;
  HandOffPublisher& operator=(const HandOffPublisher&) = delete;

  // From the loop thread only. With the ring full (the publisher thread has fallen `capacity` messages
  // behind) the message is published right here instead, and counted: nothing is lost, order is not kept.
  template <class M>
  void push(const ros::Publisher& pub, const M& msg) {
    const ros::Publisher* p = &pub;
    if (!tryPush([p, msg] { p->publish(msg); })) {
      ++published_inline_;
      pub.publish(msg);
    }
  }
  long publishedInline() const { return published_inline_; }  // the loop thread's own count

 private:
  bool tryPush(std::function<void()> publish);
  void run();
  std::vector<std::function<void()>> ring_;
  std::atomic<std::size_t> head_{0};  // written by the loop thread
  std::atomic<std::size_t> tail_{0};  // written by the publisher thread
  std::atomic<bool> stop_{false};
  double poll_period_;
  long published_inline_ = 0;
  std::thread thread_;
};

}  // namespace ros_nodes
}  // namespace adaptive_locomanip
