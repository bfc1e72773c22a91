#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>

namespace servo::canopen {

// SDO abort codes of CiA 301 (table 22).
namespace sdo_abort {
constexpr std::uint32_t kToggleBit = 0x05030000;
constexpr std::uint32_t kTimeout = 0x05040000;
constexpr std::uint32_t kUnknownCommand = 0x05040001;
constexpr std::uint32_t kInvalidBlockSize = 0x05040002;
constexpr std::uint32_t kInvalidSequence = 0x05040003;
constexpr std::uint32_t kCrcError = 0x05040004;
constexpr std::uint32_t kOutOfMemory = 0x05040005;
constexpr std::uint32_t kUnsupportedAccess = 0x06010000;
constexpr std::uint32_t kWriteOnly = 0x06010001;
constexpr std::uint32_t kReadOnly = 0x06010002;
constexpr std::uint32_t kNoObject = 0x06020000;
constexpr std::uint32_t kNotMappable = 0x06040041;
constexpr std::uint32_t kPdoLengthExceeded = 0x06040042;
constexpr std::uint32_t kParameterIncompatible = 0x06040043;
constexpr std::uint32_t kInternalIncompatible = 0x06040047;
constexpr std::uint32_t kHardwareError = 0x06060000;
constexpr std::uint32_t kLengthMismatch = 0x06070010;
constexpr std::uint32_t kLengthTooHigh = 0x06070012;
constexpr std::uint32_t kLengthTooLow = 0x06070013;
constexpr std::uint32_t kNoSubindex = 0x06090011;
constexpr std::uint32_t kInvalidValue = 0x06090030;
constexpr std::uint32_t kValueTooHigh = 0x06090031;
constexpr std::uint32_t kValueTooLow = 0x06090032;
constexpr std::uint32_t kMaxBelowMin = 0x06090036;
constexpr std::uint32_t kNoResource = 0x060A0023;
constexpr std::uint32_t kGeneral = 0x08000000;
constexpr std::uint32_t kCannotStore = 0x08000020;
constexpr std::uint32_t kCannotStoreLocal = 0x08000021;
constexpr std::uint32_t kCannotStoreState = 0x08000022;
constexpr std::uint32_t kNoDictionary = 0x08000023;
constexpr std::uint32_t kNoData = 0x08000024;
}  // namespace sdo_abort

// The standard's description of an abort code, or nullptr for an unknown one.
const char* sdo_abort_name(std::uint32_t code);
// "0x06020000 (object does not exist in the object dictionary)".
std::string describe_sdo_abort(std::uint32_t code);

// A failed SDO transfer: aborted by either side, or timed out.
class SdoError : public std::runtime_error {
 public:
  SdoError(int node, std::uint16_t index, std::uint8_t subindex, std::uint32_t code,
           const std::string& what_was_done);
  int node() const { return node_; }
  std::uint16_t index() const { return index_; }
  std::uint8_t subindex() const { return subindex_; }
  std::uint32_t code() const { return code_; }

 private:
  int node_;
  std::uint16_t index_;
  std::uint8_t subindex_;
  std::uint32_t code_;
};

}  // namespace servo::canopen
