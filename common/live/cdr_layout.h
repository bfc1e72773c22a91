// The field layout of one IDL struct, read from the OMG IDL text servo-foxglove advertises, and
// the plain CDR (XCDR1) those structs have on the wire: decode a sample's bytes into one value a
// field, and encode values back. It lets common/live handle any servo topic field by field
// without the generated classes (the decimated channels compute each field's min and max).
//
// The IDL subset is the one idl/ uses: `module`, `enum E { A, B };`, `@final struct`, `//` and
// `/* */` comments, and members of type boolean, octet, char, (unsigned) short, (unsigned) long,
// (unsigned) long long, float, double, a declared enum, string and string<N>. Anything else
// (sequences, arrays, nested structs, unions, typedefs, other extensibilities, annotations,
// preprocessor lines) is refused with std::invalid_argument rather than mis-decoded.
//
// Wire rules, as Fast CDR 1.x writes them for Fast DDS 2.9 (checked against its encodings in
// tests/live/cdr_layout_test.cpp): a 4-byte encapsulation header (representation id 0x0000
// CDR_BE or 0x0001 CDR_LE, big-endian, then 2 option bytes), then each member at its natural
// alignment (1, 2, 4 or 8) counted from the end of the header; an enum is a uint32; a string is a
// uint32 length counting its terminating NUL, then the characters and the NUL.
//
// Pure: no I/O. decode() and encode() do not throw, and do not allocate once the output's
// strings and buffer have grown to the largest sample seen.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace servo::live {

enum class CdrKind {
  kBoolean,
  kOctet,
  kChar,  // compared as an unsigned byte
  kInt16,
  kUint16,
  kInt32,
  kUint32,
  kInt64,
  kUint64,
  kFloat32,
  kFloat64,
  kEnum,  // a uint32 on the wire, below the enum's number of enumerators
  kString,
};

// The IDL spelling of a kind ("unsigned long", "string", ...), for messages.
const char* cdr_kind_name(CdrKind kind);

struct CdrField {
  std::string
      name;  // as declared, with IDL's escaping underscore removed ("_sequence" -> "sequence")
  CdrKind kind = CdrKind::kOctet;
  std::uint32_t bound = 0;  // string<N>: N; an unbounded string and every other kind: 0
  std::string enum_name;    // kEnum: the enum's scoped name ("servo::DriveMode")
  std::vector<std::string>
      enumerators;  // kEnum: in declaration order, so value i is enumerators[i]
};

// One field's value. Only the member of the field's kind is meaningful.
struct CdrValue {
  std::int64_t signed_value = 0;     // kInt16, kInt32, kInt64
  std::uint64_t unsigned_value = 0;  // kOctet, kChar, kUint16, kUint32, kUint64, kEnum
  double real_value = 0.0;           // kFloat32 (exactly widened), kFloat64
  bool boolean_value = false;        // kBoolean
  std::string text;                  // kString, without the terminating NUL
};

enum class CdrByteOrder { kBigEndian, kLittleEndian };

// A decoded sample: its byte order (from the encapsulation header) and one value a field.
struct CdrSample {
  CdrByteOrder byte_order = CdrByteOrder::kLittleEndian;
  std::vector<CdrValue> values;
};

class CdrLayout {
 public:
  // The layout of struct `scoped_type_name` ("servo::RigState") defined in `idl_text`. Throws
  // std::invalid_argument naming the type, the line and the reason when the text is not in the
  // subset above, does not parse, or defines no such struct.
  static CdrLayout from_idl(std::string_view idl_text, std::string_view scoped_type_name);

  const std::string& type_name() const { return type_name_; }
  const std::vector<CdrField>& fields() const { return fields_; }

  // Decodes a whole sample, encapsulation header included, into `out` (one value a field).
  // False, with `out` unspecified, when the bytes are not one: shorter than the fields need, an
  // unknown representation id, a boolean other than 0/1, an enum value out of range, a string
  // without its NUL or longer than its bound, or more than 3 bytes (the most an encapsulation may
  // pad) left after the last field. Never reads outside data[0, size).
  bool decode(const std::uint8_t* data, std::size_t size, CdrSample& out) const;

  // Encodes `sample` in its byte order (options bytes 0, no trailing padding, padding bytes
  // zero) into `out`, replacing its contents. False when the sample does not fit the layout (a
  // value count other than the fields', a string over its bound or holding a NUL, an enum out of
  // range).
  bool encode(const CdrSample& sample, std::vector<std::uint8_t>& out) const;

 private:
  CdrLayout(std::string type_name, std::vector<CdrField> fields)
      : type_name_(std::move(type_name)), fields_(std::move(fields)) {}

  std::string type_name_;
  std::vector<CdrField> fields_;
};

}  // namespace servo::live
