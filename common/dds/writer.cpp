#include "dds/writer.h"

#include <fastdds/rtps/common/LocatorList.hpp>

#include "dds/errors.h"
#include "dds/locality.h"

namespace servo::dds {

namespace fdds = eprosima::fastdds::dds;

WriterEndpoint::WriterEndpoint(Participant& participant, fdds::Topic& topic, const EndpointQos& qos)
    : participant_(participant) {
  writer_ = participant.publisher().create_datawriter(&topic, make_writer_qos(qos), this,
                                                      fdds::StatusMask::publication_matched());
  if (writer_ == nullptr) {
    throw DdsError("DDS writer on '" + topic.get_name() + "' could not be created");
  }
  eprosima::fastdds::rtps::LocatorList locators;
  writer_->get_sending_locators(locators);
  if (auto offending = find_nonlocal_locator(locators, "sending locators", participant.network());
      !offending.empty()) {
    participant.publisher().delete_datawriter(writer_);
    throw DdsError("DDS writer on '" + topic.get_name() + "' refused: " + offending);
  }
  participant_.add_endpoint();
}

WriterEndpoint::~WriterEndpoint() {
  writer_->set_listener(nullptr);
  participant_.publisher().delete_datawriter(writer_);
  participant_.remove_endpoint();
}

int32_t WriterEndpoint::matched_readers() const {
  std::lock_guard lock(mutex_);
  return matched_;
}

bool WriterEndpoint::wait_for_matched(int32_t count, std::chrono::nanoseconds timeout) const {
  std::unique_lock lock(mutex_);
  return matched_changed_.wait_for(lock, timeout, [&] { return matched_ >= count; });
}

bool WriterEndpoint::wait_acknowledged(std::chrono::nanoseconds timeout) {
  return writer_->wait_for_acknowledgments(to_dds_duration(timeout)) ==
         eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
}

void WriterEndpoint::on_publication_matched(fdds::DataWriter* /*writer*/,
                                            const fdds::PublicationMatchedStatus& info) {
  {
    std::lock_guard lock(mutex_);
    matched_ = info.current_count;
  }
  matched_changed_.notify_all();
}

}  // namespace servo::dds
