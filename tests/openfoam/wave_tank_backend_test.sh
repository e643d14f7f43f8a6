#!/usr/bin/env bash
# The openfoam backend's 2-D numerical wave tank (issue 12), run as a user
# runs it: `seaprop run examples/wave_tank.yaml --backend openfoam` (the DTC
# case 3 wave, lambda 2.515 m, H 0.119 m, StokesII), then the summary's
# verification figures.
#
#   wave_tank_backend_test.sh SEAPROP PLUGIN WORKDIR [--ranks N] [--mesh P]
#
# Bars (issue 12): at the mid-tank gauge (2 lambda from the inlet), after the
# ramp and while only the incident wave is there, the first harmonic within
# 5 % of H/2 and the period within 1 % of the input; the reflection
# coefficient is reported (Mansard & Funke over 1.5 - 2.5 lambda) and must be
# a measured number in [0, 1]. summary.json and series.csv are written with
# one elevation channel per gauge. Prints the figures and the cost.
# Exit 77 (ctest: skipped) when OpenFOAM or the plugin is absent.
set -uo pipefail

seaprop="$1" plugin="$2" work="$3"
shift 3
ranks=1 mesh=coarse
while [ $# -gt 0 ]; do
  case "$1" in
    --ranks) ranks="$2"; shift 2 ;;
    --mesh) mesh="$2"; shift 2 ;;
    *) echo "wave_tank_backend_test: unknown option $1" >&2; exit 2 ;;
  esac
done
here="$(cd "$(dirname "$0")" && pwd)"
example="$here/../../examples/wave_tank.yaml"
for tool in blockMesh setFields interFoam; do
  command -v "$tool" >/dev/null || { echo "wave_tank_backend_test: SKIPPED: OpenFOAM is not installed ($tool)"; exit 77; }
done
[ -f "$plugin" ] || { echo "wave_tank_backend_test: SKIPPED: plugin $plugin not built"; exit 77; }
export SEAPROP_OPENFOAM_PLUGIN="$plugin"
mkdir -p "$work"

source "$here/summary_json.sh"

failures=0
fail() { echo "  FAIL $*"; failures=$((failures + 1)); }

out="$work/tank_ranks$ranks"
start="$(date +%s.%N)"
if ! nice -n 10 "$seaprop" run "$example" --backend openfoam --mesh "$mesh" --ranks "$ranks" --out "$out" >"$out.log" 2>&1; then
  echo "wave_tank_backend_test: seaprop run failed:" >&2
  tail -30 "$out.log" >&2
  exit 1
fi
wall="$(awk -v s="$start" -v e="$(date +%s.%N)" 'BEGIN { printf "%.1f", e - s }')"
summary="$out/summary.json"
for file in summary.json series.csv; do [ -s "$out/$file" ] || fail "$file not written"; done
grep -q '"domain": "WAVE_TANK"' "$summary" || fail "summary.json does not name the WAVE_TANK domain"
head -1 "$out/series.csv" | grep -q 'eta_16' || fail "series.csv has no gauge channels: $(head -1 "$out/series.csv")"

a1="$(json_value "$summary" wave_tank.mid_tank.incident.first_harmonic_over_input)"
a1_error="$(json_value "$summary" wave_tank.mid_tank.incident.first_harmonic_error)"
period_error="$(json_value "$summary" wave_tank.mid_tank.incident.period_error)"
periods="$(json_value "$summary" wave_tank.mid_tank.incident.periods)"
window="$(json_value "$summary" wave_tank.mid_tank.incident.window_start_s) - $(json_value "$summary" wave_tank.mid_tank.incident.window_end_s)"
a2="$(json_value "$summary" wave_tank.mid_tank.incident.second_harmonic_over_input)"
late_a1="$(json_value "$summary" wave_tank.mid_tank.late.first_harmonic_over_input)"
kr="$(json_value "$summary" wave_tank.reflection.reflection_coefficient)"
cells="$(json_value "$summary" engine.cells)"
steps="$(json_value "$summary" engine.solver_steps)"
per_step="$(json_value "$summary" engine.seconds_per_step)"

printf 'wave tank (%s mesh, %s rank(s)): %s cells, %s steps, %.4f s/step, wall %s s\n' \
  "$mesh" "$ranks" "$cells" "$steps" "$per_step" "$wall"
printf '  mid-tank, incident wave only (%s s, %s periods): a1/(H/2) = %s (error %s), a2/(H/2) = %s, period error %s\n' \
  "$window" "$periods" "$a1" "$a1_error" "$a2" "$period_error"
printf '  mid-tank with the reflection present (late): a1/(H/2) = %s; reflection coefficient Kr = %s\n' "$late_a1" "$kr"

within "$a1_error" 0.05 || fail "first harmonic at mid-tank off by $a1_error of H/2 (bar 5 %)"
within "$period_error" 0.01 || fail "period at mid-tank off by $period_error (bar 1 %)"
[ -n "$periods" ] && [ "$periods" -ge 3 ] || fail "the incident window holds ${periods:-no} periods (3 or more expected)"
awk -v k="$kr" 'BEGIN { exit !(k != "" && k >= 0 && k <= 1) }' || fail "reflection coefficient not measured: '$kr'"

if [ "$failures" -ne 0 ]; then
  echo "wave_tank_backend_test: $failures failure(s); the run is in $out"
  exit 1
fi
echo "wave_tank_backend_test: passed"
