#!/usr/bin/env bash
# Runs a command where a real vcan0 exists: this machine's own kernel when
# `modprobe vcan` works, else a User-Mode Linux guest (Debian's
# user-mode-linux, whose modules include vcan) that sees this machine's
# files through hostfs. Returns the command's exit status.
# Usage: run_in_vcan.sh COMMAND [ARGS...]   (COMMAND sees $VCAN, e.g. vcan0)
set -euo pipefail

if [ $# -eq 0 ]; then echo "usage: $0 COMMAND [ARGS...]" >&2; exit 2; fi
for a in "$@"; do
  case "$a" in *[[:space:]\'\"\\]*) echo "$0: arguments must not contain spaces or quotes: $a" >&2; exit 2 ;; esac
done

# The host's own SocketCAN, when it has one.
if [ "${KINGPIN_VCAN_FORCE_UML:-0}" != 1 ] && modprobe vcan 2>/dev/null; then
  name=kpvcan$$
  ip link add dev "$name" type vcan
  ip link set up "$name"
  trap 'ip link del "$name" 2>/dev/null || true' EXIT
  VCAN=$name "$@"
  exit $?
fi

uml=$(command -v linux.uml || command -v linux || true)
[ -n "$uml" ] || { echo "$0: no vcan here and no User-Mode Linux (apt-get install user-mode-linux)" >&2; exit 1; }
work=$(mktemp -d /tmp/kingpin-uml.XXXXXX)
trap 'rm -rf "$work"' EXIT
cmd=$(printf '%s ' "$@")
cat >"$work/init" <<INIT
#!/bin/sh
# PID 1 of the guest: mount what tools need, bring up vcan0, run, record.
export PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin
export HOME=/root VCAN=vcan0 KINGPIN_IN_UML=1
# Power off through the kernel's SysRq (a new machine has no poweroff
# program: that comes with an init system).
halt_guest() { echo o >/proc/sysrq-trigger; sleep 10; }
mount -t proc proc /proc
mount -t sysfs sysfs /sys
# /dev is the guest kernel's own devtmpfs: add what programs expect there
# (/dev/fd for process substitution, /dev/stderr for >/dev/stderr).
ln -sf /proc/self/fd /dev/fd
ln -sf /proc/self/fd/0 /dev/stdin
ln -sf /proc/self/fd/1 /dev/stdout
ln -sf /proc/self/fd/2 /dev/stderr
mkdir -p /dev/shm && mount -t tmpfs tmpfs /dev/shm 2>/dev/null
modules=/usr/lib/uml/modules/\$(uname -r)/kernel
for m in net/can/can.ko net/can/can-raw.ko drivers/net/can/dev/can-dev.ko drivers/net/can/vcan.ko; do
  insmod \$modules/\$m || { echo "insmod \$m failed"; echo 1 >$work/status; halt_guest; }
done
ip link add dev vcan0 type vcan && ip link set up vcan0
cd $PWD
# Through a pipe (a command reopening /dev/stdout must not truncate the
# file); processes it leaves behind get a second to finish, then go.
{ $cmd; echo \$? >$work/status; } 2>&1 | cat >$work/out &
reader=\$!
while [ ! -s $work/status ] && kill -0 \$reader 2>/dev/null; do sleep 0.1; done
i=0
while kill -0 \$reader 2>/dev/null && [ \$i -lt 10 ]; do sleep 0.1; i=\$((i + 1)); done
kill -9 -1 2>/dev/null
halt_guest
INIT
chmod +x "$work/init"
# The guest's console is discarded: the command's output is in $work/out.
timeout "${KINGPIN_UML_TIMEOUT:-1800}" "$uml" mem=512M root=/dev/root rootfstype=hostfs rootflags=/ rw \
  init="$work/init" con=null con0=null,fd:2 quiet </dev/null >/dev/null 2>"$work/console" || true
cat "$work/out" 2>/dev/null || true
if [ ! -s "$work/status" ]; then
  echo "$0: the User-Mode Linux guest did not finish; its console:" >&2
  tail -n 20 "$work/console" >&2
  exit 1
fi
exit "$(cat "$work/status")"
