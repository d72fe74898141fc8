//! Colorimetry: chromaticity coordinates, CIELAB and ΔE, tristimulus integration (`chromata::colorimetry`).
//! Conversion only: arrays in, the GIL released, the core called, arrays out.

use crate::arrays::{input, output, to_py_err};
use crate::{detach, Out};
use chromata::colorimetry::lab::DeltaE;
use chromata::colorimetry::{chromaticity as chroma, lab};
use chromata::colorimetry::{Scale, SpectralShape, TristimulusWeights};
use chromata::parallel::{map_row_pairs, map_rows};
use chromata::spectral::illuminant as ill;
use chromata::spectral::interpolation::Interpolation;
use chromata::{Observer, Spectrum};
use numpy::PyReadonlyArrayDyn;
use pyo3::prelude::*;

/// Defines a binding for a pointwise conversion of `(..., N)` arrays to `(..., M)` arrays.
macro_rules! pointwise {
    ($name:ident, $label:literal, $n:literal, $m:literal, $f:path) => {
        #[pyfunction]
        fn $name<'py>(py: Python<'py>, a: PyReadonlyArrayDyn<'py, f64>) -> Out<'py> {
            let a = input(&a, Some($n), $label)?;
            let out = detach(py, || map_rows::<$n, $m, _>(a.data(), $f));
            output(py, out, a.lead(), Some($m))
        }
    };
}

pointwise!(xyz_to_xy, "XYZ", 3, 2, chroma::xyz_to_xy);
pointwise!(xyz_to_xyy, "XYZ", 3, 3, chroma::xyz_to_xyy);
pointwise!(xyy_to_xyz, "xyY", 3, 3, chroma::xyy_to_xyz);
pointwise!(xy_to_xyz, "xy", 2, 3, chroma::xy_to_xyz);
pointwise!(xy_to_uv, "xy", 2, 2, chroma::xy_to_uv);
pointwise!(uv_to_xy, "uv", 2, 2, chroma::uv_to_xy);
pointwise!(xyz_to_uv, "XYZ", 3, 2, chroma::xyz_to_uv);
pointwise!(xy_to_upvp, "xy", 2, 2, chroma::xy_to_upvp);
pointwise!(upvp_to_xy, "u'v'", 2, 2, chroma::upvp_to_xy);
pointwise!(xyz_to_upvp, "XYZ", 3, 2, chroma::xyz_to_upvp);

fn white3(white: [f64; 3]) -> PyResult<[f64; 3]> {
    if white.iter().all(|v| v.is_finite() && *v > 0.0) {
        Ok(white)
    } else {
        Err(pyo3::exceptions::PyValueError::new_err(format!(
            "the reference white must be three finite positive XYZ values, got {white:?}"
        )))
    }
}

#[pyfunction]
fn xyz_to_lab<'py>(py: Python<'py>, xyz: PyReadonlyArrayDyn<'py, f64>, white: [f64; 3]) -> Out<'py> {
    let white = white3(white)?;
    let a = input(&xyz, Some(3), "XYZ")?;
    let out = detach(py, || map_rows::<3, 3, _>(a.data(), |v| lab::xyz_to_lab(v, white)));
    output(py, out, a.lead(), Some(3))
}

#[pyfunction]
fn lab_to_xyz<'py>(py: Python<'py>, lab_: PyReadonlyArrayDyn<'py, f64>, white: [f64; 3]) -> Out<'py> {
    let white = white3(white)?;
    let a = input(&lab_, Some(3), "Lab")?;
    let out = detach(py, || map_rows::<3, 3, _>(a.data(), |v| lab::lab_to_xyz(v, white)));
    output(py, out, a.lead(), Some(3))
}

/// ΔE between two arrays of the same shape `(..., 3)` (the Python side broadcasts).
#[pyfunction]
fn delta_e<'py>(
    py: Python<'py>,
    lab1: PyReadonlyArrayDyn<'py, f64>,
    lab2: PyReadonlyArrayDyn<'py, f64>,
    method: &str,
    textiles: bool,
) -> Out<'py> {
    let mut method = DeltaE::from_name(method).map_err(to_py_err)?;
    if textiles {
        method = match method {
            DeltaE::Cie1994 => DeltaE::Cie1994Textiles,
            DeltaE::Cie2000 => DeltaE::Cie2000Textiles,
            _ => {
                return Err(pyo3::exceptions::PyValueError::new_err(
                    "textiles=True applies to \"CIE 1994\" and \"CIE 2000\"; CIE 1976 has no weights",
                ))
            }
        };
    }
    let a = input(&lab1, Some(3), "Lab1")?;
    let b = input(&lab2, Some(3), "Lab2")?;
    if a.shape() != b.shape() {
        return Err(pyo3::exceptions::PyValueError::new_err(format!(
            "Lab1 and Lab2 must have the same shape, got {:?} and {:?}",
            a.shape(),
            b.shape()
        )));
    }
    let out = detach(py, || map_row_pairs::<3, 1, _>(a.data(), b.data(), |x, y| [lab::delta_e(x, y, method)]));
    output(py, out, a.lead(), None)
}

/// XYZ `(..., 3)` of spectra `values (..., n)` on `wavelengths`.
#[pyfunction]
#[pyo3(signature = (wavelengths, values, interpolation, observer, illuminant, shape, scale))]
#[allow(clippy::too_many_arguments)]
fn sd_to_xyz<'py>(
    py: Python<'py>,
    wavelengths: Vec<f64>,
    values: PyReadonlyArrayDyn<'py, f64>,
    interpolation: &str,
    observer: &str,
    illuminant: Option<(Vec<f64>, Vec<f64>, String)>,
    shape: (f64, f64, f64),
    scale: &str,
) -> Out<'py> {
    let method = Interpolation::from_name(interpolation).map_err(to_py_err)?;
    let observer = Observer::from_name(observer).map_err(to_py_err)?;
    let scale = Scale::from_name(scale).map_err(to_py_err)?;
    let shape = SpectralShape { start: shape.0, end: shape.1, step: shape.2 };
    let illuminant = match illuminant {
        Some((w, v, m)) => Some(
            Spectrum::single(w, v)
                .map_err(to_py_err)?
                .with_interpolation(Interpolation::from_name(&m).map_err(to_py_err)?),
        ),
        None => None,
    };
    let v = input(&values, Some(wavelengths.len()), "spectral values")?;
    let out = detach(py, || {
        TristimulusWeights::cached(&wavelengths, method, observer, illuminant.as_ref(), shape, scale)
            .map(|w| w.apply(v.data()))
    });
    output(py, out.map_err(to_py_err)?, v.lead(), Some(3))
}

/// The CIE-tabulated (x, y) of a named illuminant, or None where the CIE tabulates none.
#[pyfunction]
fn tabulated_white_point(name: &str, observer: &str) -> PyResult<Option<(f64, f64)>> {
    let o = Observer::from_name(observer).map_err(to_py_err)?;
    Ok(ill::tabulated_white_point(name, o).map_err(to_py_err)?.map(|[x, y]| (x, y)))
}

/// Adds this domain's functions and classes to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(xyz_to_xy, m)?)?;
    m.add_function(wrap_pyfunction!(xyz_to_xyy, m)?)?;
    m.add_function(wrap_pyfunction!(xyy_to_xyz, m)?)?;
    m.add_function(wrap_pyfunction!(xy_to_xyz, m)?)?;
    m.add_function(wrap_pyfunction!(xy_to_uv, m)?)?;
    m.add_function(wrap_pyfunction!(uv_to_xy, m)?)?;
    m.add_function(wrap_pyfunction!(xyz_to_uv, m)?)?;
    m.add_function(wrap_pyfunction!(xy_to_upvp, m)?)?;
    m.add_function(wrap_pyfunction!(upvp_to_xy, m)?)?;
    m.add_function(wrap_pyfunction!(xyz_to_upvp, m)?)?;
    m.add_function(wrap_pyfunction!(xyz_to_lab, m)?)?;
    m.add_function(wrap_pyfunction!(lab_to_xyz, m)?)?;
    m.add_function(wrap_pyfunction!(delta_e, m)?)?;
    m.add_function(wrap_pyfunction!(sd_to_xyz, m)?)?;
    m.add_function(wrap_pyfunction!(tabulated_white_point, m)?)?;
    Ok(())
}
