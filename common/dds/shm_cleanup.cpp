#include "dds/shm_cleanup.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <ctime>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <vector>

#include <spdlog/fmt/ranges.h>
#include <spdlog/spdlog.h>

namespace servo::dds {

namespace {

constexpr char kSegmentPrefix[] = "fastrtps_";
constexpr char kPortPrefix[] = "fastrtps_port";

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}
bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// fastrtps_<16 lowercase hex>: a participant's data segment.
bool is_data_segment(const std::string& name) {
  const std::string prefix = kSegmentPrefix;
  if (name.size() != prefix.size() + 16 || !starts_with(name, prefix)) return false;
  for (size_t i = prefix.size(); i < name.size(); ++i) {
    const char c = name[i];
    if (!std::isdigit(static_cast<unsigned char>(c)) && (c < 'a' || c > 'f')) return false;
  }
  return true;
}

// fastrtps_port<digits>: a port, the queue a reader listens on.
bool is_port(const std::string& name) {
  const std::string prefix = kPortPrefix;
  if (name.size() <= prefix.size() || !starts_with(name, prefix)) return false;
  for (size_t i = prefix.size(); i < name.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(name[i]))) return false;
  return true;
}

// A file of ours, old enough that its creator has had time to lock it.
struct FileCheck {
  bool exists = false;
  bool ours_and_old = false;
  dev_t device = 0;
  ino_t inode = 0;
};

FileCheck check_file(const std::string& path, std::chrono::seconds min_age) {
  FileCheck c;
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return c;
  c.exists = true;
  c.device = st.st_dev;
  c.inode = st.st_ino;
  const std::time_t now = std::time(nullptr);
  // The newer of modification and status change: a file just written or
  // just created is young.
  const std::time_t touched = std::max(st.st_mtime, st.st_ctime);
  c.ours_and_old =
      S_ISREG(st.st_mode) && st.st_uid == ::geteuid() && now - touched >= min_age.count();
  return c;
}

// The exclusive flock of a lock file Fast DDS's owner would hold: taken
// here only when nobody alive holds it, and kept while the files go, so
// nobody can take it meanwhile.
class FreeLock {
 public:
  // nullopt-like empty() when the file is absent, held by someone, or not ours.
  explicit FreeLock(const std::string& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
    if (fd_ < 0) return;
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      fd_ = -1;
      held_ = true;
    }
  }
  ~FreeLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  FreeLock(const FreeLock&) = delete;
  FreeLock& operator=(const FreeLock&) = delete;

  bool acquired() const { return fd_ >= 0; }
  // Someone alive holds it (shared or exclusive).
  bool held() const { return held_; }
  // The name still names the file locked: not removed and remade meanwhile.
  bool still_named() const {
    struct stat by_fd {
    }, by_name{};
    return fd_ >= 0 && ::fstat(fd_, &by_fd) == 0 && ::lstat(path_.c_str(), &by_name) == 0 &&
           by_fd.st_dev == by_name.st_dev && by_fd.st_ino == by_name.st_ino;
  }

 private:
  std::string path_;
  int fd_ = -1;
  bool held_ = false;
};

class Cleaner {
 public:
  explicit Cleaner(const ShmCleanupOptions& options) : options_(options) {}

  void run() {
    std::set<std::string> names;
    if (DIR* dir = ::opendir(options_.directory.c_str())) {
      while (const dirent* e = ::readdir(dir)) names.insert(e->d_name);
      ::closedir(dir);
    }
    for (const auto& name : names) {
      if (options_.reserve_only) {
        if (is_port(name)) reserve_if_dead(name, {name + "_el", name + "_sl"});
      } else if (is_data_segment(name)) {
        clean_with_locks(name, {name + "_el"}, {}, false);
      } else if (is_port(name)) {
        clean_with_locks(name, {name + "_el", name + "_sl"}, {"sem." + name + "_mutex"}, true);
        reserve_if_dead(name, {name + "_el", name + "_sl"});
      } else if (starts_with(name, kSegmentPrefix) &&
                 (ends_with(name, "_el") || ends_with(name, "_sl"))) {
        const std::string owner = name.substr(0, name.size() - 3);
        if (names.count(owner) == 0) remove_orphan_lock(name);
      }
    }
  }

  ShmCleanupResult result;

 private:
  std::string path(const std::string& name) const { return options_.directory + "/" + name; }

  bool unlink_if_ours(const std::string& name) {
    const std::string p = path(name);
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || st.st_uid != ::geteuid()) return false;
    if (::unlink(p.c_str()) != 0) {
      spdlog::warn("shared memory: could not remove stale {}", p);
      return false;
    }
    return true;
  }

  void stale(const std::string& segment, const std::vector<std::string>& also) {
    result.stale_segments.push_back(segment);
    if (options_.dry_run) return;
    if (unlink_if_ours(segment)) ++result.removed;
    for (const auto& n : also) unlink_if_ours(n);
  }

  // The existing lock files among `locks`, each old, ours and free, taken
  // (kept locked while the caller acts; their names added to `names`) and
  // still under their names; false when any is young, another's or held.
  bool take_free_locks(const std::vector<std::string>& locks,
                       std::vector<std::unique_ptr<FreeLock>>& taken,
                       std::vector<std::string>& names) {
    for (const auto& lock : locks) {
      const FileCheck c = check_file(path(lock), options_.min_age);
      if (!c.exists) continue;
      if (!c.ours_and_old) return false;  // just made, or another user's: leave all
      auto l = std::make_unique<FreeLock>(path(lock));
      if (!l->acquired()) return false;  // held by a live process (or vanished: its owner closed)
      taken.push_back(std::move(l));
      names.push_back(lock);
    }
    for (const auto& l : taken)
      if (!l->still_named()) return false;
    return true;
  }

  // `reused_name`: a port, whose name a restarted participant takes again
  // (a data segment's name is random).
  void clean_with_locks(const std::string& segment, const std::vector<std::string>& locks,
                        const std::vector<std::string>& companions, bool reused_name) {
    if (!check_file(path(segment), options_.min_age).ours_and_old) return;
    std::vector<std::unique_ptr<FreeLock>> taken;
    std::vector<std::string> also = companions;
    if (!take_free_locks(locks, taken, also)) return;
    if (taken.empty()) {
      // No lock file at all: stale only when no live process maps it.
      if (!mapped().complete || mapped().names.count(segment) != 0) return;
    } else if (reused_name && mapped().names.count(segment) != 0) {
      // A dead reader's port that live writers still map stays, its lock
      // held by reserve_if_dead (the header says why); removed by the first
      // cleaner after the last process that maps it is gone.
      return;
    }
    stale(segment, also);
  }

  // A port whose readers are dead (every reader lock file old, free) while
  // live processes map it: its locks are held (the header says why). The
  // port itself may look young: the writers still push into it.
  void reserve_if_dead(const std::string& port, const std::vector<std::string>& locks) {
    if (!check_file(path(port), options_.min_age).exists) return;
    std::vector<std::unique_ptr<FreeLock>> taken;
    std::vector<std::string> names;
    if (!take_free_locks(locks, taken, names) || taken.empty() || mapped().names.count(port) == 0)
      return;
    result.reserved_ports.push_back(port);
    if (options_.dry_run) return;
    for (auto& l : taken) result.reservations.emplace_back(std::move(l));
  }

  const MappedFiles& mapped() {
    if (!mapped_) {
      mapped_ = options_.mapped_files ? options_.mapped_files(options_.directory)
                                      : files_mapped_by_live_processes(options_.directory);
    }
    return *mapped_;
  }

  // A lock file whose segment or port is gone (its owner died between the two
  // removals, or before creating it).
  void remove_orphan_lock(const std::string& lock) {
    if (options_.dry_run || !check_file(path(lock), options_.min_age).ours_and_old) return;
    FreeLock l(path(lock));
    if (l.acquired() && l.still_named()) unlink_if_ours(lock);
  }

  ShmCleanupOptions options_;
  std::optional<MappedFiles> mapped_;
};

}  // namespace

MappedFiles files_mapped_by_live_processes(const std::string& directory) {
  MappedFiles mapped;
  DIR* proc = ::opendir("/proc");
  if (proc == nullptr) {
    mapped.complete = false;
    return mapped;
  }
  const std::string prefix = directory + "/";
  while (const dirent* e = ::readdir(proc)) {
    const std::string pid = e->d_name;
    if (pid.empty() || !std::isdigit(static_cast<unsigned char>(pid[0]))) continue;
    const std::string dir = "/proc/" + pid;
    struct stat st {};
    if (::stat(dir.c_str(), &st) != 0) continue;  // gone meanwhile
    std::ifstream maps(dir + "/maps");
    if (!maps) {
      // Another user's process cannot map our 0644 files read-write.
      if (st.st_uid == ::geteuid() && ::access(dir.c_str(), F_OK) == 0) mapped.complete = false;
      continue;
    }
    std::string line;
    while (std::getline(maps, line)) {
      const auto at = line.find(prefix);
      if (at == std::string::npos) continue;
      std::string name = line.substr(at + prefix.size());
      if (const auto deleted = name.find(" (deleted)"); deleted != std::string::npos)
        name.erase(deleted);
      mapped.names.insert(name);
    }
  }
  ::closedir(proc);
  return mapped;
}

ShmCleanupResult clean_stale_shm_segments(const ShmCleanupOptions& options) {
  Cleaner cleaner(options);
  try {
    cleaner.run();
  } catch (const std::exception& ex) {
    spdlog::warn("shared memory: cleaning {} stopped: {}", options.directory, ex.what());
  }
  return cleaner.result;
}

namespace {

// Keeps a result's reservations for the life of the process.
void hold_reservations(ShmCleanupResult& r) {
  static std::mutex mutex;
  static std::vector<std::shared_ptr<void>> held;
  if (r.reserved_ports.empty()) return;
  spdlog::info(
      "shared memory: {} port(s) of dead readers still mapped by live processes kept and "
      "locked, so that this process's participants take other ports: {}",
      r.reserved_ports.size(), fmt::join(r.reserved_ports, ", "));
  std::lock_guard lock(mutex);
  for (auto& l : r.reservations) held.push_back(std::move(l));
  r.reservations.clear();
}

}  // namespace

void clean_stale_shm_segments_once() {
  static std::once_flag cleaned;
  std::call_once(cleaned, [] {
    ShmCleanupResult r = clean_stale_shm_segments();
    if (r.removed > 0) {
      spdlog::info("shared memory: removed {} stale Fast DDS segment(s) left by dead processes",
                   r.removed);
    }
    hold_reservations(r);
  });
}

void reserve_dead_readers_ports() {
  ShmCleanupOptions options;
  options.reserve_only = true;
  ShmCleanupResult r = clean_stale_shm_segments(options);
  hold_reservations(r);
}

}  // namespace servo::dds
