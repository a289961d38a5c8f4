//! Colour models built on the XYZ types. So far: CIE 1976 L*a*b*
//! ([`lab`]); the RGB spaces, LCh, Luv, u′v′, CMY(K), YIQ, YCbCr, HSV and
//! HSL follow.

pub mod lab;
