// An MCAP file read back whole with the product's reader (trace/mcap_reader.h), for the tests of
// whatever writes traces. Foxglove's own reader checks the same files independently
// (tests/mcap_node).
#pragma once

#include <cstdint>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "trace/mcap_reader.h"

namespace servo::test_support {

struct StoredMessage {
  std::uint16_t channel_id = 0;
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
  std::vector<const StoredMessage*> on(std::uint16_t channel_id) const {
    std::vector<const StoredMessage*> found;
    for (const StoredMessage& m : messages) {
      if (m.channel_id == channel_id) found.push_back(&m);
    }
    return found;
  }
  std::map<std::string, std::uint64_t> counts() const {
    std::map<std::string, std::uint64_t> counted;
    for (const auto& [id, channel] : result.channels) counted[channel.topic] = 0;
    for (const StoredMessage& m : messages) ++counted[m.topic];
    return counted;
  }
  // The last metadata record of that name, or nullptr.
  const trace::McapMetadataInfo* metadata(const std::string& name) const {
    for (auto record = result.metadata.rbegin(); record != result.metadata.rend(); ++record) {
      if (record->name == name) return &*record;
    }
    return nullptr;
  }
};

inline ReadBack read_back(const std::string& path, trace::McapReadOptions options = {}) {
  ReadBack back;
  back.result = trace::read_mcap(
      path,
      [&back](const trace::McapChannelInfo& channel, const trace::McapMessage& message) {
        back.messages.push_back(
            {channel.id, channel.topic, message.sequence, message.log_time, message.publish_time,
             std::vector<std::uint8_t>(message.data, message.data + message.size)});
      },
      options);
  return back;
}

inline std::vector<std::uint8_t> file_bytes(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

// The first `n` of `bytes` as the file at `path`: a cut or changed copy of a trace.
inline void write_file_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes,
                             std::size_t n) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(n));
}

// A writer's output as a whole: complete, every CRC written and right, and every index, the
// statistics and the summary offsets agreeing with the records.
inline ReadBack read_back_checked(const std::string& path) {
  trace::McapReadOptions options;
  options.verify_index = true;
  return read_back(path, options);
}

}  // namespace servo::test_support
