#!/usr/bin/env bash
# The main job, end to end on this machine: installs the dependencies, builds
# seaprop, starts a server and a worker on loopback (temporary SQLite file),
# stores the DTC regular-wave example, submits it, watches it live to the end
# and prints the summary. Everything it started is stopped on exit.
#
# The built-in engine runs this case in about 0.2 s, so the worker is
# throttled (--max-samples-per-s) to make the live view watchable; set
# SEAPROP_DEMO_RATE=0 to run at full speed. The server's web monitor listens
# on 127.0.0.1:SEAPROP_DEMO_HTTP_PORT (50152); the demo prints its URL and the
# user token to log in with (docs/web-monitor.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
cmake -S . -B build >/dev/null
# Only the three programs the demo runs (seaprop, seaprop-server,
# seaprop-worker), with every core; the tests and benchmarks are test.sh's.
cmake --build build -j"$(nproc)" --target demo_programs

bin=build
work=$(mktemp -d)
port=${SEAPROP_DEMO_PORT:-50151}
http_port=${SEAPROP_DEMO_HTTP_PORT:-50152}
rate=${SEAPROP_DEMO_RATE:-500}
case_file=${1:-examples/dtc_waves_case3.yaml}
db="$work/seaprop.db"
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  echo "demo: logs and database in $work" >&2
}
trap cleanup EXIT

user_token=$("$bin/server/seaprop-server" token create --role user --name demo-user --db "$db")
worker_token=$("$bin/server/seaprop-server" token create --role worker --name demo-worker --db "$db")
"$bin/server/seaprop-server" --listen "127.0.0.1:$port" --http-listen "127.0.0.1:$http_port" --db "$db" \
  >"$work/server.log" 2>&1 &
pids+=($!)
export SEAPROP_SERVER="127.0.0.1:$port" SEAPROP_TOKEN="$user_token"

# Wait (up to 30 s) until the server answers.
for _ in $(seq 1 300); do
  if "$bin/cli/seaprop" case list >/dev/null 2>&1; then break; fi
  sleep 0.1
done
"$bin/cli/seaprop" case list >/dev/null

"$bin/worker/seaprop-worker" --server "127.0.0.1:$port" --token "$worker_token" --name demo-worker \
  --max-samples-per-s "$rate" >"$work/worker.log" 2>&1 &
pids+=($!)

"$bin/cli/seaprop" case create "$case_file" >&2
case_name=$(sed -n 's/^name: *//p' "$case_file" | head -n 1)
run=$("$bin/cli/seaprop" submit "$case_name")
echo "demo: web monitor: http://127.0.0.1:$http_port/runs/$run (log in with the user token $user_token)" >&2
"$bin/cli/seaprop" watch "$run"
"$bin/cli/seaprop" show "$run"
