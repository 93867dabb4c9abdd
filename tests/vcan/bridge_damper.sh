#!/usr/bin/env bash
# kingpin bridge with damper potentiometers as the travel sensors (issue 12
# part 3) on a real vcan: `kingpin sensors --damper` streams every corner's
# exact damper length for the lap profile, canplayer plays it to a bridge
# configured with [sensor] kind = "damper" geometries, and its answers
# (captured and decoded, each matched to the frame it answers) carry,
# corner by corner and in order, the values the module gives offline for
# the wheel-travel stream of the same profile with the plain geometries
# (kingpin replay), to one LSB of each signal, Valid as the bus's timing
# says.
# Usage (inside run_in_vcan.sh): bridge_damper.sh KINGPIN SOURCE_DIR
set -u
kingpin=$1
src=$2
. "$(dirname "$0")/lib.sh"
work=$(mktemp -d)
trap 'kill "$bridge_pid" "$capture_pid" 2>/dev/null; [ -n "${KINGPIN_KEEP:-}" ] || rm -rf "$work"' EXIT
[ -n "${KINGPIN_KEEP:-}" ] && echo "work: $work"
front=$src/examples/fs_front.toml
rear=$src/examples/fs_rear.toml
for g in front rear; do
  { cat "${!g}"; printf '\n[sensor]\nkind = "damper"\n'; } >"$work/${g}_damper.toml"
done

# --- the streams and the expected values, offline -------------------------------
common=(--profile lap --duration 2 --epoch 0 --log-iface "$VCAN")
"$kingpin" sensors --out "$work/travel.log" "${common[@]}" 2>/dev/null
"$kingpin" sensors --out "$work/damper.log" "${common[@]}" --damper "FL=$front" --damper "FR=$front" \
  --damper "RL=$rear" --damper "RR=$rear" 2>"$work/sensors.err"
check "kingpin sensors --damper wrote the damper stream" grep -q 'damper lengths for FL, FR, RL, RR' "$work/sensors.err"
"$kingpin" replay --front "$front" --rear "$rear" "$work/travel.log" -o "$work/expected.csv" 2>/dev/null
check "the expected values: replay of the wheel-travel stream" test "$(wc -l <"$work/expected.csv")" -gt 700

# --- the bridge on the damper stream ---------------------------------------------
start_capture "$work/dump.log"
start_bridge "$work/bridge" --front "$work/front_damper.toml" --rear "$work/rear_damper.toml"
canplayer -I "$work/damper.log"
check "canplayer played the damper stream" test $? -eq 0
await_bridge_read "$(wc -l <"$work/damper.log")"  # and answered: its counters come after the answers' send
stop_bridge INT
end_capture
check "SIGINT stops the bridge with status 0" test "$bridge_status" -eq 0
check "the capture lost nothing" test "$(grep -c DROPCOUNT "$work/dump.log")" -eq 0
check "the bus carried the damper stream ($(count_inputs "$work/dump.log") frames)" \
  test "$(count_inputs "$work/dump.log")" -eq "$(wc -l <"$work/damper.log")"
pycheck check-e2e "bus" "$work/dump.log"
"$kingpin" decode "$work/dump.log" -o "$work/decoded.csv" 2>/dev/null
check "kingpin decode reads the capture" test -s "$work/decoded.csv"

# Per corner, the bridge's answers in order (each matched to its frame)
# against replay's: the same values to one LSB; Valid as the bus's timing
# says (canplayer held up can leave a front corner's rack over 30 ms old,
# which offline, on the log's own time, never is).
pycheck check-offline "damper" "$work/dump.log" "$work/expected.csv" --min-answers 600
summary
