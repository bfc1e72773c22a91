#include "dds/cdr.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "idl/ControllerOutputPubSubTypes.h"
#include "idl/ReferencePubSubTypes.h"
#include "idl/RigStatePubSubTypes.h"

namespace servo::dds {
namespace {

TEST(Cdr, RigStateBytesStartWithLittleEndianEncapsulation) {
  RigState state;
  state.cycle(0x0102030405060708ULL);
  state.motor_speed(2.5);
  state.truth_valid(true);
  state.rejected_commands(7);
  const std::vector<uint8_t> bytes = CdrCodec<RigState>::to_bytes(state);
  ASSERT_GE(bytes.size(), 12u);
  EXPECT_EQ(bytes[0], 0x00);
  EXPECT_EQ(bytes[1], 0x01);
  EXPECT_EQ(bytes[2], 0x00);
  EXPECT_EQ(bytes[3], 0x00);
  // The first field follows the header, little-endian.
  const std::vector<uint8_t> cycle(bytes.begin() + 4, bytes.begin() + 12);
  EXPECT_EQ(cycle, (std::vector<uint8_t>{8, 7, 6, 5, 4, 3, 2, 1}));
}

TEST(Cdr, ReferenceLayoutIsPlainLittleEndianCdr) {
  Reference reference;
  reference.cycle(3);
  reference.position(1.0);
  const std::vector<uint8_t> bytes = CdrCodec<Reference>::to_bytes(reference);
  // Header, then a u64 and four doubles, no padding.
  ASSERT_EQ(bytes.size(), 4u + 5u * 8u);
  double position = 0.0;
  std::memcpy(&position, bytes.data() + 4 + 16, sizeof(position));
  EXPECT_EQ(position, 1.0);
}

TEST(Cdr, RoundTripRestoresTheSample) {
  ControllerOutput output;
  output.cycle(42);
  output.controller_id("dsftsc");
  output.current_command(-0.5);
  output.valid(true);
  const std::vector<uint8_t> bytes = CdrCodec<ControllerOutput>::to_bytes(output);
  ControllerOutput decoded;
  ASSERT_TRUE(CdrCodec<ControllerOutput>::decode(bytes.data(), bytes.size(), decoded));
  EXPECT_EQ(decoded, output);
}

// encode() writes into the caller's buffer and nowhere past max_size(). Fast CDR skips alignment
// padding (RigState: 7 bytes after truth_valid) without writing it, so encode() clears the region
// first: a buffer's old bytes never show through, and one sample encodes the same in the trace
// and in the live view.
TEST(Cdr, EncodesIntoTheCallersBufferWithZeroPadding) {
  RigState state;
  state.cycle(2);
  state.truth_valid(true);
  state.motor_speed(-3.25);
  const std::vector<uint8_t> expected = CdrCodec<RigState>::to_bytes(state);
  std::vector<uint8_t> used(CdrCodec<RigState>::max_size() + 8, 0xEE);
  const std::size_t size = CdrCodec<RigState>::encode(state, used.data(), used.size());
  ASSERT_EQ(size, expected.size());
  EXPECT_EQ(std::vector<uint8_t>(used.begin(), used.begin() + size), expected);
  for (std::size_t i = CdrCodec<RigState>::max_size(); i < used.size(); ++i)
    EXPECT_EQ(used[i], 0xEE) << "byte " << i;
  RigState decoded;
  ASSERT_TRUE(CdrCodec<RigState>::decode(used.data(), size, decoded));
  EXPECT_EQ(decoded, state);
}

TEST(Cdr, RefusesShortBuffersAndBytes) {
  RigState message;
  message.cycle(7);
  message.motor_speed(1.5);
  const std::vector<uint8_t> bytes = CdrCodec<RigState>::to_bytes(message);
  ASSERT_GT(bytes.size(), 4u);
  std::vector<uint8_t> small(bytes.size() - 1);
  EXPECT_EQ(CdrCodec<RigState>::encode(message, small.data(), small.size()), 0u);
  EXPECT_EQ(CdrCodec<RigState>::encode(message, nullptr, 100), 0u);
  RigState decoded;
  EXPECT_FALSE(CdrCodec<RigState>::decode(bytes.data(), bytes.size() - 4, decoded));
  EXPECT_FALSE(CdrCodec<RigState>::decode(bytes.data(), 2, decoded));
  EXPECT_FALSE(CdrCodec<RigState>::decode(nullptr, bytes.size(), decoded));
  EXPECT_LE(bytes.size(), CdrCodec<RigState>::max_size());
}

TEST(Cdr, BoundedStringIsTruncatedAtItsBound) {
  ControllerOutput output;
  output.controller_id(std::string(40, 'x').c_str());
  ControllerOutput decoded;
  const std::vector<uint8_t> bytes = CdrCodec<ControllerOutput>::to_bytes(output);
  ASSERT_TRUE(CdrCodec<ControllerOutput>::decode(bytes.data(), bytes.size(), decoded));
  EXPECT_EQ(decoded.controller_id().size(), 32u);
}

TEST(Cdr, GarbageDoesNotDecode) {
  const std::vector<uint8_t> garbage{0x00, 0x01, 0x00, 0x00, 0x01};
  ControllerOutput decoded;
  EXPECT_FALSE(CdrCodec<ControllerOutput>::decode(garbage.data(), garbage.size(), decoded));
}

}  // namespace
}  // namespace servo::dds
