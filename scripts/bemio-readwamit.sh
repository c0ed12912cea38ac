#!/usr/bin/env bash
# A peer's reader on `hydro export`'s WAMIT run log: WEC-Sim's BEMIO
# `readWAMIT` (Apache-2.0; not shipped here) reads the `.out` hydro writes for
# the semi-submersible and the WEC-Sim sphere, and the `.out` WAMIT wrote for
# the same runs, and the script prints what it read from each side by side.
#
#   scripts/bemio-readwamit.sh PATH/TO/WEC-Sim        (needs octave-cli)
#
# Two local changes are made to a temporary copy of readWAMIT.m, none to
# what it reads: (1) its `textscan(fid, '%[^\n\r]')`, which under MATLAB
# yields the file's lines with leading blanks and empty lines dropped, is
# replaced by a loop that does that under Octave (whose textscan keeps the
# empty lines, so that readWAMIT fails on WAMIT's own files); (2) it stops
# after the file's main loop, before the scattering and Froude-Krylov part,
# which needs excitation forces, which an export of a vessel without them
# does not log.
#
# Then `hydro bem` on NEMOH's mesh of the same sphere (tests/data/wecsim-sphere)
# at two of WAMIT's periods: the unmodified readWAMIT (but for the textscan
# loop) reads the whole `.out`, its excitation blocks included, and the
# script prints BEMIO's CG and CB and its surge, heave and pitch excitation
# from hydro's run (written about WAMIT's origin, `--about 0,0,2`) beside
# BEMIO's from WAMIT's own run of the sphere, and the largest difference
# between BEMIO's and hydro's `.3` (which should be the rounding of 9 digits).
set -euo pipefail
wecsim=${1:?usage: $0 PATH/TO/WEC-Sim}
here=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 - "$wecsim/source/functions/BEMIO/readWAMIT.m" "$work/readWAMIT_radiation.m" <<'PY'
import sys
s = open(sys.argv[1]).read()
old = "raw = textscan(fileID,'%[^\\n\\r]');  % Read/copy raw output\nraw = raw{:};"
assert old in s, "readWAMIT.m: the textscan line has changed"
s = s.replace(old, "raw = {}; while true, l = fgetl(fileID); if ~ischar(l), break; end; "
              "l = strtrim(l); if ~isempty(l), raw{end+1,1} = l; end; end", 1)
full = s.replace("function hydro = readWAMIT(", "function hydro = readWAMIT_full(", 1)
open(sys.argv[2].replace("_radiation", "_full"), "w").write(full)
s = s[: s.index("%% Scattering Force")] + "end\n"
s = s.replace("function hydro = readWAMIT(", "function hydro = readWAMIT_radiation(", 1)
open(sys.argv[2], "w").write(s)
PY
cat > "$work/excitation.m" <<'M'
warning('off', 'all');
args = argv();
addpath(args{2});
h = struct(); h = readWAMIT_full(h, args{1}, []);
printf('cg %.9g %.9g %.9g cb %.9g %.9g %.9g\n', h.cg(1), h.cg(2), h.cg(3), h.cb(1), h.cb(2), h.cb(3));
for i = 1:h.Nf
  for j = 1:h.Nh
    for k = 1:6
      printf('%.9g %.9g %d %.9g %.9g\n', h.T(i), h.theta(j), k, h.ex_ma(k,j,i), h.ex_ph(k,j,i));
    end
  end
end
M
cat > "$work/compare.m" <<'M'
warning('off', 'all');
args = argv();
w = struct(); w = readWAMIT_radiation(w, args{1}, []);
h = struct(); h = readWAMIT_radiation(h, args{2}, []);
[~, iw] = sort(w.T); [~, ih] = sort(h.T);
k = str2num(args{3});
rel = @(a, b) max(abs(a(:) - b(:))) / max(abs(b(:)));
printf('  periods: WAMIT %d, hydro %d; largest difference %.2g s\n', w.Nf, h.Nf, max(abs(h.T(ih) - w.T(iw))));
printf('  g %.6g | %.6g; Vo %.6g | %.6g; C33 %.6g | %.6g; C44 %.6g | %.6g; C55 %.6g | %.6g\n', ...
       w.g, h.g, w.Vo, h.Vo, w.Khs(3,3), h.Khs(3,3), w.Khs(4,4), h.Khs(4,4), w.Khs(5,5), h.Khs(5,5));
printf('  z_B (global) %.6g | %.6g\n', w.cb(3), h.cb(3));
printf('  DOFs 1..%d: A(w) largest relative difference %.2g, B(w) %.2g, A(inf) %.2g\n', k, ...
       rel(h.A(1:k,1:k,ih), w.A(1:k,1:k,iw)), rel(h.B(1:k,1:k,ih), w.B(1:k,1:k,iw)), rel(h.Ainf(1:k,1:k), w.Ainf(1:k,1:k)));
M
hydro="$here/target/release/hydro"
[ -x "$hydro" ] || (cd "$here" && cargo build --release -q)
# vessel, WAMIT's own .out, DOFs compared (all six about the same origin;
# the sphere's run is about its centre, 2 m under CO, so translations only)
for spec in "semisub mss/semisub/semisub.out 6" "sphere-wamit wecsim/sphere-wamit/sphere.out 3"; do
    set -- $spec
    "$hydro" export "$here/vessels/$1.toml" --to wamit --out "$work/$1" -q > /dev/null
    cp "$here/vessels/$2" "$work/wamit-$1.out"
    echo "$1: WAMIT's .out | hydro export's .out, both read by BEMIO readWAMIT"
    (cd "$work" && octave-cli --no-gui compare.m "wamit-$1.out" "$1.out" "$3" 2>&1 | grep -v '^Reading\|execution_exception')
done

echo "hydro bem on NEMOH's mesh of the sphere about WAMIT's origin (--about 0,0,2) | WAMIT's run of it: excitation at heading 0, as BEMIO readWAMIT reads each .out"
"$hydro" -q bem "$here/tests/data/wecsim-sphere/sphere.dat" --out "$work/bem" --omegas 1,1.5 --headings 0 --about 0,0,2 > /dev/null
(cd "$work" && octave-cli --no-gui excitation.m bem.out "$wecsim/source/functions/BEMIO" 2>/dev/null | grep -v '^Reading' > bem.txt)
(cd "$work" && octave-cli --no-gui excitation.m "$here/vessels/wecsim/sphere-wamit/sphere.out" "$wecsim/source/functions/BEMIO" 2>/dev/null | grep -v '^Reading' > wamit.txt) || true
python3 - "$work/bem.txt" "$work/wamit.txt" "$work/bem.3" <<'PY'
import math, sys
def rows(path):
    out = {}
    for line in open(path):
        v = line.split()
        if len(v) == 5:
            out[(round(float(v[0]), 3), round(float(v[1])), int(v[2]))] = (float(v[3]), float(v[4]))
    return out
def centres(path):
    v = next(l.split() for l in open(path) if l.startswith("cg "))
    return [float(x) for x in v[1:4]], [float(x) for x in v[5:8]]
ours, wamit = rows(sys.argv[1]), rows(sys.argv[2])
for name, o, w in zip(("cg (XBODY)", "cb"), centres(sys.argv[1]), centres(sys.argv[2])):
    print(f"  BEMIO's {name}: " + " ".join(f"{a:.4f}" for a in o) + " | " + " ".join(f"{b:.4f}" for b in w))
for key in sorted(ours, reverse=True):
    if key[2] in (1, 3, 5):
        name = {1: "surge", 3: "heave", 5: "pitch"}[key[2]]
        m, p = ours[key]
        if key in wamit:
            w = wamit[key]
            print(f"  T {key[0]} s {name}: |X|/(rho g) {m:.5g} | {w[0]:.5g} ({100 * (m / w[0] - 1):+.2f} %), phase {p:.4f} | {w[1]:.4f} rad")
        else:
            print(f"  T {key[0]} s {name}: |X|/(rho g) {m:.5g} | (not in WAMIT's .out)")
worst = 0.0
for line in open(sys.argv[3]):
    v = line.split()
    key = (round(float(v[0]), 3), round(float(v[1])), int(v[2]))
    m, p = ours[key]
    worst = max(worst, abs(m - float(v[3])) / max(abs(float(v[3])), 1e-300) if float(v[3]) > 1e-6 else 0.0)
print(f"  BEMIO's moduli against hydro's .3: largest relative difference {worst:.1e}")
PY
