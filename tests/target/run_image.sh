#!/usr/bin/env bash
# The firmware image on its target: cross-builds kingpin_image.elf, runs it
# on QEMU's mps2-an385 and the host build of the same program on x86-64, and
# requires: both pass their self-checks (exit 0); the transcript starts with
# the geometry it was built from and is otherwise rx/tx frames in cansend
# syntax; the two transcripts are identical byte for byte (every frame the
# target emits is what the host emits for the same input); and the tables
# built on the target are bit-identical to the host's.
# Usage: run_image.sh SOURCE_DIR IMAGE_HOST [CROSS_BUILD_DIR]
set -euo pipefail
src=$1
image_host=$2
build=${3:-$src/build/cortex-m3}
source "$(dirname "$0")/cross_build.sh"
cross_build "$src" "$build"
elf=$build/tests/target/kingpin_image.elf
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/target" "$work/host"
pass=0 fail=0
ok() { echo "ok   $*"; pass=$((pass + 1)); }
bad() { echo "FAIL $*"; fail=$((fail + 1)); }

set +e
(cd "$work/target" && timeout 600 qemu-system-arm -M mps2-an385 -nographic -monitor none -serial none \
  -semihosting-config enable=on,target=native -kernel "$elf" >transcript.txt 2>notes.txt)
target_status=$?
(cd "$work/host" && "$image_host" >transcript.txt 2>notes.txt)
host_status=$?
set -e
for side in target host; do
  status=${side}_status
  if [ "${!status}" -eq 0 ] && grep -q 'self-checks passed' "$work/$side/notes.txt"; then
    ok "the $side run passed its self-checks: $(tail -n 1 "$work/$side/notes.txt")"
  else
    bad "the $side run exited ${!status}:"; sed 's/^/     /' "$work/$side/notes.txt" | head -n 30
  fi
done

t=$work/target/transcript.txt
first=$(head -n 1 "$t")
path=${first#geometry }
if [ "$first" != "$path" ] && [ -f "$src/$path" ]; then
  ok "first line names the geometry: $first"
else
  bad "first line is not 'geometry PATH' of an existing file: $first"
fi
rx=$(grep -c '^rx ' "$t" || true)
tx=$(grep -c '^tx ' "$t" || true)
malformed=$(tail -n +2 "$t" | grep -cvE '^(rx|tx) [0-9A-F]{3}#([0-9A-F]{2}){0,8}$' || true)
if [ "$malformed" -eq 0 ] && [ "$rx" -gt 500 ] && [ "$tx" -gt 500 ]; then
  ok "$rx rx and $tx tx lines, all in cansend syntax"
else
  bad "$malformed malformed lines; $rx rx, $tx tx"
fi
if cmp -s "$t" "$work/host/transcript.txt"; then
  ok "every frame is identical on Cortex-M3 and x86-64 ($(wc -l <"$t") lines)"
else
  bad "the transcripts differ:"; diff "$t" "$work/host/transcript.txt" | head -n 20
fi
size=$(stat -c %s "$work/target/tables.bin" 2>/dev/null || echo 0)
if [ "$size" -gt 40000 ] && cmp -s "$work/target/tables.bin" "$work/host/tables.bin"; then
  ok "the four corners' tables built on the target are bit-identical to the host's ($size bytes)"
else
  bad "tables.bin differs or is missing (target $size bytes)"
fi
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
