#!/usr/bin/env bash
# The Python package's tests (docs/python.md): a virtual environment in
# target/python-venv, the package built from python/ and installed there with
# pytest and mypy (from PyPI), then its stubs checked against the compiled
# module (mypy's stubtest) and python/tests run against the release binary.
#
#   bash scripts/python-tests.sh
set -euo pipefail
cd "$(dirname "$0")/.."
venv=target/python-venv
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
"$venv/bin/pip" install --quiet --upgrade ./python pytest mypy
[ -x target/release/hydro ] || cargo build --locked --release
HYDRO_BIN="$PWD/target/release/hydro" "$venv/bin/python" -m pytest -q python/tests
"$venv/bin/python" -m mypy.stubtest hydro --allowlist python/stubtest-allowlist.txt
