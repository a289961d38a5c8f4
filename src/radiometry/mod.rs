//! Radiometric and photometric quantities with their units in the types
//! ([`units`]), solid angles and the closed-form irradiances of simple
//! sources ([`solid_angle`]).
//!
//! Hemisphere integration and BRDFs build on these (the rest of the
//! radiometry issue).

pub mod solid_angle;
pub mod units;
