# servoctl: the operator's command line. The parsing, the text formats and
# the operator-command rules are a library of their own, tested without DDS
# (tests/servoctl).
add_library(servoctl_core STATIC cli.cpp text_format.cpp operator_rules.cpp)
# The common/ headers: wire/enum_names.h, service/command_line.h.
target_include_directories(servoctl_core PUBLIC ${SERVO_SOURCE_DIR}/services ${SERVO_SOURCE_DIR}/common)
target_link_libraries(servoctl_core PUBLIC servo_idl PRIVATE CLI11::CLI11 servo_warnings)

add_executable(servoctl main.cpp commands.cpp)
target_link_libraries(servoctl PRIVATE servoctl_core servo_service servo_warnings)
