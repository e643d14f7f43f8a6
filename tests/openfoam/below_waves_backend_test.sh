#!/usr/bin/env bash
# The openfoam backend's disk below regular waves, no hull (issue 12), run as
# a user runs it: `seaprop run examples/propeller_below_waves.yaml --backend
# openfoam` (the DTC propeller at the DTC's shaft depth and J below the
# thesis's case-3 wave), then the summary's side-by-side table of the disk's
# KT and KQ (mean, first harmonic at the encounter frequency) from OpenFOAM
# and from the built-in engine on the same case.
#
#   below_waves_backend_test.sh SEAPROP PLUGIN WORKDIR [--ranks N] [--mesh P]
#
# The table is reported, not held to the built-in engine: the two sides are
# not tuned to each other. What is checked is that the CFD case does what it
# says: the wave in the disk's plane (a gauge beside the disk) arrives at the
# encounter period within 1 % and with its first harmonic within 15 % of
# H/2 (the coarse preset's wave decays over the half wavelength from the
# inlet: the summary scales by the measured wave too); the disk's mean KT and
# KQ within 3 % of the built-in engine's (both read the same open-water curve
# at nearly the same mean J: a sanity bound on the stream, not a validation);
# KT's first harmonic present. Prints the table and the cost.
# Exit 77 (ctest: skipped) when OpenFOAM or the plugin is absent.
set -uo pipefail

seaprop="$1" plugin="$2" work="$3"
shift 3
ranks=1 mesh=coarse
while [ $# -gt 0 ]; do
  case "$1" in
    --ranks) ranks="$2"; shift 2 ;;
    --mesh) mesh="$2"; shift 2 ;;
    *) echo "below_waves_backend_test: unknown option $1" >&2; exit 2 ;;
  esac
done
here="$(cd "$(dirname "$0")" && pwd)"
example="$here/../../examples/propeller_below_waves.yaml"
for tool in blockMesh setFields interFoam; do
  command -v "$tool" >/dev/null || { echo "below_waves_backend_test: SKIPPED: OpenFOAM is not installed ($tool)"; exit 77; }
done
[ -f "$plugin" ] || { echo "below_waves_backend_test: SKIPPED: plugin $plugin not built"; exit 77; }
export SEAPROP_OPENFOAM_PLUGIN="$plugin"
mkdir -p "$work"
source "$here/summary_json.sh"

failures=0
fail() { echo "  FAIL $*"; failures=$((failures + 1)); }

out="$work/below_waves_ranks$ranks"
start="$(date +%s.%N)"
if ! nice -n 10 "$seaprop" run "$example" --backend openfoam --mesh "$mesh" --ranks "$ranks" --out "$out" >"$out.log" 2>&1; then
  echo "below_waves_backend_test: seaprop run failed:" >&2
  tail -30 "$out.log" >&2
  exit 1
fi
wall="$(awk -v s="$start" -v e="$(date +%s.%N)" 'BEGIN { printf "%.1f", e - s }')"
summary="$out/summary.json"
for file in summary.json series.csv; do [ -s "$out/$file" ] || fail "$file not written"; done
grep -q '"domain": "PROPELLER_BELOW_WAVES"' "$summary" || fail "summary.json does not name the PROPELLER_BELOW_WAVES domain"

value() { json_value "$summary" "$1"; }
wave_a1="$(value 'below_waves.wave_gauges.[1].first_harmonic_over_input')"
wave_period_error="$(value 'below_waves.wave_gauges.[1].period_error')"
printf 'disk below waves (%s mesh, %s rank(s)): %s cells, %s steps, %.4f s/step, wall %s s\n' \
  "$mesh" "$ranks" "$(value engine.cells)" "$(value engine.solver_steps)" "$(value engine.seconds_per_step)" "$wall"
printf '  wave in the disk plane: a1/(H/2) = %s, period error %s; upstream a1/(H/2) = %s\n' \
  "$wave_a1" "$wave_period_error" "$(value 'below_waves.wave_gauges.[0].first_harmonic_over_input')"
printf '  %-34s %-12s %-12s %s\n' quantity openfoam builtin difference
for row in KT_mean KT_first_harmonic KQ_mean KQ_first_harmonic J_mean J_first_harmonic \
           KT_first_harmonic_per_input_wave KQ_first_harmonic_per_input_wave; do
  printf '  %-34s %-12.5g %-12.5g %+.1f %%\n' "$row" "$(value "below_waves.comparison.$row.openfoam")" \
    "$(value "below_waves.comparison.$row.builtin")" \
    "$(awk -v d="$(value "below_waves.comparison.$row.difference")" 'BEGIN { print 100 * d }')"
done

within "$wave_period_error" 0.01 || fail "the wave in the disk's plane has period error $wave_period_error (bar 1 %)"
within "$(awk -v a="$wave_a1" 'BEGIN { print a - 1 }')" 0.15 || fail "the wave in the disk's plane is $wave_a1 of H/2 (bar 15 %)"
within "$(value below_waves.comparison.KT_mean.difference)" 0.03 || fail "mean KT differs from the built-in engine's by more than 3 %"
within "$(value below_waves.comparison.KQ_mean.difference)" 0.03 || fail "mean KQ differs from the built-in engine's by more than 3 %"
awk -v a="$(value below_waves.comparison.KT_first_harmonic.openfoam)" 'BEGIN { exit !(a > 0) }' ||
  fail "no first harmonic of KT at the encounter frequency"

if [ "$failures" -ne 0 ]; then
  echo "below_waves_backend_test: $failures failure(s); the run is in $out"
  exit 1
fi
echo "below_waves_backend_test: passed"
