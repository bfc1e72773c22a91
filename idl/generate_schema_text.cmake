# Writes a header giving the raw text of each IDL file by fully scoped type
# name (servo::RigState -> text of RigState.idl). MCAP omgidl schemas need
# self-contained text, so a file with a preprocessor directive is refused.
# Inputs: IDL_FILES (list), OUTPUT (header path).
set(delimiter "servo_idl")
set(entries "")
foreach(idl_file IN LISTS IDL_FILES)
  get_filename_component(type_name ${idl_file} NAME_WE)
  file(READ ${idl_file} text)
  if(text MATCHES "(^|\n)[ \t]*#")
    message(FATAL_ERROR "${idl_file}: preprocessor directives are not allowed (schemas must be self-contained)")
  endif()
  if(NOT text MATCHES "module[ \t\r\n]+servo[ \t\r\n]*{")
    message(FATAL_ERROR "${idl_file}: types must live in module servo")
  endif()
  if(NOT text MATCHES "struct[ \t\r\n]+${type_name}[ \t\r\n]*{")
    message(FATAL_ERROR "${idl_file}: must define struct ${type_name} (one type a file, named as the file)")
  endif()
  if(text MATCHES "\\)${delimiter}\"")
    message(FATAL_ERROR "${idl_file}: contains the raw-string delimiter )${delimiter}\"")
  endif()
  string(APPEND entries "    {\"servo::${type_name}\", R\"${delimiter}(${text})${delimiter}\"},\n")
endforeach()

set(content "// Generated from idl/*.idl by idl/generate_schema_text.cmake. Do not edit.
#pragma once

#include <cstddef>
#include <cstring>

namespace servo::idl {

struct SchemaText {
  const char* type_name;  // fully scoped, e.g. \"servo::RigState\"
  const char* text;       // the IDL file, verbatim
};

inline constexpr SchemaText kSchemaTexts[] = {
${entries}};

// The IDL text defining type_name, or nullptr when no IDL file defines it.
inline const char* schema_text(const char* type_name) {
  for (const auto& entry : kSchemaTexts) {
    if (std::strcmp(entry.type_name, type_name) == 0) {
      return entry.text;
    }
  }
  return nullptr;
}

}  // namespace servo::idl
")
file(WRITE ${OUTPUT}.tmp "${content}")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUTPUT}.tmp)
