#!/usr/bin/env bash
# `kingpin replay` end to end over logs from `kingpin sensors`: each row
# equals `kingpin sweep --engine table` at the same travel and rack (the
# right corners seeing the rack mirrored) within the DBC's resolution;
# validity over a whole lap; a stalled corner's invalid rows at 10 Hz; a
# stalled rack; faults counted; the geometry arguments; the errors; a log
# of two interfaces (--iface).
# Usage: replay_cli.sh KINGPIN SOURCE_DIR
set -u
kingpin=$1
src=$2
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib.sh"
. "$here/can_lib.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
front="$here/base_geometry.toml"
rear="$src/examples/fs_rear.toml"
header='timestamp,corner,camber_deg,toe_deg,caster_deg,kpi_deg,scrub_mm,trail_mm,valid,sensor_fault,clamped,rack_stale'

# --- values against the table engine ------------------------------------------
# Seven rows along sweep paths: FL travel -30..30 with rack -15..15, FR
# travel 30..-30 (it sees the rack negated: 15..-15), RL -45..45, RR 45..-45.
{
  echo "time_s,fl_mm,fr_mm,rl_mm,rr_mm,rack_mm"
  for i in 0 1 2 3 4 5 6; do
    echo "0.0$i,$((-30 + 10 * i)),$((30 - 10 * i)),$((-45 + 15 * i)),$((45 - 15 * i)),$((-15 + 5 * i))"
  done
} >"$work/path.csv"
"$kingpin" sensors --csv "$work/path.csv" --out "$work/path.log" --epoch 1000 2>/dev/null
"$kingpin" replay --front "$front" --rear "$rear" "$work/path.log" -o "$work/path.out" 2>"$work/path.err"
check "replay exits 0" test $? -eq 0
check "header" test "$(head -n 1 "$work/path.out")" = "$header"
check "before the first frame the module reports every corner silent once" \
  test "$(sed -n 2,5p "$work/path.out" | cut -d, -f1,2,9,10 | tr '\n' ' ')" = \
       "0000001000.000000,FL,0,1 0000001000.000000,FR,0,1 0000001000.000000,RL,0,1 0000001000.000000,RR,0,1 "
check "then one valid row per ride-height frame, at its time" \
  test "$(awk -F, 'NR > 5 { print $1 "/" $2 "/" $9 }' "$work/path.out" | sort -u | wc -l)" -eq 28 -a \
       "$(awk -F, 'NR > 5 && $9 == 1 && $10 == 0 && $11 == 0 && $12 == 0' "$work/path.out" | wc -l)" -eq 28
"$kingpin" sweep "$front" --engine table --travel=-30:30 --rack=-15:15 --steps 6 >"$work/FL.sweep"
"$kingpin" sweep "$front" --engine table --travel=30:-30 --rack=15:-15 --steps 6 >"$work/FR.sweep"
"$kingpin" sweep "$rear" --engine table --travel=-45:45 --steps 6 >"$work/RL.sweep"
"$kingpin" sweep "$rear" --engine table --travel=45:-45 --steps 6 >"$work/RR.sweep"
# matches CORNER: the corner's valid rows against its sweep, row by row:
# camber, caster, KPI within 0.001 deg, toe 0.002 deg, scrub and trail 0.01 mm.
matches() {
  awk -F, -v c="$1" 'NR > 1 && $2 == c && $9 == 1' "$work/path.out" >"$work/$1.rows"
  tail -n +2 "$work/$1.sweep" | paste -d, "$work/$1.rows" - | awk -F, '
    function off(a, b, tol) { d = a - b; if (d < 0) d = -d; return d > tol + 1e-9 }
    { # replay: 3 camber 4 toe 5 caster 6 kpi 7 scrub 8 trail; sweep from 13: 16 camber 17 toe 18 caster 19 kpi 21 scrub 22 trail
      if (off($3, $16, 0.001) || off($4, $17, 0.002) || off($5, $18, 0.001) || off($6, $19, 0.001) ||
          off($7, $21, 0.01) || off($8, $22, 0.01)) exit 1; n++ }
    END { exit n != 7 }'
}
for c in FL FR RL RR; do
  check "$c: rows equal sweep --engine table at the same travel and rack within the DBC resolution" matches $c
done
check "FR really is steered the other way (its toe is FL's at the opposite rack)" \
  awk -F, 'NR > 1 && $9 == 1 { t[$2, $1] = $4 } END { n = 0; for (k in t) { split(k, p, SUBSEP); if (p[1] != "FL") continue
             if (t["FL", p[2]] * t["FR", p[2]] >= 0 && t["FL", p[2]] != 0) bad = 1; n++ } exit bad || n != 7 }' "$work/path.out"
check "summary: frames used and rows per corner" \
  grep -q '^kingpin replay: 35 frames, 35 used, 0 rejected .* rows FL 8 FR 8 RL 8 RR 8; state at the end: ' "$work/path.err"

# --- a lap ---------------------------------------------------------------------
"$kingpin" sensors --out "$work/lap.log" --profile lap --duration 5 --epoch 0 2>/dev/null
"$kingpin" replay "$front" "$rear" "$work/lap.log" -o "$work/lap.out" 2>"$work/lap.err"
check "lap: 500 valid rows per corner after the first tick, none clamped" \
  awk -F, 'NR > 5 { n[$2]++; if ($9 != 1 || $10 != 0 || $11 != 0 || $12 != 0) exit 1 }
           END { exit !(n["FL"] == 500 && n["FR"] == 500 && n["RL"] == 500 && n["RR"] == 500) }' "$work/lap.out"
check "lap: the module is running at the end" grep -q 'state at the end: running$' "$work/lap.err"
"$kingpin" replay --front "$front" --rear "$rear" "$work/lap.log" -o "$work/lap2.out" 2>/dev/null
check "positional FRONT REAR LOG equals --front --rear LOG" cmp -s "$work/lap.out" "$work/lap2.out"
"$kingpin" replay "$front" "$work/lap.log" -o "$work/front_only.out" 2>/dev/null
check "positional FRONT LOG: rear corners not configured, no rows for them" \
  test "$(awk -F, 'NR > 1 { print $2 }' "$work/front_only.out" | sort -u | tr '\n' ' ')" = "FL FR "
"$kingpin" replay --front "$front" --fr "$front" "$work/lap.log" -o "$work/fr.out" 2>/dev/null
check "--fr with the front's own file gives the mirrored result" cmp -s "$work/front_only.out" "$work/fr.out"
"$kingpin" replay "$front" "$rear" "$work/lap.log" >"$work/stdout.out" 2>/dev/null
check "without -o the CSV goes to standard output" cmp -s "$work/lap.out" "$work/stdout.out"

# --- a stalled corner and a stalled rack ----------------------------------------
"$kingpin" sensors --out "$work/stall.log" --profile bump --duration 2 --stall RL --stall-at 1 --epoch 0 2>/dev/null
"$kingpin" replay "$front" "$rear" "$work/stall.log" -o "$work/stall.out" 2>"$work/stall.err"
check "stall: RL valid until its last frame at 0.99 s" \
  awk -F, 'NR > 5 && $2 == "RL" && $1 < 1 { n++; if ($9 != 1) exit 1 } END { exit n != 100 }' "$work/stall.out"
# Silent after 3 cycles (30 ms after 0.99 s), then every 100 ms to the end.
check "stall: then valid=0, sensor_fault=1 at 10 Hz from 1.03 s" \
  awk -F, 'NR > 5 && $2 == "RL" && $1 >= 1 { if ($9 != 0 || $10 != 1) exit 1
             if (n == 0 && ($1 < 1.0299 || $1 > 1.0301)) exit 1
             if (n > 0 && ($1 - last < 0.0999 || $1 - last > 0.1001)) exit 1; last = $1; n++ }
           END { exit n != 10 }' "$work/stall.out"
check "stall: the other corners stay valid" \
  awk -F, 'NR > 5 && $2 != "RL" { n++; if ($9 != 1) exit 1 } END { exit n != 600 }' "$work/stall.out"
check "stall: the module counts one timeout and ends degraded" \
  grep -q ', 1 timeouts; .* state at the end: degraded$' "$work/stall.err"
"$kingpin" sensors --out "$work/rack.log" --profile steer --duration 2 --stall RACK --stall-at 1 --epoch 0 2>/dev/null
"$kingpin" replay "$front" "$rear" "$work/rack.log" -o "$work/rack.out" 2>/dev/null
check "rack stall: front corners RackStale and invalid 30 ms after the rack's last frame" \
  awk -F, 'NR > 5 && ($2 == "FL" || $2 == "FR") { if ($1 < 1.02 && ($9 != 1 || $12 != 0)) exit 1
             if ($1 > 1.025 && ($9 != 0 || $12 != 1 || $10 != 0)) exit 1; n++ } END { exit n != 400 }' "$work/rack.out"
check "rack stall: rear corners unaffected" \
  awk -F, 'NR > 5 && ($2 == "RL" || $2 == "RR") { n++; if ($9 != 1 || $12 != 0) exit 1 } END { exit n != 400 }' "$work/rack.out"

# --- faults: the module rejects the corrupted frames and counts the gaps ------------
"$kingpin" sensors --out "$work/faults.log" --profile bump --duration 2 --corrupt 5 --drop 3 --epoch 0 2>/dev/null
"$kingpin" replay "$front" "$rear" "$work/faults.log" -o /dev/null 2>"$work/faults.err"
check "faults: 5 CRC rejections, 8 frames lost (3 dropped + the 5 rejected)" \
  grep -q '^kingpin replay: 997 frames, 992 used, 5 rejected (5 CRC, .*), 8 frames lost, 0 timeouts' "$work/faults.err"

# --- plots -----------------------------------------------------------------------
"$kingpin" replay "$front" "$rear" "$work/stall.log" -o /dev/null --plot "$work/p.png" 2>/dev/null
check "--plot FILE.png writes a PNG" test "$(head -c 8 "$work/p.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a
"$kingpin" replay "$front" "$rear" "$work/stall.log" -o /dev/null --plot "$work/p.svg" 2>/dev/null
check "--plot FILE.svg writes an SVG" grep -q '<svg' "$work/p.svg"

# --- errors ------------------------------------------------------------------------
expect 2 "plot: the file must end in .png or .svg" "--plot with another extension" -- \
  "$kingpin" replay "$front" "$work/lap.log" --plot "$work/p.pdf"
expect 2 "at most two geometry files" "too many positionals" -- \
  "$kingpin" replay "$front" "$rear" "$rear" "$work/lap.log"
expect 2 "the front geometry is given twice" "--front and a positional front" -- \
  "$kingpin" replay --front "$front" "$front" "$work/lap.log"
expect 2 "--front: a front corner geometry is required" "no geometry" -- "$kingpin" replay "$work/lap.log"
expect 2 "nothing.toml" "missing geometry file" -- "$kingpin" replay "$work/nothing.toml" "$work/lap.log"
expect 2 "fs_rear.toml: \\[rack\\]: missing table: --front takes a steered corner" \
  "a front corner without [rack] (it would ignore every rack frame)" -- \
  "$kingpin" replay --front "$rear" "$work/lap.log"
expect 2 "fs_rear.toml: \\[rack\\]: missing table: --fr takes a steered corner" "--fr without [rack]" -- \
  "$kingpin" replay --front "$front" --fr "$rear" "$work/lap.log"
expect 2 "fs_rear.toml: \\[rack\\]: missing table: --front" "the positional front without [rack]" -- \
  "$kingpin" replay "$rear" "$rear" "$work/lap.log"
expect 2 "fs_rear.toml: \\[rack\\]: missing table: --front" "bridge: a front corner without [rack]" -- \
  "$kingpin" bridge --iface kingpin-no-such-if --front "$rear" --duration 0.01
expect 2 "nothing.log: cannot open the log" "missing log" -- "$kingpin" replay "$front" "$work/nothing.log"
{ head -n 3 "$work/lap.log"; echo "(0000000000.020000) vcan0 120##0"; } >"$work/fd.log"
check "a CAN FD line is skipped, and said so" \
  bash -c "'$kingpin' replay '$front' '$work/fd.log' 2>&1 >/dev/null | grep -q '1 extended, remote, error or CAN FD frames skipped'"
{ sed -n 6,10p "$work/lap.log"; head -n 1 "$work/lap.log"; } >"$work/back.log"
expect 2 "back.log:6: timestamp 0000000000.000000 is earlier than the previous frame's" "time going back" -- \
  "$kingpin" replay "$front" "$work/back.log"
# A forward jump in the log's time (1 s, then ~31,700 years later) is one
# silence: a few rows, not one per 100 ms of the gap (it used to tick
# through it for ever).
{ head -n 5 "$work/lap.log"; echo "(999999999999.000000) vcan0 $(e2e_frame 130 00 00 00 00 00 00 01)"; } >"$work/jump.log"
expect 0 "1 gaps in the log over 1 s \\(ticked for their first second only\\)" "a huge gap in the log's time" -- \
  timeout 60 "$kingpin" replay "$front" "$rear" "$work/jump.log" -o "$work/jump.csv"
check "the gap gives a few rows" test "$(wc -l <"$work/jump.csv")" -lt 100
check "replay --help" bash -c "'$kingpin' replay --help | grep -q -- '--plot'"

# --- a log of two buses: one is picked with --iface, else it is refused -----------
# can0 carries the bump profile, can1 the steer one, 5 ms later each cycle,
# merged in time order: the module sees one bus, and can0's and can1's
# frames of an ID would be each other's counter repeats.
"$kingpin" sensors --out "$work/can0.log" --profile bump --duration 1 --epoch 100 --log-iface can0 2>/dev/null
"$kingpin" sensors --out "$work/can1.log" --profile steer --duration 1 --epoch 100.005 --log-iface can1 2>/dev/null
sort -m "$work/can0.log" "$work/can1.log" >"$work/two.log"
first_can1=$(grep -n ' can1 ' "$work/two.log" | head -n 1 | cut -d: -f1)
check "the merged log holds both buses' frames, interleaved" \
  test "$(wc -l <"$work/two.log")" -eq 1000 -a "$first_can1" -eq 6
expect 2 "^kingpin: $work/two.log:6: a frame on can1 after frames on can0: replay runs one bus and will not merge two; pick one with --iface can0 or --iface can1$" \
  "two interfaces without --iface: refused, naming them" -- \
  "$kingpin" replay "$front" "$rear" "$work/two.log" -o "$work/two.csv"
check "two interfaces without --iface: no CSV" test ! -e "$work/two.csv"
for bus in can0 can1; do
  "$kingpin" replay "$front" "$rear" "$work/$bus.log" -o "$work/$bus.alone.csv" 2>"$work/$bus.alone.err"
  "$kingpin" replay "$front" "$rear" "$work/two.log" --iface $bus -o "$work/$bus.picked.csv" 2>"$work/$bus.picked.err"
  check "--iface $bus exits 0" test $? -eq 0
  check "--iface $bus: the rows of $bus's log alone" cmp -s "$work/$bus.alone.csv" "$work/$bus.picked.csv"
  check "--iface $bus: no counter rejected" grep -q ' 500 used, 0 rejected (0 CRC, 0 counter' "$work/$bus.picked.err"
done
check "--iface: the summary counts the other bus's frames skipped" \
  grep -q '^kingpin replay: 500 frames on can1 (500 on can0 skipped), 500 used' "$work/can1.picked.err"
check "--iface can0 and can1 differ (bump, steer)" bash -c "! cmp -s '$work/can0.picked.csv' '$work/can1.picked.csv'"
"$kingpin" replay "$front" "$rear" "$work/can1.log" --iface can1 -o "$work/can1.same.csv" 2>/dev/null
check "--iface naming a one-bus log's interface: the same rows" cmp -s "$work/can1.alone.csv" "$work/can1.same.csv"
expect 2 "^kingpin: $work/two.log: --iface can2: no frame on it; the log's interfaces are can0 and can1$" \
  "--iface naming no interface of the log" -- "$kingpin" replay "$front" "$rear" "$work/two.log" --iface can2
expect 2 "^kingpin: $work/can0.log: --iface vcan0: no frame on it; the log's interface is can0$" \
  "--iface naming another interface than a one-bus log's" -- "$kingpin" replay "$front" "$work/can0.log" --iface vcan0
check "replay --help: --iface" bash -c "'$kingpin' replay --help | grep -q -- '--iface'"
summary
