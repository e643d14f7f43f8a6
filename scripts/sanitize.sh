#!/usr/bin/env bash
# Builds seaprop with clang under a sanitizer and runs tests there
# (docs/sanitizers.md). CI runs both modes.
#   scripts/sanitize.sh address   # build-asan: ASan + UBSan; unit and integration tests
#   scripts/sanitize.sh thread    # build-tsan: TSan; the fan-out, queue, services and
#                                 # multi-process (two workers, watch, cancel, shutdown) tests
#   SEAPROP_SANITIZE_TESTS='TwoWorkers' scripts/sanitize.sh thread   # a ctest -R regex instead
# The tests start real seaprop-server, -worker and seaprop processes built
# the same way. Every process writes its sanitizer reports to a file of its
# own (log_path), so a report from a child whose exit status a test does not
# look at (a worker the harness stops, say) still fails the step: after
# ctest the script prints each report and fails if there is one.
# build-asan also carries libFuzzer's hooks, so scripts/fuzz.sh builds the
# fuzzers there on the same objects.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:?usage: scripts/sanitize.sh address|thread}
case "$mode" in
  address)
    build_dir=build-asan
    flags=(-DSEAPROP_SANITIZER=address -DSEAPROP_FUZZ=ON)
    # Unit and integration. The validation label (the thesis cases and the
    # whole report, minutes of arithmetic even optimised) checks numbers, not
    # memory, and would multiply this step's time under ASan.
    select=(-L 'unit|integration')
    targets=(all)
    ;;
  thread)
    build_dir=build-tsan
    flags=(-DSEAPROP_SANITIZER=thread)
    # The tests of shared state across threads and processes: the fan-out
    # (watchers against the ingest thread), the queue and roster (lease
    # grants against expiry), the ingest's group commit (streams sharing
    # transactions), and the multi-process runs (server, workers and
    # CLI each built with TSan), the web monitor's SSE streams among them;
    # the binaries they need, no more.
    # services_test and push_samples_test are left out: they have the gRPC client and server in one
    # process, where a message serialised by the test's thread is parsed by a
    # server thread after a hand-over inside the uninstrumented gRPC, which
    # TSan cannot see (docs/sanitizers.md).
    tests=(sample_fanout_test job_queue_test worker_roster_test group_commit_test two_workers_test
           watch_resume_test submit_watch_series_test cancel_test server_shutdown_test web_monitor_auth_test)
    targets=("${tests[@]}")
    select=(-R '^(SampleFanout|JobQueue|WorkerRoster|GroupCommitTest|TwoWorkers|WatchResume|SubmitWatchSeries|Cancel|ServerShutdown|WebMonitorAuth)\.')
    ;;
  *) echo "sanitize: mode '$mode': it must be address or thread" >&2; exit 2 ;;
esac

bash deploy/install-deps.sh
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
start=$SECONDS
# -O1 -g1: a sanitizer build at -O0 runs the engine's tests several times
# slower, -O1 keeps the stacks exact enough to read. Assertions stay on (no
# NDEBUG). Clang's warnings differ from g++'s, which gates -Werror; they are
# shown, not fatal.
CC=clang CXX=clang++ cmake -S . -B "$build_dir" "${flags[@]}" -DSEAPROP_BUILD_OPENFOAM=OFF -DSEAPROP_BUILD_BENCH=OFF \
  -DSEAPROP_WERROR=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  "${launcher[@]}" >/dev/null
[ "${SEAPROP_SANITIZE_CONFIGURE_ONLY:-0}" = 1 ] && exit 0
# One custom target would interleave the test binaries' builds; `--target a b`
# builds them one after another, which costs little here as they share libraries.
cmake --build "$build_dir" -j"$(nproc)" --target "${targets[@]}"
echo "sanitize: $mode build took $((SECONDS - start)) s"

# The reports stay in the build tree for a look afterwards (CI prints them).
reports=$PWD/$build_dir/sanitizer-reports
rm -rf "$reports"
mkdir -p "$reports"
# Each runtime reads the common flags (log_path among them) of every *SAN_OPTIONS
# it is given, so each mode sets only its own.
if [ "$mode" = address ]; then
  export ASAN_OPTIONS="log_path=$reports/asan:detect_leaks=1:strict_init_order=1:detect_stack_use_after_return=1"
  export UBSAN_OPTIONS="log_path=$reports/ubsan:print_stacktrace=1:halt_on_error=1"
  supp=lsan
else
  export TSAN_OPTIONS="log_path=$reports/tsan:second_deadlock_stack=1:ignore_noninstrumented_modules=1"
  supp=tsan
fi
# Findings in code that is not ours (Debian's gRPC and protobuf are not
# instrumented) are suppressed there, each with its reason.
if [ -f "tests/sanitizers/$supp.supp" ]; then
  var=${supp^^}_OPTIONS
  export "$var=${!var:-}${!var:+:}suppressions=$PWD/tests/sanitizers/$supp.supp"
fi
start=$SECONDS
[ -n "${SEAPROP_SANITIZE_TESTS:-}" ] && select=(-R "$SEAPROP_SANITIZE_TESTS")
rc=0
ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)" "${select[@]}" || rc=$?
echo "sanitize: $mode tests took $((SECONDS - start)) s"
found=("$reports"/*)
if [ -e "${found[0]}" ]; then
  echo "sanitize: ${#found[@]} sanitizer report(s):"
  for f in "${found[@]}"; do
    echo "=== $(basename "$f")"
    head -80 "$f"
  done
  exit 1
fi
exit "$rc"
