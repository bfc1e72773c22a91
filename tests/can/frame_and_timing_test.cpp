#include <gtest/gtest.h>

#include "can/bit_timing.h"
#include "can/candump_log.h"
#include "can/frame.h"
#include "can/open_bus.h"
#include "can/socketcan_bus.h"

namespace servo::can {
namespace {

TEST(Frame, TextIsCandumpCompactForm) {
  EXPECT_EQ(to_text(make_frame(0x123, {0xDE, 0xAD, 0xBE, 0xEF})), "123#DEADBEEF");
  EXPECT_EQ(to_text(make_frame(0x080, {})), "080#");
  Frame ext = make_frame(0x1ABCDE, {0x01});
  ext.extended = true;
  EXPECT_EQ(to_text(ext), "001ABCDE#01");
  Frame rtr = make_frame(0x701, {});
  rtr.remote = true;
  EXPECT_EQ(to_text(rtr), "701#R");
}

TEST(Frame, ValidityChecksIdRangeAndLength) {
  Frame f = make_frame(0x7FF, {});
  EXPECT_TRUE(f.valid());
  f.id = 0x800;
  EXPECT_FALSE(f.valid());
  f.extended = true;
  EXPECT_TRUE(f.valid());
  f.length = 9;
  EXPECT_FALSE(f.valid());
}

TEST(BitTiming, WorstCaseMatchesDavisFormula) {
  // 8 data bytes, standard id: 34 + 64 + 13 + floor(97/4) = 135 bits.
  EXPECT_EQ(worst_case_frame_bits(8, false), 135);
  EXPECT_EQ(worst_case_frame_bits(0, false), 55);
  EXPECT_EQ(worst_case_frame_bits(8, true), 160);
}

TEST(BitTiming, UnstuffedLengthPlusActualStuffBits) {
  // 0x000 with 8 zero bytes: long runs of dominant bits, heavily stuffed.
  const Frame zeros = make_frame(0x000, {0, 0, 0, 0, 0, 0, 0, 0});
  const int base = 34 + 64 + 13;
  EXPECT_EQ(frame_bits(zeros), base + stuff_bits(zeros));
  EXPECT_GE(stuff_bits(zeros), 15);
  EXPECT_LE(frame_bits(zeros), worst_case_frame_bits(8, false));
  // Alternating bits need no stuffing in the data field.
  const Frame alternating = make_frame(0x555, {0x55, 0x55, 0x55, 0x55, 0x55, 0x55, 0x55, 0x55});
  EXPECT_LT(stuff_bits(alternating), stuff_bits(zeros));
  for (int n = 0; n <= 8; ++n) {
    Frame f;
    f.id = 0x181;
    f.length = static_cast<std::uint8_t>(n);
    EXPECT_LE(frame_bits(f), worst_case_frame_bits(n, false)) << n;
    EXPECT_GE(frame_bits(f), 34 + 8 * n + 13) << n;
  }
}

TEST(BitTiming, StuffingCountsFiveEqualBitsIncludingStuffBit) {
  // SOF(0) + id 0x000 (11 zeros): after SOF+4 zeros one stuff bit (1);
  // it starts a new run, so the remaining 7 zeros give one more after 5.
  // Checked indirectly: a frame of id 0 has more stuff bits than id 0x555.
  Frame a = make_frame(0x000, {});
  Frame b = make_frame(0x555, {});
  EXPECT_GT(stuff_bits(a), stuff_bits(b));
}

TEST(BitTiming, Crc15OfKnownVector) {
  // CRC-15/CAN check value of "123456789" (as bits, MSB first) is 0x059E.
  const char* text = "123456789";
  std::uint8_t bits[72];
  for (int i = 0; i < 9; ++i)
    for (int b = 0; b < 8; ++b) bits[i * 8 + b] = (text[i] >> (7 - b)) & 1;
  EXPECT_EQ(crc15(bits, 72), 0x059E);
}

TEST(CandumpLog, LineFormatAndParseRoundTrip) {
  const Frame f = make_frame(0x18A, {0x27, 0x06, 0x00, 0x10});
  const std::string line = candump_line(1436509052.249713, "vbus-x", f);
  EXPECT_EQ(line, "(1436509052.249713) vbus-x 18A#27060010");
  const auto back = parse_candump_line(line);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->frame, f);
  EXPECT_EQ(back->interface_name, "vbus-x");
  EXPECT_NEAR(back->seconds, 1436509052.249713, 1e-6);
  EXPECT_FALSE(parse_candump_line("garbage").has_value());
  EXPECT_FALSE(parse_candump_line("(1.0) can0 12#00").has_value());
}

TEST(SocketCan, FrameConversionBothWays) {
  Frame f = make_frame(0x581, {1, 2, 3, 4, 5, 6, 7, 8});
  struct can_frame raw = to_socketcan(f);
  EXPECT_EQ(raw.can_id, 0x581u);
  EXPECT_EQ(raw.can_dlc, 8);
  EXPECT_EQ(raw.data[7], 8);
  EXPECT_EQ(from_socketcan(raw), f);

  Frame ext = make_frame(0x1234567, {0xAA});
  ext.extended = true;
  raw = to_socketcan(ext);
  EXPECT_EQ(raw.can_id, 0x1234567u | CAN_EFF_FLAG);
  EXPECT_EQ(from_socketcan(raw), ext);

  Frame rtr = make_frame(0x701, {});
  rtr.remote = true;
  raw = to_socketcan(rtr);
  EXPECT_EQ(raw.can_id, 0x701u | CAN_RTR_FLAG);
  EXPECT_TRUE(from_socketcan(raw).remote);
}

TEST(SocketCan, FilterMatchesFrameFormat) {
  const struct can_filter flt = to_socketcan(Filter{0x180, 0x780, false});
  EXPECT_EQ(flt.can_id, 0x180u);
  EXPECT_EQ(flt.can_mask, 0x780u | CAN_EFF_FLAG);
  EXPECT_TRUE((Filter{0x180, 0x780, false}).matches(make_frame(0x18A, {})));
  EXPECT_FALSE((Filter{0x180, 0x780, false}).matches(make_frame(0x28A, {})));
}

TEST(SocketCan, WithoutKernelSupportTheMessageSaysSoAndNamesTheSimulatedDrive) {
  const std::string m = socketcan_unavailable_message("can0", EAFNOSUPPORT);
  EXPECT_NE(m.find("no CAN support"), std::string::npos) << m;
  EXPECT_NE(m.find("servo-can-drive-sim"), std::string::npos) << m;
  EXPECT_NE(m.find("vbus:"), std::string::npos) << m;
}

TEST(SocketCan, OpeningOnThisMachineFailsWithThatMessageOrWorks) {
  // On a kernel without CAN, opening fails with the explanation; with CAN
  // but no can0 it fails naming the interface. Either way, no crash.
  try {
    SocketCanBus bus("can0");
    SUCCEED() << "this kernel has can0";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_TRUE(m.find("no CAN support") != std::string::npos ||
                m.find("no such interface") != std::string::npos)
        << m;
  }
}

TEST(BusSpec, ParsesBothKindsAndRefusesGarbage) {
  BusSpec s = parse_bus_spec("socketcan:can0");
  EXPECT_EQ(s.kind, BusSpec::Kind::kSocketCan);
  EXPECT_EQ(s.name, "can0");
  s = parse_bus_spec("vbus:rig");
  EXPECT_EQ(s.kind, BusSpec::Kind::kVirtual);
  EXPECT_FALSE(s.bitrate_given);
  s = parse_bus_spec("vbus:rig@500000");
  EXPECT_EQ(s.name, "rig");
  EXPECT_EQ(s.bitrate, 500000u);
  EXPECT_THROW(parse_bus_spec("can0"), std::invalid_argument);
  EXPECT_THROW(parse_bus_spec("pcan:x"), std::invalid_argument);
  EXPECT_THROW(parse_bus_spec("vbus:"), std::invalid_argument);
  EXPECT_THROW(parse_bus_spec("vbus:x@fast"), std::invalid_argument);
}

}  // namespace
}  // namespace servo::can
