#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <fastdds/dds/log/Log.hpp>

#include "dds/errors.h"
#include "dds/participant.h"
#include "dds/reader.h"
#include "dds/topics.h"
#include "dds/writer.h"
#include "idl/ReferencePubSubTypes.h"
#include "idl/RigStatePubSubTypes.h"
#include "test_support.h"

namespace servo::dds {
namespace {

using namespace std::chrono_literals;
using testing::kDiscoveryTimeout;
using testing::options_for;

RigState rig_state(uint64_t cycle) {
  RigState state;
  state.cycle(cycle);
  state.time_s(static_cast<double>(cycle) * 1e-3);
  state.motor_position(0.25 * static_cast<double>(cycle));
  state.motor_speed(-1.5);
  state.load_position(3.0);
  state.load_speed(4.0);
  state.measured_current(0.125);
  state.truth_valid(cycle % 2 == 0);
  state.true_disturbance_torque(0.5);
  state.true_lumped_disturbance(-0.75);
  state.rejected_commands(static_cast<uint32_t>(cycle * 3));
  return state;
}

TEST(Exchange, WriterAndReaderExchangeRigState) {  // domain 110
  Participant writer_side(options_for(110, "writer_side"));
  Participant reader_side(options_for(110, "reader_side"));
  EndpointQos qos;
  qos.depth = 16;
  Writer<RigState> writer(writer_side, topics::kRigState, qos);
  Reader<RigState> reader(reader_side, topics::kRigState, qos);
  ASSERT_TRUE(writer.wait_for_matched(1, kDiscoveryTimeout));
  ASSERT_TRUE(reader.wait_for_matched(1, kDiscoveryTimeout));

  for (uint64_t cycle = 1; cycle <= 10; ++cycle) {
    ASSERT_TRUE(writer.write(rig_state(cycle)));
  }
  RigState received;
  for (uint64_t cycle = 1; cycle <= 10; ++cycle) {
    ASSERT_TRUE(reader.wait_take(received, 5s)) << "cycle " << cycle;
    EXPECT_EQ(received, rig_state(cycle));
  }
  EXPECT_FALSE(reader.take(received));
}

TEST(Exchange, WaitTakeReturnsFalseAtTimeout) {  // domain 111
  Participant participant(options_for(111, "lonely"));
  Reader<Reference> reader(participant, topics::kReference);
  Reference sample;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(reader.wait_take(sample, 50ms));
  EXPECT_GE(std::chrono::steady_clock::now() - start, 50ms);
}

TEST(Exchange, TakeLatestKeepsNewestAndDrains) {  // domain 112
  Participant participant(options_for(112, "latest"));
  EndpointQos qos;
  qos.depth = 8;
  Writer<RigState> writer(participant, topics::kRigState, qos);
  Reader<RigState> reader(participant, topics::kRigState, qos);
  ASSERT_TRUE(writer.wait_for_matched(1, kDiscoveryTimeout));
  for (uint64_t cycle = 1; cycle <= 5; ++cycle) {
    ASSERT_TRUE(writer.write(rig_state(cycle)));
  }
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (reader.native().get_unread_count() < 5 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(1ms);
  }
  RigState latest;
  ASSERT_TRUE(reader.take_latest(latest));
  EXPECT_EQ(latest.cycle(), 5u);
  EXPECT_FALSE(reader.take(latest));
}

// The supervisor tells a restarted controller from one that was only late
// by the writer of its outputs: a new process is a new writer (its PID is in
// the GUID prefix). In one process a participant created after another was
// deleted may reuse its GUID, so the second one here is created first.
TEST(Exchange, ASampleFromAReplacedWriterIsCounted) {  // domain 119
  Participant reader_side(options_for(119, "reader_side"));
  EndpointQos qos;
  qos.depth = 16;
  Reader<RigState> reader(reader_side, topics::kRigState, qos);
  RigState received;
  auto first = std::make_unique<Participant>(options_for(119, "first_process"));
  auto first_writer = std::make_unique<Writer<RigState>>(*first, topics::kRigState, qos);
  ASSERT_TRUE(first_writer->wait_for_matched(1, kDiscoveryTimeout));
  ASSERT_TRUE(reader.wait_for_matched(1, kDiscoveryTimeout));
  for (uint64_t cycle = 1; cycle <= 3; ++cycle) ASSERT_TRUE(first_writer->write(rig_state(cycle)));
  for (uint64_t cycle = 1; cycle <= 3; ++cycle) ASSERT_TRUE(reader.wait_take(received, 5s));
  EXPECT_EQ(reader.writer_changes(), 0u);

  Participant second(options_for(119, "second_process"));
  first_writer.reset();
  first.reset();
  Writer<RigState> writer(second, topics::kRigState, qos);
  ASSERT_TRUE(writer.wait_for_matched(1, kDiscoveryTimeout));
  for (uint64_t cycle = 4; cycle <= 5; ++cycle) ASSERT_TRUE(writer.write(rig_state(cycle)));
  for (uint64_t cycle = 4; cycle <= 5; ++cycle) {
    ASSERT_TRUE(reader.wait_take(received, 5s)) << "cycle " << cycle;
    EXPECT_EQ(received.cycle(), cycle);
    EXPECT_EQ(reader.writer_changes(), 1u) << "cycle " << cycle;
  }
}

TEST(Exchange, KeepLastDepthOneDeliversNewest) {  // domain 113
  Participant participant(options_for(113, "depth_one"));
  Writer<RigState> writer(participant, topics::kRigState);
  Reader<RigState> reader(participant, topics::kRigState);
  ASSERT_TRUE(writer.wait_for_matched(1, kDiscoveryTimeout));
  for (uint64_t cycle = 1; cycle <= 5; ++cycle) {
    ASSERT_TRUE(writer.write(rig_state(cycle)));
  }
  RigState sample;
  uint64_t last = 0;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (last != 5 && std::chrono::steady_clock::now() < deadline) {
    if (reader.wait_take(sample, 100ms)) {
      EXPECT_GT(sample.cycle(), last);
      last = sample.cycle();
    }
  }
  EXPECT_EQ(last, 5u);
}

TEST(Exchange, TopicWithAnotherTypeIsRefused) {  // domain 114
  Participant participant(options_for(114, "mismatch"));
  Writer<RigState> writer(participant, "test/shared_name");
  EXPECT_THROW(Reader<Reference>(participant, "test/shared_name"), DdsError);
}

TEST(Discovery, SixParticipantsAllFindEachOther) {  // domain 115
  // Fast DDS's default maxInitialPeersRange (4) would leave the fifth unseen.
  std::vector<std::unique_ptr<Participant>> participants;
  for (int i = 0; i < 6; ++i) {
    participants.push_back(
        std::make_unique<Participant>(options_for(115, "member_" + std::to_string(i))));
  }
  for (auto& participant : participants) {
    EXPECT_TRUE(participant->discovery().wait_for_participant_count(5, kDiscoveryTimeout))
        << participant->name() << " saw " << participant->discovery().participant_count();
  }
  std::vector<std::string> missing;
  EXPECT_TRUE(participants[0]->discovery().wait_for_participants(
      {"member_1", "member_2", "member_3", "member_4", "member_5"}, kDiscoveryTimeout, &missing));
  EXPECT_TRUE(missing.empty());
}

TEST(Discovery, ParticipantsCreatedLateInALongProcessAreStillFound) {  // domain 117
  // Initial peers cover participant ids 0-31 only; ids must be reused, not
  // grow with every participant this process ever made.
  for (int i = 0; i < 40; ++i) {
    Participant transient(options_for(117, "transient"));
  }
  Participant first(options_for(117, "late_first"));
  Participant second(options_for(117, "late_second"));
  EXPECT_TRUE(first.discovery().wait_for_participants({"late_second"}, kDiscoveryTimeout));
  EXPECT_TRUE(second.discovery().wait_for_participants({"late_first"}, kDiscoveryTimeout));
}

TEST(Discovery, WaitReportsMissingNames) {  // domain 116
  Participant first(options_for(116, "first"));
  Participant second(options_for(116, "second"));
  std::vector<std::string> missing;
  EXPECT_TRUE(first.discovery().wait_for_participants({"second"}, kDiscoveryTimeout, &missing));
  EXPECT_FALSE(first.discovery().wait_for_participants({"second", "absent"}, 200ms, &missing));
  EXPECT_EQ(missing, std::vector<std::string>{"absent"});
}

// Tools print their answers on stdout; Fast DDS's own errors must not land
// in the middle of them.
TEST(Participant, FastDdsErrorsGoToStderrNotStdout) {  // domain 118
  Participant participant(options_for(118, "logger"));
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  EPROSIMA_LOG_ERROR(SERVO_TEST, "marker-of-a-fast-dds-error");
  eprosima::fastdds::dds::Log::Flush();
  const std::string out = ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(out.find("marker-of-a-fast-dds-error"), std::string::npos) << out;
  EXPECT_NE(err.find("marker-of-a-fast-dds-error"), std::string::npos) << err;
}

}  // namespace
}  // namespace servo::dds
