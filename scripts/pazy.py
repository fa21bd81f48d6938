#!/usr/bin/env python3
"""Convert the UM/NAST equivalent-beam model of the Technion Pazy wing
(UM-A2SRL/AePW3-LDWG, 00_Models/01_Pazy_Technion/02_Models_Beam) into a bemrom
configuration file with its SI structure (JSON on stdout): examples/pazy.json and
examples/pazy-tip-mass.json are

    python3 scripts/pazy.py ROOT > examples/pazy.json
    python3 scripts/pazy.py ROOT --tip-mass > examples/pazy-tip-mass.json

usage: pazy.py ROOT [--tip-mass | --no-tip-mass] [--skin {0,1}]
               [--masses {point,hybrid,distributed}] [--point-fraction F]

ROOT is a checkout of AePW3-LDWG (the folder that contains 00_Models/). Needs
openpyxl (pip install openpyxl). docs/validation.md, "The Pazy wing", compares the
results with the published ones.

Frames and signs
  Source data are in the MSC Nastran frame with origin at the wing root:
  x chordwise, positive aft (leading edge x=0 -> trailing edge x=+c),
  y spanwise (root -> tip), z vertical (up).  The pitch (torsion) axis is
  therefore y, and the pitch inertia of a node is Iyy (about its own c.g.).
  bemrom offsets are positive aft, i.e. equal to Nastran +x relative to the
  reference axis node (the 44 % chord axis).

Conversion
  * stiffness: per-element K22 (torsion) -> gj, K33 (out-of-plane bending) -> ei,
    piecewise constant with a step (two rows) at each interior beam node.
    Couplings (K12, K13, K14, K23, K24, K34), axial K11 and in-plane K44 are
    dropped (bemrom's beam is uncoupled bending + St Venant torsion).
  * masses, --masses distributed: each CONM2-style node mass is
    smeared uniformly over its tributary length (half of each adjacent
    element; [0, mid_1] for the root node, [mid_15, L] for the tip node), so
    the mass steps sit at element midpoints.  Per length:
        mass    = m_i / l_i
        inertia = (Iyy_i + m_i (cgx_i^2 + cgz_i^2)) / l_i   (about the 44 % axis)
        centre_of_gravity = 0.44 + cgx_i / chord
  * --masses point: each node becomes a point mass at its station
    (m, offset = cgx, inertia = Iyy + m cgz^2 about its own c.g.); a fraction
    --point-fraction (default 0.01) of every node's mass and pitch inertia is
    kept as the smeared distribution above, because bemrom needs mass > 0 in
    every row.  Total mass and pitch inertia are conserved exactly.
  * --masses hybrid (DEFAULT): interior/root nodes smeared as in "distributed",
    only the tip node (tip rod + tip hardware, 0.043 kg) as a point mass (with the
    same --point-fraction kept smeared). The first row is the Table 1 root section
    whose ω_θ and b ω_θ scale the results, so it should be the wing's own section;
    "point" leaves 1 % of the root node there. The first four in-vacuo frequencies
    are within 0.9 % of the published beam's either way.
  * --tip-mass adds the extra 10 g trailing-edge mass used in the "tipmass1"
    results (CONM2 670 on GRID 1383, x = 0.1096 m, i.e. 0.01 m downstream of
    the trailing edge): offset 0.1096 - 0.043589 = 0.066011 m aft of the
    reference axis, no own inertia, placed at the tip station (its true
    spanwise position is ~4.8 mm outboard of the last beam node, which bemrom
    cannot represent).
  Spanwise c.g. offsets (cgy, a few mm) and the bending rotary inertias
  (Ixx, Izz) and products of inertia are not representable and are dropped.
"""
import argparse
import json
import os
import sys

import openpyxl

BEAM = os.path.join("00_Models", "01_Pazy_Technion", "02_Models_Beam")
# Aerodynamic reference chord used by Riso & Cesnik in SOL 145 (AERO card and
# CAERO1/CAERO4 chord in 03_2023_JA_Riso_Cesnik/05_Flutter_Undeformed/01_GFEM/*).
CHORD = 0.0989
ELASTIC_AXIS = 0.44          # beam reference axis, 00_Models/.../02_Models_Beam/README.txt
REF_AXIS_X = 4.3589e-2       # Nastran x of the reference-axis grids (reference_axis_grids.bdf)
TE_MASS = 0.01               # kg, CONM2 670 in .../05_Flutter_Undeformed/01_GFEM/*/sol145.dat
TE_MASS_X = 0.1096           # m, GRID 1383 x in fem.bdf
DENSITY = 1.225              # kg/m^3, AERO card RHOREF in sol145.dat


def read_table(path):
    ws = openpyxl.load_workbook(path, data_only=True).worksheets[0]
    rows = [r for r in ws.iter_rows(values_only=True) if any(c is not None for c in r)]
    head = [str(h).strip() for h in rows[0]]
    return [dict(zip(head, r)) for r in rows[1:]]


def read_coordinates(path):
    ys = []
    with open(path) as f:
        for line in f:
            parts = [p.strip() for p in line.split(",")]
            if len(parts) != 3:
                continue
            try:
                ys.append(float(parts[1]))
            except ValueError:
                continue
    return ys


def load_beam(root, skin=1):
    """Return (stations, nodes, elements) of the UM/NAST beam model."""
    d = os.path.join(root, BEAM)
    y = read_coordinates(os.path.join(d, "01_Coordinates", "coordinates.txt"))
    nodes = read_table(os.path.join(d, "02_Inertia_Distributions", "inertia_skin%d.xlsx" % skin))
    elems = read_table(os.path.join(d, "03_Stiffness_Distributions", "stiffness_skin%d.xlsx" % skin))
    if len(nodes) != len(y) or len(elems) != len(y) - 1:
        raise SystemExit("inconsistent beam tables: %d nodes, %d stations, %d elements"
                         % (len(nodes), len(y), len(elems)))
    if abs(y[0]) > 1e-12:
        raise SystemExit("first beam node is not at the root")
    return y, nodes, elems


def tributary(y):
    """Tributary interval [a_i, b_i] of each node (element midpoints)."""
    mids = [0.5 * (y[i] + y[i + 1]) for i in range(len(y) - 1)]
    return [y[0]] + mids, mids + [y[-1]]


def node_pitch_inertia_about_axis(n):
    return float(n["Iyy"]) + float(n["mass"]) * (float(n["cgx"]) ** 2 + float(n["cgz"]) ** 2)


def convert(root, tip_mass, skin=1, masses="point", point_fraction=0.01):
    y, nodes, elems = load_beam(root, skin)
    L = y[-1]
    a, b = tributary(y)
    npts = len(nodes)
    if masses == "distributed":
        fr = [1.0] * npts
    elif masses == "point":
        fr = [point_fraction] * npts
    else:  # hybrid: only the tip node (tip rod + hardware) is concentrated
        fr = [1.0] * (npts - 1) + [point_fraction]
    if not 0.0 < point_fraction <= 1.0:
        raise SystemExit("--point-fraction must be in (0, 1]")

    # piecewise-constant mass properties on [a_i, b_i]
    mseg = []
    for i, n in enumerate(nodes):
        l = b[i] - a[i]
        m = float(n["mass"])
        mseg.append(dict(a=a[i], b=b[i], mass=fr[i] * m / l,
                         inertia=fr[i] * node_pitch_inertia_about_axis(n) / l,
                         cg=ELASTIC_AXIS + float(n["cgx"]) / CHORD))
    # piecewise-constant stiffness on [y_e, y_e+1]
    kseg = [dict(a=y[e], b=y[e + 1], ei=float(k["K33"]), gj=float(k["K22"]))
            for e, k in enumerate(elems)]

    def seg_at(segs, s, side):
        # side = -1: segment to the left of s, +1: to the right
        for sg in segs:
            if side > 0 and sg["a"] <= s < sg["b"]:
                return sg
            if side < 0 and sg["a"] < s <= sg["b"]:
                return sg
        return segs[0] if side > 0 else segs[-1]

    breaks = sorted(set([0.0, L] + y[1:-1] + a[1:]))
    rows = []
    for s in breaks:
        sides = [+1] if s == 0.0 else ([-1] if s == L else [-1, +1])
        for side in sides:
            k = seg_at(kseg, s, side)
            m = seg_at(mseg, s, side)
            rows.append({"station": s, "ei": k["ei"], "gj": k["gj"], "mass": m["mass"],
                         "inertia": m["inertia"], "centre_of_gravity": m["cg"]})

    points = []
    for i, n in enumerate(nodes):
        m = (1.0 - fr[i]) * float(n["mass"])
        if m <= 0.0:
            continue
        points.append({"station": y[i], "mass": m, "offset": float(n["cgx"]),
                       "inertia": (1.0 - fr[i]) * (float(n["Iyy"]) + float(n["mass"]) * float(n["cgz"]) ** 2)})
    if tip_mass:
        points.append({"station": L, "mass": TE_MASS, "offset": TE_MASS_X - REF_AXIS_X, "inertia": 0.0})

    out = {"chord": CHORD, "semispan": L, "elastic_axis": ELASTIC_AXIS,
           "density": DENSITY, "beam_table": rows, "point_masses": points}
    check(out)
    # The case: the NACA 0018 section, and a sweep (in b ω_θ, 12.3 m/s) past both
    # published flutter speeds and below divergence (U_D ≈ 7.3 b ω_θ).
    return {"thickness_ratio": 0.18, "speeds": {"min": 0.2, "max": 7.0, "count": 200}, "structure": out}


def check(s):
    t = s["beam_table"]
    assert 2 <= len(t) <= 200, len(t)
    assert t[0]["station"] == 0.0 and abs(t[-1]["station"] - s["semispan"]) < 1e-15
    for r0, r1 in zip(t, t[1:]):
        assert r1["station"] >= r0["station"]
    from collections import Counter
    assert max(Counter(r["station"] for r in t).values()) <= 2
    assert all(r["mass"] > 0 and r["ei"] > 0 and r["gj"] > 0 and r["inertia"] > 0 for r in t)
    assert all(0.0 <= p["station"] <= s["semispan"] for p in s["point_masses"])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("root", help="AePW3-LDWG checkout root (contains 00_Models/)")
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--tip-mass", dest="tip_mass", action="store_true",
                   help="add the 10 g trailing-edge tip mass ('tipmass1' results)")
    g.add_argument("--no-tip-mass", dest="tip_mass", action="store_false",
                   help="no extra mass ('tipmass0', wind-tunnel configuration; default)")
    ap.set_defaults(tip_mass=False)
    ap.add_argument("--skin", type=int, choices=(0, 1), default=1,
                    help="1 = with skin (default, used by all flutter results), 0 = without")
    ap.add_argument("--masses", choices=("point", "hybrid", "distributed"), default="hybrid",
                    help="how the lumped node masses are written (default hybrid)")
    ap.add_argument("--point-fraction", type=float, default=0.01,
                    help="with --masses point/hybrid: fraction of each concentrated node mass kept distributed (default 0.01)")
    a = ap.parse_args(argv)
    json.dump(convert(a.root, a.tip_mass, a.skin, a.masses, a.point_fraction), sys.stdout, indent=1)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
