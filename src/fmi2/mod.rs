//! The FMI 2.0 C ABI — with `fmi3/`, the only `unsafe` code of the crate.
//!
//! Raw C arguments are checked and converted once here, then handed to the
//! safe [`crate::simulation::Simulation`] through [`crate::registry::Slave`].
//! Every entry point catches panics, so none crosses `extern "C"`; every
//! `unsafe` block says why it is sound (`SAFETY:`, enforced by clippy).
//!
//! - `call.rs`: handle lookup, the call wrapper, argument conversion
//! - `state_table.rs`: the spec's table of allowed calls per state
//! - `lifecycle.rs`, `get_set.rs`, `fmu_state.rs`, `cosim.rs`,
//!   `model_exchange.rs`: the exports
//! - `instance.rs`: one instance (callbacks, logging, recording)
//! - `live.rs`: the registry of live instance and state handles

#![allow(non_camel_case_types, non_snake_case, clippy::missing_safety_doc)]
#![allow(unsafe_code)]
#![deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]

pub(crate) mod call;
mod cosim;
pub(crate) mod fmu_state;
pub(crate) mod get_set;
pub(crate) mod instance;
pub(crate) mod lifecycle;
pub(crate) mod live;
pub mod local;
pub(crate) mod model_exchange;
mod signatures;
pub mod state_table;
#[cfg(test)]
mod state_table_tests;
#[cfg(test)]
mod thread_tests;
pub mod types;

pub use cosim::*;
pub use fmu_state::*;
pub use get_set::*;
pub use lifecycle::*;
pub use model_exchange::*;

/// All exports, for the in-crate hosts (`local.rs`, `signatures.rs`, tests).
mod exports {
    pub use super::cosim::*;
    pub use super::fmu_state::*;
    pub use super::get_set::*;
    pub use super::lifecycle::*;
    pub use super::model_exchange::*;
}
