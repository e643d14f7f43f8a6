#!/usr/bin/env bash
# The openfoam backend's mesh refinement study through the service (issue 13):
# a server and a worker on loopback, the open-water example
# (examples/propeller_open_water.yaml, J = 0.6) submitted as
#   seaprop study dtc-propeller-open-water --backend openfoam --ranks N --sweep mesh=coarse,medium,fine
# and, when the three runs succeeded, `seaprop compare --study` with the
# thesis's verification (Eqs. 51-56: ratio 1.5, observed order, GCI, range
# uncertainty) of the mean thrust, torque, KT and KQ, and the wall time of
# each run.
#
#   bench/openfoam_refinement_study.sh [--ranks N] [--set field=value ...]
#
# Needs build/ (scripts/test.sh or cmake --build build) and OpenFOAM. On 2
# cores with --ranks 2: about 15 min (the fine mesh is 11.4x the coarse cells
# with 2.25x the steps).
set -euo pipefail
cd "$(dirname "$0")/.."
ranks=2
overrides=()
while [ $# -gt 0 ]; do
  case "$1" in
    --ranks) ranks="$2"; shift 2 ;;
    --set) overrides+=(--set "$2"); shift 2 ;;
    *) echo "openfoam_refinement_study: unknown option $1" >&2; exit 2 ;;
  esac
done
bin=build
work=$(mktemp -d)
port=$((20000 + RANDOM % 20000))
db="$work/seaprop.db"
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  echo "openfoam_refinement_study: logs and database in $work" >&2
}
trap cleanup EXIT

user_token=$("$bin/server/seaprop-server" token create --role user --name study-user --db "$db" 2>/dev/null)
worker_token=$("$bin/server/seaprop-server" token create --role worker --name study-worker --db "$db" 2>/dev/null)
"$bin/server/seaprop-server" --listen "127.0.0.1:$port" --db "$db" >"$work/server.log" 2>&1 &
pids+=($!)
export SEAPROP_SERVER="127.0.0.1:$port" SEAPROP_TOKEN="$user_token"
for _ in $(seq 1 100); do "$bin/cli/seaprop" case list >/dev/null 2>&1 && break; sleep 0.1; done
"$bin/worker/seaprop-worker" --server "127.0.0.1:$port" --token "$worker_token" --name study-worker \
  --backends openfoam --openfoam-max-ranks "$ranks" --openfoam-scratch-dir "$work/scratch" >"$work/worker.log" 2>&1 &
pids+=($!)
"$bin/cli/seaprop" case create examples/propeller_open_water.yaml >/dev/null 2>&1
echo "\$ seaprop study dtc-propeller-open-water --backend openfoam --ranks $ranks ${overrides[*]} --sweep mesh=coarse,medium,fine"
study_out=$("$bin/cli/seaprop" study dtc-propeller-open-water --backend openfoam --ranks "$ranks" "${overrides[@]}" \
  --sweep mesh=coarse,medium,fine)
echo "$study_out"
study=$(echo "$study_out" | sed -n 's/^study //p')
for run in $(echo "$study_out" | awk 'NR > 1 { print $1 }'); do
  "$bin/cli/seaprop" watch "$run" --plain >/dev/null 2>&1 || true
  "$bin/cli/seaprop" show "$run" | head -n 1
done
echo "\$ seaprop compare --study $study"
"$bin/cli/seaprop" compare --study "$study"
