#pragma once
// Publication off a real-time thread: the loop hands a message over (push: no lock, no system call, one
// allocation for the closure) and a thread of normal scheduling publishes it within a poll period. What the
// loop does not publish itself never puts roscpp's locks in its path: a topic with a TCP subscriber (e.g. a
// Python script on ground_truth/odom) shares its outbox's mutex with roscpp's poll thread, which at normal
// scheduling can be preempted while holding it; the bridge loop then blocked in publish for 12 ms (measured,
// README "Real-time mode"). Single producer (the one loop thread), single consumer; order is kept.
#include <atomic>
#include <cstddef>
#include <deque>
#include <functional>
#include <thread>
#include <vector>

namespace adaptive_locomanip {
namespace ros_nodes {

class HandOffPublisher {
 public:
  // `capacity` messages in the ring; the publisher thread looks every `poll_period` s (wall), at SCHED_FIFO
  // `priority` (0: normal scheduling; refused: normal scheduling and `priorityRefused()`).
  HandOffPublisher(std::size_t capacity, double poll_period, int priority);
  ~HandOffPublisher();  // publishes what is in the ring, then joins
  HandOffPublisher(const HandOffPublisher&) = delete;
  HandOffPublisher& operator=(const HandOffPublisher&) = delete;

  // From the loop thread only. With the ring full (the publisher thread has not run for `capacity` messages)
  // the message waits in a spill queue of the loop's own, moved into the ring in order as it frees: nothing is
  // lost or reordered (metrics_node drops a ground truth older than one it already has, and then waits for
  // that tick's forever), and the loop never waits; counted in spilled(). `pub`: a ros::Publisher (any type
  // with a const publish(const M&)), which must outlive this object.
  template <class Publisher, class M>
  void push(const Publisher& pub, const M& msg) {
    const Publisher* p = &pub;
    std::function<void()> publish = [p, msg] { p->publish(msg); };
    moveSpill();
    if (!spill_.empty() || !tryPush(publish)) {
      spill_.push_back(std::move(publish));
      ++spilled_;
    }
    ++pushed_;
  }
  // From the loop thread, once its loop is over: waits (polling every poll period) until everything pushed,
  // the spill queue included, has been published. So a message the loop publishes itself after this one (the
  // run's end on sim_status) comes after every ground truth of the run; without it the last ring-full and
  // the whole spill queue were still unpublished then (the spill queue was never published).
  void flush();
  long spilled() const { return spilled_; }  // the loop thread's own count
  bool priorityRefused() const { return priority_refused_; }

 private:
  bool tryPush(std::function<void()>& publish);  // moves from `publish` only when it returns true
  void moveSpill();  // as much of the spill queue into the ring as fits, in order
  void run();
  std::vector<std::function<void()>> ring_;
  std::atomic<std::size_t> head_{0};  // written by the loop thread
  std::atomic<std::size_t> tail_{0};  // written by the publisher thread
  std::atomic<bool> stop_{false};
  double poll_period_;
  int priority_;
  std::atomic<bool> priority_refused_{false};
  std::deque<std::function<void()>> spill_;  // the loop thread's own
  long spilled_ = 0;
  std::size_t pushed_ = 0;                     // the loop thread's own
  std::atomic<std::size_t> published_{0};      // written by the publisher thread, after each publish
  std::thread thread_;
};

}  // namespace ros_nodes
}  // namespace adaptive_locomanip
