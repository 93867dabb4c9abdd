# Sourced by the target scripts: configures and builds the cortex-m3 preset
# into a build directory of the caller's choosing (each host build tree
# passes its own, so parallel trees never share one), printing the build's
# output only when it fails.  Usage: cross_build SOURCE_DIR BUILD_DIR
cross_build() {
  local log
  log=$(mktemp)
  if ! { cmake --preset cortex-m3 -S "$1" -B "$2" && cmake --build "$2"; } >"$log" 2>&1; then
    echo "FAIL the cortex-m3 build in $2:"; tail -n 40 "$log"; rm -f "$log"
    echo "0 passed, 1 failed"
    exit 1
  fi
  rm -f "$log"
}
