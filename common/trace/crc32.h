// CRC-32 as MCAP requires it: the zlib/IEEE 802.3 polynomial (reflected 0xEDB88320), initial
// value and final xor 0xFFFFFFFF, so crc32("123456789") == 0xCBF43926.
#pragma once

#include <cstddef>
#include <cstdint>

namespace servo::trace {

// Running CRC over data fed in pieces; value() may be read at any time without ending the run.
class Crc32 {
 public:
  void update(const void* data, std::size_t size) noexcept;
  std::uint32_t value() const noexcept { return ~state_; }
  void reset() noexcept { state_ = 0xFFFFFFFFu; }

 private:
  std::uint32_t state_ = 0xFFFFFFFFu;
};

std::uint32_t crc32(const void* data, std::size_t size) noexcept;

}  // namespace servo::trace
