#!/usr/bin/env bash
# kingpin bridge on a real vcan under bad traffic: corrupted CRCs, wrong
# DLCs, repeated and jumping alive counters, not-available values, unknown
# IDs, extended and remote frames, error frames; a stalled sensor (its
# corner at 10 Hz with Valid = 0); the interface taken down and up, then
# deleted and re-created, mid-stream. The bridge keeps running, says what
# happened, resumes, stops cleanly on SIGTERM, and its counters account for
# every input frame (received = used + rejected, nothing dropped).
# Usage (inside run_in_vcan.sh): bridge_faults.sh KINGPIN SOURCE_DIR
set -u
kingpin=$1
src=$2
. "$(dirname "$0")/lib.sh"
work=$(mktemp -d)
trap 'kill "$bridge_pid" "$capture_pid" 2>/dev/null; [ -n "${KINGPIN_KEEP:-}" ] || rm -rf "$work"' EXIT
[ -n "${KINGPIN_KEEP:-}" ] && echo "work: $work"
now() { date +%s.%N; }
# turns_per_second FROM_TURNS TO_TURNS FROM_TIME TO_TIME
turns_per_second() { awk -v a="$1" -v b="$2" -v s="$3" -v e="$4" 'BEGIN { printf "%.0f", (b - a) / (e - s) }'; }
# A loop that waits up to 10 ms a turn takes at most 100 turns a second when
# nothing comes (fewer on a busy machine); a spin takes thousands even with a
# sliver of a CPU. The margin is for the signals' own wake-ups.
max_idle_turns_per_s=130
# sent_count FILE: N of kingpin sensors' "N frames sent" summary (0 without one).
sent_count() { sed -En 's/^kingpin sensors: ([0-9]+) frames sent.*/\1/p' "$1" | grep . || echo 0; }

# Everything is made before the bridge starts.
"$py" "$frames" faults-log "$VCAN" "$work/faults.log" "$work/faults.json" --repeat 3
"$py" "$frames" stream-log "$VCAN" "$work/stall.log" --sent "$work/sent_stall.csv" --cycles 150 \
  --stall FL:40:110 --split "75:$work/stall_2.log"
for s in a b c; do
  "$py" "$frames" stream-log "$VCAN" "$work/stream_$s.log" --sent "$work/sent_$s.csv" --cycles 40
done
mapfile -t bad_crc < <("$py" "$frames" frame 0x121:1.00:0)
bad_crc=${bad_crc[0]%??}00
expected=$("$py" -c "
import json; e = json.load(open('$work/faults.json'))
print(e['rx'], e['used'], e['rejected'], e['crc'], e['counter'], e['lost'], e['error_frames'])")
read -r f_rx f_used f_rejected f_crc f_counter f_lost f_errors <<<"$expected"

# "any": the capture survives the interface being deleted
start_capture "$work/dump.log" any  # "any" keeps capturing while the interface is away
start_bridge "$work/bridge" --front "$src/examples/fs_front.toml" --rear "$src/examples/fs_rear.toml" \
  --stats 0.5

# --- bad traffic: canplayer, then cansend ------------------------------------------
canplayer -t -g 0 -I "$work/faults.log"
check "canplayer sent the bad traffic" test $? -eq 0
cansend "$VCAN" 20000010#0000080000000000  # error frame: protocol violation
cansend "$VCAN" "$bad_crc"                 # a CRC of zero
cansend "$VCAN" 120#R                      # remote: filtered
cansend "$VCAN" 00000121#00                # extended: filtered
cansend "$VCAN" 5A5#DEADBEEF               # unknown: filtered
extra_rx=2 extra_rejected=2 extra_crc=1
error_frames=$((f_errors + 1))
# What the bridge reads is counted as the script goes: each part ends once
# the bridge has read and answered all of it and every sensor has timed out
# (quiesce), not after a sleep, so that the next part's frames start new
# alive-counter sequences and the ModuleStatus counters are complete,
# however busy the machine is.
k_frames=0 k_used=0 k_rejected=0 k_crc=0 k_lost=0 stall2_frames=0 stream_frames=0
sent_rx() { echo $((f_rx + extra_rx + k_frames + stall2_frames + stream_frames)); }
quiesce "$(sent_rx)" "the bridge went quiet after the bad traffic"
sensors_from=$quiet_at

# --- kingpin sensors' own faults, once it exists ---------------------------------
if has_command sensors; then
  if "$kingpin" sensors --iface "$VCAN" --profile bump --rate 100 --duration 0.5 --corrupt 3 --drop 2 \
    >"$work/sensors.out" 2>&1; then
    ok "kingpin sensors --corrupt 3 --drop 2"
    # Each corrupted frame is rejected, and its sensor's next frame is a jump.
    k_frames=$(sent_count "$work/sensors.out")
    k_used=$((k_frames - 3)) k_rejected=3 k_crc=3 k_lost=$((2 + 3))
  else
    bad "kingpin sensors --corrupt 3 --drop 2" "$(cat "$work/sensors.out")"
  fi
  quiesce "$(sent_rx)" "the bridge went quiet after kingpin sensors --corrupt"
  stall2_from=$quiet_at
  if "$kingpin" sensors --iface "$VCAN" --profile lap --duration 1.3 --stall FL --stall-at 0.4 \
    >"$work/stall2.out" 2>&1; then
    ok "kingpin sensors --stall FL"
  else
    bad "kingpin sensors --stall FL" "$(cat "$work/stall2.out")"
  fi
  stall2_frames=$(sent_count "$work/stall2.out")
  # Its silence lasts until the module has said so (FL among them).
  quiesce "$(sent_rx)" "the bridge went quiet after kingpin sensors --stall"
  stall2_to=$quiet_at
else
  note "kingpin sensors is not there yet: its fault injection is not tested"
fi

# --- a stalled sensor, in real time -------------------------------------------------
# In two parts, each in real time: FL stalls in the first (the others go
# on), and the second begins once the module has reported FL silent, so
# that its silence is one the module has seen, however late anything ran
# here; FL comes back in the second, 350 ms in.
stall_from=$(now)
canplayer -I "$work/stall.log"
check "canplayer played the stall's first part in real time" test $? -eq 0
stream_frames=$(wc -l <"$work/stall.log")
await_silent "$(sent_rx)" "the module reported FL's stall" FL
canplayer -I "$work/stall_2.log"
check "canplayer played the stall's second part in real time" test $? -eq 0
stream_frames=$((stream_frames + $(wc -l <"$work/stall_2.log")))
await_bridge_read "$(sent_rx)"  # and answered: its counters come after the answers' send
stall_to=$(now)
quiesce "$(sent_rx)" "the bridge went quiet after the stall"

# --- the interface down and up, then away and back, mid-stream -----------------------
# (Before a step that would discard what the bridge has not read yet, it
# has read everything.)
canplayer -t -g 0 -I "$work/stream_a.log"
stream_frames=$((stream_frames + $(wc -l <"$work/stream_a.log")))
quiesce "$(sent_rx)" "the bridge went quiet before the interface went down"
down_at=$(now)
ip link set "$VCAN" down
sleep 0.2
down_t0=$(now)
down_turns0=$(bridge_turns)
sleep 1
down_turns1=$(bridge_turns)
down_t1=$(now)
check "cansend fails while the interface is down" bash -c "! cansend $VCAN 120#00 2>/dev/null"
ip link set "$VCAN" up
sleep 0.3
b_from=$(now)
canplayer -t -g 0 -I "$work/stream_b.log"
check "canplayer sent after the interface came back up" test $? -eq 0
stream_frames=$((stream_frames + $(wc -l <"$work/stream_b.log")))
await_bridge_read "$(sent_rx)"  # and answered: its counters come after the answers' send
b_to=$(now)
quiesce "$(sent_rx)" "the bridge went quiet before the interface went away"
check "the bridge survived the interface going down" kill -0 "$bridge_pid"
del_at=$(now)
ip link del "$VCAN"
sleep 0.2
gone_t0=$(now)
gone_turns0=$(bridge_turns)
sleep 1
gone_turns1=$(bridge_turns)
gone_t1=$(now)
check "the bridge survived the interface going away" kill -0 "$bridge_pid"
ip link add dev "$VCAN" type vcan && ip link set up "$VCAN"
# The bridge has reopened the interface once its ModuleStatus is on it.
module_status_seen() { timeout 120 candump -n 1 "$VCAN,2F0:7FF" >/dev/null; }
check "the bridge reopened the re-created interface" module_status_seen
c_from=$(now)
canplayer -t -g 0 -I "$work/stream_c.log"
check "canplayer sent on the re-created interface" test $? -eq 0
stream_frames=$((stream_frames + $(wc -l <"$work/stream_c.log")))
await_bridge_read "$(sent_rx)"
c_to=$(now)
quiesce "$(sent_rx)" "the bridge went quiet at the end"

stop_bridge TERM
end_capture

# --- the bridge's end ---------------------------------------------------------------
check "SIGTERM stops the bridge with status 0" test "$bridge_status" -eq 0
check "a one-line summary on stdout" \
  grep -Eq '^kingpin bridge: frames in [0-9]+ .*rejected [0-9]+.*dropped.*out [0-9]+' "$work/bridge.out"
check "--stats printed the summary periodically" test "$(grep -c 'frames in' "$work/bridge.err")" -ge 9
check "the link going down was reported" grep -Eiq 'down' "$work/bridge.err"
check "the interface going away was reported" grep -Eiq 'gone|no such device' "$work/bridge.err"
# No busy loop while it waits: counted in the bridge's own turns between two
# SIGUSR1 reports (CPU time would be the machine's load, not the bridge's).
down_rate=$(turns_per_second "$down_turns0" "$down_turns1" "$down_t0" "$down_t1")
gone_rate=$(turns_per_second "$gone_turns0" "$gone_turns1" "$gone_t0" "$gone_t1")
check "no busy loop while the interface is down ($down_rate turns/s)" \
  test "$down_turns0" -ge 0 -a "$down_turns1" -ge "$down_turns0" -a "$down_rate" -le "$max_idle_turns_per_s"
check "no busy loop while the interface is away ($gone_rate turns/s)" \
  test "$gone_turns0" -ge 0 -a "$gone_turns1" -ge "$gone_turns0" -a "$gone_rate" -le "$max_idle_turns_per_s"
check "each recovery was reported" test "$(grep -ci 'again' "$work/bridge.err")" -ge 2
reports=$(grep -vc 'frames in' "$work/bridge.err")  # (the SIGUSR1 lines are summaries too)
check "no report storm ($reports lines besides the summaries)" test "$reports" -le 10
if [ "$reports" -gt 10 ]; then grep -v 'frames in' "$work/bridge.err" | head -n 5; fi

read_stats "$work/bridge.json"
inputs=$("$py" - "$work/dump.log" "$VCAN" "$frames" <<'PY'
import sys
sys.path.insert(0, __import__("os").path.dirname(sys.argv[3]))
import canframes as c
print(sum(1 for ts, i, can_id, flags, d in c.read_dump(sys.argv[1], sys.argv[2])
          if c.passes_bridge_filter(can_id, flags) and "err" not in flags))
PY
)
want_rx=$(sent_rx)
want_used=$((f_used + k_used + stall2_frames + stream_frames))
want_rejected=$((f_rejected + extra_rejected + k_rejected))
check "the capture lost nothing" test "$(grep -c DROPCOUNT "$work/dump.log")" -eq 0
check "the bus carried the frames sent ($((inputs + error_frames)) = $want_rx)" \
  test $((inputs + error_frames)) -eq "$want_rx"
check "received = used + rejected + dropped ($s_rx = $s_used + $s_rejected + $s_dropped_kernel)" \
  test "$s_rx" -eq $((s_used + s_rejected + s_dropped_kernel))
check "the bridge received every frame for it ($s_rx of $want_rx), the kernel dropped none" \
  test "$s_rx" -eq "$want_rx" -a "$s_dropped_kernel" -eq 0

# What the module must have counted, from the bus's own record of the frames
# (canframes.py expect-counts): exact, except where a sender was held up for
# over 30 ms between two frames of a sensor, so that a timeout may have begun
# a new alive-counter sequence (a repeat or a jump then counts as neither):
# whether the bridge ticked meanwhile is the machine's business. The capture
# lacks the error frames (candump without -e); they are rejected.
model() { eval "$("$py" "$frames" expect-counts "$work/dump.log" --iface "$VCAN" "${quiet_args[@]}" "$@")"; }
in_range() { [ "$2" -le "$1" ] && [ "$1" -le "$3" ]; }
range() { if [ "$1" -eq "$2" ]; then echo "$1"; else echo "$1..$2"; fi; }
model --before "$sensors_from"
[ "$m_ambiguous_lo" -eq 0 ] || note "bad traffic: $m_ambiguous_lo frames after a sender was held up over 30 ms"
# (Checks that the bus carried the faults meant, so that the counts below
# are tested at all.)
check "the bad traffic on the bus: $m_crc_lo CRC errors, $m_counter_hi repeated counters, $m_lost_hi frames lost" \
  test "$m_crc_lo" -eq $((f_crc + extra_crc)) -a "$m_counter_hi" -eq "$f_counter" -a "$m_lost_hi" -eq "$f_lost"
pycheck check-status "bad traffic" "$work/dump.log" --iface "$VCAN" --before "$sensors_from" \
  --crc "$m_crc_lo:$m_crc_hi" --counter "$m_counter_lo:$m_counter_hi" --dropped "$m_lost_lo:$m_lost_hi"
model
[ "$m_ambiguous_lo" -eq 0 ] || note "in all: $m_ambiguous_lo frames after a sender was held up over 30 ms"
check "all the traffic on the bus: $m_rx_lo frames, $m_crc_lo CRC errors, $m_counter_hi repeated counters, $m_lost_hi lost" \
  test "$m_rx_lo" -eq "$inputs" -a "$m_crc_lo" -eq $((f_crc + extra_crc + k_crc)) \
  -a "$m_counter_hi" -eq "$f_counter" -a "$m_lost_hi" -eq $((f_lost + k_lost))
check "the frames used as made ($want_used within $(range "$m_used_lo" "$m_used_hi"))" \
  in_range "$want_used" "$m_used_lo" "$m_used_hi"
check "the frames rejected as made ($want_rejected within $(range $((m_rejected_lo + error_frames)) $((m_rejected_hi + error_frames))))" \
  in_range "$want_rejected" $((m_rejected_lo + error_frames)) $((m_rejected_hi + error_frames))
check "used: every good frame ($s_used of $(range "$m_used_lo" "$m_used_hi"))" in_range "$s_used" "$m_used_lo" "$m_used_hi"
check "rejected: every bad frame ($s_rejected of $(range $((m_rejected_lo + error_frames)) $((m_rejected_hi + error_frames))))" \
  in_range "$s_rejected" $((m_rejected_lo + error_frames)) $((m_rejected_hi + error_frames))
pycheck check-status "end" "$work/dump.log" --iface "$VCAN" \
  --crc "$m_crc_lo:$m_crc_hi" --counter "$m_counter_lo:$m_counter_hi" --dropped "$m_lost_lo:$m_lost_hi"

# --- what it sent -------------------------------------------------------------------
pycheck check-e2e "bus" "$work/dump.log" --iface "$VCAN" --segment "0:$down_at" \
  --segment "$b_from:$del_at" --segment "$c_from:$c_to"
pycheck check-stall "canplayer stall" "$work/dump.log" --iface "$VCAN" --corner FL \
  --after "$stall_from" --before "$stall_to"
if [ -n "${stall2_from:-}" ]; then
  pycheck check-stall "kingpin sensors stall" "$work/dump.log" --iface "$VCAN" --corner FL \
    --after "$stall2_from" --before "$stall2_to" --to-end
fi
pycheck check-answered "after down/up" "$work/dump.log" --iface "$VCAN" --sent "$work/sent_b.csv" \
  --after "$b_from" --before "$b_to"
pycheck check-answered "after delete/re-create" "$work/dump.log" --iface "$VCAN" \
  --sent "$work/sent_c.csv" --after "$c_from" --before "$c_to"
summary
