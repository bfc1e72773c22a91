# Writes a header mapping each generated type to its fastddsgen PubSubType
# (servo::RigState -> servo::RigStatePubSubType); the C++ names follow the
# file names, one type a file. Inputs: IDL_FILES (list), OUTPUT (header path).
set(includes "")
set(specialisations "")
foreach(idl_file IN LISTS IDL_FILES)
  get_filename_component(type_name ${idl_file} NAME_WE)
  string(APPEND includes "#include \"idl/${type_name}PubSubTypes.h\"\n")
  string(APPEND specialisations "template <>
struct PubSubTypeOf<servo::${type_name}> {
  using type = servo::${type_name}PubSubType;
};
")
endforeach()

set(content "// Generated from idl/*.idl by idl/generate_pubsub_traits.cmake. Do not edit.
#pragma once

${includes}
namespace servo::idl {

// PubSubTypeOf<T>::type is the TopicDataType fastddsgen generated for T.
template <class T>
struct PubSubTypeOf;

${specialisations}
template <class T>
using PubSubTypeOf_t = typename PubSubTypeOf<T>::type;

}  // namespace servo::idl
")
file(WRITE ${OUTPUT}.tmp "${content}")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUTPUT}.tmp)
