# Sourced by the Capytaine scripts: from the repository root, installs Capytaine
# (PyPI `capytaine`) into target/capytaine-venv once, sets $venv, and builds
# hydro.
venv=target/capytaine-venv
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet capytaine
fi
cargo build --release --quiet
