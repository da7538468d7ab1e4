#!/usr/bin/env bash
# Outputs as a careful CI user expects them (DESIGN.md section 5): an output that is the
# same file as an input is refused before anything is written, whatever name reaches it;
# any legal file name can be an output; a POV-Ray that does not deliver the PNG asked for
# is a failure, not a success; standard output that cannot be written is exit 74; and
# options that are not numbers are refused by name.
set -uo pipefail
orchidc=$(realpath "$1") root=$2
. "$root/tests/lib.sh"
cp "$root/samples/cutouts/mitten.json" "$tmp/doc.json"
cp "$root/samples/phalaenopsis.json" "$tmp/phal.json" && cp "$root/samples/phalaenopsis.ops.json" "$tmp/phal.ops.json"
cp "$tmp/doc.json" "$tmp/original.json"
cd "$tmp" || exit 1

# same_file NAME COMMAND...: COMMAND is refused (64), says so, and doc.json is unchanged.
same_file() {
  local name=$1
  shift
  expect_exit "$name is refused" 64 "$orchidc" "$@"
  grep -q "is the input .* (the same file)" "$tmp/err" && ok "$name: it says the output is the input" \
    || bad "$name: message: $(cat "$tmp/err")"
  cmp -s doc.json original.json && ok "$name: the input is untouched" || { bad "$name: the input changed"; cp original.json doc.json; }
}
ln doc.json hard.json && ln -s doc.json soft.json && ln -s doc.json doc.gltf && cp doc.json doc.png
same_file "analyze over its document" analyze doc.json -o doc.json
same_file "analyze over ./document" analyze doc.json -o ./doc.json
same_file "analyze over a hard link to the document" analyze doc.json -o hard.json
same_file "analyze over a symlink to the document" analyze doc.json -o soft.json
same_file "analyze over the document named by a symlink" analyze soft.json -o "$tmp/doc.json"
same_file "build over its document" build doc.json -o x.glb -o doc.gltf
same_file "render over its document" render doc.png -o doc.png
cp phal.ops.json ops-before.json
expect_exit "analyze over its operations file is refused" 64 "$orchidc" analyze phal.json --ops phal.ops.json -o phal.ops.json
cmp -s phal.ops.json ops-before.json && ok "the operations file is untouched" || bad "the operations file changed"
[ ! -e x.glb ] && ok "nothing else was written either" || bad "x.glb was written before the refusal"
python3 - a.png b.png <<'PY'
import struct, sys, zlib
chunk = lambda t, d: struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d))
for name in sys.argv[1:]:
    raw = b"".join(b"\0" + b"\x40\x80\xc0" * 8 for _ in range(6))
    open(name, "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 8, 6, 8, 2, 0, 0, 0))
                           + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
PY
cp a.png a-before.png
expect_exit "compare --diff over its input A is refused" 64 "$orchidc" compare a.png b.png --diff a.png
cmp -s a.png a-before.png && ok "A is untouched" || bad "compare --diff overwrote A"
ln b.png b-link.png
expect_exit "compare --diff over a hard link to B is refused" 64 "$orchidc" compare a.png b.png --diff b-link.png
expect_exit "compare --diff elsewhere still works" 0 "$orchidc" compare a.png b.png --diff d.png
[ -s d.png ] && [ -z "$(ls -A | grep -e '^\.orchidc')" ] && ok "the difference image is written, nothing else" \
  || bad "diff: $(ls -A)"

# The longest names the file system allows: staged under a short name, renamed into place.
long=$(printf 'n%.0s' $(seq 250))
expect_exit "a 254-byte output name works" 0 "$orchidc" build doc.json -o "$long.glb"
[ -s "$long.glb" ] && ok "the file with the long name is written" || bad "no $long.glb"
expect_exit "a 255-byte analysis name works" 0 "$orchidc" analyze doc.json -o "${long}n.svg"
[ -z "$(ls -A | grep -e '^\.orchidc' -e 'tmp-')" ] && ok "no staging file is left" || bad "left: $(ls -A | grep -e '^\.')"

# A POV-Ray that says it succeeded but wrote something else is a failed tool (exit 70).
printf '#!/bin/sh\necho "this is not a png at all, only text" > image.png\n' >text-povray
printf '#!/bin/sh\ncp "%s/a.png" image.png\n' "$tmp" >small-povray
chmod +x text-povray small-povray
printf old >x.png
for fake in text small; do
  expect_exit "a POV-Ray that writes no PNG of the size asked ($fake) fails" 70 env ORCHID_POVRAY="$tmp/$fake-povray" \
    "$orchidc" build doc.json -o x.png
  grep -q "POV-Ray exited 0 but its image.png is not a 800 x 600 PNG" "$tmp/err" && ok "it says why ($fake)" \
    || bad "$fake: message: $(cat "$tmp/err")"
  [ "$(cat x.png)" = old ] && ok "the previous x.png is untouched ($fake)" || bad "$fake: x.png was replaced"
done

# Standard output that cannot take the output: exit 74, with the reason.
full() {
  expect_exit "$1 to a full standard output is an I/O error" 74 sh -c 'exec "$@" >/dev/full' - "$orchidc" "${@:2}"
  grep -q "cannot write to standard output: No space left on device" "$tmp/err" && ok "$1: it says why" \
    || bad "$1: message: $(cat "$tmp/err")"
}
full "--help" --help
full "build --help" build --help
full "--version" --version
full "check" check doc.json
full "schema" schema
full "build -o -" build doc.json -o -
full "analyze -o -" analyze doc.json -o -
full "compare" compare a.png b.png

# Numbers that are no numbers: refused by name, before anything is read.
for bad_value in nan inf -inf; do
  expect_exit "--tolerance $bad_value is refused" 64 "$orchidc" compare x.glb x.glb "--tolerance=$bad_value"
  grep -q -- "--tolerance" "$tmp/err" && ok "it names --tolerance ($bad_value)" || bad "tolerance: $(cat "$tmp/err")"
done
expect_exit "--threshold nan is refused" 64 "$orchidc" compare a.png b.png --threshold nan
grep -q -- "--threshold must be" "$tmp/err" && ok "it names --threshold" || bad "threshold: $(cat "$tmp/err")"
expect_exit "--percent nan is refused" 64 "$orchidc" compare a.png b.png --percent nan
expect_exit "identical images with the default threshold are equal" 0 "$orchidc" compare a.png b.png

finish
