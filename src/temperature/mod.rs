//! Correlated colour temperature and Duv, one file per published method.
//!
//! - [`planck`]: the Planckian locus and the nearest point of it — the
//!   "true" CCT that the approximate methods are measured against;
//! - [`ohno2013`]: Ohno (2013), as colour-science computes it, and refined
//!   to the true CCT;
//! - [`robertson1968`], [`mccamy1992`], [`hernandez1999`], [`kang2002`],
//!   [`krystek1985`], [`cie_d`]: the others colour-science offers.
//!
//! CCT is in kelvin; Duv is the signed distance in CIE 1960 (u, v) from the
//! Planckian locus, positive above it (towards green), as Ohno (2013)
//! defines it.

pub mod cie_d;
mod formulas;
pub mod hernandez1999;
pub mod kang2002;
pub mod krystek1985;
pub mod mccamy1992;
pub mod ohno2013;
pub mod planck;
pub mod robertson1968;

pub use formulas::MAX_ABS_DUV;
pub use planck::PlanckianLocus;
