#!/usr/bin/env bash
# The test suites (core, report, App, corpus, GUI) on every FreeCAD version the project supports.
#
#   scripts/run_tests.sh local [SUITE...]
#                                core, report, app, corpus and gui (or the ones named)
#                                with this machine's FreeCAD (corpus: the real profiles
#                                of tests/corpus, run with FreeCAD's App like app; it
#                                skips where the shared corpus is absent)
#   scripts/run_tests.sh all     the same on the host (Debian 12: FreeCAD 0.20), then
#                                inside the Debian roots of $FREECAD_ROOTS (trixie:
#                                FreeCAD 1.0, sid: FreeCAD 1.1; scripts/freecad_root.sh
#                                builds them when missing)
#
# Every suite runs even when an earlier one fails.  Each suite's result is one
# line "FreeCAD <version> <suite>: <pytest summary>"; `all` prints them together,
# then a closing "total: N passed, N failed" line, and fails if anything failed
# (pytest collecting no test counts as a failure).
#
# Called by the Makefile (`make test`, `make test-local`), which provides PYTHON,
# PYTEST, XVFB_RUN, FREECAD and GUI_TIMEOUT.
set -uo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
: "${PYTHON:=/usr/bin/python3}"
: "${PYTEST:=$PYTHON -m pytest -p no:cacheprovider -r fEs}"
: "${XVFB_RUN:=xvfb-run -a -s \"-screen 0 1600x1000x24\"}"
: "${FREECAD:=freecad}"
: "${GUI_TIMEOUT:=900}"
: "${FREECAD_ROOTS:=trixie sid}"
OUT="$ROOT/out"
mkdir -p "$OUT"

freecad_version() {
  dpkg-query -W -f='${Version}' freecad 2>/dev/null | sed 's/+.*//; s/^[0-9]*://' || echo unknown
}

# The summary of a pytest output: "N passed, N failed[, N skipped][, N errors]".
summary() {
  local line passed failed skipped errors
  line="$(grep -E '^=+ .*( passed| failed| error| no tests ran).* in [0-9.]+s' "$1" | tail -n 1)"
  passed="$(grep -oE '[0-9]+ passed' <<<"$line" | grep -oE '[0-9]+' || echo 0)"
  failed="$(grep -oE '[0-9]+ failed' <<<"$line" | grep -oE '[0-9]+' || echo 0)"
  skipped="$(grep -oE '[0-9]+ skipped' <<<"$line" | grep -oE '[0-9]+' || echo 0)"
  errors="$(grep -oE '[0-9]+ errors?' <<<"$line" | grep -oE '[0-9]+' || echo 0)"
  echo "${passed:-0} ${failed:-0} ${skipped:-0} ${errors:-0}"
}

# run_suite NAME RESULTS COMMAND...: run, tee the output, append the result line.
run_suite() {
  local name=$1 results=$2; shift 2
  local log="$OUT/test-$name.log" rc=0
  echo "== $name: $* =="
  "$@" 2>&1 | tee "$log" || rc=$?
  read -r passed failed skipped errors < <(summary "$log")
  local status=passed
  if [ "$rc" -ne 0 ] || [ "$failed" -ne 0 ] || [ "$errors" -ne 0 ] || [ "$passed" -eq 0 ]; then
    status=FAILED
    # a crash or a run that collected nothing counts as one failure
    [ "$failed" -ne 0 ] || [ "$errors" -ne 0 ] || failed=1
  fi
  printf 'FreeCAD %-8s %-5s %s: %d passed, %d failed, %d skipped, %d errors (exit %d)\n' \
    "$(freecad_version)" "$name" "$status" "$passed" "$failed" "$skipped" "$errors" "$rc" >>"$results"
}

# local_suites RESULTS [SUITE...]: core, report, app, corpus, gui (default: all five) here;
# report: the golden tests of the generated docs and data (tests/report).
local_suites() {
  local results=$1; shift
  local suites=("$@")
  [ ${#suites[@]} -ne 0 ] || suites=(core report app corpus gui)
  : >"$results"
  for suite in "${suites[@]}"; do
    case "$suite" in
      core|app|report|corpus) run_suite "$suite" "$results" $PYTEST "tests/$suite" ;;
      gui) run_suite gui "$results" timeout --kill-after=20 "$GUI_TIMEOUT" \
             bash -c "$XVFB_RUN \"\$0\" \"\$1\"" "$FREECAD" "$ROOT/tests/gui/run_gui_tests.py" ;;
      *) echo "unknown suite '$suite' (core, report, app, corpus or gui)" >&2; return 2 ;;
    esac
  done
  cat "$results"
  ! grep -q ' FAILED:' "$results"
}

case "${1:-}" in
  local)
    shift
    local_suites "${EULER_RESULTS:-$OUT/results-local.txt}" "$@"
    ;;
  all)
    # the roots build (network-bound) while the host's suites run
    pids=()
    for suite in $FREECAD_ROOTS; do
      "$ROOT/scripts/freecad_root.sh" ensure "$suite" >"$OUT/root-$suite.log" 2>&1 &
      pids+=("$!")
    done
    local_suites "$OUT/results-host.txt"
    files=("$OUT/results-host.txt")
    i=0
    for suite in $FREECAD_ROOTS; do
      file="$OUT/results-$suite.txt"
      : >"$file"
      files+=("$file")
      if ! wait "${pids[$i]}"; then
        cat "$OUT/root-$suite.log" >&2
        echo "FreeCAD ($suite root) all   FAILED: 0 passed, 1 failed, 0 skipped, 0 errors (root not built)" >"$file"
      else
        echo "== FreeCAD of Debian $suite =="
        "$ROOT/scripts/freecad_root.sh" run "$suite" make --no-print-directory test-local \
          EULER_RESULTS="$file" || true
        [ -s "$file" ] || echo "FreeCAD ($suite root) all   FAILED: 0 passed, 1 failed, 0 skipped, 0 errors (no result)" >"$file"
      fi
      i=$((i + 1))
    done
    echo
    echo "== results =="
    cat "${files[@]}"
    total_passed=0 total_failed=0
    while read -r p f; do
      total_passed=$((total_passed + p)); total_failed=$((total_failed + f))
    done < <(sed -nE 's/.*: ([0-9]+) passed, ([0-9]+) failed.*/\1 \2/p' "${files[@]}")
    echo "total: $total_passed passed, $total_failed failed"
    ! grep -q ' FAILED:' "${files[@]}"
    ;;
  *)
    echo "usage: $0 local|all" >&2
    exit 2
    ;;
esac
