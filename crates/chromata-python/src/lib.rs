//! Python bindings for chromata (`chromata._core`): convert arrays, release the GIL, call the
//! core. No colour science lives here; the public API and its documentation are in
//! `python/chromata/`.

mod adaptation;
mod arrays;
mod camera;
mod colorimetry;
mod image;
mod quality;
mod rgb;
mod spectral;
mod temperature;
mod upsampling;

use numpy::PyArrayDyn;
use pyo3::prelude::*;

type Out<'py> = PyResult<Bound<'py, PyArrayDyn<f64>>>;

/// Releases the GIL and runs `f`; the core decides, by the size of the work, whether it runs
/// on chromata's (fork-safe) thread pool or on this thread.
fn detach<T: Send, F: FnOnce() -> T + Send>(py: Python<'_>, f: F) -> T {
    py.detach(f)
}

/// Sets how many threads chromata's kernels use (0: one per core).
#[pyfunction]
fn set_num_threads(n: usize) -> PyResult<()> {
    chromata::parallel::set_num_threads(n).map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))
}

/// The number of threads chromata's kernels use.
#[pyfunction]
fn get_num_threads() -> usize {
    chromata::parallel::num_threads()
}

/// Sets the largest image, in decoded bytes, that the readers accept (every format).
#[pyfunction]
fn set_max_decoded_bytes(n: u64) {
    chromata::image::set_max_decoded_bytes(n)
}

/// The largest image, in decoded bytes, that the readers accept (default 2 GiB).
#[pyfunction]
fn get_max_decoded_bytes() -> u64 {
    chromata::image::max_decoded_bytes()
}

/// The names of `known` closest to `name` (the core's rule: edit distance on canonical forms,
/// else a name that starts or ends with it), closest first, at most three.
#[pyfunction]
fn suggest_names(name: &str, known: Vec<String>) -> Vec<String> {
    let known: Vec<&str> = known.iter().map(String::as_str).collect();
    chromata::names::suggest(name, &known)
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(set_num_threads, m)?)?;
    m.add_function(wrap_pyfunction!(set_max_decoded_bytes, m)?)?;
    m.add_function(wrap_pyfunction!(get_max_decoded_bytes, m)?)?;
    m.add_function(wrap_pyfunction!(get_num_threads, m)?)?;
    m.add_function(wrap_pyfunction!(suggest_names, m)?)?;
    colorimetry::register(m)?;
    spectral::register(m)?;
    temperature::register(m)?;
    rgb::register(m)?;
    adaptation::register(m)?;
    image::register(m)?;
    upsampling::register(m)?;
    quality::register(m)?;
    camera::register(m)?;
    Ok(())
}
