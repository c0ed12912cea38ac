"""The finite-period rows of a WAMIT `.1` for the comparison scripts.

`rows_1(path)` maps (ω rounded to 4 decimals, i, j) to (Ā, B̄), WAMIT's
non-dimensional A/ρ and B/(ρω) at ULEN = 1; the ω = 0 and ω = ∞ rows
(PER = −1, 0) and any line that is not a row are left out.
"""
import math


def rows_1(path):
    rows = {}
    for line in open(path):
        v = line.split()
        try:
            per, i, j = float(v[0]), int(v[1]), int(v[2])
        except (ValueError, IndexError):
            continue
        if per > 0 and len(v) >= 5:
            rows[(round(2 * math.pi / per, 4), i, j)] = (float(v[3]), float(v[4]))
    return rows
