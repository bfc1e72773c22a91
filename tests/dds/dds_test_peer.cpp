// A second process for the cross-process test: echoes every RigState it reads
// on test/ping back on test/pong, until SIGTERM/SIGINT or 60 s pass.
// Usage: servo-dds-test-peer <domain id> <profile file> [profile name]
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <iostream>

#include "dds/domain.h"
#include "dds/participant.h"
#include "dds/reader.h"
#include "dds/shm_cleanup.h"
#include "dds/writer.h"
#include "idl/RigStatePubSubTypes.h"
#include "runtime/stop_signals.h"
#include "service/command_line.h"

int main(int argc, char** argv) {
  using namespace std::chrono_literals;
  servo::dds::ParticipantOptions options;
  options.name = "peer";
  uint32_t domain = 0;
  CLI::App app{"Echoes every RigState of test/ping on test/pong until SIGTERM or 60 s.",
               "servo-dds-test-peer"};
  app.add_option("domain", domain, "the DDS domain")
      ->type_name("DOMAIN")
      ->required()
      ->check(servo::service::number_check(
          [](double v) { return v >= 0 && v <= servo::dds::kMaxDomainId && v == std::floor(v); },
          "a DDS domain id, 0-232"));
  app.add_option("profile", options.profile_file, "the Fast DDS XML profile file")
      ->type_name("PROFILE.xml")
      ->required();
  app.add_option("profile_name", options.profile_name, "the participant profile in it")
      ->type_name("NAME");
  servo::service::parse_or_exit(app, argc, argv);
  options.domain_id = domain;
  servo::runtime::install_stop_signal_handlers();
  try {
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
