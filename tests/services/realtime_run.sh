# Real-time mode end to end: servo-launch on sim_realtime runs a 6 s sine at
# 1 kHz, writes timing.json with the loop's figures, and tracks. The bound is
# loose on purpose (5x the in-process RMSE): timing on a shared machine is
# for bench/realtime_latency.sh to measure; this test catches a real-time
# path that computes the wrong thing (a missing setpoint read as zero, a
# cycle off by one), which costs orders of magnitude, not percent.
source "$(dirname "$0")/common.sh"
"$SERVO_BIN/servo-experiment" --config "$configs/sine_short.yaml" --out "$scratch/inprocess" \
  --controllers dsftsc_feso --quiet
timeout 120 "$SERVO_BIN/servo-launch" --system config/system/sim_realtime.yaml \
  --experiment "$configs/sine_short.yaml" --out "$scratch/realtime" --controllers dsftsc_feso
# No switch is scripted: one is a watchdog's, and the run scored would be the
# fallback's under dsftsc_feso's name (a start whose handshake outran the
# observer switched to pid at cycle 20 so, and passed on pid's RMSE).
switches=$(json "$scratch/realtime/dsftsc_feso_status.json" 'd["switches"]')
[ "$switches" = "[]" ] || fail "the supervisor switched: $switches"
metrics="$scratch/realtime/metrics.json"
timing="$scratch/realtime/timing.json"
[ "$(json "$metrics" 'd["controllers"]["dsftsc_feso"]["fault_time_s"]')" = -1 ] || fail "fault"
[ "$(json "$timing" 'd["mode"]')" = realtime ] || fail "timing.json is not of a real-time run"
# Every cycle is scored or counted as incomplete (a sample lost in
# best-effort delivery to the collector; servo-launch logs which topic). A
# loss of more than a tenth is not a run worth scoring.
scored=$(json "$timing" 'd["runs"]["dsftsc_feso"]["cycles"]')
incomplete=$(json "$timing" 'd["runs"]["dsftsc_feso"]["incomplete_cycles"]')
echo "cycles: $scored scored, $incomplete incomplete"
[ $((scored + incomplete)) = 6000 ] || fail "$scored + $incomplete cycles, not 6000"
[ "$incomplete" -le 600 ] || fail "$incomplete of 6000 cycles incomplete"
json "$timing" 'd["runs"]["dsftsc_feso"]'
for f in latency_min_us latency_median_us latency_p99_us latency_max_us; do
  python3 -c "import sys; sys.exit(0 if 0 < float('$(json "$timing" "d['runs']['dsftsc_feso']['$f']")') else 1)" ||
    fail "$f missing"
done
plain=$(json "$scratch/inprocess/metrics.json" 'd["controllers"]["dsftsc_feso"]["rmse_deg"]')
rt=$(json "$metrics" 'd["controllers"]["dsftsc_feso"]["rmse_deg"]')
echo "RMSE: in-process $plain deg, real-time $rt deg"
python3 -c "import sys; sys.exit(0 if float('$rt') <= 5 * float('$plain') else 1)" ||
  fail "real-time RMSE $rt > 5 x $plain"
echo "PASS"
