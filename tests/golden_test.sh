#!/usr/bin/env bash
# ctest entry: the golden files of golden/, compared by tests/golden/driver.py.
set -euo pipefail
exec python3 "$2/tests/golden/driver.py" "$1" "$2"
