#!/usr/bin/env bash
# The mps2-an385 images have no heap. Two checks:
# - the images as built: no allocator is in them, and nothing calls sbrk;
# - the guard that keeps it so: with the exact link options the firmware
#   image was linked with (read from the build), a probe that calls
#   malloc, calloc or new fails to link, and the same probe without them
#   links.
# Usage: check_no_heap.sh SOURCE_DIR [CROSS_BUILD_DIR]
set -euo pipefail
src=$1
build=${2:-$src/build/cortex-m3}
source "$(dirname "$0")/cross_build.sh"
cross_build "$src" "$build"
pass=0 fail=0
ok() { echo "ok   $*"; pass=$((pass + 1)); }
bad() { echo "FAIL $*"; fail=$((fail + 1)); }

# librdimon's system calls share one section, so its _sbrk rides along
# with write(); nothing may call it (a call would have been wrapped).
allocators='^(malloc|_malloc_r|calloc|_calloc_r|realloc|_realloc_r|free|_free_r|memalign|_memalign_r|_Znw.*|_Zna.*|_Zdl.*|_Zda.*)$'
for elf in "$build"/tests/target/*.elf; do
  found=$(arm-none-eabi-nm "$elf" | awk '{ print $NF }' | grep -E "$allocators" || true)
  calls=$(arm-none-eabi-objdump -d "$elf" | grep -E '<_?sbrk(_r)?>$' || true)
  if [ -z "$found" ] && [ -z "$calls" ]; then
    ok "$(basename "$elf") holds no allocator and calls no sbrk"
  else
    bad "$(basename "$elf") holds $found and calls: $calls"
  fi
done

# The image's own link options, minus its map file.
options=$(awk '/^build tests\/target\/kingpin_image.elf:/ { on = 1 } on && /^  LINK_FLAGS = / { sub(/^  LINK_FLAGS = /, ""); print; exit }' "$build/build.ninja" |
  sed 's/-Wl,-Map=[^ ]*//')
case "$options" in
  *--wrap=malloc*) ok "the image links with the heap guard" ;;
  *) bad "the image's link options have no heap guard: $options" ;;
esac
objects=$(ls "$build"/hal/CMakeFiles/kingpin_board_mps2_an385.dir/mps2_an385/*.obj)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
probe() {  # probe NAME BODY: links an image whose image_main() runs BODY
  printf '#include <stdlib.h>\n#include <unistd.h>\nvoid* volatile g_sink;\nnamespace kingpin::board { int image_main() { %s write(1, "x", 1); return 0; } }\n' "$2" >"$work/$1.cpp"
  arm-none-eabi-g++ -mcpu=cortex-m3 -mthumb -Os -fno-exceptions -fno-rtti -c "$work/$1.cpp" -o "$work/$1.o"
  # shellcheck disable=SC2086  # the options are a list of words
  arm-none-eabi-g++ -mcpu=cortex-m3 -mthumb $options "$work/$1.o" $objects -o "$work/$1.elf" >"$work/$1.log" 2>&1
}
if probe plain ""; then ok "a program without the heap links"; else bad "a program without the heap does not link:"; cat "$work/plain.log"; fi
for case in "malloc:g_sink = malloc(16);" "new:g_sink = new int[4];" "calloc:g_sink = calloc(4, 4);"; do
  name=${case%%:*}
  if probe "$name" "${case#*:}"; then
    bad "a program using $name linked"
  elif grep -q "undefined reference to \`__wrap_" "$work/$name.log"; then
    ok "a program using $name fails to link: $(grep -o "undefined reference to \`__wrap_[a-z_]*'" "$work/$name.log" | head -n 1)"
  else
    bad "a program using $name failed for another reason:"; cat "$work/$name.log"
  fi
done
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
