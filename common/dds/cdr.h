// Wire-exact CDR encoding and decoding of the generated IDL types through their fastddsgen
// PubSubType, with no DDS participant: the bytes are the 4-byte encapsulation header
// (00 01 00 00 for little-endian CDR) followed by the CDR body, exactly what Fast DDS puts on the
// wire and what an MCAP channel with message encoding "cdr" stores.
//
// It neither throws nor allocates per call (the caller's buffer is lent to the
// SerializedPayload_t), so TraceSession can use it on the control path. Header-only and needing
// only the generated types (CMake target servo_cdr), so common/wire and common/dds both use it
// without either depending on the other.
#pragma once

#include <fastdds/rtps/common/SerializedPayload.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "idl/pubsub_traits.h"

namespace servo::dds {

// A SerializedPayload_t over memory it does not own; the memory is not freed on destruction.
class BorrowedPayload {
 public:
  BorrowedPayload(std::uint8_t* data, std::size_t capacity, std::size_t length) noexcept {
    payload_.data = data;
    payload_.max_size = static_cast<std::uint32_t>(capacity);
    payload_.length = static_cast<std::uint32_t>(length);
  }
  ~BorrowedPayload() {
    payload_.data = nullptr;
    payload_.max_size = 0;
    payload_.length = 0;
  }
  BorrowedPayload(const BorrowedPayload&) = delete;
  BorrowedPayload& operator=(const BorrowedPayload&) = delete;

  eprosima::fastrtps::rtps::SerializedPayload_t* get() noexcept { return &payload_; }

 private:
  eprosima::fastrtps::rtps::SerializedPayload_t payload_;
};

// T is a generated message class (servo::RigState, ...); its fastddsgen PubSubType comes from
// idl/pubsub_traits.h.
template <class T>
class CdrCodec {
 public:
  // The largest encoding of T, encapsulation header included.
  static std::size_t max_size() noexcept { return type().m_typeSize; }

  // Writes the encoding of `sample` to out[0, capacity); returns its size, 0 if it does not fit.
  // Fast CDR skips alignment padding without writing it, so out[0, min(capacity, max_size())) is
  // zeroed first: a sample's bytes are then always the same, whatever the buffer held before (a
  // reused buffer would otherwise leak the previous message into a trace and the live view).
  static std::size_t encode(const T& sample, std::uint8_t* out, std::size_t capacity) noexcept {
    if (out == nullptr || capacity < 4 || capacity > UINT32_MAX) return 0;
    std::memset(out, 0, std::min(capacity, max_size()));
    BorrowedPayload payload(out, capacity, 0);
    try {
      // serialize() takes void* but only reads the sample.
      if (!type().serialize(const_cast<T*>(&sample), payload.get())) return 0;
    } catch (...) {
      return 0;
    }
    return payload.get()->length;
  }

  // Decodes bytes produced by encode() (or by a Fast DDS writer); false when they do not decode.
  static bool decode(const std::uint8_t* data, std::size_t size, T& out) noexcept {
    if (data == nullptr || size < 4 || size > UINT32_MAX) return false;
    // deserialize() only reads the payload.
    BorrowedPayload payload(const_cast<std::uint8_t*>(data), size, size);
    try {
      return type().deserialize(payload.get(), &out);
    } catch (...) {
      return false;
    }
  }

  // One-off form of encode, for tests and tools.
  static std::vector<std::uint8_t> to_bytes(const T& sample) {
    std::vector<std::uint8_t> bytes(max_size());
    bytes.resize(encode(sample, bytes.data(), bytes.size()));
    return bytes;
  }

 private:
  // One instance a type: constructing a PubSubType allocates its key buffer. serialize() and
  // deserialize() do not touch the instance's state, so sharing it between threads is safe.
  static servo::idl::PubSubTypeOf_t<T>& type() noexcept {
    static servo::idl::PubSubTypeOf_t<T> instance;
    return instance;
  }
};

}  // namespace servo::dds
