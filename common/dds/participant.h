#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "dds/discovery.h"
#include "dds/profile.h"
#include "dds/security.h"
#include "idl/pubsub_traits.h"

namespace servo::dds {

struct ParticipantOptions {
  // Announced to other participants; DiscoveryTracker waits on it.
  std::string name = "servo";
  // Beats $SERVO_DDS_DOMAIN, which beats the profile's <domainId>.
  std::optional<uint32_t> domain_id;
  // Empty: default_profile_path().
  std::string profile_file;
  std::string profile_name = kDefaultProfileName;
  // kLan accepts a profile reaching other hosts by unicast on its whitelisted
  // interfaces (see find_lan_violation).
  Network network = Network::kLoopback;
  // DDS Security on when set: verified before anything is created.
  std::optional<SecurityFiles> security;
};

// A DomainParticipant created only from a verified local-only profile, with
// one Publisher and one Subscriber. Writers and readers made on it must be
// destroyed before it.
class Participant {
 public:
  // Throws ProfileError (nothing created) or DdsError.
  explicit Participant(const ParticipantOptions& options = {});
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  const std::string& name() const { return name_; }
  uint32_t domain_id() const { return domain_id_; }
  const std::string& profile_file() const { return profile_file_; }
  Network network() const { return network_; }

  DiscoveryTracker& discovery() { return discovery_; }
  eprosima::fastdds::dds::DomainParticipant& native() { return *participant_; }
  eprosima::fastdds::dds::Publisher& publisher() { return *publisher_; }
  eprosima::fastdds::dds::Subscriber& subscriber() { return *subscriber_; }

  // The topic topic_name carrying T, created (and T registered) on first use.
  // Throws DdsError when the topic already exists with another type.
  template <class T>
  eprosima::fastdds::dds::Topic& topic(const std::string& topic_name) {
    return topic_for(topic_name,
                     eprosima::fastdds::dds::TypeSupport(new servo::idl::PubSubTypeOf_t<T>()));
  }

  // Bookkeeping for Writer/Reader, to report endpoints outliving the participant.
  void add_endpoint() { ++live_endpoints_; }
  void remove_endpoint() { --live_endpoints_; }

 private:
  eprosima::fastdds::dds::Topic& topic_for(const std::string& topic_name,
                                           eprosima::fastdds::dds::TypeSupport type);
  void destroy();

  std::string name_;
  std::string profile_file_;
  uint32_t domain_id_ = 0;
  Network network_ = Network::kLoopback;
  int32_t participant_id_ = -1;
  // Declared before participant_: it must outlive the participant it listens to.
  DiscoveryTracker discovery_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex topics_mutex_;
  std::atomic<int> live_endpoints_{0};
};

}  // namespace servo::dds
