//! The models served by the one cdylib.

pub mod hydrostatic_guide;
pub mod servo_valve;
