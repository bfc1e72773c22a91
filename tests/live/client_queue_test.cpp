#include "live/client_queue.h"

#include <gtest/gtest.h>

#include <cstring>

#include "live/foxglove_protocol.h"

namespace servo::live {
namespace {

LiveChannel channel(std::uint32_t id, const char* topic) {
  LiveChannel c;
  c.id = id;
  c.topic = topic;
  c.schema_name = "servo::X";
  c.policy = queue_policy_for(topic);
  return c;
}

std::uint32_t subscription_of(const std::vector<std::uint8_t>& frame) {
  std::uint32_t id = 0;
  for (int i = 0; i < 4; ++i) id |= static_cast<std::uint32_t>(frame[1 + i]) << (8 * i);
  return id;
}

std::uint64_t time_of(const std::vector<std::uint8_t>& frame) {
  std::uint64_t t = 0;
  for (int i = 0; i < 8; ++i) t |= static_cast<std::uint64_t>(frame[5 + i]) << (8 * i);
  return t;
}

void push(ClientQueue& q, const LiveChannel& c, std::uint64_t t) {
  const std::uint8_t payload[4] = {0, 1, 0, 0};
  q.push(c, t, payload, sizeof(payload));
}

TEST(QueuePolicy, StateTopicsKeepTheLatestAndStreamsDropTheOldest) {
  EXPECT_EQ(queue_policy_for("servo/supervisor/status"), QueuePolicy::kKeepLatest);
  EXPECT_EQ(queue_policy_for("servo/service/status"), QueuePolicy::kKeepLatest);
  EXPECT_EQ(queue_policy_for("servo/operator/command"), QueuePolicy::kKeepLatest);
  EXPECT_EQ(queue_policy_for("servo/rig/state"), QueuePolicy::kDropOldest);
  EXPECT_EQ(queue_policy_for("servo/controller/pid/output"), QueuePolicy::kDropOldest);
}

TEST(ClientQueue, UnsubscribedChannelsQueueNothing) {
  ClientQueue q(4);
  const LiveChannel rig = channel(1, "servo/rig/state");
  push(q, rig, 1);
  std::vector<std::uint8_t> frame;
  EXPECT_FALSE(q.pop(frame));
  EXPECT_EQ(q.total_drops(), 0u);
}

TEST(ClientQueue, AStreamDropsItsOldestAndCountsThem) {
  ClientQueue q(3);
  const LiveChannel rig = channel(1, "servo/rig/state");
  ASSERT_EQ(q.subscribe(7, rig), "");
  for (std::uint64_t t = 1; t <= 5; ++t) push(q, rig, t);
  EXPECT_EQ(q.queued_frames(), 3u);
  EXPECT_EQ(q.drops().at(1), 2u);
  std::vector<std::uint8_t> frame;
  for (std::uint64_t t = 3; t <= 5; ++t) {
    ASSERT_TRUE(q.pop(frame));
    EXPECT_EQ(frame[0], kMessageDataOpcode);
    EXPECT_EQ(subscription_of(frame), 7u);
    EXPECT_EQ(time_of(frame), t);
  }
  EXPECT_FALSE(q.pop(frame));
}

// foxglove_bridge's #174: a 1 kHz stream filling the link must not cost a state topic its newest
// sample.
TEST(ClientQueue, AFullStreamNeverPushesOutTheNewestState) {
  ClientQueue q(2);
  const LiveChannel rig = channel(1, "servo/rig/state");
  const LiveChannel status = channel(2, "servo/supervisor/status");
  ASSERT_EQ(q.subscribe(10, rig), "");
  ASSERT_EQ(q.subscribe(11, status), "");
  push(q, status, 100);
  push(q, status, 200);  // replaces 100: keep-latest, superseded and not lost
  for (std::uint64_t t = 1; t <= 1000; ++t) push(q, rig, t);
  EXPECT_EQ(q.drops().count(2), 0u);
  EXPECT_EQ(q.superseded(), 1u);
  EXPECT_EQ(q.drops().at(1), 998u);
  std::vector<std::uint8_t> frame;
  bool saw_status = false;
  while (q.pop(frame)) {
    if (subscription_of(frame) == 11) {
      saw_status = true;
      EXPECT_EQ(time_of(frame), 200u);
    }
  }
  EXPECT_TRUE(saw_status);
}

TEST(ClientQueue, PopTakesTheSubscriptionsInTurnAndTheClockFirst) {
  ClientQueue q(10);
  const LiveChannel a = channel(1, "servo/rig/state");
  const LiveChannel b = channel(2, "servo/reference");
  ASSERT_EQ(q.subscribe(1, a), "");
  ASSERT_EQ(q.subscribe(2, b), "");
  for (std::uint64_t t = 1; t <= 3; ++t) push(q, a, t);
  push(q, b, 9);
  q.push_time(5);
  q.push_time(6);  // only the newest clock waits
  std::vector<std::uint8_t> frame;
  ASSERT_TRUE(q.pop(frame));
  ASSERT_EQ(frame.size(), kTimeFrameSize);
  EXPECT_EQ(frame[0], kTimeOpcode);
  std::uint64_t t = 0;
  for (int i = 0; i < 8; ++i) t |= static_cast<std::uint64_t>(frame[1 + i]) << (8 * i);
  EXPECT_EQ(t, 6u);
  std::vector<std::uint32_t> order;
  while (q.pop(frame)) order.push_back(subscription_of(frame));
  EXPECT_EQ(order, (std::vector<std::uint32_t>{1, 2, 1, 1}));
}

TEST(ClientQueue, RefusesDuplicatesAndForgetsWhatItUnsubscribes) {
  ClientQueue q(4);
  const LiveChannel a = channel(1, "servo/rig/state");
  const LiveChannel b = channel(2, "servo/reference");
  ASSERT_EQ(q.subscribe(1, a), "");
  EXPECT_NE(q.subscribe(1, b), "");  // id in use
  EXPECT_NE(q.subscribe(2, a), "");  // channel already subscribed
  push(q, a, 1);
  EXPECT_TRUE(q.subscribed(1));
  EXPECT_EQ(q.unsubscribe(1), "");
  EXPECT_FALSE(q.subscribed(1));
  EXPECT_NE(q.unsubscribe(1), "");
  std::vector<std::uint8_t> frame;
  EXPECT_FALSE(q.pop(frame));
  push(q, a, 2);
  EXPECT_FALSE(q.pop(frame));
}

TEST(ClientQueue, MemoryStaysBoundedWhileTheClientNeverReads) {
  ClientQueue q(100);
  const LiveChannel a = channel(1, "servo/rig/state");
  const LiveChannel b = channel(2, "servo/supervisor/status");
  ASSERT_EQ(q.subscribe(1, a), "");
  ASSERT_EQ(q.subscribe(2, b), "");
  for (std::uint64_t t = 1; t <= 100000; ++t) {
    push(q, a, t);
    push(q, b, t);
  }
  EXPECT_EQ(q.queued_frames(), 101u);
  EXPECT_EQ(q.queued_bytes(), 101u * (kMessageDataHeaderSize + 4));
  EXPECT_EQ(q.total_drops(), 100000u - 100u);
  EXPECT_EQ(q.superseded(), 100000u - 1u);
}

TEST(ClientQueue, RefusesAZeroDepth) { EXPECT_THROW(ClientQueue(0), std::invalid_argument); }

}  // namespace
}  // namespace servo::live
