# Helpers for the openfoam backend's test scripts (sourced).
#
# json_value FILE a.b.c: the scalar at that path of seaprop's summary.json
# (nlohmann's dump(2): one key per line, objects opened by `"key": {`);
# array elements by index: a.list.[1].b
json_value() {
  awk -v want="$2" '
    function path(   i, p) { p = key[1]; for (i = 2; i <= depth; i++) p = p "." key[i]; return p }
    NR == 1 { next }  # the top-level brace
    /"[^"]*": \{$/ { match($0, /"[^"]*"/); key[++depth] = substr($0, RSTART + 1, RLENGTH - 2); next }
    /"[^"]*": \[$/ { match($0, /"[^"]*"/); key[++depth] = substr($0, RSTART + 1, RLENGTH - 2); index_at[depth] = 0; next }
    /^ *[\{\[],?$/ { n = index_at[depth]++; key[++depth] = "[" n "]"; next }
    /^ *[\}\]],?$/ { depth--; next }
    /"[^"]*": / { match($0, /"[^"]*"/); k = substr($0, RSTART + 1, RLENGTH - 2); v = substr($0, RSTART + RLENGTH + 2)
                  sub(/,$/, "", v); gsub(/"/, "", v); key[depth + 1] = k; depth++; if (path() == want) print v; depth-- }
  ' "$1" | head -1
}

# within VALUE LIMIT: |VALUE| <= LIMIT (false for an empty VALUE)
within() {
  awk -v v="$1" -v l="$2" 'BEGIN { exit !(v != "" && (v < 0 ? -v : v) <= l) }'
}
