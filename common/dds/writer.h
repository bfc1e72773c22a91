#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>

#include "dds/participant.h"
#include "dds/qos.h"

namespace servo::dds {

// The type-independent part of Writer<T>: creation with explicit QoS, the
// locality check of its sending locators, and reader matching.
class WriterEndpoint : private eprosima::fastdds::dds::DataWriterListener {
 public:
  // Throws DdsError.
  WriterEndpoint(Participant& participant, eprosima::fastdds::dds::Topic& topic,
                 const EndpointQos& qos);
  ~WriterEndpoint() override;
  WriterEndpoint(const WriterEndpoint&) = delete;
  WriterEndpoint& operator=(const WriterEndpoint&) = delete;

  bool write(void* sample) { return writer_->write(sample); }
  int32_t matched_readers() const;
  // True once at least count readers are matched, false at timeout. A
  // remote reader may not have matched this writer yet, and a volatile reader
  // drops what arrives before it has: when the first sample matters, wait for
  // a reply (a handshake), not only for this.
  bool wait_for_matched(int32_t count, std::chrono::nanoseconds timeout) const;
  // True once every matched reliable reader acknowledged every sample
  // written, false at timeout.
  bool wait_acknowledged(std::chrono::nanoseconds timeout);
  eprosima::fastdds::dds::DataWriter& native() { return *writer_; }

 private:
  void on_publication_matched(
      eprosima::fastdds::dds::DataWriter* writer,
      const eprosima::fastdds::dds::PublicationMatchedStatus& info) override;

  Participant& participant_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  mutable std::mutex mutex_;
  mutable std::condition_variable matched_changed_;
  int32_t matched_ = 0;
};

// Publishes T (a type generated from idl/) on one topic.
//   servo::dds::Writer<servo::DriveCommand> commands(participant,
//   servo::dds::topics::kDriveCommand); commands.write(command);
template <class T>
class Writer {
 public:
  Writer(Participant& participant, const std::string& topic_name, const EndpointQos& qos = {})
      : endpoint_(participant, participant.topic<T>(topic_name), qos) {}

  // False when DDS refused the sample (e.g. a string over its bound).
  bool write(const T& sample) { return endpoint_.write(const_cast<T*>(&sample)); }

  int32_t matched_readers() const { return endpoint_.matched_readers(); }
  bool wait_for_matched(int32_t count, std::chrono::nanoseconds timeout) const {
    return endpoint_.wait_for_matched(count, timeout);
  }
  bool wait_acknowledged(std::chrono::nanoseconds timeout) {
    return endpoint_.wait_acknowledged(timeout);
  }
  eprosima::fastdds::dds::DataWriter& native() { return endpoint_.native(); }

 private:
  WriterEndpoint endpoint_;
};

}  // namespace servo::dds
