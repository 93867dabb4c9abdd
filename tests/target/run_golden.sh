#!/usr/bin/env bash
# Runs the golden computations (fixed-point arithmetic, the solver, tables,
# the module) on x86-64 and on a Cortex-M3 (QEMU's mps2-an385) and requires
# byte-identical output.
# Usage: run_golden.sh SOURCE_DIR GOLDEN_HOST [CROSS_BUILD_DIR]
set -euo pipefail
src=$1
host_golden=$2
build=${3:-$src/build/cortex-m3}
source "$(dirname "$0")/cross_build.sh"
cross_build "$src" "$build"
elf=$build/tests/target/golden_mps2.elf
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$host_golden" >"$work/x86_64.txt"
timeout 120 qemu-system-arm -M mps2-an385 -nographic -monitor none -serial none \
  -semihosting-config enable=on,target=native -kernel "$elf" >"$work/cortex_m3.txt" 2>"$work/qemu.txt"
pass=0 fail=0
lines=$(wc -l <"$work/x86_64.txt")
if [ "$lines" -lt 50 ] || ! grep -q '^end$' "$work/x86_64.txt"; then
  echo "FAIL the host golden run is incomplete ($lines lines)"; fail=$((fail + 1))
elif cmp -s "$work/x86_64.txt" "$work/cortex_m3.txt"; then
  echo "ok   $lines lines of raw fixed-point results identical on x86-64 and Cortex-M3"
  pass=$((pass + 1))
else
  echo "FAIL outputs differ:"; diff "$work/x86_64.txt" "$work/cortex_m3.txt" | head -n 20
  cat "$work/qemu.txt"; fail=$((fail + 1))
fi
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
