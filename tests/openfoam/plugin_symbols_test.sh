#!/usr/bin/env bash
# The plugin library links against the installed OpenFOAM v1912 libraries
# with no undefined symbol (issue 12's bar: `ldd -r` of the plugin), and it
# holds what the backend's cases load from it: the actuatorDiskPropeller
# fvOption, the waveGauges function object and the waveCurrentInlet
# conditions.
#
#   plugin_symbols_test.sh PLUGIN
#
# Exit 77 (ctest: skipped) when the plugin is not built.
set -uo pipefail
plugin="$1"
[ -f "$plugin" ] || { echo "plugin_symbols_test: SKIPPED: plugin $plugin not built"; exit 77; }
undefined="$(ldd -r "$plugin" 2>&1 | grep -i 'undefined symbol')"
if [ -n "$undefined" ]; then
  echo "plugin_symbols_test: undefined symbols in $plugin:"
  echo "$undefined" | head -20
  exit 1
fi
symbols="$(nm -DC --defined-only "$plugin")"
missing=0
for type in fv::actuatorDiskPropeller functionObjects::waveGauges waveCurrentInletVelocityFvPatchVectorField \
            waveCurrentInletAlphaFvPatchScalarField; do
  grep -q "Foam::${type}::typeName" <<<"$symbols" ||
    { echo "plugin_symbols_test: $plugin has no run-time type $type"; missing=1; }
done
[ "$missing" -eq 0 ] || exit 1
echo "plugin_symbols_test: passed (ldd -r: no undefined symbol; the four run-time types present)"
