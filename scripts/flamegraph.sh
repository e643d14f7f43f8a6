#!/usr/bin/env bash
# A flame graph (SVG) from `perf script` output: each box is a function, its
# width the share of samples whose stack passes through it, callers below
# callees. Hover a box for its name and share.
#
#   perf record -F 999 --call-graph dwarf -p PID -o perf.data -- sleep 10
#   perf script -i perf.data | scripts/flamegraph.sh "title" > flame.svg
#
# Frames perf could not name are shown by their library's file name.
# (Debian ships no flame graph tool; this is the folding and layout of
# Brendan Gregg's flame graphs, written for this repository.)
set -euo pipefail
title="${1:-perf samples}"

# 1. Fold: one line "root;caller;...;leaf<TAB>samples" per distinct stack.
fold() {
  awk '
    function flush(  s, i) {
      if (n == 0) return
      s = frame[n - 1]
      for (i = n - 2; i >= 0; --i) s = s ";" frame[i]
      count[s]++
      n = 0
    }
    /^[^ \t]/ { flush(); next }          # a sample header line
    /^[ \t]+[0-9a-f]+ / {                 # "  addr symbol+0xoff (dso)"
      sym = $2
      for (i = 3; i < NF; ++i) sym = sym " " $i
      if (sym == "[unknown]") { dso = $NF; gsub(/[()]/, "", dso); sub(/.*\//, "", dso); sym = "[" dso "]" }
      sub(/\+0x[0-9a-f]+$/, "", sym)
      gsub(/;/, ":", sym)
      frame[n++] = sym
      next
    }
    /^[ \t]*$/ { flush() }
    END { flush(); for (s in count) printf "%s\t%d\n", s, count[s] }'
}

# 2. Lay out the sorted stacks: a frame's box spans the samples of the
# consecutive stacks that share the path to it.
render() {
  awk -F '\t' -v title="$title" '
    function esc(s) { gsub(/&/, "\\&amp;", s); gsub(/</, "\\&lt;", s); gsub(/>/, "\\&gt;", s); gsub(/"/, "\\&quot;", s); return s }
    function color(s,  h, i) { h = 0; for (i = 1; i <= length(s) && i <= 12; ++i) h = (h * 31 + index("abcdefghijklmnopqrstuvwxyz_:", substr(s, i, 1))) % 997
                                return sprintf("rgb(%d,%d,%d)", 205 + h % 50, 80 + h % 130, 40 + h % 50) }
    { stack[NR] = $1; samples[NR] = $2; total += $2; nstacks = NR }
    END {
      width = 1200; row = 16
      # Depth first, to size the picture.
      for (i = 1; i <= nstacks; ++i) { d = split(stack[i], f, ";"); if (d > maxdepth) maxdepth = d }
      height = (maxdepth + 3) * row
      printf "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" font-family=\"monospace\" font-size=\"11\">\n", width, height
      printf "<rect width=\"100%%\" height=\"100%%\" fill=\"#fdfdf6\"/>\n"
      printf "<text x=\"%d\" y=\"14\" text-anchor=\"middle\" font-size=\"13\">%s (%d samples)</text>\n", width / 2, esc(title), total
      depth = 0; x = 0
      for (i = 1; i <= nstacks + 1; ++i) {
        d = i <= nstacks ? split(stack[i], f, ";") : 0
        common = 0
        while (common < depth && common < d && open_name[common + 1] == f[common + 1]) ++common
        for (k = depth; k > common; --k) box(open_name[k], open_x[k], x - open_x[k], k)
        for (k = common + 1; k <= d; ++k) { open_name[k] = f[k]; open_x[k] = x }
        depth = d
        if (i <= nstacks) x += samples[i]
      }
      print "</svg>"
    }
    function box(name, start, n, level,  px, pw, y, label, chars) {
      px = start / total * width; pw = n / total * width
      if (pw < 1) return  # narrower than a pixel: invisible, and the file stays small
      y = height - (level + 1) * row
      printf "<g><title>%s: %d samples, %.1f%%</title><rect x=\"%.1f\" y=\"%d\" width=\"%.1f\" height=\"%d\" fill=\"%s\" stroke=\"#fdfdf6\" stroke-width=\"0.5\"/>", esc(name), n, 100 * n / total, px, y, pw, row - 1, color(name)
      chars = int((pw - 4) / 6.6)
      if (chars >= 3) {
        label = length(name) > chars ? substr(name, 1, chars - 2) ".." : name
        printf "<text x=\"%.1f\" y=\"%d\">%s</text>", px + 2, y + row - 4, esc(label)
      }
      print "</g>"
    }'
}

fold | LC_ALL=C sort | render
