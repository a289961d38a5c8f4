//! Hostile input: render_limits.

#[allow(unused_imports)]
use super::*;
