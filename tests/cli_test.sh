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

expect_exit "schema succeeds" 0 "$orchidc" schema
python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); assert "orchid/1" in json.dumps(s)' "$tmp/out" && ok "schema is JSON about orchid/1" || bad "schema is not JSON"

finish
