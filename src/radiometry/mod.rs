//! Radiometric and photometric quantities with their units in the types
//! ([`units`]), solid angles and the closed-form irradiances of simple
//! sources ([`solid_angle`]), and integrals over the hemisphere with error
//! estimates ([`hemisphere`]).
//!
//! BRDFs build on these (the rest of the radiometry issue).

pub mod hemisphere;
pub mod solid_angle;
pub mod units;
