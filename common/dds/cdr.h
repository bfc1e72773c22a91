#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "dds/errors.h"
#include "idl/pubsub_traits.h"

namespace servo::dds {

// A view of serialized bytes, valid until the serializer's next call.
struct CdrBytes {
  const uint8_t* data = nullptr;
  std::size_t size = 0;
};

// Serializes T exactly as Fast DDS puts it on the wire: the 4-byte
// encapsulation header (00 01 00 00 for little-endian CDR) then the CDR body.
// This is the message encoding "cdr" of an MCAP channel. The buffer is sized
// once for T's largest sample, so serializing allocates nothing.
template <class T>
class CdrSerializer {
 public:
  CdrSerializer() : payload_(type_.m_typeSize) {}

  // Throws DdsError when sample does not serialize (e.g. a string over its bound).
  CdrBytes serialize(const T& sample) {
    payload_.length = 0;
    if (!type_.serialize(const_cast<T*>(&sample), &payload_)) {
      throw DdsError(std::string("CDR serialization of ") + type_.getName() + " failed");
    }
    return {payload_.data, payload_.length};
  }

 private:
  servo::idl::PubSubTypeOf_t<T> type_;
  eprosima::fastrtps::rtps::SerializedPayload_t payload_;
};

// One-off form of CdrSerializer<T>::serialize.
template <class T>
std::vector<uint8_t> to_cdr_bytes(const T& sample) {
  CdrSerializer<T> serializer;
  const CdrBytes bytes = serializer.serialize(sample);
  return {bytes.data, bytes.data + bytes.size};
}

// The inverse, for replaying recorded bytes; false when they do not decode.
template <class T>
bool from_cdr_bytes(const uint8_t* data, std::size_t size, T& out) {
  servo::idl::PubSubTypeOf_t<T> type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(size));
  std::copy(data, data + size, payload.data);
  payload.length = static_cast<uint32_t>(size);
  return type.deserialize(&payload, &out);
}

}  // namespace servo::dds
