// StallWatch: a thread blocked on a mutex is reported with the futex and the mutex's owner thread; a
// thread waiting for work is told apart from one inside its work; a thread that keeps ticking is never
// reported. The stalls made here last 300 ms against a 20 ms threshold: what is asserted is that they are
// seen and what they are, not how fast.
#include <gtest/gtest.h>

#include <sys/syscall.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "adaptive_locomanip/common/StallWatch.h"

namespace adaptive_locomanip {
namespace {

constexpr double kThreshold = 0.02;  // s
constexpr double kPoll = 0.002;      // s
constexpr auto kStall = std::chrono::milliseconds(300);

struct Reports {
  std::mutex mutex;
  std::vector<std::string> lines;
  StallWatch::Report callback() {
    return [this](const std::string& line) {
      std::lock_guard<std::mutex> lock(mutex);
      lines.push_back(line);
    };
  }
  std::string all() {
    std::lock_guard<std::mutex> lock(mutex);
    std::string s;
    for (const auto& l : lines) s += l + "\n";
    return s;
  }
};

// Ticks for a while so that the watcher has seen progress, then runs `stall`, then ticks again until the
// report is in (or 5 s have passed).
template <class F>
void stallOnce(StallWatch* w, Reports* r, F stall) {
  for (int i = 0; i < 20; ++i) {
    w->tick();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  stall();
  for (int i = 0; i < 5000 && w->stalls() == 0; ++i) {
    w->tick();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  (void)r;
}

TEST(StallWatch, ABlockedLockNamesTheFutexAndItsOwner) {
  Reports r;
  std::mutex m;
  std::mutex started_mutex;
  std::condition_variable started;
  bool held = false;
  long owner_tid = 0;
  std::thread owner([&] {
    std::unique_lock<std::mutex> lock(m);
    {
      std::lock_guard<std::mutex> g(started_mutex);
      owner_tid = static_cast<long>(::syscall(SYS_gettid));
      held = true;
    }
    started.notify_one();
    std::this_thread::sleep_for(kStall);
  });
  {
    std::unique_lock<std::mutex> g(started_mutex);
    started.wait(g, [&] { return held; });
  }
  StallWatch w(kThreshold, kPoll, 0, r.callback());
  stallOnce(&w, &r, [&] { std::lock_guard<std::mutex> lock(m); });
  owner.join();
  ASSERT_GE(w.stalls(), 1) << r.all();
  const std::string s = r.all();
  std::printf("%s", s.c_str());
  EXPECT_NE(s.find("in its work"), std::string::npos) << s;
  EXPECT_NE(s.find(" S futex 0x"), std::string::npos) << s;
  EXPECT_NE(s.find("held by thread " + std::to_string(owner_tid) + " ("), std::string::npos) << s;
  EXPECT_NE(s.find(", S, normal)"), std::string::npos) << s;  // the owner sleeps, at normal scheduling
  EXPECT_GE(w.worstMs(), 1e3 * kThreshold);
}

// A work queue: the thread waits on its condition for work that comes 300 ms later.
struct WorkQueue {
  std::mutex mutex;
  std::condition_variable ready;
  bool work = false;
};

TEST(StallWatch, WaitingForWorkIsToldApartFromWork) {
  Reports r;
  WorkQueue q;
  StallWatch w(kThreshold, kPoll, 0, r.callback());
  w.setWorkQueue(&q, sizeof q);
  std::thread producer;
  stallOnce(&w, &r, [&] {
    producer = std::thread([&] {
      std::this_thread::sleep_for(kStall);
      std::lock_guard<std::mutex> lock(q.mutex);
      q.work = true;
      q.ready.notify_one();
    });
    std::unique_lock<std::mutex> lock(q.mutex);
    q.ready.wait(lock, [&] { return q.work; });
  });
  producer.join();
  ASSERT_GE(w.stalls(), 1) << r.all();
  EXPECT_NE(r.all().find("waiting for work: no input came"), std::string::npos) << r.all();
  EXPECT_EQ(r.all().find("in its work"), std::string::npos) << r.all();
}

TEST(StallWatch, ABusyThreadShowsAsRunning) {
  Reports r;
  StallWatch w(kThreshold, kPoll, 0, r.callback());
  stallOnce(&w, &r, [] {
    const auto end = std::chrono::steady_clock::now() + kStall;
    volatile double x = 0.0;
    while (std::chrono::steady_clock::now() < end) x = x + 1.0;
  });
  ASSERT_GE(w.stalls(), 1) << r.all();
  EXPECT_NE(r.all().find("in its work R"), std::string::npos) << r.all();
}

TEST(StallWatch, AThreadThatKeepsTickingIsNotReported) {
  Reports r;
  StallWatch w(kThreshold, kPoll, 0, r.callback());
  for (int i = 0; i < 200; ++i) {
    w.tick();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  // A 1 ms tick is far inside the 20 ms threshold unless the machine stops this thread for 20 ms; what
  // must not happen is a report without such a gap, so the count is checked against the longest gap seen.
  EXPECT_TRUE(w.stalls() == 0 || w.worstMs() >= 1e3 * kThreshold) << r.all();
}

TEST(StallWatch, BadArgumentsAreRefusedByName) {
  auto cb = [](const std::string&) {};
  EXPECT_THROW(StallWatch(0.0, 0.001, 0, cb), std::invalid_argument);
  EXPECT_THROW(StallWatch(0.02, 0.02, 0, cb), std::invalid_argument);
  EXPECT_THROW(StallWatch(0.02, 0.001, 100, cb), std::invalid_argument);
  EXPECT_THROW(StallWatch(0.02, 0.001, 0, nullptr), std::invalid_argument);
  try {
    StallWatch(0.02, 0.0, 0, cb);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("poll period"), std::string::npos);
  }
}

}  // namespace
}  // namespace adaptive_locomanip
