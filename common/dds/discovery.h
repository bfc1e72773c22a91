#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include "dds/locality.h"

namespace servo::dds {

// Tracks the remote participants a participant has discovered, by name, so a
// launcher can wait until every service is up. It also audits what each
// remote participant announces: a multicast or non-local locator is logged
// and counted (it should never happen with the project's profile).
class DiscoveryTracker : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  // Names of the remote participants alive now (one entry a participant, so
  // a name used twice appears twice), sorted.
  std::vector<std::string> participant_names() const;
  std::size_t participant_count() const;

  // True once every name is alive, false at timeout; missing (optional) then
  // receives the names not seen.
  bool wait_for_participants(const std::vector<std::string>& names,
                             std::chrono::nanoseconds timeout,
                             std::vector<std::string>* missing = nullptr) const;
  // True once at least count remote participants are alive.
  bool wait_for_participant_count(std::size_t count, std::chrono::nanoseconds timeout) const;

  // Remote participants that announced a multicast or non-local locator.
  std::size_t nonlocal_announcements() const;

  // What counts as non-local (set before the participant exists).
  void set_network(Network network) { network_ = network; }

  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;

 private:
  std::vector<std::string> missing_locked(const std::vector<std::string>& names) const;

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::map<std::string, std::string> names_by_guid_;
  std::size_t nonlocal_announcements_ = 0;
  Network network_ = Network::kLoopback;
};

}  // namespace servo::dds
