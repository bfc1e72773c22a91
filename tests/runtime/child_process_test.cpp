#include "runtime/child_process.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

namespace servo::runtime {
namespace {

// kill(pid, 0) still succeeds on a zombie: ESRCH means the child was reaped.
bool reaped(pid_t pid) { return ::kill(pid, 0) != 0 && errno == ESRCH; }

void wait_for_end(ChildProcess& child) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (child.running() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

TEST(ChildProcess, ReportsTheExitCodeOfAProgramThatEnds) {
  ChildProcess child("sh", "/bin/sh", {"-c", "exit 3"});
  EXPECT_GT(child.pid(), 0);
  wait_for_end(child);
  ASSERT_TRUE(child.ended());
  EXPECT_FALSE(child.ended_cleanly());
  EXPECT_EQ(child.describe_end(), "exited with status 3");
  EXPECT_TRUE(reaped(child.pid()));
}

TEST(ChildProcess, AProgramThatExitsZeroEndedCleanly) {
  ChildProcess child("true", "/bin/sh", {"-c", "exit 0"});
  wait_for_end(child);
  EXPECT_TRUE(child.ended_cleanly());
  EXPECT_EQ(child.describe_end(), "exited with status 0");
}

TEST(ChildProcess, StopEndsItBySigtermAndReapsIt) {
  ChildProcess child("sleep", "/bin/sleep", {"30"});
  EXPECT_TRUE(child.running());
  EXPECT_EQ(child.describe_end(), "running");
  child.stop(5.0);
  EXPECT_TRUE(child.ended());
  EXPECT_EQ(child.describe_end(), "killed by signal " + std::to_string(SIGTERM));
  EXPECT_TRUE(reaped(child.pid()));
}

TEST(ChildProcess, StopKillsAProgramThatIgnoresSigtermAfterTheGrace) {
  // The shell ignores SIGTERM; its short sleeps keep it from spinning.
  ChildProcess child("stubborn", "/bin/sh", {"-c", "trap '' TERM; while :; do sleep 0.05; done"});
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // let the trap be set
  child.stop(0.2);
  EXPECT_EQ(child.describe_end(), "killed by signal " + std::to_string(SIGKILL));
  EXPECT_TRUE(reaped(child.pid()));
}

TEST(ChildProcess, TheSignalGoesToItsPidOnly) {
  ChildProcess target("target", "/bin/sleep", {"30"});
  ChildProcess bystander("bystander", "/bin/sleep", {"30"});
  target.stop(5.0);
  EXPECT_TRUE(target.ended());
  EXPECT_TRUE(bystander.running());
  bystander.stop(5.0);
  EXPECT_TRUE(reaped(bystander.pid()));
}

TEST(ChildProcess, DestroyingARunningChildStopsAndReapsIt) {
  pid_t pid = -1;
  {
    ChildProcess child("sleep", "/bin/sleep", {"30"});
    pid = child.pid();
    ASSERT_TRUE(child.running());
  }
  EXPECT_TRUE(reaped(pid));
}

TEST(ChildProcess, AMissingProgramIsAClearError) {
  try {
    ChildProcess child("the missing one", "/nonexistent/servo-no-such-program", {});
    FAIL() << "started a program that does not exist";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("the missing one"), std::string::npos) << what;
    EXPECT_NE(what.find("/nonexistent/servo-no-such-program"), std::string::npos) << what;
  }
}

TEST(ExecutableDir, IsTheFolderOfThisTest) {
  const std::string dir = executable_dir();
  ASSERT_FALSE(dir.empty());
  EXPECT_EQ(dir.front(), '/');
  EXPECT_EQ(::access((dir + "/servo_runtime_tests").c_str(), X_OK), 0) << dir;
}

}  // namespace
}  // namespace servo::runtime
