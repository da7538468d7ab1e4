#!/usr/bin/env bash
# Signals and limits (DESIGN.md section 5): a signal that ends orchidc mid-render leaves
# no staged output beside its target, no temporary folder in $TMPDIR and no POV-Ray
# running, the previous outputs as they were, and the shell's status (128+N); a
# file-size limit (ulimit -f) is exit 74 with a message, whoever meets it.
set -uo pipefail
orchidc=$(realpath "$1") root=$2
. "$root/tests/lib.sh"
doc=$root/samples/cutouts/mitten.json
ulimit -c 0  # SIGQUIT dumps core by default
nap="59.$$"  # the fake POV-Ray's sleep, unique to this run, to look for afterwards

# A POV-Ray that writes part of an image, then waits in a child of its own (so only a
# kill of its process group stops it). Its environment is orchidc's clean one.
cat >"$tmp/slow-povray" <<EOF2
#!/bin/sh
printf 'partial' > image.png
sleep $nap
EOF2
chmod +x "$tmp/slow-povray"

# wait_for GLOB PID: polls until a file matches, while PID runs, for at most 60 s.
wait_for() {
  local i
  for ((i = 0; i < 600; i++)); do
    compgen -G "$1" >/dev/null && return 0
    kill -0 "$2" 2>/dev/null || return 1
    sleep 0.1
  done
  return 1
}

# interrupted NAME SIGNAL COMMAND...: runs an orchidc COMMAND in $d (outputs in $d/out,
# TMPDIR $d/tmp), sends SIGNAL once POV-Ray has started, and checks what is left.
interrupted() {
  local name=$1 sig=$2
  shift 2
  d=$tmp/$name && mkdir -p "$d/out" "$d/tmp"
  printf old-glb >"$d/out/x.glb" && printf old-png >"$d/out/x.png"
  # --default-signal: a background job of a script starts with INT and QUIT ignored,
  # which orchidc rightly keeps.
  (cd "$d/out" && exec env --default-signal ORCHID_POVRAY="$tmp/slow-povray" TMPDIR="$d/tmp" "$orchidc" "$@") \
    >"$d/stdout" 2>"$d/err" &
  local pid=$! code  # never hangs: if the signal were lost, orchidc ends with the fake POV-Ray's sleep
  if wait_for "$d/tmp/orchidc-render-*/image.png" $pid; then
    [ "$1" = build ] && { compgen -G "$d/out/.orchidc-*" >/dev/null || bad "$name: x.glb was not staged yet"; }
    kill -s "$sig" $pid
  else
    bad "$name: POV-Ray never started"
  fi
  wait $pid
  code=$?
  local want=$((128 + $(kill -l "$sig")))
  [ $code -eq $want ] && ok "$name: orchidc dies by SIG$sig (exit $code)" || bad "$name: exit $code, wanted $want: $(cat "$d/err")"
  local left
  left=$(cd "$d/out" && ls -A | tr '\n' ' ')
  [ "$left" = "x.glb x.png " ] && ok "$name: nothing staged is left beside the targets" || bad "$name: left beside the targets: $left"
  [ "$(cat "$d/out/x.glb")" = old-glb ] && [ "$(cat "$d/out/x.png")" = old-png ] \
    && ok "$name: the previous outputs are untouched" || bad "$name: a previous output changed"
  [ -z "$(ls -A "$d/tmp")" ] && ok "$name: no temporary folder is left" || bad "$name: left in TMPDIR: $(ls -AR "$d/tmp")"
  pgrep -f "sleep $nap" >/dev/null && { bad "$name: POV-Ray's child is still running"; kill $(pgrep -f "sleep $nap"); } \
    || ok "$name: POV-Ray and its children are stopped"
}

for sig in TERM INT HUP QUIT PIPE ALRM USR1; do
  interrupted "build-$sig" $sig build "$doc" -o x.glb -o x.png
done
interrupted "render-TERM" TERM render "$doc" -o x.png --size 64x48 --scene x.pov

# A signal ignored when orchidc starts (nohup) stays ignored: the render goes on.
python3 - "$tmp/ok.png" 800 600 <<'PY'
import struct, sys, zlib
w, h = int(sys.argv[2]), int(sys.argv[3])
chunk = lambda t, d: struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d))
raw = b"".join(b"\0" + b"\x80" * (3 * w) for _ in range(h))
open(sys.argv[1], "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
                              + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
PY
cat >"$tmp/gated-povray" <<EOF2
#!/bin/sh
: > started
while [ ! -e "$tmp/go" ]; do sleep 0.05; done
cp "$tmp/ok.png" image.png
EOF2
chmod +x "$tmp/gated-povray"
mkdir -p "$tmp/nohup/tmp"
(trap '' HUP && exec env ORCHID_POVRAY="$tmp/gated-povray" TMPDIR="$tmp/nohup/tmp" "$orchidc" build "$doc" -o "$tmp/nohup/x.png") &
pid=$!
wait_for "$tmp/nohup/tmp/orchidc-render-*/started" $pid && kill -HUP $pid
touch "$tmp/go"
wait $pid
code=$?
[ $code -eq 0 ] && [ -s "$tmp/nohup/x.png" ] && ok "a SIGHUP ignored from the start (nohup) is still ignored" \
  || bad "nohup: exit $code"

# The file-size limit (ulimit -f, in KB): SIGXFSZ is ignored, the write fails, exit 74.
d=$tmp/fsize && mkdir -p "$d/tmp"
"$orchidc" build "$doc" -o "$d/whole.glb" -o "$d/whole.pov"
[ "$(stat -c %s "$d/whole.glb")" -gt 16384 ] || bad "the test needs a glTF over 16 KB"
printf old >"$d/x.glb"
expect_exit "a glTF past the file-size limit is an I/O error" 74 bash -c 'ulimit -f 16 && exec "$@"' - \
  env TMPDIR="$d/tmp" "$orchidc" build "$doc" -o "$d/x.glb"
grep -q "file-size limit (ulimit -f) was reached" "$tmp/err" && ok "it says the file-size limit was reached" \
  || bad "file-size message: $(cat "$tmp/err")"
[ "$(ls -A "$d" | tr '\n' ' ')" = "tmp whole.glb whole.pov x.glb " ] && [ "$(cat "$d/x.glb")" = old ] \
  && ok "nothing partial is left and the previous output is untouched" || bad "left: $(ls -A "$d")"
expect_exit "standard output past the file-size limit is an I/O error" 74 bash -c 'ulimit -f 16 && exec "$@" >"$0"' \
  "$d/stdout.gltf" "$orchidc" build "$doc" -o -
grep -q "cannot write to standard output: File too large: the file-size limit" "$tmp/err" \
  && ok "it says standard output reached the limit" || bad "stdout limit message: $(cat "$tmp/err")"
rm -f "$d/stdout.gltf"

# POV-Ray meets the limit: killed by SIGXFSZ itself, or its image cut short.
limit=$(( $(stat -c %s "$d/whole.pov") / 1024 + 64 ))
printf '#!/bin/sh\nexec head -c 50000000 /dev/zero > image.png\n' >"$tmp/big-povray"
printf '#!/bin/sh\nhead -c 50000000 /dev/zero > image.png\nexit 0\n' >"$tmp/cut-povray"
chmod +x "$tmp/big-povray" "$tmp/cut-povray"
for fake in big cut; do
  expect_exit "a POV-Ray that meets the file-size limit ($fake) is an I/O error" 74 bash -c "ulimit -f $limit"' && exec "$@"' - \
    env ORCHID_POVRAY="$tmp/$fake-povray" TMPDIR="$d/tmp" "$orchidc" build "$doc" -o "$d/x.png"
  grep -q "file-size limit (ulimit -f) was reached" "$tmp/err" && ok "it says so ($fake)" || bad "$fake: $(cat "$tmp/err")"
  [ ! -e "$d/x.png" ] && [ -z "$(ls -A "$d/tmp")" ] && ok "no PNG and no temporary folder is left ($fake)" \
    || bad "$fake left: $(ls -A "$d" "$d/tmp")"
done

finish
