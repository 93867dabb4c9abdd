#!/usr/bin/env bash
# The mps2-an385 images link without a heap: the board's link options wrap
# every allocator entry point to an undefined symbol. This links a probe
# with those options twice, and requires that a program calling malloc, or
# using new, fails to link while the same program without them links.
# Usage: check_no_heap.sh SOURCE_DIR
set -euo pipefail
src=$1
cd "$src"
cmake --preset cortex-m3 >/dev/null
cmake --build --preset cortex-m3 >/dev/null
board=build/cortex-m3/hal/CMakeFiles/kingpin_board_mps2_an385.dir/mps2_an385
objects=$(ls "$board"/*.obj)
# The options the images link with, from the board's CMake.
options=(-mcpu=cortex-m3 -mthumb -Wl,--gc-sections -nostartfiles --specs=nano.specs --specs=rdimon.specs
  -Thal/mps2_an385/mps2_an385.ld)
for s in $(sed -n '/set(heap_entry_points/,/)/p' hal/CMakeLists.txt | tr -d '()' | sed 's/set heap_entry_points//'); do
  options+=("-Wl,--wrap=$s")
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pass=0 fail=0
probe() {  # probe NAME BODY: links a main() with BODY; prints the linker's verdict
  printf '#include <stdlib.h>\n#include <unistd.h>\nvoid* volatile g_sink;\nnamespace kingpin::board { int image_main() { %s write(1, "x", 1); return 0; } }\n' "$2" >"$work/$1.cpp"
  arm-none-eabi-g++ -mcpu=cortex-m3 -mthumb -Os -fno-exceptions -fno-rtti -c "$work/$1.cpp" -o "$work/$1.o"
  arm-none-eabi-g++ "${options[@]}" "$work/$1.o" $objects -o "$work/$1.elf" >"$work/$1.log" 2>&1
}
if probe plain ""; then ok=1; else ok=0; fi
if [ $ok -eq 1 ]; then echo "ok   a program without the heap links"; pass=$((pass + 1));
else echo "FAIL a program without the heap does not link:"; cat "$work/plain.log"; fail=$((fail + 1)); fi
for case in "malloc:g_sink = malloc(16);" "new:g_sink = new int[4];" "calloc:g_sink = calloc(4, 4);"; do
  name=${case%%:*}
  if probe "$name" "${case#*:}"; then
    echo "FAIL a program using $name linked"; fail=$((fail + 1))
  elif grep -q "undefined reference to \`__wrap_" "$work/$name.log"; then
    echo "ok   a program using $name fails to link: $(grep -o "undefined reference to \`__wrap_[a-z_]*'" "$work/$name.log" | head -n 1)"
    pass=$((pass + 1))
  else
    echo "FAIL a program using $name failed for another reason:"; cat "$work/$name.log"; fail=$((fail + 1))
  fi
done
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
