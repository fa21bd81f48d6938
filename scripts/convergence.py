#!/usr/bin/env python3
"""Mesh-convergence study of the flutter speed (docs/validation.md, "Mesh accuracy").

For each case of a grid of thickness ratios, aspect ratios and bodies, runs `bemrom
flutter` on a chordwise sequence at 20 spanwise strips (where the spanwise error has
settled on fine chordwise meshes) and a spanwise check at 64 x 30, and writes
src/reference/converged.json: U_F at every mesh, the converged value (Richardson in the
chordwise count, plus the 20 -> 30 strip change) and the error of each candidate mesh the
auto rule may choose. Refining both counts together was tried first and rejected: the
chordwise error is positive and the spanwise one changes sign with the chordwise count,
so the diagonal sequence fitted orders of 0.5-0.7 and extrapolated 0.75 % too low.

Usage: python3 scripts/convergence.py [--bemrom target/release/bemrom] [--out FILE]
       python3 scripts/convergence.py --table [FILE]   (docs/validation.md's table from it)
Only the Python standard library is used; the numbers come from the CLI.
"""
import argparse
import json
import math
import subprocess
import sys

# The chordwise sequence (at SPAN strips) and the spanwise check.
SPAN = 20
LEVELS = [(32, SPAN), (48, SPAN), (64, SPAN), (96, SPAN), (128, SPAN)]
SPAN_CHECK = ((64, 20), (64, 30))
THICKNESS = [0.04, 0.08, 0.12, 0.2]
ASPECT = [1.0, 2.0, 7.0]
BODIES = [(0.4, 0.04, 2.0), (0.4, 0.12, 2.0), (0.4, 0.12, 7.0), (0.4, 0.2, 1.0)]
# The ends of the auto mesh's aspect-ratio range, thin and thick.
ENDS = [(t, ar, 0.0) for ar in (0.5, 20.0) for t in (0.04, 0.12)]


# Meshes the auto rule may choose from, evaluated against the converged value.
CANDIDATES = [(16, 10), (24, 10), (32, 10), (40, 10), (48, 10), (24, 12), (32, 12), (32, 15)]


def flutter(bemrom, flags):
    """U_F of one run, or None when the mesh is refused (too large for memory)."""
    out = subprocess.run([bemrom, "flutter", "--format", "json", *flags], capture_output=True, text=True)
    if out.returncode == 2 and "MiB" in out.stderr:
        return None
    if out.returncode != 0:
        raise RuntimeError(out.stderr)
    d = json.loads(out.stdout)
    return d["flutter"]["speed"] if d["flutter"] else None


def case_flags(t, ar, d):
    return ["--thickness-ratio", str(t), "--aspect-ratio", str(ar), "--body-diameter-ratio", str(d)]


def converged(levels):
    """Richardson from the finest three consecutive levels that change monotonically;
    the finest value when none do. Returns (value, order, levels used)."""
    for end in range(len(levels), 2, -1):
        three = levels[end - 3:end]
        (_, a), (_, b), (_, c) = three
        if (b - a) * (c - b) > 0:
            u, p = richardson(three)
            return u, p, [n for n, _ in three]
    return levels[-1][1], None, [levels[-1][0]]


def richardson(levels):
    """u(h) = u* + C h^p through three levels (h = 1/chordwise panels):
    the order p from d1/d2 = (h2^p - h1^p)/(h3^p - h2^p) by bisection, clamped to
    [0.5, 3], then u* = u3 - C h3^p."""
    (h1, u1), (h2, u2), (h3, u3) = [(1.0 / n, u) for (n, _), u in levels[-3:]]
    d1, d2 = u2 - u1, u3 - u2
    if d2 == 0 or d1 * d2 <= 0:
        return u3, None  # not monotone: no extrapolation, the finest value
    ratio = d1 / d2
    f = lambda p: (h2**p - h1**p) / (h3**p - h2**p) - ratio
    lo, hi = 0.5, 3.0
    if f(lo) * f(hi) > 0:
        p = lo if abs(f(lo)) < abs(f(hi)) else hi
    else:
        for _ in range(100):
            mid = 0.5 * (lo + hi)
            if f(lo) * f(mid) <= 0:
                hi = mid
            else:
                lo = mid
        p = 0.5 * (lo + hi)
    c = d2 / (h3**p - h2**p)
    return u3 - c * h3**p, p


def table(path):
    """The mesh-accuracy table of docs/validation.md from a stored study."""
    doc = json.load(open(path))
    shown = [(16, 10), (24, 10), (32, 10), (40, 10), (48, 10)]
    print("| t/c | AR | D/c | converged U_F | 16×10 (coarse) | 24×10 | 32×10 | 40×10 | 48×10 | order p |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for c in doc["cases"]:
        err = {(x["chordwise"], x["spanwise"]): x["error"] for x in c["candidates"]}
        cells = " | ".join(f"{100 * err[m]:+.2f} %" if err.get(m) is not None else "—" for m in shown)
        p = f"{c['order']:.2f}" if c["order"] is not None else "—"
        print(f"| {c['thickness_ratio']:g} | {c['aspect_ratio']:g} | {c['body_diameter_ratio']:g} | {c['converged']:.4f} | {cells} | {p} |")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--table", nargs="?", const="src/reference/converged.json", help="print the table of a stored study")
    ap.add_argument("--bemrom", default="target/release/bemrom")
    ap.add_argument("--out", default="src/reference/converged.json")
    ap.add_argument("--only", help="run only the cases t,ar,d;t,ar,d (for a partial rerun)")
    args = ap.parse_args()
    if args.table:
        return table(args.table)
    cases = [(t, ar, 0.0) for t in THICKNESS for ar in ASPECT] + [(t, ar, d) for d, t, ar in BODIES] + ENDS
    if args.only:
        cases = [tuple(float(x) for x in c.split(",")) for c in args.only.split(";")]
    rows = []
    for t, ar, d in cases:
        def run(nc, ns):
            u = flutter(args.bemrom, case_flags(t, ar, d) + ["--mesh", "custom", "--mesh-chordwise", str(nc), "--mesh-spanwise", str(ns)])
            print(f"t/c {t} AR {ar} D/c {d} {nc}x{ns}: {u}", file=sys.stderr, flush=True)
            return u
        levels = [((nc, ns), u) for nc, ns in LEVELS if (u := run(nc, ns)) is not None]
        ext, p, used = converged(levels)
        known = dict(levels)
        a, b = (known.get(m) or run(*m) for m in SPAN_CHECK)
        span = (b - a) if a is not None and b is not None else 0.0
        ext += span
        cands = [((nc, ns), known.get((nc, ns)) or run(nc, ns)) for nc, ns in CANDIDATES]
        rows.append({
            "thickness_ratio": t, "aspect_ratio": ar, "body_diameter_ratio": d,
            "levels": [{"chordwise": nc, "spanwise": ns, "speed": u} for (nc, ns), u in levels],
            "order": p, "extrapolated_from": used, "spanwise_correction": span, "converged": ext,
            "candidates": [{"chordwise": nc, "spanwise": ns, "speed": u, "error": u / ext - 1} for (nc, ns), u in cands],
        })
    doc = {
        "what": "Flutter speed U_F/(b w_theta) against the mesh, default configuration otherwise",
        "command": "python3 scripts/convergence.py --bemrom target/release/bemrom",
        "converged": "Richardson extrapolation in the chordwise count at 20 strips (the three finest consecutive levels that change monotonically, u = u* + C h^p with h = 1/chordwise and p fitted in [0.5, 3]; the finest value when none do), plus U(64 x 30) - U(64 x 20)",
        "cases": rows,
    }
    with open(args.out, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
