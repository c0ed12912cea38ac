# Sourced by the NavalToolbox scripts: from the repository root, installs
# NavalToolbox (PyPI `navaltoolbox`) and numpy into target/navaltoolbox-venv
# once, sets $venv, and builds hydro.
venv=target/navaltoolbox-venv
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet navaltoolbox numpy
fi
cargo build --release --quiet
