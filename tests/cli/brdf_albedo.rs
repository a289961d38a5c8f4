//! Hostile input: brdf_albedo.

#[allow(unused_imports)]
use super::*;
