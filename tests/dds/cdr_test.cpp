#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dds/cdr.h"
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
  const std::vector<uint8_t> bytes = to_cdr_bytes(state);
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
  const std::vector<uint8_t> bytes = to_cdr_bytes(reference);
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
  CdrSerializer<ControllerOutput> serializer;
  const CdrBytes bytes = serializer.serialize(output);
  ControllerOutput decoded;
  ASSERT_TRUE(from_cdr_bytes(bytes.data, bytes.size, decoded));
  EXPECT_EQ(decoded, output);
}

TEST(Cdr, SerializerReusesItsBuffer) {
  CdrSerializer<RigState> serializer;
  RigState state;
  state.cycle(1);
  const CdrBytes first = serializer.serialize(state);
  state.cycle(2);
  const CdrBytes second = serializer.serialize(state);
  EXPECT_EQ(first.data, second.data);
  EXPECT_EQ(second.data[4], 2);
}

TEST(Cdr, BoundedStringIsTruncatedAtItsBound) {
  ControllerOutput output;
  output.controller_id(std::string(40, 'x').c_str());
  ControllerOutput decoded;
  const std::vector<uint8_t> bytes = to_cdr_bytes(output);
  ASSERT_TRUE(from_cdr_bytes(bytes.data(), bytes.size(), decoded));
  EXPECT_EQ(decoded.controller_id().size(), 32u);
}

TEST(Cdr, GarbageDoesNotDecode) {
  const std::vector<uint8_t> garbage{0x00, 0x01, 0x00, 0x00, 0x01};
  ControllerOutput decoded;
  EXPECT_FALSE(from_cdr_bytes(garbage.data(), garbage.size(), decoded));
}

}  // namespace
}  // namespace servo::dds
