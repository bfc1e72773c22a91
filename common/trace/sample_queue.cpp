#include "trace/sample_queue.h"

#include <cstring>

namespace servo::trace {
namespace {

std::size_t roundUpToPowerOfTwo(std::size_t value) {
  std::size_t power = 1;
  while (power < value) power <<= 1;
  return power;
}

}  // namespace

SampleQueue::SampleQueue(std::size_t capacity, std::size_t max_sample_bytes)
    : mask_(roundUpToPowerOfTwo(capacity < 2 ? 2 : capacity) - 1),
      max_sample_bytes_(max_sample_bytes),
      slots_(new Slot[mask_ + 1]),
      payloads_(new std::uint8_t[(mask_ + 1) * max_sample_bytes_]) {
  for (std::size_t index = 0; index <= mask_; ++index) {
    slots_[index].turn.store(index, std::memory_order_relaxed);
  }
  std::memset(payloads_.get(), 0, (mask_ + 1) * max_sample_bytes_);
}

bool SampleQueue::tryPush(const SampleHeader& header, const void* payload) noexcept {
  if (header.size > max_sample_bytes_) return false;
  std::size_t position = push_position_.load(std::memory_order_relaxed);
  for (;;) {
    Slot& slot = slots_[position & mask_];
    const std::size_t turn = slot.turn.load(std::memory_order_acquire);
    const auto lag = static_cast<std::ptrdiff_t>(turn - position);
    if (lag == 0) {
      // The slot is free for this position; claim it unless another producer got there first.
      if (push_position_.compare_exchange_weak(position, position + 1, std::memory_order_relaxed)) {
        slot.header = header;
        if (header.size > 0) std::memcpy(payloadOf(position & mask_), payload, header.size);
        slot.turn.store(position + 1, std::memory_order_release);
        return true;
      }
    } else if (lag < 0) {
      return false;  // the consumer has not freed this slot yet: full
    } else {
      position = push_position_.load(std::memory_order_relaxed);
    }
  }
}

std::size_t SampleQueue::sizeApprox() const noexcept {
  const std::size_t pushed = push_position_.load(std::memory_order_relaxed);
  const std::size_t popped = pop_position_.load(std::memory_order_relaxed);
  return pushed >= popped ? pushed - popped : 0;
}

}  // namespace servo::trace
