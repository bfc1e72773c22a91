// Scratch directories and MCAP read-back helpers for the bridge and plot tests.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "../support/temp_dir.h"
#include "trace/mcap_reader.h"

namespace servo::bridge::testing {

using test_support::TempDir;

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
