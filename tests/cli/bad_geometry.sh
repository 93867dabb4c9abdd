#!/usr/bin/env bash
# Every bad geometry file gets a one-line error naming the file, line, key
# and problem, and exit status 2. Usage: bad_geometry.sh KINGPIN
set -u
kingpin=$1
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
base="$here/base_geometry.toml"

# case NAME SED-SCRIPT REGEX: the base file edited by SED-SCRIPT must fail
# with "kingpin: FILE" followed by REGEX (":LINE: key: problem").
case_() {
  local name=$1 script=$2 regex=$3 file="$work/$1.toml"
  sed -e "$script" "$base" >"$file"
  if cmp -s "$file" "$base"; then bad "$name" "sed script changed nothing"; return; fi
  expect 2 "^kingpin: $file$regex" "$name" -- "$kingpin" sweep "$file" --steps 2
}

expect 0 "" "the base file itself is good" -- "$kingpin" sweep "$base" --steps 2
case_ missing_key '/^upper_rear /d' ':4: hardpoints.upper_rear: missing key'
case_ missing_table '/^\[wheel\]/,/^static_toe/d' ': \[wheel\]: missing table'
case_ extra_key '/^static_toe/a spring_rate = 30' ':18: wheel.spring_rate: unknown key'
case_ extra_table '$a [extra]' ':33: extra: unknown key'
case_ not_a_number 's/^upper_front .*/upper_front = ["a", 290, 100]/' \
  ':5: hardpoints.upper_front: expected an array of 3 numbers.*element 1 is not a number'
case_ string_scalar 's/^static_camber.*/static_camber = "-1"/' ':16: wheel.static_camber: expected a number'
case_ nan_point 's/^upper_front .*/upper_front = [nan, 290, 100]/' ':5: hardpoints.upper_front: .*element 1 is nan'
case_ inf_scalar 's/^static_camber.*/static_camber = inf/' ':16: wheel.static_camber: expected a finite number, got inf'
case_ short_point 's/^tie_rod_outer .*/tie_rod_outer = [-45, 160]/' ':12: hardpoints.tie_rod_outer: .*got 2 elements'
case_ syntax_error 's/^upper_front .*/upper_front = [-330, 290/' ':6: TOML syntax error: .*array'
case_ coincident 's/^lower_ball_joint .*/lower_ball_joint = [-360, 125, -130]/' \
  ':10: hardpoints.lower_ball_joint: coincides with hardpoints.lower_rear'
case_ zero_pivot_axis 's/^upper_rear .*/upper_rear = [-330, 290, 100]/' \
  ':6: hardpoints.upper_rear: zero-length pivot axis'
case_ ball_joint_on_axis 's/^upper_ball_joint .*/upper_ball_joint = [-330, 285, -10]/' \
  ":7: hardpoints.upper_ball_joint: lies on its wishbone's pivot axis"
case_ tro_on_kingpin 's/^tie_rod_outer .*/tie_rod_outer = [-27.5, 217.5, -2.5]/' \
  ':12: hardpoints.tie_rod_outer: lies on the steering axis'
case_ steering_axis_down 's/^upper_ball_joint .*/upper_ball_joint = [-35, 100, -10]/' \
  ':7: hardpoints.upper_ball_joint: must be above hardpoints.lower_ball_joint'
case_ contact_point_off 's/^wheel_centre .*/wheel_centre = [2, 228, 0]/' \
  ':13: hardpoints.wheel_centre: inconsistent design position'
case_ radius_inconsistent '/^static_toe/a radius = 300' \
  ':13: hardpoints.wheel_centre: inconsistent design position'
case_ radius_negative '/^static_toe/a radius = -228' ':18: wheel.radius: must be positive'
case_ camber_range 's/^static_camber.*/static_camber = 60/' ':16: wheel.static_camber: must lie strictly within \+-45 degrees$'
# 45 itself is refused (the check is |angle| < 45): the message says so.
case_ camber_45 's/^static_camber.*/static_camber = -45.0/' ':16: wheel.static_camber: must lie strictly within \+-45 degrees$'
case_ rack_axis_zero 's/^axis.*/axis = [0, 0, 0]/' ':20: rack.axis: must not be the zero vector'
case_ track_negative 's/^track.*/track = -1200/' ':23: vehicle.track: must be positive'
case_ damper_arm 's/^arm .*/arm = "middle"/' ':27: damper.arm: expected "lower" or "upper"'
case_ damper_missing '/^arm_point/d' ':25: damper.arm_point: missing key'
case_ damper_zero 's/^arm_point.*/arm_point = [-250, 480, -10]/' ':28: damper.arm_point: coincides with damper.chassis'
case_ damper_on_axis 's/^arm_point.*/arm_point = [-360, 122.5, -5]/' \
  ":28: damper.arm_point: lies on its wishbone's pivot axis"
case_ tables_rack_unsteered '/^\[rack\]/,/^axis/d' \
  ':30: tables.rack: the corner has no \[rack\] table'
case_ tables_reversed 's/^travel.*/travel = [60.0, -60.0]/' ':31: tables.travel: min must be less than max'
# Numbers are read as written or refused: an integer a double cannot hold
# is not silently 0 (so never passes the +-45 degree check as 0).
case_ inexact_scalar 's/^static_toe.*/static_toe = 9007199254740993/' \
  ':17: wheel.static_toe: 9007199254740993 cannot be held exactly \(integers must lie within \+-2\^53'
case_ inexact_point 's/^lower_front .*/lower_front = [-360, 120, 9007199254740993]/' \
  ':8: hardpoints.lower_front: element 3, 9007199254740993 cannot be held exactly'
case_ inexact_travel 's/^travel.*/travel = [-9007199254740993, 60]/' \
  ':31: tables.travel: element 1, -9007199254740993 cannot be held exactly'
sed 's/^track.*/track = 9007199254740992/' "$base" >"$work/exact_limit.toml"
expect 0 "" "2^53 itself is exact" -- "$kingpin" sweep "$work/exact_limit.toml" --steps 2

# toml++ recurses once per part of a dotted key or header: a hostile key
# is refused before parsing instead of overflowing the stack (SIGSEGV).
long_key=$(printf 'a.%.0s' $(seq 39999))a
{ cat "$base"; echo "$long_key = 1"; } >"$work/deep_key.toml"
expect 2 "^kingpin: $work/deep_key.toml:33: a\.a\.a\.a\.a\.a\.a\.a\.a\.\.\.: a dotted key or table name of 40000 parts \(kingpin's files have at most 4; the limit is 8\)$" \
  "a key of 40000 parts" -- "$kingpin" sweep "$work/deep_key.toml" --steps 2
{ cat "$base"; echo "[$long_key]"; } >"$work/deep_header.toml"
expect 2 "^kingpin: $work/deep_header.toml:33: a\.a.*: a dotted key or table name of 40000 parts" \
  "a header of 40000 parts" -- "$kingpin" sweep "$work/deep_header.toml" --steps 2
case_ nine_part_key '$a a.b.c.d.e.f.g.h.i = 1' ':33: a.b.c.d.e.f.g.h.i...: a dotted key or table name of 9 parts'
case_ eight_part_key '$a a.b.c.d.e.f.g.h = 1' ':33: tables.a: unknown key'
case_ nested_arrays 's/^axis.*/axis = [[[[[[[[[1]]]]]]]]]/' \
  ":20: arrays or inline tables nested 9 deep \\(kingpin's files need 1; the limit is 8\\)"
# Messages that blame the right thing.
sed 's/^axis.*/axis = [1e200, 1e200, 0]/' "$base" >"$work/huge_axis.toml"
sed 's/^axis.*/axis = [1, 1, 0]/' "$base" >"$work/unit_axis.toml"
check "a rack axis of huge components is a direction like any other" \
  cmp -s <("$kingpin" sweep "$work/huge_axis.toml" --rack=-5:5 --steps 2 2>&1) \
         <("$kingpin" sweep "$work/unit_axis.toml" --rack=-5:5 --steps 2 2>&1)
case_ huge_coordinate 's/^upper_front .*/upper_front = [1e308, 290, 100]/' ':5: hardpoints.upper_front: '
case_ huge_table_travel 's/^travel.*/travel = [-1e300, 1e300]/' \
  ":31: tables.travel: -1e\\+300 mm is beyond the tables' limit of \\+-10000 mm"
expect 2 "^kingpin: $work/huge_table_travel.toml:31: tables.travel: -1e\\+300 mm is beyond" \
  "tables refuses a huge tables.travel with its line" -- "$kingpin" tables "$work/huge_table_travel.toml"
mkdir "$work/dir.toml"
expect 2 "^kingpin: $work/dir.toml: cannot open geometry file: Is a directory$" "a directory" -- \
  "$kingpin" sweep "$work/dir.toml"
expect 2 "^kingpin: $work/none.toml: cannot open geometry file: No such file or directory$" \
  "a missing file, with the reason" -- "$kingpin" sweep "$work/none.toml"
case_ point_huge 's/^upper_front .*/upper_front = [-330, 1e300, 100]/' \
  ':5: hardpoints.upper_front: element 2 is 1.0000e\+300: every coordinate must lie within \+-100000 mm \(100 m\) of the origin'
case_ radius_tiny '/^static_toe/a radius = 1e-300' ':18: wheel.radius: must lie within 10..100000 mm'
case_ wheel_centre_low 's/^wheel_centre .*/wheel_centre = [-3.979755, 5, 0]/' \
  ':13: hardpoints.wheel_centre: must lie 10..100000 mm above the ground \(the default radius is its height / cos\(static_camber\)\)'
expect 2 "^kingpin: $work/none.toml: cannot open geometry file" "missing file" -- \
  "$kingpin" sweep "$work/none.toml"
# Issue 17, item 10: a key of 10 MB is quoted cut (40 characters and
# "..."), so the error stays under 1 KB and still names the file, the line
# and the key.
big=$(head -c 10000000 /dev/zero | tr '\0' a)
a40=$(printf 'a%.0s' $(seq 40))
{ cat "$base"; printf '"%s" = 1\n' "$big"; } >"$work/huge_key.toml"
expect_short 2 "^kingpin: $work/huge_key.toml:33: tables\.$a40\.\.\.: unknown key \(expected one of travel, rack\)$" \
  "a 10 MB key in [tables]: cut" -- "$kingpin" sweep "$work/huge_key.toml" --steps 2
{ printf '"%s" = "%s"\n' "$big" "$big"; cat "$base"; } >"$work/huge_top_key.toml"
expect_short 2 "^kingpin: $work/huge_top_key.toml:1: $a40\.\.\.: unknown key \(tables are hardpoints, " \
  "a 10 MB key at the top: cut" -- "$kingpin" sweep "$work/huge_top_key.toml" --steps 2
{ printf '"x\\u0001%s" = 1\n' "$big"; cat "$base"; } >"$work/control_key.toml"
expect_short 2 "^kingpin: $work/control_key.toml:1: x\\\\x01a{38}\.\.\.: unknown key" \
  "a key with a control character: escaped and cut" -- "$kingpin" sweep "$work/control_key.toml" --steps 2
summary
