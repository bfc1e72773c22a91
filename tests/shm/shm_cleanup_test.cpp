// The stale-segment rule on a scratch directory laid out as Fast DDS 2.9
// lays out /dev/shm: which files clean_stale_shm_segments removes, and which
// it must leave (locked, young, mapped, another's).
#include <fcntl.h>
#include <sys/file.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../support/temp_dir.h"
#include "dds/shm_cleanup.h"

namespace {

using servo::dds::clean_stale_shm_segments;
using servo::dds::ShmCleanupOptions;

constexpr char kDeadSegment[] = "fastrtps_0123456789abcdef";
constexpr char kLiveSegment[] = "fastrtps_fedcba9876543210";

class ShmCleanup : public ::testing::Test {
 protected:
  // A file of `bytes` bytes, made now.
  void make(const std::string& name, size_t bytes = 0) {
    std::ofstream(dir_.file(name)) << std::string(bytes, 'x');
  }
  bool exists(const std::string& name) const { return std::filesystem::exists(dir_.path() / name); }
  // Holds a lock as a live Fast DDS process would: closed at the test's end.
  int hold(const std::string& name, int how) {
    const int fd = ::open(dir_.file(name).c_str(), O_RDONLY);
    EXPECT_GE(fd, 0);
    EXPECT_EQ(::flock(fd, how | LOCK_NB), 0);
    fds_.push_back(fd);
    return fd;
  }
  void TearDown() override {
    for (int fd : fds_) ::close(fd);
  }
  ShmCleanupOptions options() const {
    ShmCleanupOptions o;
    o.directory = dir_.path().string();
    return o;
  }

  servo::test_support::TempDir dir_{"shm-cleanup"};
  std::vector<int> fds_;
};

// Files made by the test are new: min_age 0 for the cases not about age.
ShmCleanupOptions ageless(ShmCleanupOptions o) {
  o.min_age = std::chrono::seconds(0);
  return o;
}

TEST_F(ShmCleanup, RemovesASegmentWhoseOwnerLockIsFreeAndKeepsALockedOne) {
  make(kDeadSegment, 64);
  make(std::string(kDeadSegment) + "_el");
  make(kLiveSegment, 64);
  make(std::string(kLiveSegment) + "_el");
  hold(std::string(kLiveSegment) + "_el", LOCK_EX);

  const auto r = clean_stale_shm_segments(ageless(options()));
  EXPECT_EQ(r.removed, 1);
  ASSERT_EQ(r.stale_segments.size(), 1u);
  EXPECT_EQ(r.stale_segments[0], kDeadSegment);
  EXPECT_FALSE(exists(kDeadSegment));
  EXPECT_FALSE(exists(std::string(kDeadSegment) + "_el"));
  EXPECT_TRUE(exists(kLiveSegment));
  EXPECT_TRUE(exists(std::string(kLiveSegment) + "_el"));
}

TEST_F(ShmCleanup, DryRunListsAndRemovesNothing) {
  make(kDeadSegment, 64);
  make(std::string(kDeadSegment) + "_el");
  auto o = ageless(options());
  o.dry_run = true;
  const auto r = clean_stale_shm_segments(o);
  EXPECT_EQ(r.removed, 0);
  ASSERT_EQ(r.stale_segments.size(), 1u);
  EXPECT_TRUE(exists(kDeadSegment));
  EXPECT_TRUE(exists(std::string(kDeadSegment) + "_el"));
}

TEST_F(ShmCleanup, LeavesFilesYoungerThanTheMinimumAge) {
  make(kDeadSegment, 64);
  make(std::string(kDeadSegment) + "_el");
  auto o = options();
  o.min_age = std::chrono::seconds(30);
  EXPECT_EQ(clean_stale_shm_segments(o).removed, 0);
  EXPECT_TRUE(exists(kDeadSegment));
}

TEST_F(ShmCleanup, APortIsStaleOnlyWhenNoReaderHoldsItsLocks) {
  // Port 7411: its exclusive reader died. Port 7413: a shared reader lives.
  make("fastrtps_port7411", 64);
  make("fastrtps_port7411_el");
  make("sem.fastrtps_port7411_mutex", 32);
  make("fastrtps_port7413", 64);
  make("fastrtps_port7413_sl");
  make("sem.fastrtps_port7413_mutex", 32);
  hold("fastrtps_port7413_sl", LOCK_SH);

  const auto r = clean_stale_shm_segments(ageless(options()));
  EXPECT_EQ(r.removed, 1);
  EXPECT_FALSE(exists("fastrtps_port7411"));
  EXPECT_FALSE(exists("fastrtps_port7411_el"));
  EXPECT_FALSE(exists("sem.fastrtps_port7411_mutex"));
  EXPECT_TRUE(exists("fastrtps_port7413"));
  EXPECT_TRUE(exists("fastrtps_port7413_sl"));
  EXPECT_TRUE(exists("sem.fastrtps_port7413_mutex"));
}

TEST_F(ShmCleanup, ALocklessFileIsStaleOnlyWhenNoLiveProcessMapsIt) {
  // Ports only writers opened have no lock file: a live writer maps them.
  make("fastrtps_port7415", 4096);
  make("fastrtps_port7417", 4096);
  auto o = ageless(options());
  o.mapped_files = [](const std::string&) {
    servo::dds::MappedFiles m;
    m.names = {"fastrtps_port7415"};
    return m;
  };
  const auto r = clean_stale_shm_segments(o);
  EXPECT_EQ(r.removed, 1);
  EXPECT_TRUE(exists("fastrtps_port7415"));
  EXPECT_FALSE(exists("fastrtps_port7417"));
}

// Whether anyone (this process included) holds a lock on `name`.
bool locked(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return false;
  const bool taken = ::flock(fd, LOCK_EX | LOCK_NB) != 0;
  ::close(fd);
  return taken;
}

servo::dds::MappedFiles mapping(std::set<std::string> names) {
  servo::dds::MappedFiles m;
  m.names = std::move(names);
  return m;
}

TEST_F(ShmCleanup, ADeadReadersPortThatALiveProcessMapsIsKeptAndItsLockHeld) {
  // Port 7421: its reader died, a live writer still pushes into it. Port
  // 7423: its reader died and nobody maps it.
  make("fastrtps_port7421", 64);
  make("fastrtps_port7421_el");
  make("fastrtps_port7423", 64);
  make("fastrtps_port7423_el");
  auto o = ageless(options());
  o.mapped_files = [](const std::string&) { return mapping({"fastrtps_port7421"}); };
  {
    const auto r = clean_stale_shm_segments(o);
    EXPECT_EQ(r.removed, 1);
    EXPECT_FALSE(exists("fastrtps_port7423"));
    EXPECT_TRUE(exists("fastrtps_port7421"));
    EXPECT_TRUE(exists("fastrtps_port7421_el"));
    EXPECT_EQ(r.reserved_ports, std::vector<std::string>{"fastrtps_port7421"});
    // Held: Fast DDS, finding it locked, gives its participant another port.
    EXPECT_TRUE(locked(dir_.file("fastrtps_port7421_el")));
  }
  // Released with the result.
  EXPECT_FALSE(locked(dir_.file("fastrtps_port7421_el")));
}

TEST_F(ShmCleanup, ReservingRemovesNothingAndSkipsLiveAndYoungReaders) {
  make(kDeadSegment, 64);
  make(std::string(kDeadSegment) + "_el");
  make("fastrtps_port7425", 64);  // dead reader, mapped
  make("fastrtps_port7425_el");
  make("fastrtps_port7427", 64);  // live reader
  make("fastrtps_port7427_el");
  hold("fastrtps_port7427_el", LOCK_EX);
  auto o = ageless(options());
  o.reserve_only = true;
  o.mapped_files = [](const std::string&) {
    return mapping({"fastrtps_port7425", "fastrtps_port7427"});
  };
  const auto r = clean_stale_shm_segments(o);
  EXPECT_EQ(r.removed, 0);
  EXPECT_TRUE(exists(kDeadSegment));
  EXPECT_EQ(r.reserved_ports, std::vector<std::string>{"fastrtps_port7425"});
  EXPECT_EQ(r.reservations.size(), 1u);

  // A lock file just made may be a reader about to lock it: left alone.
  auto young = options();
  young.reserve_only = true;
  young.min_age = std::chrono::seconds(30);
  young.mapped_files = o.mapped_files;
  EXPECT_TRUE(clean_stale_shm_segments(young).reserved_ports.empty());
}

TEST_F(ShmCleanup, ADryRunListsADeadReadersPortWithoutHoldingItsLock) {
  make("fastrtps_port7429", 64);
  make("fastrtps_port7429_el");
  auto o = ageless(options());
  o.dry_run = true;
  o.mapped_files = [](const std::string&) { return mapping({"fastrtps_port7429"}); };
  const auto r = clean_stale_shm_segments(o);
  EXPECT_EQ(r.reserved_ports, std::vector<std::string>{"fastrtps_port7429"});
  EXPECT_TRUE(r.reservations.empty());
  EXPECT_FALSE(locked(dir_.file("fastrtps_port7429_el")));
}

TEST_F(ShmCleanup, ALocklessFileStaysWhenSomeProcessCouldNotBeInspected) {
  make("fastrtps_port7417", 4096);
  auto o = ageless(options());
  o.mapped_files = [](const std::string&) {
    servo::dds::MappedFiles m;
    m.complete = false;
    return m;
  };
  EXPECT_EQ(clean_stale_shm_segments(o).removed, 0);
  EXPECT_TRUE(exists("fastrtps_port7417"));
}

TEST_F(ShmCleanup, ProcMapsListAFileThisProcessMaps) {
  make("fastrtps_port7419", 4096);
  const int fd = ::open(dir_.file("fastrtps_port7419").c_str(), O_RDWR);
  ASSERT_GE(fd, 0);
  void* mapped = ::mmap(nullptr, 4096, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  ASSERT_NE(mapped, MAP_FAILED);
  ::close(fd);
  const auto m = servo::dds::files_mapped_by_live_processes(dir_.path().string());
  ::munmap(mapped, 4096);
  EXPECT_EQ(m.names.count("fastrtps_port7419"), 1u);
  const auto after = servo::dds::files_mapped_by_live_processes(dir_.path().string());
  EXPECT_EQ(after.names.count("fastrtps_port7419"), 0u);
}

TEST_F(ShmCleanup, RemovesAFreeLockFileWhoseSegmentIsGoneAndLeavesOtherFiles) {
  make(std::string(kDeadSegment) + "_el");
  make("fastrtps_notasegment", 8);
  make("servo-vbus-bench-cycle-1", 8);
  const auto r = clean_stale_shm_segments(ageless(options()));
  EXPECT_EQ(r.removed, 0);
  EXPECT_FALSE(exists(std::string(kDeadSegment) + "_el"));
  EXPECT_TRUE(exists("fastrtps_notasegment"));
  EXPECT_TRUE(exists("servo-vbus-bench-cycle-1"));
}

TEST_F(ShmCleanup, AMissingDirectoryIsNoError) {
  auto o = options();
  o.directory = dir_.file("absent");
  const auto r = clean_stale_shm_segments(o);
  EXPECT_EQ(r.removed, 0);
  EXPECT_TRUE(r.stale_segments.empty());
}

}  // namespace
