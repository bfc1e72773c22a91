// A servo trace recorded to FILE.mcap by a TraceRecorder on its writer thread, as servo-recorder
// and servo-node --trace write it: while recording the file is <stem>_000.mcap (a SIGKILL leaves
// that, readable up to its last complete chunk; rotated files are <stem>_001.mcap, ...), and once
// the recorder is closed the first file is renamed to FILE.
//
//   trace::TraceRecorder recorder(wire::trace_file_options(path));  // creates path's folder
//   ... TraceSession, start(), record(), close() ...
//   const auto names = wire::rename_first_file(recorder.files(), path);
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "trace/trace_recorder.h"

namespace servo::wire {

// A second of every servo topic at 1 kHz, several times over: the writer thread may stall on the
// disk that long before a sample is dropped (and counted).
inline constexpr std::size_t kTraceFileQueueCapacity = 16384;

// FILE without its ".mcap" suffix: the stem TraceRecorder numbers its files from.
std::string trace_stem(const std::string& path);

// Options recording every servo topic towards `path` on the background writer thread (this
// build's version as the writer library, a queue of kTraceFileQueueCapacity, room for the largest
// servo message). Creates the folder of `path` when it is missing.
trace::TraceRecorderOptions trace_file_options(const std::string& path);

// Gives the first of a closed recorder's `files` the requested name `path`; rotated files keep
// theirs. Returns the final names. Throws std::runtime_error when the rename fails.
std::vector<std::string> rename_first_file(const std::vector<std::string>& files,
                                           const std::string& path);

}  // namespace servo::wire
