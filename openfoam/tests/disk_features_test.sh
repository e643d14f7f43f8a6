#!/usr/bin/env bash
# actuatorDiskPropeller beyond open water (issue 12), on the open-water mesh:
#   1. moving mesh: the whole mesh turns as a solid body (solidBody /
#      rotatingMotion, 2 rad/s about z through (0.1 0 0), pimpleFoam, 10 steps);
#      the written origin and axis equal the exact rigid transform of the
#      dictionary's pose (1e-9 m, 1e-9) and the disk keeps its cell count;
#   2. twin screws: two instances in one case write their own files; the
#      governed one (rpmMode thrust, 8 N, relaxation 0.5) reaches its set
#      value within 1e-4 relative (the two turn in opposite senses).
# Both start from the uniform stream (the start from rest is checked by
# open_water_test.sh).
#
#   disk_features_test.sh PLUGIN_SO WORK_DIR
#
# Exits 0 when all hold, 1 otherwise, 77 without OpenFOAM or the plugin.
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 PLUGIN_SO WORK_DIR" >&2; exit 2; }
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/of_case_lib.sh"
of_require "$1"
mkdir -p "$2"
work="$(cd "$2" && pwd)"
cases="$here/../cases"
readonly n_fixed=11.9047619048   # J = 0.6 at U = 1 m/s, D = 0.14 m
failures=0
fail() { echo "  FAIL $*"; failures=$((failures + 1)); }

of_make_mesh "$cases/open_water" "$work/mesh" 1

echo "disk_features_test: moving mesh (solidBody rotatingMotion)"
moving="$work/moving"
of_case "$cases/open_water" "$work/mesh" "$moving" "$cases/moving_disk"
of_fill "$moving" PLUGIN="$OF_PLUGIN" N="$n_fixed" SUCTION=yes SWIRL=yes U=1.0 K=1.5e-4 OMEGA=1.6
# From the uniform stream at full load: the transient start from rest is not
# what this checks
sed -i 's/rampTime  *30;.*/rampTime        0;/' "$moving/constant/fvOptions"
sed -i 's/^internalField .*/internalField   uniform (1.0 0 0);/' "$moving/0/U"
(cd "$moving" && nice -n 19 pimpleFoam >log.pimpleFoam 2>&1) || { tail -20 "$moving/log.pimpleFoam"; exit 1; }
# rows: t ... cells(11) ... origin(15-17) axis(18-20)
if ! awk '!/^#/ {
    theta = 2 * $1; c = cos(theta); s = sin(theta)
    ox = 0.1 - 0.1 * c; oy = -0.1 * s; ax = -c; ay = -s
    e = 0
    d = $15 - ox; if (d < 0) d = -d; if (d > e) e = d
    d = $16 - oy; if (d < 0) d = -d; if (d > e) e = d
    d = $18 - ax; if (d < 0) d = -d; if (d > e) e = d
    d = $19 - ay; if (d < 0) d = -d; if (d > e) e = d
    d = $17; if (d < 0) d = -d; if (d > e) e = d
    if (e > worst) worst = e
    if (rows == 0) cells = $11; else if ($11 != cells) changed = 1
    rows++
  }
  END {
    printf "  %d steps, worst deviation of origin/axis from the exact transform %.2e, cells %d%s\n",
      rows, worst, cells, changed ? " (changed)" : ""
    exit !(rows == 10 && worst < 1e-9 && !changed)
  }' "$moving/postProcessing/propeller/0/actuatorDiskPropeller.dat"; then
  fail "moving mesh: the disk does not follow the solid-body motion"
fi

echo "disk_features_test: twin disks, one governed to 8 N"
twin="$work/twin"
of_case "$cases/open_water" "$work/mesh" "$twin" "$cases/twin_disks"
of_fill "$twin" PLUGIN="$OF_PLUGIN" ITERATIONS=120 N="$n_fixed" U=1.0 K=1.5e-4 OMEGA=1.6
sed -i 's/^internalField .*/internalField   uniform (1.0 0 0);/' "$twin/0/U"
(cd "$twin" && nice -n 19 simpleFoam >log.simpleFoam 2>&1) || { tail -20 "$twin/log.simpleFoam"; exit 1; }
for name in portPropeller starboardPropeller; do
  dat="$twin/postProcessing/$name/0/actuatorDiskPropeller.dat"
  [ -f "$dat" ] || { fail "$name: no $dat"; continue; }
  read -r n vad t q <<<"$(of_last_row "$dat" | awk '{ print $2, $3, $8, $9 }')"
  echo "  $name: n = $n 1/s, V_AD = $vad m/s, T = $t N, Q = $q N m"
done
t_governed="$(of_last_row "$twin/postProcessing/starboardPropeller/0/actuatorDiskPropeller.dat" | awk '{ print $8 }')"
awk -v t="$t_governed" 'BEGIN { d = t / 8 - 1; if (d < 0) d = -d; exit !(d <= 1e-4) }' ||
  fail "starboardPropeller: T = $t_governed N, set value 8 N"
grep -q 'rpmMode thrust' "$twin/postProcessing/starboardPropeller/0/actuatorDiskPropeller.dat" ||
  fail "starboardPropeller: the header does not record the thrust mode"

if [ "$failures" -eq 0 ]; then
  echo "1 passed, 0 failed"
  exit 0
fi
echo "0 passed, 1 failed ($failures check(s))"
exit 1
