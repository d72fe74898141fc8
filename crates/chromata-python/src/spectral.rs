//! Spectral data: wavelength grids and resampling, observers, illuminants, Planck, spectral CSV files (`chromata::spectral`).
//! Conversion only: arrays in, the GIL released, the core called, arrays out.

use crate::arrays::{input, output, to_py_err};
use crate::{detach, Out};
use chromata::spectral::illuminant as ill;
use chromata::spectral::interpolation::{Extrapolation, Interpolation, Resampler};
use chromata::spectral::planck;
use chromata::Observer;
use numpy::{PyArrayDyn, PyReadonlyArrayDyn};
use pyo3::prelude::*;

#[pyfunction]
fn validate_wavelengths(wavelengths: PyReadonlyArrayDyn<'_, f64>) -> PyResult<()> {
    let w = input(&wavelengths, None, "wavelengths")?;
    if w.shape().len() != 1 {
        return Err(pyo3::exceptions::PyValueError::new_err(format!(
            "wavelengths must be 1-D, got shape {:?}",
            w.shape()
        )));
    }
    chromata::spectral::interpolation::validate_wavelengths(w.data()).map_err(to_py_err)
}

/// The interpolation CIE 167 recommends for a grid ("Sprague", "Cubic" or "Linear").
/// The wavelengths start, start + step, …, end (end included), as the core's spectral grids.
#[pyfunction]
fn grid<'py>(py: Python<'py>, start: f64, end: f64, step: f64) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let w = chromata::spectral::interpolation::grid(start, end, step).map_err(to_py_err)?;
    let n = w.len();
    output(py, w, &[], Some(n))
}

#[pyfunction]
fn interpolation_for_grid(wavelengths: Vec<f64>) -> &'static str {
    Interpolation::for_grid(&wavelengths).name()
}

/// Stearns & Stearns' bandpass correction of every spectrum: the corrected values, the input's shape.
#[pyfunction]
fn bandpass_correction_stearns<'py>(
    py: Python<'py>,
    wavelengths: Vec<f64>,
    values: PyReadonlyArrayDyn<'py, f64>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let n = wavelengths.len();
    let v = input(&values, Some(n), "spectral values")?;
    let lead = v.lead().to_vec();
    let sd = crate::arrays::spectrum(wavelengths, v.data().to_vec(), lead.clone(), "linear")?;
    let out = crate::detach(py, || chromata::spectral::processing::bandpass_correction_stearns_1988(&sd))
        .map_err(to_py_err)?;
    output(py, out.into_parts().1, &lead, Some(n))
}

/// The spectral uniformity (r′)² of a batch of spectra, one value per wavelength.
#[pyfunction]
fn spectral_uniformity<'py>(
    py: Python<'py>,
    wavelengths: Vec<f64>,
    values: PyReadonlyArrayDyn<'py, f64>,
    second: bool,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let n = wavelengths.len();
    let v = input(&values, Some(n), "spectral values")?;
    let lead = v.lead().to_vec();
    let sd = crate::arrays::spectrum(wavelengths, v.data().to_vec(), lead, "linear")?;
    let out =
        crate::detach(py, || chromata::spectral::processing::spectral_uniformity(&sd, second)).map_err(to_py_err)?;
    output(py, out, &[], Some(n))
}

/// Spectra `(k, n)` on `wavelengths` at each of `targets` (any order): `(m, k)`.
#[pyfunction]
fn resample_points<'py>(
    py: Python<'py>,
    wavelengths: Vec<f64>,
    values: PyReadonlyArrayDyn<'py, f64>,
    targets: PyReadonlyArrayDyn<'py, f64>,
    interpolation: &str,
    extrapolation: &str,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let n = wavelengths.len();
    let v = input(&values, Some(n), "spectral values")?;
    let k = v.lead().iter().product::<usize>();
    let t = input(&targets, None, "targets")?;
    let method = Interpolation::from_name(interpolation).map_err(to_py_err)?;
    let ext = Extrapolation::from_name(extrapolation).map_err(to_py_err)?;
    let out = detach(py, || {
        chromata::spectral::interpolation::resample_points(&wavelengths, v.data(), t.data(), method, ext)
    })
    .map_err(to_py_err)?;
    output(py, out, t.shape(), Some(k))
}

/// Canonical method name, or ValueError listing the methods.
#[pyfunction]
fn interpolation_name(method: &str) -> PyResult<&'static str> {
    Ok(Interpolation::from_name(method).map_err(to_py_err)?.name())
}

#[pyfunction]
fn resample<'py>(
    py: Python<'py>,
    wavelengths: Vec<f64>,
    values: PyReadonlyArrayDyn<'py, f64>,
    target: Vec<f64>,
    method: &str,
    extrapolation: &str,
) -> Out<'py> {
    let method = Interpolation::from_name(method).map_err(to_py_err)?;
    let extrapolation = Extrapolation::from_name(extrapolation).map_err(to_py_err)?;
    let v = input(&values, Some(wavelengths.len()), "values")?;
    chromata::spectral::interpolation::validate_wavelengths(&target).map_err(to_py_err)?;
    let r = Resampler::new(&wavelengths, &target, method, extrapolation).map_err(to_py_err)?;
    let out = detach(py, || r.apply(v.data()));
    output(py, out, v.lead(), Some(target.len()))
}

#[pyfunction]
fn observer_names() -> Vec<&'static str> {
    Observer::NAMES.to_vec()
}

/// (canonical name, wavelengths, values (3, n)).
#[pyfunction]
fn observer<'py>(py: Python<'py>, name: &str) -> PyResult<(&'static str, Vec<f64>, Bound<'py, PyArrayDyn<f64>>)> {
    let o = Observer::from_name(name).map_err(to_py_err)?;
    let t = o.table();
    Ok((o.name(), t.wavelengths.clone(), output(py, t.values.clone(), &[3], Some(t.wavelengths.len()))?))
}

/// The canonical name of an observer (any spelling the core accepts), or ValueError.
#[pyfunction]
fn canonical_observer(name: &str) -> PyResult<&'static str> {
    Observer::from_name(name).map(Observer::name).map_err(to_py_err)
}

/// The canonical name of an illuminant (any spelling the core accepts), or ValueError.
#[pyfunction]
fn canonical_illuminant(name: &str) -> PyResult<&'static str> {
    ill::canonical_name(name).map_err(to_py_err)
}

#[pyfunction]
fn illuminant_names() -> Vec<&'static str> {
    ill::names()
}

/// (canonical name, wavelengths, values (n,), interpolation name).
/// A measured lamp (`chromata::spectral::light_sources`): (canonical name, wavelengths, values,
/// interpolation), resampled onto `wavelengths` (end values beyond its data) when given.
#[pyfunction]
#[pyo3(signature = (name, wavelengths=None))]
fn light_source<'py>(
    py: Python<'py>,
    name: &str,
    wavelengths: Option<Vec<f64>>,
) -> PyResult<(&'static str, Vec<f64>, Bound<'py, PyArrayDyn<f64>>, &'static str)> {
    use chromata::spectral::light_sources as ls;
    let canonical = ls::canonical_name(name).map_err(to_py_err)?;
    let mut s = ls::light_source(canonical).map_err(to_py_err)?;
    if let Some(w) = wavelengths {
        s = s.interpolate(&w, None, Extrapolation::Constant).map_err(to_py_err)?;
    }
    let n = s.wavelengths().len();
    Ok((canonical, s.wavelengths().to_vec(), output(py, s.values().to_vec(), &[], Some(n))?, s.interpolation().name()))
}

/// A set of cone fundamentals or RGB colour-matching functions
/// (`chromata::spectral::matching_functions`): (canonical name, "LMS" or "RGB", wavelengths,
/// values (3, n)).
#[pyfunction]
fn matching_functions<'py>(
    py: Python<'py>,
    name: &str,
) -> PyResult<(&'static str, &'static str, Vec<f64>, Bound<'py, PyArrayDyn<f64>>)> {
    use chromata::spectral::matching_functions as mf;
    let canonical = mf::canonical_name(name).map_err(to_py_err)?;
    let (t, kind) = mf::table(canonical).map_err(to_py_err)?;
    let n = t.wavelengths.len();
    let kind = if kind == mf::Kind::Lms { "LMS" } else { "RGB" };
    Ok((canonical, kind, t.wavelengths.clone(), output(py, t.values.clone(), &[3], Some(n))?))
}

/// The names of the cone fundamentals ("LMS") or of the RGB colour-matching functions ("RGB").
#[pyfunction]
fn matching_function_names(kind: &str) -> Vec<&'static str> {
    use chromata::spectral::matching_functions as mf;
    mf::names(if kind == "LMS" { mf::Kind::Lms } else { mf::Kind::Rgb })
}

#[pyfunction]
fn canonical_matching_functions(name: &str) -> PyResult<&'static str> {
    chromata::spectral::matching_functions::canonical_name(name).map_err(to_py_err)
}

/// The CIE daylight basis S0, S1, S2 (CIE 015:2018 Table 6): its wavelengths and `(3, n)` rows.
#[pyfunction]
fn daylight_basis<'py>(py: Python<'py>) -> PyResult<(Vec<f64>, Bound<'py, PyArrayDyn<f64>>)> {
    let t = chromata::spectral::data::daylight_basis();
    let n = t.wavelengths.len();
    let mut values = Vec::with_capacity(3 * n);
    for name in ["S0", "S1", "S2"] {
        values.extend_from_slice(t.column(name).ok_or_else(|| {
            pyo3::exceptions::PyRuntimeError::new_err(format!("the daylight basis has no {name} column"))
        })?);
    }
    Ok((t.wavelengths.clone(), output(py, values, &[3], Some(n))?))
}

#[pyfunction]
fn light_source_names() -> Vec<&'static str> {
    chromata::spectral::light_sources::names()
}

#[pyfunction]
fn canonical_light_source(name: &str) -> PyResult<&'static str> {
    chromata::spectral::light_sources::canonical_name(name).map_err(to_py_err)
}

#[pyfunction]
#[pyo3(signature = (name, wavelengths=None))]
fn illuminant<'py>(
    py: Python<'py>,
    name: &str,
    wavelengths: Option<Vec<f64>>,
) -> PyResult<(&'static str, Vec<f64>, Bound<'py, PyArrayDyn<f64>>, &'static str)> {
    let canonical = ill::canonical_name(name).map_err(to_py_err)?;
    let s = match wavelengths {
        Some(w) => ill::illuminant_on(canonical, &w),
        None => ill::illuminant(canonical),
    }
    .map_err(to_py_err)?;
    let n = s.wavelengths().len();
    Ok((canonical, s.wavelengths().to_vec(), output(py, s.values().to_vec(), &[], Some(n))?, s.interpolation().name()))
}

/// (wavelengths, values (..., n)) of CIE daylight at each CCT; NaN rows outside 4000–25000 K.
#[pyfunction]
#[pyo3(signature = (cct, wavelengths=None))]
fn daylight<'py>(
    py: Python<'py>,
    cct: PyReadonlyArrayDyn<'py, f64>,
    wavelengths: Option<Vec<f64>>,
) -> PyResult<(Vec<f64>, Bound<'py, PyArrayDyn<f64>>)> {
    let c = input(&cct, None, "cct")?;
    let s = detach(py, || ill::daylight(c.data(), wavelengths.as_deref())).map_err(to_py_err)?;
    let (wl, values) = s.into_parts();
    let n = wl.len();
    Ok((wl, output(py, values, c.shape(), Some(n))?))
}

/// (wavelengths, values (..., n)) of CIE daylight at each chromaticity `(..., 2)`, M1 and M2
/// rounded to three decimals when `round`.
#[pyfunction]
#[pyo3(signature = (xy, round, wavelengths=None))]
fn daylight_from_xy<'py>(
    py: Python<'py>,
    xy: PyReadonlyArrayDyn<'py, f64>,
    round: bool,
    wavelengths: Option<Vec<f64>>,
) -> PyResult<(Vec<f64>, Bound<'py, PyArrayDyn<f64>>)> {
    let c = input(&xy, Some(2), "xy")?;
    let xys: Vec<[f64; 2]> = c.data().chunks_exact(2).map(|p| [p[0], p[1]]).collect();
    let s = detach(py, || ill::daylight_from_xy(&xys, round, wavelengths.as_deref())).map_err(to_py_err)?;
    let (wl, values) = s.into_parts();
    let n = wl.len();
    let lead = &c.shape()[..c.shape().len() - 1];
    Ok((wl, output(py, values, lead, Some(n))?))
}

/// Planck radiance (W·sr⁻¹·m⁻²·nm⁻¹) for each temperature: `(..., n)`; `(c1, c2, n)` the
/// radiation constants and refractive index (CIE 015:2018's by default).
#[pyfunction]
#[pyo3(signature = (t, wavelengths, c1=planck::C1, c2=planck::C2, n=1.0))]
fn blackbody<'py>(
    py: Python<'py>,
    t: PyReadonlyArrayDyn<'py, f64>,
    wavelengths: Vec<f64>,
    c1: f64,
    c2: f64,
    n: f64,
) -> Out<'py> {
    chromata::spectral::interpolation::validate_wavelengths(&wavelengths).map_err(to_py_err)?;
    let k = planck::PlanckConstants::new(c1, c2, n).map_err(to_py_err)?;
    let temps = input(&t, None, "T")?;
    let out = detach(py, || planck::spectra(temps.data(), &wavelengths, &k)).map_err(to_py_err)?;
    output(py, out, temps.shape(), Some(wavelengths.len()))
}

/// Planck's law in colour-science's layout: radiance (W·sr⁻¹·m⁻³) of every wavelength in metres
/// (rows) at every temperature (columns), both raveled: `(len(wavelengths), len(T))`.
#[pyfunction]
fn planck_law<'py>(
    py: Python<'py>,
    wavelengths: PyReadonlyArrayDyn<'py, f64>,
    t: PyReadonlyArrayDyn<'py, f64>,
    c1: f64,
    c2: f64,
    n: f64,
) -> Out<'py> {
    let k = planck::PlanckConstants::new(c1, c2, n).map_err(to_py_err)?;
    let (w, temps) = (input(&wavelengths, None, "wavelength")?, input(&t, None, "temperature")?);
    let out = detach(py, || planck::radiance_table(w.data(), temps.data(), &k)).map_err(to_py_err)?;
    output(py, out, &[w.data().len()], Some(temps.data().len()))
}

/// The Rayleigh–Jeans law in the same layout as `planck_law`.
#[pyfunction]
fn rayleigh_jeans_law<'py>(
    py: Python<'py>,
    wavelengths: PyReadonlyArrayDyn<'py, f64>,
    t: PyReadonlyArrayDyn<'py, f64>,
) -> Out<'py> {
    let (w, temps) = (input(&wavelengths, None, "wavelength")?, input(&t, None, "temperature")?);
    let out = detach(py, || planck::rayleigh_jeans_table(w.data(), temps.data())).map_err(to_py_err)?;
    output(py, out, &[w.data().len()], Some(temps.data().len()))
}

/// (names, wavelengths, values (k, n)) from a spectral CSV file.
#[pyfunction]
fn read_spectral_csv<'py>(
    py: Python<'py>,
    path: std::path::PathBuf,
) -> PyResult<(Vec<String>, Vec<f64>, Bound<'py, PyArrayDyn<f64>>)> {
    let t = detach(py, || chromata::spectral::csv::read(&path)).map_err(to_py_err)?;
    let (k, n) = (t.names.len(), t.wavelengths.len());
    Ok((t.names, t.wavelengths, output(py, t.values, &[k], Some(n))?))
}

#[pyfunction]
fn write_spectral_csv(
    py: Python<'_>,
    path: std::path::PathBuf,
    names: Vec<String>,
    wavelengths: Vec<f64>,
    values: PyReadonlyArrayDyn<'_, f64>,
    overwrite: bool,
) -> PyResult<()> {
    let v = input(&values, Some(wavelengths.len()), "values")?;
    let table = chromata::spectral::csv::SpectralTable { names, wavelengths, values: v.data().to_vec() };
    detach(py, || {
        chromata::spectral::csv::write_atomic(&path, chromata::spectral::csv::format(&table).as_bytes(), overwrite)
    })
    .map_err(to_py_err)
}

/// Adds this domain's functions and classes to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(validate_wavelengths, m)?)?;
    m.add_function(wrap_pyfunction!(interpolation_for_grid, m)?)?;
    m.add_function(wrap_pyfunction!(grid, m)?)?;
    m.add_function(wrap_pyfunction!(light_source, m)?)?;
    m.add_function(wrap_pyfunction!(resample_points, m)?)?;
    m.add_function(wrap_pyfunction!(light_source_names, m)?)?;
    m.add_function(wrap_pyfunction!(daylight_basis, m)?)?;
    m.add_function(wrap_pyfunction!(matching_functions, m)?)?;
    m.add_function(wrap_pyfunction!(matching_function_names, m)?)?;
    m.add_function(wrap_pyfunction!(canonical_matching_functions, m)?)?;
    m.add_function(wrap_pyfunction!(canonical_light_source, m)?)?;
    m.add_function(wrap_pyfunction!(bandpass_correction_stearns, m)?)?;
    m.add_function(wrap_pyfunction!(spectral_uniformity, m)?)?;
    m.add_function(wrap_pyfunction!(interpolation_name, m)?)?;
    m.add_function(wrap_pyfunction!(resample, m)?)?;
    m.add_function(wrap_pyfunction!(observer_names, m)?)?;
    m.add_function(wrap_pyfunction!(observer, m)?)?;
    m.add_function(wrap_pyfunction!(canonical_observer, m)?)?;
    m.add_function(wrap_pyfunction!(canonical_illuminant, m)?)?;
    m.add_function(wrap_pyfunction!(illuminant_names, m)?)?;
    m.add_function(wrap_pyfunction!(illuminant, m)?)?;
    m.add_function(wrap_pyfunction!(daylight, m)?)?;
    m.add_function(wrap_pyfunction!(daylight_from_xy, m)?)?;
    m.add_function(wrap_pyfunction!(blackbody, m)?)?;
    m.add_function(wrap_pyfunction!(planck_law, m)?)?;
    m.add_function(wrap_pyfunction!(rayleigh_jeans_law, m)?)?;
    m.add_function(wrap_pyfunction!(read_spectral_csv, m)?)?;
    m.add_function(wrap_pyfunction!(write_spectral_csv, m)?)?;
    Ok(())
}
