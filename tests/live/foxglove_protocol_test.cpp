#include "live/foxglove_protocol.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace servo::live {
namespace {

using nlohmann::json;

TEST(FoxgloveProtocol, ServerInfoOffersTheClockOnly) {
  const json info = json::parse(server_info_json("servo-foxglove", "42"));
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_EQ(info["capabilities"], json::array({"time"}));
  EXPECT_EQ(info["supportedEncodings"], json::array());
  EXPECT_EQ(info["sessionId"], "42");
}

TEST(FoxgloveProtocol, AdvertiseCarriesCdrAndTheIdlText) {
  LiveChannel c;
  c.id = 3;
  c.topic = "servo/rig/state";
  c.schema_name = "servo::RigState";
  c.schema_text = "module servo { struct RigState { double t; }; };";
  const json a = json::parse(advertise_json({c}));
  EXPECT_EQ(a["op"], "advertise");
  ASSERT_EQ(a["channels"].size(), 1u);
  const json& ch = a["channels"][0];
  EXPECT_EQ(ch["id"], 3);
  EXPECT_EQ(ch["topic"], "servo/rig/state");
  EXPECT_EQ(ch["encoding"], "cdr");
  EXPECT_EQ(ch["schemaName"], "servo::RigState");
  EXPECT_EQ(ch["schemaEncoding"], "omgidl");
  EXPECT_EQ(ch["schema"], c.schema_text);
}

TEST(FoxgloveProtocol, MessageDataIsOpcodeSubscriptionTimeAndPayloadLittleEndian) {
  const std::uint8_t payload[] = {0x00, 0x01, 0x00, 0x00, 0xAB};
  std::vector<std::uint8_t> frame;
  message_data_frame(0x04030201u, 0x0807060504030201ull, payload, sizeof(payload), frame);
  const std::vector<std::uint8_t> expected = {0x01, 0x01, 0x02, 0x03, 0x04, 0x01, 0x02, 0x03, 0x04,
                                              0x05, 0x06, 0x07, 0x08, 0x00, 0x01, 0x00, 0x00, 0xAB};
  EXPECT_EQ(frame, expected);
  time_frame(0x0102030405060708ull, frame);
  EXPECT_EQ(frame,
            (std::vector<std::uint8_t>{0x02, 0x08, 0x07, 0x06, 0x05, 0x04, 0x03, 0x02, 0x01}));
}

TEST(FoxgloveProtocol, ParsesSubscribeAndUnsubscribe) {
  const ClientMessage s = parse_client_message(
      R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":3},{"id":9,"channelId":1}]})");
  ASSERT_EQ(s.kind, ClientMessage::Kind::kSubscribe);
  ASSERT_EQ(s.subscriptions.size(), 2u);
  EXPECT_EQ(s.subscriptions[0].id, 0u);
  EXPECT_EQ(s.subscriptions[0].channel_id, 3u);
  EXPECT_EQ(s.subscriptions[1].id, 9u);
  const ClientMessage u = parse_client_message(R"({"op":"unsubscribe","subscriptionIds":[9]})");
  ASSERT_EQ(u.kind, ClientMessage::Kind::kUnsubscribe);
  EXPECT_EQ(u.subscription_ids, (std::vector<std::uint32_t>{9}));
}

TEST(FoxgloveProtocol, RefusesWhatItDoesNotOfferWithAReason) {
  const char* bad[] = {
      "{not json",
      "[1,2]",
      R"({"subscriptions":[]})",
      R"({"op":"subscribe"})",
      R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1}]})",
      R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":"1"}]})",
      R"({"op":"subscribe","subscriptions":[{"id":4294967296,"channelId":1}]})",
      R"({"op":"unsubscribe","subscriptionIds":[1.5]})",
      R"({"op":"advertise","channels":[]})",
      R"({"op":"publish"})",
      R"({"op":"callService"})",
      R"({"op":"setParameters","parameters":[]})",
  };
  for (const char* text : bad) {
    const ClientMessage m = parse_client_message(text);
    EXPECT_EQ(m.kind, ClientMessage::Kind::kInvalid) << text;
    EXPECT_FALSE(m.error.empty()) << text;
  }
  EXPECT_EQ(parse_client_message("{not json").error, "malformed JSON");
  EXPECT_NE(parse_client_message(R"({"op":"advertise"})").error.find("read-only"),
            std::string::npos);
}

}  // namespace
}  // namespace servo::live
