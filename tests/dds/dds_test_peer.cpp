// A second process for the cross-process test: echoes every RigState it reads
// on test/ping back on test/pong, until SIGTERM/SIGINT or 60 s pass.
// Usage: servo-dds-test-peer <domain id> <profile file> [profile name]
#include <chrono>
#include <cstdlib>
#include <exception>
#include <iostream>

#include "dds/participant.h"
#include "dds/reader.h"
#include "dds/shm_cleanup.h"
#include "dds/writer.h"
#include "idl/RigStatePubSubTypes.h"
#include "runtime/stop_signals.h"

int main(int argc, char** argv) {
  using namespace std::chrono_literals;
  if (argc != 3 && argc != 4) {
    std::cerr << "usage: " << argv[0] << " <domain id> <profile file> [profile name]\n";
    return 2;
  }
  servo::runtime::install_stop_signal_handlers();
  try {
    servo::dds::ParticipantOptions options;
    options.name = "peer";
    options.domain_id = static_cast<uint32_t>(std::strtoul(argv[1], nullptr, 10));
    options.profile_file = argv[2];
    if (argc == 4) {
      options.profile_name = argv[3];
    }
    // As servo-launch does before its children start (tests/shm).
    if (const char* clean = std::getenv("SERVO_TEST_PEER_CLEAN_SHM"); clean && *clean == '1')
      servo::dds::clean_stale_shm_segments_once();
    servo::dds::Participant participant(options);
    servo::dds::EndpointQos qos;
    qos.depth = 16;
    servo::dds::Reader<servo::RigState> pings(participant, "test/ping", qos);
    servo::dds::Writer<servo::RigState> pongs(participant, "test/pong", qos);
    servo::RigState sample;
    const auto give_up = std::chrono::steady_clock::now() + 60s;
    while (!servo::runtime::stop_requested() && std::chrono::steady_clock::now() < give_up) {
      if (pings.wait_take(sample, 50ms)) {
        pongs.write(sample);
      }
    }
  } catch (const std::exception& error) {
    std::cerr << "servo-dds-test-peer: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
