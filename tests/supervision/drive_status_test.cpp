#include "supervision/drive_status.h"

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <type_traits>

namespace servo::supervision {
namespace {

// Copied whole every cycle into records and inputs: no member may own memory.
static_assert(std::is_trivially_copyable_v<DriveStatus>);

TEST(DriveStatus, AReasonIsKeptWhole) {
  DriveStatus s;
  EXPECT_EQ(s.reason_text(), "");
  s.set_reason("EMCY 0x2310 (continuous over current)");
  EXPECT_EQ(s.reason_text(), "EMCY 0x2310 (continuous over current)");
  s.set_reason("");
  EXPECT_EQ(s.reason_text(), "");
}

TEST(DriveStatus, ALongReasonIsCutAtTheCapacity) {
  DriveStatus s;
  const std::string exact(DriveStatus::kReasonCapacity - 1, 'x');
  s.set_reason(exact);
  EXPECT_EQ(s.reason_text(), exact);
  const std::string longer = std::string(DriveStatus::kReasonCapacity + 40, 'y');
  s.set_reason(longer);
  EXPECT_EQ(s.reason_text().size(), DriveStatus::kReasonCapacity - 1);
  EXPECT_EQ(s.reason_text(), longer.substr(0, DriveStatus::kReasonCapacity - 1));
  EXPECT_EQ(s.reason[DriveStatus::kReasonCapacity - 1], '\0');
}

TEST(DriveStatus, AnEmbeddedNulEndsTheReason) {
  DriveStatus s;
  s.set_reason(std::string_view("heartbeat\0lost", 14));
  EXPECT_EQ(s.reason_text(), "heartbeat");
}

}  // namespace
}  // namespace servo::supervision
