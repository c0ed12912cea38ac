#!/usr/bin/env bash
# DTMB 5415 (its sonar dome hangs 3.02 m below the moulded baseline): hydro's
# GM and draughts measured from the baseline given ([hull] baseline_z) and
# from the mesh's lowest point, beside NavalToolbox's own hydrostatics of the
# same STL and the SIMMAN 2008 particulars its tests state (T = 6.15 m,
# KG = 7.555 m, GM_T 1.95 m, ∇ 8424 m³). The mesh is NavalToolbox's
# `rust/tests/data/dtmb5415.stl`, under the AGPL: it is read from a
# NavalToolbox checkout given on the command line and never copied into this
# repository. Not part of CI: it installs NavalToolbox into
# target/navaltoolbox-venv.
#
#   scripts/compare-dtmb5415.sh PATH/TO/navaltoolbox-lib
set -euo pipefail
checkout=${1:?usage: $0 PATH/TO/navaltoolbox-lib}
stl="$checkout/rust/tests/data/dtmb5415.stl"
[ -f "$stl" ] || { echo "$stl: not found" >&2; exit 2; }
cd "$(dirname "$0")/.."
. scripts/navaltoolbox-venv.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
ln -s "$(cd "$(dirname "$stl")" && pwd)/$(basename "$stl")" "$work/dtmb5415.stl"
"$venv/bin/python" - "$work" <<'PY'
import json, os, subprocess, sys
work = sys.argv[1]
hydro = os.path.abspath("target/release/hydro")
T, KG, RHO = 6.15, 7.555, 1025.0
def run(*args):
    p = subprocess.run([hydro, *args, "--format", "json", "-q"], capture_output=True, text=True)
    assert p.returncode in (0, 1), p.stderr
    return json.loads(p.stdout)
# The STL's baseline is its z = 0 (BODY z = 0: hydro turns the STL's z up
# into BODY z down); its perpendiculars x = 0 (AP) and 142 m (FP).
row = run("hull", f"{work}/dtmb5415.stl", "--baseline-z", "0", "--drafts", f"{T}:1:{T}", "--kg", str(KG))["rows"][0]
mass = RHO * row["volume_m3"]
def condition(hull_lines):
    path = f"{work}/dtmb.toml"
    with open(path, "w") as f:
        f.write(f'name = "DTMB 5415"\nkind = "surface"\n[hull]\nmesh = "dtmb5415.stl"\n{hull_lines}\n'
                f'[lightship]\nmass = {mass!r}\nx = {row["LCB_m"]!r}\nkg = {KG}\n')
    return run("stability", path)["summary"]
moulded = condition("baseline_z = 0.0\naft_perpendicular_x = 0.0\nfore_perpendicular_x = 142.0")
lowest = condition("")
import navaltoolbox as ntb
calc = ntb.HydrostaticsCalculator(ntb.Vessel(ntb.Hull(f"{work}/dtmb5415.stl")), RHO)
state = calc.from_draft(T, vcg=KG)
print(f"DTMB 5415 at T = {T} m from the baseline, KG = {KG} m")
print(f"  hull --drafts:        volume {row['volume_m3']:.2f} m³, KB {row['KB_m']:.4f}, KM_T {row['KM_T_m']:.4f}, GM_T {row['KM_T_m'] - KG:.4f} m, C_B {row['C_b']:.4f}")
print(f"  NavalToolbox:         volume {state.volume:.2f} m³, GM_T {state.gmt:.4f} m, C_B {state.cb:.4f}")
print(f"  hydro − NavalToolbox: volume {row['volume_m3'] - state.volume:.2e} m³, GM_T {row['KM_T_m'] - KG - state.gmt:.2e} m")
print(f"  SIMMAN (NavalToolbox's tests): volume 8424 m³ (±80), GM_T 1.95 m (±0.02), C_B 0.506")
print(f"  stability, baseline given:   GM_solid {moulded['GM_solid_m']:.4f} m, draughts {moulded['draught_aft_m']:.4f} / {moulded['draught_mean_m']:.4f} / {moulded['draught_fore_m']:.4f} m")
print(f"  stability, lowest point:     GM_solid {lowest['GM_solid_m']:.4f} m, draught {lowest['draught_mean_m']:.4f} m (measured from the dome's bottom)")
PY
