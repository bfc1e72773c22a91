#include "canopen/sdo_abort.h"

#include <cstdio>

namespace servo::canopen {

const char* sdo_abort_name(std::uint32_t code) {
  using namespace sdo_abort;
  switch (code) {
    case kToggleBit:
      return "toggle bit not alternated";
    case kTimeout:
      return "SDO protocol timed out";
    case kUnknownCommand:
      return "client/server command specifier not valid or unknown";
    case kInvalidBlockSize:
      return "invalid block size";
    case kInvalidSequence:
      return "invalid sequence number";
    case kCrcError:
      return "CRC error";
    case kOutOfMemory:
      return "out of memory";
    case kUnsupportedAccess:
      return "unsupported access to an object";
    case kWriteOnly:
      return "attempt to read a write only object";
    case kReadOnly:
      return "attempt to write a read only object";
    case kNoObject:
      return "object does not exist in the object dictionary";
    case kNotMappable:
      return "object cannot be mapped to the PDO";
    case kPdoLengthExceeded:
      return "the number and length of the objects to be mapped would exceed PDO length";
    case kParameterIncompatible:
      return "general parameter incompatibility reason";
    case kInternalIncompatible:
      return "general internal incompatibility in the device";
    case kHardwareError:
      return "access failed due to a hardware error";
    case kLengthMismatch:
      return "data type does not match, length of service parameter does not match";
    case kLengthTooHigh:
      return "data type does not match, length of service parameter too high";
    case kLengthTooLow:
      return "data type does not match, length of service parameter too low";
    case kNoSubindex:
      return "sub-index does not exist";
    case kInvalidValue:
      return "invalid value for parameter";
    case kValueTooHigh:
      return "value of parameter written too high";
    case kValueTooLow:
      return "value of parameter written too low";
    case kMaxBelowMin:
      return "maximum value is less than minimum value";
    case kNoResource:
      return "resource not available: SDO connection";
    case kGeneral:
      return "general error";
    case kCannotStore:
      return "data cannot be transferred or stored to the application";
    case kCannotStoreLocal:
      return "data cannot be transferred or stored to the application because of local control";
    case kCannotStoreState:
      return "data cannot be transferred or stored to the application because of the present "
             "device state";
    case kNoDictionary:
      return "object dictionary dynamic generation fails or no object dictionary is present";
    case kNoData:
      return "no data available";
    default:
      return nullptr;
  }
}

std::string describe_sdo_abort(std::uint32_t code) {
  char hex[16];
  std::snprintf(hex, sizeof hex, "0x%08X", code);
  const char* name = sdo_abort_name(code);
  return std::string(hex) + " (" + (name ? name : "unknown abort code") + ")";
}

namespace {
std::string sdo_message(int node, std::uint16_t index, std::uint8_t sub, std::uint32_t code,
                        const std::string& what) {
  char where[48];
  std::snprintf(where, sizeof where, "object 0x%04X:%02X of node %d", index, sub, node);
  return "SDO " + what + " " + where + " aborted: " + describe_sdo_abort(code);
}
}  // namespace

SdoError::SdoError(int node, std::uint16_t index, std::uint8_t subindex, std::uint32_t code,
                   const std::string& what_was_done)
    : std::runtime_error(sdo_message(node, index, subindex, code, what_was_done)),
      node_(node),
      index_(index),
      subindex_(subindex),
      code_(code) {}

}  // namespace servo::canopen
