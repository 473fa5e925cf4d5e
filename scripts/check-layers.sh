#!/usr/bin/env bash
# Every `#include "..."` of src/, hw/, test/ and bench/ against the layer table of docs/design.md
# ("Layers"): the table is the rule, this script only reads it. A file's row is the row naming
# the file (a glob such as `hw/emulator.*`), else the row of its folder; it may include its own
# folder and the folders its row lists. Prints one line per broken rule (file:line, what it
# includes, what its row allows) and exits 1; exits 0 when every include keeps to the table.
# Then MuJoCo's API (mj_*, mjModel, mjtNum, mjJNT_*) outside the folders that may read a model.
# Run by ctest (test layer_includes); the argument is the repository (default: this one's).
set -euo pipefail
root="$(cd "${1:-$(dirname "$0")/..}" && pwd)"
cd "$root"
table=docs/design.md

if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  list_files() { git ls-files -co --exclude-standard; }
else
  list_files() { find . -type f ! -path './.git/*' ! -path './build*' | sed 's|^\./||'; }
fi

# the files to check, one per line, after the table; every file of the repository first, so an
# include can be resolved without a file system call per line
broken=0
list_files | awk -v table="$table" '
function globre(p) {  # a row pattern as an anchored regex: * is any name part, no /
  gsub(/\./, "\\.", p); gsub(/\*/, "[^/]*", p); return "^" p "$"
}
function dir_of(p) { sub(/\/[^\/]*$/, "", p); return p }
function layer_of(p, d, n, part) {  # src/X/... -> X; hw/... -> hw; test/X/... -> test/X
  d = dir_of(p); n = split(d, part, "/")
  if (part[1] == "src") return part[2]
  if (part[1] == "test" && n >= 2) return part[1] "/" part[2]
  return part[1]
}
function ticks(s, out, t) {  # the `...` tokens of a table cell, space-separated
  out = ""
  while (match(s, /`[^`]+`/)) {
    t = substr(s, RSTART + 1, RLENGTH - 2); out = out (out == "" ? "" : " ") t
    s = substr(s, RSTART + RLENGTH)
  }
  return out
}
BEGIN {
  rows = 0; in_layers = 0
  while ((getline line < table) > 0) {
    if (line ~ /^## /) in_layers = (line ~ /^## Layers/)
    if (!in_layers || line !~ /^\| `/) continue
    n = split(line, col, "|")
    np = split(ticks(col[2]), pats, " ")
    for (i = 1; i <= np; i++) {
      rows++; pat[rows] = pats[i]; allowed[rows] = ticks(col[n - 1])
    }
  }
  if (rows == 0) {
    print table ": no layer table under \"## Layers\"; fix: restore it (folder | what | may include)"
    exit 2
  }
}
{ exists[$0] = 1; if ($0 ~ /^(src|hw|test|bench)\// && $0 ~ /\.(h|cc)$/) check[++nfiles] = $0 }
END {
  if (rows == 0) exit 2
  broken = 0
  for (f = 1; f <= nfiles; f++) {
    file = check[f]; dir = dir_of(file); row = 0
    for (r = 1; r <= rows && !row; r++) if (pat[r] !~ /\/$/ && file ~ globre(pat[r])) row = r
    for (r = 1; r <= rows && !row; r++) if (pat[r] == dir "/") row = r
    if (!row) {
      print file ":1: no row of the layer table covers it; fix: add its folder to " table " (\"Layers\")"
      broken = 1; continue
    }
    own = layer_of(file); ok = " " allowed[row] " "
    list = allowed[row]; gsub(/ /, ", ", list); rule = (list == "" ? " may include no other folder" : " may include only " list)
    ln = 0
    while ((getline line < file) > 0) {
      ln++
      if (line !~ /^[ \t]*#[ \t]*include[ \t]*"/) continue
      inc = line; sub(/^[^"]*"/, "", inc); sub(/".*$/, "", inc)
      target = ""
      if (("src/" inc) in exists) target = "src/" inc
      else if (inc in exists) target = inc
      else if (("test/" inc) in exists) target = "test/" inc
      else if ((dir "/" inc) in exists) target = dir "/" inc
      if (target == "") {
        print file ":" ln ": includes \"" inc "\", which is no file of the repository; fix: a path below src/, hw/ or test/"
        broken = 1; continue
      }
      layer = layer_of(target)
      if (layer == own || index(ok, " " layer " ")) continue
      print file ":" ln ": includes \"" inc "\" (" layer "), but " pat[row] rule " (" table ", \"Layers\")"
      broken = 1
    }
    close(file)
  }
  exit broken
}' || broken=1

# MuJoCo's API only where the table lets a folder include src/sim/ and it reads the model itself:
# an include seen through another header (app's `info` once used mjModel via sim/scene_builder.h)
# is no include line, so the calls are looked for (outside string literals and // comments: a
# warning's name in a test's text is data, not a call)
mujoco_api='\bmj[a-z]*_[a-zA-Z0-9]+|\bmjt[A-Z][a-zA-Z]*|\bmj(Model|Data|Vfs)\b|\bmj[A-Z]{2,}_'
mujoco_allowed='^(src/(sim|render|trial|study)|bench|test/(sim|render|trial|study|support))/|^hw/emulator\.'
while IFS= read -r file; do
  [[ "$file" =~ \.(cc|h)$ ]] || continue
  [[ "$file" =~ $mujoco_allowed ]] && continue
  while IFS=: read -r ln text; do
    echo "$file:$ln: calls MuJoCo's API ($(echo "$text" | grep -oE "$mujoco_api" | head -1)); fix: ask src/sim/ for it (docs/design.md, \"Layers\")"
    broken=1
  done < <(sed -E 's/"([^"\\]|\\.)*"/""/g; s|//.*||' "$file" | grep -nE "$mujoco_api" || true)
done < <(list_files | grep -E '^(src|hw|test|bench)/')
exit "$broken"
