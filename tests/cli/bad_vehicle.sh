#!/usr/bin/env bash
# Every bad vehicle file gets a one-line error naming the file, line, key
# and problem, and exit status 2. Usage: bad_vehicle.sh KINGPIN SOURCE_DIR
set -u
kingpin=$1
src=$2
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
base="$src/examples/fs_car.toml"
end=$(($(wc -l <"$base") + 1))  # the first line of anything appended

# case NAME SED-SCRIPT REGEX [APPEND]: the base file edited by SED-SCRIPT
# (then APPEND added at its end) must fail with "kingpin: FILE" then REGEX.
case_() {
  local name=$1 script=$2 regex=$3 append=${4:-} file="$work/$1.toml"
  sed -e "$script" "$base" >"$file"
  [ -n "$append" ] && printf '%s\n' "$append" >>"$file"
  if cmp -s "$file" "$base"; then bad "$name" "the edit changed nothing"; return; fi
  expect 2 "^kingpin: $file$regex" "$name" -- "$kingpin" vehicle "$file" --roll=0:1 --steps 1
}

expect 0 "" "the base file itself is good" -- "$kingpin" vehicle "$base" --roll=0:1 --steps 1
case_ frame_same_axis 's/^left    = "+y"/left = "+x"/' \
  ':17: frame.left: "\+x" is the axis frame.forward already names \("\+x"\): forward, left and up must be a signed permutation'
case_ frame_unsigned 's/^up      = "+z"/up = "z"/' ':18: frame.up: expected "\+x", "-x", "\+y", "-y", "\+z" or "-z", got "z"'
case_ frame_not_a_string 's/^up      = .*/up = 3/' ':18: frame.up: expected a string'
case_ frame_missing_key '/^left    =/d' ':15: frame.left: missing key'
case_ frame_unknown_key '/^ground/a origin = 0' ':20: frame.origin: unknown key'
case_ no_front '/^\[front\./,/^\[rear.hardpoints\]/{/^\[rear.hardpoints\]/!d}' ': \[front\]: missing table'
case_ no_vehicle '/^\[vehicle\]/,/^rack_ratio/d' ': \[vehicle\]: missing table'
case_ no_cg_height '/^cg_height/d' ':21: vehicle.cg_height: missing key'
case_ cg_twice '/^cg_height/a cg_from_front = 800.0' ':24: vehicle.cg_from_front: give cg_from_front or front_weight_share, not both'
case_ cg_outside 's/^front_weight_share.*/cg_from_front = 1600.0/' \
  ':24: vehicle.cg_from_front: must lie between the axles \(0 .. 1530.021 mm behind the front one\)'
case_ share_as_percent 's/^front_brake_share .*/front_brake_share = 65/' \
  ':25: vehicle.front_brake_share: must lie within 0..1 \(a fraction, not %\)'
case_ brakes_word 's/^front_brakes .*/front_brakes = "middle"/' ':26: vehicle.front_brakes: expected "inboard" or "outboard", got "middle"'
case_ wheelbase_twice 's/^# wheelbase.*/wheelbase = 1500.0/' \
  ':22: vehicle.wheelbase: 1500.000 mm, but the wheel centres are 1530.021 mm apart: leave it out'
case_ vehicle_unknown_key '/^cg_height/a mass = 300' ':24: vehicle.mass: unknown key'
case_ unknown_point '/^upper_rear       = \[-120/a spring = [1, 2, 3]' ':35: front.hardpoints.spring: unknown key'
case_ missing_point '/^upper_rear       = \[-120/d' ':32: front.hardpoints.upper_rear: missing key'
case_ short_point 's/^upper_rear       = \[-120.*/upper_rear = [-120, 270]/' \
  ':34: front.hardpoints.upper_rear: expected an array of 3 numbers .*got 2 elements'
case_ rear_rack '' ":$end: rear.rack: unknown key \(expected one of hardpoints, wheel, damper, tables, right\)" \
  $'[rear.rack]\naxis = [0.0, 1.0, 0.0]'
case_ right_rack '' ":$end: front.right.rack: unknown key \(expected one of hardpoints, wheel, damper\)" \
  $'[front.right.rack]\naxis = [0.0, 1.0, 0.0]'
case_ right_missing_point '' ":$end: front.right.hardpoints.upper_rear: missing key" \
  $'[front.right.hardpoints]\nupper_front = [100.0, -270.0, 290.0]'
case_ contact_patch_off_ground '/^static_camber = -1.0/a radius = 226.0' \
  ":41: front.hardpoints.wheel_centre: the front left contact patch \(from the wheel centre, front.wheel and the radius\) lies 2.034 mm above the ground; it must be on it within 1 mm"
# The right wheel's own radius puts its contact patch 1.6 mm above the
# left's: the error names that radius, the key at fault.
case_ sides_at_two_heights 's/^static_camber = -1.0 .*/static_camber = -1.0\nradius = 228.834731/' \
  ":$((end + 4)): front.right.wheel.radius: the front right wheel meets the ground 1.600 mm above the left; left and right must meet it at one height within 1 mm" \
  $'[front.right.wheel]\nstatic_camber = -1.0\nstatic_toe = 0.0\nradius = 227.234731'
case_ left_wheel_on_the_right 's/^left    = "+y"/left    = "-y"/' \
  ":41: front.hardpoints.wheel_centre: the front left contact patch lies [0-9.]+ mm right of the car's centre plane: the left wheel must be on the left"
case_ rear_ahead 's/^forward = "+x"/forward = "-x"/' \
  ":60: rear: its wheel centres are not behind the front ones"
case_ coincident 's/^lower_ball_joint = \[   5.0.*/lower_ball_joint = [-130.0, 240.0, 125.0]/' \
  ":38: front.hardpoints.lower_ball_joint: coincides with front.hardpoints.lower_rear \(0.0000 mm apart; .*\) \(the front left wheel\)$"
right_points=$(sed -n '/^\[front.hardpoints\]/,/^wheel_centre/p' "$base" | sed -e 's/^\[front.hardpoints\].*/[front.right.hardpoints]/' \
  -e 's/\[ *\([-0-9.]*\), *\([0-9.]*\),/[\1, -\2,/' -e 's/^lower_ball_joint .*/lower_ball_joint = [-130.0, -240.0, 125.0]/')
case_ coincident_right '' \
  ":$((end + 6)): front.right.hardpoints.lower_ball_joint: coincides with front.right.hardpoints.lower_rear .*\(the front right wheel, in the right side's mirrored frame\)$" \
  "$right_points"
# The right's own hard points, its wheel centre 2 mm low, the left's [wheel]
# without a radius: one tyre, the left's radius, so the right's contact
# patch is 2 mm below the ground (it used to take a radius from its own
# wheel centre and pass).
right_low=$(sed -n '/^\[front.hardpoints\]/,/^wheel_centre/p' "$base" | sed -e 's/^\[front.hardpoints\].*/[front.right.hardpoints]/' \
  -e 's/\[ *\([-0-9.]*\), *\([0-9.]*\),/[\1, -\2,/' -e 's/^wheel_centre .*/wheel_centre = [0.0, -596.020245, 226.0]/')
case_ right_wheel_centre_low '' \
  ":$((end + 9)): front.right.hardpoints.wheel_centre: the front right contact patch \(from the wheel centre, front.wheel and the radius\) lies -2.000 mm above the ground" \
  "$right_low"
# With the left's radius putting its patch 0.8 mm low, a right wheel centre
# 1.3 mm high: each within 1 mm of the ground, 1.3 mm apart.
case_ right_wheel_centre_high 's/^static_camber = -1.0 .*/static_camber = -1.0\nradius = 228.834731/' \
  ":$((end + 10)): front.right.hardpoints.wheel_centre: the front right wheel meets the ground 1.300 mm above the left" \
  "$(sed -e 's/226.0\]$/229.3]/' <<<"$right_low")"
sed -e '$r /dev/stdin' "$base" >"$work/right_08.toml" <<<"$(sed -e 's/226.0\]$/227.2]/' <<<"$right_low")"
expect 0 "" "a right wheel centre 0.8 mm low is within the 1 mm" -- "$kingpin" vehicle "$work/right_08.toml" --roll=0:1 --steps 1
case_ ratio_without_rack '/^\[front.rack\]/,/^axis/d;/^rack   = /d' ':30: vehicle.rack_ratio: the front axle has no \[front.rack\] to move'
# Magnitudes: every length between 10 mm and 100 m, every coordinate within
# 100 m of the origin, a rack ratio between 1 and 1000 mm per turn (a CG
# 1e-300 mm high once gave 5.5e303 % anti-dive).
for v in 1e-300 0.5 1e300; do
  case_ "cg_height_$v" "s/^cg_height .*/cg_height = $v/" \
    ':23: vehicle.cg_height: must lie within 10..100000 mm above the ground'
done
case_ wheelbase_huge '/^\[rear.hardpoints\]/,$d;s/^# wheelbase.*/wheelbase = 1e308/' \
  ':22: vehicle.wheelbase: must lie within 10..100000 mm'
for v in 1e-300 0.5 -1e308; do
  case_ "rack_ratio_$v" "s/^rack_ratio .*/rack_ratio = $v/" \
    ':30: vehicle.rack_ratio: must lie within 1..1000 mm per steering-wheel turn, either sign'
done
case_ point_huge 's/^upper_front      = \[ 100.0,/upper_front = [1e300,/' \
  ':33: front.hardpoints.upper_front: element 1 is 1.0000e\+300: every coordinate must lie within \+-100000 mm \(100 m\) of the origin'
case_ wheel_centre_far 's/^wheel_centre     = \[   0.0, 596.020245/wheel_centre = [0.0, 1e12/' \
  ':41: front.hardpoints.wheel_centre: element 2 is 1.0000e\+12: every coordinate must lie within'
case_ ground_far 's/^ground  = 0.0 .*/ground = -1e300/' ':19: frame.ground: must lie within \+-100000 mm'
case_ radius_tiny '/^static_camber = -1.0/a radius = 0.001' ':45: front.wheel.radius: must lie within 10..100000 mm'
case_ tables_huge 's/^travel = \[-60.0, 60.0\]/travel = [-1e300, 60.0]/' \
  ":57: front.tables.travel: -1e\\+300 mm is beyond the tables' limit of \\+-10000 mm"
case_ syntax_error 's/^upper_front      = \[ 100.0.*/upper_front = [1, 2/' ':3[34]: TOML syntax error'
expect 2 "^kingpin: $work/none.toml: cannot open vehicle file" "missing file" -- "$kingpin" vehicle "$work/none.toml" --roll=0:1
expect 2 "^kingpin: $work/syntax_error.toml:3[34]: TOML syntax error" "kingpin corner: the same errors" -- \
  "$kingpin" corner "$work/syntax_error.toml" front
# Issue 17, item 10: a string of 10 MB is quoted cut (40 characters and
# "..."), so the error stays under 1 KB and still names the file, the line
# and the key.
big=$(head -c 10000000 /dev/zero | tr '\0' a)
printf '%s\n' "$big" >"$work/big.txt"
a40=$(printf 'a%.0s' $(seq 40))
# with_big REGEX LINE: the base file with the lines matching REGEX replaced
# by LINE, whose BIG is the 10 MB string (too long for a sed argument).
with_big() { awk -v re="$1" -v line="$2" 'NR == FNR { big = $0; next }
  $0 ~ re { l = line; sub(/BIG/, big, l); print l; next } { print }' "$work/big.txt" "$base"; }
with_big '^up      = ' 'up = "BIG"' >"$work/huge_axis.toml"
expect_short 2 "^kingpin: $work/huge_axis.toml:18: frame\.up: expected \"\+x\", \"-x\", \"\+y\", \"-y\", \"\+z\" or \"-z\", got \"$a40\.\.\.\"$" \
  "a 10 MB frame.up: cut" -- "$kingpin" vehicle "$work/huge_axis.toml" --roll=0:1 --steps 1
with_big '^front_brakes ' 'front_brakes = "BIG"' >"$work/huge_brakes.toml"
expect_short 2 "^kingpin: $work/huge_brakes.toml:26: vehicle\.front_brakes: expected \"inboard\" or \"outboard\", got \"$a40\.\.\.\"$" \
  "a 10 MB front_brakes: cut" -- "$kingpin" vehicle "$work/huge_brakes.toml" --roll=0:1 --steps 1
{ sed '/^ground/q' "$base"; printf '"%s" = 0\n' "$big"; sed '1,/^ground/d' "$base"; } >"$work/huge_frame_key.toml"
expect_short 2 "^kingpin: $work/huge_frame_key.toml:20: frame\.$a40\.\.\.: unknown key" \
  "a 10 MB key in [frame]: cut" -- "$kingpin" vehicle "$work/huge_frame_key.toml" --roll=0:1 --steps 1
summary
