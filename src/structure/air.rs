//! The air of a dimensional analysis and the SI reference that turns dimensionless
//! results into physical ones (docs/method.md §2, physical units).
//!
//! The air is a density or an ISA altitude ([`crate::structure::atmosphere`]); it sets
//! the mass ratio μ̃ = m/(πρb²) of a structure in SI units and, with the semichord b and
//! the torsion frequency ω_θ of [`Scales`], the speed scale bω_θ:
//!
//! * true airspeed TAS = U·bω_θ (U the dimensionless speed);
//! * equivalent airspeed EAS = TAS·√(ρ/ρ₀), ρ₀ = 1.225 kg/m³ (the speed at sea level with
//!   the same dynamic pressure: the one design speeds such as V_D are given in);
//! * knots: 1 kn = 1852/3600 m/s; Mach = TAS/a where the altitude gives a;
//! * frequency f = ω·ω_θ/(2π) Hz.

use serde::{Deserialize, Serialize};

use crate::error::{short, Error, Result};
use crate::structure::atmosphere::{isa, Atmosphere, RHO0};
use crate::structure::dimensional::{Dimensional, Scales};

/// Metres a second in a knot (exact).
pub const KNOT: f64 = 1852.0 / 3600.0;

/// The air: an ISA altitude or a density.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Air {
    /// Geometric altitude in the 1976 standard atmosphere, m (0 … 20 000).
    Altitude(f64),
    /// Density, kg/m³.
    Density(f64),
}

/// The largest density accepted, kg/m³ (water's is 1000: a hydrofoil is in range).
pub const MAX_DENSITY: f64 = 10_000.0;

impl Air {
    /// The air from the CLI's or the JS API's two optional fields: `altitude_km` (km)
    /// or `density` (kg/m³), not both.
    pub fn from_fields(altitude_km: Option<f64>, density: Option<f64>) -> Result<Option<Air>> {
        match (altitude_km, density) {
            (Some(_), Some(_)) => Err(Error::invalid(
                "density",
                "given with an altitude",
                "either an altitude (the standard atmosphere's density) or a density, not both",
            )),
            (Some(km), None) => {
                // 1000·km would turn NaN into NaN and a typo in metres into 3e6 m: the
                // range check of `isa` names both in km.
                let air = Air::Altitude(1000.0 * km);
                air.atmosphere()?;
                Ok(Some(air))
            }
            (None, Some(rho)) => {
                if !(rho.is_finite() && rho > 0.0 && rho <= MAX_DENSITY) {
                    return Err(Error::invalid("density", short(rho), "a finite density in (0, 10000] kg/m³"));
                }
                Ok(Some(Air::Density(rho)))
            }
            (None, None) => Ok(None),
        }
    }

    /// The standard atmosphere at the altitude (`None` for a given density).
    pub fn atmosphere(&self) -> Result<Option<Atmosphere>> {
        match self {
            Air::Altitude(z) => isa(*z).map(Some),
            Air::Density(_) => Ok(None),
        }
    }

    /// ρ, kg/m³.
    pub fn density(&self) -> Result<f64> {
        match self {
            Air::Altitude(z) => Ok(isa(*z)?.density),
            Air::Density(rho) => Ok(*rho),
        }
    }
}

/// A structure file's text read with its `density` set by `air` (the file may then
/// leave it out; a density in the file gives way to the air asked for, as every flag
/// overrides the file), and the atmosphere of an altitude.
pub fn structure_in_air(text: &str, air: Option<Air>) -> Result<(Dimensional, Option<Atmosphere>)> {
    let Some(air) = air else { return Ok((Dimensional::from_json(text)?, None)) };
    let mut value: serde_json::Value =
        serde_json::from_str(crate::config::strip_bom(text)).map_err(|e| Error::Parse { message: e.to_string() })?;
    if let Some(map) = value.as_object_mut() {
        map.insert("density".into(), serde_json::json!(air.density()?));
    }
    Ok((Dimensional::from_json(&value.to_string())?, air.atmosphere()?))
}

/// A configuration file's text split into the configuration and, where it has a
/// `structure` key (an object in the `--structure` file's form), that structure's text:
/// one file for a whole case in SI units (docs/usage.md, "One file for a case").
pub fn split_structure(text: &str) -> Result<(String, Option<String>)> {
    let mut value: serde_json::Value = match serde_json::from_str(crate::config::strip_bom(text)) {
        Ok(v) => v,
        // Not JSON: the configuration's reader names the fault.
        Err(_) => return Ok((text.to_string(), None)),
    };
    let Some(map) = value.as_object_mut() else { return Ok((text.to_string(), None)) };
    match map.remove("structure") {
        None => Ok((text.to_string(), None)),
        Some(s @ serde_json::Value::Object(_)) => Ok((value.to_string(), Some(s.to_string()))),
        Some(_) => Err(Error::invalid("structure", "not an object", "an object in the --structure file's form")),
    }
}

/// What turns dimensionless results into SI ones.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SiReference {
    /// Semichord b, m.
    pub semichord: f64,
    /// First uncoupled torsion frequency ω_θ, rad/s.
    pub omega_theta: f64,
    /// Air density ρ, kg/m³.
    pub density: f64,
    /// The standard atmosphere, when the density is an altitude's.
    #[serde(default)]
    pub atmosphere: Option<Atmosphere>,
}

/// A speed in the units of flight.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SiSpeed {
    /// True airspeed, m/s.
    pub tas: f64,
    /// Equivalent airspeed, m/s.
    pub eas: f64,
    /// True airspeed, knots.
    pub tas_knots: f64,
    /// Equivalent airspeed, knots.
    pub eas_knots: f64,
    /// TAS over the speed of sound, with an altitude (the model is incompressible: a
    /// Mach number above ~0.3 says the result is outside its validity).
    pub mach: Option<f64>,
}

impl SiReference {
    /// The reference of a structure's scales in the air of density `density`.
    pub fn new(scales: &Scales, density: f64, atmosphere: Option<Atmosphere>) -> Self {
        SiReference { semichord: scales.semichord, omega_theta: scales.omega_theta, density, atmosphere }
    }

    /// Checks the fields (the JS API takes a reference from the page).
    pub fn validate(&self) -> Result<()> {
        for (name, v) in [
            ("reference.semichord", self.semichord),
            ("reference.omega_theta", self.omega_theta),
            ("reference.density", self.density),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::invalid(name, short(v), "a finite number > 0"));
            }
        }
        Ok(())
    }

    /// The speed scale bω_θ, m/s.
    pub fn speed_scale(&self) -> f64 {
        self.semichord * self.omega_theta
    }

    /// The dimensionless speed `u` (in bω_θ) in m/s and knots, TAS and EAS.
    pub fn speed(&self, u: f64) -> SiSpeed {
        let tas = u * self.speed_scale();
        let eas = tas * (self.density / RHO0).sqrt();
        SiSpeed {
            tas,
            eas,
            tas_knots: tas / KNOT,
            eas_knots: eas / KNOT,
            mach: self.atmosphere.map(|a| tas / a.speed_of_sound),
        }
    }

    /// The dimensionless speed of an equivalent airspeed `eas` (m/s).
    pub fn from_eas(&self, eas: f64) -> f64 {
        eas / (self.density / RHO0).sqrt() / self.speed_scale()
    }

    /// The dimensionless frequency `w` (in ω_θ) in Hz.
    pub fn hertz(&self, w: f64) -> f64 {
        w * self.omega_theta / (2.0 * std::f64::consts::PI)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reference(density: f64) -> SiReference {
        SiReference { semichord: 0.5, omega_theta: 40.0, density, atmosphere: None }
    }

    #[test]
    fn eas_is_tas_at_sea_level_and_scales_with_the_root_of_the_density_ratio() {
        // U = 2 bω_θ = 40 m/s: at ρ₀ EAS = TAS; at ρ₀/4 EAS = TAS/2 (the same q∞ at sea
        // level). Exact in binary but for the square root: 1e-15.
        let s = reference(RHO0).speed(2.0);
        assert_eq!(s.tas, 40.0);
        assert!((s.eas - 40.0).abs() < 1e-13);
        let q = reference(0.25 * RHO0).speed(2.0);
        assert!((q.eas - 20.0).abs() < 1e-13);
        assert!((0.5 * 0.25 * RHO0 * q.tas * q.tas - 0.5 * RHO0 * q.eas * q.eas).abs() < 1e-9);
        // 1 kn = 0.514444 m/s: 40 m/s = 77.754 kn.
        assert!((s.tas_knots - 40.0 * 3600.0 / 1852.0).abs() < 1e-12 && (s.tas_knots - 77.754).abs() < 5e-4);
        assert!((reference(0.25 * RHO0).from_eas(q.eas) - 2.0).abs() < 1e-13);
        // ω = 1 ω_θ = 40 rad/s = 6.366 Hz.
        assert!((reference(RHO0).hertz(1.0) - 40.0 / (2.0 * std::f64::consts::PI)).abs() < 1e-15);
    }

    #[test]
    fn the_air_is_an_altitude_or_a_density_never_both() {
        assert_eq!(Air::from_fields(None, None).unwrap(), None);
        let alt = Air::from_fields(Some(11.0), None).unwrap().unwrap();
        assert!((alt.density().unwrap() - 0.364_80).abs() < 1e-5);
        assert_eq!(Air::from_fields(None, Some(1.0)).unwrap(), Some(Air::Density(1.0)));
        assert_eq!(Air::from_fields(Some(1.0), Some(1.0)).unwrap_err().parameter(), Some("density"));
        for km in [-0.5, 20.5, 3000.0, f64::NAN] {
            let e = Air::from_fields(Some(km), None).unwrap_err();
            assert_eq!(e.parameter(), Some("altitude"), "{km}");
        }
        for rho in [0.0, -1.0, f64::INFINITY, 1e5] {
            assert_eq!(Air::from_fields(None, Some(rho)).unwrap_err().parameter(), Some("density"), "{rho}");
        }
    }
}
