#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "dds/participant.h"
#include "dds/qos.h"

namespace servo::dds {

// The type-independent part of Reader<T>: creation with explicit QoS, the
// locality check of its listening locators, take into caller-owned samples
// and a bounded wait for data or writers.
class ReaderEndpoint : private eprosima::fastdds::dds::DataReaderListener {
 public:
  // Throws DdsError.
  ReaderEndpoint(Participant& participant, eprosima::fastdds::dds::Topic& topic,
                 const EndpointQos& qos);
  ~ReaderEndpoint() override;
  ReaderEndpoint(const ReaderEndpoint&) = delete;
  ReaderEndpoint& operator=(const ReaderEndpoint&) = delete;

  // Takes the oldest unread sample into sample; false when there is none.
  bool take(void* sample);
  // Takes every unread sample, leaving the newest in sample.
  bool take_latest(void* sample);
  // take(), waiting up to timeout for a sample to arrive.
  bool wait_take(void* sample, std::chrono::nanoseconds timeout);

  int32_t matched_writers() const;
  bool wait_for_matched(int32_t count, std::chrono::nanoseconds timeout) const;
  // How often a taken sample came from another writer than the one taken
  // before it: its publisher was replaced (a restarted process). For the
  // thread that takes.
  uint64_t writer_changes() const { return writer_changes_; }
  eprosima::fastdds::dds::DataReader& native() { return *reader_; }

 private:
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
  void on_subscription_matched(
      eprosima::fastdds::dds::DataReader* reader,
      const eprosima::fastdds::dds::SubscriptionMatchedStatus& info) override;

  Participant& participant_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  // Preallocated: a take allocates nothing here.
  eprosima::fastdds::dds::SampleInfo info_;
  eprosima::fastrtps::rtps::InstanceHandle_t last_writer_;  // of the last taken sample
  uint64_t writer_changes_ = 0;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  // Counts arrivals so a waiter cannot miss one between its take and its wait.
  uint64_t arrivals_ = 0;
  int32_t matched_ = 0;
};

// Receives T (a type generated from idl/) from one topic into caller-owned,
// preallocated samples.
//   servo::dds::Reader<servo::RigState> rig(participant, servo::dds::topics::kRigState);
//   servo::RigState state;
//   if (rig.wait_take(state, 2ms)) { ... }
template <class T>
class Reader {
 public:
  Reader(Participant& participant, const std::string& topic_name, const EndpointQos& qos = {})
      : endpoint_(participant, participant.topic<T>(topic_name), qos) {}

  bool take(T& out) { return endpoint_.take(&out); }
  bool take_latest(T& out) { return endpoint_.take_latest(&out); }
  bool wait_take(T& out, std::chrono::nanoseconds timeout) {
    return endpoint_.wait_take(&out, timeout);
  }

  int32_t matched_writers() const { return endpoint_.matched_writers(); }
  uint64_t writer_changes() const { return endpoint_.writer_changes(); }
  bool wait_for_matched(int32_t count, std::chrono::nanoseconds timeout) const {
    return endpoint_.wait_for_matched(count, timeout);
  }
  eprosima::fastdds::dds::DataReader& native() { return endpoint_.native(); }

 private:
  ReaderEndpoint endpoint_;
};

}  // namespace servo::dds
