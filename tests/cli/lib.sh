# Helpers for the CLI tests: each check prints one line; summary() prints
# "N passed, M failed" and returns non-zero on any failure.
pass=0
fail=0

ok() { pass=$((pass + 1)); echo "ok   $1"; }
bad() { fail=$((fail + 1)); echo "FAIL $1"; shift; printf '     %s\n' "$@"; }

# expect CODE REGEX NAME -- COMMAND...: COMMAND exits with CODE and its
# standard error (one line) matches the extended REGEX.
expect() {
  local code=$1 regex=$2 name=$3
  shift 4
  local err status
  err=$("$@" 2>&1 >/dev/null)
  status=$?
  if [ "$status" -ne "$code" ]; then
    bad "$name" "exit status $status, expected $code" "stderr: $err"
  elif ! grep -Eq -- "$regex" <<<"$err"; then
    bad "$name" "stderr does not match /$regex/" "stderr: $err"
  elif [ "$(wc -l <<<"$err")" -ne 1 ]; then
    bad "$name" "error is not one line" "stderr: $err"
  else
    ok "$name"
  fi
}

# expect_short CODE REGEX NAME -- COMMAND...: as expect, and the standard
# error under 1 KB (a huge value from the input is quoted cut, not whole).
expect_short() {
  local code=$1 regex=$2 name=$3
  shift 4
  local err status
  err=$("$@" 2>&1 >/dev/null)
  status=$?
  if [ "${#err}" -ge 1024 ]; then
    bad "$name" "stderr is ${#err} characters, expected under 1024" "stderr starts: ${err:0:300}"
  elif [ "$status" -ne "$code" ]; then
    bad "$name" "exit status $status, expected $code" "stderr: $err"
  elif ! grep -Eq -- "$regex" <<<"$err"; then
    bad "$name" "stderr does not match /$regex/" "stderr: $err"
  elif [ "$(wc -l <<<"$err")" -ne 1 ]; then
    bad "$name" "error is not one line" "stderr: $err"
  else
    ok "$name"
  fi
}

# check NAME CONDITION-COMMAND...: ok when the command succeeds.
check() {
  local name=$1
  shift
  if "$@"; then ok "$name"; else bad "$name" "condition failed: $*"; fi
}

# column FILE NAME: the values of CSV column NAME, one per line (fails when
# there is no such column).
column() {
  awk -F, -v name="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i; if (!c) exit 1; next }
                        { print $c }' "$1"
}

# within A B TOL: |A - B| <= TOL + 1e-4 |B| (A not empty).
within() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { e = a - b; if (e < 0) e = -e; m = b < 0 ? -b : b; exit !(a != "" && e <= t + 1e-4 * m) }'; }

# slope FILE COLUMN SPAN: (row 3 - row 1) / SPAN, for a three-row CSV
# around a point (a central difference).
slope() { column "$1" "$2" | awk -v span="$3" 'NR == 1 { lo = $1 } NR == 3 { printf "%.12g\n", ($1 - lo) / span }'; }

# summary_field FILE LABEL N: the Nth number after LABEL (up to its unit's
# closing parenthesis) on the line that starts with LABEL.
summary_field() { awk -v label="$2" -v n="$3" 'index($0, label) == 1 { sub(/^[^)]*\)/, ""); print $n }' "$1"; }

summary() {
  echo "$pass passed, $fail failed"
  [ "$fail" -eq 0 ]
}
