#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, docs/fuzzing.md) in build-asan with
# clang and runs each for SECONDS_PER_TARGET seconds (default 30) on a copy
# of its seed corpus, so that a run never grows the repository's corpus.
# Prints per target the executions, exec/s and the coverage libFuzzer
# reached (cov: edges, ft: features); fails when a target crashes, hangs or
# allocates beyond the limits, naming the reproducer.
#   scripts/fuzz.sh            # every target, 30 s each
#   scripts/fuzz.sh 20         # 20 s each (CI)
#   SEAPROP_FUZZ_TARGETS="stl_reader series_csv" scripts/fuzz.sh 60
#   SEAPROP_FUZZ_KEEP=1 scripts/fuzz.sh   # keep the grown corpora (path printed)
# Reproduce a crash: build-asan/fuzz/<target>_fuzzer <reproducer> (docs/fuzzing.md).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
build_dir=build-asan
targets=(case_loader case_overrides stl_reader offsets_table series_csv case_service run_service worker_service)
[ -n "${SEAPROP_FUZZ_TARGETS:-}" ] && read -r -a targets <<< "$SEAPROP_FUZZ_TARGETS"

# The limits every target runs under. A request the server accepts is at
# most 64 MiB (limits.message_bytes), an artifact 32 MiB; fuzz inputs are a
# few KB, so a single allocation over 256 MB is one sized from the input's
# content rather than its length (an unbounded allocation); 2 GB of RSS in
# all, 5 s for one input (the slowest legitimate input, an offsets table of
# 257 × 100 faired and meshed, takes 0.9 s).
limits=(-rss_limit_mb=2048 -malloc_limit_mb=256 -timeout=5)

start=$SECONDS
# The ASan + UBSan build of scripts/sanitize.sh (clang, -O1, libFuzzer's
# hooks in every library), configured by that script so that the two share
# one build-asan: after a sanitizer pass only the fuzzers' own files compile.
SEAPROP_SANITIZE_CONFIGURE_ONLY=1 bash scripts/sanitize.sh address
# One target for all: `--target a b c` would build them one after another.
build_targets=(fuzzers)
[ -n "${SEAPROP_FUZZ_TARGETS:-}" ] && build_targets=("${targets[@]/%/_fuzzer}")
cmake --build "$build_dir" -j"$(nproc)" --target "${build_targets[@]}"
echo "fuzz: built ${#targets[@]} targets in $((SECONDS - start)) s"

work=$(mktemp -d)
[ "${SEAPROP_FUZZ_KEEP:-0}" = 1 ] || trap 'rm -rf "$work"' EXIT
artifacts="$PWD/$build_dir/fuzz-artifacts"
mkdir -p "$artifacts"
failed=()
rows=()
for t in "${targets[@]}"; do
  corpus="$work/$t"
  mkdir -p "$corpus"
  cp -r "fuzz/corpus/$t/." "$corpus/"
  dict=()
  [ -f "fuzz/$t.dict" ] && dict=(-dict="fuzz/$t.dict")
  log="$work/$t.log"
  rc=0
  "$build_dir/fuzz/${t}_fuzzer" -max_total_time="$seconds" -print_final_stats=1 "${limits[@]}" "${dict[@]}" \
    -artifact_prefix="$artifacts/$t-" "$corpus" >"$log" 2>&1 || rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  # The last status line ("#N DONE cov: 1234 ft: 5678 corp: ...") has the final coverage.
  status=$(grep -E '^#[0-9]+.*cov: ' "$log" | tail -1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<< "$status")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<< "$status")
  rows+=("$(printf '%-16s %10s %8s %7s %7s  %s' "$t" "${execs:-?}" "${rate:-?}" "${cov:-?}" "${ft:-?}" \
    "$([ "$rc" = 0 ] && echo ok || echo FAILED)")")
  if [ "$rc" != 0 ]; then
    failed+=("$t")
    echo "fuzz: $t FAILED (exit $rc); the end of its log:"
    tail -40 "$log"
    reproducer=$(sed -n 's/.*Test unit written to \(.*\)$/\1/p' "$log" | tail -1)
    if [ -n "$reproducer" ]; then
      echo "fuzz: reproducer $reproducer ($(stat -c %s "$reproducer") bytes), first bytes:"
      head -c 256 "$reproducer" | od -A d -c | head -12
      echo "fuzz: reproduce with $build_dir/fuzz/${t}_fuzzer $reproducer"
    fi
  fi
done
echo
printf '%-16s %10s %8s %7s %7s  %s\n' target executions exec/s cov ft result
printf '%s\n' "${rows[@]}"
echo "fuzz: ${seconds} s per target; build and runs took $((SECONDS - start)) s"
[ "${SEAPROP_FUZZ_KEEP:-0}" = 1 ] && echo "fuzz: grown corpora kept in $work"
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: FAILED: ${failed[*]}"
  exit 1
fi
