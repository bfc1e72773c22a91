#include "dds/participant.h"

#include <algorithm>
#include <memory>
#include <set>

#include <spdlog/spdlog.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>

#include "dds/domain.h"
#include "dds/errors.h"
#include "dds/locality.h"
#include "dds/shm_cleanup.h"

namespace servo::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

// Fast DDS 2.9 gives each new participant of a process a higher id than the
// last, never reusing one, while peers probe only ids below
// maxInitialPeersRange: a long-lived process (or a test binary) would soon
// create participants nobody discovers. So ids are handed out here, smallest
// free first, and returned when the participant goes.
std::mutex g_ids_mutex;
std::set<int32_t> g_ids_in_use;

// Above this, a participant's well-known ports would enter the next domain's.
constexpr uint32_t kParticipantIdsInADomain = 120;

// Ids peers will probe: the smallest maxInitialPeersRange of the transports.
int32_t probed_participant_ids(const fdds::DomainParticipantQos& qos) {
  uint32_t range = kParticipantIdsInADomain;
  for (const auto& transport : qos.transport().user_transports) {
    range = std::min(range, transport->max_initial_peers_range());
  }
  return static_cast<int32_t>(range);
}

int32_t reserve_participant_id(int32_t probed) {
  std::lock_guard lock(g_ids_mutex);
  for (int32_t id = 0; id < probed; ++id) {
    if (g_ids_in_use.insert(id).second) {
      return id;
    }
  }
  return -1;
}

void release_participant_id(int32_t id) {
  std::lock_guard lock(g_ids_mutex);
  g_ids_in_use.erase(id);
}

// Debian's Fast DDS logs its warnings and errors to stdout, from its own
// thread, in the middle of whatever a tool prints there (servoctl's answers,
// a probe's key=value lines). They belong on stderr.
void route_fastdds_log_to_stderr() {
  static std::once_flag routed;
  std::call_once(routed, [] {
    fdds::Log::ClearConsumers();
    fdds::Log::RegisterConsumer(std::make_unique<fdds::StdoutErrConsumer>());
  });
}

}  // namespace

Participant::Participant(const ParticipantOptions& options)
    : name_(options.name),
      profile_file_(options.profile_file.empty() ? default_profile_path() : options.profile_file),
      network_(options.network) {
  discovery_.set_network(network_);
  route_fastdds_log_to_stderr();
  // Everything that can refuse does so before a participant exists.
  if (options.security) {
    verify_security_files(*options.security);
  }
  ParticipantProfile profile =
      load_participant_profile(profile_file_, options.profile_name, options.network);
  domain_id_ = resolve_domain_id(options.domain_id, profile.domain_id);
  if (auto violation = find_environment_violation(); !violation.empty()) {
    throw DdsError("DDS participant '" + name_ + "' refused: " + violation);
  }
  profile.qos.name(name_);
  if (options.security) {
    apply_security(*options.security, profile.qos);
  }

  const int32_t probed = probed_participant_ids(profile.qos);
  participant_id_ = reserve_participant_id(probed);
  if (participant_id_ < 0) {
    throw DdsError("DDS participant '" + name_ + "': this process already has " +
                   std::to_string(probed) + " participants, as many as peers probe for");
  }
  profile.qos.wire_protocol().participant_id = participant_id_;

  // Stale shared memory is not cleaned here: done by every participant at
  // its start, it broke the shared-memory transport of the peers starting
  // beside it (a 6 s real-time run: 1297-3622 late commands with it, 1-3
  // without; cause not found). servo-launch cleans before its children start.
  // Dead readers' ports are reserved instead (nothing removed): Fast DDS
  // would give this participant a killed one's port, find it a zombie and
  // replace the file, while the writers go on pushing into the old one (a
  // restarted controller deaf for good: faults.fallback.lockstep).
  reserve_dead_readers_ports();
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  participant_ =
      factory->create_participant(domain_id_, profile.qos, &discovery_, fdds::StatusMask::none());
  if (participant_ == nullptr) {
    release_participant_id(participant_id_);
    throw DdsError("DDS participant '" + name_ + "' could not be created on domain " +
                   std::to_string(domain_id_) + " from profile '" + profile.name + "' in " +
                   profile_file_);
  }
  // Defensive: what the participant holds must still be local-only.
  if (auto violation = find_network_violation(participant_->get_qos(), options.network);
      !violation.empty()) {
    destroy();
    throw DdsError("DDS participant '" + name_ + "' refused after creation: " + violation);
  }
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    destroy();
    throw DdsError("DDS participant '" + name_ + "': publisher or subscriber creation failed");
  }
  spdlog::info("DDS participant '{}' on domain {} from profile '{}' ({}){}", name_, domain_id_,
               profile.name, profile_file_,
               options.security ? ", DDS Security with " + options.security->governance : "");
}

Participant::~Participant() {
  if (const int live = live_endpoints_.load(); live != 0) {
    spdlog::error("DDS participant '{}' destroyed with {} writer(s)/reader(s) still alive", name_,
                  live);
  }
  destroy();
}

void Participant::destroy() {
  if (participant_ == nullptr) {
    return;
  }
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  participant_ = nullptr;
  release_participant_id(participant_id_);
}

fdds::Topic& Participant::topic_for(const std::string& topic_name, fdds::TypeSupport type) {
  std::lock_guard lock(topics_mutex_);
  const std::string type_name = type.get_type_name();
  if (participant_->find_type(type_name).empty() &&
      type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("DDS type " + type_name + " could not be registered");
  }
  if (auto* existing = participant_->lookup_topicdescription(topic_name)) {
    auto* topic = dynamic_cast<fdds::Topic*>(existing);
    if (topic == nullptr || topic->get_type_name() != type_name) {
      throw DdsError("DDS topic '" + topic_name + "' already exists with type " +
                     existing->get_type_name() + ", not " + type_name);
    }
    return *topic;
  }
  auto* topic = participant_->create_topic(topic_name, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) {
    throw DdsError("DDS topic '" + topic_name + "' could not be created");
  }
  return *topic;
}

}  // namespace servo::dds
