# servo-foxglove: every servo topic, live and read-only, over Foxglove's WebSocket protocol.
# websocketpp (libwebsocketpp-dev) is header-only and runs on standalone asio (libasio-dev);
# wss:// is OpenSSL's (libssl-dev) through asio::ssl.
find_path(SERVO_WEBSOCKETPP_INCLUDE websocketpp/server.hpp REQUIRED)
find_path(SERVO_ASIO_INCLUDE asio.hpp REQUIRED)
find_package(OpenSSL REQUIRED)

add_executable(servo-foxglove main.cpp foxglove_config.cpp foxglove_server.cpp
               service_status_feed.cpp tls_context.cpp)
target_include_directories(servo-foxglove PRIVATE ${SERVO_SOURCE_DIR}/services)
target_include_directories(servo-foxglove SYSTEM PRIVATE ${SERVO_WEBSOCKETPP_INCLUDE}
                           ${SERVO_ASIO_INCLUDE})
target_link_libraries(servo-foxglove
  PRIVATE servo_live servo_bus_recorder servo_config OpenSSL::SSL CLI11::CLI11
          servo_warnings)
