#!/usr/bin/env bash
# The openfoam backend's cost per verification case (the open-water disk and
# the 2-D wave tank): cells, solver steps,
# wall time per step and in all, serial and on 2 ranks, each run as a user
# runs it (`seaprop run CASE --backend openfoam`). Not a test: figures only.
#
#   bench/openfoam_bench.sh [BUILD_DIR] [--mesh coarse|medium|fine]... [--case EXAMPLE]... [--ranks N]...
#
# BUILD_DIR (default build/) holds cli/seaprop and openfoam/lib/ with the
# plugin. Each case (default: propeller_open_water, wave_tank and
# propeller_below_waves, the examples/ of the three verification cases) runs
# once per preset given (default coarse) and per rank count given (default 1
# and 2). The disk below waves takes ~30 min of the ~45.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build"
meshes=() cases=() rank_counts=()
while [ $# -gt 0 ]; do
  case "$1" in
    --mesh) meshes+=("$2"); shift 2 ;;
    --case) cases+=("$2"); shift 2 ;;
    --ranks) rank_counts+=("$2"); shift 2 ;;
    *) build="$(cd "$1" && pwd)"; shift ;;
  esac
done
[ ${#meshes[@]} -gt 0 ] || meshes=(coarse)
[ ${#cases[@]} -gt 0 ] || cases=(propeller_open_water wave_tank propeller_below_waves)
[ ${#rank_counts[@]} -gt 0 ] || rank_counts=(1 2)
seaprop="$build/cli/seaprop"
export SEAPROP_OPENFOAM_PLUGIN="${SEAPROP_OPENFOAM_PLUGIN:-$build/openfoam/lib/libseapropActuatorDiskPropeller.so}"
command -v pimpleFoam >/dev/null || { echo "openfoam_bench: OpenFOAM is not installed (deploy/install-openfoam.sh)"; exit 1; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# summary_value FILE KEY: a number from the summary's engine block
summary_value() { grep -m1 "\"$2\":" "$1" | sed 's/.*: *//; s/,$//'; }

# The result column: the disks' mean J_AD; the wave tank's first harmonic
# at mid-tank over H/2 (incident wave only).
result_of() {
  case "$1" in
    propeller_open_water|propeller_below_waves) grep -A3 '"J": {' "$2" | grep -m1 '"mean"' | sed 's/.*: *//; s/,$//' ;;
    wave_tank) grep -A8 '"incident": {' "$2" | grep -m1 '"first_harmonic_over_input"' | sed 's/.*: *//; s/,$//' ;;
  esac
}

printf '%-22s %-7s %-6s %-8s %-7s %-10s %-9s %s\n' case mesh ranks cells steps "s/step" "wall s" "J_AD | a1/(H/2)"
for example in "${cases[@]}"; do
  for mesh in "${meshes[@]}"; do
    for ranks in "${rank_counts[@]}"; do
      out="$work/${example}_${mesh}_$ranks"
      start="$(date +%s.%N)"
      "$seaprop" run "$root/examples/$example.yaml" --backend openfoam --mesh "$mesh" --ranks "$ranks" \
        --quiet --out "$out" 2>"$out.log" || { tail -20 "$out.log"; exit 1; }
      wall="$(awk -v s="$start" -v e="$(date +%s.%N)" 'BEGIN { printf "%.1f", e - s }')"
      s="$out/summary.json"
      printf '%-22s %-7s %-6s %-8s %-7s %-10.4f %-9s %s\n' "$example" "$mesh" "$ranks" \
        "$(summary_value "$s" cells)" "$(summary_value "$s" solver_steps)" "$(summary_value "$s" seconds_per_step)" \
        "$wall" "$(result_of "$example" "$s")"
    done
  done
done
echo "(\$ bench/openfoam_bench.sh ${meshes[*]/#/--mesh } ${cases[*]/#/--case } ${rank_counts[*]/#/--ranks }; $(nproc) cores, $(date -u +%Y-%m-%d))"
