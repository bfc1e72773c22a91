#include "runtime/spsc_ring.h"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <vector>

namespace servo::runtime {
namespace {

TEST(SpscRing, RefusesACapacityThatIsNotAPowerOfTwo) {
  EXPECT_THROW(SpscRing<int>(0), std::invalid_argument);
  EXPECT_THROW(SpscRing<int>(1), std::invalid_argument);
  EXPECT_THROW(SpscRing<int>(6), std::invalid_argument);
  EXPECT_EQ(SpscRing<int>(8).capacity(), 8u);
}

TEST(SpscRing, CapacityForRoundsUpToAPowerOfTwo) {
  EXPECT_EQ(SpscRing<int>::capacity_for(0), 2u);
  EXPECT_EQ(SpscRing<int>::capacity_for(2), 2u);
  EXPECT_EQ(SpscRing<int>::capacity_for(5), 8u);
  EXPECT_EQ(SpscRing<int>::capacity_for(8), 8u);
  EXPECT_EQ(SpscRing<int>::capacity_for(1025), 2048u);
}

TEST(SpscRing, RefusesWhenFullAndKeepsOrderAcrossWrapAround) {
  SpscRing<std::uint32_t> ring(4);
  std::uint32_t next_push = 0;
  std::uint32_t next_pop = 0;
  for (int lap = 0; lap < 5; ++lap) {
    while (ring.try_push(next_push)) ++next_push;
    EXPECT_EQ(next_push - next_pop, 4u) << "lap " << lap;
    EXPECT_EQ(ring.size(), 4u);
    // Pop three, leaving one behind so the positions wrap at a different slot each lap.
    for (int i = 0; i < 3; ++i) {
      std::uint32_t value = 0;
      ASSERT_TRUE(ring.try_pop(value));
      EXPECT_EQ(value, next_pop);
      ++next_pop;
    }
  }
  std::uint32_t value = 0;
  while (ring.try_pop(value)) ++next_pop;
  EXPECT_EQ(next_pop, next_push);
  EXPECT_EQ(ring.size(), 0u);
  EXPECT_FALSE(ring.try_pop(value));
}

// The in-place forms name the slot, so storage kept beside the ring follows it.
TEST(SpscRing, InPlaceSlotIndicesAddressStorageBesideTheRing) {
  SpscRing<std::uint32_t> ring(4);
  std::array<std::uint64_t, 4> beside{};
  std::uint32_t next_push = 0;
  std::uint32_t next_pop = 0;
  for (int lap = 0; lap < 6; ++lap) {
    for (int i = 0; i < 3; ++i) {
      ASSERT_TRUE(ring.try_push_in_place([&](std::uint32_t& slot, std::size_t index) {
        ASSERT_LT(index, ring.capacity());
        slot = next_push;
        beside[index] = 1000u + next_push;
      }));
      ++next_push;
    }
    while (ring.try_pop_in_place([&](const std::uint32_t& slot, std::size_t index) {
      EXPECT_EQ(slot, next_pop);
      EXPECT_EQ(beside[index], 1000u + next_pop);
    }))
      ++next_pop;
    EXPECT_EQ(next_pop, next_push);
  }
  bool called = false;
  EXPECT_FALSE(ring.try_pop_in_place([&](const std::uint32_t&, std::size_t) { called = true; }));
  EXPECT_FALSE(called);
  while (ring.try_push(0)) {
  }
  EXPECT_FALSE(ring.try_push_in_place([&](std::uint32_t&, std::size_t) { called = true; }));
  EXPECT_FALSE(called);
}

// A producer thread races the consumer; every accepted element comes out exactly once, intact
// (the payload beside the ring included), and in order.
TEST(SpscRing, ConcurrentProducerAndConsumerLoseOrCorruptNothing) {
  constexpr std::uint32_t kElements = 200000;
  constexpr std::size_t kPayloadBytes = 64;
  struct Header {
    std::uint32_t sequence = 0;
    std::uint32_t size = 0;
  };
  SpscRing<Header> ring(64);
  std::vector<std::uint8_t> payloads(ring.capacity() * kPayloadBytes);
  std::atomic<bool> producer_done{false};
  std::uint64_t accepted = 0;
  std::thread producer([&] {
    for (std::uint32_t sequence = 0; sequence < kElements; ++sequence) {
      const std::uint32_t size = 1 + sequence % kPayloadBytes;
      accepted += ring.try_push_in_place([&](Header& slot, std::size_t index) {
        slot = Header{sequence, size};
        std::memset(&payloads[index * kPayloadBytes], static_cast<int>(sequence & 0xFF), size);
      });
    }
    producer_done.store(true);
  });
  std::uint64_t popped = 0;
  std::int64_t last_sequence = -1;
  bool intact = true;
  auto consume = [&](const Header& header, std::size_t index) {
    ++popped;
    intact = intact && static_cast<std::int64_t>(header.sequence) > last_sequence;
    last_sequence = header.sequence;
    intact = intact && header.size == 1 + header.sequence % kPayloadBytes;
    for (std::uint32_t i = 0; i < header.size; ++i)
      intact = intact && payloads[index * kPayloadBytes + i] == (header.sequence & 0xFF);
  };
  while (!producer_done.load()) ring.try_pop_in_place(consume);
  while (ring.try_pop_in_place(consume)) {
  }
  producer.join();
  EXPECT_TRUE(intact);
  EXPECT_EQ(popped, accepted);
  EXPECT_GT(popped, 0u);
}

}  // namespace
}  // namespace servo::runtime
