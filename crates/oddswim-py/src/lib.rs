//! oddswim._core: a thin PyO3 layer over oddswim-core. It converts arrays and errors, and holds
//! no mathematics. One file per concept, as in the Python package: `swimmer` (the Swimmer
//! class), `simulate`, `structure`, `cost`, `steer`, `certify` and `synthesis`; `args` and `errors` are the
//! conversions all of them share.

// Signatures return tuples of arrays, which is what the Python side unpacks.
#![allow(clippy::type_complexity)]

mod args;
mod certify;
mod connection;
mod cost;
mod errors;
mod simulate;
mod steer;
mod structure;
mod swimmer;
mod synthesis;

use pyo3::prelude::*;

/// Run the Rust command line with these arguments (program name first); returns the exit status.
#[pyfunction]
fn cli_main(py: Python<'_>, args: Vec<String>) -> i32 {
    py.detach(move || oddswim_cli::run_from(args))
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    oddswim_core::cancel::configure_pool();
    m.add_function(wrap_pyfunction!(cli_main, m)?)?;
    swimmer::register(m)?;
    simulate::register(m)?;
    structure::register(m)?;
    cost::register(m)?;
    connection::register(m)?;
    steer::register(m)?;
    certify::register(m)?;
    synthesis::register(m)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
