# Shared by the CAN multi-process tests: the service tests' helpers, and a
# system file of our own in the scratch dir, so that each test sets the
# bridge's log and faults without touching config/.
source "$SERVO_SOURCE/tests/services/common.sh"

# can_system MODE BRIDGE_LINES...: writes $scratch/system.yaml (can_sim_MODE
# with absolute paths) and $scratch/bridge.yaml (the bridge file plus the
# given YAML lines, e.g. 'candump_log: /tmp/x.log').
can_system() {
  local mode=$1
  shift
  local cfg="$SERVO_SOURCE/config"
  sed -e "s#\.\./services/#$cfg/services/#" -e "s#\.\./dds/#$cfg/dds/#" \
      -e "s#  rig: \.\./drives/can_sim_bridge.yaml#  rig: $scratch/bridge.yaml#" \
      "$cfg/system/can_sim_$mode.yaml" > "$scratch/system.yaml"
  {
    echo "drive: $cfg/drives/sim_drive.yaml"
    echo "bus: vbus:auto"
    echo "command_timeout_periods: 3"
    echo "reject_current_above_a: 1000"
    echo "lockstep_tpdo_timeout_ms: 1000"
    for line in "$@"; do echo "$line"; done
  } > "$scratch/bridge.yaml"
}
