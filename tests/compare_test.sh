#!/usr/bin/env bash
# orchidc compare on real files, and the start-up contract: OpenImageIO is loaded only
# when an image is touched.
set -uo pipefail
orchidc=$1 root=$2
. "$root/tests/lib.sh"
flower=$root/samples/cutout-flower.json mitten=$root/samples/cutouts/mitten.json
"$orchidc" build "$flower" -o "$tmp/f.glb" -o "$tmp/f.gltf"
"$orchidc" build "$mitten" -o "$tmp/m.glb"
"$orchidc" render "$flower" -o "$tmp/f.png" --size 160x120 --quality draft
"$orchidc" render "$flower" -o "$tmp/f-front.png" --size 160x120 --quality draft --view front
"$orchidc" render "$flower" -o "$tmp/f-small.png" --size 80x60 --quality draft

expect_exit "a glTF equals itself" 0 "$orchidc" compare "$tmp/f.glb" "$tmp/f.glb"
expect_exit "a .gltf equals the .glb of the same flower" 0 "$orchidc" compare "$tmp/f.gltf" "$tmp/f.glb"
expect_exit "two flowers differ" 1 "$orchidc" compare "$tmp/f.glb" "$tmp/m.glb"
grep -q "^differ " "$tmp/out" && ok "the summary says differ" || bad "summary: $(cat "$tmp/out")"
expect_exit "a PNG equals itself" 0 "$orchidc" compare "$tmp/f.png" "$tmp/f.png"
expect_exit "two views differ" 1 "$orchidc" compare "$tmp/f.png" "$tmp/f-front.png" --diff "$tmp/diff.png"
[ -s "$tmp/diff.png" ] && ok "--diff writes the difference image" || bad "no difference image"
expect_exit "a generous threshold accepts them" 0 "$orchidc" compare "$tmp/f.png" "$tmp/f-front.png" --percent 100
expect_exit "images of two sizes differ" 1 "$orchidc" compare "$tmp/f.png" "$tmp/f-small.png"
expect_exit "a PNG and a glTF cannot be compared" 64 "$orchidc" compare "$tmp/f.png" "$tmp/f.glb"
expect_exit "a missing file cannot be opened" 66 "$orchidc" compare "$tmp/none.png" "$tmp/f.png"
expect_exit "a missing glTF cannot be opened" 66 "$orchidc" compare "$tmp/none.glb" "$tmp/f.glb"
oiiotool "$tmp/f.png" --ch R -o "$tmp/grey.png"
expect_exit "a grey image differs from the colour one" 1 "$orchidc" compare "$tmp/f.png" "$tmp/grey.png"
grep -q "channels" "$tmp/out" && ok "it says the channels differ" || bad "channels: $(cat "$tmp/out")"
# A .gltf with its buffer in a file beside it is read from its own folder, wherever we are.
mkdir -p "$tmp/ext/a" "$tmp/ext/b"
python3 - "$tmp/f.gltf" "$tmp/ext" <<'PY'
import base64, json, os, sys
doc = json.load(open(sys.argv[1]))
data = base64.b64decode(doc["buffers"][0]["uri"].split(",", 1)[1])
moved = bytearray(data)
moved[0:4] = b"\x00\x00\x80\x3f"  # the first x becomes 1 m
for sub, blob in (("a", data), ("b", bytes(moved))):
    doc["buffers"][0]["uri"] = "buf.bin"
    open(os.path.join(sys.argv[2], sub, "buf.bin"), "wb").write(blob)
    json.dump(doc, open(os.path.join(sys.argv[2], sub, "m.gltf"), "w"))
open(os.path.join(sys.argv[2], "buf.bin"), "wb").write(data)  # a decoy where the working folder is
PY
(cd "$tmp/ext" && "$orchidc" compare a/m.gltf b/m.gltf >"$tmp/out" 2>&1); code=$?
[ $code -eq 1 ] && ok "external buffers are read beside each glTF (exit 1)" || bad "external buffers: exit $code $(cat "$tmp/out")"

echo "not a png" >"$tmp/bad.png"
expect_exit "a file that is not a PNG is bad data" 65 "$orchidc" compare "$tmp/bad.png" "$tmp/f.png"
expect_exit "without the image module images cannot be compared" 69 env ORCHID_IMAGING_MODULE=/nonexistent.so "$orchidc" compare "$tmp/f.png" "$tmp/f.png"

# Start-up: the executable does not link OpenImageIO, and a build to .glb or .pov
# never loads it; comparing images does.
if ldd "$orchidc" | grep -qi openimageio; then bad "orchidc links OpenImageIO"; else ok "orchidc does not link OpenImageIO"; fi
LD_DEBUG=files "$orchidc" build "$flower" -o "$tmp/g.glb" -o "$tmp/g.pov" 2>"$tmp/ld.log"
if grep -qi "libOpenImageIO" "$tmp/ld.log"; then bad "a build to .glb and .pov loaded OpenImageIO"; else ok "a build to .glb and .pov never loads OpenImageIO"; fi
LD_DEBUG=files "$orchidc" compare "$tmp/f.png" "$tmp/f.png" >/dev/null 2>"$tmp/ld.log"
grep -qi "libOpenImageIO" "$tmp/ld.log" && ok "comparing images loads OpenImageIO" || bad "comparing images did not load OpenImageIO?"

finish
