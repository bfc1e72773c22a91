#pragma once
#include <atomic>
#include <cstddef>
#include <memory>
#include <stdexcept>

namespace servo::runtime {

// A bounded single-producer single-consumer queue of T, preallocated: the
// producer (a control thread) never blocks, allocates or makes a system
// call; a push into a full ring fails at once and the caller counts it.
//
// The in-place forms hand the callable the slot and its index (0 ..
// capacity() - 1), so an owner may keep per-slot storage beside the ring (the
// trace recorder's payload bytes) that belongs to whichever side holds the
// slot: the producer from a successful claim until the push returns, the
// consumer while its callable runs.
template <class T>
class SpscRing {
 public:
  // capacity: a power of two, at least 2.
  explicit SpscRing(std::size_t capacity) : mask_(capacity - 1), slots_(new T[capacity]()) {
    if (capacity < 2 || (capacity & mask_) != 0)
      throw std::invalid_argument("SpscRing capacity must be a power of two >= 2");
  }
  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  // The least valid capacity >= requested (2 for anything below 2).
  static std::size_t capacity_for(std::size_t requested) {
    std::size_t capacity = 2;
    while (capacity < requested) capacity <<= 1;
    return capacity;
  }

  std::size_t capacity() const { return mask_ + 1; }

  // Producer only. False when full: nothing is stored.
  bool try_push(const T& value) noexcept {
    return try_push_in_place([&value](T& slot, std::size_t) { slot = value; });
  }

  // Producer only. fill(T& slot, std::size_t index) writes the next element
  // in place; it is called only when there is room. False when full.
  template <class Fill>
  bool try_push_in_place(Fill&& fill) noexcept {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) > mask_) return false;
    fill(slots_[head & mask_], head & mask_);
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  // Consumer only. False when empty.
  bool try_pop(T& out) noexcept {
    return try_pop_in_place([&out](const T& slot, std::size_t) { out = slot; });
  }

  // Consumer only. consume(const T& slot, std::size_t index) reads the oldest
  // element while it is still in its slot, which is freed after it returns.
  // False when empty.
  template <class Consume>
  bool try_pop_in_place(Consume&& consume) {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return false;
    consume(static_cast<const T&>(slots_[tail & mask_]), tail & mask_);
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  // Exact from either side when the other is idle, approximate otherwise.
  std::size_t size() const noexcept {
    // Tail first: head only grows and never trails tail, so the difference
    // cannot wrap below zero.
    const std::size_t tail = tail_.load(std::memory_order_acquire);
    return head_.load(std::memory_order_acquire) - tail;
  }

 private:
  std::size_t mask_;
  std::unique_ptr<T[]> slots_;
  // Apart, so the producer and the consumer do not share a cache line.
  alignas(64) std::atomic<std::size_t> head_{0};
  alignas(64) std::atomic<std::size_t> tail_{0};
};

}  // namespace servo::runtime
