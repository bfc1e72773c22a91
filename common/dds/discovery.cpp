#include "dds/discovery.h"

#include <algorithm>
#include <sstream>

#include <spdlog/spdlog.h>

#include "dds/locality.h"

namespace servo::dds {

namespace {

using eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;

template <class Locators>
std::string describe_nonlocal(const Locators& locators, const char* what, Network network) {
  for (const auto& locator : locators) {
    if (!is_allowed_locator(locator, network)) {
      std::ostringstream out;
      out << what << " " << locator;
      return out.str();
    }
  }
  return {};
}

std::string find_nonlocal_announcement(const eprosima::fastrtps::rtps::ParticipantProxyData& data,
                                       Network network) {
  if (!data.metatraffic_locators.multicast.empty()) {
    return describe_nonlocal(data.metatraffic_locators.multicast, "metatraffic multicast", network);
  }
  if (!data.default_locators.multicast.empty()) {
    return describe_nonlocal(data.default_locators.multicast, "default multicast", network);
  }
  if (auto found =
          describe_nonlocal(data.metatraffic_locators.unicast, "metatraffic unicast", network);
      !found.empty()) {
    return found;
  }
  return describe_nonlocal(data.default_locators.unicast, "default unicast", network);
}

std::string guid_text(const eprosima::fastrtps::rtps::GUID_t& guid) {
  std::ostringstream out;
  out << guid;
  return out.str();
}

}  // namespace

std::vector<std::string> DiscoveryTracker::participant_names() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> names;
  names.reserve(names_by_guid_.size());
  for (const auto& entry : names_by_guid_) {
    names.push_back(entry.second);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::size_t DiscoveryTracker::participant_count() const {
  std::lock_guard lock(mutex_);
  return names_by_guid_.size();
}

std::vector<std::string> DiscoveryTracker::missing_locked(
    const std::vector<std::string>& names) const {
  std::vector<std::string> missing;
  for (const auto& name : names) {
    const bool seen = std::any_of(names_by_guid_.begin(), names_by_guid_.end(),
                                  [&](const auto& entry) { return entry.second == name; });
    if (!seen) {
      missing.push_back(name);
    }
  }
  return missing;
}

bool DiscoveryTracker::wait_for_participants(const std::vector<std::string>& names,
                                             std::chrono::nanoseconds timeout,
                                             std::vector<std::string>* missing) const {
  std::unique_lock lock(mutex_);
  const bool all_seen =
      changed_.wait_for(lock, timeout, [&] { return missing_locked(names).empty(); });
  if (missing != nullptr) {
    *missing = missing_locked(names);
  }
  return all_seen;
}

bool DiscoveryTracker::wait_for_participant_count(std::size_t count,
                                                  std::chrono::nanoseconds timeout) const {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, timeout, [&] { return names_by_guid_.size() >= count; });
}

std::size_t DiscoveryTracker::nonlocal_announcements() const {
  std::lock_guard lock(mutex_);
  return nonlocal_announcements_;
}

void DiscoveryTracker::on_participant_discovery(
    eprosima::fastdds::dds::DomainParticipant* /*participant*/, ParticipantDiscoveryInfo&& info) {
  const std::string guid = guid_text(info.info.m_guid);
  const std::string name = info.info.m_participantName.to_string();
  std::lock_guard lock(mutex_);
  switch (info.status) {
    case ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT:
    case ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT: {
      const bool is_new = names_by_guid_.count(guid) == 0;
      names_by_guid_[guid] = name;
      if (is_new) {
        if (auto offending = find_nonlocal_announcement(info.info, network_); !offending.empty()) {
          ++nonlocal_announcements_;
          spdlog::error("DDS participant '{}' ({}) announces a non-local locator: {}", name, guid,
                        offending);
        }
        spdlog::debug("DDS participant '{}' ({}) discovered", name, guid);
      }
      break;
    }
    case ParticipantDiscoveryInfo::REMOVED_PARTICIPANT:
    case ParticipantDiscoveryInfo::DROPPED_PARTICIPANT:
      names_by_guid_.erase(guid);
      spdlog::debug("DDS participant '{}' ({}) left", name, guid);
      break;
    default:
      break;
  }
  changed_.notify_all();
}

}  // namespace servo::dds
