#pragma once
#include <cstddef>
#include <cstring>
#include <string_view>

namespace servo::supervision {

// A controller's name in fixed storage (the IDL's string<32>), so the
// supervisor holds and compares ids without allocating in its cycle.
class ControllerId {
 public:
  static constexpr std::size_t kMaxLength = 31;

  ControllerId() = default;
  // Longer text is cut to kMaxLength; SupervisorConfig refuses such ids first.
  explicit ControllerId(std::string_view text)
      : length_(text.size() < kMaxLength ? text.size() : kMaxLength) {
    std::memcpy(text_, text.data(), length_);
    text_[length_] = '\0';
  }

  std::string_view view() const { return std::string_view(text_, length_); }
  const char* c_str() const { return text_; }
  bool empty() const { return length_ == 0; }

  friend bool operator==(const ControllerId& a, std::string_view b) { return a.view() == b; }
  friend bool operator==(const ControllerId& a, const ControllerId& b) {
    return a.view() == b.view();
  }

 private:
  char text_[kMaxLength + 1] = {};
  std::size_t length_ = 0;
};

}  // namespace servo::supervision
