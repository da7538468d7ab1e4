#!/usr/bin/env bash
# The command line as a user meets it: exit codes of DESIGN.md section 5, help that
# teaches, outputs written whole or not at all, and the same bytes on every run.
set -uo pipefail
orchidc=$1 root=$2
. "$root/tests/lib.sh"
sample=$root/samples/cutouts/mitten.json
bad_doc=$root/tests/data/bad/self-crossing.json

expect_exit "no subcommand is a usage error" 64 "$orchidc"
expect_exit "an unknown subcommand is a usage error" 64 "$orchidc" fold
grep -q "unknown command 'fold'" "$tmp/err" && ok "it names the unknown command" || bad "unknown command message: $(cat "$tmp/err")"
expect_exit "an unknown option is a usage error" 64 "$orchidc" build "$sample" -o "$tmp/a.glb" --frobnicate
expect_exit "build without -o is a usage error" 64 "$orchidc" build "$sample"
expect_exit "an output of unknown format is a usage error" 64 "$orchidc" build "$sample" -o "$tmp/a.obj"
grep -q "cannot tell the format" "$tmp/err" && ok "it says why the format is unknown" || bad "no reason for the unknown format"

expect_exit "--help succeeds" 0 "$orchidc" --help
grep -q "orchidc build" "$tmp/out" && grep -q "Exit codes" "$tmp/out" && ok "--help shows an example and the exit codes" || bad "--help lacks an example or exit codes"
expect_exit "build --help succeeds" 0 "$orchidc" build --help
grep -q ".glb" "$tmp/out" && ok "build --help names the formats" || bad "build --help does not name the formats"
expect_exit "--version succeeds" 0 "$orchidc" --version
grep -qE "^orchidc [0-9]+\.[0-9]+\.[0-9]+$" "$tmp/out" && ok "--version prints the version" || bad "--version output: $(cat "$tmp/out")"

expect_exit "a missing input cannot be opened" 66 "$orchidc" build "$tmp/none.json" -o "$tmp/a.glb"
[ ! -e "$tmp/a.glb" ] && ok "no output after a missing input" || bad "an output was written after a missing input"
expect_exit "a folder is not an input" 66 "$orchidc" check "$tmp"

echo old >"$tmp/keep.glb"
expect_exit "bad data is a data error" 65 "$orchidc" build "$bad_doc" -o "$tmp/keep.glb"
grep -qE "^.*self-crossing.json:[0-9]+:[0-9]+: error: component 'bow': " "$tmp/err" && ok "the error names file, line, column and component" || bad "error format: $(cat "$tmp/err")"
[ "$(cat "$tmp/keep.glb")" = old ] && ok "a failed build leaves the old output untouched" || bad "a failed build clobbered the old output"
[ -z "$(ls -A "$tmp" | grep -e tmp- -e "^\.orchidc-")" ] && ok "a failed build leaves no temporary file" || bad "a temporary file was left behind"

expect_exit "an output in a missing folder cannot be created" 73 "$orchidc" build "$sample" -o "$tmp/no/such/dir/a.glb"
mkdir "$tmp/folder.glb"
expect_exit "an output over a folder cannot be created" 73 "$orchidc" build "$sample" -o "$tmp/folder.glb"
rmdir "$tmp/folder.glb"
expect_exit "when one output fails none is written" 73 "$orchidc" build "$sample" -o "$tmp/first.glb" -o "$tmp/no/such/b.glb"
[ ! -e "$tmp/first.glb" ] && ok "no partial set of outputs" || bad "the first output was written although the second failed"

head -c 70000000 /dev/zero | tr '\0' ' ' >"$tmp/huge.json"
expect_exit "a huge file is refused as bad data" 65 "$orchidc" check "$tmp/huge.json"
rm -f "$tmp/huge.json"

python3 -c 'import json; print(json.dumps({"format": "orchid/1", "components": [{"id": "c%d" % i, "kind": "cutout", "outline": [[0, 0], [1, 1], [2, 2]]} for i in range(250)]}))' >"$tmp/many.json"
expect_exit "many bad components are bad data" 65 "$orchidc" check "$tmp/many.json"
[ "$(grep -c ': error: ' "$tmp/err")" -eq 100 ] && grep -q '^\.\.\. and 150 more problems$' "$tmp/err" && ok "the first 100 problems are printed, the rest counted" || bad "problem cap: $(tail -2 "$tmp/err")"

expect_exit "check accepts a good document" 0 "$orchidc" check "$sample"
grep -q ": ok" "$tmp/out" && ok "check says ok" || bad "check did not say ok"
expect_exit "check refuses a bad one" 65 "$orchidc" check "$bad_doc"

expect_exit "build writes .gltf and .glb together" 0 "$orchidc" build "$sample" -o "$tmp/a.gltf" -o "$tmp/a.glb"
[ "$(head -c 4 "$tmp/a.glb")" = glTF ] && ok ".glb is binary glTF" || bad ".glb has no glTF magic"
expect_exit "build writes again" 0 "$orchidc" build "$sample" -o "$tmp/b.gltf" -o "$tmp/b.glb"
cmp -s "$tmp/a.gltf" "$tmp/b.gltf" && cmp -s "$tmp/a.glb" "$tmp/b.glb" && ok "the same input gives the same bytes" || bad "two builds differ"
expect_exit "build - writes glTF to standard output" 0 "$orchidc" build "$sample" -o -
cmp -s "$tmp/out" "$tmp/a.gltf" && ok "standard output holds the same glTF" || bad "standard output differs from the .gltf"
perm=$(stat -c %a "$tmp/a.glb")
[ "$perm" != 600 ] && ok "outputs are ordinary files (mode $perm)" || bad "outputs keep the temporary file's mode 600"

expect_exit "analyze writes JSON and SVG" 0 "$orchidc" analyze "$sample" -o "$tmp/an.json" -o "$tmp/an.svg"
python3 - "$tmp/an.json" "$tmp/an.svg" <<'PY' && ok "the analysis is orchid-analysis/1 JSON and well-formed SVG" || bad "analysis output"
import json, sys, xml.dom.minidom
a = json.load(open(sys.argv[1]))
assert a["format"] == "orchid-analysis/1" and a["components"][0]["fold_axes"], a
xml.dom.minidom.parse(sys.argv[2])
PY
expect_exit "analyze - writes JSON to standard output" 0 "$orchidc" analyze "$sample" -o -
cmp -s "$tmp/out" "$tmp/an.json" && ok "the same JSON as the file" || bad "analyze - differs from the .json"
expect_exit "analyze refuses other formats" 64 "$orchidc" analyze "$sample" -o "$tmp/an.png"

# differs WHAT OUT REF COMMAND...: OUT is not REF, which COMMAND (a reference build) makes.
# The reference build must succeed, or a missing file would pass for a difference.
differs() {
  local what=$1 out=$2 ref=$3
  shift 3
  if "$@" >"$tmp/out" 2>"$tmp/err"; then
    if [ ! -s "$out" ]; then bad "$what: no output to compare"
    elif cmp -s "$out" "$ref"; then bad "$what: the output is the reference's"
    else ok "$what"; fi
  else
    bad "$what: the reference build failed (exit $?): $(cat "$tmp/err")"
  fi
}

trefoil=$root/samples/cutouts/trefoil.json ops=$root/samples/folded/trefoil.ops.json
expect_exit "build --ops applies an operations file" 0 "$orchidc" build "$trefoil" --ops "$ops" -o "$tmp/tf.glb"
differs "--ops folds the part" "$tmp/tf.glb" "$tmp/flat.glb" "$orchidc" build "$trefoil" -o "$tmp/flat.glb"
expect_exit "an operations file with a bad fold is bad data" 65 "$orchidc" check "$trefoil" --ops "$root/tests/data/bad/fold-outside.ops.json"
grep -q "fold-outside.ops.json:[0-9]*:[0-9]*: error: component 'trefoil'" "$tmp/err" && ok "the error is placed in the operations file" || bad "ops error: $(cat "$tmp/err")"
# Poses in an operations file, on copies the document's arrange made.
phal=$root/samples/phalaenopsis.json
expect_exit "an operations file poses the document's copies" 0 "$orchidc" build "$phal" --ops "$root/samples/phalaenopsis.ops.json" -o "$tmp/posed.glb"
differs "the operations file's poses move the parts" "$tmp/posed.glb" "$tmp/unposed.glb" \
  "$orchidc" build "$phal" -o "$tmp/unposed.glb"
expect_exit "an operations file folding a part the document copied is bad data" 65 "$orchidc" check "$phal" --ops "$root/tests/data/bad/fold-copied.ops.json"
grep -q "fold-copied.ops.json:2:[0-9]*: error: component 'petal': 'petal' was copied by an earlier mirror or arrange" "$tmp/err" \
  && ok "the fold of a copied part is placed in the operations file" || bad "ops error: $(cat "$tmp/err")"
# The default axis (Fig. 10) folds the side toward the point farthest from the head; the
# other side stays, and a fold picked there is refused at its "at".
oval=$root/samples/cutouts/oval.json
expect_exit "a default fold of the oval builds" 0 "$orchidc" analyze "$oval" --ops "$root/tests/data/default/oval-fold.ops.json" -o "$tmp/oval-fold.json"
python3 - "$tmp/oval-fold.json" "$oval" <<'PY' && ok "the default area is the oval's half toward its far end" || bad "default area: $(cat "$tmp/oval-fold.json")"
import json, sys
part = json.load(open(sys.argv[1]))["components"][0]
ring = json.load(open(sys.argv[2]))["components"][0]["outline"]
whole = 0.5 * sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(ring, ring[1:] + ring[:1]))
(area,) = part["foldable_areas"]
assert part["fold_axes"][0]["kind"] == "default" and 0.45 * whole < area["area"] < 0.55 * whole, area
assert part["folds"][0]["area"] == 0
PY
expect_exit "a default fold picked on the side that stays is bad data" 65 "$orchidc" check "$oval" --ops "$root/tests/data/default/oval-stays.ops.json"
grep -q "oval-stays.ops.json:2:[0-9]*: error: component 'oval': \"at\" (-5, 0) is on the side of the default fold axis that stays" "$tmp/err" \
  && ok "the default fold on the staying side is placed at its \"at\"" || bad "default error: $(cat "$tmp/err")"
# A curved crease (issue 11): an operations file bends the petal's tip along an arc; one
# whose line crosses itself is refused at the line, with the reason.
petal=$root/samples/folded/curved-crease.json
cat >"$tmp/loop.ops.json" <<'JSON'
{"format": "orchid-ops/1", "operations": [
  {"crease": {"component": "petal", "line": [[-14, 20], [14, 30], [14, 22], [-14, 32]], "side": [0, 38], "angle": 30}}]}
JSON
expect_exit "a crease whose line crosses itself is bad data" 65 "$orchidc" check "$petal" --ops "$tmp/loop.ops.json"
grep -q "loop.ops.json:2:[0-9]*: error: component 'petal': the crease crosses itself (its segments 1 and 3 meet)" "$tmp/err" \
  && ok "the self-crossing crease is placed at its line" || bad "crease error: $(cat "$tmp/err")"

expect_exit "schema succeeds" 0 "$orchidc" schema
python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); assert "orchid/1" in json.dumps(s)' "$tmp/out" && ok "schema is JSON about orchid/1" || bad "schema is not JSON"


# Echoed input is quoted and cut (DESIGN.md section 5): ids, keys, kinds, colours, and
# operations naming unknown parts, with escape codes, bells, newlines, bytes that are not
# UTF-8 and a 512 KB id (the file's budget is 2 MiB), print a short stderr with no control byte but the line ends.
python3 - "$tmp/hostile.json" <<'PY'
import json, sys
evil = "\u001b[31m\u0007\u001b]0;pwned\u0007\nline\u009b"
tri = [[0, 0], [10, 0], [0, 10]]
doc = {"format": "orchid/1", "units": evil, "components": [
    {"id": "c", "kind": "cutout", "outline": tri, "material": {"color": evil}},
    {"id": evil, "kind": evil, "outline": tri, evil: 1},
    {"id": "x" * (1 << 19), "kind": "cutout", "outline": tri}],
    "operations": [{"fold": {"component": "y" * (1 << 19), "at": [1, 1], "angle": 10}},
                   {"rotate": {"component": "c" * 70, "yaw": 5}}]}
open(sys.argv[1], "w").write(json.dumps(doc))
doc = {"format": "orchid/1", "components": [{"id": "c", "kind": "cutout", "outline": tri}],
       "operations": [{"fold": {"component": evil + "y" * (1 << 20), "at": [1, 1], "angle": 10}}]}
open(sys.argv[1].replace(".json", "-op.json"), "w").write(json.dumps(doc))
PY
# Bytes that are not UTF-8 can only come from the command line (the JSON parser refuses them).
expect_exit "a hostile document is a data error" 65 "$orchidc" check "$tmp/hostile.json"
no_control_bytes() {  # C0 but the line ends, DEL, NUL, and C1 controls in UTF-8
  ! LC_ALL=C grep -q $'[\x01-\x09\x0b-\x1f\x7f]' "$1" && ! LC_ALL=C grep -q $'\xc2[\x80-\x9f]' "$1" &&
    ! tr -d -c '\000' <"$1" | grep -q .
}
no_control_bytes "$tmp/err" && ok "no raw control byte reaches the terminal" || bad "raw control bytes in: $(cat -v "$tmp/err" | head -c 600)"
size=$(wc -c <"$tmp/err") lines=$(wc -l <"$tmp/err")
[ "$size" -lt 4000 ] && ok "a 512 KB id prints a short message ($size bytes, $lines lines)" || bad "stderr is $size bytes"
grep -qF "\"$(printf 'x%.0s' $(seq 64))\"... (524288 bytes)" "$tmp/err" && grep -qF 'unknown kind "\x1b[31m\x07' "$tmp/err" &&
  ok "the echoed text is escaped and cut, saying its length" || bad "not quoted and cut: $(head -c 600 "$tmp/err")"
expect_exit "an operation on a hostile unknown part is a data error" 65 "$orchidc" check "$tmp/hostile-op.json"
no_control_bytes "$tmp/err" && [ "$(wc -c <"$tmp/err")" -lt 1000 ] &&
  grep -qF "component '\x1b[31m\x07\x1b]0;pwned\x07\x0aline\u009byyy" "$tmp/err" &&
  ok "the unknown part's name is escaped and cut where the flower echoes it" || bad "unknown part echoed: $(head -c 600 "$tmp/err" | cat -v)"
printf '{"format": "orchid/1", "name": "ab\xff\xfe\x1b[2J"}' >"$tmp/not-utf8.json"
expect_exit "a document that is not UTF-8 is a data error" 65 "$orchidc" check "$tmp/not-utf8.json"
no_control_bytes "$tmp/err" && ! LC_ALL=C grep -q $'\xff' "$tmp/err" && grep -qF '\xff' "$tmp/err" &&
  ok "the parser's message shows the bytes that are not UTF-8 escaped" || bad "parser message: $(cat -v "$tmp/err")"
python3 -c 'import sys; k = "k" * (1 << 20); open(sys.argv[1], "w").write("{\"%s\": 1, \"%s\": 2}" % (k, k))' "$tmp/dup.json"
expect_exit "a 1 MB duplicate key is a data error" 65 "$orchidc" check "$tmp/dup.json"
[ "$(wc -c <"$tmp/err")" -lt 5000 ] && ok "a message never passes a few kilobytes" || bad "the duplicate key message is $(wc -c <"$tmp/err") bytes"
expect_exit "an unknown command of hostile bytes is a usage error" 64 "$orchidc" $'bu\x1b[2J\xff\x07ild'
no_control_bytes "$tmp/err" && grep -qF "unknown command 'bu\x1b[2J\xff\x07ild'" "$tmp/err" &&
  ok "the unknown command is echoed escaped" || bad "unknown command echoed: $(cat -v "$tmp/err")"
expect_exit "a hostile number option is a usage error" 64 "$orchidc" render "$sample" -o "$tmp/v.png" --timeout $'\x1b[2J\x07'
no_control_bytes "$tmp/err" && grep -qF 'Run with --help' "$tmp/err" && ok "CLI11's own message echoes the value escaped" || bad "CLI11 echoed: $(cat -v "$tmp/err")"
expect_exit "a hostile --view is a usage error" 64 "$orchidc" render "$sample" -o "$tmp/v.png" --view "$(printf 'v\033[2J%.0s' $(seq 5000))"
no_control_bytes "$tmp/err" && [ "$(wc -c <"$tmp/err")" -lt 1000 ] && ok "a hostile option value is echoed escaped and cut" || bad "--view echoed: $(head -c 600 "$tmp/err" | cat -v)"
# The whole command's work budget (base/budget.h, README "Work budget"): each hostile
# case of issue 10 is refused up front, exit 65, with the number and the budget.
budgets=$root/tests/data/budgets
refused() {  # refused WHAT MESSAGE COMMAND...: exit 65 and MESSAGE on standard error
  local what=$1 message=$2
  shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"
  local status=$?
  if [ "$status" -ne 65 ]; then bad "$what: exit $status, not 65: $(head -c 300 "$tmp/err")"
  elif ! grep -qF -- "$message" "$tmp/err"; then bad "$what: no '$message' in: $(head -c 300 "$tmp/err")"
  else ok "$what"; fi
}
refused "256 parts at a fine detail ask for too many outline points" \
  "outline points, more than the budget of 5e+04 for one command" "$orchidc" build "$budgets/many-fine-parts.json" -o "$tmp/bud.glb"
refused "a column at a fine detail asks for too many triangles" \
  "triangles, more than the budget of 1e+06 for one command" "$orchidc" build "$budgets/column-fine.json" -o "$tmp/bud.glb"
refused "a sliver at a fine detail asks for too many outline points" \
  "outline points, more than the budget of 5e+04 for one command" "$orchidc" analyze "$budgets/sliver-fine-detail.json" -o "$tmp/bud.json"
expect_exit "a near-collinear sliver at its default detail builds" 0 "$orchidc" analyze "$budgets/sliver.json" -o "$tmp/bud.json"
[ ! -e "$tmp/bud.glb" ] && ok "a refused build writes nothing" || bad "a refused build left $tmp/bud.glb"
python3 - "$tmp" <<'PY'
import sys
tmp = sys.argv[1]
rotate = '{"rotate": {"component": "mitten", "yaw": 1}}'
with open(tmp + "/big.ops.json", "w") as f:  # 1.7 MB: under a file's limit, three over the command's
    f.write('{"format": "orchid-ops/1", "operations": [' + ", ".join([rotate] * 36000) + "]}")
with open(tmp + "/many.ops.json", "w") as f:
    f.write('{"format": "orchid-ops/1", "operations": [' + ", ".join([rotate] * 10001) + "]}")
with open(tmp + "/tiny-numbers.json", "w") as f:  # 30 MB
    f.write('{"format": "orchid/1", "components": [{"id": "a", "kind": "cutout", "outline": [' +
            ",".join(["[0,0]"] * 5000000) + "]}]}")
with open(tmp + "/values.json", "w") as f:  # 1.8 MB, 9e5 values
    f.write('{"format": "orchid/1", "components": [{"id": "a", "kind": "cutout", "outline": [' +
            ",".join(["[0,0]"] * 300000) + "]}]}")
PY
mitten=$root/samples/cutouts/mitten.json
refused "three --ops files are over the command's bytes" "bytes, more than the budget of 4194304 for one command" \
  "$orchidc" build "$mitten" --ops "$tmp/big.ops.json" --ops "$tmp/big.ops.json" --ops "$tmp/big.ops.json" -o "$tmp/bud.glb"
refused "an --ops file of 10001 operations is over the command's operations" \
  "10001 operations, more than the budget of 10000 for one command" "$orchidc" build "$mitten" --ops "$tmp/many.ops.json" -o "$tmp/bud.glb"
refused "a 30 MB document is refused by its size" "bytes, more than the budget of 4194304 for one command" \
  "$orchidc" build "$tmp/tiny-numbers.json" -o "$tmp/bud.glb"
refused "a document of too many tiny numbers is refused by their count" "more than 250000 values in one document" \
  "$orchidc" check "$tmp/values.json"

# SVG drawings (issue 12): every command that reads a document reads Inkscape SVG too.
svg=$root/tests/data/svg
expect_exit "check takes an SVG drawing" 0 "$orchidc" check "$svg/orchid.svg"
grep -q "orchid.svg: ok (6 components)" "$tmp/out" && ok "check counts the drawing's components" || bad "check of SVG: $(cat "$tmp/out")"
expect_exit "build takes an SVG drawing" 0 "$orchidc" build "$svg/orchid.svg" -o "$tmp/svg.glb" -o "$tmp/svg.gltf"
[ "$(head -c 4 "$tmp/svg.glb")" = glTF ] && ok "the SVG's .glb is binary glTF" || bad "the SVG's .glb has no glTF magic"
grep -q '"dorsal-sepal"' "$tmp/svg.gltf" && ok "the SVG's group ids name the glTF's nodes" || bad "no node dorsal-sepal in the SVG's glTF"
expect_exit "check takes the drawing as Inkscape saved it" 0 "$orchidc" check "$svg/orchid-inkscape.svg"
grep -q "ok (6 components)" "$tmp/out" && ok "Inkscape's save keeps the six components" || bad "Inkscape's save: $(cat "$tmp/out")"
expect_exit "analyze takes an SVG drawing" 0 "$orchidc" analyze "$svg/orchid.svg" -o "$tmp/svg-analysis.json"
expect_exit "a bad path in an SVG is bad data" 65 "$orchidc" build "$svg/bad-path.svg" -o "$tmp/bad-svg.glb"
grep -qF "bad-path.svg:3:30: error: component 'leaf': in 'd': path command 'X' is not an SVG command" "$tmp/err" &&
  ok "the bad path command is placed at FILE:LINE:COL" || bad "bad path message: $(cat "$tmp/err")"
[ ! -e "$tmp/bad-svg.glb" ] && ok "a bad SVG leaves no output" || bad "a bad SVG left an output"
# Hand-drawn strokes overshoot a joint as often as they fall short: ends 0.3 mm past each
# other are cut at their crossing, as 0.3 mm gaps are closed (the reviewer's lens).
expect_exit "an outline whose strokes overshoot at the joints builds" 0 "$orchidc" build "$svg/overshoot.svg" -o "$tmp/overshoot.glb"
for f in malformed:4:3 zero-viewbox:1:77 two-outlines:4:6 no-roles:4:6 not-finite:2:31; do
  expect_exit "check refuses ${f%%:*}.svg" 65 "$orchidc" check "$svg/${f%%:*}.svg"
  grep -q "^.*${f%%:*}.svg:${f#*:}: error: " "$tmp/err" && ok "${f%%:*}.svg is refused at ${f#*:}" || bad "${f%%:*}.svg: $(cat "$tmp/err")"
done

finish
