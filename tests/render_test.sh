#!/usr/bin/env bash
# POV-Ray scenes and renders as a user meets them: every sample's scene parses and
# renders in POV-Ray 3.7 with no warning, renders are deterministic, the temporary
# folder goes away, and a missing POV-Ray or a render that takes too long is reported.
set -uo pipefail
orchidc=$1 root=$2
. "$root/tests/lib.sh"
sample=$root/samples/cutout-flower.json

# POV-Ray itself on each scene orchidc writes, the way a user would run it.
mkdir -p "$tmp/home/.povray/3.7" && : >"$tmp/home/.povray/3.7/povray.conf"
while IFS= read -r doc; do
  stem=$(basename "$doc" .json)
  if ! "$orchidc" build "$doc" -o "$tmp/$stem.pov"; then bad "$stem: no scene"; continue; fi
  grep -q '#include' "$tmp/$stem.pov" && bad "$stem: the scene includes a file"
  (cd "$tmp" && HOME="$tmp/home" povray -D "+I$stem.pov" "+O$stem-pov.png" +W64 +H48 -V >"$stem.log" 2>&1)
  code=$?
  warnings=$(grep -E 'Possible Parse Error|Parse Warning|^Warning:|Parse Error' "$tmp/$stem.log")
  if [ $code -eq 0 ] && [ -z "$warnings" ] && [ -s "$tmp/$stem-pov.png" ]; then
    ok "$stem: POV-Ray 3.7 parses and renders the scene with no warning"
  else
    bad "$stem: POV-Ray exit $code: $warnings"
  fi
done < <(find "$root/samples" -name '*.json' ! -name '*.ops.json' | sort)

# orchidc render: options, determinism, clean-up.
mkdir -p "$tmp/t"
TMPDIR="$tmp/t" "$orchidc" render "$sample" -o "$tmp/a.png" --size 200x150 --quality draft 2>"$tmp/err"
code=$?
[ $code -eq 0 ] && [ ! -s "$tmp/err" ] && ok "render succeeds without a warning" || bad "render: exit $code $(cat "$tmp/err")"
[ -z "$(ls -A "$tmp/t")" ] && ok "the temporary folder is removed" || bad "left in TMPDIR: $(ls -A "$tmp/t")"
python3 - "$tmp/a.png" <<'PY' && ok "the PNG is 200 x 150" || bad "the PNG has the wrong size"
import struct, sys
d = open(sys.argv[1], "rb").read()
assert d[:8] == b"\x89PNG\r\n\x1a\n" and struct.unpack(">II", d[16:24]) == (200, 150)
PY
"$orchidc" render "$sample" -o "$tmp/b.png" --size 200x150 --quality draft
cmp -s "$tmp/a.png" "$tmp/b.png" && ok "two draft renders are byte-identical" || bad "two draft renders differ"
# Final quality anti-aliases, which POV-Ray does differently from run to run when it
# shares the image out among threads: several renders of a case where that showed (the
# column at 320 x 240 gave 3 different images in 6 renders on 2 threads).
same=1
"$orchidc" render "$root/samples/column.json" -o "$tmp/c.png" --size 320x240
for i in 1 2 3 4 5; do
  "$orchidc" render "$root/samples/column.json" -o "$tmp/d.png" --size 320x240
  cmp -s "$tmp/c.png" "$tmp/d.png" || same=0
done
[ $same -eq 1 ] && ok "six final renders are byte-identical" || bad "final renders differ"
for view in front three-quarter side top; do
  "$orchidc" render "$sample" -o "$tmp/$view.png" --view "$view" --size 64x48 --quality draft && ok "--view $view" || bad "--view $view"
done
"$orchidc" render "$sample" -o "$tmp/s.png" --size 64x48 --quality draft --scene "$tmp/s.pov" && [ -s "$tmp/s.pov" ] \
  && ok "--scene writes the scene too" || bad "--scene"
"$orchidc" build "$sample" -o "$tmp/e.png" -o "$tmp/e.glb" && [ "$(head -c 4 "$tmp/e.png" | tail -c 3)" = PNG ] \
  && ok "build -o x.png renders" || bad "build -o x.png"

expect_exit "an unknown view is a usage error" 64 "$orchidc" render "$sample" -o "$tmp/x.png" --view isometric
expect_exit "a tiny size is a usage error" 64 "$orchidc" render "$sample" -o "$tmp/x.png" --size 8x8
expect_exit "a size that is not WxH is a usage error" 64 "$orchidc" render "$sample" -o "$tmp/x.png" --size 800
expect_exit "render writes PNG only" 64 "$orchidc" render "$sample" -o "$tmp/x.jpg"
expect_exit "no POV-Ray on PATH is a missing tool" 69 env PATH=/nonexistent "$orchidc" render "$sample" -o "$tmp/x.png"
grep -q "apt-get install povray" "$tmp/err" && ok "it says how to install POV-Ray" || bad "no install hint: $(cat "$tmp/err")"
[ ! -e "$tmp/x.png" ] && ok "no output without POV-Ray" || bad "an output was written without POV-Ray"
mkdir -p "$tmp/t2"
expect_exit "a render past its timeout is stopped" 70 env TMPDIR="$tmp/t2" "$orchidc" render "$sample" -o "$tmp/x.png" --size 4000x3000 --timeout 1
grep -q "did not finish within" "$tmp/err" && ok "it says the render timed out" || bad "timeout message: $(cat "$tmp/err")"
[ -z "$(ls -A "$tmp/t2")" ] && ok "a stopped render leaves nothing in TMPDIR" || bad "left after a timeout: $(ls -A "$tmp/t2"/*)"
pgrep -f "orchidc-render" >/dev/null && bad "a POV-Ray is still running" || ok "no POV-Ray is left running"
expect_exit "a timeout that is not a number is a usage error" 64 "$orchidc" render "$sample" -o "$tmp/x.png" --timeout nan
expect_exit "--scene must be a .pov file" 64 "$orchidc" render "$sample" -o "$tmp/x.png" --scene "$tmp/x.png"
printf 'Output_Alpha=on\nFile_Gamma=1.0\n' >"$tmp/evil.ini"
POVINI="$tmp/evil.ini" "$orchidc" render "$sample" -o "$tmp/ini.png" --size 200x150 --quality draft
cmp -s "$tmp/a.png" "$tmp/ini.png" && ok "POVINI in the environment does not change a render" || bad "POVINI changed the render"

finish
