#include "live/cdr_layout.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dds/cdr.h"
#include "idl/OperatorCommand.h"
#include "idl/RigState.h"
#include "idl/ServiceStatus.h"
#include "idl/SupervisorStatus.h"
#include "idl/schema_text.h"

namespace servo::live {
namespace {

CdrLayout layout_of(const char* type_name) {
  const char* text = servo::idl::schema_text(type_name);
  if (text == nullptr) throw std::logic_error(std::string("no schema text for ") + type_name);
  return CdrLayout::from_idl(text, type_name);
}

struct ExpectedField {
  std::string name;
  CdrValue value;
};

CdrValue unsigned_value(std::uint64_t v) {
  CdrValue value;
  value.unsigned_value = v;
  return value;
}
CdrValue signed_value(std::int64_t v) {
  CdrValue value;
  value.signed_value = v;
  return value;
}
CdrValue real_value(double v) {
  CdrValue value;
  value.real_value = v;
  return value;
}
CdrValue boolean_value(bool v) {
  CdrValue value;
  value.boolean_value = v;
  return value;
}
CdrValue text_value(const std::string& v) {
  CdrValue value;
  value.text = v;
  return value;
}

// Decodes `bytes` with `layout` and compares every field with `expected` (by name: each field
// must be there, and nothing else), then checks that encoding the values gives the same bytes.
void expect_decodes_to(const CdrLayout& layout, const std::vector<std::uint8_t>& bytes,
                       const std::vector<ExpectedField>& expected) {
  ASSERT_FALSE(bytes.empty());
  CdrSample sample;
  ASSERT_TRUE(layout.decode(bytes.data(), bytes.size(), sample));
  EXPECT_EQ(sample.byte_order, CdrByteOrder::kLittleEndian);
  ASSERT_EQ(layout.fields().size(), expected.size()) << layout.type_name();
  ASSERT_EQ(sample.values.size(), expected.size());
  for (std::size_t i = 0; i < layout.fields().size(); ++i) {
    const CdrField& field = layout.fields()[i];
    const CdrValue& value = sample.values[i];
    const ExpectedField* want = nullptr;
    for (const ExpectedField& candidate : expected) {
      if (candidate.name == field.name) want = &candidate;
    }
    ASSERT_NE(want, nullptr) << "no expected value for " << field.name;
    switch (field.kind) {
      case CdrKind::kBoolean:
        EXPECT_EQ(value.boolean_value, want->value.boolean_value) << field.name;
        break;
      case CdrKind::kInt16:
      case CdrKind::kInt32:
      case CdrKind::kInt64:
        EXPECT_EQ(value.signed_value, want->value.signed_value) << field.name;
        break;
      case CdrKind::kFloat32:
      case CdrKind::kFloat64:
        EXPECT_EQ(value.real_value, want->value.real_value) << field.name;
        break;
      case CdrKind::kString:
        EXPECT_EQ(value.text, want->value.text) << field.name;
        break;
      default:
        EXPECT_EQ(value.unsigned_value, want->value.unsigned_value) << field.name;
        break;
    }
  }
  std::vector<std::uint8_t> encoded;
  ASSERT_TRUE(layout.encode(sample, encoded));
  EXPECT_EQ(encoded, bytes) << "re-encoding " << layout.type_name() << " changed its bytes";
}

servo::RigState distinct_rig_state() {
  servo::RigState s;
  s.cycle(0x0102030405060708ULL);
  s.time_s(1.5);
  s.motor_position(-2.25);
  s.motor_speed(3.125);
  s.load_position(-4.0625);
  s.load_speed(5.5);
  s.measured_current(-6.75);
  s.truth_valid(true);
  s.true_disturbance_torque(7.0 / 3.0);
  s.true_lumped_disturbance(-8.0e-9);
  s.rejected_commands(0xA1B2C3D4u);
  s.deadline_misses(11);
  s.command_latency_us(12.5);
  s.safe_stop_latched(true);
  s.drive_fault_reason() = "quick stop: following error";
  s.drive_fault(true);
  s.drive_error_code(0x8611);
  return s;
}

TEST(CdrLayout, EveryServoIdlParsesToItsMembers) {
  std::size_t types = 0;
  for (const auto& entry : servo::idl::kSchemaTexts) {
    const CdrLayout layout = CdrLayout::from_idl(entry.text, entry.type_name);
    EXPECT_EQ(layout.type_name(), entry.type_name);
    // idl/ declares one member a line, ended by ';' before any // comment.
    std::istringstream text(entry.text);
    std::size_t members = 0;
    bool in_struct = false;
    for (std::string line; std::getline(text, line);) {
      line = line.substr(0, line.find("//"));
      if (line.find("struct ") != std::string::npos) in_struct = true;
      if (line.find('}') != std::string::npos) in_struct = false;
      if (in_struct && line.find(';') != std::string::npos) ++members;
    }
    EXPECT_EQ(layout.fields().size(), members) << entry.type_name;
    ++types;
  }
  EXPECT_GE(types, 8u);
}

TEST(CdrLayout, RigStateFieldsInOrderWithTheirKinds) {
  const CdrLayout layout = layout_of("servo::RigState");
  ASSERT_EQ(layout.fields().size(), 17u);
  EXPECT_EQ(layout.fields()[0].name, "cycle");
  EXPECT_EQ(layout.fields()[0].kind, CdrKind::kUint64);
  EXPECT_EQ(layout.fields()[7].name, "truth_valid");
  EXPECT_EQ(layout.fields()[7].kind, CdrKind::kBoolean);
  EXPECT_EQ(layout.fields()[10].kind, CdrKind::kUint32);
  EXPECT_EQ(layout.fields()[14].name, "drive_fault_reason");
  EXPECT_EQ(layout.fields()[14].kind, CdrKind::kString);
  EXPECT_EQ(layout.fields()[14].bound, 160u);
  EXPECT_EQ(layout.fields()[16].kind, CdrKind::kUint16);
}

TEST(CdrLayout, DecodesRigStateAsFastCdrEncodesIt) {
  const servo::RigState s = distinct_rig_state();
  expect_decodes_to(layout_of("servo::RigState"), dds::CdrCodec<servo::RigState>::to_bytes(s),
                    {
                        {"cycle", unsigned_value(s.cycle())},
                        {"time_s", real_value(s.time_s())},
                        {"motor_position", real_value(s.motor_position())},
                        {"motor_speed", real_value(s.motor_speed())},
                        {"load_position", real_value(s.load_position())},
                        {"load_speed", real_value(s.load_speed())},
                        {"measured_current", real_value(s.measured_current())},
                        {"truth_valid", boolean_value(s.truth_valid())},
                        {"true_disturbance_torque", real_value(s.true_disturbance_torque())},
                        {"true_lumped_disturbance", real_value(s.true_lumped_disturbance())},
                        {"rejected_commands", unsigned_value(s.rejected_commands())},
                        {"deadline_misses", unsigned_value(s.deadline_misses())},
                        {"command_latency_us", real_value(s.command_latency_us())},
                        {"safe_stop_latched", boolean_value(s.safe_stop_latched())},
                        {"drive_fault_reason", text_value(s.drive_fault_reason().to_string())},
                        {"drive_fault", boolean_value(s.drive_fault())},
                        {"drive_error_code", unsigned_value(s.drive_error_code())},
                    });
}

TEST(CdrLayout, DecodesSupervisorStatusAsFastCdrEncodesIt) {
  servo::SupervisorStatus s;
  s.cycle(987654321012ULL);
  s.time_s(42.125);
  s.state(servo::SUPERVISOR_STOPPING);
  s.active_controller() = "dsftsc_feso";
  s.current_limit_hits(3);
  s.speed_limit_hits(4);
  s.rejected_samples(5);
  s.trips(6);
  s.switches(7);
  s.fault_reason() = "speed limit: 1.2 rad/s over for 3 cycles";
  s.deadline_misses(8);
  s.latency_min_us(1.25);
  s.latency_median_us(2.5);
  s.latency_p99_us(9.75);
  s.latency_max_us(31.0);
  s.fallback_available(true);
  s.observer_available(true);
  s.operator_result() = "start: refused: not armed";
  const CdrLayout layout = layout_of("servo::SupervisorStatus");
  ASSERT_EQ(layout.fields()[2].kind, CdrKind::kEnum);
  EXPECT_EQ(layout.fields()[2].enum_name, "servo::SupervisorState");
  ASSERT_EQ(layout.fields()[2].enumerators.size(), 5u);
  EXPECT_EQ(layout.fields()[2].enumerators[4], "SUPERVISOR_STOPPING");
  expect_decodes_to(layout, dds::CdrCodec<servo::SupervisorStatus>::to_bytes(s),
                    {
                        {"cycle", unsigned_value(s.cycle())},
                        {"time_s", real_value(s.time_s())},
                        {"state", unsigned_value(s.state())},
                        {"active_controller", text_value(s.active_controller().to_string())},
                        {"current_limit_hits", unsigned_value(s.current_limit_hits())},
                        {"speed_limit_hits", unsigned_value(s.speed_limit_hits())},
                        {"rejected_samples", unsigned_value(s.rejected_samples())},
                        {"trips", unsigned_value(s.trips())},
                        {"switches", unsigned_value(s.switches())},
                        {"fault_reason", text_value(s.fault_reason().to_string())},
                        {"deadline_misses", unsigned_value(s.deadline_misses())},
                        {"latency_min_us", real_value(s.latency_min_us())},
                        {"latency_median_us", real_value(s.latency_median_us())},
                        {"latency_p99_us", real_value(s.latency_p99_us())},
                        {"latency_max_us", real_value(s.latency_max_us())},
                        {"fallback_available", boolean_value(s.fallback_available())},
                        {"observer_available", boolean_value(s.observer_available())},
                        {"operator_result", text_value(s.operator_result().to_string())},
                    });
}

TEST(CdrLayout, DecodesOperatorCommandWithItsEnumAndEscapedName) {
  servo::OperatorCommand s;
  s.sequence(77);
  s.action(servo::OPERATOR_COAST);
  s.controller_id() = "pid";
  expect_decodes_to(layout_of("servo::OperatorCommand"),
                    dds::CdrCodec<servo::OperatorCommand>::to_bytes(s),
                    {
                        {"sequence", unsigned_value(s.sequence())},
                        {"action", unsigned_value(s.action())},
                        {"controller_id", text_value(s.controller_id().to_string())},
                    });
}

TEST(CdrLayout, DecodesServiceStatusWhoseStringsComeFirst) {
  servo::ServiceStatus s;
  s.name() = "servo-rig";  // 9 characters: the long after it needs padding
  s.pid(-12345);
  s.ready(true);
  s.cycle(0xFEDCBA9876543210ULL);
  s.deadline_misses(13);
  s.detail() = "";
  expect_decodes_to(layout_of("servo::ServiceStatus"),
                    dds::CdrCodec<servo::ServiceStatus>::to_bytes(s),
                    {
                        {"name", text_value(s.name().to_string())},
                        {"pid", signed_value(s.pid())},
                        {"ready", boolean_value(s.ready())},
                        {"cycle", unsigned_value(s.cycle())},
                        {"deadline_misses", unsigned_value(s.deadline_misses())},
                        {"detail", text_value("")},
                    });
}

TEST(CdrLayout, AlignmentCountsFromTheEndOfTheHeader) {
  const CdrLayout layout = CdrLayout::from_idl(
      "module m { @final struct S { octet a; double b; short c; long long d; }; };", "m::S");
  const double b = 0.1;
  std::uint8_t b_bytes[8];
  std::memcpy(b_bytes, &b, 8);
  // a at 0, b at 8 (not 4: the header is not counted), c at 16, d at 24.
  std::vector<std::uint8_t> bytes = {0, 1, 0, 0, 0x7F, 0, 0, 0, 0, 0, 0, 0};
  bytes.insert(bytes.end(), b_bytes, b_bytes + 8);
  bytes.insert(bytes.end(), {0xFE, 0xFF, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0x80});
  CdrSample sample;
  ASSERT_TRUE(layout.decode(bytes.data(), bytes.size(), sample));
  EXPECT_EQ(sample.values[0].unsigned_value, 0x7Fu);
  EXPECT_EQ(sample.values[1].real_value, b);
  EXPECT_EQ(sample.values[2].signed_value, -2);
  EXPECT_EQ(sample.values[3].signed_value, static_cast<std::int64_t>(0x8000000000000001ULL));
  std::vector<std::uint8_t> encoded;
  ASSERT_TRUE(layout.encode(sample, encoded));
  EXPECT_EQ(encoded, bytes);
}

TEST(CdrLayout, BigEndianDecodesAndEncodesInItsOwnOrder) {
  const CdrLayout layout = CdrLayout::from_idl(
      "module m { @final struct S { octet a; unsigned long b; float c; string d; }; };", "m::S");
  const std::vector<std::uint8_t> bytes = {0,    0,    0, 0, 7, 0, 0, 0, 0,   0,   1, 2,
                                           0x3F, 0xC0, 0, 0, 0, 0, 0, 3, 'h', 'i', 0};
  CdrSample sample;
  ASSERT_TRUE(layout.decode(bytes.data(), bytes.size(), sample));
  EXPECT_EQ(sample.byte_order, CdrByteOrder::kBigEndian);
  EXPECT_EQ(sample.values[0].unsigned_value, 7u);
  EXPECT_EQ(sample.values[1].unsigned_value, 258u);
  EXPECT_EQ(sample.values[2].real_value, 1.5);
  EXPECT_EQ(sample.values[3].text, "hi");
  std::vector<std::uint8_t> encoded;
  ASSERT_TRUE(layout.encode(sample, encoded));
  EXPECT_EQ(encoded, bytes);
}

TEST(CdrLayout, CommentsAreSkippedAndLinesStillCounted) {
  const std::string text =
      "// module ignored { @mutable struct X { sequence<long> y; }; };\n"
      "module m {\n"
      "  /* a block comment\n"
      "     over lines: struct Y { long z[3]; }; */\n"
      "  @final struct S { long a; /* inline */ double b; };  // trailing\n"
      "};\n";
  EXPECT_EQ(CdrLayout::from_idl(text, "m::S").fields().size(), 2u);
  // The whole text must be in the subset, not only the struct asked for.
  const std::string with_wstring =
      text.substr(0, text.rfind("};")) + "  @final struct T { wstring c; };\n};\n";
  try {
    CdrLayout::from_idl(with_wstring, "m::S");
    FAIL() << "wstring was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("line 6:"), std::string::npos) << error.what();
  }
}

// from_idl(text, "m::S") throws, naming the type, `line` and `reason`.
void expect_refused(const std::string& text, int line, const std::string& reason) {
  try {
    CdrLayout::from_idl(text, "m::S");
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const std::invalid_argument& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("m::S"), std::string::npos) << what;
    EXPECT_NE(what.find("line " + std::to_string(line) + ":"), std::string::npos) << what;
    EXPECT_NE(what.find(reason), std::string::npos) << what;
  }
}

std::string struct_with(const std::string& member) {
  return "module m {\n  enum E { A, B };\n  @final struct S {\n    long ok;\n    " + member +
         "\n  };\n};\n";
}

TEST(CdrLayout, RefusesEveryUnsupportedMember) {
  expect_refused(struct_with("sequence<double> s;"), 5, "sequences");
  expect_refused(struct_with("double a[3];"), 5, "arrays");
  expect_refused(struct_with("struct N { long x; } n;"), 5, "nested struct");
  expect_refused(struct_with("long double x;"), 5, "long double");
  expect_refused(struct_with("wstring w;"), 5, "'wstring' is not supported");
  expect_refused(struct_with("Unknown u;"), 5, "unknown type 'Unknown'");
  expect_refused(struct_with("@key long k;"), 5, "member annotations");
  expect_refused(struct_with("string<0> s;"), 5, "bound must be positive");
  expect_refused(struct_with("string<N> s;"), 5, "decimal number");
  expect_refused(struct_with("long ok;"), 5, "declared twice");
  expect_refused(struct_with("long sequence;"), 5, "IDL keyword 'sequence'");
  expect_refused(struct_with("unsigned double d;"), 5, "after 'unsigned'");
  expect_refused(struct_with("long missing_semicolon"), 6, "expected ';'");
}

TEST(CdrLayout, RefusesEveryUnsupportedDefinition) {
  expect_refused("module m {\n  @final struct N { long x; };\n  @final struct S { N n; };\n};", 3,
                 "nested structs are not supported");
  expect_refused("module m {\n  union U switch (long) { case 1: long a; };\n};", 2, "unions");
  expect_refused("module m {\n  typedef double D;\n};", 2, "typedefs");
  expect_refused("module m {\n  @appendable struct S { long a; };\n};", 2, "@appendable");
  expect_refused("module m {\n  @mutable struct S { long a; };\n};", 2, "@mutable");
  expect_refused("module m {\n  struct S { long a; };\n};", 2, "not @final");
  expect_refused("module m {\n  @final @nested struct S { long a; };\n};", 2, "'nested'");
  expect_refused("#include \"other.idl\"\nmodule m { @final struct S { long a; }; };", 1,
                 "preprocessor");
  expect_refused("module m {\n  enum E { A = 1 };\n};", 2, "enumerator values");
  expect_refused("module m {\n  @final struct S : Base { long a; };\n};", 2, "inheritance");
  expect_refused("module m {\n  /* never closed\n", 2, "unterminated");
  expect_refused("module m {\n  @final struct S { long a; };\n", 3, "module not closed");
  expect_refused("module m {\n  @final struct S { };\n};", 2, "no members");
  expect_refused("module m {\n  @final struct T { long a; };\n};", 3, "no struct m::S");
}

TEST(CdrLayout, ResolvesEnumsByScope) {
  const CdrLayout layout = CdrLayout::from_idl(
      "module m { enum E { A, B, C }; module n { @final struct S { E e; ::m::E f; m::E g; }; }; };",
      "::m::n::S");
  EXPECT_EQ(layout.type_name(), "m::n::S");
  ASSERT_EQ(layout.fields().size(), 3u);
  for (const CdrField& field : layout.fields()) {
    EXPECT_EQ(field.kind, CdrKind::kEnum);
    EXPECT_EQ(field.enum_name, "m::E");
    EXPECT_EQ(field.enumerators.size(), 3u);
  }
}

TEST(CdrLayout, RefusesEveryTruncationOfASample) {
  const CdrLayout layout = layout_of("servo::RigState");
  const std::vector<std::uint8_t> bytes =
      dds::CdrCodec<servo::RigState>::to_bytes(distinct_rig_state());
  CdrSample sample;
  ASSERT_TRUE(layout.decode(bytes.data(), bytes.size(), sample));
  for (std::size_t size = 0; size < bytes.size(); ++size) {
    // A copy of exactly `size` bytes, so reading past it is a heap overflow (ASan, valgrind).
    const std::vector<std::uint8_t> prefix(bytes.begin(), bytes.begin() + size);
    EXPECT_FALSE(layout.decode(prefix.data(), prefix.size(), sample)) << size;
  }
  EXPECT_FALSE(layout.decode(nullptr, bytes.size(), sample));
}

TEST(CdrLayout, RefusesMalformedSamples) {
  const CdrLayout layout = CdrLayout::from_idl(
      "module m { enum E { A, B }; @final struct S { boolean b; E e; string<4> s; }; };", "m::S");
  const std::vector<std::uint8_t> good = {0, 1, 0, 0, 1, 0, 0,   0,   1, 0,
                                          0, 0, 3, 0, 0, 0, 'a', 'b', 0};
  CdrSample sample;
  ASSERT_TRUE(layout.decode(good.data(), good.size(), sample));
  EXPECT_EQ(sample.values[2].text, "ab");
  auto refused = [&](std::vector<std::uint8_t> bytes, const char* why) {
    EXPECT_FALSE(layout.decode(bytes.data(), bytes.size(), sample)) << why;
  };
  auto with = [&](std::size_t at, std::uint8_t byte) {
    std::vector<std::uint8_t> bytes = good;
    bytes[at] = byte;
    return bytes;
  };
  refused(with(1, 0x03), "PL_CDR_LE (parameter list) representation");
  refused(with(1, 0x07), "XCDR2 representation");
  refused(with(0, 0x01), "unknown representation");
  refused(with(4, 2), "boolean 2");
  refused(with(8, 2), "enum value out of range");
  refused(with(18, 'c'), "string without its NUL");
  refused(with(17, 0), "NUL inside the string");
  refused(with(15, 0x80), "string length far past the end");
  std::vector<std::uint8_t> over_bound = {0, 1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 6, 0, 0, 0};
  over_bound.insert(over_bound.end(), {'a', 'b', 'c', 'd', 'e', 0});
  refused(over_bound, "string over its bound");
  std::vector<std::uint8_t> padded = good;
  padded.insert(padded.end(), 3, 0);
  EXPECT_TRUE(layout.decode(padded.data(), padded.size(), sample)) << "encapsulation padding";
  padded.push_back(0);
  refused(padded, "4 bytes after the last field");
}

TEST(CdrLayout, RandomBytesNeverDecodeOutsideTheBuffer) {
  const CdrLayout layout = layout_of("servo::SupervisorStatus");
  const std::vector<std::uint8_t> valid =
      dds::CdrCodec<servo::SupervisorStatus>::to_bytes(servo::SupervisorStatus());
  std::mt19937 random(22);
  CdrSample sample;
  std::size_t decoded = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<std::uint8_t> bytes = valid;
    for (int flips = 0; flips < 3; ++flips) {
      bytes[random() % bytes.size()] = static_cast<std::uint8_t>(random());
    }
    bytes.resize(random() % (bytes.size() + 1));
    if (layout.decode(bytes.data(), bytes.size(), sample)) ++decoded;
  }
  // Most mutations cut the sample short; none may crash or read past the copy.
  EXPECT_LT(decoded, 2000u);
}

TEST(CdrLayout, EncodeRefusesValuesOutsideTheLayout) {
  const CdrLayout layout = CdrLayout::from_idl(
      "module m { enum E { A, B }; @final struct S { E e; string<3> s; }; };", "m::S");
  CdrSample sample;
  sample.values.resize(2);
  std::vector<std::uint8_t> out;
  EXPECT_TRUE(layout.encode(sample, out));
  sample.values[0].unsigned_value = 2;
  EXPECT_FALSE(layout.encode(sample, out));
  EXPECT_TRUE(out.empty());
  sample.values[0].unsigned_value = 1;
  sample.values[1].text = "four";
  EXPECT_FALSE(layout.encode(sample, out));
  sample.values[1].text = std::string("a\0b", 3);
  EXPECT_FALSE(layout.encode(sample, out));
  sample.values.resize(1);
  EXPECT_FALSE(layout.encode(sample, out));
}

}  // namespace
}  // namespace servo::live
