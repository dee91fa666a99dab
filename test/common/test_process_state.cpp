// processState: this process runs; a child stopped by SIGSTOP is stopped; killed (a zombie until reaped)
// and reaped, it is gone.
#include <gtest/gtest.h>

#include <csignal>
#include <sys/wait.h>
#include <unistd.h>

#include "adaptive_locomanip/common/ProcessState.h"

using namespace adaptive_locomanip;

TEST(ProcessState, RunningStoppedGone) {
  EXPECT_EQ(processState(getpid()), ProcessState::Running);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    for (;;) pause();
  }
  ASSERT_EQ(kill(child, SIGSTOP), 0);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, WUNTRACED), child);  // returns once it is stopped
  EXPECT_EQ(processState(child), ProcessState::Stopped);
  ASSERT_EQ(kill(child, SIGKILL), 0);
  siginfo_t info{};
  ASSERT_EQ(waitid(P_PID, child, &info, WEXITED | WNOWAIT), 0);  // exited, still a zombie
  EXPECT_EQ(processState(child), ProcessState::Gone);
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_EQ(processState(child), ProcessState::Gone);
  EXPECT_EQ(processState(0), ProcessState::Gone);
  EXPECT_STREQ(processStateName(ProcessState::Stopped), "stopped");
}
