# DDS message types. fastddsgen runs at build time into the build tree; nothing
# generated is ever written to (or committed from) the source tree.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(SERVO_FASTDDSGEN fastddsgen REQUIRED)

file(GLOB servo_idl_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.idl)
list(SORT servo_idl_files)

set(servo_generated_root ${CMAKE_BINARY_DIR}/generated)
set(servo_generated_idl_dir ${servo_generated_root}/idl)
file(MAKE_DIRECTORY ${servo_generated_idl_dir})

set(servo_idl_generated_sources)
set(servo_idl_generated_headers)
foreach(idl_file IN LISTS servo_idl_files)
  get_filename_component(type_name ${idl_file} NAME_WE)
  set(outputs
    ${servo_generated_idl_dir}/${type_name}.h
    ${servo_generated_idl_dir}/${type_name}.cxx
    ${servo_generated_idl_dir}/${type_name}PubSubTypes.h
    ${servo_generated_idl_dir}/${type_name}PubSubTypes.cxx)
  # -ppDisable: files must be self-contained, so an #include is a parse error.
  # No -typeobject: type-object generation stays off.
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${SERVO_FASTDDSGEN} -replace -ppDisable -d ${servo_generated_idl_dir} ${idl_file}
    DEPENDS ${idl_file}
    WORKING_DIRECTORY ${servo_generated_idl_dir}
    COMMENT "fastddsgen ${type_name}.idl"
    VERBATIM)
  list(APPEND servo_idl_generated_sources
    ${servo_generated_idl_dir}/${type_name}.cxx
    ${servo_generated_idl_dir}/${type_name}PubSubTypes.cxx)
  list(APPEND servo_idl_generated_headers
    ${servo_generated_idl_dir}/${type_name}.h
    ${servo_generated_idl_dir}/${type_name}PubSubTypes.h)
endforeach()

# The raw IDL text of each type, for omgidl schemas in MCAP files.
set(servo_schema_text_header ${servo_generated_idl_dir}/schema_text.h)
add_custom_command(
  OUTPUT ${servo_schema_text_header}
  COMMAND ${CMAKE_COMMAND} "-DIDL_FILES=${servo_idl_files}" -DOUTPUT=${servo_schema_text_header}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/generate_schema_text.cmake
  DEPENDS ${servo_idl_files} ${CMAKE_CURRENT_SOURCE_DIR}/generate_schema_text.cmake
  COMMENT "IDL schema text header"
  VERBATIM)

# Maps each generated type to its PubSubType, so templates can take the type alone.
set(servo_pubsub_traits_header ${servo_generated_idl_dir}/pubsub_traits.h)
add_custom_command(
  OUTPUT ${servo_pubsub_traits_header}
  COMMAND ${CMAKE_COMMAND} "-DIDL_FILES=${servo_idl_files}" -DOUTPUT=${servo_pubsub_traits_header}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/generate_pubsub_traits.cmake
  DEPENDS ${servo_idl_files} ${CMAKE_CURRENT_SOURCE_DIR}/generate_pubsub_traits.cmake
  COMMENT "IDL PubSubType traits header"
  VERBATIM)

# Generated code is compiled without servo_warnings (-Werror): its style is fastddsgen's.
add_library(servo_idl STATIC
  ${servo_idl_generated_sources}
  ${servo_idl_generated_headers}
  ${servo_schema_text_header}
  ${servo_pubsub_traits_header})
# SYSTEM: warnings inside generated headers must not fail -Werror consumers.
target_include_directories(servo_idl SYSTEM PUBLIC ${servo_generated_root})
target_link_libraries(servo_idl PUBLIC fastrtps fastcdr)
