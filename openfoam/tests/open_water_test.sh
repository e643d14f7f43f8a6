#!/usr/bin/env bash
# Open-water verification of the actuatorDiskPropeller fvOption (issue 12):
# the disk in uniform inflow at three advance ratios, with and without the
# suction correction (thesis Eq. 44), on the case openfoam/cases/open_water.
#
#   open_water_test.sh PLUGIN_SO WORK_DIR [--ranks 2] [--refine R] [--iterations N]
#                      [--only J] [--keep]
#
# --refine R multiplies every cell count of the mesh by R (1: the coarse
# preset, 22 984 cells; 1.5: 77 571); --only J runs one advance ratio.
#
# Per imposed J = U/(nD) (U = 1 m/s fixed, n = U/(J D)), it checks on the
# converged state (last SIMPLE iteration):
#   - with Eq. 44: the disk's corrected advance ratio J_AD = V_A/(nD)
#     recovers the imposed J within 2 %;
#   - with Eq. 44: T and Q equal KT(J)ρn²D⁴ and KQ(J)ρn²D⁵ within 2 %
#     (KT, KQ from the case's table at the imposed J, a table point);
#   - every run: the source's applied axial force equals the x-momentum
#     balance of the box, ρ Σφ U_x + the pressure and viscous force on inlet
#     and outlet (the sides are symmetry planes), within 1 %;
#   - every run: the first solve starts from rest (V_AD = 0) and delivers
#     thrust (the bollard/zero-inflow start);
#   - without Eq. 44 the same errors are reported (no bar: they show why the
#     thesis corrects V_AD).
# --ranks 2 also runs the with-Eq. 44 cases decomposed (hierarchical, the
# cut through the disk) under mpirun and compares J_AD, T, Q with serial
# (bar: relative difference <= 1e-3, the convergence level of the
# integrated values).
#
# Prints one table row per run (J imposed, J_AD, errors, momentum balance,
# cells, s/iteration, wall time) and exits 0 when every bar holds, 1 when
# one fails, 77 when OpenFOAM or the plugin is absent (ctest: skipped).
set -euo pipefail

usage() {
  echo "usage: $0 PLUGIN_SO WORK_DIR [--ranks 2] [--refine R] [--iterations N] [--only J] [--keep]" >&2
  exit 2
}
[ $# -ge 2 ] || usage
plugin="$1"
work="$2"
shift 2
ranks=1
refine=1
iterations=160
only=""
keep=0
while [ $# -gt 0 ]; do
  case "$1" in
    --ranks) ranks="${2:?}"; shift 2 ;;
    --iterations) iterations="${2:?}"; shift 2 ;;
    --refine) refine="${2:?}"; shift 2 ;;
    --only) only="${2:?}"; shift 2 ;;
    --keep) keep=1; shift ;;
    *) usage ;;
  esac
done

here="$(cd "$(dirname "$0")" && pwd)"
source "$here/of_case_lib.sh"
of_require "$plugin"
plugin="$OF_PLUGIN"
if [ "$ranks" -gt 1 ] && ! command -v mpirun >/dev/null; then
  echo "open_water_test: --ranks $ranks needs mpirun (openmpi-bin)" >&2
  exit 1
fi
template="$here/../cases/open_water"

# The case's constants (kept in one place: these must match the template).
readonly speed=1.0 diameter=0.14 rho=1000
advance_ratios=(0.5 0.6 0.7)
[ -z "$only" ] || advance_ratios=("$only")
readonly turbulence_k=1.5e-4 turbulence_omega=1.6   # 1 % intensity, mixing length 0.1 D

mkdir -p "$work"
work="$(cd "$work" && pwd)"
mesh_dir="$work/mesh"
results="$work/results.txt"
: >"$results"

# run_case NAME J SUCTION RANKS [SWIRL]: a copy of the template with the placeholders
# filled in, run to the iteration count; prints its wall time in seconds.
run_case() {
  local name="$1" j="$2" suction="$3" nranks="$4" swirl="${5:-yes}"
  local dir="$work/$name" n
  n="$(of_calc "$speed/($j*$diameter)")"
  of_case "$template" "$mesh_dir" "$dir"
  of_fill "$dir" PLUGIN="$plugin" ITERATIONS="$iterations" N="$n" SUCTION="$suction" \
    U="$speed" K="$turbulence_k" OMEGA="$turbulence_omega" SWIRL="$swirl"
  local start end
  start="$(date +%s.%N)"
  if [ "$nranks" -gt 1 ]; then
    (cd "$dir" && nice -n 19 decomposePar >log.decomposePar 2>&1 &&
      nice -n 19 mpirun "${OF_MPI_FLAGS[@]}" -np "$nranks" simpleFoam -parallel >log.simpleFoam 2>&1)
  else
    (cd "$dir" && nice -n 19 simpleFoam >log.simpleFoam 2>&1)
  fi || { echo "open_water_test: $name failed:" >&2; tail -20 "$dir/log.simpleFoam" >&2; return 1; }
  end="$(date +%s.%N)"
  of_calc "$end - $start"
}

# evaluate NAME J SUCTION WALL: one result line
#   name J J_AD Jerr% Terr% Qerr% momErr% cells s/it wall eq44it bollardT dVAD
evaluate() {
  local name="$1" j="$2" suction="$3" wall="$4" dir="$work/$1"
  local dat="$dir/postProcessing/propeller/0/actuatorDiskPropeller.dat"
  local row first table_row flux_in flux_out force
  row="$(of_last_row "$dat")"
  first="$(awk '!/^#/ { print; exit }' "$dat")"
  table_row="$(tr -d '()' <"$template/constant/openWaterTable" | awk -v j="$j" '$1 + 0 == j + 0 && NF == 3')"
  [ -n "$table_row" ] || { echo "open_water_test: J = $j is not a row of the case's table" >&2; exit 1; }
  flux_in="$(of_last_row "$dir/postProcessing/inletMomentumFlux/0/surfaceFieldValue.dat")"
  flux_out="$(of_last_row "$dir/postProcessing/outletMomentumFlux/0/surfaceFieldValue.dat")"
  force="$(of_last_row "$dir/postProcessing/boundaryForces/0/force.dat")"
  # The last 20 rows' spread of V_AD: the convergence of the integrated value
  local spread
  spread="$(grep -v '^#' "$dat" | tail -20 | awk '{ v = $3; if (NR == 1 || v < lo) lo = v; if (NR == 1 || v > hi) hi = v }
                                                   END { printf "%.2e", (hi - lo) / hi }')"
  local seconds_per_iteration
  seconds_per_iteration="$(grep '^ExecutionTime' "$dir/log.simpleFoam" |
    awk '{ t[NR] = $3 } END { printf "%.4f", (t[NR] - t[1]) / (NR - 1) }')"
  awk -v name="$name" -v j="$j" -v row="$row" -v first="$first" -v tab="$table_row" \
      -v fin="$flux_in" -v fout="$flux_out" -v force="$force" -v rho="$rho" -v d="$diameter" \
      -v spi="$seconds_per_iteration" -v wall="$wall" -v spread="$spread" -v suction="$suction" 'BEGIN {
    split(row, r, " "); split(first, f, " "); split(tab, t, " ")
    split(fin, a, " "); split(fout, b, " "); split(force, c, " ")
    n = r[2]; jad = r[5]; T = r[8]; Q = r[9]; cells = r[11]; it = r[12]; applied = r[14]
    Tref = t[2] * rho * n^2 * d^4; Qref = t[3] * rho * n^2 * d^5
    balance = rho * (a[2] + b[2]) + c[2]          # x: momentum flux + (pressure + viscous) force
    printf "%s %s %.5f %+.2f %+.2f %+.2f %+.3f %d %s %.1f %d %.4g %s %s\n", name, j, jad,
      100 * (jad / j - 1), 100 * (T / Tref - 1), 100 * (Q / Qref - 1),
      100 * (applied / balance - 1), cells, spi, wall, it, f[8], spread, suction
  }' >>"$results"
}

echo "open_water_test: plugin $plugin, work $work, refinement $refine, $iterations SIMPLE iterations per run"
total_start="$(date +%s)"
of_make_mesh "$template" "$mesh_dir" "$refine" || exit 1
for suction in yes no; do
  for j in "${advance_ratios[@]}"; do
    name="J${j}_eq44_${suction}"
    wall="$(run_case "$name" "$j" "$suction" 1)" || exit 1
    evaluate "$name" "$j" "$suction" "$wall"
  done
done
# Diagnostic, no bar: the same disk without its swirl (tangential force off)
# at the middle J, which separates the swirl's share of the J_AD error.
j_mid="${advance_ratios[$(( ${#advance_ratios[@]} / 2 ))]}"
name="J${j_mid}_eq44_yes_noswirl"
wall="$(run_case "$name" "$j_mid" yes 1 no)" || exit 1
evaluate "$name" "$j_mid" "yes-noQ" "$wall"
if [ "$ranks" -gt 1 ]; then
  for j in "${advance_ratios[@]}"; do
    name="J${j}_eq44_yes_ranks${ranks}"
    wall="$(run_case "$name" "$j" yes "$ranks")" || exit 1
    evaluate "$name" "$j" "yes" "$wall"
  done
fi

# --- Report and bars ---------------------------------------------------------
failures=0
printf '\n%-6s %-6s %-8s %-8s %-8s %-8s %-9s %-6s %-7s %-7s %-6s %-9s %-8s\n' \
  "Eq.44" "J" "J_AD" "J err%" "T err%" "Q err%" "mom err%" "cells" "s/it" "wall s" "eq44it" "T(start)" "V_AD spr"
while read -r name j jad jerr terr qerr merr cells spi wall it tstart spread suction; do
  ranks_note=""
  [[ "$name" == *_ranks* ]] && ranks_note=" (${name##*_ranks} ranks)"
  printf '%-6s %-6s %-8s %-8s %-8s %-8s %-9s %-6s %-7s %-7s %-6s %-9s %-8s%s\n' \
    "$suction" "$j" "$jad" "$jerr" "$terr" "$qerr" "$merr" "$cells" "$spi" "$wall" "$it" "$tstart" "$spread" "$ranks_note"
  check() {  # check VALUE LIMIT WHAT
    if awk -v v="$1" -v l="$2" 'BEGIN { exit !(v < -l || v > l) }'; then
      echo "  FAIL $name: $3 = $1 % (bar ±$2 %)"
      failures=$((failures + 1))
    fi
  }
  check "$merr" 1 "momentum balance error"
  if ! awk -v t="$tstart" 'BEGIN { exit !(t > 0) }'; then
    echo "  FAIL $name: no thrust at the zero-inflow start (T = $tstart)"
    failures=$((failures + 1))
  fi
  if [ "$suction" = yes ]; then
    check "$jerr" 2 "J_AD error"
    check "$terr" 2 "T error"
    check "$qerr" 2 "Q error"
  fi
done <"$results"

if [ "$ranks" -gt 1 ]; then
  echo
  echo "serial vs $ranks ranks (Eq. 44 on): relative differences of the converged J_AD, T, Q"
  for j in "${advance_ratios[@]}"; do
    s="$work/J${j}_eq44_yes/postProcessing/propeller/0/actuatorDiskPropeller.dat"
    p="$work/J${j}_eq44_yes_ranks${ranks}/postProcessing/propeller/0/actuatorDiskPropeller.dat"
    line="$(awk -v s="$(of_last_row "$s")" -v p="$(of_last_row "$p")" 'BEGIN {
      split(s, a, " "); split(p, b, " "); worst = 0
      for (k = 5; k <= 9; k += 1) if (k == 5 || k == 8 || k == 9) {
        d = (b[k] - a[k]) / a[k]; if (d < 0) d = -d; if (d > worst) worst = d; out = out sprintf(" %.2e", d) }
      printf "%s %.3e %d %d", out, worst, a[11], b[11] }')"
    read -r dj dt dq worst cs cp <<<"$line"
    printf '  J = %s: dJ_AD %s, dT %s, dQ %s, cells %s / %s\n' "$j" "$dj" "$dt" "$dq" "$cs" "$cp"
    if awk -v w="$worst" 'BEGIN { exit !(w > 1e-3) }' || [ "$cs" != "$cp" ]; then
      echo "  FAIL J = $j: $ranks ranks differ from serial by $worst (bar 1e-3) or in cell count"
      failures=$((failures + 1))
    fi
  done
fi

echo
echo "Eq.44 yes-noQ: the torque not applied as swirl (diagnostic, no bar). T(start): thrust"
echo "of the first solve, from rest (V_AD = 0). V_AD spr: spread of V_AD over the last 20"
echo "iterations / V_AD (convergence). Errors: J_AD/J - 1; T/(KT(J) rho n^2 D^4) - 1;"
echo "Q/(KQ(J) rho n^2 D^5) - 1; applied force / (rho sum(phi U_x) + (p, viscous) force) - 1."
echo
echo "open_water_test: total wall time $(( $(date +%s) - total_start )) s"
[ "$keep" -eq 1 ] || find "$work" -mindepth 2 -maxdepth 2 -name 'processor*' -exec rm -rf {} +
if [ "$failures" -eq 0 ]; then
  echo "1 passed, 0 failed"
  exit 0
fi
echo "0 passed, 1 failed ($failures bar(s) not met)"
exit 1
