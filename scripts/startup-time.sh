#!/usr/bin/env bash
# Whole-process time of `hydro gm vessels/ship.toml` (start-up, reading a small
# vessel file, one table), median and 10th percentile of N runs; with a second
# binary, the two interleaved run by run so that the machine's drift hits both.
#
#   bash scripts/startup-time.sh [N] [OTHER_HYDRO]
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
python3 - "${1:-1500}" ./target/release/hydro ${2:+"$2"} <<'PY'
import statistics, subprocess, sys, time
runs, binaries = int(sys.argv[1]), sys.argv[2:]
times = {b: [] for b in binaries}
for _ in range(runs):
    for b in binaries:
        start = time.perf_counter()
        subprocess.run([b, "gm", "vessels/ship.toml"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        times[b].append(time.perf_counter() - start)
for b in binaries:
    t = sorted(times[b])
    print(f"{b}: median {statistics.median(t) * 1e3:.3f} ms, p10 {t[len(t) // 10] * 1e3:.3f} ms ({runs} runs)")
PY
