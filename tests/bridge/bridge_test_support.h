// Scratch directories and MCAP read-back helpers for the bridge and plot tests.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "trace/mcap_reader.h"

namespace servo::bridge::testing {

// A fresh directory under TMPDIR, removed with everything in it on destruction.
class TempDir {
 public:
  TempDir() {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base != nullptr ? base : "/tmp") + "/servo-bridge-XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

struct StoredMessage {
  std::string topic;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;
  std::uint64_t publish_time = 0;
  std::vector<std::uint8_t> data;
};

// Every message of the file, in file order, with the read result.
struct ReadBack {
  trace::McapReadResult result;
  std::vector<StoredMessage> messages;

  std::vector<const StoredMessage*> on(const std::string& topic) const {
    std::vector<const StoredMessage*> found;
    for (const StoredMessage& m : messages) {
      if (m.topic == topic) found.push_back(&m);
    }
    return found;
  }
  std::map<std::string, std::uint64_t> counts() const {
    std::map<std::string, std::uint64_t> counted;
    for (const auto& [id, channel] : result.channels) counted[channel.topic] = 0;
    for (const StoredMessage& m : messages) ++counted[m.topic];
    return counted;
  }
};

inline ReadBack read_back(const std::string& path, trace::McapReadOptions options = {}) {
  ReadBack back;
  back.result = trace::readMcap(
      path,
      [&back](const trace::McapChannelInfo& channel, const trace::McapMessage& message) {
        back.messages.push_back(
            {channel.topic, message.sequence, message.log_time, message.publish_time,
             std::vector<std::uint8_t>(message.data, message.data + message.size)});
      },
      options);
  return back;
}

}  // namespace servo::bridge::testing
