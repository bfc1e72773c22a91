#pragma once

#include <chrono>
#include <functional>
#include <set>
#include <string>
#include <vector>

namespace servo::dds {

// Fast DDS 2.9's shared-memory transport keeps its files in /dev/shm and
// removes them only when the process that made them exits cleanly; a process
// that is killed leaves them behind (8 MiB a participant with our profile).
//
// What is stale, by the rule `fastdds shm clean` applies (Fast DDS 2.9.1,
// /usr/share/fastdds/shm/clean.py) and Fast DDS itself applies to a port it
// reopens (SharedMemGlobal's is_zombie):
//  - a data segment fastrtps_<16 hex> whose lock file fastrtps_<id>_el is not
//    flock()ed: its owner takes that lock exclusively before it creates the
//    segment and keeps it while alive; the kernel drops it when it dies;
//  - a port fastrtps_port<N> whose reader lock (_el exclusive or _sl shared)
//    exists and is not locked (its reader died), with its sem.*_mutex.
// Two safer steps than the tool's: files younger than `min_age` are left
// alone (an owner opens its lock file an instant before it locks it), and a
// file without any lock file (a port only writers opened, whose last writer
// was killed) is stale only when no live process maps it (/proc/*/maps) and
// every process of ours could be inspected. Only files of this effective uid
// are considered: /dev/shm is sticky, a service removes its own leftovers.
// Removing a file a peer still maps is harmless: the mapping stays valid.
// The files under a directory that live processes map, from /proc/*/maps.
// complete is false when a process of this uid could not be inspected (its
// maps unreadable): then nobody can tell that an unlisted file is unused.
struct MappedFiles {
  std::set<std::string> names;
  bool complete = true;
};
MappedFiles files_mapped_by_live_processes(const std::string& directory);

struct ShmCleanupOptions {
  std::string directory = "/dev/shm";
  std::chrono::seconds min_age{2};
  // List only (the leftover check); nothing is removed.
  bool dry_run = false;
  // Who maps what; files_mapped_by_live_processes unless set (tests).
  std::function<MappedFiles(const std::string& directory)> mapped_files;
};

struct ShmCleanupResult {
  // Segment files (data segments and ports) found stale, by name.
  std::vector<std::string> stale_segments;
  // Of those, removed (all of them unless dry_run or a removal failed).
  int removed = 0;
};

// Never throws: an unreadable directory yields an empty result.
ShmCleanupResult clean_stale_shm_segments(const ShmCleanupOptions& options = {});

// Once a process, before its first participant: removes stale segments and
// logs the count at info when any. Later calls do nothing.
void clean_stale_shm_segments_once();

}  // namespace servo::dds
