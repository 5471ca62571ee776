//! The models served by the one cdylib.

#![forbid(unsafe_code)]

pub mod feed_axis;
pub mod hydrostatic_guide;
pub mod servo_valve;
