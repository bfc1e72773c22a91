#pragma once
#include <array>
#include <cstddef>

namespace servo::supervision {

enum class SwitchCause { kOperator, kScript, kWatchdog, kObserverLost, kControllerRestarted };

inline const char* to_string(SwitchCause cause) {
  switch (cause) {
    case SwitchCause::kOperator:
      return "operator";
    case SwitchCause::kScript:
      return "script";
    case SwitchCause::kWatchdog:
      return "watchdog fallback";
    case SwitchCause::kObserverLost:
      return "observer lost";
    case SwitchCause::kControllerRestarted:
      return "controller restarted";
  }
  return "?";
}

// One change of the active controller. `cycle` is the first cycle the
// incoming controller drives; from/to are controller indices.
struct SwitchRecord {
  unsigned long long cycle = 0;
  int from = -1;
  int to = -1;
  SwitchCause cause = SwitchCause::kOperator;
};

// The last kCapacity switches in fixed storage, for the service to log; older
// ones are overwritten. total() counts every switch ever pushed, so a reader
// knows how many it has missed.
class SwitchLog {
 public:
  static constexpr int kCapacity = 16;

  void push(const SwitchRecord& record) {
    records_[static_cast<std::size_t>(total_ % kCapacity)] = record;
    ++total_;
  }
  unsigned long total() const { return total_; }
  int size() const { return total_ < kCapacity ? static_cast<int>(total_) : kCapacity; }
  // 0 is the oldest retained record, size() - 1 the newest.
  const SwitchRecord& operator[](int i) const {
    const unsigned long oldest = total_ - static_cast<unsigned long>(size());
    return records_[static_cast<std::size_t>((oldest + static_cast<unsigned long>(i)) % kCapacity)];
  }

 private:
  std::array<SwitchRecord, kCapacity> records_{};
  unsigned long total_ = 0;
};

}  // namespace servo::supervision
