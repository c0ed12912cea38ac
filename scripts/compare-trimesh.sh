#!/usr/bin/env bash
# Reads STL files written by trimesh (PyPI `trimesh`, MIT) with `hydro hull`
# and compares volume, centre of buoyancy and waterplane area with trimesh's
# own (the body cut at z = 0 and capped), at the sizes shipped in
# tests/data/trimesh/ and, with --large, on a 5 242 880-triangle icosphere;
# prints both tools' times. Not part of CI: it installs trimesh, numpy, scipy,
# shapely, rtree and mapbox_earcut into target/trimesh-venv.
#
#   bash scripts/compare-trimesh.sh [--large]
set -euo pipefail
cd "$(dirname "$0")/.."
venv=target/trimesh-venv
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet trimesh numpy scipy shapely rtree mapbox_earcut
fi
cargo build --release --quiet
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
t0=$(date +%s.%N)
"$venv/bin/python" scripts/trimesh_meshes.py "$work" ${1:+"$1"}
t1=$(date +%s.%N)
echo "trimesh wrote the files and computed its hydrostatics of them in $(echo "$t1 - $t0" | bc) s"
python3 - "$work" <<'PY'
import json, os, subprocess, sys, time
work = sys.argv[1]
stated = json.load(open(os.path.join(work, "trimesh.json")))
worst = 0.0
print(f"{'file':30} {'triangles':>9} {'volume':>9} {'A_wp':>9} {'CB (m)':>9} {'hydro_s':>8}")
for file, t in stated.items():
    if file.startswith("_"):
        continue
    start = time.perf_counter()
    out = subprocess.run(["target/release/hydro", "hull", os.path.join(work, file), "--format", "json"],
                         capture_output=True, text=True, check=True)
    elapsed = time.perf_counter() - start
    h = json.loads(out.stdout)["hydrostatics"]
    cb = t["center_of_buoyancy_m"]
    rel_v = abs(h["volume_m3"] - t["volume_m3"]) / t["volume_m3"]
    rel_a = abs(h["A_wp_m2"] - t["A_wp_m2"]) / t["A_wp_m2"]
    d_cb = max(abs(h["x_b_m"] - cb[0]), abs(-h["y_b_m"] - cb[1]), abs(-h["z_b_m"] - cb[2]))
    worst = max(worst, rel_v, rel_a)
    print(f"{file:30} {t['faces']:9d} {rel_v:9.1e} {rel_a:9.1e} {d_cb:9.1e} {elapsed:8.3f}")
print(f"largest relative difference in volume or A_wp: {worst:.1e}")
sys.exit(0 if worst <= 1e-9 else 1)
PY
