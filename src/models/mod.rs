//! The models served by the one cdylib.

pub mod servo_valve;
