#include "trace/sample_queue.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <cstring>
#include <thread>
#include <vector>

namespace servo::trace {
namespace {

SampleHeader headerFor(std::uint32_t sequence, std::uint32_t size) {
  SampleHeader header;
  header.channel_id = 1;
  header.sequence = sequence;
  header.log_time_ns = sequence * 1000ull;
  header.publish_time_ns = sequence * 1000ull + 1;
  header.size = size;
  return header;
}

TEST(SampleQueue, RoundsCapacityUpToPowerOfTwo) {
  EXPECT_EQ(SampleQueue(5, 16).capacity(), 8u);
  EXPECT_EQ(SampleQueue(8, 16).capacity(), 8u);
  EXPECT_EQ(SampleQueue(0, 16).capacity(), 2u);
}

TEST(SampleQueue, RefusesWhenFullAndKeepsOrderAcrossWrapAround) {
  SampleQueue queue(4, 8);
  std::uint32_t next_push = 0;
  std::uint32_t next_pop = 0;
  for (int lap = 0; lap < 5; ++lap) {
    while (true) {
      const std::uint64_t payload = next_push;
      if (!queue.tryPush(headerFor(next_push, 8), &payload)) break;
      ++next_push;
    }
    EXPECT_EQ(next_push - next_pop, 4u) << "lap " << lap;
    // Pop three, leaving one behind so the positions wrap at a different slot each lap.
    for (int i = 0; i < 3; ++i) {
      ASSERT_TRUE(queue.tryPop([&](const SampleHeader& header, const std::uint8_t* payload) {
        std::uint64_t value;
        std::memcpy(&value, payload, sizeof(value));
        EXPECT_EQ(header.sequence, next_pop);
        EXPECT_EQ(header.log_time_ns, next_pop * 1000ull);
        EXPECT_EQ(value, next_pop);
      }));
      ++next_pop;
    }
  }
  while (queue.tryPop([](const SampleHeader&, const std::uint8_t*) {})) ++next_pop;
  EXPECT_EQ(next_pop, next_push);
  EXPECT_FALSE(queue.tryPop([](const SampleHeader&, const std::uint8_t*) {}));
}

TEST(SampleQueue, RejectsSamplesLargerThanASlot) {
  SampleQueue queue(4, 16);
  std::uint8_t payload[17] = {};
  EXPECT_TRUE(queue.tryPush(headerFor(0, 16), payload));
  EXPECT_FALSE(queue.tryPush(headerFor(1, 17), payload));
  EXPECT_EQ(queue.sizeApprox(), 1u);
}

// Producers race each other and the consumer; every accepted sample must come out exactly once,
// intact, and in each producer's own order.
TEST(SampleQueue, ConcurrentProducersLoseOrCorruptNothing) {
  constexpr int kProducers = 3;
  constexpr std::uint32_t kPerProducer = 20000;
  SampleQueue queue(64, 64);
  std::atomic<int> producers_done{0};
  std::vector<std::uint64_t> accepted(kProducers, 0);
  std::vector<std::thread> producers;
  for (int producer = 0; producer < kProducers; ++producer) {
    producers.emplace_back([&, producer] {
      for (std::uint32_t sequence = 0; sequence < kPerProducer; ++sequence) {
        std::uint8_t payload[64];
        std::memset(payload, static_cast<int>(sequence & 0xFF), sizeof(payload));
        SampleHeader header = headerFor(sequence, 1 + sequence % 64);
        header.channel_id = static_cast<std::uint16_t>(producer);
        if (queue.tryPush(header, payload)) ++accepted[producer];
      }
      producers_done.fetch_add(1);
    });
  }
  std::vector<std::uint64_t> popped(kProducers, 0);
  std::vector<std::int64_t> last_sequence(kProducers, -1);
  bool intact = true;
  auto consume = [&](const SampleHeader& header, const std::uint8_t* payload) {
    const int producer = header.channel_id;
    ++popped[producer];
    intact = intact && static_cast<std::int64_t>(header.sequence) > last_sequence[producer];
    last_sequence[producer] = header.sequence;
    intact = intact && header.size == 1 + header.sequence % 64;
    for (std::uint32_t i = 0; i < header.size; ++i) {
      intact = intact && payload[i] == (header.sequence & 0xFF);
    }
  };
  while (producers_done.load() < kProducers) queue.tryPop(consume);
  while (queue.tryPop(consume)) {
  }
  for (auto& thread : producers) thread.join();
  EXPECT_TRUE(intact);
  EXPECT_EQ(popped, accepted);
}

}  // namespace
}  // namespace servo::trace
