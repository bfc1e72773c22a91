#include "dds/reader.h"

#include <fastdds/rtps/common/LocatorList.hpp>

#include <spdlog/spdlog.h>

#include <sstream>

#include "dds/errors.h"
#include "dds/locality.h"

namespace servo::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

ReaderEndpoint::ReaderEndpoint(Participant& participant, fdds::Topic& topic, const EndpointQos& qos)
    : participant_(participant) {
  reader_ = participant.subscriber().create_datareader(
      &topic, make_reader_qos(qos), this,
      fdds::StatusMask::data_available() << fdds::StatusMask::subscription_matched());
  if (reader_ == nullptr) {
    throw DdsError("DDS reader on '" + topic.get_name() + "' could not be created");
  }
  // The profile may leave the default unicast list to Fast DDS: check what it made.
  eprosima::fastdds::rtps::LocatorList locators;
  reader_->get_listening_locators(locators);
  if (auto offending = find_nonlocal_locator(locators, "listening locators", participant.network());
      !offending.empty()) {
    participant.subscriber().delete_datareader(reader_);
    throw DdsError("DDS reader on '" + topic.get_name() + "' refused: " + offending);
  }
  {
    std::ostringstream where;
    for (const auto& l : locators) where << ' ' << l;
    spdlog::debug("DDS reader on '{}' listens on{}", topic.get_name(), where.str());
  }
  participant_.add_endpoint();
}

ReaderEndpoint::~ReaderEndpoint() {
  reader_->set_listener(nullptr);
  participant_.subscriber().delete_datareader(reader_);
  participant_.remove_endpoint();
}

bool ReaderEndpoint::take(void* sample) {
  // Skip dispose/unregister notifications: they carry no data.
  while (reader_->take_next_sample(sample, &info_) == ReturnCode_t::RETCODE_OK) {
    if (info_.valid_data) {
      if (last_writer_.isDefined() && !(info_.publication_handle == last_writer_))
        ++writer_changes_;
      last_writer_ = info_.publication_handle;
      return true;
    }
  }
  return false;
}

bool ReaderEndpoint::take_latest(void* sample) {
  bool any = false;
  while (take(sample)) {
    any = true;
  }
  return any;
}

bool ReaderEndpoint::wait_take(void* sample, std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    uint64_t seen;
    {
      std::lock_guard lock(mutex_);
      seen = arrivals_;
    }
    if (take(sample)) {
      return true;
    }
    std::unique_lock lock(mutex_);
    if (!changed_.wait_until(lock, deadline, [&] { return arrivals_ != seen; })) {
      lock.unlock();
      return take(sample);
    }
  }
}

int32_t ReaderEndpoint::matched_writers() const {
  std::lock_guard lock(mutex_);
  return matched_;
}

bool ReaderEndpoint::wait_for_matched(int32_t count, std::chrono::nanoseconds timeout) const {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, timeout, [&] { return matched_ >= count; });
}

void ReaderEndpoint::on_data_available(fdds::DataReader* /*reader*/) {
  {
    std::lock_guard lock(mutex_);
    ++arrivals_;
  }
  changed_.notify_all();
}

void ReaderEndpoint::on_subscription_matched(fdds::DataReader* /*reader*/,
                                             const fdds::SubscriptionMatchedStatus& info) {
  {
    std::lock_guard lock(mutex_);
    matched_ = info.current_count;
  }
  changed_.notify_all();
}

}  // namespace servo::dds
