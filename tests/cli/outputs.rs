//! Hostile input: outputs.

#[allow(unused_imports)]
use super::*;
