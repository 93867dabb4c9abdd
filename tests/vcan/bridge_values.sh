#!/usr/bin/env bash
# kingpin bridge on a real vcan: sensor frames sent with cansend, with
# canplayer and (when it exists) with `kingpin sensors` come back as
# Alignment/SteeringAxis frames (captured by candump -L, decoded) whose
# values match the table engine's estimate for the same travel and rack
# (`kingpin sweep --engine table`) to the DBC resolution; FR sees the
# mirrored rack; out-of-domain inputs are Clamped. The bridge stops cleanly
# on SIGINT with its summary, and its counters account for every frame.
# Usage (inside run_in_vcan.sh): bridge_values.sh KINGPIN SOURCE_DIR
set -u
kingpin=$1
src=$2
. "$(dirname "$0")/lib.sh"
work=$(mktemp -d)
trap 'kill "$bridge_pid" "$capture_pid" 2>/dev/null; [ -n "${KINGPIN_KEEP:-}" ] || rm -rf "$work"' EXIT
[ -n "${KINGPIN_KEEP:-}" ] && echo "work: $work"
front=$src/examples/fs_front.toml
rear=$src/examples/fs_rear.toml

# --- expected values: the tables' estimates -------------------------------------
# The canplayer points lie on these grids (symmetric, so FR's mirrored rack is
# on it too); cansend's and the clamped points get sweeps of their own.
"$kingpin" sweep "$front" --engine table --travel=-59.94:59.94 --rack=-19.98:19.98 --grid --steps 37 \
  -o "$work/front.csv"
"$kingpin" sweep "$rear" --engine table --travel=-59.94:59.94 --steps 37 -o "$work/rear.csv"
expect=(--expect "front=$work/front.csv" --expect "rear=$work/rear.csv")
n=0
point() {  # point GEOMETRY TRAVEL RACK
  n=$((n + 1))
  local args=(--travel="$2:$2")
  [ "$1" = front ] && args+=(--rack="$3:$3")
  "$kingpin" sweep "$([ "$1" = front ] && echo "$front" || echo "$rear")" --engine table "${args[@]}" \
    --steps 1 -o "$work/point$n.csv" 2>/dev/null
  expect+=(--expect "$1=$work/point$n.csv")
}
point front 12.34 5.67
point front -23.45 -5.67   # FR: the mirrored rack
point rear 33.33 0
point rear -44.44 0
point front 70 5.67        # travel beyond the tables: clamped
point front 0.01 5.67
for t in 65 -65; do
  for r in 25 -25; do point front $t $r; done
  point rear $t 0
done

start_capture "$work/dump.log"
start_bridge "$work/bridge" --front "$front" --rear "$rear"

# --- cansend: the rack streams in the background (front corners need it
# fresh, and each cansend takes tens of ms here), ride heights one by one.
# Frames and the record of what is sent are made first: nothing heavy runs
# while the rack streams.
"$py" "$frames" rack-log "$VCAN" "$work/rack.log" --mm 5.67 --count 1000 --period-us 2000
specs=()
counter=0
echo corner,travel_raw,rack_raw >"$work/sent_cansend.csv"
for s in FL:12.34 FR:-23.45 RL:33.33 RR:-44.44 FL:70.00 FL:0.01; do
  corner=${s%%:*}
  mm=${s#*:}
  case $corner in FL) id=0x120 ;; FR) id=0x121 ;; RL) id=0x122 ;; RR) id=0x123 ;; esac
  specs+=("$id:$mm:$counter")
  counter=$(((counter + 1) % 16))
  echo "$corner,$(awk -v mm="$mm" 'BEGIN { printf "%d", mm * 100 + (mm < 0 ? -0.5 : 0.5) }'),567" \
    >>"$work/sent_cansend.csv"
done
mapfile -t cansends < <("$py" "$frames" frame "${specs[@]}")
canplayer -I "$work/rack.log" &
rack_pid=$!
# Once the rack is on the bus (the values expected are for its 5.67 mm; a
# rack that comes late would leave the first answers on none), however
# long canplayer takes to start here. Whether it still streams at each
# cansend is checked from the bus (RackStale where it was over 30 ms old).
for _ in $(seq 1200); do grep -q " 130#" "$work/dump.log" && break; sleep 0.1; done
check "the rack was on the bus before the ride heights" grep -q " 130#" "$work/dump.log"
for f in "${cansends[@]}"; do cansend "$VCAN" "$f"; done
wait "$rack_pid"
check "canplayer streamed the rack" test $? -eq 0
# (The grid's alive counters begin at 0 again: a jump, or a new sequence if
# the sensors timed out meanwhile; either way every frame is used.)

# --- canplayer: 40 points on the grid, then out of the domain, as fast as it goes
"$py" "$frames" values-log "$VCAN" "$work/grid.log" "$work/sent_grid.csv" --points 40
points=()
for r in 25 -25; do for t in 65 -65; do points+=("--point=$r:$t:$t:$t:$t"); done; done
"$py" "$frames" points-log "$VCAN" "$work/clamp.log" "$work/sent_clamp.csv" "${points[@]}"
canplayer -t -g 0 -I "$work/grid.log"
check "canplayer -t sent the grid points" test $? -eq 0
canplayer -t -g 0 -I "$work/clamp.log"
check "canplayer -t sent the clamped points" test $? -eq 0
sent=(--sent "$work/sent_cansend.csv" --sent "$work/sent_grid.csv" --sent "$work/sent_clamp.csv")

# --- kingpin sensors, once it exists: a series of grid values of ours
# (--csv), and its lap profile (what it sent read back from the capture)
if has_command sensors; then
  "$py" "$frames" series-csv "$work/series.csv" "$work/sent_series.csv" --rows 20
  if "$kingpin" sensors --iface "$VCAN" --csv "$work/series.csv" >"$work/sensors.out" 2>&1; then
    ok "kingpin sensors --iface --csv sent our series"
    sent+=(--sent "$work/sent_series.csv")
  else
    bad "kingpin sensors --iface --csv sent our series" "$(cat "$work/sensors.out")"
  fi
  lap_from=$(date +%s.%N)  # (every frame of the series is on the bus once it has exited)
  if "$kingpin" sensors --iface "$VCAN" --profile lap --rate 50 --duration 0.1 >"$work/lap.out" 2>&1; then
    ok "kingpin sensors --iface --profile lap"
  else
    bad "kingpin sensors --iface --profile lap" "$(cat "$work/lap.out")"
  fi
  lap_to=$(date +%s.%N)
else
  note "kingpin sensors is not there yet: its path is not tested"
fi

await_bridge_read "$(count_inputs "$work/dump.log")"
stop_bridge INT
end_capture

# --- the bridge's end ---------------------------------------------------------------
check "SIGINT stops the bridge with status 0" test "$bridge_status" -eq 0
check "a one-line summary on stdout" \
  grep -Eq '^kingpin bridge: frames in [0-9]+ .*rejected [0-9]+.*dropped.*out [0-9]+' "$work/bridge.out"
check "the summary is one line" test "$(wc -l <"$work/bridge.out")" -eq 1
check "--stats-json has exactly the specified keys" json_is_as_specified "$work/bridge.json"
read_stats "$work/bridge.json"
inputs=$(count_inputs "$work/dump.log")
check "the capture lost nothing" test "$(grep -c DROPCOUNT "$work/dump.log")" -eq 0
check "the bridge received every sensor frame on the bus ($inputs)" test "$s_rx" -eq "$inputs"
check "every frame was used (rx $s_rx, used $s_used, rejected $s_rejected)" \
  test "$s_used" -eq "$s_rx" -a "$s_rejected" -eq 0
check "no kernel drops, no send errors" test "$s_dropped_kernel" -eq 0 -a "$s_tx_errors" -eq 0
check "latency measured (p50 $s_p50 us, p99 $s_p99 us, max $s_max us)" \
  test "$s_p50" -gt 0 -a "$s_p50" -le "$s_p99" -a "$s_p99" -le "$s_max"

# --- what it sent -------------------------------------------------------------------
pycheck check-e2e "bus" "$work/dump.log"
if [ -n "${lap_from:-}" ]; then
  "$py" "$frames" dump-sent "$work/dump.log" "$work/sent_lap.csv" "$work/lap_points.txt" \
    --after "$lap_from" --before "$lap_to" "${expect[@]}"
  check "the lap's frames are in the capture" test "$(wc -l <"$work/sent_lap.csv")" -gt 10
  while read -r geo t r; do point "$geo" "$t" "$r"; done <"$work/lap_points.txt"
  sent+=(--sent "$work/sent_lap.csv")
fi
pycheck check-values "bus" "$work/dump.log" "${sent[@]}" "${expect[@]}"
if has_command decode; then
  if "$kingpin" decode "$work/dump.log" >"$work/decoded.csv" 2>"$work/decode.err"; then
    ok "kingpin decode reads the capture"
    pycheck check-decode "$work/dump.log" "$work/decoded.csv"
  else
    bad "kingpin decode reads the capture" "$(head -n 3 "$work/decode.err")"
  fi
else
  note "kingpin decode is not there yet: its path is not tested"
fi
summary
