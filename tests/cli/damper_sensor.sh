#!/usr/bin/env bash
# Damper potentiometers as the travel sensor (issue 12 part 3), end to end:
# [sensor] kind in the geometry file and its errors; `kingpin tables` on a
# damper corner; `kingpin sensors --damper` streams of the exact damper
# length; and the module fed those streams (kingpin replay with the damper
# geometry) gives the alignment it gives for the wheel-travel stream of the
# same profile (with the wheel-travel geometry), to the signals' resolution.
# Usage: damper_sensor.sh KINGPIN SOURCE_DIR
set -u
kingpin=$1
src=$2
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib.sh"
. "$here/can_lib.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

front=$src/examples/fs_front.toml
rear=$src/examples/fs_rear.toml
with_sensor() { cat "$1"; printf '\n[sensor]\nkind = "%s"\n' "$2"; }
with_sensor "$front" damper >"$work/front_damper.toml"
with_sensor "$rear" damper >"$work/rear_damper.toml"
sensor_line=$(($(wc -l <"$front") + 3))

# --- the geometry file ---------------------------------------------------------
with_sensor "$front" wheel_travel >"$work/front_travel.toml"
expect 0 "" "[sensor] kind = \"wheel_travel\" is the default's" -- "$kingpin" tables "$work/front_travel.toml"
with_sensor "$front" laser >"$work/laser.toml"
expect 2 "^kingpin: $work/laser.toml:$sensor_line: sensor.kind: expected \"wheel_travel\" or \"damper\"$" \
  "an unknown sensor kind" -- "$kingpin" tables "$work/laser.toml"
sed '/^\[damper\]/,/^arm_point/d' "$work/front_damper.toml" >"$work/no_damper.toml"
expect 2 "^kingpin: $work/no_damper.toml:[0-9]+: sensor.kind: \"damper\" needs the damper's pick-up points: add a \[damper\] table$" \
  "a damper sensor without a [damper] table" -- "$kingpin" sweep "$work/no_damper.toml" --steps 2
{ cat "$front"; printf '\n[sensor]\nkind = "damper"\nrange = 90\n'; } >"$work/extra.toml"
expect 2 "^kingpin: $work/extra.toml:[0-9]+: sensor.range: unknown key" "an unknown [sensor] key" -- \
  "$kingpin" tables "$work/extra.toml"

# --- kingpin tables -------------------------------------------------------------
"$kingpin" tables "$work/front_damper.toml" >"$work/tables.txt"
check "tables: a damper corner within budget" grep -q '^within budget' "$work/tables.txt"
check "tables: the damper table's span is reported" \
  grep -Eq '^travel sensor: damper, -[0-9.]+ \.\. [0-9.]+ mm of length change' "$work/tables.txt"
check "tables: both checks estimate from the damper's exact length" \
  test "$(grep -c "and from the damper's exact length" "$work/tables.txt")" -eq 2
check "tables: the damper table's wheel travel within 0.001 mm" \
  awk '/wheel travel off by at most/ { n++; if ($NF + 0 > 0 || $(NF - 1) > 0.001) exit 1 } END { exit n != 2 }' \
  "$work/tables.txt"

# --- kingpin sensors --damper -----------------------------------------------------
expect 2 "^kingpin: --damper RACK=$front: expected FL, FR, RL or RR before '='$" "--damper on the rack" -- \
  "$kingpin" sensors --out "$work/x.log" --damper "RACK=$front"
expect 2 "^kingpin: --damper FL: expected SLOT=GEOMETRY.toml" "--damper without a file" -- \
  "$kingpin" sensors --out "$work/x.log" --damper FL
sed '/^\[damper\]/,/^arm_point/d' "$front" >"$work/plain.toml"
expect 2 "^kingpin: $work/plain.toml: --damper FL: the geometry has no \[damper\] table" \
  "--damper with a geometry without a damper" -- "$kingpin" sensors --out "$work/x.log" --damper "FL=$work/plain.toml"

# A slot given twice is refused, naming it (it was: the last one won).
expect 2 "^kingpin: --damper FL is given twice \(FL=$front and FL=$work/front_damper.toml\): one geometry per slot$" \
  "--damper FL twice" -- \
  "$kingpin" sensors --out "$work/x.log" --damper "FL=$front" --damper "RR=$rear" --damper "FL=$work/front_damper.toml"
expect 2 "^kingpin: --damper RR is given twice \(RR=$rear and RR=$rear\)" "--damper RR twice, the same file" -- \
  "$kingpin" sensors --out "$work/x.log" --damper "RR=$rear" --damper "RR=$rear"
check "no log for a slot given twice" test ! -e "$work/x.log"

common=(--profile lap --duration 2 --epoch 0)
"$kingpin" sensors --out "$work/travel.log" "${common[@]}" 2>/dev/null
"$kingpin" sensors --out "$work/damper.log" "${common[@]}" --damper "FL=$front" --damper "FR=$front" \
  --damper "RL=$rear" --damper "RR=$rear" 2>"$work/damper.err"
check "sensors: the summary names the damper slots" grep -q 'damper lengths for FL, FR, RL, RR' "$work/damper.err"
"$kingpin" decode "$work/travel.log" -o "$work/travel_frames.csv" 2>/dev/null
"$kingpin" decode "$work/damper.log" -o "$work/damper_frames.csv" 2>/dev/null
# The damper shortens in bump (the FS front's motion ratio is about -0.8):
# FL's values change sign and shrink; the racks are alike.
fl_rows() { awk -F, '$3 == "0x120"' "$1" | cut -d, -f9; }
fl_rows "$work/travel_frames.csv" >"$work/fl_travel.txt"
fl_rows "$work/damper_frames.csv" >"$work/fl_damper.txt"
check "sensors: FL's damper length shortens in bump, 0.7-0.9 mm per mm of travel" \
  awk -F, '{ if ($1 + 0 > 5 || $1 + 0 < -5) { r = -$2 / $1; if (r < 0.7 || r > 0.9) exit 1; n++ } }
           END { exit n < 100 }' <(paste -d, "$work/fl_travel.txt" "$work/fl_damper.txt")
check "sensors: the rack frames are the same" \
  test "$(grep ' 130#' "$work/travel.log" | md5sum)" = "$(grep ' 130#' "$work/damper.log" | md5sum)"

# --- the module on both streams ---------------------------------------------------
"$kingpin" replay --front "$front" --rear "$rear" "$work/travel.log" -o "$work/travel.csv" 2>/dev/null
"$kingpin" replay --front "$work/front_damper.toml" --rear "$work/rear_damper.toml" "$work/damper.log" \
  -o "$work/damper.csv" 2>/dev/null
check "replay: as many rows from either stream" \
  test "$(wc -l <"$work/travel.csv")" -eq "$(wc -l <"$work/damper.csv")" -a "$(wc -l <"$work/travel.csv")" -gt 700
# Columns 3-8: camber, toe, caster, KPI (deg), scrub, trail (mm); then the
# flags, which must be equal. Within one LSB of each signal (0.001 deg,
# toe 0.002 deg, 0.01 mm) plus what 0.01 mm of travel quantisation moves.
if paste -d, "$work/travel.csv" "$work/damper.csv" | awk -F, 'NR > 1 {
     if ($1 != $13 || $2 != $14) exit 1
     for (c = 3; c <= 8; c++) { d = $c - $(c + 12); if (d < 0) d = -d
       tol = c == 4 ? 0.003 : (c <= 6 ? 0.002 : 0.02); if (d > tol) exit 1 }
     for (c = 9; c <= 12; c++) if ($c != $(c + 12)) exit 1
     n++ } END { exit n < 700 }'; then
  ok "replay: the damper stream gives the wheel-travel stream's alignment"
else
  bad "replay: the damper stream gives the wheel-travel stream's alignment" \
    "$(paste -d, "$work/travel.csv" "$work/damper.csv" | head -n 3)"
fi
summary
