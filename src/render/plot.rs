//! Pure helpers of the figures: "nice" axis ticks, their labels, the data range of the
//! U-g and U-ω graphs (the cut damping axis), and the one palette (branch and mesh
//! component colours). No drawing API here, so it is tested natively.

/// One colour per structural branch (matplotlib's "tab10" order: distinguishable, and
/// familiar to engineers).
pub const COLOURS: [&str; 8] = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"];

/// Colour of branch `i` (0-based), cycling through [`COLOURS`].
pub fn colour(i: usize) -> &'static str {
    COLOURS[i % COLOURS.len()]
}

/// Text colour.
pub const INK: &str = "#222";
/// Secondary text (tick labels).
pub const MUTED: &str = "#444";
/// Grid lines.
pub const GRID: &str = "#e4e6ea";
/// Frames and tick marks.
pub const AXIS: &str = "#555";

/// The mesh components, in the order of their codes (0 wing, 1 tip cap, 2 body: the
/// `components` of the page's `meshPanels`): names and base colours (RGB) before
/// shading.
pub const COMPONENTS: [(&str, [f64; 3]); 3] =
    [("wing", [74.0, 127.0, 181.0]), ("tip cap", [224.0, 123.0, 57.0]), ("body", [150.0, 150.0, 150.0])];

/// The base colour (RGB) of a trailing-edge flap in the mesh view and the section: apart
/// from every component's.
pub const FLAP: [f64; 3] = [92.0, 168.0, 96.0];
/// The mesh view's point masses.
pub const MASS: &str = "#1b2230";

/// The fill of a panel of component `code` lit at `shade` (0.5 edge-on … 1 facing the
/// light): the base colour blended towards a dark grey.
pub fn panel_colour(code: u8, shade: f64) -> String {
    shaded(COMPONENTS[(code as usize).min(COMPONENTS.len() - 1)].1, shade)
}

/// The base colour `rgb` lit at `shade`, as [`panel_colour`] lights a component's.
pub fn shaded(rgb: [f64; 3], shade: f64) -> String {
    let c = |v: f64| v * shade + 40.0 * (1.0 - shade);
    format!("rgb({:.0},{:.0},{:.0})", c(rgb[0]), c(rgb[1]), c(rgb[2]))
}

/// Tick step for `[lo, hi]` with at most `max_ticks` intervals: 1, 2, 2.5 or 5 times a
/// power of ten (the "nice numbers" of hand-drawn graphs).
pub fn nice_step(lo: f64, hi: f64, max_ticks: usize) -> f64 {
    let max_ticks = max_ticks.max(1) as f64;
    let span = (hi - lo).abs().max(1e-12);
    let mag = 10f64.powf((span / max_ticks).log10().floor());
    [1.0, 2.0, 2.5, 5.0, 10.0].iter().map(|m| m * mag).find(|s| span / s <= max_ticks).unwrap_or(10.0 * mag)
}

/// Nice tick values inside `[lo, hi]` (both ends included when they fall on a tick),
/// at most `max_ticks + 1` of them. Values within round-off of zero are exactly 0, so
/// that the label reads "0" rather than "-0" or "5.5e-17". Empty for a non-finite range.
pub fn nice_ticks(lo: f64, hi: f64, max_ticks: usize) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite()) || hi < lo {
        return Vec::new();
    }
    let step = nice_step(lo, hi, max_ticks);
    let first = (lo / step - 1e-9).ceil();
    // k / (1/step) rather than k·step for steps below 1: −3 / 10 is the double nearest
    // −0.3, −3 × 0.1 is not (steps are 1, 2, 2.5 or 5 × 10^k, so 1/step is an integer).
    let inverse = (1.0 / step).round();
    let at = |k: f64| if step < 1.0 { k / inverse } else { k * step };
    (0..=max_ticks.max(1) + 1)
        .map(|i| at(first + i as f64))
        .take_while(|v| *v <= hi + 1e-9 * step)
        .map(|v| if v.abs() < 1e-9 * step { 0.0 } else { v })
        .collect()
}

/// A tick label with no more decimals than the step needs ("0.5", "2", "-0.25").
pub fn tick_label(value: f64, step: f64) -> String {
    let decimals = if step > 0.0 && step.is_finite() {
        // 2.5 × 10^k needs one decimal more than 10^k.
        let d = (-(step.log10()).floor()).max(0.0) as usize;
        if ((step / 10f64.powi(-(d as i32))) - 2.5).abs() < 1e-9 {
            d + 1
        } else {
            d
        }
    } else {
        3
    };
    let s = format!("{:.*}", decimals.min(10), value);
    if s.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') {
        "0".into()
    } else {
        s
    }
}

/// The range `[lo, hi]` of finite values, widened by `pad` of its span on each side and
/// to include `zero` when asked (the U-g graph shows the zero-damping line). A
/// degenerate range (one value, or none) becomes a unit interval around it.
pub fn data_range<'a>(values: impl IntoIterator<Item = &'a f64>, include_zero: bool, pad: f64) -> (f64, f64) {
    let (mut lo, mut hi) = values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v)));
    if include_zero {
        lo = lo.min(0.0);
        hi = hi.max(0.0);
    }
    if !(lo.is_finite() && hi.is_finite()) {
        return (-1.0, 1.0);
    }
    if hi - lo < 1e-12 {
        return (lo - 0.5, hi + 0.5);
    }
    let p = pad * (hi - lo);
    (lo - p, hi + p)
}

/// The damping axis of the U-g graph: zero included, and cut below at −4 × the largest
/// damping (at least −0.2) when branches are much more heavily damped than the
/// crossing region, which would otherwise shrink the flutter crossing to a few pixels.
/// Returns the padded range and whether it cut any value off.
pub fn damping_range<'a>(values: impl IntoIterator<Item = &'a f64> + Clone, pad: f64) -> ((f64, f64), bool) {
    let (lo, hi) = data_range(values.clone(), true, 0.0);
    let floor = -4.0 * hi.max(0.05);
    if lo < floor {
        let p = pad * (hi - floor);
        ((floor - p, hi + p), true)
    } else {
        (data_range(values, true, pad), false)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_nice_and_cover_the_range() {
        assert_eq!(nice_ticks(0.0, 5.0, 6), vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0]);
        assert_eq!(nice_ticks(0.1, 5.0, 6), vec![1.0, 2.0, 3.0, 4.0, 5.0]);
        assert_eq!(nice_ticks(-0.3, 0.12, 5), vec![-0.3, -0.2, -0.1, 0.0, 0.1]);
        assert_eq!(nice_ticks(0.0, 1.0, 4), vec![0.0, 0.25, 0.5, 0.75, 1.0]);
        // Round-off near zero gives an exact 0.
        let t = nice_ticks(-0.7, 0.35, 6);
        assert!(t.contains(&0.0), "{t:?}");
        // Never more than max_ticks + 1 values, whatever the span.
        for (lo, hi) in [(0.0, 1e-9), (3.0, 3.0), (-1e6, 7.0), (0.123, 0.124)] {
            let t = nice_ticks(lo, hi, 5);
            assert!(t.len() <= 6 && t.iter().all(|v| *v >= lo - 1e-9 && *v <= hi + 1e-9), "{lo} {hi} {t:?}");
        }
        assert!(nice_ticks(f64::NAN, 1.0, 5).is_empty());
        assert!(nice_ticks(2.0, 1.0, 5).is_empty());
    }

    #[test]
    fn labels_have_the_step_s_decimals() {
        assert_eq!(tick_label(2.0, 1.0), "2");
        assert_eq!(tick_label(0.5, 0.5), "0.5");
        assert_eq!(tick_label(0.75, 0.25), "0.75");
        assert_eq!(tick_label(-0.2, 0.1), "-0.2");
        assert_eq!(tick_label(-0.0, 0.1), "0");
        assert_eq!(tick_label(1500.0, 500.0), "1500");
    }

    #[test]
    fn ranges_pad_and_include_zero() {
        let (lo, hi) = data_range(&[1.0, 3.0, f64::NAN], false, 0.0);
        assert_eq!((lo, hi), (1.0, 3.0));
        let (lo, hi) = data_range(&[1.0, 3.0], true, 0.0);
        assert_eq!((lo, hi), (0.0, 3.0));
        assert_eq!(data_range(&[], false, 0.05), (-1.0, 1.0));
        assert_eq!(data_range(&[2.0], false, 0.05), (1.5, 2.5));
    }

    #[test]
    fn damping_axis_cuts_heavily_damped_branches() {
        let ((lo, hi), cut) = damping_range(&[-1.3, 0.1, -0.05], 0.0);
        assert!(cut && (lo + 0.4).abs() < 1e-12 && (hi - 0.1).abs() < 1e-12, "{lo} {hi}");
        let ((lo, hi), cut) = damping_range(&[-0.15, 0.1], 0.0);
        assert!(!cut && lo == -0.15 && hi == 0.1);
        // All stable and small: the floor is −0.2.
        let ((lo, _), cut) = damping_range(&[-0.5, -0.01], 0.0);
        assert!(cut && (lo + 0.2).abs() < 1e-12);
    }
}
