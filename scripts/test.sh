#!/usr/bin/env bash
# Installs the dependencies, builds seaprop and runs every test (unit,
# validation, integration). This is the README's test command; CI runs it.
# The sanitizer builds are scripts/sanitize.sh's (docs/sanitizers.md).
#   scripts/test.sh              # build/ (RelWithDebInfo) + ctest
#   SEAPROP_OPENFOAM=OFF scripts/test.sh # without OpenFOAM and the plugin's tests
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
build_dir=build
extra=()
# OpenFOAM v1912 (Debian packages) and the headers the openfoam/ plugin is
# compiled against, kept in the build tree.
if [ "${SEAPROP_OPENFOAM:-ON}" = ON ]; then
  bash deploy/install-openfoam.sh "$PWD/$build_dir/openfoam-src"
  extra+=(-DSEAPROP_OPENFOAM_SOURCE_DIR="$PWD/$build_dir/openfoam-src")
else
  extra+=(-DSEAPROP_BUILD_OPENFOAM=OFF)
fi
cmake -S . -B "$build_dir" "${extra[@]}" >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)" ${SEAPROP_TEST_LABEL:+-L "$SEAPROP_TEST_LABEL"}
