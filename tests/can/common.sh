# Shared by the CAN multi-process tests: the service tests' helpers, and a
# system file of our own in the scratch dir, so that each test sets the
# bridge's log and faults without touching config/.
source "$SERVO_SOURCE/tests/services/common.sh"

# can_system MODE BRIDGE_LINES...: writes $scratch/system.yaml (can_sim_MODE
# with absolute paths) and $scratch/bridge.yaml (the bridge file plus the
# given YAML lines, e.g. 'candump_log: /tmp/x.log').
can_system() { can_system_from "can_sim_$1" system "${@:2}"; }

# can_system_from BASE NAME BRIDGE_LINES...: the same from config/system/BASE.yaml,
# written to $scratch/NAME.yaml with its own bridge file $scratch/NAME_bridge.yaml
# ($scratch/bridge.yaml for NAME = system).
can_system_from() {
  local base=$1 name=$2
  shift 2
  local cfg="$SERVO_SOURCE/config"
  local bridge="$scratch/${name}_bridge.yaml"
  [ "$name" = system ] && bridge="$scratch/bridge.yaml"
  sed -e "s#\.\./services/#$cfg/services/#" -e "s#\.\./dds/#$cfg/dds/#" \
      -e "s#  rig: \.\./drives/can_sim_bridge.yaml#  rig: $bridge#" \
      "$cfg/system/$base.yaml" > "$scratch/$name.yaml"
  {
    echo "drive: $cfg/drives/sim_drive.yaml"
    echo "bus: vbus:auto"
    echo "command_timeout_periods: 3"
    echo "reject_current_above_a: 1000"
    echo "lockstep_tpdo_timeout_ms: 1000"
    for line in "$@"; do echo "$line"; done
  } > "$bridge"
}
