// ThreadPriority's thread list and raiseNormalThreads (graph_manager: every thread below real time to
// SCHED_FIFO 1 when the callback thread is real time): which threads are found, which are raised, which are
// left alone, and what a refusal reports.
#include "adaptive_locomanip/common/ThreadPriority.h"

#include <pthread.h>
#include <sched.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace adaptive_locomanip {
namespace {

pid_t ownTid() { return static_cast<pid_t>(syscall(SYS_gettid)); }

// Threads that run `setup` (with their own tid known), then wait until the object is destroyed.
class WaitingThreads {
 public:
  void start(const std::string& name, std::function<void()> setup = [] {}) {
    std::unique_lock<std::mutex> lock(mutex_);
    const std::size_t index = tids_.size();
    tids_.push_back(0);
    threads_.emplace_back([this, index, name, setup] {
      pthread_setname_np(pthread_self(), name.c_str());
      setup();
      std::unique_lock<std::mutex> l(mutex_);
      tids_[index] = ownTid();
      started_.notify_all();
      stop_cv_.wait(l, [this] { return stop_; });
    });
    started_.wait(lock, [this, index] { return tids_[index] != 0; });
  }
  pid_t tid(std::size_t i) const { return tids_[i]; }
  ~WaitingThreads() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    stop_cv_.notify_all();
    for (std::thread& t : threads_) t.join();
  }

 private:
  std::mutex mutex_;
  std::condition_variable started_, stop_cv_;
  bool stop_ = false;
  std::vector<pid_t> tids_;
  std::vector<std::thread> threads_;
};

const ThreadScheduling* find(const std::vector<ThreadScheduling>& threads, pid_t tid) {
  const auto it = std::find_if(threads.begin(), threads.end(), [tid](const ThreadScheduling& t) { return t.tid == tid; });
  return it == threads.end() ? nullptr : &*it;
}

// Every thread of the process back to normal scheduling (the tests below raise the whole process).
void restoreNormalScheduling() {
  sched_param normal{};
  for (const ThreadScheduling& t : listThreads()) sched_setscheduler(t.tid, SCHED_OTHER, &normal);
}

// Whether this system lets a thread be set to SCHED_FIFO (root, CAP_SYS_NICE or an rtprio limit).
bool fifoAllowed() {
  bool allowed = false;
  std::thread([&allowed] { allowed = setRealtimePriority(1, nullptr); }).join();
  return allowed;
}

TEST(ThreadPriority, ListsEveryThreadOfTheProcessWithItsPolicy) {
  WaitingThreads threads;
  threads.start("list_a");
  threads.start("list_b");
  const std::vector<ThreadScheduling> list = listThreads();
  const ThreadScheduling* self = find(list, ownTid());
  ASSERT_NE(self, nullptr);
  EXPECT_EQ(self->policy, sched_getscheduler(0) & ~SCHED_RESET_ON_FORK);
  for (std::size_t i = 0; i < 2; ++i) {
    const ThreadScheduling* t = find(list, threads.tid(i));
    ASSERT_NE(t, nullptr) << "thread " << threads.tid(i) << " not listed";
    EXPECT_EQ(t->policy, self->policy);  // inherited from this thread
  }
  EXPECT_EQ(threadName(threads.tid(0)), "list_a");
  EXPECT_EQ(threadName(threads.tid(1)), "list_b");
}

TEST(ThreadPriority, LeavesOutEntriesThatAreNoLiveThread) {
  // A task directory with this thread, a thread id above pid_max (never a live thread: as one that has
  // exited meanwhile), a zero and a name that is no number.
  long pid_max = 0;
  std::ifstream("/proc/sys/kernel/pid_max") >> pid_max;
  ASSERT_GT(pid_max, 0);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("test_thread_priority_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  for (const std::string& entry : {std::to_string(ownTid()), std::to_string(pid_max + 1), std::string("0"),
                                   std::string("self")}) {
    std::filesystem::create_directory(dir / entry);
  }
  const std::vector<ThreadScheduling> list = listThreads(dir.string());
  std::filesystem::remove_all(dir);
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].tid, ownTid());
  EXPECT_TRUE(listThreads((dir / "missing").string()).empty());
}

TEST(ThreadPriority, RaisesEveryNormalThreadAndLeavesRealtimeOnesAsTheyAre) {
  if (!fifoAllowed()) GTEST_SKIP() << "SCHED_FIFO not allowed here (no CAP_SYS_NICE, no rtprio limit)";
  WaitingThreads threads;
  threads.start("normal");
  threads.start("batch", [] {
    sched_param p{};
    ASSERT_EQ(sched_setscheduler(0, SCHED_BATCH, &p), 0);
  });
  threads.start("fifo5", [] { ASSERT_TRUE(setRealtimePriority(5, nullptr)); });
  threads.start("fifo1", [] { ASSERT_TRUE(setRealtimePriority(1, nullptr)); });
  threads.start("rr3", [] {
    sched_param p{};
    p.sched_priority = 3;
    ASSERT_EQ(sched_setscheduler(0, SCHED_RR, &p), 0);
  });
  // Above the real-time threads' own priorities: they are still left alone (their owner chose them).
  const ThreadRaise r = raiseNormalThreads(10);
  const std::vector<ThreadScheduling> list = listThreads();
  restoreNormalScheduling();
  EXPECT_EQ(r.refused, 0) << r.why;
  EXPECT_GE(r.raised, 3);  // this thread, "normal", "batch" (and any other of the test binary)
  EXPECT_EQ(r.realtime, 3);
  EXPECT_NE(r.names.find("normal(" + std::to_string(threads.tid(0)) + ")"), std::string::npos) << r.names;
  EXPECT_NE(r.names.find("batch(" + std::to_string(threads.tid(1)) + ")"), std::string::npos) << r.names;
  EXPECT_EQ(r.names.find("fifo5"), std::string::npos) << r.names;
  const int expected[][2] = {{SCHED_FIFO, 10}, {SCHED_FIFO, 10}, {SCHED_FIFO, 5}, {SCHED_FIFO, 1}, {SCHED_RR, 3}};
  for (std::size_t i = 0; i < 5; ++i) {
    const ThreadScheduling* t = find(list, threads.tid(i));
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->policy, expected[i][0]) << threadName(threads.tid(i));
    EXPECT_EQ(t->priority, expected[i][1]) << threadName(threads.tid(i));
  }
  const ThreadScheduling* self = find(list, ownTid());
  ASSERT_NE(self, nullptr);
  EXPECT_EQ(self->policy, SCHED_FIFO);
}

TEST(ThreadPriority, RaisingTwiceRaisesOnlyThreadsStartedSince) {
  if (!fifoAllowed()) GTEST_SKIP() << "SCHED_FIFO not allowed here (no CAP_SYS_NICE, no rtprio limit)";
  WaitingThreads threads;
  threads.start("before");
  const ThreadRaise first = raiseNormalThreads(1);
  // Started by a thread at normal scheduling (a real-time creator would pass its own policy on).
  std::unique_ptr<WaitingThreads> later;
  std::thread([&later] {
    sched_param normal{};
    sched_setscheduler(0, SCHED_OTHER, &normal);
    later = std::make_unique<WaitingThreads>();
    later->start("after");
  }).join();
  const ThreadRaise second = raiseNormalThreads(1);
  later.reset();
  restoreNormalScheduling();
  EXPECT_GE(first.raised, 2);
  EXPECT_EQ(second.raised, 1) << second.names;
  EXPECT_NE(second.names.find("after"), std::string::npos) << second.names;
  EXPECT_GE(second.realtime, first.raised);
}

TEST(ThreadPriority, ARefusalIsCountedWithItsReasonAndNothingIsRaised) {
  // 100 is no SCHED_FIFO priority (1..99): every normal thread is refused, as without the right to it.
  WaitingThreads threads;
  threads.start("refused");
  const ThreadRaise r = raiseNormalThreads(100);
  EXPECT_EQ(r.raised, 0);
  EXPECT_GE(r.refused, 2);
  EXPECT_FALSE(r.why.empty());
  const ThreadScheduling* t = find(listThreads(), threads.tid(0));
  ASSERT_NE(t, nullptr);
  EXPECT_FALSE(isRealtimePolicy(t->policy));
}

TEST(ThreadPriority, RealtimePoliciesAreFifoRoundRobinAndDeadline) {
  EXPECT_TRUE(isRealtimePolicy(SCHED_FIFO));
  EXPECT_TRUE(isRealtimePolicy(SCHED_RR));
#ifdef SCHED_DEADLINE
  EXPECT_TRUE(isRealtimePolicy(SCHED_DEADLINE));
#endif
  EXPECT_FALSE(isRealtimePolicy(SCHED_OTHER));
  EXPECT_FALSE(isRealtimePolicy(SCHED_BATCH));
  EXPECT_FALSE(isRealtimePolicy(SCHED_IDLE));
}

}  // namespace
}  // namespace adaptive_locomanip
