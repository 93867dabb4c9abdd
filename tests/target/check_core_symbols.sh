#!/usr/bin/env bash
# Cross-builds the core for Cortex-M3 (the cortex-m3 preset) and fails if its
# objects reference the heap, floating-point helpers or exception machinery.
# Usage: check_core_symbols.sh SOURCE_DIR [CROSS_BUILD_DIR]
set -euo pipefail
src=$1
build=${2:-$src/build/cortex-m3}
source "$(dirname "$0")/cross_build.sh"
cross_build "$src" "$build"
lib=$build/firmware/libkingpin_firmware.a
[ -f "$lib" ] || { echo "FAIL: $lib not built"; exit 1; }
undefined=$(arm-none-eabi-nm -u -A "$lib" | awk '{print $NF}' | sort -u)
forbidden='^(malloc|free|calloc|realloc|_Znw.*|_Zna.*|_Zdl.*|_Zda.*|__aeabi_[df].*|__(add|sub|mul|div|fix|float|extend|trunc)[sd]f.*|__cxa_.*|__gxx_personality.*|_Unwind_.*|__aeabi_unwind.*|abort|exit|printf|puts|_write|_sbrk)$'
bad=$(grep -E "$forbidden" <<<"$undefined" || true)
pass=0 fail=0
if [ -n "$bad" ]; then
  echo "FAIL the core references forbidden symbols:"; echo "$bad" | sed 's/^/     /'
  fail=$((fail + 1))
else
  echo "ok   no heap, floating-point helper or exception symbol in $(basename "$lib")"
  pass=$((pass + 1))
fi
# The check itself must be able to fail: a probe object that allocates and
# uses a double is caught by the same pattern.
probe=$(mktemp -d)
trap 'rm -rf "$probe"' EXIT
printf 'double f(double a, int n) { return a / n; }\nint* g() { return new int(1); }\n' >"$probe/p.cpp"
arm-none-eabi-g++ -mcpu=cortex-m3 -mthumb -fno-exceptions -c "$probe/p.cpp" -o "$probe/p.o"
if arm-none-eabi-nm -u "$probe/p.o" | awk '{print $NF}' | grep -Eq "$forbidden"; then
  echo "ok   the pattern catches a probe that uses double and new"
  pass=$((pass + 1))
else
  echo "FAIL the pattern misses the probe's double and new"
  fail=$((fail + 1))
fi
arm-none-eabi-size -t "$lib" | tail -n 1 | awk '{print "core size on target: " $1 " bytes of code, " $2 " data, " $3 " bss"}'
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
