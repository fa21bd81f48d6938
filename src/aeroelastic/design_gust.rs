//! The design gust velocities of the certification rules (docs/method.md §3.12), for a
//! wing in SI units at an altitude of the standard atmosphere.
//!
//! - **CS-25.341(a)** (large aeroplanes): a 1-cos gust of gradient distance H from 9 m to
//!   107 m with the velocity U_ds = U_ref F_g (H/107 m)^{1/6} (EAS), U_ref 17.07 m/s at sea
//!   level falling linearly to 13.41 m/s at 4 572 m and to 6.36 m/s at 18 288 m (at V_C;
//!   half of it at V_D), F_g the flight profile alleviation factor (1 at the maximum
//!   operating altitude, a user's input here). The "tuned" gust is the H of the largest
//!   load, found by a sweep over the range.
//! - **CS-23.341 / FAR 23.341** (the older form with Pratt's factor): a 1-cos gust of
//!   length 25 c̄ (H = 12.5 c̄) with the velocity K_g U_de (EAS), U_de 15.24 m/s up to
//!   6 096 m falling linearly to 7.62 m/s at 15 240 m (at V_C; half at V_D) and
//!   K_g = 0.88 μ_g/(5.3 + μ_g), μ_g = 2(W/S)/(ρ c̄ a g). K_g stands for the aeroplane's
//!   plunge, which the clamped wing does not have: the rule's velocity on the clamped
//!   wing gives the rule's load in the quasi-static limit.
//!
//! Altitudes are the atmosphere's geometric altitude; the rules' are pressure altitudes,
//! which the standard atmosphere makes equal to within 0.3 % below 20 km. Above the
//! rules' last altitude the last velocity holds.
//!
//! Contract: [`DesignGust::check`] names each bad field; [`DesignGust::velocity`] takes a
//! checked rule, H in m (9 ≤ H ≤ 107 for CS-25), the altitude in m, the density, the
//! mean chord in m and the wing's lift slope per radian, and returns the gust's true
//! airspeed velocity in m/s.

use serde::{Deserialize, Serialize};

use crate::error::{short, Error};
use crate::structure::atmosphere::RHO0;

/// Standard gravity, m/s².
const G0: f64 = 9.806_65;

/// The certification rule.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Rule {
    /// CS-25.341(a): U_ref F_g (H/107)^{1/6}.
    #[serde(rename = "cs-25")]
    Cs25,
    /// CS-23.341: K_g U_de, H = 12.5 c̄.
    #[serde(rename = "cs-23")]
    Cs23,
}

impl Rule {
    /// Its name in a configuration.
    pub fn name(self) -> &'static str {
        match self {
            Rule::Cs25 => "cs-25",
            Rule::Cs23 => "cs-23",
        }
    }
}

/// The design speed the gust is met at.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum DesignSpeed {
    /// V_C, the design cruising speed: the rule's full velocity.
    Cruise,
    /// V_D, the design dive speed: half of it.
    Dive,
}

/// A design gust of a rule.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DesignGust {
    /// The rule.
    pub rule: Rule,
    /// V_C or V_D.
    pub condition: DesignSpeed,
    /// CS-25's flight profile alleviation factor F_g, in (0, 1].
    pub flight_profile_factor: f64,
    /// CS-23's wing loading W/S, N/m² (for μ_g).
    pub wing_loading: f64,
}

impl Default for DesignGust {
    fn default() -> Self {
        DesignGust {
            rule: Rule::Cs25,
            condition: DesignSpeed::Cruise,
            flight_profile_factor: 1.0,
            wing_loading: 2000.0,
        }
    }
}

/// (altitude m, velocity m/s EAS) of CS-25's U_ref at V_C.
const CS25_REFERENCE: [(f64, f64); 3] = [(0.0, 17.07), (4572.0, 13.41), (18288.0, 6.36)];
/// (altitude m, velocity m/s EAS) of CS-23's U_de at V_C.
const CS23_REFERENCE: [(f64, f64); 3] = [(0.0, 15.24), (6096.0, 15.24), (15240.0, 7.62)];
/// CS-25's range of gradient distances, m.
pub const CS25_LENGTHS: (f64, f64) = (9.0, 107.0);

/// The piecewise-linear table's value at `z` (held beyond its ends).
fn table(rows: &[(f64, f64)], z: f64) -> f64 {
    let z = z.clamp(rows[0].0, rows[rows.len() - 1].0);
    let i = rows.windows(2).position(|w| z <= w[1].0).unwrap_or(rows.len() - 2);
    let ((z0, v0), (z1, v1)) = (rows[i], rows[i + 1]);
    v0 + (v1 - v0) * (z - z0) / (z1 - z0)
}

/// Pratt's gust alleviation factor K_g = 0.88 μ_g/(5.3 + μ_g).
pub fn pratt_factor(mass_ratio: f64) -> f64 {
    0.88 * mass_ratio / (5.3 + mass_ratio)
}

impl DesignGust {
    /// Every field's error: F_g outside (0, 1], W/S outside [10, 20 000] N/m².
    pub fn check(&self) -> Vec<Error> {
        let mut errors = Vec::new();
        if !(self.flight_profile_factor > 0.0 && self.flight_profile_factor <= 1.0) {
            errors.push(Error::invalid(
                "flight_profile_factor",
                short(self.flight_profile_factor),
                "CS-25's flight profile alleviation factor F_g in (0, 1]",
            ));
        }
        if !(self.wing_loading.is_finite() && (10.0..=20_000.0).contains(&self.wing_loading)) {
            errors.push(Error::invalid(
                "wing_loading",
                short(self.wing_loading),
                "a wing loading W/S in [10, 20000] N/m²",
            ));
        }
        errors
    }

    /// The rule's reference velocity at `altitude` m, EAS m/s: U_ref (CS-25) or U_de
    /// (CS-23), halved at V_D.
    pub fn reference_velocity(&self, altitude: f64) -> f64 {
        let rows: &[(f64, f64)] = match self.rule {
            Rule::Cs25 => &CS25_REFERENCE,
            Rule::Cs23 => &CS23_REFERENCE,
        };
        let factor = match self.condition {
            DesignSpeed::Cruise => 1.0,
            DesignSpeed::Dive => 0.5,
        };
        factor * table(rows, altitude)
    }

    /// The gradient distance the rule prescribes, m (CS-23's 12.5 c̄; CS-25 sweeps its
    /// range, so `None`).
    pub fn prescribed_length(&self, mean_chord: f64) -> Option<f64> {
        match self.rule {
            Rule::Cs25 => None,
            Rule::Cs23 => Some(12.5 * mean_chord),
        }
    }

    /// The design gust's true airspeed, m/s, of gradient distance `length` m at `altitude`
    /// m in air of `density` kg/m³, on a wing of mean chord `mean_chord` m and lift slope
    /// `lift_slope` per radian (module docs). An error of `length` outside CS-25's range.
    pub fn velocity(
        &self,
        length: f64,
        altitude: f64,
        density: f64,
        mean_chord: f64,
        lift_slope: f64,
    ) -> Result<f64, Error> {
        let eas = match self.rule {
            Rule::Cs25 => {
                let (lo, hi) = CS25_LENGTHS;
                // A margin for the metres' round trip through b.
                if !(length >= lo * (1.0 - 1e-9) && length <= hi * (1.0 + 1e-9)) {
                    return Err(Error::invalid(
                        "length",
                        format!("{} m", short(length)),
                        format!("a gradient distance in [{lo}, {hi}] m for CS-25.341(a)"),
                    ));
                }
                self.reference_velocity(altitude) * self.flight_profile_factor * (length / hi).powf(1.0 / 6.0)
            }
            Rule::Cs23 => {
                let mu = 2.0 * self.wing_loading / (density * mean_chord * lift_slope * G0);
                pratt_factor(mu) * self.reference_velocity(altitude)
            }
        };
        Ok(eas / (density / RHO0).sqrt())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_reference_velocities_are_the_rules_tables() {
        let cs25 = DesignGust::default();
        // CS-25.341(a)(5)(i): 17.07 m/s at sea level, 13.41 at 15 000 ft, 6.36 at 60 000 ft.
        assert_eq!(cs25.reference_velocity(0.0), 17.07);
        assert!((cs25.reference_velocity(4572.0) - 13.41).abs() < 1e-12);
        assert!((cs25.reference_velocity(18288.0) - 6.36).abs() < 1e-12);
        assert!((cs25.reference_velocity(2286.0) - 0.5 * (17.07 + 13.41)).abs() < 1e-12);
        assert!((cs25.reference_velocity(25000.0) - 6.36).abs() < 1e-12, "held above the table");
        // At V_D half (CS-25.341(a)(5)(ii)).
        let dive = DesignGust { condition: DesignSpeed::Dive, ..cs25.clone() };
        assert!((dive.reference_velocity(0.0) - 8.535).abs() < 1e-12);
        // CS-23.341: 50 ft/s to 20 000 ft, 25 ft/s at 50 000 ft.
        let cs23 = DesignGust { rule: Rule::Cs23, ..cs25 };
        assert_eq!(cs23.reference_velocity(3000.0), 15.24);
        assert!((cs23.reference_velocity(10668.0) - 0.5 * (15.24 + 7.62)).abs() < 1e-12);
    }

    #[test]
    fn the_cs25_velocity_scales_as_the_sixth_root_of_the_length() {
        let g = DesignGust { flight_profile_factor: 0.8, ..DesignGust::default() };
        let at = |h: f64| g.velocity(h, 0.0, RHO0, 2.0, 5.0).unwrap();
        assert!((at(107.0) - 0.8 * 17.07).abs() < 1e-12);
        assert!((at(9.0) / at(107.0) - (9.0f64 / 107.0).powf(1.0 / 6.0)).abs() < 1e-14);
        // TAS = EAS/√σ: at a quarter of the sea-level density, twice the EAS.
        let high = g.velocity(107.0, 0.0, 0.25 * RHO0, 2.0, 5.0).unwrap();
        assert!((high - 2.0 * 0.8 * 17.07).abs() < 1e-12);
        assert!(g.velocity(8.0, 0.0, RHO0, 2.0, 5.0).is_err());
        assert!(g.velocity(120.0, 0.0, RHO0, 2.0, 5.0).is_err());
    }

    #[test]
    fn pratts_factor_is_the_rules_formula() {
        // μ_g = 2(W/S)/(ρ c̄ a g): W/S 1500 N/m², sea level, c̄ 1.5 m, a 5 /rad → μ_g 33.3,
        // K_g = 0.88 · 33.3/38.6 = 0.7593.
        let g = DesignGust { rule: Rule::Cs23, wing_loading: 1500.0, ..DesignGust::default() };
        let mu = 2.0 * 1500.0 / (RHO0 * 1.5 * 5.0 * G0);
        assert!((mu - 33.30).abs() < 0.01, "{mu}");
        let v = g.velocity(0.0, 0.0, RHO0, 1.5, 5.0).unwrap();
        assert!((v - pratt_factor(mu) * 15.24).abs() < 1e-12);
        assert!((pratt_factor(mu) - 0.7593).abs() < 1e-3);
        assert!(pratt_factor(1e9) > 0.8799, "K_g → 0.88 for a heavy wing");
    }

    #[test]
    fn bad_fields_are_named() {
        let g = DesignGust { flight_profile_factor: 0.0, wing_loading: f64::NAN, ..DesignGust::default() };
        let names: Vec<String> = g.check().iter().map(|e| e.to_string()).collect();
        assert!(names[0].contains("flight_profile_factor") && names[1].contains("wing_loading"), "{names:?}");
    }
}
