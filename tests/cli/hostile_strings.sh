#!/usr/bin/env bash
# User strings never become code, and every input value is a number the
# engine can compute with:
#   - file names, log names and --plot paths carrying a quote, a newline,
#     a backquote, '@', '<' and a gnuplot `system` command reach gnuplot
#     as text only: no command runs, the plot lands under its own name, and
#     the title shows the name as it is;
#   - FROM:TO spans whose TO - FROM overflows, and subnormal values, are
#     refused (exit 2) naming the option, never a NaN pose;
#   - two outputs with one path are refused, "-o -" is standard output and
#     "-o ''" is refused.
# Usage: hostile_strings.sh KINGPIN SOURCE_DIR
set -u
kingpin=$1
src=$2
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1

# A name that ends gnuplot's command in every quoting kingpin ever used.
evil=$'c\'"\nsystem "touch PWNED"\n#`touch PWNED2` @x <b>'
cp "$src/examples/fs_car.toml" "$evil.toml"
cp "$src/examples/fs_front.toml" "$evil-front.toml"
"$kingpin" sensors --out "$evil.log" --profile bump --duration 1 --epoch 0 2>/dev/null

# The commands the name carries would touch PWNED or PWNED2 in gnuplot's
# directory (this one).
no_command_ran() { test ! -e PWNED && test ! -e PWNED2 && test ! -e /tmp/PWNED; }
# svg_shows FILE: the SVG is well-formed XML and its title holds the name
# line by line, as text ('<' escaped).
svg_shows() {
  /usr/bin/python3 -c 'import sys, xml.dom.minidom; xml.dom.minidom.parse(sys.argv[1])' "$1" &&
    grep -qF "<text>c'\"</text>" "$1" && grep -qF '<text>system "touch PWNED"</text>' "$1" &&
    grep -qF '<text>#`touch PWNED2` @x &lt;b>' "$1"
}

"$kingpin" vehicle "$evil.toml" --roll=0:1 --steps 2 -o /dev/null --plot "$evil.svg" 2>/dev/null
check "vehicle: a car file's name runs no command" no_command_ran
check "vehicle: the plot lands under the --plot name" test -s "$evil.svg"
check "vehicle: its title shows the name" svg_shows "$evil.svg"
rm -f "$evil.svg"

"$kingpin" sweep "$evil-front.toml" --steps 2 -o /dev/null --plot "$evil.svg" 2>/dev/null
check "sweep: a geometry file's name runs no command" no_command_ran
check "sweep: the plot lands under the --plot name" svg_shows "$evil.svg"
rm -f "$evil.svg"

"$kingpin" replay "$src/examples/fs_front.toml" "$evil.log" -o /dev/null --plot "$evil.svg" 2>/dev/null
check "replay: a log's name runs no command" no_command_ran
check "replay: the plot lands under the --plot name" svg_shows "$evil.svg"

"$kingpin" sweep "$src/examples/fs_front.toml" --steps 2 -o /dev/null --plot "a'"$'\nsystem "touch PWNED"\n#.png' 2>/dev/null
check "--plot path: no command runs" no_command_ran
check "--plot path: the PNG is written under that very name" \
  bash -c 'head -c 4 "$1" | od -c | grep -q "P   N   G"' _ "a'"$'\nsystem "touch PWNED"\n#.png'
check "--plot path: nothing hidden is left beside it" bash -c "! ls -A | grep -q \"^\\\\.a'\""

# A generated header names its geometry file in a comment: the name stays
# in the comment (were its lines code, `system "touch PWNED"` would not
# compile).
"$kingpin" tables "$evil-front.toml" --emit-cpp evil.hpp >/dev/null 2>&1
check "tables --emit-cpp: the header is written" test -s evil.hpp
check "tables --emit-cpp: a file name cannot leave its comment" \
  bash -c 'echo "#include \"evil.hpp\"" | g++ -std=c++17 -fsyntax-only -I . -I "$1/firmware" -x c++ -' _ "$src"
check "tables --emit-cpp: the name is shown, its newlines as %0A" \
  grep -qF "// The real-time tables of c'\"%0Asystem \"touch PWNED\"%0A#" evil.hpp

# --- every input value is finite ------------------------------------------
car="$src/examples/fs_car.toml"
geo="$src/examples/fs_front.toml"
expect 2 "^kingpin: --steer: .*TO - FROM is too large" "vehicle --steer whose span overflows" -- \
  "$kingpin" vehicle "$car" --steer=1e308:-1e308 --steps 1
expect 2 "^kingpin: --rack: .*TO - FROM is too large" "vehicle --rack whose span overflows" -- \
  "$kingpin" vehicle "$car" --rack=1e308:-1e308 --steps 1
expect 2 "^kingpin: --heave: .*TO - FROM is too large" "vehicle --heave whose span overflows" -- \
  "$kingpin" vehicle "$car" --heave=-1.7e308:1.7e308 --steps 1
expect 2 "^kingpin: --heave: .*TO - FROM is too large" "vehicle --heave --summary" -- \
  "$kingpin" vehicle "$car" --heave=-1.7e308:1.7e308 --steps 1 --summary
expect 2 "^kingpin: --rack: .*TO - FROM is too large" "sweep --rack whose span overflows" -- \
  "$kingpin" sweep "$geo" --travel=0:0 --rack=1e308:-1e308 --steps 2
expect 2 "^kingpin: --rack: .*TO - FROM is too large" "sweep --engine fixed" -- \
  "$kingpin" sweep "$geo" --travel=0:0 --rack=1e308:-1e308 --steps 2 --engine fixed
expect 2 "^kingpin: --roll: .*'1e-320' is too close to zero" "a subnormal value says so" -- \
  "$kingpin" vehicle "$car" --roll=1e-320:1e-320
expect 2 "^kingpin: --travel: .*'1e309' is too large" "a value beyond double's range says so" -- \
  "$kingpin" sweep "$geo" --travel=0:1e309
expect 2 "^kingpin: --travel: .*'-inf' is too large" "inf says so" -- \
  "$kingpin" sweep "$geo" --travel=-inf:0
# A span that fits but lies beyond reach is an unreachable pose, not NaN.
expect 3 "^kingpin: .*cannot be reached" "a huge span that fits is out of reach (exit 3)" -- \
  "$kingpin" vehicle "$car" --steer=-8e307:8e307 --steps 1

# --- outputs ----------------------------------------------------------------
expect 2 "^kingpin: --plot same.svg: is also the file of -o same.svg" "sweep -o F --plot F" -- \
  "$kingpin" sweep "$geo" --steps 2 -o same.svg --plot same.svg
expect 2 "^kingpin: --plot same.svg: is also the file of -o ./same.svg" "vehicle -o F --plot ./F" -- \
  "$kingpin" vehicle "$car" --roll=0:1 --steps 2 -o ./same.svg --plot same.svg
expect 2 "^kingpin: --plot same.svg: is also the file of -o" "replay -o F --plot F" -- \
  "$kingpin" replay "$geo" "$evil.log" -o "$work/same.svg" --plot same.svg
check "none of them wrote it" test ! -e same.svg
"$kingpin" sweep "$geo" --steps 2 -o - >dash.csv 2>/dev/null
check "-o - is standard output" test "$(wc -l <dash.csv)" -eq 4
check "and no file named -" test ! -e ./-
expect 2 "^kingpin: .*the file name is empty \(write - for standard output\)" "-o '' is refused" -- \
  "$kingpin" sweep "$geo" --steps 2 -o ""
"$kingpin" sensors --out - --profile bump --duration 0.05 --epoch 0 >dash.log 2>/dev/null
check "sensors --out - is standard output" grep -qE '^\(0000000000\.000000\) vcan0 130#' dash.log
expect 2 "^kingpin: .*the file name is empty" "sensors --out '' is refused" -- \
  "$kingpin" sensors --out "" --profile bump --duration 0.05
"$kingpin" corner "$car" "front right" >fr.toml 2>/dev/null
"$kingpin" corner "$car" front right >fr2.toml 2>/dev/null
check "corner takes \"front right\" as one argument, as tables --corner does" \
  bash -c 'test -s fr.toml && cmp -s fr.toml fr2.toml'
expect 2 "^kingpin: --emit-cpp -: standard output carries the tables' report" "tables --emit-cpp - is refused" -- \
  "$kingpin" tables "$geo" --emit-cpp -
expect 2 "^kingpin: .*the file name is empty" "tables --emit-cpp '' is refused" -- \
  "$kingpin" tables "$geo" --emit-cpp ""
expect 2 "^kingpin: -o -: with --summary" "-o - with --summary is refused" -- \
  "$kingpin" vehicle "$car" --roll=0:1 --steps 2 -o - --summary

summary
