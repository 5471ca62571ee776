//! The FMI 2.0 C ABI — the only `unsafe` code of the crate.
//!
//! Raw C arguments are checked and converted once here, then handed to the
//! safe [`crate::simulation::Simulation`] through [`crate::registry::Slave`].
//! Every entry point catches panics, so none crosses `extern "C"`.

#![allow(non_camel_case_types, non_snake_case, clippy::missing_safety_doc)]
#![allow(unsafe_code)]

mod exports;
mod instance;
mod live;
pub mod local;
mod signatures;
pub mod types;

pub use exports::*;
