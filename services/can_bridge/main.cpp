// servo-can-bridge: the rig as a CiA 402 drive on a CAN bus. Publishes
// RigState, takes DriveCommand, and is the system's clock: its release
// sends SYNC.
#include "can_bridge/can_bridge_rig.h"
#include "service/rig_service.h"

namespace {
constexpr const char* kUsage =
    "usage: servo-can-bridge --system SYSTEM.yaml --experiment EXPERIMENT.yaml\n"
    "                        [--config BRIDGE_OR_DRIVE.yaml] [--bus socketcan:IF|vbus:NAME[@BPS]]\n"
    "                        [--wait-for SERVICE]\n"
    "The rig as a CiA 402 drive over CANopen: NMT reset, boot-up, SDO configuration of the\n"
    "PDO map, NMT start; then every cycle SYNC out, the drive's TPDOs in as servo::RigState,\n"
    "servo::DriveCommand out as the RPDO (controlword, target torque). On a kernel without\n"
    "CAN, run the simulated drive on a virtual bus (config/system/can_sim_lockstep.yaml).\n";

const servo::service::RigFactory factory = servo::can_bridge::make_can_bridge_rig;
const servo::service::RigCheck check = servo::can_bridge::check_can_bridge_rig;
}  // namespace

int main(int argc, char** argv) {
  return servo::service::run_rig_service(argc, argv, "servo-can-bridge", kUsage, factory, check);
}
