//! The FMI 3.0 C ABI (Co-Simulation and Model Exchange), exported by the
//! same binary as FMI 2.0 and built on the same instance, registry, call
//! wrapper and state table (`crate::fmi2`): an FMI 3.0 function is checked
//! against the row of its FMI 2.0 counterpart (`state_table::row`).
//! Every `unsafe` block says why it is sound (`SAFETY:`, enforced by clippy).
//!
//! - `lifecycle.rs`: version, instantiation, initialization, terminate, reset
//! - `values.rs`: the getters and setters of every FMI 3.0 type
//! - `fmu_state.rs`, `cosim.rs`, `model_exchange.rs`: as in FMI 2.0
//! - `derivatives.rs`: directional and adjoint derivatives (exact)
//! - `unsupported.rs`: clocks, configuration mode, per-element dependencies (refused)

#![allow(non_camel_case_types, non_snake_case, clippy::missing_safety_doc)]
#![allow(unsafe_code)]
#![allow(clippy::too_many_arguments)]
#![deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]

mod cosim;
mod derivatives;
mod fmu_state;
mod lifecycle;
mod model_exchange;
pub mod types;
mod unsupported;
mod values;

pub use cosim::*;
pub use derivatives::*;
pub use fmu_state::*;
pub use lifecycle::*;
pub use model_exchange::*;
pub use unsupported::*;
pub use values::*;
