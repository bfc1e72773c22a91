#include <fcntl.h>
#include <spdlog/spdlog.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "runtime/logging.h"

namespace servo::runtime {
namespace {

std::string device_and_inode(int fd) {
  struct stat st;
  EXPECT_EQ(::fstat(fd, &st), 0);
  return std::to_string(st.st_dev) + ":" + std::to_string(st.st_ino);
}

// Points stderr at /dev/null for the test, restoring it after.
class StderrOnDevNull : public ::testing::Test {
 protected:
  void SetUp() override {
    saved_ = ::dup(STDERR_FILENO);
    const int null_fd = ::open("/dev/null", O_WRONLY);
    ::dup2(null_fd, STDERR_FILENO);
    ::close(null_fd);
  }
  void TearDown() override {
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
    ::unsetenv("JOURNAL_STREAM");
  }
  int saved_ = -1;
};

TEST_F(StderrOnDevNull, NoJournalStreamMeansTheConsole) {
  ::unsetenv("JOURNAL_STREAM");
  EXPECT_FALSE(stderr_is_journal());
  const auto before = spdlog::default_logger();
  EXPECT_FALSE(configure_logging("servo-test"));
  EXPECT_EQ(spdlog::default_logger(), before);
}

TEST_F(StderrOnDevNull, AnInheritedJournalStreamNamingAnotherFileIsNotTheJournal) {
  ::setenv("JOURNAL_STREAM", "1:2", 1);
  EXPECT_FALSE(stderr_is_journal());
  ::setenv("JOURNAL_STREAM", "garbage", 1);
  EXPECT_FALSE(stderr_is_journal());
}

TEST_F(StderrOnDevNull, JournalStreamNamingStderrIsTheJournal) {
  ::setenv("JOURNAL_STREAM", device_and_inode(STDERR_FILENO).c_str(), 1);
  EXPECT_TRUE(stderr_is_journal());
}

}  // namespace
}  // namespace servo::runtime
