// servo-foxglove: every servo topic of a running system, live, to Foxglove over its WebSocket
// protocol (foxglove.websocket.v1), read-only.
//
// It is one more subscriber on the bus, as servo-recorder is, and takes from DDS exactly as it
// does (recorder::BusRecorder: the same readers, the same log times, the same wire CDR through a
// wire::TraceSession, here on a live::LiveSink instead of a TraceRecorder), so what Foxglove
// shows live is what the trace of the run holds. Its participant uses the tools' profile (UDP on
// loopback, never another user's shared memory) and, under DDS Security, the "monitor" identity.
//
// One thread does everything, in turn: the sockets for a few milliseconds, what DDS received
// since, the clients' queues to their sockets, STATUS= once a second. The DDS listeners only
// count arrivals, so nothing a client does reaches them; a client that reads too slowly loses
// samples from its own bounded queues, counted per topic in STATUS= and the log.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "config/config_node.h"
#include "dds/participant.h"
#include "foxglove/foxglove_config.h"
#include "foxglove/foxglove_server.h"
#include "foxglove/service_status_feed.h"
#include "live/decimated_channels.h"
#include "live/live_sink.h"
#include "recorder/bus_recorder.h"
#include "runtime/logging.h"
#include "runtime/stop_signals.h"
#include "runtime/systemd_notify.h"
#include "service/command_line.h"
#include "service/system_config.h"

namespace servo::foxglove {
namespace {

struct Options {
  std::string system, config;
  bool check = false;
};

Options parse(int argc, char** argv) {
  Options o;
  CLI::App app{
      "Serves every servo topic of the running system to Foxglove (WebSocket, subprotocol\n"
      "foxglove.websocket.v1, read-only: no publishing, no services), each sample as its wire\n"
      "CDR with its OMG IDL schema from idl/, timed by the loop's clock as the traces are.\n"
      "Listens on 127.0.0.1:8765 unless the config file names another address, which needs TLS.",
      "servo-foxglove"};
  app.add_option("--system", o.system, "the system file (mode, controllers, DDS)")
      ->type_name("SYSTEM.yaml")
      ->required();
  app.add_option("--config", o.config, "bind address, port and limits (default: the built-in)")
      ->type_name("FOXGLOVE.yaml");
  app.add_flag("--check", o.check,
               "reads and checks the files, then exits: 0 good, 2 refused (no DDS, no socket)");
  service::parse_or_exit(app, argc, argv);
  return o;
}

std::string status_line(const ServerCounters& c, const recorder::BusCounters& bus,
                        std::uint64_t undecimated) {
  std::string line = std::to_string(c.clients) + " clients, " + std::to_string(bus.received) +
                     " samples, " + std::to_string(c.frames_sent) + " frames sent, " +
                     std::to_string(c.queued_bytes / 1024) + " kB queued, dropped " +
                     std::to_string(c.dropped_total());
  std::string detail;
  for (const auto& [topic, count] : c.dropped)
    if (count > 0) detail += (detail.empty() ? "" : ", ") + topic + " " + std::to_string(count);
  if (!detail.empty()) line += " (" + detail + ")";
  if (c.superseded > 0) line += ", " + std::to_string(c.superseded) + " state samples superseded";
  // Samples a decimator could not read field by field: nothing else here decodes them.
  if (undecimated > 0) line += ", " + std::to_string(undecimated) + " not decimated (bad CDR)";
  return line;
}

}  // namespace

int run(int argc, char** argv) {
  using namespace std::chrono;
  const Options opt = parse(argc, argv);
  service::SystemConfig system;
  FoxgloveConfig config;
  // The channel table is the system's (its controllers) and the config's (its decimations): built
  // here, so that --check refuses a decimation of a topic the system does not have.
  live::LiveSink sink;
  std::unique_ptr<wire::TraceSession> session;
  std::unique_ptr<live::DecimatedChannels> decimated;
  try {
    system = service::load_system(opt.system);
    config = load_foxglove_config(opt.config);
    session = std::make_unique<wire::TraceSession>(sink, system.controllers);
    try {
      decimated = std::make_unique<live::DecimatedChannels>(sink, config.decimate);
    } catch (const std::invalid_argument& ex) {
      throw config::ConfigError(config.file, "decimate", ex.what());
    }
  } catch (const std::exception& ex) {
    spdlog::error("servo-foxglove: refused configuration: {}", ex.what());
    return 2;
  }
  if (opt.check) {
    spdlog::info("servo-foxglove: configuration good ({}://{}:{})", config.scheme(),
                 config.bind_address, config.port);
    return 0;
  }
  runtime::install_stop_signal_handlers();
  try {
    dds::Participant participant(service::participant_options(system, "monitor", "foxglove"));
    recorder::BusRecorder bus(participant, system.mode, system.controllers, *session,
                              "servo-foxglove", recorder::BusRecorder::LateStart::kInfo);
    ServiceStatusFeed heartbeats(participant, sink);
    FoxgloveServer server(sink, config);
    decimated->set_listener(&server);
    sink.set_listener(decimated.get());
    server.listen();
    if (!is_loopback(config.bind_address))
      spdlog::warn(
          "servo-foxglove: listening on {}:{}, not loopback: whoever reaches it and completes "
          "the TLS handshake reads every topic{}",
          config.bind_address, config.port,
          config.tls_client_ca.empty() ? " (no client certificate asked: tls_client_ca)" : "");
    spdlog::info("servo-foxglove: {}://{}:{}, {} channels, domain {}{}", config.scheme(),
                 config.bind_address, config.port, sink.channels().size(), participant.domain_id(),
                 config.tls()
                     ? (config.tls_client_ca.empty() ? ", TLS" : ", TLS with client certificates")
                     : "");
    for (const live::DecimatedChannels::Derived& d : decimated->derived())
      spdlog::info("servo-foxglove: {} decimated as {}: each field's min and max every {} ms",
                   sink.find(static_cast<trace::ChannelId>(d.source_id))->topic, d.topic,
                   d.decimator.interval_ns() / 1e6);
    runtime::notify_ready();

    auto last_status = steady_clock::now();
    const microseconds watchdog = runtime::watchdog_interval();
    while (!runtime::stop_requested()) {
      server.poll_for(recorder::kPollPeriod);
      bus.drain();
      heartbeats.drain();
      server.flush();
      const auto now = steady_clock::now();
      if (now - last_status >= seconds(1) ||
          (watchdog.count() > 0 && now - last_status >= watchdog / 2)) {
        last_status = now;
        for (const ClientDrops& drops : server.take_new_drops())
          spdlog::warn("servo-foxglove: client {} reads slower than the bus, dropped {}",
                       drops.client, drops.detail);
        runtime::notify_status(
            status_line(server.counters(), bus.counters(), decimated->rejected()));
        runtime::notify_watchdog();
      }
    }
    runtime::notify_stopping();
    server.stop();
    spdlog::info("servo-foxglove: stopping; {}",
                 status_line(server.counters(), bus.counters(), decimated->rejected()));
  } catch (const std::exception& ex) {
    spdlog::error("servo-foxglove: {}", ex.what());
    return 1;
  }
  return 0;
}

}  // namespace servo::foxglove

int main(int argc, char** argv) {
  servo::runtime::configure_logging("servo-foxglove");
  return servo::foxglove::run(argc, argv);
}
