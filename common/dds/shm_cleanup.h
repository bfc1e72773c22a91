#pragma once

#include <chrono>
#include <functional>
#include <memory>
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
// A dead writer's data segment a peer still maps is removed (the mapping
// stays valid, the name is never used again). A dead reader's port that a
// live process maps is not, and its reader lock is held instead: its name is
// the dead participant's, which Fast DDS gives the next participant made on
// this machine once the lock is free, and whether that one then opens the
// old file or replaces it, the writers could go on pushing into the old one,
// which nobody reads (seen: a SIGKILLed controller, restarted, deaf for good).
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
  // Only reserve dead readers' ports (reserved_ports below); remove nothing.
  bool reserve_only = false;
  // Who maps what; files_mapped_by_live_processes unless set (tests).
  std::function<MappedFiles(const std::string& directory)> mapped_files;
};

struct ShmCleanupResult {
  // Segment files (data segments and ports) found stale, by name.
  std::vector<std::string> stale_segments;
  // Of those, removed (all of them unless dry_run or a removal failed).
  int removed = 0;
  // Dead readers' ports that live processes still map, left in place, and
  // (unless dry_run) their reader locks, held for as long as `reservations`
  // lives: Fast DDS takes a port whose reader lock is free, so a participant
  // made meanwhile in this process takes another port, never the old name
  // that the writers still push into (see the file's comment).
  std::vector<std::string> reserved_ports;
  std::vector<std::shared_ptr<void>> reservations;
};

// Never throws: an unreadable directory yields an empty result.
ShmCleanupResult clean_stale_shm_segments(const ShmCleanupOptions& options = {});

// Once a process, before its first participant: removes stale segments and
// logs the count at info when any. Later calls do nothing.
void clean_stale_shm_segments_once();

// Before each participant: reserves, for the life of the process, the dead
// readers' ports that live processes still map (reserve_only above), and
// logs them at info. Removes nothing, so it is safe beside peers starting.
void reserve_dead_readers_ports();

}  // namespace servo::dds
