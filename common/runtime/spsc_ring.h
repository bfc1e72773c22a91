#pragma once
#include <atomic>
#include <cstddef>
#include <memory>
#include <stdexcept>

namespace servo::runtime {

// A bounded single-producer single-consumer queue of T, preallocated: the
// producer (a control thread) never blocks, allocates or makes a system
// call; a push into a full ring fails at once and the caller counts it.
template <class T>
class SpscRing {
 public:
  // capacity: a power of two, at least 2.
  explicit SpscRing(std::size_t capacity) : mask_(capacity - 1), slots_(new T[capacity]) {
    if (capacity < 2 || (capacity & mask_) != 0)
      throw std::invalid_argument("SpscRing capacity must be a power of two >= 2");
  }
  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  std::size_t capacity() const { return mask_ + 1; }

  // Producer only. False when full: nothing is stored.
  bool try_push(const T& value) noexcept {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) > mask_) return false;
    slots_[head & mask_] = value;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  // Consumer only. False when empty.
  bool try_pop(T& out) noexcept {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return false;
    out = slots_[tail & mask_];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  // Exact from either side when the other is idle, approximate otherwise.
  std::size_t size() const noexcept {
    return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire);
  }

 private:
  std::size_t mask_;
  std::unique_ptr<T[]> slots_;
  // Apart, so the producer and the consumer do not share a cache line.
  alignas(64) std::atomic<std::size_t> head_{0};
  alignas(64) std::atomic<std::size_t> tail_{0};
};

}  // namespace servo::runtime
