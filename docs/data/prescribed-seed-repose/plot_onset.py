#!/usr/bin/env python3
"""The calibrated cargo's flow per half-cycle against the half-cycle's peak roll: the prescribed
rolls of this folder (cases/*/half_cycles.csv) beside the coupled roll at A = 0.017 m, 4.5 rad/s
(../roll-A0.017-seed-repose/, whose half-cycles are computed here from its roll.csv with the
product's rule: assess/src/roll/roll_analysis.cpp, halfCycles), and the quasi-static tilting
test's bulk failure (42.0 deg, ../seed-repose-calibration/tilt-3mm-result.json).
Writes docs/figures/prescribed-roll-onset-seed-repose.svg. Run from anywhere:
   python3 docs/data/prescribed-seed-repose/plot_onset.py
Standard library only (csv, lzma, math)."""
import csv, lzma, math, os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "..", "figures", "prescribed-roll-onset-seed-repose.svg")
THRESHOLD = 3e-4  # m: roll.flow_shift_diameters 0.1 x d_mean 3 mm


def table(path):
    with open(path) as f:
        return [(abs(float(r["peak_deg"])), abs(float(r["com_shift_x_m"]))) for r in csv.DictReader(f)]


def from_series(path):
    """halfCycles of roll_analysis.cpp on a roll.csv(.xz): (|peak| deg, |shift| m) per half-cycle."""
    with lzma.open(path, "rt") as f:
        rows = [(float(r["t_s"]), float(r["phi_deg"]), float(r["cargo_com_x_m"])) for r in csv.DictReader(f)]
    xs = []
    for k in range(1, len(rows)):
        a, b = rows[k - 1][1], rows[k][1]
        if (a >= 0.0) != (b >= 0.0):
            u = a / (a - b)
            xs.append(k - 1 if u < 0.5 else k)
    out = []
    for c in range(1, len(xs)):
        peak = max(abs(rows[k][1]) for k in range(xs[c - 1], xs[c] + 1))
        out.append((peak, abs(rows[xs[c]][2] - rows[xs[c - 1]][2])))
    return out


series = []  # (label, colour, points)
for name, label, colour in [("pr_w1.5", "prescribed, 1.5 rad/s", "#1f77b4"), ("pr_w3.0", "prescribed, 3.0 rad/s", "#2ca02c"),
                            ("pr_w4.5", "prescribed, 4.5 rad/s", "#d62728"),
                            ("pr_w4.5_seed2", "prescribed, 4.5 rad/s, pour seed 2", "#e377c2"),
                            ("pr_w4.5_O0.061", "prescribed, 4.5 rad/s, axis 0.061 m", "#8c564b"),
                            ("pr_w4.5_O0.22", "prescribed, 4.5 rad/s, axis 0.22 m", "#9467bd")]:
    p = os.path.join(HERE, "cases", name, "half_cycles.csv")
    if os.path.exists(p):
        series.append((label, colour, table(p)))
coupled = os.path.join(HERE, "..", "roll-A0.017-seed-repose", "cases", "granular_A0.017_w4.5", "roll.csv.xz")
series.append(("coupled roll, A = 0.017 m, 4.5 rad/s", "#ff7f0e", from_series(coupled)))

# Axes: x peak roll 26-46 deg, y |shift| 1e-6..1e-1 m (log).
W, H, L, R, T, B = 800, 440, 70, 290, 40, 50
x0, x1, y0, y1 = 26.0, 46.0, -6.0, -1.0
def X(v): return L + (v - x0) / (x1 - x0) * (W - L - R)
def Y(v): return H - B - (math.log10(max(v, 1e-6)) - y0) / (y1 - y0) * (H - T - B)
o = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="12">',
     f'<rect width="{W}" height="{H}" fill="white"/>',
     f'<text x="{L}" y="22" font-size="14">Calibrated cellulose acetate (42 deg repose) in the seed\'s hold: flow per half-cycle of roll</text>']
for e in range(int(y0), int(y1) + 1):
    y = Y(10.0 ** e)
    o.append(f'<line x1="{L}" y1="{y:.1f}" x2="{W - R}" y2="{y:.1f}" stroke="#ddd"/>')
    o.append(f'<text x="{L - 6}" y="{y + 4:.1f}" text-anchor="end">1e{e}</text>')
for v in range(int(x0), int(x1) + 1, 2):
    x = X(v)
    o.append(f'<line x1="{x:.1f}" y1="{T}" x2="{x:.1f}" y2="{H - B}" stroke="#eee"/>')
    o.append(f'<text x="{x:.1f}" y="{H - B + 16}" text-anchor="middle">{v}</text>')
o.append(f'<rect x="{L}" y="{T}" width="{W - L - R}" height="{H - T - B}" fill="none" stroke="#333"/>')
o.append(f'<text x="{(L + W - R) / 2:.0f}" y="{H - 12}" text-anchor="middle">peak roll of the half-cycle (deg)</text>')
o.append(f'<text transform="translate(16,{(T + H - B) / 2:.0f}) rotate(-90)" text-anchor="middle">|CoM shift across the hold| over it (m)</text>')
yt = Y(THRESHOLD)
o.append(f'<line x1="{L}" y1="{yt:.1f}" x2="{W - R}" y2="{yt:.1f}" stroke="#555" stroke-dasharray="5,4"/>')
o.append(f'<text x="{L + 4}" y="{yt - 4:.1f}" fill="#555">flows: 0.1 d = 0.3 mm</text>')
xs = X(42.0)
o.append(f'<line x1="{xs:.1f}" y1="{T}" x2="{xs:.1f}" y2="{H - B}" stroke="#000" stroke-dasharray="2,3"/>')
o.append(f'<text x="{xs - 3:.1f}" y="{T + 14}" text-anchor="end">quasi-static tilting test: 42.0</text>')
ly = T + 10
for label, colour, pts in series:
    pts = sorted(p for p in pts if x0 <= p[0] <= x1)
    path = " ".join(f"{X(a):.1f},{Y(s):.1f}" for a, s in pts)
    if len(pts) > 1 and not label.startswith("coupled"):
        o.append(f'<polyline points="{path}" fill="none" stroke="{colour}" stroke-width="1.2"/>')
    for a, s in pts:
        o.append(f'<circle cx="{X(a):.1f}" cy="{Y(s):.1f}" r="3" fill="{colour}"/>')
    o.append(f'<circle cx="{W - R + 16}" cy="{ly}" r="4" fill="{colour}"/>')
    o.append(f'<text x="{W - R + 26}" y="{ly + 4}">{label}</text>')
    ly += 18
o.append("</svg>")
with open(OUT, "w") as f:
    f.write("\n".join(o) + "\n")
print("wrote", os.path.normpath(OUT))
