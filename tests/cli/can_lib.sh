# Helpers for the CAN CLI tests (sensors, decode, replay), on top of lib.sh
# (whose check and column they use).

# crc8 BYTE...: CRC-8/SAE-J1850 (poly 0x1D, init 0xFF, xor-out 0xFF) of
# the bytes (decimal or 0x..), bit by bit, written from the DBC's comment.
crc8() {
  local c=255 b i
  for b in "$@"; do
    c=$((c ^ b))
    for i in 1 2 3 4 5 6 7 8; do
      if ((c & 128)); then c=$(((c << 1 ^ 0x1D) & 255)); else c=$(((c << 1) & 255)); fi
    done
  done
  echo $((c ^ 255))
}

# e2e_frame ID B0 B1 B2 B3 B4 B5 B6: "ID#B0..B6CRC", the CRC over the ID's
# two little-endian bytes then payload bytes 0..6 (hex arguments).
e2e_frame() {
  local id=$1 out="" b
  shift
  local args=($((0x$id & 255)) $((0x$id >> 8)))
  for b in "$@"; do
    args+=($((0x$b)))
    out+=$b
  done
  printf '%s#%s%02X' "$id" "$out" "$(crc8 "${args[@]}")"
}
