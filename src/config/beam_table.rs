//! The beam's section properties at stations along the span (docs/method.md §3.1), in
//! Table 1 form: each row a station η of the exposed semispan and the ratios of EI, GJ, m
//! and I_α there to the root's. The root's are Table 1's (σ, μ̃, r_α and x_α keep their
//! meaning: they describe the root section, and ω_θ and σ ω_θ stay the uncoupled
//! frequencies of the uniform beam of the root's properties); S_α follows m (x_α is the
//! same at every station, as with `beam_taper`, unless a row shifts the c.g.: its
//! `cg_shift` Δx_α moves it aft by Δx_α root semichords, S_α = m (x_α + Δx_α)). The
//! properties are linear between stations; two rows at one station make a step. A table
//! replaces `beam_taper` (which must then be left at 1). A row's `ea_shift` Δa puts the
//! local elastic axis (the shear centre) Δa root semichords aft of the straight reference
//! line through the root's axis (along ê_n, docs/method.md §3.1): the beam's w and θ are
//! that axis's, and x_α + Δx_α, I_α and the point masses' offsets are measured from it.
//!
//! The rows: at least two, the first at η = 0 with every ratio 1, the last at η = 1,
//! stations not decreasing, no more than two rows at one station; each row's section
//! positive definite, I_α > m x_cg² (r_α² I_α/I_α,root > (m/m_root)(x_α + Δx_α)²); the
//! first row's axis shift 0 and every row's axis inside its local chord,
//! −(1 + a) c(η)/c_r < Δa < (1 − a) c(η)/c_r.

use serde::{Deserialize, Serialize};

use super::table::{Column, Table};
use crate::error::{short, Error};

/// One station's ratios to the root's properties.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BeamStation {
    /// η, the station as a fraction of the exposed semispan.
    pub station: f64,
    /// EI/EI_root.
    pub ei: f64,
    /// GJ/GJ_root.
    pub gj: f64,
    /// m/m_root (S_α in proportion).
    pub mass: f64,
    /// I_α/I_α,root.
    pub inertia: f64,
    /// Δx_α: the c.g. aft of the local elastic axis by x_α + Δx_α root semichords.
    #[serde(default)]
    pub cg_shift: f64,
    /// Δa: the local elastic axis aft of the straight reference line through the root's
    /// by this many root semichords (along ê_n).
    #[serde(default)]
    pub ea_shift: f64,
}

/// The most rows.
pub const MAX_ROWS: usize = 200;

const fn ratio(
    name: &'static str,
    key: &'static str,
    symbol: &'static str,
    meaning: &'static str,
    get: fn(&BeamStation) -> f64,
    set: fn(&mut BeamStation, f64),
) -> Column<BeamStation> {
    Column { name, key, symbol, meaning, unit: "–", lo: 0.0, hi: 1000.0, open_lo: true, default: None, get, set }
}

/// The columns.
pub const COLUMNS: [Column<BeamStation>; 7] = [
    Column {
        name: "station",
        key: "beam_table.station",
        symbol: "η",
        meaning: "station of a row of the beam's table, as a fraction of the exposed semispan",
        unit: "–",
        lo: 0.0,
        hi: 1.0,
        open_lo: false,
        default: None,
        get: |r| r.station,
        set: |r, v| r.station = v,
    },
    ratio(
        "ei",
        "beam_table.ei",
        "EI/EI_{root}",
        "bending stiffness at the station over the root's",
        |r| r.ei,
        |r, v| r.ei = v,
    ),
    ratio(
        "gj",
        "beam_table.gj",
        "GJ/GJ_{root}",
        "torsional stiffness at the station over the root's",
        |r| r.gj,
        |r, v| r.gj = v,
    ),
    ratio(
        "mass",
        "beam_table.mass",
        "m/m_{root}",
        "mass per length at the station over the root's",
        |r| r.mass,
        |r, v| r.mass = v,
    ),
    ratio(
        "inertia",
        "beam_table.inertia",
        "I_α/I_{α,root}",
        "pitch inertia per length at the station (about its elastic axis) over the root's",
        |r| r.inertia,
        |r, v| r.inertia = v,
    ),
    Column {
        name: "cg_shift",
        key: "beam_table.cg_shift",
        symbol: "Δx_α",
        meaning: "the c.g.'s shift aft of the root's position relative to the elastic axis (the local one where the axis is shifted), in root semichords",
        unit: "b",
        lo: -2.0,
        hi: 2.0,
        open_lo: false,
        default: Some(0.0),
        get: |r| r.cg_shift,
        set: |r, v| r.cg_shift = v,
    },
    Column {
        name: "ea_shift",
        key: "beam_table.ea_shift",
        symbol: "Δa",
        meaning: "the local elastic axis aft of the straight line through the root's, normal to it, in root semichords (the c.g., I_α and point masses are measured from the local axis)",
        unit: "b",
        lo: -1.0,
        hi: 1.0,
        open_lo: false,
        default: Some(0.0),
        get: |r| r.ea_shift,
        set: |r, v| r.ea_shift = v,
    },
];

/// The table.
pub const TABLE: Table<BeamStation> = Table {
    key: "beam_table",
    max_rows: MAX_ROWS,
    columns: &COLUMNS,
    example: "[{\"station\": 0, \"ei\": 1, \"gj\": 1, \"mass\": 1, \"inertia\": 1}, {\"station\": 1, \"ei\": 0.5, \"gj\": 0.5, \"mass\": 0.7, \"inertia\": 0.5}]",
    blank: || BeamStation { station: 0.0, ei: 1.0, gj: 1.0, mass: 1.0, inertia: 1.0, cg_shift: 0.0, ea_shift: 0.0 },
};

/// The root section's parameters a table's rows are checked against.
#[derive(Debug, Clone, Copy)]
pub struct Root {
    /// r_α.
    pub r_alpha: f64,
    /// x_α.
    pub x_alpha: f64,
    /// a, the root's elastic axis.
    pub a: f64,
    /// The planform's taper ratio λ: the local chord c(η)/c_r = 1 − (1 − λ)η.
    pub taper_ratio: f64,
    /// Whether `beam_taper` is left at 1.
    pub taper_is_uniform: bool,
}

/// Every row's values outside their ranges, then the table's order and ends, each row's
/// section against the root's r_α and x_α and its axis against its chord (module docs),
/// and `beam_taper` beside a table.
pub fn check(rows: &[BeamStation], root: Root) -> Vec<Error> {
    let Root { r_alpha, x_alpha, a, taper_ratio, taper_is_uniform } = root;
    if rows.is_empty() {
        return Vec::new();
    }
    let mut errors = TABLE.check(rows);
    if !errors.is_empty() {
        return errors;
    }
    if rows.len() < 2 {
        errors.push(Error::invalid("beam_table", "1 row", "at least two rows: η = 0 (the root) and η = 1 (the tip)"));
        return errors;
    }
    let first = rows[0];
    if first.station != 0.0 || [first.ei, first.gj, first.mass, first.inertia] != [1.0; 4] || first.cg_shift != 0.0 {
        errors.push(Error::invalid(
            "beam_table.station",
            format!(
                "{} in row 0 (ratios {}, {}, {}, {}; shift {})",
                short(first.station),
                first.ei,
                first.gj,
                first.mass,
                first.inertia,
                first.cg_shift
            ),
            "a first row at η = 0 with every ratio 1 and no c.g. shift: the root is Table 1's section",
        ));
    }
    if first.ea_shift != 0.0 {
        errors.push(Error::invalid(
            "beam_table.ea_shift",
            format!("{} in row 0", short(first.ea_shift)),
            "0 in the first row: the root's elastic axis is Table 1's a",
        ));
    }
    for (i, r) in rows.iter().enumerate() {
        let x = x_alpha + r.cg_shift;
        // I_α − m x_cg² > 0 in root units: the section's inertia about its own c.g.
        if r_alpha * r_alpha * r.inertia <= r.mass * x * x {
            errors.push(Error::invalid(
                "beam_table.inertia",
                format!("{} in row {i}", short(r.inertia)),
                format!(
                    "more than (m/m_root)(x_α + Δx_α)²/r_α² = {} (the section's inertia about its c.g. is positive)",
                    short(r.mass * x * x / (r_alpha * r_alpha))
                ),
            ));
        }
        // The reference line lies at (1 + a)/2 of every chord (straight for a linear
        // taper), c(η) = 2(1 − (1 − λ)η) root semichords: the local axis (1 + a)c/2 + Δa
        // aft of the leading edge must lie strictly inside (0, c).
        let chord = 1.0 - (1.0 - taper_ratio) * r.station.clamp(0.0, 1.0);
        let (lo, hi) = (-(1.0 + a) * chord, (1.0 - a) * chord);
        if !(r.ea_shift > lo && r.ea_shift < hi) {
            // The bounds to 9 decimals: −0.8 · 0.75 is not −0.6 to the last bit.
            let round = |v: f64| short((v * 1e9).round() / 1e9);
            errors.push(Error::invalid(
                "beam_table.ea_shift",
                format!("{} in row {i}", short(r.ea_shift)),
                format!(
                    "in ({}, {}): the local elastic axis inside the local chord (c(η)/c_r = {})",
                    round(lo),
                    round(hi),
                    round(chord)
                ),
            ));
        }
    }
    if rows[rows.len() - 1].station != 1.0 {
        errors.push(Error::invalid(
            "beam_table.station",
            format!("{} in row {}", short(rows[rows.len() - 1].station), rows.len() - 1),
            "a last row at η = 1 (the tip)",
        ));
    }
    for i in 1..rows.len() {
        if rows[i].station < rows[i - 1].station {
            errors.push(Error::invalid(
                "beam_table.station",
                format!("{} in row {i} after {}", short(rows[i].station), short(rows[i - 1].station)),
                "stations in increasing order (two rows at one station make a step)",
            ));
        } else if i >= 2 && rows[i].station == rows[i - 2].station {
            errors.push(Error::invalid(
                "beam_table.station",
                format!("{} in rows {} to {i}", short(rows[i].station), i - 2),
                "at most two rows at one station (a step)",
            ));
        }
    }
    if !taper_is_uniform {
        errors.push(Error::invalid(
            "beam_taper",
            "a taper beside beam_table",
            "beam_taper left at 1 with a beam_table (the table gives the tip's ratios)",
        ));
    }
    errors
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(station: f64, r: f64) -> BeamStation {
        BeamStation { station, ei: r, gj: r, mass: r, inertia: r, cg_shift: 0.0, ea_shift: 0.0 }
    }

    fn check(rows: &[BeamStation], r_alpha: f64, x_alpha: f64, taper_is_uniform: bool) -> Vec<Error> {
        super::check(rows, Root { r_alpha, x_alpha, a: -0.2, taper_ratio: 1.0, taper_is_uniform })
    }

    #[test]
    fn the_axis_shift_starts_at_0_and_stays_inside_the_local_chord() {
        // a = −0.2, λ 0.5: at η = 1 (c/c_r = 0.5, chord 1 b) the reference line is 0.4 b
        // aft of the leading edge, so Δa must lie in (−0.4, 0.6); at η = 0.5
        // (c/c_r = 0.75) in (−0.6, 0.9).
        let root = Root { r_alpha: 0.5, x_alpha: 0.0, a: -0.2, taper_ratio: 0.5, taper_is_uniform: true };
        let shifted = |station: f64, d: f64| BeamStation { ea_shift: d, ..row(station, 1.0) };
        let text =
            |rows: &[BeamStation]| -> Vec<String> { super::check(rows, root).iter().map(|e| e.to_string()).collect() };
        assert!(text(&[row(0.0, 1.0), shifted(0.5, 0.85), shifted(1.0, -0.35)]).is_empty());
        let e = text(&[row(0.0, 1.0), shifted(0.5, 0.85), shifted(1.0, 0.6)]);
        assert!(e.len() == 1 && e[0].contains("beam_table.ea_shift") && e[0].contains("0.6 in row 2"), "{e:?}");
        let e = text(&[row(0.0, 1.0), shifted(0.5, -0.65), shifted(1.0, 0.0)]);
        assert!(e.len() == 1 && e[0].contains("-0.65 in row 1") && e[0].contains("(-0.6, 0.9)"), "{e:?}");
        let e = text(&[shifted(0.0, 0.1), row(1.0, 1.0)]);
        assert!(e.len() == 1 && e[0].contains("beam_table.ea_shift") && e[0].contains("0.1 in row 0"), "{e:?}");
        // Outside the column's range [−1, 1]: the range check alone.
        let e = text(&[row(0.0, 1.0), shifted(1.0, 1.5)]);
        assert!(e.len() == 1 && e[0].contains("[-1, 1]"), "{e:?}");
    }

    #[test]
    fn a_row_s_section_must_stay_positive_definite_with_its_shift() {
        // r_α 0.5, x_α 0.2: row 1's c.g. 0.6 b aft with I_α ratio 1 has I_α = 0.25 < 0.36.
        let shifted = BeamStation { cg_shift: 0.4, ..row(1.0, 1.0) };
        let e = check(&[row(0.0, 1.0), shifted], 0.5, 0.2, true);
        assert!(e.len() == 1 && e[0].to_string().contains("row 1"), "{e:?}");
        assert!(check(&[row(0.0, 1.0), BeamStation { inertia: 1.5, ..shifted }], 0.5, 0.2, true).is_empty());
    }

    #[test]
    fn the_table_s_order_and_ends_are_checked_by_row() {
        assert!(check(&[row(0.0, 1.0), row(0.5, 0.8), row(0.5, 0.6), row(1.0, 0.5)], 0.5, 0.0, true).is_empty());
        let text = |rows: &[BeamStation], uniform: bool| -> Vec<String> {
            check(rows, 0.5, 0.0, uniform).iter().map(|e| e.to_string()).collect()
        };
        let e = text(&[row(0.0, 1.0), row(0.6, 1.0), row(0.4, 1.0), row(1.0, 1.0)], true);
        assert!(e.len() == 1 && e[0].contains("0.4 in row 2 after 0.6"), "{e:?}");
        let e = text(&[row(0.1, 0.9), row(1.0, 1.0)], true);
        assert!(e[0].contains("a first row at η = 0"), "{e:?}");
        let e = text(&[row(0.0, 1.0), row(0.5, 1.0), row(0.5, 1.0), row(0.5, 1.0), row(0.9, 1.0)], false);
        assert!(
            e.iter().any(|e| e.contains("at most two rows")) && e.iter().any(|e| e.contains("a last row")),
            "{e:?}"
        );
        assert!(e.iter().any(|e| e.contains("beam_taper")), "{e:?}");
        let e = text(&[row(0.0, 1.0), row(1.0, 0.0)], true);
        assert!(e.len() == 4 && e[0].contains("beam_table.ei") && e[0].contains("row 1"), "{e:?}");
        assert!(text(&[row(0.0, 1.0)], true)[0].contains("at least two rows"));
    }
}
