# Shared by the whole-program test scripts: a scratch folder, and ok/bad/expect_exit
# that count and print results; finish prints "N passed, N failed" and sets the status.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); echo "ok   $1"; }
bad() { fail=$((fail + 1)); echo "FAIL $1"; }
# expect_exit NAME CODE COMMAND...: runs COMMAND with its output in $tmp/out and $tmp/err.
expect_exit() {
  local name=$1 want=$2
  shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [ "$got" -eq "$want" ]; then ok "$name (exit $got)"; else bad "$name: exit $got, wanted $want"; cat "$tmp/out" "$tmp/err"; fi
}
finish() {
  echo "$pass passed, $fail failed"
  [ "$fail" -eq 0 ]
}
# expected_parts DOC: the meshes a document's flower has, one per component and one per
# copy (a mirror makes one, an arrange three).
expected_parts() {
  python3 -c 'import json, sys
d = json.load(open(sys.argv[1])); ops = d.get("operations", [])
print(len(d["components"]) + sum("mirror" in o for o in ops) + 3 * sum("arrange" in o for o in ops))' "$1"
}
# samples: every sample document (not the operations files), sorted.
samples() { find "$root/samples" -name '*.json' ! -name '*.ops.json' | sort; }
