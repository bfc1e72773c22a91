#include "live/cdr_layout.h"

#include <cctype>
#include <cstring>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>

namespace servo::live {

const char* cdr_kind_name(CdrKind kind) {
  switch (kind) {
    case CdrKind::kBoolean:
      return "boolean";
    case CdrKind::kOctet:
      return "octet";
    case CdrKind::kChar:
      return "char";
    case CdrKind::kInt16:
      return "short";
    case CdrKind::kUint16:
      return "unsigned short";
    case CdrKind::kInt32:
      return "long";
    case CdrKind::kUint32:
      return "unsigned long";
    case CdrKind::kInt64:
      return "long long";
    case CdrKind::kUint64:
      return "unsigned long long";
    case CdrKind::kFloat32:
      return "float";
    case CdrKind::kFloat64:
      return "double";
    case CdrKind::kEnum:
      return "enum";
    case CdrKind::kString:
      return "string";
  }
  return "?";
}

namespace {

// ---- IDL text -> tokens -------------------------------------------------------------------

enum class TokenKind { kIdentifier, kNumber, kSymbol, kEnd };

struct Token {
  TokenKind kind;
  std::string text;
  int line;
};

class IdlError {
 public:
  IdlError(int line, std::string reason) : line(line), reason(std::move(reason)) {}
  int line;
  std::string reason;
};

bool is_identifier_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::vector<Token> tokenize(std::string_view text) {
  std::vector<Token> tokens;
  int line = 1;
  bool line_start = true;  // only blanks so far on this line (a '#' there is a directive)
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      line_start = true;
      ++i;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    if (text.compare(i, 2, "//") == 0) {
      while (i < text.size() && text[i] != '\n') ++i;
      continue;
    }
    if (text.compare(i, 2, "/*") == 0) {
      const int start_line = line;
      const std::size_t end = text.find("*/", i + 2);
      if (end == std::string_view::npos) throw IdlError(start_line, "unterminated /* comment");
      for (std::size_t j = i; j < end; ++j) line += text[j] == '\n' ? 1 : 0;
      i = end + 2;
      continue;
    }
    if (c == '#') {
      throw IdlError(line, line_start ? "preprocessor directives (#include, #define, ...) are not "
                                        "supported: the schema must be self-contained"
                                      : "unexpected '#'");
    }
    line_start = false;
    if (is_identifier_start(c)) {
      const std::size_t start = i;
      while (i < text.size() && is_identifier_char(text[i])) ++i;
      tokens.push_back({TokenKind::kIdentifier, std::string(text.substr(start, i - start)), line});
      continue;
    }
    if (std::isdigit(static_cast<unsigned char>(c))) {
      const std::size_t start = i;
      while (i < text.size() && is_identifier_char(text[i])) ++i;
      tokens.push_back({TokenKind::kNumber, std::string(text.substr(start, i - start)), line});
      continue;
    }
    if (text.compare(i, 2, "::") == 0) {
      tokens.push_back({TokenKind::kSymbol, "::", line});
      i += 2;
      continue;
    }
    if (std::strchr("{};,<>()@[]:=", c) != nullptr) {
      tokens.push_back({TokenKind::kSymbol, std::string(1, c), line});
      ++i;
      continue;
    }
    throw IdlError(line, std::string("unexpected character '") + c + "'");
  }
  tokens.push_back({TokenKind::kEnd, "", line});
  return tokens;
}

// ---- tokens -> layout ---------------------------------------------------------------------

const std::set<std::string>& idl_keywords() {
  static const std::set<std::string> keywords = {
      "abstract",  "any",       "alias",    "attribute", "bitfield",  "bitmask",    "bitset",
      "boolean",   "case",      "char",     "component", "const",     "default",    "double",
      "enum",      "exception", "FALSE",    "fixed",     "float",     "in",         "inout",
      "interface", "long",      "map",      "module",    "native",    "Object",     "octet",
      "oneway",    "out",       "sequence", "short",     "string",    "struct",     "switch",
      "TRUE",      "typedef",   "unsigned", "union",     "valuetype", "void",       "wchar",
      "wstring",   "int8",      "uint8",    "int16",     "int32",     "int64",      "uint16",
      "uint32",    "uint64",    "union",    "private",   "public",    "truncatable"};
  return keywords;
}

// Constructs refused at the start of a definition, and why.
const std::map<std::string, std::string>& refused_definitions() {
  static const std::map<std::string, std::string> refused = {
      {"union", "unions are not supported"},
      {"typedef", "typedefs are not supported"},
      {"const", "constants are not supported"},
      {"interface", "interfaces are not supported"},
      {"exception", "exceptions are not supported"},
      {"valuetype", "valuetypes are not supported"},
      {"bitmask", "bitmasks are not supported"},
      {"bitset", "bitsets are not supported"},
      {"native", "native types are not supported"},
      {"import", "imports are not supported: the schema must be self-contained"},
  };
  return refused;
}

struct EnumDeclaration {
  std::vector<std::string> enumerators;
};

class IdlParser {
 public:
  IdlParser(std::vector<Token> tokens, std::string target)
      : tokens_(std::move(tokens)), target_(std::move(target)) {}

  // The target's fields; throws IdlError.
  std::vector<CdrField> parse() {
    parse_definitions(/*inside_module=*/false);
    if (!found_) throw IdlError(peek().line, "no struct " + target_ + " in the IDL text");
    return fields_;
  }

 private:
  const Token& peek() const { return tokens_[pos_]; }
  const Token& next() { return tokens_[pos_ < tokens_.size() - 1 ? pos_++ : pos_]; }
  bool at(const char* text) const {
    return peek().kind != TokenKind::kEnd && peek().kind != TokenKind::kNumber &&
           peek().text == text;
  }
  void expect(const char* text) {
    const Token& token = next();
    if (token.kind == TokenKind::kEnd || token.text != text) {
      throw IdlError(token.line, std::string("expected '") + text + "', found " + describe(token));
    }
  }
  static std::string describe(const Token& token) {
    return token.kind == TokenKind::kEnd ? "the end of the text" : "'" + token.text + "'";
  }

  // An identifier as declared: not a keyword, IDL's escaping underscore removed.
  std::string identifier(const char* what) {
    const Token& token = next();
    if (token.kind != TokenKind::kIdentifier) {
      throw IdlError(token.line, std::string("expected ") + what + ", found " + describe(token));
    }
    if (idl_keywords().count(token.text) != 0) {
      throw IdlError(token.line, std::string("expected ") + what + ", found the IDL keyword '" +
                                     token.text + "'");
    }
    return token.text[0] == '_' ? token.text.substr(1) : token.text;
  }

  std::string scoped(const std::string& name) const {
    std::string result;
    for (const std::string& module : scope_) result += module + "::";
    return result + name;
  }

  void parse_definitions(bool inside_module) {
    while (true) {
      const Token& token = peek();
      if (token.kind == TokenKind::kEnd) {
        if (inside_module) throw IdlError(token.line, "module not closed: expected '}'");
        return;
      }
      if (at("}")) {
        if (!inside_module) throw IdlError(token.line, "unexpected '}'");
        return;
      }
      if (at("module")) {
        parse_module();
      } else if (at("enum")) {
        parse_enum();
      } else if (at("@") || at("struct")) {
        parse_struct();
      } else if (refused_definitions().count(token.text) != 0) {
        throw IdlError(token.line, refused_definitions().at(token.text));
      } else {
        throw IdlError(token.line, "unexpected " + describe(token) +
                                       ": expected module, enum or @final struct");
      }
    }
  }

  void parse_module() {
    expect("module");
    scope_.push_back(identifier("a module name"));
    expect("{");
    parse_definitions(/*inside_module=*/true);
    expect("}");
    expect(";");
    scope_.pop_back();
  }

  void parse_enum() {
    expect("enum");
    const int line = peek().line;
    const std::string name = scoped(identifier("an enum name"));
    declare(name, line);
    expect("{");
    EnumDeclaration declaration;
    while (true) {
      if (at("@")) {
        throw IdlError(peek().line, "annotations on enumerators (@value, ...) are not supported");
      }
      declaration.enumerators.push_back(identifier("an enumerator"));
      if (at("=")) throw IdlError(peek().line, "enumerator values are not supported");
      if (at(",")) {
        next();
        continue;
      }
      break;
    }
    expect("}");
    expect(";");
    enums_[name] = std::move(declaration);
  }

  void declare(const std::string& scoped_name, int line) {
    if (!declared_.insert(scoped_name).second) {
      throw IdlError(line, scoped_name + " is declared twice");
    }
  }

  void parse_struct() {
    bool final_extensibility = false;
    while (at("@")) {
      const int line = next().line;
      const Token& annotation = next();
      if (annotation.text == "final") {
        final_extensibility = true;
      } else if (annotation.text == "appendable" || annotation.text == "mutable") {
        throw IdlError(line, "@" + annotation.text +
                                 " structs are not supported: only @final (plain CDR) ones");
      } else {
        throw IdlError(line, "the annotation " + describe(annotation) + " is not supported");
      }
      if (at("(")) throw IdlError(line, "annotation parameters are not supported");
    }
    const int line = peek().line;
    if (!at("struct")) {
      throw IdlError(line, "expected 'struct' after the annotations, found " + describe(peek()));
    }
    next();
    const std::string name = scoped(identifier("a struct name"));
    if (at(";")) throw IdlError(line, "forward declarations are not supported");
    if (at(":")) throw IdlError(line, "struct inheritance is not supported");
    if (!final_extensibility) {
      throw IdlError(line, "struct " + name +
                               " is not @final: only @final structs (plain CDR) are supported, "
                               "and IDL's default extensibility is @appendable");
    }
    declare(name, line);
    expect("{");
    std::vector<CdrField> fields;
    std::set<std::string> names;
    while (!at("}")) {
      if (peek().kind == TokenKind::kEnd) throw IdlError(peek().line, "struct not closed");
      parse_member(fields, names);
    }
    expect("}");
    expect(";");
    structs_.insert(name);
    if (name == target_) {
      if (fields.empty()) throw IdlError(line, "struct " + name + " has no members");
      found_ = true;
      fields_ = std::move(fields);
    }
  }

  void parse_member(std::vector<CdrField>& fields, std::set<std::string>& names) {
    const int line = peek().line;
    if (at("@"))
      throw IdlError(line, "member annotations (@key, @optional, ...) are not supported");
    CdrField type = parse_type();
    while (true) {
      const int name_line = peek().line;
      CdrField field = type;
      field.name = identifier("a member name");
      if (at("["))
        throw IdlError(name_line, "arrays are not supported (member " + field.name + ")");
      if (!names.insert(field.name).second) {
        throw IdlError(name_line, "member " + field.name + " is declared twice");
      }
      fields.push_back(std::move(field));
      if (at(",")) {
        next();
        continue;
      }
      break;
    }
    expect(";");
  }

  CdrField parse_type() {
    const Token& token = peek();
    const int line = token.line;
    CdrField field;
    if (token.kind != TokenKind::kIdentifier && !at("::")) {
      throw IdlError(line, "expected a member type, found " + describe(token));
    }
    const std::string word = at("::") ? "" : next().text;
    static const std::map<std::string, CdrKind> one_word_types = {
        {"boolean", CdrKind::kBoolean}, {"octet", CdrKind::kOctet},   {"char", CdrKind::kChar},
        {"short", CdrKind::kInt16},     {"float", CdrKind::kFloat32}, {"double", CdrKind::kFloat64},
    };
    const auto one_word = one_word_types.find(word);
    if (one_word != one_word_types.end()) {
      field.kind = one_word->second;
    } else if (word == "long") {
      if (at("double")) throw IdlError(line, "long double is not supported");
      field.kind = at("long") ? (next(), CdrKind::kInt64) : CdrKind::kInt32;
    } else if (word == "unsigned") {
      if (at("short")) {
        next();
        field.kind = CdrKind::kUint16;
      } else if (at("long")) {
        next();
        field.kind = at("long") ? (next(), CdrKind::kUint64) : CdrKind::kUint32;
      } else {
        throw IdlError(line,
                       "expected 'short' or 'long' after 'unsigned', found " + describe(peek()));
      }
    } else if (word == "string") {
      field.kind = CdrKind::kString;
      if (at("<")) {
        next();
        field.bound = parse_bound();
        expect(">");
      }
    } else if (word == "sequence") {
      throw IdlError(line, "sequences are not supported");
    } else if (word == "struct" || word == "union" || word == "enum") {
      throw IdlError(line, "nested " + word + " declarations are not supported");
    } else if (idl_keywords().count(word) != 0) {
      throw IdlError(line, "the type '" + word + "' is not supported");
    } else {
      resolve_named_type(word, line, field);
    }
    return field;
  }

  std::uint32_t parse_bound() {
    const Token& token = next();
    if (token.kind != TokenKind::kNumber) {
      throw IdlError(token.line,
                     "a string bound must be a decimal number, found " + describe(token));
    }
    std::uint64_t bound = 0;
    for (const char c : token.text) {
      if (!std::isdigit(static_cast<unsigned char>(c))) {
        throw IdlError(token.line,
                       "a string bound must be a decimal number, found '" + token.text + "'");
      }
      bound = bound * 10 + static_cast<std::uint64_t>(c - '0');
      if (bound >= UINT32_MAX) throw IdlError(token.line, "string bound too large");
    }
    if (bound == 0) throw IdlError(token.line, "a string bound must be positive");
    return static_cast<std::uint32_t>(bound);
  }

  // `first` is the name's first identifier, or empty when the name starts with "::".
  void resolve_named_type(const std::string& first, int line, CdrField& field) {
    std::string name = first;
    const bool absolute = first.empty();
    while (at("::")) {
      next();
      const Token& part = next();
      if (part.kind != TokenKind::kIdentifier) {
        throw IdlError(line, "expected a name after '::', found " + describe(part));
      }
      name += (name.empty() ? "" : "::") + part.text;
    }
    // Innermost scope first, as IDL resolves names.
    std::vector<std::string> candidates;
    if (absolute) {
      candidates.push_back(name);
    } else {
      for (std::size_t depth = scope_.size() + 1; depth-- > 0;) {
        std::string candidate;
        for (std::size_t i = 0; i < depth; ++i) candidate += scope_[i] + "::";
        candidates.push_back(candidate + name);
      }
    }
    for (const std::string& candidate : candidates) {
      const auto found = enums_.find(candidate);
      if (found != enums_.end()) {
        field.kind = CdrKind::kEnum;
        field.enum_name = candidate;
        field.enumerators = found->second.enumerators;
        return;
      }
      if (structs_.count(candidate) != 0) {
        throw IdlError(line, "nested structs are not supported (member of type " + candidate + ")");
      }
    }
    throw IdlError(line, "unknown type '" + name + "'");
  }

  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  std::string target_;
  std::vector<std::string> scope_;
  std::map<std::string, EnumDeclaration> enums_;
  std::set<std::string> structs_;
  std::set<std::string> declared_;
  bool found_ = false;
  std::vector<CdrField> fields_;
};

// ---- bytes --------------------------------------------------------------------------------

constexpr std::size_t kHeaderSize = 4;
constexpr std::size_t kMostEncapsulationPadding = 3;

std::size_t wire_size(CdrKind kind) {
  switch (kind) {
    case CdrKind::kBoolean:
    case CdrKind::kOctet:
    case CdrKind::kChar:
      return 1;
    case CdrKind::kInt16:
    case CdrKind::kUint16:
      return 2;
    case CdrKind::kInt32:
    case CdrKind::kUint32:
    case CdrKind::kFloat32:
    case CdrKind::kEnum:
    case CdrKind::kString:  // its length
      return 4;
    case CdrKind::kInt64:
    case CdrKind::kUint64:
    case CdrKind::kFloat64:
      return 8;
  }
  return 1;
}

// Reads the body with every bound checked; alignment counts from the end of the header.
class CdrReader {
 public:
  CdrReader(const std::uint8_t* data, std::size_t size, bool little_endian)
      : data_(data), size_(size), little_endian_(little_endian) {}

  bool align(std::size_t alignment) {
    const std::size_t padding = (alignment - (pos_ - kHeaderSize) % alignment) % alignment;
    if (size_ - pos_ < padding) return false;
    pos_ += padding;
    return true;
  }

  bool read_unsigned(std::size_t bytes, std::uint64_t& out) {
    if (!align(bytes) || size_ - pos_ < bytes) return false;
    out = 0;
    for (std::size_t i = 0; i < bytes; ++i) {
      const std::uint64_t byte = data_[pos_ + (little_endian_ ? i : bytes - 1 - i)];
      out |= byte << (8 * i);
    }
    pos_ += bytes;
    return true;
  }

  bool read_bytes(std::size_t count, const std::uint8_t*& out) {
    if (size_ - pos_ < count) return false;
    out = data_ + pos_;
    pos_ += count;
    return true;
  }

  std::size_t remaining() const { return size_ - pos_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = kHeaderSize;
  bool little_endian_;
};

class CdrWriter {
 public:
  CdrWriter(std::vector<std::uint8_t>& out, bool little_endian)
      : out_(out), little_endian_(little_endian) {}

  void align(std::size_t alignment) {
    const std::size_t padding = (alignment - (out_.size() - kHeaderSize) % alignment) % alignment;
    out_.insert(out_.end(), padding, 0);
  }

  void write_unsigned(std::size_t bytes, std::uint64_t value) {
    align(bytes);
    const std::size_t start = out_.size();
    out_.resize(start + bytes);
    for (std::size_t i = 0; i < bytes; ++i) {
      out_[start + (little_endian_ ? i : bytes - 1 - i)] =
          static_cast<std::uint8_t>(value >> (8 * i));
    }
  }

  void write_bytes(const void* data, std::size_t count) {
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    out_.insert(out_.end(), bytes, bytes + count);
  }

 private:
  std::vector<std::uint8_t>& out_;
  bool little_endian_;
};

std::int64_t sign_extend(std::uint64_t bits, std::size_t bytes) {
  const std::uint64_t sign = std::uint64_t{1} << (8 * bytes - 1);
  return static_cast<std::int64_t>((bits ^ sign) - sign);
}

bool decode_field(const CdrField& field, CdrReader& reader, CdrValue& value) {
  std::uint64_t bits = 0;
  if (!reader.read_unsigned(wire_size(field.kind), bits)) return false;
  switch (field.kind) {
    case CdrKind::kBoolean:
      if (bits > 1) return false;  // Fast CDR refuses it too
      value.boolean_value = bits == 1;
      return true;
    case CdrKind::kOctet:
    case CdrKind::kChar:
    case CdrKind::kUint16:
    case CdrKind::kUint32:
    case CdrKind::kUint64:
      value.unsigned_value = bits;
      return true;
    case CdrKind::kEnum:
      if (bits >= field.enumerators.size()) return false;
      value.unsigned_value = bits;
      return true;
    case CdrKind::kInt16:
    case CdrKind::kInt32:
    case CdrKind::kInt64:
      value.signed_value = sign_extend(bits, wire_size(field.kind));
      return true;
    case CdrKind::kFloat32: {
      const auto narrow = static_cast<std::uint32_t>(bits);
      float real = 0.0F;
      std::memcpy(&real, &narrow, sizeof(real));
      value.real_value = real;
      return true;
    }
    case CdrKind::kFloat64:
      std::memcpy(&value.real_value, &bits, sizeof(value.real_value));
      return true;
    case CdrKind::kString: {
      // bits is the length, its NUL included. Fast CDR reads a 0 length as the empty string.
      if (bits == 0) {
        value.text.clear();
        return true;
      }
      const std::uint8_t* chars = nullptr;
      if (bits > reader.remaining() || !reader.read_bytes(bits, chars)) return false;
      const std::size_t length = bits - 1;
      if (chars[length] != 0 || std::memchr(chars, 0, length) != nullptr) return false;
      if (field.bound != 0 && length > field.bound) return false;
      value.text.assign(reinterpret_cast<const char*>(chars), length);
      return true;
    }
  }
  return false;
}

bool encode_field(const CdrField& field, const CdrValue& value, CdrWriter& writer) {
  const std::size_t size = wire_size(field.kind);
  switch (field.kind) {
    case CdrKind::kBoolean:
      writer.write_unsigned(size, value.boolean_value ? 1 : 0);
      return true;
    case CdrKind::kOctet:
    case CdrKind::kChar:
    case CdrKind::kUint16:
    case CdrKind::kUint32:
    case CdrKind::kUint64:
      writer.write_unsigned(size, value.unsigned_value);
      return true;
    case CdrKind::kEnum:
      if (value.unsigned_value >= field.enumerators.size()) return false;
      writer.write_unsigned(size, value.unsigned_value);
      return true;
    case CdrKind::kInt16:
    case CdrKind::kInt32:
    case CdrKind::kInt64:
      writer.write_unsigned(size, static_cast<std::uint64_t>(value.signed_value));
      return true;
    case CdrKind::kFloat32: {
      const auto real = static_cast<float>(value.real_value);
      std::uint32_t bits = 0;
      std::memcpy(&bits, &real, sizeof(bits));
      writer.write_unsigned(size, bits);
      return true;
    }
    case CdrKind::kFloat64: {
      std::uint64_t bits = 0;
      std::memcpy(&bits, &value.real_value, sizeof(bits));
      writer.write_unsigned(size, bits);
      return true;
    }
    case CdrKind::kString:
      if (field.bound != 0 && value.text.size() > field.bound) return false;
      if (value.text.find('\0') != std::string::npos || value.text.size() >= UINT32_MAX) {
        return false;
      }
      writer.write_unsigned(size, value.text.size() + 1);
      writer.write_bytes(value.text.c_str(), value.text.size() + 1);
      return true;
  }
  return false;
}

}  // namespace

CdrLayout CdrLayout::from_idl(std::string_view idl_text, std::string_view scoped_type_name) {
  std::string target(scoped_type_name);
  if (target.compare(0, 2, "::") == 0) target.erase(0, 2);
  try {
    std::vector<CdrField> fields = IdlParser(tokenize(idl_text), target).parse();
    return CdrLayout(target, std::move(fields));
  } catch (const IdlError& error) {
    throw std::invalid_argument("IDL of " + target + ": line " + std::to_string(error.line) + ": " +
                                error.reason);
  }
}

bool CdrLayout::decode(const std::uint8_t* data, std::size_t size, CdrSample& out) const {
  if (data == nullptr || size < kHeaderSize || data[0] != 0x00 || data[1] > 0x01) return false;
  out.byte_order = data[1] == 0x01 ? CdrByteOrder::kLittleEndian : CdrByteOrder::kBigEndian;
  out.values.resize(fields_.size());
  CdrReader reader(data, size, out.byte_order == CdrByteOrder::kLittleEndian);
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    if (!decode_field(fields_[i], reader, out.values[i])) return false;
  }
  return reader.remaining() <= kMostEncapsulationPadding;
}

bool CdrLayout::encode(const CdrSample& sample, std::vector<std::uint8_t>& out) const {
  out.clear();
  if (sample.values.size() != fields_.size()) return false;
  const bool little_endian = sample.byte_order == CdrByteOrder::kLittleEndian;
  out.push_back(0x00);
  out.push_back(little_endian ? 0x01 : 0x00);
  out.push_back(0x00);
  out.push_back(0x00);
  CdrWriter writer(out, little_endian);
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    if (!encode_field(fields_[i], sample.values[i], writer)) {
      out.clear();
      return false;
    }
  }
  return true;
}

}  // namespace servo::live
