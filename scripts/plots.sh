#!/usr/bin/env bash
# Writes every plot docs/ shows again, from the shipped vessels, with the
# command each page gives; with rsvg-convert on the PATH, also a PNG of each
# in target/plots/ to look at (docs/plots.md).
#   bash scripts/plots.sh            (hydro from target/release, built first)
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
hydro=./target/release/hydro
v=vessels
# Each plot's command ends at its exit: the stability and damage commands
# exit 1 when a criterion fails, which a plot of a failing case shows.
plot() {
  local out=$1
  shift
  "$hydro" "$@" --plot "docs/$out" >/dev/null || [ $? -eq 1 ]
  echo "docs/$out"
}
plot coaster-gz.svg stability $v/coaster-stability.toml
plot coaster-crane-gz.svg stability $v/coaster-stability.toml --criteria $v/criteria/coaster-crane.toml
plot barge-damage.svg damage $v/barge-damage.toml
plot barge-strength.svg strength $v/barge-strength.toml
plot barge-roll.svg simulate $v/barge-mesh.toml --phi 50
plot barge-sweep.svg periods $v/barge-drafts.toml --sweep draft=2:0.5:4
plot pretrim.svg pretrim $v/semisub-ballast.toml --scenario $v/scenarios/rocket-transfer.toml
plot tanker-rao.svg rao $v/tanker.toml --heading 90,150,180
plot tanker-motions.svg motions $v/tanker.toml --type jonswap --hs 4 --tp 10 --heading 130
plot tanker-sea.svg simulate $v/tanker.toml --waves jonswap:4:10:165 --duration 600 --seed 7
plot tanker-operability.svg operability $v/tanker.toml --scatter $v/scatter-synthetic.csv \
  --point bridge=-120,0,-25 --limit roll=2deg --limit pitch=0.75deg --limit bridge.az=0.03g:rms
if command -v rsvg-convert >/dev/null 2>&1; then
  mkdir -p target/plots
  for svg in docs/*.svg; do
    rsvg-convert -w 1000 "$svg" -o "target/plots/$(basename "${svg%.svg}").png"
  done
  echo "PNGs in target/plots/"
fi
