#!/usr/bin/env bash
# Inkscape (1.2) as the real client of `orchidc convert` (issue 12, point 8): every
# sample converted to SVG opens in Inkscape, run headless, with no warning; its PNG
# export is not blank; and saved again by Inkscape after object-to-path, it keeps its
# layers, component ids, data-orchid-* attributes and operations, and builds the
# sample's flower again. One Inkscape process
# (--shell) does every file, so the test costs one start-up.
#
# A warning is a line from Inkscape saying WARNING, CRITICAL or ERROR (its own, or one
# of GLib's "** (inkscape:PID): WARNING **" lines), except the one GTK prints in every
# headless run: gtkmm's "Failed to wrap object of type 'GtkRecentManager'", which is
# about the recent-files list of a desktop there is none of.
set -uo pipefail
orchidc=$1 root=$2
. "$root/tests/lib.sh"
if ! command -v inkscape >/dev/null 2>&1; then
  echo "skip: inkscape is not installed (scripts/setup installs it)"
  exit 0
fi
mkdir -p "$tmp/home"
names=()
while read -r doc; do
  s=$(basename "$doc" .json)
  names+=("$s")
  "$orchidc" convert "$doc" -o "$tmp/$s.svg" 2>"$tmp/err" || bad "$s: convert to SVG failed: $(cat "$tmp/err")"
done < <(samples)
for s in "${names[@]}"; do
  echo "file-open:$tmp/$s.svg; export-type:png; export-width:120; export-filename:$tmp/$s.png; export-do;" \
       "select-all:all; object-to-path; export-type:svg; export-filename:$tmp/$s-saved.svg; export-do; file-close"
done >"$tmp/commands"
echo quit >>"$tmp/commands"
HOME=$tmp/home timeout 300 inkscape --shell <"$tmp/commands" >"$tmp/log" 2>&1 || bad "inkscape --shell failed: $(tail -5 "$tmp/log")"

# Each warning to the file whose commands the shell was running (it echoes them "> file-open:...").
python3 - "$tmp/log" >"$tmp/warnings" <<'PY'
import re, sys
current = "(before any file)"
for line in open(sys.argv[1], errors="replace"):
    m = re.search(r"file-open:(\S+?);", line)
    if line.startswith(">") and m:
        current = m.group(1)
    elif re.search(r"WARNING|CRITICAL|ERROR", line) and "Failed to wrap object of type 'GtkRecentManager'" not in line:
        print(f"{current}: {line.rstrip()}")
PY
for s in "${names[@]}"; do
  if grep -q "/$s.svg:" "$tmp/warnings"; then bad "$s: Inkscape warns: $(grep "/$s.svg:" "$tmp/warnings" | head -3)"
  else ok "$s: Inkscape opens it with no warning"; fi
done
while IFS= read -r line; do
  case $line in "ok   "*) ok "${line#ok   }" ;; *) bad "${line#FAIL }" ;; esac
done < <(python3 "$root/tests/inkscape_check.py" "$tmp" "${names[@]}" 2>&1)
# The drawings as Inkscape saved them build the samples' flowers.
while read -r doc; do
  s=$(basename "$doc" .json)
  "$orchidc" build "$doc" -o "$tmp/$s.glb" && "$orchidc" build "$tmp/$s-saved.svg" -o "$tmp/$s-saved.glb" 2>"$tmp/err" &&
    "$orchidc" compare "$tmp/$s.glb" "$tmp/$s-saved.glb" --tolerance 1e-9 >"$tmp/out" 2>&1 &&
    ok "$s: the drawing Inkscape saved builds the sample's flower" ||
    bad "$s: the drawing Inkscape saved builds another flower, or none: $(cat "$tmp/err" "$tmp/out" | head -3)"
done < <(samples)
grep -v "/[^/]*\.svg:" "$tmp/warnings" | grep -q . && bad "Inkscape warns outside any file: $(grep -v '/[^/]*\.svg:' "$tmp/warnings" | head -3)"
finish
