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
# which needs excitation forces: hydro reads none yet, so its `.out` has no
# EXCITING FORCES blocks.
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
s = s[: s.index("%% Scattering Force")] + "end\n"
s = s.replace("function hydro = readWAMIT(", "function hydro = readWAMIT_radiation(", 1)
open(sys.argv[2], "w").write(s)
PY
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
