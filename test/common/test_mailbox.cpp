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

// A poster thread posts 1..N while the taker polls: every value taken is newer than the one before, and
// once the poster is done the last take gets N (a post is never lost behind a failed try-lock).
TEST(Mailbox, ConcurrentPostsAreTakenInOrderAndTheLastIsNotLost) {
  struct Pair {
    long a = 0, b = 0;  // always posted equal: a torn copy would show
  };
  Mailbox<Pair> box;
  constexpr long kPosts = 200000;
  std::atomic<bool> done{false};
  std::thread poster([&] {
    for (long i = 1; i <= kPosts; ++i) box.post({i, i});
    done = true;
  });
  long last = 0, takes = 0;
  Pair p;
  while (!done) {
    if (box.take(&p)) {
      ++takes;
      ASSERT_EQ(p.a, p.b);
      ASSERT_GT(p.a, last);
      last = p.a;
    }
  }
  poster.join();
  if (box.take(&p)) {
    ASSERT_EQ(p.a, p.b);
    last = p.a;
  }
  EXPECT_EQ(last, kPosts);
  EXPECT_GT(takes, 0);
}
