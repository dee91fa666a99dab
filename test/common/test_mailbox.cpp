// Mailbox: the newest posted value is taken once; a take never waits for the poster.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "adaptive_locomanip/common/Mailbox.h"

using namespace adaptive_locomanip;

TEST(Mailbox, TakesTheNewestValueOnce) {
  Mailbox<int> box;
  int v = -1;
  EXPECT_FALSE(box.take(&v));
  EXPECT_EQ(v, -1);  // untouched when nothing was posted
  box.post(1);
  box.post(2);
  EXPECT_TRUE(box.take(&v));
  EXPECT_EQ(v, 2);  // not queued: the second post replaced the first
  v = -1;
  EXPECT_FALSE(box.take(&v));
  EXPECT_EQ(v, -1);
}

// A poster thread posts 1..N while the taker polls: every value taken is whole (no torn copy) and newer
// than the one before, and once the poster is done the last take gets N (a post is never lost behind a
// failed try-lock). The poster waits for one take every kBatch posts, so that the two threads do overlap
// however the scheduler runs them (without it, on a loaded machine, all posts were done before the first
// take).
TEST(Mailbox, ConcurrentPostsAreTakenInOrderAndTheLastIsNotLost) {
  struct Pair {
    long a = 0, b = 0;  // always posted equal
  };
  Mailbox<Pair> box;
  constexpr long kPosts = 200000;
  constexpr long kBatch = 1000;
  std::atomic<long> takes{0};
  std::atomic<bool> done{false};
  std::thread poster([&] {
    for (long i = 1; i <= kPosts; ++i) {
      const long seen = takes;  // before the post: a take of this very value counts
      box.post({i, i});
      if (i % kBatch == 0) {
        while (takes == seen) std::this_thread::yield();  // the value just posted is pending: it is taken
      }
    }
    done = true;
  });
  long last = 0, torn = 0, stale = 0;
  Pair p;
  while (!done) {
    if (box.take(&p)) {
      if (p.a != p.b) ++torn;
      if (p.a <= last) ++stale;
      last = p.a;
      ++takes;
    }
  }
  poster.join();
  if (box.take(&p)) last = p.a;
  EXPECT_EQ(torn, 0);
  EXPECT_EQ(stale, 0);
  EXPECT_EQ(last, kPosts);
  EXPECT_GE(takes.load(), kPosts / kBatch);
}
