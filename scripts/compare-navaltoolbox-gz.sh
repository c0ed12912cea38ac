#!/usr/bin/env bash
# GZ curves at free trim: `hydro stability` against NavalToolbox (PyPI
# `navaltoolbox`) on the same closed hulls and loading conditions (the three
# shipped `vessels/*-stability.toml`). Each mesh is written as an STL for
# NavalToolbox, the condition's displacement and CG are taken from hydro's
# JSON, and the solid GZ (no free-surface correction) is compared at every
# heel 0–80° where NavalToolbox's free-trim solution converges: its own
# HydrostaticsCalculator, at the (draft, trim, heel) its GZ curve reports,
# must displace the requested mass within 1e-4 (NavalToolbox 0.9.3 often
# stops 0.1–0.3 % away, or at the hull's bounding box at large heels, and its
# GZ is then that of another displacement). Agreement within 1 mm is required
# where it converged. Where it did not, hydro is run again at the mass
# NavalToolbox actually displaced (its own check of its point) with the same
# CG, at 10°, 30°, 50° and 70°: that GZ must agree within 1 mm too, which
# shows the difference is NavalToolbox's displacement. Prints both tools' times. Not part of CI: it installs
# NavalToolbox into target/navaltoolbox-venv.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/navaltoolbox-venv.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$venv/bin/python" - "$work" <<'PY'
import json, os, struct, subprocess, sys, time
work = sys.argv[1]
hydro = os.path.abspath("target/release/hydro")
import navaltoolbox as ntb

def gdf_to_stl(gdf, stl):
    """A WAMIT .gdf (file axes, 4 vertices a panel) as a binary STL, two
    triangles a panel, repeated vertices dropped."""
    lines = open(gdf).read().split("\n")
    nums = [float(t) for l in lines[4:] for t in l.split()]
    tris = []
    for k in range(0, len(nums) - 11, 12):
        p = [tuple(nums[k + 3 * i:k + 3 * i + 3]) for i in range(4)]
        q = []
        for v in p:
            if not q or q[-1] != v:
                q.append(v)
        if len(q) > 1 and q[0] == q[-1]:
            q.pop()
        for i in range(1, len(q) - 1):
            tris.append((q[0], q[i], q[i + 1]))
    with open(stl, "wb") as f:
        f.write(b"\0" * 80 + struct.pack("<I", len(tris)))
        for t in tris:
            f.write(struct.pack("<3f", 0, 0, 0))
            for v in t:
                f.write(struct.pack("<3f", *v))
            f.write(b"\0\0")
    return len(tris)

ok = True
rows = []
for vessel, mesh in [("vessels/coaster-stability.toml", "vessels/meshes/coaster.gdf"),
                     ("vessels/wigley-stability.toml", "vessels/meshes/wigley-freeboard.gdf"),
                     ("vessels/box-barge-stability.toml", "vessels/meshes/box-barge.gdf")]:
    t0 = time.perf_counter()
    out = subprocess.run([hydro, "stability", vessel, "--format", "json"], capture_output=True, text=True)
    t_hydro = time.perf_counter() - t0
    if out.returncode not in (0, 1):
        sys.exit(out.stderr)
    h = json.loads(out.stdout)
    total = [c for c in h["condition"] if c["item"] == "total"][0]
    mass = total["mass_t"] * 1000.0
    # BODY (x, y starboard, z down) to the file's axes (x, y port, z up).
    cog = (total["x_m"], -total["y_m"], -total["z_m"])
    curve = {round(p["heel_deg"], 9): p["GZ_m"] for p in h["gz_curve"] if p["heel_deg"] >= 0}
    stl = os.path.join(work, os.path.basename(mesh).replace(".gdf", ".stl"))
    ntri = gdf_to_stl(mesh, stl)
    heels = [float(d) for d in range(0, 81)]
    t0 = time.perf_counter()
    v = ntb.Vessel(ntb.Hull(stl))
    c = ntb.StabilityCalculator(v, 1025.0).gz_curve(mass, cog, heels)
    t_ntb = time.perf_counter() - t0
    check = ntb.HydrostaticsCalculator(v, 1025.0)
    worst, compared, skipped, worst_all = 0.0, 0, [], 0.0
    for heel, draft, trim, gz in c.points():
        ours = curve.get(round(heel, 9))
        if gz != gz or ours is None:
            continue
        error = check.from_draft(draft, trim, heel).volume * 1025.0 / mass - 1.0
        diff = abs(gz - ours)
        worst_all = max(worst_all, diff)
        if abs(error) > 1e-4:
            skipped.append(error)
            continue
        worst = max(worst, diff)
        compared += 1
    # At NavalToolbox's own displacement.
    matched = 0.0
    points = {round(p[0], 9): p for p in c.points()}
    for h in (10.0, 30.0, 50.0, 70.0):
        heel, draft, trim, gz = points[h]
        displaced = check.from_draft(draft, trim, heel).volume * 1025.0
        toml = os.path.join(work, "matched.toml")
        with open(toml, "w") as f:
            f.write(f'name = "matched"\nkind = "surface"\n[hull]\nmesh = "{os.path.abspath(mesh)}"\n'
                    f'[lightship]\nmass = {displaced!r}\nx = {total["x_m"]!r}\ny = {total["y_m"]!r}\nz = {total["z_m"]!r}\n')
        out = subprocess.run([hydro, "stability", toml, "--heel", f"{h}:1:{h + 1}", "--format", "json"],
                             capture_output=True, text=True)
        if out.returncode not in (0, 1):
            sys.exit(out.stderr)
        at = [p for p in json.loads(out.stdout)["gz_curve"] if abs(p["heel_deg"] - h) < 1e-9][0]
        matched = max(matched, abs(at["GZ_m"] - gz))
    rows.append((vessel, ntri, compared, worst, len(skipped), max(map(abs, skipped), default=0.0), worst_all, matched, t_hydro, t_ntb))
    if worst > 1e-3 or matched > 1e-3:
        ok = False
print(f"{'condition':34} {'tris':>5} {'conv.':>5} {'max|dGZ| m':>11} {'unconv.':>7} {'its dV/V':>9} {'all |dGZ|':>9} {'matched':>8} {'hydro s':>7} {'NTB s':>7}")
for v, n, k, w, u, e, a, m, th, tn in rows:
    print(f"{v:34} {n:5d} {k:5d} {w:11.2e} {u:7d} {e:9.1e} {a:9.1e} {m:8.1e} {th:7.3f} {tn:7.3f}")
print("GZ agrees within 1 mm wherever NavalToolbox converged, and at its own displacement elsewhere" if ok else "DISAGREEMENT above 1 mm")
sys.exit(0 if ok else 1)
PY
