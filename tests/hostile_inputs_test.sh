#!/usr/bin/env bash
# Issue 10: files from anywhere, as compare meets them in users' CI. Each hostile file
# (tests/data/hostile/, written by make_hostile.py) is refused with the right exit code
# and a message naming the uri or the number and the limit, within a timeout (a hang is
# a failure, not a stuck test), and nothing outside the input's folder is read.
set -uo pipefail
orchidc=$1 root=$2
. "$root/tests/lib.sh"
h=$root/tests/data/hostile
"$orchidc" build "$root/samples/cutouts/mitten.json" -o "$tmp/m.glb" -o "$tmp/m.gltf"
"$orchidc" render "$root/samples/cutouts/mitten.json" -o "$tmp/m.png" --size 80x60 --quality draft

# refused NAME CODE TEXT COMMAND...: exits CODE within 10 s, and stderr says TEXT.
refused() {
  local name=$1 code=$2 text=$3
  shift 3
  expect_exit "$name" "$code" timeout 10 "$@"
  grep -qF -- "$text" "$tmp/err" && ok "$name: says '$text'" || bad "$name: stderr $(head -c 300 "$tmp/err")"
}

refused "a uri climbing out with .." 65 "uri '../../../../../../../../etc/passwd' climbs out of its folder" \
  "$orchidc" compare "$h/uri-passwd.gltf" "$tmp/m.gltf"
grep -q "requestedBytes\|but got" "$tmp/err" && bad "the size of /etc/passwd is echoed" || ok "nothing of /etc/passwd is echoed"
refused "a percent-encoded .." 65 "uri '../../../etc/passwd' climbs out" "$orchidc" compare "$h/uri-percent-dotdot.gltf" "$tmp/m.gltf"
refused "an absolute uri" 65 "uri '/etc/passwd' is an absolute path" "$orchidc" compare "$h/uri-absolute.gltf" "$tmp/m.gltf"
refused "a uri of ." 65 "uri '.' names a folder" "$orchidc" compare "$h/uri-dot.gltf" "$tmp/m.gltf"
refused "an image uri out of the folder" 65 "uri '../../../../etc/passwd' climbs out" "$orchidc" compare "$h/image-passwd.gltf" "$tmp/m.gltf"
refused "a uri with escape codes, cut" 65 "contains a control character" "$orchidc" compare "$h/uri-control.gltf" "$tmp/m.gltf"
if grep -q $'\x1b' "$tmp/err" || [ "$(wc -c <"$tmp/err")" -gt 400 ]; then bad "the uri is echoed raw or whole"; else ok "the uri is escaped and cut"; fi
mkdir -p "$tmp/fifo" && mkfifo "$tmp/fifo/buf.bin"
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); d["buffers"][0]["uri"]="buf.bin"; json.dump(d,open(sys.argv[2],"w"))' \
  "$h/uri-dot.gltf" "$tmp/fifo/m.gltf"
refused "a uri naming a FIFO never blocks" 66 "uri 'buf.bin': cannot open: not a regular file" "$orchidc" compare "$tmp/fifo/m.gltf" "$tmp/m.gltf"
mkdir -p "$tmp/link" && ln -s /etc/passwd "$tmp/link/buf.bin" && cp "$tmp/fifo/m.gltf" "$tmp/link/m.gltf"
refused "a uri through a link out of the folder" 65 "leads outside the input's folder" "$orchidc" compare "$tmp/link/m.gltf" "$tmp/m.gltf"

refused "a node that is its own child" 65 "malformed glTF: node 0 is its own child" "$orchidc" compare "$h/node-own-child.gltf" "$tmp/m.gltf"
refused "a node with two parents" 65 "has two parents" "$orchidc" compare "$h/node-two-parents.gltf" "$tmp/m.gltf"
refused "a node listed many times" 65 "reaches node 0 twice" "$orchidc" compare "$h/node-listed-twice.gltf" "$tmp/m.gltf"
refused "a child that is not a node" 65 "malformed glTF" "$orchidc" compare "$h/node-child-out-of-range.gltf" "$tmp/m.gltf"
refused "an accessor count of 2^62" 65 "the limit (accessor 0 alone has 4611686018427387904)" "$orchidc" compare "$h/accessor-count-2-62.gltf" "$tmp/m.gltf"
refused "an accessor count that wraps" 65 "the limit (accessor 0 alone has 6148914691236517206)" "$orchidc" compare "$h/accessor-count-wraps.gltf" "$tmp/m.gltf"
refused "JSON nested too deep" 65 "nests arrays and objects more than 64 deep" "$orchidc" compare "$h/json-too-deep.gltf" "$tmp/m.gltf"
refused "a GLB whose BIN chunk runs past its end" 65 "runs past its end" "$orchidc" compare "$h/bin-chunk-overrun.glb" "$tmp/m.glb"
python3 - "$tmp/m.gltf" "$tmp/100k.gltf" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["nodes"] += [{"mesh": 0} for _ in range(100000)]
d["scenes"][0]["nodes"] = list(range(len(d["nodes"]) - 100000, len(d["nodes"])))
json.dump(d, open(sys.argv[2], "w"))
PY
refused "100k nodes" 65 "more than 65536 nodes, the limit" "$orchidc" compare "$tmp/100k.gltf" "$tmp/m.gltf"

mkfifo "$tmp/doc.json" "$tmp/f.glb" "$tmp/f.png"
refused "a document that is a FIFO" 66 "cannot open: not a regular file" "$orchidc" check "$tmp/doc.json"
refused "a glTF that is a FIFO" 66 "cannot open: not a regular file" "$orchidc" compare "$tmp/f.glb" "$tmp/m.glb"
refused "a PNG that is a FIFO" 66 "cannot open: not a regular file" "$orchidc" compare "$tmp/f.png" "$tmp/m.png"
refused "a PNG declaring 100000 x 100000 pixels" 65 "the image is 100000 x 100000 pixels, more than the limit of 16384 on a side" \
  "$orchidc" compare "$h/png-100000x100000.png" "$tmp/m.png"
refused "a PNG one pixel wider than the limit" 65 "16385 x 1 pixels" "$orchidc" compare "$tmp/m.png" "$h/png-16385x1.png"
refused "a PNG without a header" 65 "not a PNG" "$orchidc" compare "$h/png-no-ihdr.png" "$tmp/m.png"
oiiotool --pattern constant:color=0.5,0.5,0.5 4097x4097 3 -d uint8 -o "$tmp/big.png"
refused "a PNG over the pixel budget" 65 "more than the limit of 16777216 pixels" "$orchidc" compare "$tmp/big.png" "$tmp/big.png"
oiiotool --pattern constant:color=0.5,0.5,0.5 2000x2000 3 -d uint8 -o "$tmp/big.tif" && cp "$tmp/big.tif" "$tmp/tiff.png"
expect_exit "a TIFF named .png within the limits is still compared" 0 timeout 60 "$orchidc" compare "$tmp/tiff.png" "$tmp/tiff.png"
# Hinges (issue 11): creases of 256-point zigzags, crossing one another thousands of
# times, would cost minutes to cut into the mesh; past the part's hinge budget they are
# refused before any mesh is made.
python3 - "$tmp/zigzag.ops.json" <<'PY'
import json, sys
ops = []
for k in range(200):
    y = -5 + k * 0.05
    line = [[-25, y]] + [[round(-15 + 30 * i / 253, 3), round(y + (0.6 if i % 2 else -0.6), 3)] for i in range(254)] + [[25, y]]
    ops.append({"crease": {"component": "oval", "line": line, "side": [0, 7.9], "angle": 1}})
json.dump({"format": "orchid-ops/1", "operations": ops}, open(sys.argv[1], "w"), separators=(",", ":"))
PY
refused "creases of too many hinge segments" 65 "hinge segments so far, more than the budget of 2048 for one part" \
  "$orchidc" build "$root/samples/cutouts/oval.json" --ops "$tmp/zigzag.ops.json" -o "$tmp/zigzag.glb"
[ -e "$tmp/zigzag.glb" ] && bad "a refused build left its output" || ok "the refused build left no output"

# SVG (issue 12): pugixml expands no entity and reads no external file. A billion laughs
# stays one unexpanded reference in a <title> (the drawing reads, in well under a
# second); an external entity naming /etc/passwd is never read: its reference is the
# attribute's own text, refused as a colour, and nothing of the file is echoed.
svg=$root/tests/data/svg
expect_exit "a billion laughs stays inert" 0 timeout 10 "$orchidc" check "$svg/billion-laughs.svg"
refused "an external entity is not read" 65 "data-orchid-color must be \"#rrggbb\" or \"#rgb\", not \"&xxe;\"" \
  "$orchidc" check "$svg/external-entity.svg"
grep -q "root:" "$tmp/err" && bad "something of /etc/passwd is echoed" || ok "nothing of /etc/passwd is echoed"
python3 - "$tmp" <<'PY'
import sys
tmp = sys.argv[1]
head = '<svg xmlns="http://www.w3.org/2000/svg" width="50mm" height="50mm" viewBox="0 0 50 50">'
open(tmp + "/deep.svg", "w").write(head + "<g>" * 100000 + "</g>" * 100000 + "</svg>")
open(tmp + "/wide.svg", "w").write(head + '<path id="p" d="M 0 0' + " L 1 1 L 2 0" * 40000 + '"/></svg>')
open(tmp + "/attribute.svg", "w").write(head + '<circle id="c" r="1" title="' + "x" * 1500000 + '" cx="1e999"/></svg>')
open(tmp + "/nan.svg", "w").write(head.replace('width="50mm"', 'width="NaNmm"') + '<circle r="1"/></svg>')
open(tmp + "/transform.svg", "w").write(head + '<circle r="1" transform="scale(1e999)"/></svg>')
PY
refused "100000 nested groups are refused, not a stack overflow" 65 "nests elements more than 256 deep" \
  "$orchidc" check "$tmp/deep.svg"
refused "a path over the stroke's point budget" 65 "the path flattens to more than 50000 points" "$orchidc" check "$tmp/wide.svg"
refused "a number after a huge attribute is placed" 65 "attribute.svg:1:1500122: error: component 'c': in 'cx': a number is too large (1e999)" \
  "$orchidc" check "$tmp/attribute.svg"
refused "NaN in the width" 65 "in 'width'" "$orchidc" check "$tmp/nan.svg"
refused "1e999 in a transform" 65 "in 'transform': a number is too large (1e999)" "$orchidc" check "$tmp/transform.svg"

# XML that libxml2 (so Inkscape) refuses and pugixml does not check (review of issue 12, finding 2).
python3 - "$tmp" <<'PY'
import sys
tmp = sys.argv[1]
head = '<svg xmlns="http://www.w3.org/2000/svg" width="50mm" height="50mm" viewBox="0 0 50 50">\n'
open(tmp + "/dup.svg", "w").write(head + '<path d="M0 0 L 10 0 L 10 10 Z" d="M 1 1"/>\n</svg>\n')
open(tmp + "/roots.svg", "w").write(head + '<circle r="1"/>\n</svg>\n<extra/>\n')
open(tmp + "/nul.svg", "w").write(head + '<circle r="1"/>\n</svg>\n\0')
open(tmp + "/fffe.json", "w", encoding="utf-8").write('{"format": "orchid/1", "name": "a\ufffe", "components": '
    '[{"id": "c", "kind": "cutout", "outline": [[0, 0], [1, 0], [0, 1]]}]}')
PY
refused "a repeated attribute" 65 "dup.svg:2:33: error: malformed XML: the attribute 'd' is given twice" "$orchidc" check "$tmp/dup.svg"
refused "an element after the root" 65 "roots.svg:4:2: error: malformed XML: an element after the root" "$orchidc" check "$tmp/roots.svg"
refused "a NUL byte" 65 "nul.svg:4:1: error: malformed XML: a NUL byte" "$orchidc" check "$tmp/nul.svg"
refused "a name XML cannot hold is not written into an SVG" 65 "fffe.json:1:32: error: \"name\" has the noncharacter U+FFFE" \
  "$orchidc" convert "$tmp/fffe.json" -o "$tmp/fffe.svg"
[ ! -e "$tmp/fffe.svg" ] && ok "no SVG written for it" || bad "an SVG was written with U+FFFE"

finish
