//! Hostile input: streams.

#[allow(unused_imports)]
use super::*;
