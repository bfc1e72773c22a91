// Bounded, preallocated queue that carries trace samples from control loops to the writer thread.
//
// Producers never block, allocate or make system calls: a push either claims a free slot and
// copies the sample into it, or reports the queue full at once. Any number of producer threads may
// push; exactly one consumer (the writer thread) pops. The slot protocol is Dmitry Vyukov's
// bounded MPMC queue: each slot carries a sequence number telling whose turn it is.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

namespace servo::trace {

struct SampleHeader {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::uint32_t size = 0;
};

class SampleQueue {
 public:
  // capacity is rounded up to a power of two. All memory is allocated and touched here, so the
  // first pushes do not page-fault.
  SampleQueue(std::size_t capacity, std::size_t max_sample_bytes);
  SampleQueue(const SampleQueue&) = delete;
  SampleQueue& operator=(const SampleQueue&) = delete;

  std::size_t capacity() const { return mask_ + 1; }
  std::size_t maxSampleBytes() const { return max_sample_bytes_; }

  // False if the queue is full or header.size exceeds maxSampleBytes(); nothing is stored then.
  bool tryPush(const SampleHeader& header, const void* payload) noexcept;

  // Consumer only. Calls consume(const SampleHeader&, const std::uint8_t* payload) on the oldest
  // sample while it is still in its slot, then frees the slot. False if the queue is empty.
  template <typename Consume>
  bool tryPop(Consume&& consume);

  // Approximate when producers are active.
  std::size_t sizeApprox() const noexcept;

 private:
  struct Slot {
    std::atomic<std::size_t> turn{0};
    SampleHeader header;
  };

  std::uint8_t* payloadOf(std::size_t index) { return payloads_.get() + index * max_sample_bytes_; }

  std::size_t mask_;
  std::size_t max_sample_bytes_;
  std::unique_ptr<Slot[]> slots_;
  std::unique_ptr<std::uint8_t[]> payloads_;
  // Apart from each other so producers and the consumer do not share a cache line.
  alignas(64) std::atomic<std::size_t> push_position_{0};
  alignas(64) std::atomic<std::size_t> pop_position_{0};
};

template <typename Consume>
bool SampleQueue::tryPop(Consume&& consume) {
  const std::size_t position = pop_position_.load(std::memory_order_relaxed);
  Slot& slot = slots_[position & mask_];
  if (slot.turn.load(std::memory_order_acquire) != position + 1) return false;
  consume(static_cast<const SampleHeader&>(slot.header),
          static_cast<const std::uint8_t*>(payloadOf(position & mask_)));
  pop_position_.store(position + 1, std::memory_order_relaxed);
  // Hand the slot to the producer that will claim it one lap later.
  slot.turn.store(position + mask_ + 1, std::memory_order_release);
  return true;
}

}  // namespace servo::trace
