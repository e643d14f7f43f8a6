#!/usr/bin/env bash
# Files and functions stay small enough to read (ctest: repo_size_limits,
# label unit): no source file over 500 lines, no function over 80 lines,
# apart from the exceptions listed below with their reasons. Function
# lengths come from universal-ctags (its end: field), so a function is
# measured from its signature line to its closing brace.
# Usage: size_limits_test.sh SOURCE_DIR
set -euo pipefail
root=${1:?usage: size_limits_test.sh SOURCE_DIR}
cd "$root"
max_file_lines=500
max_function_lines=80

# path:function, and why it may be longer.
function_exceptions=(
  # A table of 30 malformed cases with their expected messages; splitting it
  # would scatter one table over several functions.
  "tests/engine/case/case_validation_test.cc:malformed_cases"
  # A benchmark's main prints one figure per stage in order; its length is
  # the list of stages.
  "bench/seakeeping_bench.cc:main"
)

if ! ctags --version 2>/dev/null | grep -q 'Universal Ctags'; then
  echo "universal-ctags is not installed (deploy/install-deps.sh installs it)"
  exit 77
fi

if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files --cached --others --exclude-standard -- engine server worker client cli tests bench |
                       grep -E '\.(cc|h)$')
else
  mapfile -t files < <(find engine server worker client cli tests bench -name '*.cc' -o -name '*.h')
fi
failures=0
for f in "${files[@]}"; do
  [ -f "$f" ] || continue
  lines=$(wc -l < "$f")
  if [ "$lines" -gt "$max_file_lines" ]; then
    echo "FAIL: $f has $lines lines (limit $max_file_lines)"
    failures=$((failures + 1))
  fi
done

while IFS=$'\t' read -r length file name; do
  if printf '%s\n' "${function_exceptions[@]}" | grep -qxF "$file:$name"; then
    echo "exception: $file: $name is $length lines"
    continue
  fi
  echo "FAIL: $file: function $name is $length lines (limit $max_function_lines)"
  failures=$((failures + 1))
done < <(ctags -f - --languages=C++ --kinds-C++=f --fields=+ne "${files[@]}" 2>/dev/null |
         awk -F'\t' -v limit="$max_function_lines" '{
           line = ""; end = ""
           for (i = 4; i <= NF; i++) {
             if ($i ~ /^line:/) line = substr($i, 6)
             if ($i ~ /^end:/) end = substr($i, 5)
           }
           if (end != "" && end - line + 1 > limit) printf "%d\t%s\t%s\n", end - line + 1, $2, $1
         }')

if [ "$failures" -gt 0 ]; then
  echo "$failures size limit(s) exceeded"
  exit 1
fi
echo "size limits: ${#files[@]} files <= $max_file_lines lines, functions <= $max_function_lines lines"
