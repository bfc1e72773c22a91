#pragma once

#include <stdexcept>
#include <string>

namespace servo::dds {

// Any refusal of the DDS layer: bad domain id, entity creation failure, a
// locator that could leave the machine.
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The participant profile could not be used; no participant was created.
class ProfileError : public DdsError {
 public:
  ProfileError(std::string file, std::string reason)
      : DdsError("DDS profile '" + file + "' refused: " + reason),
        file_(std::move(file)),
        reason_(std::move(reason)) {}

  const std::string& file() const { return file_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  std::string reason_;
};

}  // namespace servo::dds
