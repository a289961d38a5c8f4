//! Hostile input: domains.

#[allow(unused_imports)]
use super::*;
