#!/usr/bin/env bash
# The coordinate range every engine supports (+-5000 mm per coordinate, in
# docs/conventions.md): issue 10's scaled FS front corners (x65, x70, x100,
# x1000: a 36 m linkage at x100, where `--engine fixed` reported camber
# +2.008 deg at design and `tables` a 3.94 deg error, both exiting 0) are
# refused by every command with exit 2 and the point at fault; a corner at
# the range's edge (x10) runs, the fixed engine within its budget of the
# double. Usage: coordinate_range.sh KINGPIN SOURCE_DIR
set -u
kingpin=$1
src=$2
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# scaled K: examples/fs_front.toml with every point, the track and the
# table domain times K (the angles are unchanged by scaling).
scaled() {
  awk -v k="$1" '
    function scale(line,   pre, body, post, n, v, i, out) {
      pre = substr(line, 1, index(line, "[")); rest = substr(line, index(line, "[") + 1)
      body = substr(rest, 1, index(rest, "]") - 1); post = substr(rest, index(rest, "]"))
      n = split(body, v, ",")
      for (i = 1; i <= n; i++) out = out (i > 1 ? ", " : "") sprintf("%.6f", v[i] * k)
      return pre out post
    }
    /^(upper_|lower_|tie_rod_|wheel_centre|chassis|arm_point|travel|rack  )/ && /\[/ { print scale($0); next }
    /^track/ { print "track = " 1200 * k; next }
    { print }' "$src/examples/fs_front.toml"
}

for k in 65 70 100 1000; do
  scaled "$k" >"$work/x$k.toml"
  msg=":9: hardpoints.upper_front: lies outside the coordinate range every engine supports: each coordinate within \+-5000 mm"
  # x1000 puts points beyond any file's 100 m: refused as it is read, at the same line.
  [ "$k" = 1000 ] && msg=":9: hardpoints.upper_front: element 1 is -330000.0000: every coordinate must lie within \+-100000 mm"
  expect 2 "^kingpin: $work/x$k.toml$msg" "x$k: sweep refuses it" -- "$kingpin" sweep "$work/x$k.toml" --steps 2
  expect 2 "^kingpin: $work/x$k.toml$msg" "x$k: sweep --engine fixed refuses it" -- \
    "$kingpin" sweep "$work/x$k.toml" --steps 2 --engine fixed
  expect 2 "^kingpin: $work/x$k.toml$msg" "x$k: tables refuses it" -- "$kingpin" tables "$work/x$k.toml"
done

scaled 10 >"$work/x10.toml"
"$kingpin" sweep "$work/x10.toml" --travel=-600:600 --rack=-200:200 --grid --steps 4 >"$work/double.csv"
"$kingpin" sweep "$work/x10.toml" --travel=-600:600 --rack=-200:200 --grid --steps 4 --engine fixed \
  >"$work/fixed.csv"
# Angles (columns 4-8) within 0.002 deg, positions (11-25) within 0.01 mm.
if paste -d, "$work/double.csv" "$work/fixed.csv" | awk -F, 'NR > 1 {
     for (c = 4; c <= 25; c++) { if (c == 9 || c == 10) continue
       d = $c - $(c + NF / 2); if (d < 0) d = -d; if (d > (c <= 8 ? 0.002 : 0.01)) exit 1 }
     n++ } END { exit n != 25 }'; then
  ok "x10: the fixed engine holds the double engine to 0.002 deg and 0.01 mm"
else
  bad "x10: the fixed engine holds the double engine to 0.002 deg and 0.01 mm" \
    "$(paste -d, "$work/double.csv" "$work/fixed.csv" | head -n 3)"
fi
summary
