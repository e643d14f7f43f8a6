#!/usr/bin/env bash
# The openfoam backend through the service (issue 13), with real processes:
# a seaprop-server on loopback (3 s leases), two seaprop-workers offering
# builtin and openfoam (2 ranks at most), and the CLI, on the open-water example
# (examples/propeller_open_water.yaml, coarse mesh, serial).
#
#   service_backend_test.sh BUILD_DIR PLUGIN WORKDIR
#
# Checks:
#  1. a run asking for 4 ranks stays QUEUED, and `seaprop show` says what it
#     waits for ("a worker with backend openfoam (model ad) and >= 4 ranks");
#  2. submit --backend openfoam, `seaprop watch --plain` to the end: the watch
#     saw the run RUNNING with samples before it ended (live), the run
#     SUCCEEDED, and its stored series equals the solver's own per-step file
#     (postProcessing/propeller/0/actuatorDiskPropeller.dat of the kept
#     case): the same steps, times and thrust, torque, J; `seaprop logs` is
#     the case's log.pimpleFoam, its --tail 3 ends with the solver's "End";
#  3. kill -9 of the worker running it after a write: the other worker
#     takes the run over from the checkpoint (attempt 2, resumed at a step >
#     0), every step stored once (as many, in time order, as the
#     uninterrupted run), the mean thrust and torque within 0.5 % of it;
#  4. SIGTERM of the worker running it: the lease released, the run resumed
#     by the other worker the same way, the restart state this time through
#     the shared openfoam_checkpoint_dir (workers limited to 100 kB inline);
#  5. cancel while the solver runs: no solver process left within 10 s, the
#     run CANCELLED with its samples kept, and the solver's last time written
#     (a time directory beyond 0 in the case); `seaprop logs --follow`
#     printed the solver's steps and ended with the run;
#  6. a solver that crashes (SIGSEGV sent to it): with one attempt the run
#     FAILED, its error naming the signal and quoting the solver log's last
#     lines; with two, it is run again and SUCCEEDED on attempt 2;
#  7. a diverging case: FAILED on its first attempt (not retried: it would
#     diverge again), the error giving the cause with the log's last lines.
# Exit 77 (ctest: skipped) when OpenFOAM or the plugin is absent.
set -uo pipefail

build="$1" plugin="$2" work="$3"
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/summary_json.sh"
example="$here/../../examples/propeller_open_water.yaml"
seaprop="$build/cli/seaprop" server="$build/server/seaprop-server" worker="$build/worker/seaprop-worker"
for tool in blockMesh pimpleFoam; do
  command -v "$tool" >/dev/null || { echo "service_backend_test: SKIPPED: OpenFOAM is not installed ($tool)"; exit 77; }
done
[ -f "$plugin" ] || { echo "service_backend_test: SKIPPED: plugin $plugin not built"; exit 77; }
rm -rf "$work"
mkdir -p "$work"

failures=0
fail() { echo "  FAIL $*"; failures=$((failures + 1)); }
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
  wait 2>/dev/null
}
trap cleanup EXIT

# A free loopback port: the server's bind fails on a taken one and we try the next.
db="$work/seaprop.db"
user_token=$("$server" token create --role user --name test-user --db "$db")
worker_token=$("$server" token create --role worker --name test-worker --db "$db")
# Short leases: a killed worker's run is taken over within seconds.
printf 'queue:\n  lease_ms: 3000\n  heartbeat_interval_ms: 500\n  reaper_interval_ms: 500\n' >"$work/server.yaml"
port=""
first_port=$((20000 + RANDOM % 20000))
for candidate in $(seq "$first_port" $((first_port + 20))); do
  "$server" --listen "127.0.0.1:$candidate" --db "$db" --config "$work/server.yaml" >"$work/server.log" 2>&1 &
  server_pid=$!
  sleep 1
  if kill -0 "$server_pid" 2>/dev/null; then port=$candidate; pids+=("$server_pid"); break; fi
done
[ -n "$port" ] || { echo "service_backend_test: FAIL: the server did not start"; cat "$work/server.log"; exit 1; }
export SEAPROP_SERVER="127.0.0.1:$port" SEAPROP_TOKEN="$user_token"
for _ in $(seq 1 100); do "$seaprop" case list >/dev/null 2>&1 && break; sleep 0.1; done

declare -A worker_pid
checkpoint_flags=()  # check 4: restart states through a shared directory
start_worker() {  # start_worker NAME: a worker offering builtin and openfoam on up to 2 ranks
  "$worker" --server "127.0.0.1:$port" --token "$worker_token" --name "$1" --backends builtin,openfoam \
    --openfoam-max-ranks 2 --openfoam-keep-cases --openfoam-scratch-dir "$work/scratch" --openfoam-plugin "$plugin" \
    --acquire-wait-ms 1000 --heartbeat-ms 500 --checkpoint-interval-s 1 "${checkpoint_flags[@]}" >>"$work/$1.log" 2>&1 &
  worker_pid[$1]=$!
  pids+=($!)
}
start_worker cfd-a
start_worker cfd-b
"$seaprop" case create "$example" >/dev/null 2>&1 || { echo "service_backend_test: FAIL: case create"; exit 1; }
case_name=dtc-propeller-open-water

json_field() {  # json_field NAME: the value of "NAME" in the JSON on stdin (strings unquoted)
  grep -o "\"$1\":\"\?[^,\"}]*" | head -n 1 | sed 's/.*:"\{0,1\}//'
}
run_field() { "$seaprop" show "$1" --json 2>/dev/null | json_field "$2"; }
wait_for_state() {  # wait_for_state RUN STATE SECONDS
  for _ in $(seq 1 $(($3 * 5))); do [ "$(run_field "$1" state)" = "$2" ] && return 0; sleep 0.2; done
  return 1
}

echo "1. a run needing more ranks than any worker has"
big=$("$seaprop" submit "$case_name" --backend openfoam --ranks 4 2>/dev/null)
reason=""
for _ in $(seq 1 50); do
  reason=$("$seaprop" show "$big" 2>/dev/null | head -n 1)
  case "$reason" in *"waiting for a worker with backend openfoam (model ad) and >= 4 ranks"*) break ;; esac
  sleep 0.2
done
echo "  seaprop show: $reason"
case "$reason" in
  *QUEUED*"waiting for a worker with backend openfoam (model ad) and >= 4 ranks: none of the 2 workers seen"*) ;;
  *) fail "the 4-rank run does not say what it waits for" ;;
esac
"$seaprop" cancel "$big" >/dev/null 2>&1

echo "2. submit, watch live, the stored series against the solver's file"
run=$("$seaprop" submit "$case_name" --backend openfoam --set numerics.duration_s=1.0 2>/dev/null)
"$seaprop" watch "$run" --plain >"$work/watch.txt" 2>&1
state=$(run_field "$run" state)
echo "  run $run: $state, $(run_field "$run" stored_steps) steps stored; the watch printed $(wc -l <"$work/watch.txt") lines"
[ "$state" = SUCCEEDED ] || { fail "run $run ended $state: $(run_field "$run" error)"; tail -5 "$work"/cfd-*.log; }
live=$(grep -c 'state=RUNNING .*step=[1-9]' "$work/watch.txt")
[ "$live" -ge 1 ] || fail "the watch saw no sample while the run was RUNNING (not live)"
dat="$work/scratch/run-$run-attempt-1/postProcessing/propeller/0/actuatorDiskPropeller.dat"
"$seaprop" series "$run" --format csv --channels thrust,torque,J -o "$work/series.csv" 2>/dev/null
if [ ! -f "$dat" ]; then
  fail "no solver file $dat"
else
  # The plugin's columns by its header names; a step written twice keeps its last row (as the reader does).
  awk '/^# time / { for (i = 2; i <= NF; i++) { n = $i; sub(/\[.*/, "", n); col[n] = i - 1 } next }
       !/^#/ && NF { gsub(/[()]/, ""); t = $1; if (t != last) order[++rows] = t; last = t
                     row[t] = t " " $col["T"] " " $col["Q"] " " $col["J"] }
       END { for (r = 1; r <= rows; r++) print row[order[r]] }' "$dat" >"$work/solver_rows.txt"
  tail -n +2 "$work/series.csv" | awk -F, '{ print $1, $2, $3, $4 }' >"$work/stored_rows.txt"
  solver_rows=$(wc -l <"$work/solver_rows.txt") stored_rows=$(wc -l <"$work/stored_rows.txt")
  mismatch=$(paste -d' ' "$work/solver_rows.txt" "$work/stored_rows.txt" |
    awk 'function off(a, b) { return (a - b < 0 ? b - a : a - b) > 1e-9 * (1 + (a < 0 ? -a : a)) }
         NF != 8 || off($1, $5) || off($2, $6) || off($3, $7) || off($4, $8) { n++ } END { print n + 0 }')
  echo "  solver file $solver_rows steps, stored $stored_rows steps, $mismatch rows differ"
  [ "$solver_rows" -gt 10 ] && [ "$solver_rows" = "$stored_rows" ] && [ "$mismatch" = 0 ] ||
    fail "the stored series is not the solver's per-step file"
fi
"$seaprop" show "$run" 2>/dev/null | grep -q "openfoam (mesh coarse, 1 rank)" || fail "show does not name the backend"
"$seaprop" logs "$run" --tail 3 >"$work/logs_tail.txt" 2>&1
echo "  seaprop logs $run --tail 3: $(tr '\n' '|' <"$work/logs_tail.txt")"
[ "$(wc -l <"$work/logs_tail.txt")" = 3 ] && grep -qx "End" "$work/logs_tail.txt" ||
  fail "seaprop logs does not end with the solver's End"
"$seaprop" logs "$run" >"$work/logs_all.txt" 2>/dev/null
cmp -s "$work/logs_all.txt" "$work/scratch/run-$run-attempt-1/log.pimpleFoam" ||
  fail "seaprop logs differs from the case's log.pimpleFoam"

reference_run=$run
summary_of() {  # summary_of RUN FILE: the run's summary.json
  "$seaprop" show "$1" --json 2>/dev/null | sed '1s/.*"summary"://' >"$2"
}
summary_of "$reference_run" "$work/reference_summary.json"
reference_steps=$(run_field "$reference_run" stored_steps)
reference_thrust=$(json_value "$work/reference_summary.json" channels.thrust.mean)
reference_torque=$(json_value "$work/reference_summary.json" channels.torque.mean)
echo "  uninterrupted: $reference_steps steps, mean T $reference_thrust N, mean Q $reference_torque Nm"

# check_takeover RUN LABEL ATTEMPT: SUCCEEDED on ATTEMPT from a checkpoint, every
# step stored once, means within 0.5 % of the uninterrupted run's.
check_takeover() {  # check_takeover RUN LABEL ATTEMPT: ATTEMPT is the one that took it over
  local run=$1 label=$2 next=$3
  wait_for_state "$run" SUCCEEDED 300 || { fail "$label: run $run is $(run_field "$run" state): $(run_field "$run" error)"; return; }
  local owner resumed steps rows thrust torque
  owner=$(grep -l "event=resumed run=$run attempt=$next" "$work"/cfd-*.log | head -n 1)
  resumed=$(grep -ho "event=resumed run=$run attempt=$next step=[0-9]*" "$work"/cfd-*.log | sed 's/.*step=//')
  steps=$(run_field "$run" stored_steps)
  "$seaprop" series "$run" --format csv --channels thrust -o "$work/takeover.csv" 2>/dev/null
  rows=$(tail -n +2 "$work/takeover.csv" | awk -F, 'NR > 1 && !($1 > last) { bad++ } { last = $1 } END { print (bad ? -1 : NR) }')
  summary_of "$run" "$work/takeover_summary.json"
  thrust=$(json_value "$work/takeover_summary.json" channels.thrust.mean)
  torque=$(json_value "$work/takeover_summary.json" channels.torque.mean)
  echo "  $label: resumed by $(basename "${owner:-none}" .log) at step ${resumed:-none}; $steps steps stored ($rows in time order);" \
       "mean T $thrust N ($(awk -v a="$thrust" -v b="$reference_thrust" 'BEGIN { printf "%+.3f", 100 * (a - b) / b }') %)," \
       "mean Q $torque Nm ($(awk -v a="$torque" -v b="$reference_torque" 'BEGIN { printf "%+.3f", 100 * (a - b) / b }') %)"
  [ "$(run_field "$run" attempt)" = "$next" ] || fail "$label: attempt $(run_field "$run" attempt), not $next"
  [ "${resumed:-0}" -gt 0 ] || fail "$label: not resumed from a checkpoint"
  if [ "$failures" -gt 0 ]; then  # what the workers said of this run
    grep -h "run=$run " "$work"/cfd-*.log | grep -v "event=openfoam_checkpoint" | tail -n 20
  fi
  [ "$steps" = "$reference_steps" ] && [ "$rows" = "$reference_steps" ] ||
    fail "$label: $steps steps stored ($rows readable in order), the uninterrupted run has $reference_steps"
  within "$(awk -v a="$thrust" -v b="$reference_thrust" 'BEGIN { print (a - b) / b }')" 0.005 &&
    within "$(awk -v a="$torque" -v b="$reference_torque" 'BEGIN { print (a - b) / b }')" 0.005 ||
    fail "$label: mean T or Q more than 0.5 % from the uninterrupted run's"
}

echo "3. kill -9 of the worker after a write: the other resumes from its checkpoint"
run=$("$seaprop" submit "$case_name" --backend openfoam --set numerics.duration_s=1.0 2>/dev/null)
wait_for_state "$run" RUNNING 60
owner=$(run_field "$run" lease_owner)
for _ in $(seq 1 600); do
  grep -q "event=openfoam_checkpoint dir=.*/run-$run-attempt-1 " "$work/$owner.log" 2>/dev/null && break
  sleep 0.2
done
sleep 2  # the uploader saves it once its steps are durable
attempt=$(run_field "$run" attempt)
{ kill -9 "${worker_pid[$owner]}"; wait "${worker_pid[$owner]}"; } 2>/dev/null
echo "  killed $owner (-9) on attempt $attempt at step $(run_field "$run" stored_steps)"
check_takeover "$run" "kill -9" $((attempt + 1))
for _ in $(seq 1 50); do pgrep -f pimpleFoam >/dev/null || break; sleep 0.2; done
# From here on, restart states over 100 kB (all of them: ~1 MB) go to a shared directory.
checkpoint_flags=(--openfoam-checkpoint-max-bytes 100000 --openfoam-checkpoint-dir "$work/shared-checkpoints")
for name in cfd-a cfd-b; do
  if [ "$name" != "$owner" ]; then kill -TERM "${worker_pid[$name]}"; wait "${worker_pid[$name]}" 2>/dev/null; fi
  start_worker "$name"
done

echo "4. SIGTERM of the worker: the lease released, the run resumed elsewhere (checkpoint in a shared directory)"
run=$("$seaprop" submit "$case_name" --backend openfoam --set numerics.duration_s=1.0 2>/dev/null)
wait_for_state "$run" RUNNING 60
for _ in $(seq 1 300); do [ "$(run_field "$run" stored_steps)" -gt 40 ] 2>/dev/null && break; sleep 0.2; done
owner=$(run_field "$run" lease_owner) attempt=$(run_field "$run" attempt)
kill -TERM "${worker_pid[$owner]}"
wait "${worker_pid[$owner]}" 2>/dev/null
echo "  SIGTERM to $owner on attempt $attempt"
grep -q "event=job_end run=$run attempt=$attempt reason=shutdown" "$work/$owner.log" ||
  fail "SIGTERM: $owner did not release run $run"
check_takeover "$run" "SIGTERM" $((attempt + 1))
shared=$(ls "$work/shared-checkpoints" 2>/dev/null | grep -c "^run-$run-attempt-$attempt-t.*\.tar\.gz$")
echo "  shared checkpoint files of run $run: $shared"
[ "$shared" -ge 1 ] || fail "SIGTERM: no checkpoint in the shared directory"
start_worker "$owner"

echo "5. cancel while the solver runs"
run=$("$seaprop" submit "$case_name" --backend openfoam 2>/dev/null)
for _ in $(seq 1 300); do [ "$(run_field "$run" stored_steps)" -gt 20 ] 2>/dev/null && break; sleep 0.2; done
case_dir="$work/scratch/run-$run-attempt-1"
"$seaprop" logs "$run" --follow >"$work/follow.txt" 2>&1 &
follower=$!
"$seaprop" cancel "$run" >/dev/null 2>&1
cancelled_at=$SECONDS
gone=""
for _ in $(seq 1 100); do
  pgrep -f "pimpleFoam" >/dev/null || { gone=$((SECONDS - cancelled_at)); break; }
  sleep 0.1
done
wait_for_state "$run" CANCELLED 20
steps=$(run_field "$run" stored_steps)
written=$(find "$case_dir" -maxdepth 1 -type d -regex '.*/[0-9.e-]+' ! -name 0 -printf '%f\n' | sort -g | tail -n 1)
echo "  solver gone ${gone:-never} s after cancel; run $(run_field "$run" state) with $steps steps; last time written ${written:-none}"
[ -n "$gone" ] && [ "$gone" -le 10 ] || fail "the solver was still running 10 s after the cancel"
[ "$(run_field "$run" state)" = CANCELLED ] || fail "run $run is $(run_field "$run" state), not CANCELLED"
[ "${steps:-0}" -gt 20 ] || fail "the cancelled run's samples were not kept"
[ -n "$written" ] || fail "the solver did not write its last time"
for _ in $(seq 1 50); do kill -0 "$follower" 2>/dev/null || break; sleep 0.2; done
if kill -0 "$follower" 2>/dev/null; then
  fail "seaprop logs --follow did not end with the run"
  kill "$follower"
fi
grep -q "^Time = " "$work/follow.txt" || fail "seaprop logs --follow printed no solver step"

echo "6. a solver that crashes"
run=$("$seaprop" submit "$case_name" --backend openfoam --max-attempts 1 2>/dev/null)
for _ in $(seq 1 300); do [ "$(run_field "$run" stored_steps)" -gt 5 ] 2>/dev/null && break; sleep 0.2; done
pkill -SEGV -f pimpleFoam
wait_for_state "$run" FAILED 30
error=$("$seaprop" show "$run" 2>/dev/null | sed -n 's/^error: //p')
echo "  run $(run_field "$run" state): ${error:0:120}..."
[ "$(run_field "$run" state)" = FAILED ] || fail "the crashed run is $(run_field "$run" state), not FAILED"
"$seaprop" show "$run" 2>/dev/null | grep -q "pimpleFoam was killed by signal 11 at t = " || fail "the error does not name the signal (alone)"
"$seaprop" show "$run" 2>/dev/null | grep -q "log.pimpleFoam ends:" || fail "the error does not quote the solver log"
# With attempts left, a crash (not a divergence) is tried again.
run=$("$seaprop" submit "$case_name" --backend openfoam --max-attempts 2 --set numerics.duration_s=0.3 2>/dev/null)
for _ in $(seq 1 300); do [ "$(run_field "$run" stored_steps)" -gt 5 ] 2>/dev/null && break; sleep 0.2; done
pkill -SEGV -f pimpleFoam
wait_for_state "$run" SUCCEEDED 120
echo "  with 2 attempts: run $(run_field "$run" state) on attempt $(run_field "$run" attempt)"
[ "$(run_field "$run" state)" = SUCCEEDED ] && [ "$(run_field "$run" attempt)" = 2 ] ||
  fail "the crashed run with 2 attempts is $(run_field "$run" state) on attempt $(run_field "$run" attempt)"

echo "7. a diverging case (a time step 60 times the Courant-limited one)"
run=$("$seaprop" submit "$case_name" --backend openfoam --max-attempts 2 --set numerics.time_step_s=0.4 \
  --set numerics.duration_s=40 2>/dev/null)
wait_for_state "$run" FAILED 120
"$seaprop" show "$run" >"$work/diverged.txt" 2>&1
echo "  run $(run_field "$run" state) on attempt $(run_field "$run" attempt): $(sed -n 's/^error: //p' "$work/diverged.txt" | cut -c 1-100)..."
[ "$(run_field "$run" state)" = FAILED ] && [ "$(run_field "$run" attempt)" = 1 ] ||
  fail "the diverging run is $(run_field "$run" state) on attempt $(run_field "$run" attempt), not FAILED on 1 (not retried)"
# Which check stops it first depends on the machine's arithmetic: the Courant
# or floating-point check ("diverged"), or the plugin's Eq. 44 iteration (FOAM FATAL ERROR).
grep -Eq "diverged|FOAM FATAL ERROR" "$work/diverged.txt" && grep -q "log.pimpleFoam ends:" "$work/diverged.txt" ||
  fail "the diverging run's error does not give the cause with the log's last lines"

if [ "$failures" -gt 0 ]; then
  echo "service_backend_test: $failures failure(s); logs in $work"
  exit 1
fi
echo "service_backend_test: passed"
