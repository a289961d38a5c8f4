//! Colour differences. So far CIEDE2000 ([`ciede2000`]); ΔE 1976, 1994 and
//! CMC follow.

pub mod ciede2000;
