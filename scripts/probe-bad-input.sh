#!/usr/bin/env bash
# A probe of bad input nobody listed in test/cli/bad_input_test.cc: generated scenario files and
# --set values (YAML oddities, every number key given a non-number, a non-finite or an
# out-of-range value, odd spellings), each loaded by `reflexgrasp info`. Every input must end in
# time (10 s), without a signal, with exit 0 (a value YAML reads as valid) or exit 2 and exactly
# one stderr line "reflexgrasp: error: ..." that names the file or the key; inputs marked
# `refuse` must exit 2. Prints each defect and a count; exit 1 when any is found.
#
#   scripts/probe-bad-input.sh [WORKDIR]      (default: a fresh temporary directory)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${RG_BUILD_DIR:-$root/build}/reflexgrasp"
work="${1:-$(mktemp -d)}"
mkdir -p "$work"
base="$root/scenarios/grid_cup.yaml"
[ -x "$bin" ] || { echo "probe: build the CLI first (scripts/build.sh)" >&2; exit 2; }

inputs=0
defects=0

# check NAME EXPECT(refuse|either) MUST_NAME -- COMMAND...
check() {
  local name="$1" expect="$2" must="$3"
  shift 4
  inputs=$((inputs + 1))
  local rc=0
  timeout 10 "$@" >"$work/out" 2>"$work/err" </dev/null || rc=$?
  local lines
  lines=$(wc -l <"$work/err")
  local why=""
  if [ "$rc" -eq 124 ]; then
    why="no answer within 10 s"
  elif [ "$rc" -gt 124 ]; then
    why="ended by a signal (exit $rc)"
  elif [ "$rc" -ne 0 ] && [ "$rc" -ne 2 ]; then
    why="exit $rc (expected 0 or 2)"
  elif [ "$expect" = refuse ] && [ "$rc" -ne 2 ]; then
    why="accepted (exit $rc), expected a refusal"
  elif [ "$rc" -eq 2 ] && [ "$lines" -ne 1 ]; then
    why="$lines stderr lines (expected one)"
  elif [ "$rc" -eq 2 ] && ! grep -q '^reflexgrasp: error: ' "$work/err"; then
    why="stderr is not 'reflexgrasp: error: ...'"
  elif [ "$rc" -eq 2 ] && [ -n "$must" ] && ! grep -qF -- "$must" "$work/err"; then
    why="the message does not name '$must'"
  fi
  if [ -n "$why" ]; then
    defects=$((defects + 1))
    echo "DEFECT $name: $why: $(head -c 300 "$work/err" | tr '\n' ' ')"
  fi
}

# a scenario file with TEXT appended to the shipped grid scenario (a later key overrides nothing:
# the same key twice is refused, so each appended key is one the file does not set)
yaml_case() {
  local name="$1" expect="$2" text="$3"
  local f="$work/$name.yaml"
  printf '%b' "$text" >"$f"
  check "file:$name" "$expect" "$name.yaml" -- "$bin" info --scenario "$f"
}

# 1. YAML structure, each alone in a file
yaml_case lead_comma refuse ',seed: 1\n'
yaml_case lead_rbracket refuse ']\n'
yaml_case lead_rbrace refuse '}\n'
yaml_case lead_at refuse '@seed: 1\n'
yaml_case lead_backtick refuse '`seed: 1\n'
yaml_case lead_percent refuse '%YAML 9.9\n---\nseed: 1\n'
yaml_case unknown_directive either '%FOO bar\n---\nseed: 1\n'
yaml_case tab_indent refuse 'object:\n\tmass: 0.1\n'
yaml_case anchor_alias either 'seed: &s 3\nobject:\n  kind: cup\n'
yaml_case alias_undefined refuse 'seed: *nowhere\n'
yaml_case alias_as_key refuse '*k: 1\n'
yaml_case merge_key refuse 'object:\n  <<: {mass: 0.1}\n'
yaml_case tag_str refuse 'seed: !!str 3\nmodel:\n  timestep: !!str x\n'
yaml_case tag_binary refuse 'model:\n  scene: !!binary aGVsbG8=\n'
yaml_case tag_custom either 'seed: !mine 3\n'
yaml_case huge_number refuse 'seed: 1e400\n'
yaml_case hex_number either 'seed: 0x10\n'
yaml_case octal_number either 'seed: 0o17\n'
yaml_case underscore_number refuse 'seed: 1_000\n'
yaml_case bool_for_number refuse 'seed: true\n'
yaml_case null_for_number refuse 'seed: ~\n'
yaml_case list_for_number refuse 'seed: [1]\n'
yaml_case map_for_number refuse 'seed: {a: 1}\n'
yaml_case top_list refuse '- seed\n- 1\n'
yaml_case top_scalar refuse 'hello\n'
yaml_case top_number refuse '42\n'
yaml_case only_start either '---\n'
yaml_case only_end either '...\n'
yaml_case end_then_text refuse 'seed: 1\n...\ngarbage: [\n'
yaml_case doc_then_doc refuse 'seed: 1\n---\n'
yaml_case empty_file either ''
yaml_case only_comment either '# nothing\n'
yaml_case bom either '\xef\xbb\xbfseed: 2\n'
yaml_case crlf either 'seed: 2\r\nobject:\r\n  mass: 0.1\r\n'
yaml_case cr_only either 'seed: 2\robject:\r  mass: 0.1\r'
yaml_case nul_byte refuse 'seed: 2\n\x00object:\n'
yaml_case key_trailing_dot refuse 'object.: 1\n'
yaml_case key_leading_dot refuse '.mass: 1\n'
yaml_case key_double_dot refuse 'object..mass: 0.1\n'
yaml_case key_space refuse 'object mass: 0.1\n'
yaml_case key_upper refuse 'Seed: 1\n'
yaml_case key_unicode refuse 'séed: 1\n'
yaml_case key_numeric refuse '1: 2\n'
yaml_case key_null refuse '~: 1\n'
yaml_case key_complex refuse '? [a, b]\n: 1\n'
yaml_case key_quoted either '"seed": 4\n'
yaml_case key_dup_quoted refuse 'seed: 1\n"seed": 2\n'
yaml_case section_scalar refuse 'object: 3\n'
yaml_case section_list refuse 'object: [1, 2]\n'
yaml_case section_null either 'object:\n'
yaml_case nested_too_deep refuse 'object:\n  mass:\n    value: 0.1\n'
yaml_case unclosed_flow refuse 'grid: {step: 0.025\n'
yaml_case unclosed_quote refuse 'model:\n  scene: "models/scenes/table.xml\n'
yaml_case block_scalar_path refuse 'model:\n  scene: |\n    models/scenes/table.xml\n'
yaml_case folded_path refuse 'model:\n  scene: >\n    models/scenes/\n    table.xml\n'
yaml_case long_line refuse "seed: $(head -c 200000 /dev/zero | tr '\0' '9')\n"
yaml_case many_keys refuse "$(for i in $(seq 1 3000); do printf 'k%d: 1\\n' "$i"; done)"
yaml_case deep_flow refuse "seed: $(printf '[%.0s' $(seq 1 5000))$(printf ']%.0s' $(seq 1 5000))\n"
yaml_case scene_missing refuse 'model:\n  scene: models/scenes/nope.xml\n'
yaml_case scene_dir refuse 'model:\n  scene: models\n'
yaml_case scene_empty refuse 'model:\n  scene: ""\n'
yaml_case scene_devnull refuse 'model:\n  scene: /dev/null\n'
yaml_case kind_unknown refuse 'object:\n  kind: teapot\n'
yaml_case kind_case refuse 'object:\n  kind: CUP\n'
yaml_case controllers_empty_entry refuse 'grid:\n  controllers: baseline,,full\n'
yaml_case controllers_list_number refuse 'grid:\n  controllers: [1, 2]\n'
yaml_case range_three refuse 'grid:\n  x_range: [-0.1, 0.0, 0.1]\n'
yaml_case range_one refuse 'grid:\n  x_range: [0.1]\n'
yaml_case range_equal either 'grid:\n  x_range: [0.1, 0.1]\n'
yaml_case range_strings refuse 'grid:\n  x_range: [a, b]\n'
yaml_case xy_three refuse 'task:\n  target_xy: [0.5, 0.0, 0.1]\n'
yaml_case xy_nan refuse 'task:\n  target_xy: [.nan, 0.0]\n'
yaml_case offset_inf refuse 'object:\n  offset: [.inf, 0.0]\n'

# 2. every number key of the registry in a file: a non-number, a non-finite and an out-of-range
#    value, and an odd but valid spelling ("+1" style is YAML's own)
while read -r key rest; do
  range=$(grep -oE '\[[-0-9.e+]+, [-0-9.e+]+\]$' <<<"$rest" || true)
  [ -n "$range" ] || continue
  hi=$(sed -E 's/\[[^,]+, ([^]]+)\]/\1/' <<<"$range")
  lo=$(sed -E 's/\[([^,]+), .*/\1/' <<<"$range")
  section="${key%%.*}"
  leaf="${key#*.}"
  for v in ".nan" "-.inf" "'abc'" "[$lo]"; do
    name="${key}_$(tr -c 'a-z0-9' '_' <<<"$v" | head -c 8)"
    if [ "$section" = "$key" ]; then
      yaml_case "$name" refuse "$key: $v\n"
    else
      yaml_case "$name" refuse "$section:\n  $leaf: $v\n"
    fi
  done
  # above the range by a factor (or by 1 when the bound is 0)
  over=$(awk -v h="$hi" 'BEGIN { printf "%.17g", (h > 0 ? h * 10 + 1 : h + 1) }')
  check "set:${key}_over" refuse "$key" -- "$bin" info --scenario "$base" --set "$key=$over"
  under=$(awk -v l="$lo" 'BEGIN { printf "%.17g", (l > 0 ? -l : l - 1) }')
  check "set:${key}_under" refuse "$key" -- "$bin" info --scenario "$base" --set "$key=$under"
done < <("$bin" keys)

# 3. --set spellings
for a in "seed" "=3" "seed==3" "seed=3=4" " seed=3" "seed =3" "seed= " "SEED=3" "object=3" \
  "object.=3" "object.mass.x=3" "seed=[3" "seed={" "seed=!!binary eA==" "seed=*a" \
  "grid.x_range=[0.1]" "grid.x_range=0.1" "grid.controllers=" "grid.controllers=,"; do
  check "set:'$a'" refuse "--set" -- "$bin" info --scenario "$base" --set "$a"
done
for a in "seed=&a 3" "seed=3 # a comment" "seed='3'"; do
  check "set:'$a'" either "--set" -- "$bin" info --scenario "$base" --set "$a"
done

echo "probe: $inputs inputs, $defects defects"
[ "$defects" -eq 0 ]
