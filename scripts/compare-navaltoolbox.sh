#!/usr/bin/env bash
# Times `hydro hull` as a whole process against NavalToolbox (PyPI
# `navaltoolbox`) on the same closed Wigley hull at three sizes, checks that
# their volume and waterplane area agree to 1e-9 relative, and prints the
# times, peak memory and ratios. Not part of CI: it installs NavalToolbox and
# numpy into target/navaltoolbox-venv.
#
#   bash scripts/compare-navaltoolbox.sh            # 10k, 100k, 1M panels
#   bash scripts/compare-navaltoolbox.sh --large    # and hydro alone on a 10M-triangle STL
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/navaltoolbox-venv.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sizes="10000 100000 1000000"
[ "${1:-}" = "--large" ] && sizes="$sizes 5000000"
"$venv/bin/python" - "$work" $sizes <<'PY'
import json, os, statistics, subprocess, sys, time
work, sizes = sys.argv[1], [int(s) for s in sys.argv[2:]]
py = sys.executable
hydro = os.path.abspath("target/release/hydro")

def timed(cmd, runs):
    """Median wall time (s) and peak RSS (KiB) of a whole process."""
    times, peak = [], 0
    for _ in range(runs):
        t = time.perf_counter()
        out = subprocess.run(["/usr/bin/time", "-f", "%M"] + cmd, capture_output=True, text=True)
        times.append(time.perf_counter() - t)
        if out.returncode != 0:
            sys.exit(f"failed: {' '.join(cmd)}\n{out.stderr}")
        peak = max(peak, int(out.stderr.strip().splitlines()[-1]))
    return statistics.median(times), peak, out.stdout

NTB = r"""
import json, sys, time
t0 = time.perf_counter()
import navaltoolbox as n
t1 = time.perf_counter()
h = n.Hull(sys.argv[1]); v = n.Vessel(h); c = n.HydrostaticsCalculator(v, 1025.0)
t2 = time.perf_counter()
s = c.from_draft(0.0)
t3 = time.perf_counter()
print(json.dumps({"volume": s.volume, "A_wp": s.waterplane_area, "import_s": t1 - t0, "load_s": t2 - t1, "compute_s": t3 - t2}))
"""
rows, ok = [], True
for n in sizes:
    stem = os.path.join(work, f"wigley{n}")
    subprocess.run([py, "scripts/wigley_mesh.py", str(n), stem] + (["--stl-only"] if n > 1_000_000 else []),
                   check=True, capture_output=True)
    runs = 5 if n <= 1_000_000 else 1
    for ext in (["gdf", "stl"] if n <= 1_000_000 else ["stl"]):
        path = f"{stem}.{ext}"
        t, mem, out = timed([hydro, "hull", path, "--format", "json"], runs)
        h = json.loads(out)["hydrostatics"]
        rows.append((n, ext, "hydro", t, mem, h["volume_m3"], h["A_wp_m2"]))
        # NavalToolbox needs about 2 KiB a panel: the large case is hydro's alone.
        if ext == "stl" and n <= 1_000_000:
            t, mem, out = timed([py, "-c", NTB, path], 3)
            r = json.loads(out)
            rows.append((n, ext, "navaltoolbox", t, mem, r["volume"], r["A_wp"]))
            for q, a, b in (("volume", h["volume_m3"], r["volume"]), ("A_wp", h["A_wp_m2"], r["A_wp"])):
                rel = abs(a - b) / abs(b)
                ok &= rel <= 1e-9
                print(f"{n:>8} panels {q:6s}: hydro {a:.12g}, NavalToolbox {b:.12g}, rel. diff {rel:.1e}")
            print(f"{'':>8}        NavalToolbox in-process: import {r['import_s']*1e3:.0f} ms, load {r['load_s']*1e3:.0f} ms, compute {r['compute_s']*1e3:.0f} ms")
print()
print(f"{'quads':>8} {'file':4} {'tool':12} {'wall_s':>8} {'peak_MiB':>9} {'bytes/panel':>11}")
by = {}
for n, ext, tool, t, mem, vol, area in rows:
    by[(n, ext, tool)] = t
    print(f"{n:>8} {ext:4} {tool:12} {t:8.3f} {mem/1024:9.1f} {mem*1024/n:11.0f}")
print()
for n in sizes:
    if (n, "stl", "navaltoolbox") in by:
        print(f"{n:>8} quads, STL: NavalToolbox / hydro = {by[(n, 'stl', 'navaltoolbox')] / by[(n, 'stl', 'hydro')]:.1f}x")
print("volume and A_wp agree within 1e-9" if ok else "DISAGREE")
sys.exit(0 if ok else 1)
PY
