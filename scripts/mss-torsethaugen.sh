#!/usr/bin/env bash
# A peer's Torsethaugen spectrum: MSS's own `torsetSpectrum` (MIT; not
# shipped here) evaluated under GNU Octave at six sea states, wind- and
# swell-dominated, on ω = 0.05 : 0.05 : 3 rad/s, written to
# tests/data/mss/torsethaugen.csv, which tests/waves_cli.rs holds
# `hydro spectrum --type torsethaugen` against.
#
#   scripts/mss-torsethaugen.sh PATH/TO/MSS        (needs octave-cli)
#
# MSS takes the peak frequency w0 = 2π/Tp; nothing of its file is changed.
set -euo pipefail
mss=${1:?usage: $0 PATH/TO/MSS}
here=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$mss/LIBRARY/environment/torsetSpectrum.m" "$work/"
commit=$(git -C "$mss" rev-parse HEAD 2>/dev/null || echo unknown)
cat > "$work/mss_torsethaugen.m" <<OCT
cases = [4 8; 4 16; 1 4; 8 18; 2 6.6; 12 14];
W = 0.05:0.05:3;
fid = fopen('$here/tests/data/mss/torsethaugen.csv', 'w');
fprintf(fid, '# MSS torsetSpectrum (LIBRARY/environment/torsetSpectrum.m, commit $commit) under GNU Octave, w0 = 2*pi/Tp\n');
fprintf(fid, 'hs_m,tp_s,omega_rad_s,S_m2_s\n');
for c = 1:size(cases, 1)
  S = torsetSpectrum(cases(c, 1), 2*pi/cases(c, 2), W);
  for k = 1:length(W)
    fprintf(fid, '%.17g,%.17g,%.17g,%.17g\n', cases(c, 1), cases(c, 2), W(k), S(k));
  end
end
fclose(fid);
OCT
(cd "$work" && octave-cli --no-gui -q mss_torsethaugen.m)
echo "wrote $here/tests/data/mss/torsethaugen.csv"
