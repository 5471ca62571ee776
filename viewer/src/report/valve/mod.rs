//! The servo valve's test report, after ISO 10770-1: the static tests
//! (`steady.rs`), then the dynamic ones and the paper comparison
//! (`dynamic.rs`), on the test conditions both share (`conditions.rs`).

mod conditions;
mod dynamic;
mod steady;

use crate::report::bench::Bench;
use crate::report::page::Page;

#[cfg(test)]
pub use conditions::{I_RATED, MA};
#[cfg(test)]
pub use steady::flow_curve;

pub fn report(b: &mut Bench, page: &mut Page) -> Result<(), String> {
    steady::report(b, page)?;
    dynamic::report(b, page)
}
