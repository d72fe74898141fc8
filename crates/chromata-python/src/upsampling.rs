//! Spectrum from colour: Jakob 2019 tables and the other methods (`chromata::upsampling`).
//! Conversion only: arrays in, the GIL released, the core called, arrays out.

use crate::arrays::{input, output, spectrum, to_py_err, SpectrumParts};
use crate::rgb::{space_from, SpaceArg};
use crate::{detach, Out};
use chromata::spectral::interpolation::Interpolation;
use numpy::{PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn};
use pyo3::prelude::*;

/// A Jakob & Hanika (2019) coefficient table.
#[pyclass(name = "JakobTable", module = "chromata._core", frozen)]
struct PyJakobTable {
    inner: chromata::upsampling::jakob::JakobTable,
}

#[pymethods]
impl PyJakobTable {
    #[staticmethod]
    #[pyo3(signature = (space, resolution, progress=None))]
    fn build(py: Python<'_>, space: SpaceArg, resolution: usize, progress: Option<Py<PyAny>>) -> PyResult<Self> {
        let cs = space_from(space)?;
        // `progress(done, total)` is called with the GIL re-taken, at most ~200 times; an
        // exception it raises is ignored (a progress bar must not stop the build).
        let report = |done: usize, total: usize| {
            if let Some(cb) = &progress {
                let step = (total / 200).max(1);
                if done % step == 0 || done == total {
                    Python::attach(|py| {
                        let _ = cb.call1(py, (done, total));
                    });
                }
            }
        };
        let inner =
            detach(py, || chromata::upsampling::jakob::JakobTable::build_with_progress(&cs, resolution, &report))
                .map_err(to_py_err)?;
        Ok(PyJakobTable { inner })
    }

    #[staticmethod]
    fn load(py: Python<'_>, path: std::path::PathBuf) -> PyResult<Self> {
        let inner = detach(py, || chromata::upsampling::jakob::JakobTable::read(&path)).map_err(to_py_err)?;
        Ok(PyJakobTable { inner })
    }

    fn save(&self, py: Python<'_>, path: std::path::PathBuf, overwrite: bool) -> PyResult<()> {
        detach(py, || self.inner.save(&path, overwrite)).map_err(to_py_err)
    }

    #[getter]
    fn resolution(&self) -> usize {
        self.inner.resolution
    }

    /// The lightness axis' nodes: smoothstep(smoothstep(k / (resolution − 1))), as stored.
    #[getter]
    fn scale(&self) -> Vec<f64> {
        self.inner.scale.iter().map(|&v| f64::from(v)).collect()
    }

    #[getter]
    fn space(&self) -> SpaceArg {
        let s = &self.inner.space;
        (s.name.clone(), s.primaries, s.white, s.transfer.name())
    }

    /// Coefficients (nm) `(..., 3)` for linear RGB `(..., 3)`.
    fn coefficients<'py>(&self, py: Python<'py>, rgb: PyReadonlyArrayDyn<'py, f64>) -> Out<'py> {
        let a = input(&rgb, Some(3), "RGB")?;
        // Written in place: every element of the new array is set by the lookup.
        let out = unsafe { PyArrayDyn::<f64>::new(py, a.shape(), false) };
        {
            let dst =
                unsafe { out.as_slice_mut() }.map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))?;
            detach(py, || {
                chromata::parallel::for_each_chunk(a.data(), 3, dst, 3, |s, d| self.inner.coefficients_into(s, d))
            });
        }
        Ok(out)
    }
}

/// σ(c0 λ² + c1 λ + c2) for coefficient rows `(..., 3)` at `wavelengths` → `(..., n)`.
#[pyfunction]
fn sigmoid_polynomial<'py>(
    py: Python<'py>,
    coefficients: PyReadonlyArrayDyn<'py, f64>,
    wavelengths: Vec<f64>,
) -> Out<'py> {
    let c = input(&coefficients, Some(3), "coefficients")?;
    let n = wavelengths.len();
    let mut out = vec![0.0; c.data().len() / 3 * n];
    detach(py, || {
        chromata::parallel::for_each_row(c.data(), 3, &mut out, n, |cc, dst| {
            chromata::upsampling::jakob::sigmoid_polynomial_into([cc[0], cc[1], cc[2]], &wavelengths, dst)
        })
    });
    output(py, out, c.lead(), Some(n))
}

fn forward_model(
    space: SpaceArg,
    wavelengths: &[f64],
    interpolation: Option<&str>,
) -> PyResult<chromata::upsampling::ForwardModel> {
    let cs = space_from(space)?;
    let method = match interpolation {
        Some(m) => Some(Interpolation::from_name(m).map_err(to_py_err)?),
        None => None,
    };
    chromata::upsampling::ForwardModel::new(&cs, wavelengths, method).map_err(to_py_err)
}

type Spectra<'py> = (Bound<'py, PyArrayDyn<f64>>, Bound<'py, PyArrayDyn<f64>>, Bound<'py, PyArrayDyn<bool>>);

/// Spectra for linear RGB `(..., 3)`: (values (..., n), ΔE2000 achieved (...), out of range (...)).
/// Smits 1999 on its own ten wavelengths (`upsampling::classic::smits_native`): RGB `(..., 3)`
/// → (wavelengths, values `(..., 10)`).
#[pyfunction]
fn smits1999<'py>(
    py: Python<'py>,
    rgb: PyReadonlyArrayDyn<'py, f64>,
) -> PyResult<(Vec<f64>, Bound<'py, PyArrayDyn<f64>>)> {
    let v = input(&rgb, Some(3), "RGB")?;
    let lead = v.lead().to_vec();
    let data = v.data().to_vec();
    let (wl, values) = detach(py, || chromata::upsampling::classic::smits_native(&data)).map_err(to_py_err)?;
    let n = wl.len();
    Ok((wl, output(py, values, &lead, Some(n))?))
}

#[pyfunction]
#[pyo3(signature = (space, rgb, wavelengths, method, kind, exact, emission, table=None, basis=None, measure_error=true))]
#[allow(clippy::too_many_arguments)]
fn rgb_to_sd<'py>(
    py: Python<'py>,
    space: SpaceArg,
    rgb: PyReadonlyArrayDyn<'py, f64>,
    wavelengths: Vec<f64>,
    method: &str,
    kind: &str,
    exact: bool,
    emission: &str,
    table: Option<PyRef<'py, PyJakobTable>>,
    basis: Option<[Vec<f64>; 3]>,
    measure_error: bool,
) -> PyResult<Spectra<'py>> {
    use chromata::upsampling::{Context, EmissionMode, Kind, Method};
    let method = Method::from_name(method).map_err(to_py_err)?;
    let kind = Kind::from_name(kind).map_err(to_py_err)?;
    let emission = chromata::names::lookup(
        "emission mode",
        emission,
        &[("full", EmissionMode::Full), ("pbrt", EmissionMode::Pbrt)],
        &["full", "pbrt"],
    )
    .map_err(to_py_err)?;
    let a = input(&rgb, Some(3), "RGB")?;
    let model = forward_model(space, &wavelengths, None)?;
    if let Some(b) = &basis {
        if b.iter().any(|v| v.len() != wavelengths.len()) {
            return Err(pyo3::exceptions::PyValueError::new_err(
                "each basis function must have one value per wavelength",
            ));
        }
    }
    let table_ref = table.as_ref().map(|t| &t.inner);
    let ctx = Context {
        model: &model,
        table: table_ref,
        method,
        kind,
        exact,
        emission,
        glassner_basis: basis,
        measure_error,
    };
    let out = detach(py, || ctx.run(a.data())).map_err(to_py_err)?;
    let n = wavelengths.len();
    Ok((
        output(py, out.values, a.lead(), Some(n))?,
        output(py, out.error, a.lead(), None)?,
        output(py, out.out_of_range, a.lead(), None)?,
    ))
}

/// Linear RGB of spectra under a space's forward model.
#[pyfunction]
fn sd_to_rgb<'py>(
    py: Python<'py>,
    space: SpaceArg,
    wavelengths: Vec<f64>,
    values: PyReadonlyArrayDyn<'py, f64>,
    interpolation: &str,
    kind: &str,
) -> Out<'py> {
    let kind = chromata::upsampling::Kind::from_name(kind).map_err(to_py_err)?;
    let model = forward_model(space, &wavelengths, Some(interpolation))?;
    let v = input(&values, Some(wavelengths.len()), "spectral values")?;
    let n = wavelengths.len();
    let mut out = vec![0.0; v.data().len() / n * 3];
    detach(py, || {
        chromata::parallel::for_each_row(v.data(), n, &mut out, 3, |src, dst| {
            let rgb = match kind {
                chromata::upsampling::Kind::Reflectance => model.rgb(src),
                chromata::upsampling::Kind::Emission => model.rgb_emission(src),
            };
            dst.copy_from_slice(&rgb);
        })
    });
    output(py, out, v.lead(), Some(3))
}

/// Whether linear RGB colours lie in the object-colour solid of a space's forward model.
#[pyfunction]
fn reflectance_reachable<'py>(
    py: Python<'py>,
    space: SpaceArg,
    rgb: PyReadonlyArrayDyn<'py, f64>,
    tolerance: f64,
) -> PyResult<Bound<'py, PyArrayDyn<bool>>> {
    let model = forward_model(space, &chromata::upsampling::default_wavelengths(), None)?;
    let a = input(&rgb, Some(3), "RGB")?;
    let out: Vec<bool> = detach(py, || {
        let solid = chromata::upsampling::reach::ObjectColorSolid::new(&model);
        a.data().chunks_exact(3).map(|c| solid.contains([c[0], c[1], c[2]], tolerance)).collect()
    });
    output(py, out, a.lead(), None)
}

/// The Mallett 2019 basis regenerated for a space (3, n); ValueError when infeasible.
#[pyfunction]
fn mallett_basis<'py>(py: Python<'py>, space: SpaceArg, wavelengths: Vec<f64>) -> Out<'py> {
    let model = forward_model(space, &wavelengths, None)?;
    let b = detach(py, || chromata::upsampling::classic::mallett_basis(&model)).map_err(to_py_err)?;
    let n = wavelengths.len();
    output(py, b.concat(), &[3], Some(n))
}

/// Otsu 2018 reflectances `(..., 36)` (380–730 nm, 10 nm) of XYZ `(..., 3)` under the
/// illuminant (wavelengths, values, interpolation).
#[pyfunction]
fn xyz_to_sd_otsu2018<'py>(
    py: Python<'py>,
    xyz: PyReadonlyArrayDyn<'py, f64>,
    observer: &str,
    illuminant: SpectrumParts,
    clip: bool,
) -> PyResult<Bound<'py, numpy::PyArrayDyn<f64>>> {
    use chromata::upsampling::otsu;
    let o = chromata::Observer::from_name(observer).map_err(to_py_err)?;
    let (w, v, m) = illuminant;
    let ill = spectrum(w, v, vec![], &m)?;
    let model = otsu::Otsu2018::new(o, &ill).map_err(to_py_err)?;
    let a = input(&xyz, Some(3), "XYZ")?;
    let n = otsu::wavelengths().len();
    let mut out = vec![0.0; a.data().len() / 3 * n];
    detach(py, || {
        chromata::parallel::for_each_row(a.data(), 3, &mut out, n, |x, o| {
            model.reflectance([x[0], x[1], x[2]], clip, o)
        })
    });
    output(py, out, a.lead(), Some(n))
}

/// The XYZ forward model on `wavelengths` under the illuminant (wavelengths, values,
/// interpolation), through `cmfs` (three rows) or else the named observer's.
fn xyz_model(
    observer: &str,
    illuminant: SpectrumParts,
    wavelengths: &[f64],
    cmfs: Option<SpectrumParts>,
) -> PyResult<chromata::upsampling::ForwardModel> {
    let (w, v, m) = illuminant;
    let ill = spectrum(w, v, vec![], &m)?;
    let cmfs = match cmfs {
        Some((w, v, m)) => spectrum(w, v, vec![3], &m)?,
        None => chromata::Observer::from_name(observer).map_err(to_py_err)?.cmfs(),
    };
    chromata::upsampling::ForwardModel::xyz(&cmfs, &ill, wavelengths).map_err(to_py_err)
}

/// Jakob 2019 fits to XYZ: rows `(..., 6)` of XYZ and a start (dimensionless, on the grid's
/// span) → `(..., 4)`, the coefficients (in nm with `dimensionalise`, else on the span) and
/// ΔE*ab, for the observer (or `cmfs`) and illuminant on `wavelengths`
/// (`chromata::upsampling::jakob_xyz::fit_xyz`).
#[pyfunction]
#[pyo3(signature = (rows, observer, illuminant, wavelengths, cmfs, max_error, dimensionalise))]
#[allow(clippy::too_many_arguments)]
fn jakob2019_xyz<'py>(
    py: Python<'py>,
    rows: PyReadonlyArrayDyn<'py, f64>,
    observer: &str,
    illuminant: SpectrumParts,
    wavelengths: Vec<f64>,
    cmfs: Option<SpectrumParts>,
    max_error: f64,
    dimensionalise: bool,
) -> Out<'py> {
    use chromata::upsampling::jakob::Span;
    let model = xyz_model(observer, illuminant, &wavelengths, cmfs)?;
    let span = Span::of(&wavelengths);
    let a = input(&rows, Some(6), "rows")?;
    let out = detach(py, || {
        chromata::parallel::map_rows::<6, 4, _>(a.data(), |r| {
            let (c, e) = chromata::upsampling::jakob_xyz::fit_xyz(
                &model,
                span,
                [r[0], r[1], r[2]],
                [r[3], r[4], r[5]],
                max_error,
            );
            let c = if dimensionalise { span.to_nm(c) } else { c };
            [c[0], c[1], c[2], e]
        })
    });
    output(py, out, a.lead(), Some(4))
}

/// Meng 2015 reflectances `(..., n)` on `wavelengths` of XYZ `(..., 3)` under the illuminant
/// (wavelengths, values, interpolation) for `observer`; NaN where the solve does not settle.
#[pyfunction]
#[pyo3(signature = (xyz, observer, illuminant, wavelengths, cmfs=None))]
fn xyz_to_sd_meng2015<'py>(
    py: Python<'py>,
    xyz: PyReadonlyArrayDyn<'py, f64>,
    observer: &str,
    illuminant: SpectrumParts,
    wavelengths: Vec<f64>,
    cmfs: Option<SpectrumParts>,
) -> PyResult<Bound<'py, numpy::PyArrayDyn<f64>>> {
    let model = xyz_model(observer, illuminant, &wavelengths, cmfs)?;
    let a = input(&xyz, Some(3), "XYZ")?;
    let n = wavelengths.len();
    let mut out = vec![0.0; a.data().len() / 3 * n];
    detach(py, || {
        chromata::parallel::for_each_row(a.data(), 3, &mut out, n, |x, o| {
            match chromata::upsampling::classic::meng(&model, [x[0], x[1], x[2]], true) {
                Some(s) if x.iter().all(|v| v.is_finite()) => o.copy_from_slice(&s),
                _ => o.iter_mut().for_each(|v| *v = f64::NAN),
            }
        })
    });
    output(py, out, a.lead(), Some(n))
}

/// Mallett & Yuksel's published sRGB basis: its wavelengths and the `(3, n)` rows.
#[pyfunction]
fn mallett2019_published<'py>(py: Python<'py>) -> PyResult<(Vec<f64>, Bound<'py, PyArrayDyn<f64>>)> {
    let s = chromata::upsampling::classic::mallett_published_table().map_err(to_py_err)?;
    let n = s.wavelengths().len();
    Ok((s.wavelengths().to_vec(), output(py, s.values().to_vec(), &[3], Some(n))?))
}

/// The Otsu 2018 dataset's wavelengths.
#[pyfunction]
fn otsu2018_wavelengths() -> Vec<f64> {
    chromata::upsampling::otsu::wavelengths().to_vec()
}

/// Adds this domain's functions and classes to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyJakobTable>()?;
    m.add_function(wrap_pyfunction!(sigmoid_polynomial, m)?)?;
    m.add_function(wrap_pyfunction!(smits1999, m)?)?;
    m.add_function(wrap_pyfunction!(rgb_to_sd, m)?)?;
    m.add_function(wrap_pyfunction!(sd_to_rgb, m)?)?;
    m.add_function(wrap_pyfunction!(reflectance_reachable, m)?)?;
    m.add_function(wrap_pyfunction!(mallett_basis, m)?)?;
    m.add_function(wrap_pyfunction!(xyz_to_sd_otsu2018, m)?)?;
    m.add_function(wrap_pyfunction!(otsu2018_wavelengths, m)?)?;
    m.add_function(wrap_pyfunction!(xyz_to_sd_meng2015, m)?)?;
    m.add_function(wrap_pyfunction!(jakob2019_xyz, m)?)?;
    m.add_function(wrap_pyfunction!(mallett2019_published, m)?)?;
    Ok(())
}
