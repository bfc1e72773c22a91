#include <gtest/gtest.h>

#include "can/bit_timing.h"
#include "canopen/cia402.h"
#include "canopen/cob_id.h"
#include "canopen/drive_file.h"
#include "canopen/drive_objects.h"
#include "canopen/emcy.h"
#include "canopen/heartbeat_consumer.h"
#include "canopen/nmt.h"
#include "canopen/object_dictionary.h"
#include "canopen/pdo.h"
#include "canopen/sdo.h"
#include "canopen/sdo_abort.h"
#include "config/config_node.h"

namespace servo::canopen {
namespace {

// ---- NMT ----
TEST(Nmt, CommandFramesOfCia301) {
  const can::Frame start = make_nmt(NmtCommand::kStart, 5);
  EXPECT_EQ(start.id, 0x000u);
  EXPECT_EQ(start.length, 2);
  EXPECT_EQ(start.data[0], 0x01);
  EXPECT_EQ(start.data[1], 5);
  EXPECT_EQ(make_nmt(NmtCommand::kStop, 1).data[0], 0x02);
  EXPECT_EQ(make_nmt(NmtCommand::kEnterPreOperational, 1).data[0], 0x80);
  EXPECT_EQ(make_nmt(NmtCommand::kResetNode, 1).data[0], 0x81);
  EXPECT_EQ(make_nmt(NmtCommand::kResetCommunication, 0).data[0], 0x82);
  const auto back = parse_nmt(make_nmt(NmtCommand::kResetNode, 9));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->first, NmtCommand::kResetNode);
  EXPECT_EQ(back->second, 9);
  EXPECT_FALSE(parse_nmt(can::make_frame(0, {0x55, 1})));
}

TEST(Nmt, HeartbeatAndBootUp) {
  const can::Frame boot = make_heartbeat(3, NmtState::kBootUp);
  EXPECT_EQ(boot.id, 0x703u);
  EXPECT_EQ(boot.data[0], 0x00);
  EXPECT_EQ(make_heartbeat(3, NmtState::kOperational).data[0], 0x05);
  EXPECT_EQ(make_heartbeat(3, NmtState::kStopped).data[0], 0x04);
  EXPECT_EQ(make_heartbeat(3, NmtState::kPreOperational).data[0], 0x7F);
  const auto hb = parse_heartbeat(can::make_frame(0x77F, {0x85}));  // toggle bit set
  ASSERT_TRUE(hb);
  EXPECT_EQ(hb->node, 127);
  EXPECT_EQ(hb->state, NmtState::kOperational);
  EXPECT_FALSE(parse_heartbeat(can::make_frame(0x700, {0x05})));
  EXPECT_FALSE(parse_heartbeat(can::make_frame(0x701, {0x33})));
}

TEST(HeartbeatConsumer, LostAfterConsumerTimeOnly) {
  HeartbeatConsumer c(2, 0.05);
  c.start(0.0);
  EXPECT_FALSE(c.lost(0.049));
  EXPECT_TRUE(c.on_frame(make_heartbeat(2, NmtState::kOperational), 0.04));
  EXPECT_FALSE(c.on_frame(make_heartbeat(3, NmtState::kOperational), 0.08));
  EXPECT_FALSE(c.lost(0.089));
  EXPECT_TRUE(c.lost(0.0901));
  // Latched until restarted.
  c.on_frame(make_heartbeat(2, NmtState::kOperational), 0.1);
  EXPECT_TRUE(c.lost(0.1));
  c.start(0.2);
  EXPECT_FALSE(c.lost(0.2));
}

// ---- SDO ----
struct SdoPair {
  ObjectDictionary od;
  SdoServer server{4, od};
  SdoClient client{4};
  int exchanges = 0;
  // Runs a transfer to the end through the server.
  SdoClient::Status run(can::Frame request) {
    for (int i = 0; i < 100; ++i) {
      auto answer = server.on_request(request);
      ++exchanges;
      if (!answer) return client.status();
      const auto step = client.on_response(*answer);
      if (!step.send) return step.status;
      request = *step.send;
    }
    return client.status();
  }
};

TEST(Sdo, ExpeditedDownloadFramesOfCia301) {
  SdoClient c(4);
  const can::Frame f4 = c.start_download(0x1017, 0, le_bytes(0x12345678, 4));
  EXPECT_EQ(f4.id, 0x604u);
  EXPECT_EQ(f4.length, 8);
  EXPECT_EQ(f4.data[0], 0x23);
  EXPECT_EQ(f4.data[1], 0x17);
  EXPECT_EQ(f4.data[2], 0x10);
  EXPECT_EQ(f4.data[3], 0x00);
  EXPECT_EQ(f4.data[4], 0x78);
  EXPECT_EQ(f4.data[7], 0x12);
  EXPECT_EQ(c.start_download(0x6040, 0, le_bytes(6, 2)).data[0], 0x2B);
  EXPECT_EQ(c.start_download(0x6060, 0, le_bytes(10, 1)).data[0], 0x2F);
  EXPECT_EQ(c.start_download(0x6060, 0, le_bytes(10, 3)).data[0], 0x27);
  EXPECT_EQ(c.start_upload(0x1000, 0).data[0], 0x40);
}

TEST(Sdo, ExpeditedRoundTripThroughServer) {
  SdoPair p;
  p.od.add(0x6040, 0, 2, 0, true);
  EXPECT_EQ(p.run(p.client.start_download(0x6040, 0, le_bytes(0x0F, 2))), SdoClient::Status::kDone);
  EXPECT_EQ(p.od.get(0x6040, 0), 0x0Fu);
  p.od.add(0x1000, 0, 4, 0x00020192, false);
  EXPECT_EQ(p.run(p.client.start_upload(0x1000, 0)), SdoClient::Status::kDone);
  EXPECT_EQ(from_le(p.client.uploaded()), 0x00020192u);
  // The server's expedited upload answer of a 4-byte object is 0x43.
  const auto answer = p.server.on_request(p.client.start_upload(0x1000, 0));
  ASSERT_TRUE(answer);
  EXPECT_EQ(answer->id, 0x584u);
  EXPECT_EQ(answer->data[0], 0x43);
}

TEST(Sdo, SegmentedUploadAndDownload) {
  SdoPair p;
  const std::string name = "servo-can-drive-sim, a longer name than one segment";
  p.od.add_string(0x1008, 0, name, false);
  EXPECT_EQ(p.run(p.client.start_upload(0x1008, 0)), SdoClient::Status::kDone);
  EXPECT_EQ(std::string(p.client.uploaded().begin(), p.client.uploaded().end()), name);
  // Initiate + ceil(n / 7) segments.
  EXPECT_EQ(p.exchanges, 1 + static_cast<int>((name.size() + 6) / 7));

  p.od.add_string(0x2002, 0, "", true);
  const std::string label = "fourteen bytes";  // exactly two full segments
  std::vector<std::uint8_t> bytes(label.begin(), label.end());
  const can::Frame init = p.client.start_download(0x2002, 0, bytes);
  EXPECT_EQ(init.data[0], 0x21);  // segmented, size indicated
  EXPECT_EQ(can::get_le(init, 4, 4), 14u);
  p.exchanges = 0;
  EXPECT_EQ(p.run(init), SdoClient::Status::kDone);
  EXPECT_EQ(p.exchanges, 3);
  std::vector<std::uint8_t> stored;
  EXPECT_EQ(p.od.read(0x2002, 0, stored), 0u);
  EXPECT_EQ(stored, bytes);
}

TEST(Sdo, SegmentFramesCarryToggleSizeAndLastBit) {
  SdoClient c(1);
  c.start_download(0x2002, 0, std::vector<std::uint8_t>(9, 0xAA));
  const can::Frame ok = can::make_frame(0x581, {0x60, 0x02, 0x20, 0x00, 0, 0, 0, 0});
  auto step = c.on_response(ok);
  ASSERT_TRUE(step.send);
  EXPECT_EQ(step.send->data[0], 0x00);  // toggle 0, 7 bytes, not last
  step = c.on_response(can::make_frame(0x581, {0x20, 0, 0, 0, 0, 0, 0, 0}));
  ASSERT_TRUE(step.send);
  // toggle 1, 2 bytes (5 unused: n = 5 << 1), last.
  EXPECT_EQ(step.send->data[0], 0x10 | (5 << 1) | 1);
  // A server answering with the wrong toggle makes the client abort 0x05030000.
  step = c.on_response(can::make_frame(0x581, {0x20, 0, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(step.status, SdoClient::Status::kAborted);
  EXPECT_EQ(c.abort_code(), sdo_abort::kToggleBit);
  ASSERT_TRUE(step.send);
  EXPECT_EQ(step.send->data[0], 0x80);
}

TEST(Sdo, ServerAbortsNameTheReason) {
  SdoPair p;
  p.od.add(0x1000, 0, 4, 0x192, false);
  p.od.add(0x6040, 0, 2, 0, true);
  struct Case {
    can::Frame request;
    std::uint32_t code;
  };
  const Case cases[] = {
      {p.client.start_download(0x1000, 0, le_bytes(1, 4)), sdo_abort::kReadOnly},
      {p.client.start_upload(0x7777, 0), sdo_abort::kNoObject},
      {p.client.start_upload(0x1000, 7), sdo_abort::kNoSubindex},
      {p.client.start_download(0x6040, 0, le_bytes(1, 4)), sdo_abort::kLengthTooHigh},
      {p.client.start_download(0x6040, 0, le_bytes(1, 1)), sdo_abort::kLengthTooLow},
  };
  for (const auto& c : cases) {
    const auto answer = p.server.on_request(c.request);
    ASSERT_TRUE(answer);
    EXPECT_EQ(answer->data[0], 0x80);
    EXPECT_EQ(can::get_le(*answer, 4, 4), c.code) << describe_sdo_abort(c.code);
  }
  p.od.inject_abort(0x6040, sdo_abort::kCannotStoreState);
  EXPECT_EQ(p.run(p.client.start_download(0x6040, 0, le_bytes(6, 2))), SdoClient::Status::kAborted);
  EXPECT_EQ(p.client.abort_code(), sdo_abort::kCannotStoreState);
}

TEST(Sdo, EveryAbortCodeOfTheStandardHasItsName) {
  const std::pair<std::uint32_t, const char*> table[] = {
      {0x05030000, "toggle bit not alternated"},
      {0x05040000, "SDO protocol timed out"},
      {0x05040001, "client/server command specifier not valid or unknown"},
      {0x05040002, "invalid block size"},
      {0x05040003, "invalid sequence number"},
      {0x05040004, "CRC error"},
      {0x05040005, "out of memory"},
      {0x06010000, "unsupported access to an object"},
      {0x06010001, "attempt to read a write only object"},
      {0x06010002, "attempt to write a read only object"},
      {0x06020000, "object does not exist in the object dictionary"},
      {0x06040041, "object cannot be mapped to the PDO"},
      {0x06040042, "the number and length of the objects to be mapped would exceed PDO length"},
      {0x06040043, "general parameter incompatibility reason"},
      {0x06040047, "general internal incompatibility in the device"},
      {0x06060000, "access failed due to a hardware error"},
      {0x06070010, "data type does not match, length of service parameter does not match"},
      {0x06070012, "data type does not match, length of service parameter too high"},
      {0x06070013, "data type does not match, length of service parameter too low"},
      {0x06090011, "sub-index does not exist"},
      {0x06090030, "invalid value for parameter"},
      {0x06090031, "value of parameter written too high"},
      {0x06090032, "value of parameter written too low"},
      {0x06090036, "maximum value is less than minimum value"},
      {0x060A0023, "resource not available: SDO connection"},
      {0x08000000, "general error"},
      {0x08000020, "data cannot be transferred or stored to the application"},
      {0x08000021,
       "data cannot be transferred or stored to the application because of local control"},
      {0x08000022,
       "data cannot be transferred or stored to the application because of the present device "
       "state"},
      {0x08000023, "object dictionary dynamic generation fails or no object dictionary is present"},
      {0x08000024, "no data available"},
  };
  for (const auto& [code, name] : table) {
    ASSERT_NE(sdo_abort_name(code), nullptr) << std::hex << code;
    EXPECT_STREQ(sdo_abort_name(code), name);
  }
  EXPECT_EQ(sdo_abort_name(0x12345678), nullptr);
  EXPECT_EQ(describe_sdo_abort(0x06020000),
            "0x06020000 (object does not exist in the object dictionary)");
  const SdoError e(1, 0x6060, 0, 0x06090030, "write (mode of operation) of");
  EXPECT_NE(std::string(e.what()).find("0x6060:00"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("0x06090030"), std::string::npos) << e.what();
}

// ---- PDO ----
TEST(Pdo, MappingWordsOfCia301) {
  EXPECT_EQ(mapping_word({0x6041, 0, 16}), 0x60410010u);
  EXPECT_EQ(mapping_word({0x60E4, 1, 32}), 0x60E40120u);
  const PdoEntry e = from_mapping_word(0x60640020);
  EXPECT_EQ(e.index, 0x6064);
  EXPECT_EQ(e.subindex, 0);
  EXPECT_EQ(e.bits, 32);
}

TEST(Pdo, ConfigurationSequenceDisablesMapsAndEnables) {
  Pdo p;
  p.transmit = true;
  p.number = 2;
  p.entries = {{0x6064, 0, 32}, {0x606C, 0, 32}};
  const auto w = pdo_configuration(p, 5);
  ASSERT_EQ(w.size(), 7u);
  EXPECT_EQ(w[0].index, 0x1801);
  EXPECT_EQ(w[0].subindex, 1);
  EXPECT_EQ(w[0].value, 0x80000285u);  // TPDO2 of node 5, invalid
  EXPECT_EQ(w[1].subindex, 2);
  EXPECT_EQ(w[1].value, 1u);  // synchronous, every SYNC
  EXPECT_EQ(w[1].bytes, 1);
  EXPECT_EQ(w[2].index, 0x1A01);
  EXPECT_EQ(w[2].value, 0u);
  EXPECT_EQ(w[3].value, 0x60640020u);
  EXPECT_EQ(w[4].value, 0x606C0020u);
  EXPECT_EQ(w[5].value, 2u);
  EXPECT_EQ(w[6].value, 0x285u);
  Pdo r;
  r.transmit = false;
  r.number = 1;
  EXPECT_EQ(r.cob_id(5), 0x205u);
  EXPECT_EQ(r.communication_index(), 0x1400);
  EXPECT_EQ(r.mapping_index(), 0x1600);
}

TEST(Pdo, PackAndUnpackLittleEndianInMapOrder) {
  Pdo p;
  p.entries = {{0x6041, 0, 16}, {0x6078, 0, 16}, {0x6077, 0, 16}};
  const can::Frame f = pack_pdo(p, 1, {0x0627, 0xFFF6, 0x0010});
  EXPECT_EQ(f.id, 0x181u);
  EXPECT_EQ(f.length, 6);
  EXPECT_EQ(can::to_text(f), "181#2706F6FF1000");
  const auto v = unpack_pdo(p, f);
  ASSERT_TRUE(v);
  EXPECT_EQ(as_signed((*v)[1], 16), -10);
  can::Frame short_frame = f;
  short_frame.length = 5;
  EXPECT_FALSE(unpack_pdo(p, short_frame));
}

// ---- EMCY ----
TEST(Emcy, DecodesCodeRegisterAndNames) {
  const can::Frame f = can::make_frame(0x081, {0x10, 0x23, 0x03, 0, 0, 0, 0, 0});
  const auto e = parse_emcy(f);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->node, 1);
  EXPECT_EQ(e->error_code, 0x2310);
  EXPECT_EQ(e->error_register, 0x03);
  EXPECT_EQ(emcy_code_name(0x2310), "continuous over current (device output side)");
  EXPECT_EQ(error_register_names(0x03), "generic, current");
  EXPECT_NE(describe(*e).find("EMCY 0x2310"), std::string::npos);
  EXPECT_EQ(make_emcy(*e), f);
  // SYNC (0x080) is not an EMCY.
  EXPECT_FALSE(parse_emcy(can::make_frame(0x080, {})));
}

TEST(Emcy, CodeClassesOfCia301Table21) {
  const std::pair<std::uint16_t, const char*> table[] = {
      {0x0000, "error reset or no error"},
      {0x1000, "generic error"},
      {0x2000, "current"},
      {0x2100, "current, device input side"},
      {0x2200, "current inside the device"},
      {0x2300, "current, device output side"},
      {0x3000, "voltage"},
      {0x3100, "mains voltage"},
      {0x3200, "voltage inside the device"},
      {0x3300, "output voltage"},
      {0x4000, "temperature"},
      {0x4100, "ambient temperature"},
      {0x4200, "device temperature"},
      {0x5000, "device hardware"},
      {0x6000, "device software"},
      {0x6100, "internal software"},
      {0x6200, "user software"},
      {0x6300, "data set"},
      {0x7000, "additional modules"},
      {0x8000, "monitoring"},
      {0x8100, "communication"},
      {0x8110, "CAN overrun (objects lost)"},
      {0x8120, "CAN in error passive mode"},
      {0x8130, "life guard error or heartbeat error"},
      {0x8140, "recovered from bus off"},
      {0x8150, "CAN-ID collision"},
      {0x8200, "protocol error"},
      {0x8210, "PDO not processed due to length error"},
      {0x8220, "PDO length exceeded"},
      {0x8240, "unexpected SYNC data length"},
      {0x8250, "RPDO timeout"},
      {0x9000, "external error"},
      {0xF000, "additional functions"},
      {0xFF00, "device specific"},
  };
  for (const auto& [code, name] : table) EXPECT_EQ(emcy_code_name(code), name) << std::hex << code;
  EXPECT_EQ(emcy_code_name(0x2345), "current, device output side");  // falls in its class
  EXPECT_EQ(error_register_names(0), "none");
  EXPECT_EQ(error_register_names(0xBF),
            "generic, current, voltage, temperature, communication, device profile, manufacturer");
}

// ---- CiA 402 ----
using cia402::Command;
using cia402::State;

TEST(Cia402, StatuswordTableOfCia402) {
  // xxxx xxxx x0xx 0000 not ready; x1xx 0000 switch on disabled; x01x 0001
  // ready; x01x 0011 switched on; x01x 0111 enabled; x00x 0111 quick stop;
  // x0xx 1111 fault reaction; x0xx 1000 fault. Other bits must not matter.
  const std::pair<std::uint16_t, State> table[] = {
      {0x0000, State::kNotReadyToSwitchOn},  {0x0040, State::kSwitchOnDisabled},
      {0x0021, State::kReadyToSwitchOn},     {0x0023, State::kSwitchedOn},
      {0x0027, State::kOperationEnabled},    {0x0007, State::kQuickStopActive},
      {0x000F, State::kFaultReactionActive}, {0x0008, State::kFault},
  };
  for (const auto& [word, state] : table) {
    EXPECT_EQ(cia402::decode_statusword(word), state) << std::hex << word;
    EXPECT_EQ(cia402::decode_statusword(static_cast<std::uint16_t>(word | 0xFF90)), state)
        << std::hex << word << " with bits 4, 7-15";
    EXPECT_EQ(cia402::decode_statusword(cia402::statusword_bits(state)), state)
        << cia402::to_string(state);
  }
  EXPECT_EQ(cia402::decode_statusword(0x0637), State::kOperationEnabled);
}

TEST(Cia402, ControlwordsOfTheDeviceControlCommands) {
  EXPECT_EQ(cia402::controlword(Command::kShutdown), 0x06);
  EXPECT_EQ(cia402::controlword(Command::kSwitchOn), 0x07);
  EXPECT_EQ(cia402::controlword(Command::kEnableOperation), 0x0F);
  EXPECT_EQ(cia402::controlword(Command::kDisableOperation), 0x07);
  EXPECT_EQ(cia402::controlword(Command::kDisableVoltage), 0x00);
  EXPECT_EQ(cia402::controlword(Command::kQuickStop), 0x02);
  EXPECT_EQ(cia402::controlword(Command::kFaultReset), 0x80);
  // Decoding, with the don't-care bits of the table set.
  EXPECT_EQ(cia402::decode_controlword(0x0E, 0), Command::kShutdown);
  EXPECT_EQ(cia402::decode_controlword(0x07, 0), Command::kSwitchOn);
  EXPECT_EQ(cia402::decode_controlword(0x0F, 0), Command::kEnableOperation);
  EXPECT_EQ(cia402::decode_controlword(0x0D, 0), Command::kDisableVoltage);
  EXPECT_EQ(cia402::decode_controlword(0x0B, 0), Command::kQuickStop);
  EXPECT_EQ(cia402::decode_controlword(0x80, 0x06), Command::kFaultReset);
  EXPECT_NE(cia402::decode_controlword(0x80, 0x80), Command::kFaultReset);  // no edge
}

TEST(Cia402, EveryTransitionOfTheStateMachine) {
  struct T {
    int number;
    State from;
    Command command;
    State to;
  };
  const T table[] = {
      {2, State::kSwitchOnDisabled, Command::kShutdown, State::kReadyToSwitchOn},
      {3, State::kReadyToSwitchOn, Command::kSwitchOn, State::kSwitchedOn},
      {4, State::kSwitchedOn, Command::kEnableOperation, State::kOperationEnabled},
      {5, State::kOperationEnabled, Command::kDisableOperation, State::kSwitchedOn},
      {6, State::kSwitchedOn, Command::kShutdown, State::kReadyToSwitchOn},
      {7, State::kReadyToSwitchOn, Command::kDisableVoltage, State::kSwitchOnDisabled},
      {7, State::kReadyToSwitchOn, Command::kQuickStop, State::kSwitchOnDisabled},
      {8, State::kOperationEnabled, Command::kShutdown, State::kReadyToSwitchOn},
      {9, State::kOperationEnabled, Command::kDisableVoltage, State::kSwitchOnDisabled},
      {10, State::kSwitchedOn, Command::kDisableVoltage, State::kSwitchOnDisabled},
      {10, State::kSwitchedOn, Command::kQuickStop, State::kSwitchOnDisabled},
      {11, State::kOperationEnabled, Command::kQuickStop, State::kQuickStopActive},
      {12, State::kQuickStopActive, Command::kDisableVoltage, State::kSwitchOnDisabled},
      {15, State::kFault, Command::kFaultReset, State::kSwitchOnDisabled},
      {16, State::kQuickStopActive, Command::kEnableOperation, State::kOperationEnabled},
  };
  for (const auto& t : table)
    EXPECT_EQ(cia402::transition(t.from, t.command), t.to)
        << "transition " << t.number << " from " << cia402::to_string(t.from) << " on "
        << cia402::to_string(t.command);
  // Commands that do not apply leave the state alone; fault is left only by a reset.
  for (Command c : {Command::kShutdown, Command::kSwitchOn, Command::kEnableOperation,
                    Command::kDisableVoltage, Command::kQuickStop})
    EXPECT_EQ(cia402::transition(State::kFault, c), State::kFault);
  EXPECT_EQ(cia402::transition(State::kSwitchOnDisabled, Command::kEnableOperation),
            State::kSwitchOnDisabled);
}

TEST(Cia402, MasterSequenceEnablesWith06_07_0F) {
  cia402::DriveStateMachine drive;
  drive.reset();
  std::vector<std::uint16_t> sent;
  for (int i = 0; i < 5 && !drive.torque_enabled(); ++i) {
    const std::uint16_t cw = cia402::controlword(cia402::next_command(drive.state(), true));
    sent.push_back(cw);
    drive.on_controlword(cw);
  }
  EXPECT_EQ(sent, (std::vector<std::uint16_t>{0x06, 0x07, 0x0F}));
  EXPECT_TRUE(drive.torque_enabled());
  drive.on_controlword(cia402::controlword(cia402::next_command(drive.state(), false)));
  EXPECT_EQ(drive.state(), State::kReadyToSwitchOn);
  drive.fault();
  EXPECT_EQ(drive.on_controlword(0x0F), State::kFault);
  EXPECT_EQ(drive.on_controlword(0x80), State::kSwitchOnDisabled);
}

// ---- Drive file and bus load ----
TEST(DriveFile, DefaultMapFitsTheBudgetAt1MbitAndNotAt500k) {
  DriveFile d = load_drive_file(std::string(SERVO_CONFIG_DIR) + "/drives/sim_drive.yaml");
  EXPECT_EQ(d.node_id, 1);
  ASSERT_EQ(d.tpdos.size(), 3u);
  const BusLoad b = bus_load(d, 0.001);
  // SYNC 55 + RPDO1 (4 bytes) 95 + TPDO1 (6) 115 + TPDO2 (8) 135 + TPDO3 (8) 135.
  EXPECT_EQ(b.bits_per_cycle, 55 + 95 + 115 + 135 + 135);
  EXPECT_NEAR(b.heartbeat_bits_per_cycle, can::worst_case_frame_bits(1, false) / 10.0, 1e-9);
  EXPECT_NEAR(b.load, (535 + 6.5) / 1000.0, 1e-9);
  d.bitrate = 500000;
  EXPECT_GT(bus_load(d, 0.001).load, 0.8);
}

TEST(DriveFile, StrictParsingNamesFileKeyAndReason) {
  const std::string base =
      "node_id: 1\nbitrate_bps: 1000000\nencoder_counts_per_rev_motor: 4096\n"
      "encoder_counts_per_rev_load: 4096\ngear_ratio: 10\nrated_current_a: 1\n"
      "rated_torque_nm: 1\nmax_torque_per_mille: 1000\nheartbeat_producer_ms: 10\n"
      "heartbeat_consumer_ms: 50\n";
  const std::string maps =
      "rpdo: [{number: 1, objects: [controlword, target_torque]}]\n"
      "tpdo: [{number: 1, objects: [statusword, current_actual]},\n"
      "       {number: 2, objects: [position_actual, velocity_actual]},\n"
      "       {number: 3, objects: [load_position, load_velocity]}]\n";
  EXPECT_NO_THROW(parse_drive_file(base + maps, "ok.yaml"));
  auto refused = [&](const std::string& text, const std::string& needle) {
    try {
      parse_drive_file(text, "bad.yaml");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
    }
  };
  refused(base + maps + "typo_key: 1\n", "typo_key");
  refused("node_id: 200\n" + base.substr(base.find('\n') + 1) + maps, "node_id");
  refused(base + "rpdo: [{number: 1, objects: [controlword]}]\n" + maps.substr(maps.find("tpdo")),
          "target_torque");
  refused(base + maps.substr(0, maps.find("tpdo")) +
              "tpdo: [{number: 1, objects: [statusword, current_actual]}]\n",
          "position_actual");
  refused(base + maps.substr(0, maps.find("tpdo")) +
              "tpdo: [{number: 1, objects: [position_actual, velocity_actual, statusword]}]\n",
          "8 bytes");
  refused(base + "rpdo: [{number: 1, objects: [controlword, warp_drive]}]\n" +
              maps.substr(maps.find("tpdo")),
          "warp_drive");
}

}  // namespace
}  // namespace servo::canopen
