#include "can_bridge/can_bridge_rig.h"

#include <spdlog/spdlog.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "can/candump_log.h"
#include "can/open_bus.h"
#include "can/virtual_bus.h"
#include "canopen/eds.h"
#include "canopen/eds_capabilities.h"
#include "config/config_node.h"
#include "runtime/child_process.h"

namespace servo::can_bridge {
namespace {

// The CAN drive rig with what it needs around it: the simulated drive's
// process and the private bus, both gone with the rig.
class BridgeRig : public components::Rig {
 public:
  BridgeRig(std::unique_ptr<runtime::ChildProcess> child, std::string private_bus)
      : child_(std::move(child)), private_bus_(std::move(private_bus)) {}
  ~BridgeRig() override {
    release();
    rig_.reset();
    child_.reset();
    if (!private_bus_.empty()) can::VirtualBus::remove(private_bus_);
  }
  void set(std::unique_ptr<components::CanDriveRig> rig, int node) {
    rig_ = std::move(rig);
    node_ = node;
  }

  // The control thread logs nothing: a drive fault reaches the log as the
  // supervisor's FAULT, with the drive's reason ("drive fault 0x2310: ...").
  RigSample begin_cycle() override { return rig_->begin_cycle(); }
  void end_cycle(const components::DriveCommandSample* c) override { rig_->end_cycle(c); }
  components::DriveStatus drive_status() const override { return rig_->drive_status(); }
  std::uint64_t next_cycle() const override { return rig_->next_cycle(); }
  // The motor stopped under control, the drive released, before the
  // simulated drive's process is ended.
  void release() override {
    if (!rig_ || released_) return;
    released_ = true;
    spdlog::info("servo-can-bridge: end of run: stopping drive node {} from {}", node_,
                 canopen::cia402::to_string(rig_->cia402_state()));
    const auto began = std::chrono::steady_clock::now();
    try {
      rig_->release();
    } catch (const std::exception& e) {
      spdlog::error("servo-can-bridge: releasing the drive: {}", e.what());
      return;
    }
    std::string words;
    for (const auto w : rig_->release_controlwords()) words += fmt::format(" 0x{:02X}", w);
    spdlog::info(
        "servo-can-bridge: drive node {} released in {:.0f} ms: controlwords{}, now {}, NMT "
        "pre-operational",
        node_,
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count(),
        words, canopen::cia402::to_string(rig_->cia402_state()));
  }

 private:
  std::unique_ptr<runtime::ChildProcess> child_;
  std::string private_bus_;
  std::unique_ptr<components::CanDriveRig> rig_;
  bool released_ = false;
  int node_ = 0;
};

}  // namespace

void check_can_bridge_rig(const service::RigServiceContext& context) {
  load_bridge_config(context.config_file);
}

BridgeConfig load_bridge_config(const std::string& path) {
  BridgeConfig c;
  c.file = path;
  const config::ConfigNode root = config::ConfigNode::load(path);
  // Looked at in the YAML, not asked of the node: a drive file has no key `drive` to know.
  if (!YAML::LoadFile(path)["drive"]) {
    c.drive = canopen::load_drive_file(path);  // a drive file itself
    return c;
  }
  c.drive = canopen::load_drive_file(root.input_file("drive"));
  c.bus = root.text("bus", "");
  if (root.has("candump_log")) {
    const std::string log = root.text("candump_log");
    c.candump_log = log.empty() ? "" : root.path("candump_log");
  }
  if (root.has("simulated_drive")) {
    const config::ConfigNode sim = root.child("simulated_drive");
    c.simulate_drive = true;
    if (sim.has("inject")) c.inject = sim.texts("inject");
  }
  c.command_timeout_periods =
      static_cast<int>(root.integer_in("command_timeout_periods", 1, 1000, 3));
  c.reject_current_above = root.positive("reject_current_above_a", 1000.0);
  c.lockstep_tpdo_timeout_ms =
      static_cast<int>(root.integer_in("lockstep_tpdo_timeout_ms", 1, 60000, 1000));
  c.lockstep_heartbeat_consumer_ms =
      static_cast<int>(root.integer_in("lockstep_heartbeat_consumer_ms", 1, 600000, 2000));
  root.finish();
  if (c.simulate_drive && c.bus.rfind("vbus:", 0) != 0)
    root.fail("simulated_drive", "the simulated drive needs a virtual bus (bus: vbus:...)");
  return c;
}

std::unique_ptr<components::Rig> make_can_bridge_rig(const service::RigServiceContext& context) {
  const BridgeConfig c = load_bridge_config(context.config_file);
  std::string bus_text = !context.args.bus.empty() ? context.args.bus : c.bus;
  if (bus_text.empty())
    throw config::ConfigError(c.file, "bus", "no bus: give --bus socketcan:IF or vbus:NAME");
  can::BusSpec spec;
  try {
    spec = can::parse_bus_spec(
        bus_text == "vbus:auto" ? "vbus:servo-can-" + std::to_string(::getpid()) : bus_text);
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(context.args.bus.empty() ? c.file : "--bus", "bus", e.what());
  }
  const bool private_bus = bus_text == "vbus:auto";
  if (spec.kind == can::BusSpec::Kind::kVirtual && !spec.bitrate_given) {
    spec.bitrate = c.drive.bitrate;
    spec.bitrate_given = true;
  }
  if (private_bus) can::VirtualBus::remove(spec.name);
  // The bus first: the drive's boot-up must find an endpoint listening.
  std::unique_ptr<can::Bus> bus = can::open_bus(spec, c.drive.bitrate);
  if (!c.candump_log.empty())
    bus = std::make_unique<can::LoggingBus>(std::move(bus),
                                            std::make_shared<can::CandumpLog>(c.candump_log));
  std::unique_ptr<runtime::ChildProcess> child;
  if (c.simulate_drive && spec.kind == can::BusSpec::Kind::kVirtual) {
    std::vector<std::string> args = {
        "--bus",         "vbus:" + spec.name + "@" + std::to_string(spec.bitrate),
        "--drive",       c.drive.file,
        "--experiment",  context.args.experiment,
        "--idle-exit-s", "5"};
    // The bridge removes its private bus when it ends; killed, it cannot:
    // the drive, which outlives it, does.
    if (private_bus) args.push_back("--remove-bus-at-exit");
    if (context.system.mode == service::SystemConfig::Mode::kRealtime &&
        context.system.realtime.fifo_priority > 0) {
      args.push_back("--fifo-priority");
      args.push_back(std::to_string(context.system.realtime.fifo_priority));
    }
    for (const auto& i : c.inject) {
      args.push_back("--inject");
      args.push_back(i);
    }
    child = std::make_unique<runtime::ChildProcess>(
        "the simulated drive", runtime::executable_dir() + "/servo-can-drive-sim", args);
    spdlog::info("servo-can-bridge: simulated drive pid {} on vbus:{}", child->pid(), spec.name);
  }
  auto holder = std::make_unique<BridgeRig>(std::move(child), private_bus ? spec.name : "");

  components::CanDriveRigOptions o;
  o.drive = c.drive;
  o.period = context.system.period;
  o.limits = context.experiment.limits;
  o.reject_current_above = c.reject_current_above;
  o.command_timeout_periods = c.command_timeout_periods;
  o.tpdo_timeout =
      context.system.mode == service::SystemConfig::Mode::kLockstep
          ? std::chrono::nanoseconds(std::chrono::milliseconds(c.lockstep_tpdo_timeout_ms))
          : std::chrono::nanoseconds(std::chrono::microseconds(c.drive.tpdo_timeout_us));
  o.rpdo_deadline_ms =
      context.system.mode == service::SystemConfig::Mode::kLockstep ? 0 : c.drive.rpdo_deadline_ms;
  // Lockstep pauses whenever a service is slow; the drive's heartbeat runs on
  // the wall clock, so a loaded machine would read a pause as a lost drive.
  if (context.system.mode == service::SystemConfig::Mode::kLockstep)
    o.heartbeat_consumer_s =
        std::max(c.drive.heartbeat_consumer_ms, c.lockstep_heartbeat_consumer_ms) * 1e-3;
  o.profile_deceleration = c.drive.profile_deceleration;
  // The drive's EDS (the drive file's `eds:`, already checked to parse when
  // the file was read): start-up writes only what the drive has, and refuses
  // another drive than the one it describes.
  if (!c.drive.eds.empty()) {
    const canopen::DriveCapabilities caps =
        canopen::capabilities_of(canopen::load_eds(c.drive.eds), c.drive.node_id);
    o.drive_objects = canopen::object_set_of(caps);
    o.expected_identity = canopen::expected_identity_of(caps);
    spdlog::info("servo-can-bridge: drive node {} as its EDS {} describes it", c.drive.node_id,
                 c.drive.eds);
  }
  auto rig = std::make_unique<components::CanDriveRig>(std::move(bus), o);
  const canopen::LiveIdentity& id = rig->startup_report().identity;
  spdlog::info(
      "servo-can-bridge: drive '{}' node {} (vendor 0x{:08X} product 0x{:08X} revision "
      "0x{:08X}) configured and started; bus load {:.1f} %",
      rig->drive_name(), c.drive.node_id, id.vendor_id, id.product_code, id.revision,
      100.0 * rig->bus_load().load);
  for (const auto& line : rig->startup_report().notes) spdlog::warn("servo-can-bridge: {}", line);
  holder->set(std::move(rig), c.drive.node_id);
  return holder;
}

}  // namespace servo::can_bridge
