# Helpers for the vcan tests (sourced; run inside tests/vcan/run_in_vcan.sh,
# which provides $VCAN): the CLI tests' ok/bad/summary, a bus capture, the
# bridge in the background, and canframes.py's checks as test lines.
vcan_here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
. "$vcan_here/../cli/lib.sh"
py=/usr/bin/python3
frames="$vcan_here/canframes.py"

# check NAME CONDITION-COMMAND...
check() {
  local name=$1
  shift
  if "$@"; then ok "$name"; else bad "$name" "condition failed: $*"; fi
}

# note TEXT: an informative line, not a check.
note() { echo "     $*"; }

# pycheck SUBCOMMAND ARGS...: canframes.py's "ok NAME" / "FAIL NAME<TAB>detail"
# lines become checks; anything else it prints is shown.
pycheck() {
  local out status line name
  out=$("$py" "$frames" "$@" 2>&1)
  status=$?
  while IFS= read -r line; do
    case "$line" in
      "ok "*) ok "${line#ok }" ;;
      "FAIL "*)
        name=${line#FAIL }
        bad "${name%%$'\t'*}" "${name#*$'\t'}"
        ;;
      "") ;;
      *) note "$line" ;;
    esac
  done <<<"$out"
  [ "$status" -eq 0 ] || bad "canframes.py $1 ran" "exit status $status"
}

# In the User-Mode Linux guest the machine is ours: let sockets have big
# receive buffers (the capture must keep everything a burst brings).
if [ "${KINGPIN_IN_UML:-0}" = 1 ]; then
  echo 67108864 >/proc/sys/net/core/rmem_max 2>/dev/null || true
fi

# Captures begin and end at marker frames (ID 0x7EE, which no test sends
# otherwise and the bridge's filters keep out): a capture has begun once a
# marker came back through candump, and holds everything sent before the
# marker that ends it. No quiet-time exit and no sleep guesses how long
# anything takes on this machine. The markers are taken out of the file.
marker_id=7EE

# start_capture FILE [SPEC]: candump -L of every frame on SPEC (default
# $VCAN; "any" survives the interface being deleted; IFACE,ID:MASK,...
# filters, to which the marker's is added) into FILE, line-buffered, with a
# 32 MB buffer and drop monitoring (DROPCOUNT lines); returns once it is
# listening. end_capture ends it.
start_capture() {
  capture_file=$1
  local spec=${2:-$VCAN}
  capture_iface=${spec%%,*}
  [ "$capture_iface" != any ] || capture_iface=$VCAN
  [ "$spec" = "${spec#*,}" ] || spec="$spec,$marker_id:7FF"
  stdbuf -oL candump -d -L -r 33554432 "$spec" >"$1" 2>"$1.err" &
  capture_pid=$!
  await_marker 5354415254 "the capture began (candump listening)"  # "START"
}

# await_marker HEX NAME: sends marker HEX (again every 0.1 s) until candump
# has written it, for up to 120 s; a failed check NAME otherwise.
await_marker() {
  local i
  for i in $(seq 1200); do
    cansend "$capture_iface" "$marker_id#$1" 2>/dev/null
    grep -q " $capture_iface $marker_id#$1\$" "$capture_file" && return 0  # ours, not another test's
    sleep 0.1
  done
  bad "$2" "no marker $marker_id#$1 back from candump in 120 s"
  return 1
}

# end_capture: once everything to capture is on the bus (the bridge
# stopped), the end marker; then candump stops and the markers go.
end_capture() {
  await_marker 454E44 "the capture ended at its marker"  # "END"
  kill -INT "$capture_pid" 2>/dev/null
  wait "$capture_pid" 2>/dev/null
  grep -v " $marker_id#" "$capture_file" >"$capture_file.tmp"
  mv "$capture_file.tmp" "$capture_file"
}

# start_bridge PREFIX ARGS...: kingpin bridge --iface $VCAN ARGS in the
# background, stdout to PREFIX.out, stderr to PREFIX.err, --stats-json
# PREFIX.json; returns once its first ModuleStatus is on the bus.
start_bridge() {
  local prefix=$1
  shift
  "$kingpin" bridge --iface "$VCAN" --stats-json "$prefix.json" "$@" >"$prefix.out" 2>"$prefix.err" &
  bridge_pid=$!
  bridge_err=$prefix.err
  if ! timeout 120 candump -n 1 "$VCAN,2F0:7FF" >/dev/null; then
    bad "the bridge started" "no ModuleStatus within 120 s" "$(cat "$prefix.err")"
  fi
}

# bridge_read: frames in, from the bridge's newest counters line (0 before one).
bridge_read() { sed -En 's/.*frames in ([0-9]+) .*/\1/p' "$bridge_err" | tail -n 1 | grep . || echo 0; }

# await_bridge_read N: until the bridge has read N frames (asked with SIGUSR1
# every 0.2 s), up to 10 minutes: before anything that would discard what it
# has not read yet (stopping it, deleting its interface). A failed check
# otherwise.
await_bridge_read() {
  local i
  for i in $(seq 3000); do
    [ "$(bridge_read)" -ge "$1" ] && return 0
    kill -USR1 "$bridge_pid" 2>/dev/null
    sleep 0.2
  done
  bad "the bridge read the $1 frames sent to it" "it read $(bridge_read) in 10 minutes"
  return 1
}

# await_silent N NAME [CORNER...]: once the bridge has read the N frames
# sent to it (await_bridge_read), until the capture holds, after that, a
# report of silence (Alignment with Valid = 0, SensorFault = 1) from each
# CORNER (default all four) and then a ModuleStatus: the module has timed
# out each of those sensors, whatever this machine's speed (its clock
# follows the bus, so no sleep would promise that). Up to 10 minutes; a
# failed check NAME otherwise. Needs the capture to hold Alignment and
# ModuleStatus frames.
await_silent() {
  local n=$1 name=$2 from size i
  shift 2
  await_bridge_read "$n" || return 1
  size=$(stat -c %s "$capture_file")
  from=$(date +%s.%N)
  for i in $(seq 3000); do
    silent_since "$from" "$size" "${*:-FL FR RL RR}" && return 0
    sleep 0.2
  done
  bad "$name" "no report of silence from ${*:-FL FR RL RR} and a ModuleStatus after $from"
  return 1
}

# quiesce N NAME: await_silent N NAME for every corner. Then everything sent
# has been answered and counted, and every sensor has timed out (its next
# frame begins a new alive-counter sequence; the rack's too when its last
# frame came before a corner's). Sets quiet_at (the time then) and adds it
# to quiet_args (canframes.py expect-counts --quiet).
quiet_args=()
quiesce() {
  await_silent "$1" "$2" || return 1
  quiet_at=$(date +%s.%N)
  quiet_args+=(--quiet "$quiet_at")
}

# silent_since TIME OFFSET CORNERS: the capture, from byte OFFSET on, holds
# after TIME a report of silence from each of CORNERS (e.g. "FL FR"), then
# a ModuleStatus. (awk: a Python start takes seconds in the guest.)
silent_since() {
  tail -c +"$(($2 + 1))" "$capture_file" | awk -v from="$1" -v iface="$capture_iface" -v corners="$3" '
    BEGIN {
      split("FL FR RL RR", all, " ")
      for (k = 1; k <= 4; k++) id_of[all[k]] = "22" (k - 1)
      want = split(corners, c, " ")
      for (k = 1; k <= want; k++) wanted[id_of[c[k]]] = 1
    }
    $2 != iface { next }
    { ts = substr($1, 2, length($1) - 2) + 0; if (ts <= from) next
      split($3, f, "#"); id = f[1]; data = f[2] }
    (id in wanted) && length(data) == 16 {
      flags = index("0123456789ABCDEF", substr(data, 13, 1)) - 1  # byte 6, high nibble
      if (flags % 4 == 2 && !(id in seen)) { seen[id] = 1; n++ }  # SensorFault 1, Valid 0
      next
    }
    id == "2F0" && n == want { found = 1; exit }
    END { exit !found }'
}

# bridge_turns: the bridge's loop count now (SIGUSR1 makes it print its
# counters to standard error); -1 when no new line comes within 60 s.
bridge_turns() {
  local lines i
  lines=$(wc -l <"$bridge_err")
  kill -USR1 "$bridge_pid" 2>/dev/null
  for i in $(seq 600); do
    if [ "$(wc -l <"$bridge_err")" -gt "$lines" ]; then
      sed -En 's/.*; ([0-9]+) turns$/\1/p' "$bridge_err" | tail -n 1
      return
    fi
    sleep 0.1
  done
  echo -1
}

# stop_bridge [SIGNAL]: stops it (SIGINT by default); its exit status in
# bridge_status.
stop_bridge() {
  kill -"${1:-INT}" "$bridge_pid" 2>/dev/null
  wait "$bridge_pid"
  bridge_status=$?
}

# read_stats FILE: the --stats-json fields as shell variables s_rx, s_used,
# s_rejected, s_dropped_kernel, s_tx, s_tx_errors, s_p50, s_p99, s_max
# (all -1 when the file is missing or malformed).
read_stats() {
  eval "$("$py" - "$1" <<'PY'
import json, sys
keys = ["rx", "used", "rejected", "dropped_kernel", "tx", "tx_errors"]
try:
    d = json.load(open(sys.argv[1]))
    vals = [d[k] for k in keys] + [d["latency_us"][k] for k in ("p50", "p99", "max")]
    assert all(isinstance(v, int) for v in vals)
except Exception:
    vals = [-1] * 9
for k, v in zip(keys + ["p50", "p99", "max"], vals):
    print("s_%s=%d" % (k, v))
PY
)"
}

# json_is_as_specified FILE: exactly the keys of the issue, in its order.
json_is_as_specified() {
  "$py" - "$1" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
assert list(d) == ["rx", "used", "rejected", "dropped_kernel", "tx", "tx_errors", "latency_us"], list(d)
assert list(d["latency_us"]) == ["p50", "p99", "max"], list(d["latency_us"])
PY
}

# count_inputs DUMP: the sensor frames (standard data frames of 0x120..0x123
# and 0x130) in a candump -L file.
count_inputs() { grep -Ec '^\([0-9.]+\) [^ ]+ (12[0-3]|130)#' "$1"; }

# has_command NAME: kingpin has the subcommand NAME.
has_command() { "$kingpin" "$1" --help >/dev/null 2>&1; }
