//! Radiometric and photometric quantities as types, so that only physically
//! meaningful arithmetic compiles.
//!
//! Each quantity wraps an `f64` in its SI unit. The same kind adds and
//! subtracts; any scales by a plain number; and the products and quotients
//! that make physical sense are defined:
//!
//! | expression | gives |
//! |---|---|
//! | `RadiantFlux / Area`, `Irradiance * Area` | `Irradiance`, `RadiantFlux` |
//! | `RadiantFlux / SolidAngle`, `RadiantIntensity * SolidAngle` | `RadiantIntensity`, `RadiantFlux` |
//! | `RadiantIntensity / Area` | `Radiance` (intensity per projected area) |
//! | `Radiance * SolidAngle` | `Irradiance` (over a *projected* solid angle) |
//! | `RadiantIntensity / SquaredDistance` | `Irradiance` (inverse-square law, normal incidence) |
//!
//! and the same for the photometric kinds (lumen, lux, candela, nit). An
//! irradiance cannot be added to a flux:
//!
//! ```compile_fail
//! use tristimulus::radiometry::units::{Irradiance, RadiantFlux};
//! let _ = RadiantFlux::new(1.0) + Irradiance::new(1.0);
//! ```
//!
//! ```
//! use tristimulus::radiometry::units::{Area, RadiantFlux};
//! let e = RadiantFlux::new(10.0) / Area::new(2.0);   // 5 W/m²
//! assert_eq!(e.value(), 5.0);
//! ```
//!
//! Radiant exitance and radiosity have irradiance's unit and type
//! ([`RadiantExitance`] and [`Radiosity`] are aliases): they differ in
//! direction (leaving, not arriving), which the type does not carry.
//! Spectral quantities (per nm) are the same types over a spectrum's values.

use std::ops::{Add, Div, Mul, Neg, Sub};

macro_rules! quantity {
    ($(#[$doc:meta])* $name:ident, $unit:expr) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq, PartialOrd, Default)]
        #[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
        pub struct $name(f64);

        impl $name {
            /// The unit, as printed.
            pub const UNIT: &'static str = $unit;

            /// The quantity of `value` in the unit.
            pub const fn new(value: f64) -> Self {
                $name(value)
            }

            /// The value in the unit.
            pub const fn value(self) -> f64 {
                self.0
            }
        }

        impl Add for $name {
            type Output = $name;
            fn add(self, o: $name) -> $name {
                $name(self.0 + o.0)
            }
        }

        impl Sub for $name {
            type Output = $name;
            fn sub(self, o: $name) -> $name {
                $name(self.0 - o.0)
            }
        }

        impl Neg for $name {
            type Output = $name;
            fn neg(self) -> $name {
                $name(-self.0)
            }
        }

        impl Mul<f64> for $name {
            type Output = $name;
            fn mul(self, k: f64) -> $name {
                $name(self.0 * k)
            }
        }

        impl Mul<$name> for f64 {
            type Output = $name;
            fn mul(self, q: $name) -> $name {
                $name(self * q.0)
            }
        }

        impl Div<f64> for $name {
            type Output = $name;
            fn div(self, k: f64) -> $name {
                $name(self.0 / k)
            }
        }

        /// The ratio of two quantities of one kind is a plain number.
        impl Div for $name {
            type Output = f64;
            fn div(self, o: $name) -> f64 {
                self.0 / o.0
            }
        }

        impl std::fmt::Display for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                write!(f, "{} {}", self.0, $unit)
            }
        }
    };
}

macro_rules! product {
    ($a:ident * $b:ident = $c:ident) => {
        impl Mul<$b> for $a {
            type Output = $c;
            fn mul(self, o: $b) -> $c {
                $c(self.0 * o.0)
            }
        }
        impl Mul<$a> for $b {
            type Output = $c;
            fn mul(self, o: $a) -> $c {
                $c(self.0 * o.0)
            }
        }
        impl Div<$b> for $c {
            type Output = $a;
            fn div(self, o: $b) -> $a {
                $a(self.0 / o.0)
            }
        }
        impl Div<$a> for $c {
            type Output = $b;
            fn div(self, o: $a) -> $b {
                $b(self.0 / o.0)
            }
        }
    };
}

quantity!(
    /// Area, m².
    Area,
    "m²"
);
quantity!(
    /// Solid angle, sr (or projected solid angle).
    SolidAngle,
    "sr"
);
quantity!(
    /// A squared distance, m² along a line of sight (for the inverse-square
    /// law; kept apart from [`Area`] so an intensity over a surface area is
    /// not mistaken for it).
    SquaredDistance,
    "m² (distance²)"
);
quantity!(
    /// Radiant flux Φ, W.
    RadiantFlux,
    "W"
);
quantity!(
    /// Irradiance E (arriving), radiant exitance M or radiosity J (leaving), W/m².
    Irradiance,
    "W/m²"
);
quantity!(
    /// Radiant intensity I, W/sr.
    RadiantIntensity,
    "W/sr"
);
quantity!(
    /// Radiance L, W/(m²·sr).
    Radiance,
    "W/(m²·sr)"
);
quantity!(
    /// Luminous flux, lm.
    LuminousFlux,
    "lm"
);
quantity!(
    /// Illuminance, lx = lm/m².
    Illuminance,
    "lx"
);
quantity!(
    /// Luminous intensity, cd = lm/sr.
    LuminousIntensity,
    "cd"
);
quantity!(
    /// Luminance, cd/m² (nit).
    Luminance,
    "cd/m²"
);

/// Radiant exitance M: irradiance's unit, leaving a surface.
pub type RadiantExitance = Irradiance;
/// Radiosity J (emitted plus reflected exitance): irradiance's unit.
pub type Radiosity = Irradiance;

product!(Irradiance * Area = RadiantFlux);
product!(RadiantIntensity * SolidAngle = RadiantFlux);
product!(Radiance * SolidAngle = Irradiance);
product!(Radiance * Area = RadiantIntensity);
product!(Irradiance * SquaredDistance = RadiantIntensity);
product!(Illuminance * Area = LuminousFlux);
product!(LuminousIntensity * SolidAngle = LuminousFlux);
product!(Luminance * SolidAngle = Illuminance);
product!(Luminance * Area = LuminousIntensity);
product!(Illuminance * SquaredDistance = LuminousIntensity);

impl SquaredDistance {
    /// The square of a distance `d` in metres.
    pub fn of(d: f64) -> SquaredDistance {
        SquaredDistance(d * d)
    }
}

/// K_m, the maximum luminous efficacy of photopic vision, 683 lm/W
/// (CIE S 017 / the SI definition of the candela at 540 THz).
pub const K_M_LM_PER_W: f64 = 683.0;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantities_combine_as_their_units() {
        let flux = RadiantFlux::new(100.0);
        let e = flux / Area::new(4.0);
        assert_eq!(e, Irradiance::new(25.0));
        assert_eq!(e * Area::new(4.0), flux);
        let i = flux / SolidAngle::new(4.0 * std::f64::consts::PI);
        // Inverse-square law: 1 W/sr at 2 m is 0.25 W/m².
        let e2 = RadiantIntensity::new(1.0) / SquaredDistance::of(2.0);
        assert_eq!(e2, Irradiance::new(0.25));
        assert!((i.value() - 7.957747154594767).abs() < 1e-15);
        assert_eq!(Illuminance::new(3.0) / Illuminance::new(1.5), 2.0);
        assert_eq!(format!("{}", Luminance::new(100.0)), "100 cd/m²");
    }
}
