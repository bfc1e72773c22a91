# The live view's pure parts (servo-foxglove): the channel table filled by a wire::TraceSession,
# the foxglove.websocket.v1 messages, each client's bounded queues, and the min/max decimation of a
# topic read field by field from its IDL (CdrLayout). No sockets, no DDS.
add_library(servo_live STATIC cdr_layout.cpp client_queue.cpp decimated_channels.cpp
            foxglove_protocol.cpp live_channel.cpp live_sink.cpp minmax_decimator.cpp)
target_include_directories(servo_live PUBLIC ${SERVO_SOURCE_DIR}/common)
target_link_libraries(servo_live
  PUBLIC servo_trace PRIVATE nlohmann_json::nlohmann_json servo_warnings)
