#!/usr/bin/env bash
# The engine's layering check (cmake/check_module_includes.cmake) refuses an
# include of an undeclared module and accepts declared ones (ctest:
# repo_layering_check, label unit). The build runs the same script before
# each module compiles (cmake/engine_module.cmake).
# Usage: layering_check_test.sh SOURCE_DIR
set -euo pipefail
root=${1:?usage: layering_check_test.sh SOURCE_DIR}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
module="$work/engine/propeller"
mkdir -p "$module"
check() {
  cmake -DMODULE=propeller -DMODULE_DIR="$module" "-DALLOWED=common;waves" -DSTAMP="$work/stamp" \
        -P "$root/cmake/check_module_includes.cmake"
}

printf '#include "engine/propeller/a.h"\n#include "engine/waves/regular_wave.h"\n#include <cmath>\n' > "$module/a.cc"
if ! check > "$work/ok.log" 2>&1; then
  cat "$work/ok.log"
  echo "FAIL: includes of the module itself and of a declared dependency were refused"
  exit 1
fi
[ -f "$work/stamp" ] || { echo "FAIL: no stamp written for an allowed module"; exit 1; }

rm -f "$work/stamp"
printf '#include "engine/simulation/case_model.h"\n' > "$module/b.h"
if check > "$work/bad.log" 2>&1; then
  echo "FAIL: an include of engine/simulation/ from engine/propeller/ was accepted"
  exit 1
fi
grep -q 'engine/propeller/b.h includes engine/simulation/case_model.h' "$work/bad.log" ||
  { cat "$work/bad.log"; echo "FAIL: the error does not name the file and the include"; exit 1; }
grep -q 'common, waves' "$work/bad.log" || { cat "$work/bad.log"; echo "FAIL: the error does not list the allowed modules"; exit 1; }
[ ! -f "$work/stamp" ] || { echo "FAIL: stamp written although the check failed"; exit 1; }
echo "layering check: declared includes accepted, engine/propeller -> engine/simulation refused"
