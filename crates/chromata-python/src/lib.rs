//! Python bindings for chromata (`chromata._core`): convert arrays, release the GIL, call the
//! core. No colour science lives here; the public API and its documentation are in
//! `python/chromata/`.

mod arrays;

use arrays::{input, output, to_py_err, FloatArray};
use chromata::adaptation::{self, Cat};
use chromata::colorimetry::lab::DeltaE;
use chromata::colorimetry::{chromaticity as chroma, lab};
use chromata::colorimetry::{Scale, SpectralShape, TristimulusWeights};
use chromata::math::Mat3;
use chromata::parallel::{map_row_pairs, map_rows};
use chromata::rgb;
use chromata::rgb::gamut::Gamut;
use chromata::rgb::pipeline::Pipeline;
use chromata::rgb::transfer::Transfer;
use chromata::spectral::illuminant as ill;
use chromata::spectral::interpolation::{Extrapolation, Interpolation, Resampler};
use chromata::temperature::{self as temp, CctMethod, CctOptions, OhnoOptions, RobertsonTable};
use chromata::{Observer, Spectrum};
use numpy::{PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn};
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
#[pyfunction]
fn interpolation_for_grid(wavelengths: Vec<f64>) -> &'static str {
    Interpolation::for_grid(&wavelengths).name()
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

#[pyfunction]
fn illuminant_names() -> Vec<&'static str> {
    ill::names()
}

/// (canonical name, wavelengths, values (n,), interpolation name).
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
    let n = s.wavelengths().len();
    Ok((s.wavelengths().to_vec(), output(py, s.values().to_vec(), c.shape(), Some(n))?))
}

/// Planck radiance (W·sr⁻¹·m⁻²·nm⁻¹) for each temperature: `(..., n)`.
#[pyfunction]
fn blackbody<'py>(py: Python<'py>, t: PyReadonlyArrayDyn<'py, f64>, wavelengths: Vec<f64>) -> Out<'py> {
    chromata::spectral::interpolation::validate_wavelengths(&wavelengths).map_err(to_py_err)?;
    let temps = input(&t, None, "T")?;
    let out = detach(py, || {
        temps
            .data()
            .iter()
            .flat_map(|&tt| wavelengths.iter().map(move |&w| chromata::spectral::planck::spectral_radiance(w, tt)))
            .collect::<Vec<f64>>()
    });
    output(py, out, temps.shape(), Some(wavelengths.len()))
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
        TristimulusWeights::new(&wavelengths, method, observer, illuminant.as_ref(), shape, scale)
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

#[allow(clippy::too_many_arguments)]
fn cct_options(
    observer: &str,
    shape: (f64, f64, f64),
    table: &str,
    start: f64,
    end: f64,
    spacing: f64,
    cascade: usize,
) -> PyResult<CctOptions> {
    Ok(CctOptions {
        observer: Observer::from_name(observer).map_err(to_py_err)?,
        shape: SpectralShape { start: shape.0, end: shape.1, step: shape.2 },
        robertson: RobertsonTable::from_name(table).map_err(to_py_err)?,
        ohno: OhnoOptions { start, end, spacing, cascade },
    })
}

/// Both CCT directions: parse the method and options, then run `kernel` over `(..., 2)` rows.
#[allow(clippy::too_many_arguments)]
fn cct_call<'py>(
    py: Python<'py>,
    values: PyReadonlyArrayDyn<'py, f64>,
    what: &str,
    method: &str,
    observer: &str,
    shape: (f64, f64, f64),
    table: &str,
    ohno: (f64, f64, f64, usize),
    kernel: fn(&[f64], CctMethod, &CctOptions) -> chromata::Result<Vec<f64>>,
) -> Out<'py> {
    let method = CctMethod::from_name(method).map_err(to_py_err)?;
    let options = cct_options(observer, shape, table, ohno.0, ohno.1, ohno.2, ohno.3)?;
    let a = input(&values, Some(2), what)?;
    let out = detach(py, || kernel(a.data(), method, &options)).map_err(to_py_err)?;
    output(py, out, a.lead(), Some(2))
}

/// [CCT, Duv] `(..., 2)` of uv `(..., 2)`.
#[pyfunction]
#[pyo3(signature = (uv, method, observer, shape, table="Robertson", start=1000.0, end=100000.0, spacing=1.01, cascade=0))]
#[allow(clippy::too_many_arguments)]
fn uv_to_cct<'py>(
    py: Python<'py>,
    uv: PyReadonlyArrayDyn<'py, f64>,
    method: &str,
    observer: &str,
    shape: (f64, f64, f64),
    table: &str,
    start: f64,
    end: f64,
    spacing: f64,
    cascade: usize,
) -> Out<'py> {
    cct_call(py, uv, "uv", method, observer, shape, table, (start, end, spacing, cascade), temp::uv_to_cct)
}

/// uv `(..., 2)` of [CCT, Duv] `(..., 2)`.
#[pyfunction]
#[pyo3(signature = (cct_duv, method, observer, shape, table="Robertson", start=1000.0, end=100000.0, spacing=1.01, cascade=0))]
#[allow(clippy::too_many_arguments)]
fn cct_to_uv<'py>(
    py: Python<'py>,
    cct_duv: PyReadonlyArrayDyn<'py, f64>,
    method: &str,
    observer: &str,
    shape: (f64, f64, f64),
    table: &str,
    start: f64,
    end: f64,
    spacing: f64,
    cascade: usize,
) -> Out<'py> {
    cct_call(py, cct_duv, "CCT_Duv", method, observer, shape, table, (start, end, spacing, cascade), temp::cct_to_uv)
}

/// Canonical CCT method name, or ValueError listing the methods.
#[pyfunction]
fn cct_method_name(method: &str) -> PyResult<&'static str> {
    Ok(CctMethod::from_name(method).map_err(to_py_err)?.name())
}

#[pyfunction]
fn cct_method_names() -> Vec<&'static str> {
    CctMethod::NAMES.to_vec()
}

/// The exact locus at each T: (uv (..., 2), unit normal (..., 2)); NaN for T <= 0 or non-finite.
#[pyfunction]
fn planckian_locus<'py>(
    py: Python<'py>,
    t: PyReadonlyArrayDyn<'py, f64>,
    observer: &str,
    shape: (f64, f64, f64),
) -> PyResult<(Bound<'py, PyArrayDyn<f64>>, Bound<'py, PyArrayDyn<f64>>)> {
    let observer = Observer::from_name(observer).map_err(to_py_err)?;
    let shape = SpectralShape { start: shape.0, end: shape.1, step: shape.2 };
    let temps = input(&t, None, "T")?;
    let locus = chromata::temperature::locus::PlanckianLocus::new(observer, shape).map_err(to_py_err)?;
    let out = detach(py, || {
        map_rows::<1, 4, _>(temps.data(), |[tt]| match locus.point(tt) {
            Some(p) => [p.uv[0], p.uv[1], p.normal[0], p.normal[1]],
            None => [f64::NAN; 4],
        })
    });
    let uv: Vec<f64> = out.chunks(4).flat_map(|c| [c[0], c[1]]).collect();
    let normal: Vec<f64> = out.chunks(4).flat_map(|c| [c[2], c[3]]).collect();
    Ok((output(py, uv, temps.shape(), Some(2))?, output(py, normal, temps.shape(), Some(2))?))
}

#[pyfunction]
fn xy_to_temperature_tint<'py>(py: Python<'py>, xy: PyReadonlyArrayDyn<'py, f64>, table: &str) -> Out<'py> {
    let table = RobertsonTable::from_name(table).map_err(to_py_err)?;
    let a = input(&xy, Some(2), "xy")?;
    let out = detach(py, || map_rows::<2, 2, _>(a.data(), |v| temp::xy_to_temperature_tint(v, table)));
    output(py, out, a.lead(), Some(2))
}

#[pyfunction]
fn temperature_tint_to_xy<'py>(py: Python<'py>, tt: PyReadonlyArrayDyn<'py, f64>, table: &str) -> Out<'py> {
    let table = RobertsonTable::from_name(table).map_err(to_py_err)?;
    let a = input(&tt, Some(2), "temperature_tint")?;
    let out = detach(py, || map_rows::<2, 2, _>(a.data(), |v| temp::temperature_tint_to_xy(v, table)));
    output(py, out, a.lead(), Some(2))
}

#[pyfunction]
fn color_space_names() -> Vec<&'static str> {
    rgb::names()
}

type SpaceTuple = (String, [[f64; 2]; 3], [f64; 2], String, [[f64; 3]; 3], [[f64; 3]; 3]);

fn space_tuple(cs: rgb::ColorSpace) -> SpaceTuple {
    (cs.name, cs.primaries, cs.white, cs.transfer.name(), cs.rgb_to_xyz.0, cs.xyz_to_rgb.0)
}

/// (name, primaries, white xy, transfer name, RGB→XYZ, XYZ→RGB) of a built-in space.
#[pyfunction]
fn color_space(name: &str) -> PyResult<SpaceTuple> {
    Ok(space_tuple(rgb::color_space(name).map_err(to_py_err)?))
}

/// The same for a user's primaries, white (xy) and transfer function.
#[pyfunction]
fn make_color_space(name: &str, primaries: [[f64; 2]; 3], white: [f64; 2], transfer: &str) -> PyResult<SpaceTuple> {
    let t = Transfer::from_name(transfer).map_err(to_py_err)?;
    Ok(space_tuple(rgb::ColorSpace::new(name, primaries, white, t).map_err(to_py_err)?))
}

#[pyfunction]
fn normalized_primary_matrix(primaries: [[f64; 2]; 3], white_xyz: [f64; 3]) -> PyResult<[[f64; 3]; 3]> {
    Ok(rgb::normalized_primary_matrix(primaries, white_xyz).map_err(to_py_err)?.0)
}

/// Canonical transfer function name, or ValueError listing them.
#[pyfunction]
fn transfer_name(name: &str) -> PyResult<String> {
    Ok(Transfer::from_name(name).map_err(to_py_err)?.name())
}

#[pyfunction]
fn transfer_names() -> Vec<&'static str> {
    Transfer::NAMES.to_vec()
}

/// The published rounded matrices kept beside the derived ones.
#[pyfunction]
fn published_matrices() -> Vec<(&'static str, [[f64; 3]; 3])> {
    vec![
        ("sRGB RGB_to_XYZ IEC 61966-2-1", rgb::SRGB_RGB_TO_XYZ_IEC.0),
        ("sRGB XYZ_to_RGB IEC 61966-2-1", rgb::SRGB_XYZ_TO_RGB_IEC.0),
        ("AP0 RGB_to_XYZ SMPTE ST 2065-1", rgb::AP0_TO_XYZ_ST2065.0),
        ("AP0 XYZ_to_RGB SMPTE ST 2065-1", rgb::XYZ_TO_AP0_ST2065.0),
        ("AP1 RGB_to_XYZ Academy S-2014-004", rgb::AP1_TO_XYZ_S2014.0),
    ]
}

fn cat_from(transform: &Bound<'_, PyAny>) -> PyResult<Cat> {
    if let Ok(name) = transform.extract::<String>() {
        return Cat::from_name(&name).map_err(to_py_err);
    }
    let m: [[f64; 3]; 3] = transform
        .extract()
        .map_err(|_| pyo3::exceptions::PyValueError::new_err("transform must be a transform name or a 3×3 matrix"))?;
    Ok(Cat::Matrix(Mat3(m)))
}

#[pyfunction]
fn cat_names() -> Vec<&'static str> {
    Cat::NAMES.to_vec()
}

/// The adaptation matrix between two XYZ whites.
#[pyfunction]
fn matrix_chromatic_adaptation(
    source: [f64; 3],
    target: [f64; 3],
    transform: &Bound<'_, PyAny>,
    degree: (f64, f64),
) -> PyResult<[[f64; 3]; 3]> {
    let cat = cat_from(transform)?;
    Ok(adaptation::matrix_chromatic_adaptation(source, target, cat, degree).map_err(to_py_err)?.0)
}

/// Whether a transform is linear (a matrix); the non-linear Bradford is not.
#[pyfunction]
fn cat_is_linear(transform: &Bound<'_, PyAny>) -> PyResult<bool> {
    Ok(!matches!(cat_from(transform)?, Cat::BradfordNonLinear))
}

#[pyfunction]
fn bradford_non_linear<'py>(
    py: Python<'py>,
    xyz: PyReadonlyArrayDyn<'py, f64>,
    source: [f64; 3],
    target: [f64; 3],
    degree: f64,
) -> Out<'py> {
    let a = input(&xyz, Some(3), "XYZ")?;
    let out =
        detach(py, || map_rows::<3, 3, _>(a.data(), |v| adaptation::bradford_non_linear(v, source, target, degree)));
    output(py, out, a.lead(), Some(3))
}

#[pyfunction]
fn degree_of_adaptation<'py>(
    py: Python<'py>,
    f: PyReadonlyArrayDyn<'py, f64>,
    l_a: PyReadonlyArrayDyn<'py, f64>,
) -> Out<'py> {
    let f = input(&f, None, "F")?;
    let l = input(&l_a, None, "L_A")?;
    if f.shape() != l.shape() {
        return Err(pyo3::exceptions::PyValueError::new_err("F and L_A must have the same shape"));
    }
    let out = map_row_pairs::<1, 1, _>(f.data(), l.data(), |[a], [b]| [adaptation::degree_of_adaptation(a, b)]);
    output(py, out, f.shape(), None)
}

/// A compiled transform: decode → matrix → gamut → encode.
#[pyclass(name = "Pipeline", module = "chromata._core", frozen)]
struct PyPipeline {
    inner: Pipeline,
}

#[pymethods]
impl PyPipeline {
    #[new]
    #[pyo3(signature = (decode, matrix, encode, gamut=None, luminance=[0.2126, 0.7152, 0.0722], highlights="clip"))]
    fn new(
        decode: &str,
        matrix: [[f64; 3]; 3],
        encode: &str,
        gamut: Option<&str>,
        luminance: [f64; 3],
        highlights: &str,
    ) -> PyResult<Self> {
        let decode = Transfer::from_name(decode).map_err(to_py_err)?;
        let encode = Transfer::from_name(encode).map_err(to_py_err)?;
        let gamut = match gamut {
            Some(g) => Gamut::from_name(g, luminance).map_err(to_py_err)?,
            None => Gamut::Keep,
        };
        if !matrix.iter().flatten().all(|v| v.is_finite()) {
            return Err(pyo3::exceptions::PyValueError::new_err("the transform matrix must be finite"));
        }
        let inner = Pipeline::new(decode, Mat3(matrix), gamut, encode);
        let inner = match highlights {
            "clip" => inner,
            "preserve" => inner.preserving_highlights(),
            other => {
                return Err(pyo3::exceptions::PyValueError::new_err(format!(
                    "unknown highlight mode {other:?}; known: clip, preserve"
                )))
            }
        };
        Ok(PyPipeline { inner })
    }

    /// Applies the transform to `(..., 3)` float32 (→ float32) or float64 (→ float64) data.
    fn apply<'py>(&self, py: Python<'py>, rgb: FloatArray<'py>) -> PyResult<Bound<'py, PyAny>> {
        match rgb {
            FloatArray::F32(a) => {
                let a = input(&a, Some(3), "RGB")?;
                let out = unsafe { PyArrayDyn::<f32>::new(py, a.shape(), false) };
                {
                    let dst = unsafe { out.as_slice_mut() }
                        .map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))?;
                    detach(py, || self.inner.apply_f32(a.data(), dst));
                }
                Ok(out.into_any())
            }
            FloatArray::F64(a) => {
                let a = input(&a, Some(3), "RGB")?;
                let out = unsafe { PyArrayDyn::<f64>::new(py, a.shape(), false) };
                {
                    let dst = unsafe { out.as_slice_mut() }
                        .map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))?;
                    detach(py, || self.inner.apply_f64(a.data(), dst));
                }
                Ok(out.into_any())
            }
        }
    }

    #[getter]
    fn matrix(&self) -> [[f64; 3]; 3] {
        self.inner.matrix.0
    }

    /// An image `(H, W, C)`, C ≥ 3 (extra channels such as alpha are copied): uint8 / uint16 in
    /// one fused integer pass (dithered when `dither_seed` is given), float32 as float32. With
    /// `count=True`, returns `(image, clipped)`: how many pixels of an integer image had a channel
    /// outside [0, 1] before quantisation (None for float32, which is not clipped).
    #[pyo3(signature = (image, dither_seed=None, count=false))]
    fn apply_image<'py>(
        &self,
        py: Python<'py>,
        image: ImageArray<'py>,
        dither_seed: Option<u64>,
        count: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        fn channels(shape: &[usize]) -> PyResult<usize> {
            match shape.last() {
                Some(&c) if c >= 3 => Ok(c),
                _ => Err(pyo3::exceptions::PyValueError::new_err(format!(
                    "an image must have shape (..., C) with C ≥ 3 colour(+alpha) channels, got {shape:?}"
                ))),
            }
        }
        macro_rules! run {
            ($a:expr, $t:ty, $body:expr) => {{
                let a = input(&$a, None, "image")?;
                let c = channels(a.shape())?;
                let out = unsafe { PyArrayDyn::<$t>::new(py, a.shape(), false) };
                let clipped = {
                    let dst = unsafe { out.as_slice_mut() }
                        .map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))?;
                    let f = $body;
                    detach(py, || f(a.data(), dst, c))
                };
                if count {
                    Ok((out, clipped).into_pyobject(py)?.into_any())
                } else {
                    Ok(out.into_any())
                }
            }};
        }
        match image {
            ImageArray::U8(a) => {
                run!(a, u8, |s: &[u8], d: &mut [u8], c| Some(self.inner.apply_int(s, d, c, dither_seed)))
            }
            ImageArray::U16(a) => {
                run!(a, u16, |s: &[u16], d: &mut [u16], c| Some(self.inner.apply_int(s, d, c, dither_seed)))
            }
            ImageArray::F32(a) => run!(a, f32, |s: &[f32], d: &mut [f32], c| {
                self.inner.apply_f32_channels(s, d, c);
                None::<usize>
            }),
        }
    }
}

#[derive(FromPyObject)]
enum ImageArray<'py> {
    U8(PyReadonlyArrayDyn<'py, u8>),
    U16(PyReadonlyArrayDyn<'py, u16>),
    F32(PyReadonlyArrayDyn<'py, f32>),
}

/// (samples, kind, (H, W, C), info) of an image file; kind is "u8", "u16", "f16" (bits as
/// uint16) or "f32".
#[pyfunction]
fn read_image<'py>(
    py: Python<'py>,
    path: std::path::PathBuf,
) -> PyResult<(Bound<'py, PyAny>, &'static str, Bound<'py, pyo3::types::PyDict>)> {
    use chromata::image::Pixels;
    let img = detach(py, || chromata::image::read_image(&path)).map_err(to_py_err)?;
    let shape = [img.height, img.width, img.channels];
    let (arr, kind): (Bound<'py, PyAny>, &str) = match img.pixels {
        Pixels::U8(v) => (output(py, v, &shape, None)?.into_any(), "u8"),
        Pixels::U16(v) => (output(py, v, &shape, None)?.into_any(), "u16"),
        Pixels::F16(v) => (output(py, v, &shape, None)?.into_any(), "f16"),
        Pixels::F32(v) => (output(py, v, &shape, None)?.into_any(), "f32"),
    };
    let info = pyo3::types::PyDict::new(py);
    info.set_item("format", img.format.name())?;
    info.set_item("icc_profile", img.meta.icc_profile.map(|b| pyo3::types::PyBytes::new(py, &b).unbind()))?;
    info.set_item("chromaticities", img.meta.chromaticities)?;
    info.set_item("adopted_neutral", img.meta.adopted_neutral)?;
    info.set_item("exif", img.meta.exif.map(|b| pyo3::types::PyBytes::new(py, &b).unbind()))?;
    info.set_item("xmp", img.meta.xmp.map(|b| pyo3::types::PyBytes::new(py, &b).unbind()))?;
    info.set_item("dpi", img.meta.dpi)?;
    info.set_item("gamma", img.meta.gamma)?;
    info.set_item("srgb_intent", img.meta.srgb_intent)?;
    Ok((arr, kind, info))
}

#[derive(FromPyObject)]
enum AnyImage<'py> {
    U8(PyReadonlyArrayDyn<'py, u8>),
    U16(PyReadonlyArrayDyn<'py, u16>),
    F32(PyReadonlyArrayDyn<'py, f32>),
}

/// What a file records besides its samples, from Python (the keys of `read_image`'s info).
#[derive(FromPyObject, Default)]
#[pyo3(from_item_all)]
struct PyMetadata {
    icc_profile: Option<Vec<u8>>,
    chromaticities: Option<[[f64; 2]; 4]>,
    adopted_neutral: Option<[f64; 2]>,
    exif: Option<Vec<u8>>,
    xmp: Option<Vec<u8>>,
    dpi: Option<[f64; 2]>,
    gamma: Option<f64>,
    srgb_intent: Option<u8>,
}

/// Writes `(H, W, C)` samples; `half=True` stores uint16 bit patterns as half floats (EXR).
#[pyfunction]
#[pyo3(signature = (path, samples, half, meta, overwrite))]
fn write_image(
    py: Python<'_>,
    path: std::path::PathBuf,
    samples: AnyImage<'_>,
    half: bool,
    meta: PyMetadata,
    overwrite: bool,
) -> PyResult<()> {
    use chromata::image::{Metadata, Samples};
    let PyMetadata { icc_profile, chromaticities, adopted_neutral, exif, xmp, dpi, gamma, srgb_intent } = meta;
    let meta = Metadata { icc_profile, chromaticities, adopted_neutral, exif, xmp, dpi, gamma, srgb_intent };
    let dims = |shape: &[usize]| -> PyResult<(usize, usize, usize)> {
        match shape {
            [h, w] => Ok((*h, *w, 1)),
            [h, w, c] => Ok((*h, *w, *c)),
            _ => Err(pyo3::exceptions::PyValueError::new_err(format!(
                "an image must be (H, W) or (H, W, C), got shape {shape:?}"
            ))),
        }
    };
    // The samples are borrowed (C-contiguous arrays) and encoded straight into the file.
    macro_rules! write {
        ($a:expr, $wrap:expr) => {{
            let i = input(&$a, None, "image")?;
            let (h, w, c) = dims(i.shape())?;
            let samples = $wrap(i.data());
            detach(py, || chromata::image::write_samples(&path, w, h, c, samples, &meta, overwrite)).map_err(to_py_err)
        }};
    }
    match samples {
        AnyImage::U8(a) => write!(a, Samples::U8),
        AnyImage::U16(a) => {
            if half {
                write!(a, Samples::F16)
            } else {
                write!(a, Samples::U16)
            }
        }
        AnyImage::F32(a) => write!(a, Samples::F32),
    }
}

/// Boolean mask `(...)`: any channel outside [−tolerance, 1 + tolerance].
#[pyfunction]
fn out_of_gamut<'py>(
    py: Python<'py>,
    rgb: PyReadonlyArrayDyn<'py, f64>,
    tolerance: f64,
) -> PyResult<Bound<'py, PyArrayDyn<bool>>> {
    let a = input(&rgb, Some(3), "RGB")?;
    let out: Vec<bool> = detach(py, || {
        a.data().chunks_exact(3).map(|c| chromata::rgb::gamut::out_of_gamut([c[0], c[1], c[2]], tolerance)).collect()
    });
    output(py, out, a.lead(), None)
}

fn space_from(t: (String, [[f64; 2]; 3], [f64; 2], String)) -> PyResult<rgb::ColorSpace> {
    let transfer = Transfer::from_name(&t.3).map_err(to_py_err)?;
    rgb::ColorSpace::new(&t.0, t.1, t.2, transfer).map_err(to_py_err)
}

type SpaceArg = (String, [[f64; 2]; 3], [f64; 2], String);

/// A Jakob & Hanika (2019) coefficient table.
#[pyclass(name = "JakobTable", module = "chromata._core", frozen)]
struct PyJakobTable {
    inner: chromata::upsampling::jakob::JakobTable,
}

#[pymethods]
impl PyJakobTable {
    #[staticmethod]
    fn build(py: Python<'_>, space: SpaceArg, resolution: usize) -> PyResult<Self> {
        let cs = space_from(space)?;
        let inner =
            detach(py, || chromata::upsampling::jakob::JakobTable::build(&cs, resolution)).map_err(to_py_err)?;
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

/// The standard ICC profile of a built-in space, or None.
#[pyfunction]
fn icc_profile_for<'py>(py: Python<'py>, space: &str) -> PyResult<Option<Bound<'py, pyo3::types::PyBytes>>> {
    Ok(chromata::image::icc::profile_for(space).map_err(to_py_err)?.map(|b| pyo3::types::PyBytes::new(py, &b)))
}

/// The built-in space an ICC profile describes, or None.
#[pyfunction]
fn icc_identify(icc: &[u8]) -> PyResult<Option<&'static str>> {
    chromata::image::icc::identify(icc).map_err(to_py_err)
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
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
    m.add_function(wrap_pyfunction!(validate_wavelengths, m)?)?;
    m.add_function(wrap_pyfunction!(interpolation_for_grid, m)?)?;
    m.add_function(wrap_pyfunction!(interpolation_name, m)?)?;
    m.add_function(wrap_pyfunction!(resample, m)?)?;
    m.add_function(wrap_pyfunction!(observer_names, m)?)?;
    m.add_function(wrap_pyfunction!(observer, m)?)?;
    m.add_function(wrap_pyfunction!(illuminant_names, m)?)?;
    m.add_function(wrap_pyfunction!(illuminant, m)?)?;
    m.add_function(wrap_pyfunction!(daylight, m)?)?;
    m.add_function(wrap_pyfunction!(blackbody, m)?)?;
    m.add_function(wrap_pyfunction!(sd_to_xyz, m)?)?;
    m.add_function(wrap_pyfunction!(tabulated_white_point, m)?)?;
    m.add_function(wrap_pyfunction!(read_spectral_csv, m)?)?;
    m.add_function(wrap_pyfunction!(write_spectral_csv, m)?)?;
    m.add_function(wrap_pyfunction!(uv_to_cct, m)?)?;
    m.add_function(wrap_pyfunction!(color_space_names, m)?)?;
    m.add_function(wrap_pyfunction!(color_space, m)?)?;
    m.add_function(wrap_pyfunction!(make_color_space, m)?)?;
    m.add_function(wrap_pyfunction!(normalized_primary_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(transfer_name, m)?)?;
    m.add_function(wrap_pyfunction!(transfer_names, m)?)?;
    m.add_function(wrap_pyfunction!(published_matrices, m)?)?;
    m.add_function(wrap_pyfunction!(cat_names, m)?)?;
    m.add_function(wrap_pyfunction!(matrix_chromatic_adaptation, m)?)?;
    m.add_function(wrap_pyfunction!(cat_is_linear, m)?)?;
    m.add_function(wrap_pyfunction!(bradford_non_linear, m)?)?;
    m.add_function(wrap_pyfunction!(degree_of_adaptation, m)?)?;
    m.add_function(wrap_pyfunction!(out_of_gamut, m)?)?;
    m.add_class::<PyPipeline>()?;
    m.add_class::<PyJakobTable>()?;
    m.add_function(wrap_pyfunction!(set_num_threads, m)?)?;
    m.add_function(wrap_pyfunction!(set_max_decoded_bytes, m)?)?;
    m.add_function(wrap_pyfunction!(get_max_decoded_bytes, m)?)?;
    m.add_function(wrap_pyfunction!(icc_profile_for, m)?)?;
    m.add_function(wrap_pyfunction!(icc_identify, m)?)?;
    m.add_function(wrap_pyfunction!(get_num_threads, m)?)?;
    m.add_function(wrap_pyfunction!(read_image, m)?)?;
    m.add_function(wrap_pyfunction!(write_image, m)?)?;
    m.add_function(wrap_pyfunction!(sigmoid_polynomial, m)?)?;
    m.add_function(wrap_pyfunction!(rgb_to_sd, m)?)?;
    m.add_function(wrap_pyfunction!(sd_to_rgb, m)?)?;
    m.add_function(wrap_pyfunction!(reflectance_reachable, m)?)?;
    m.add_function(wrap_pyfunction!(mallett_basis, m)?)?;
    m.add_function(wrap_pyfunction!(cct_to_uv, m)?)?;
    m.add_function(wrap_pyfunction!(cct_method_name, m)?)?;
    m.add_function(wrap_pyfunction!(cct_method_names, m)?)?;
    m.add_function(wrap_pyfunction!(planckian_locus, m)?)?;
    m.add_function(wrap_pyfunction!(xy_to_temperature_tint, m)?)?;
    m.add_function(wrap_pyfunction!(temperature_tint_to_xy, m)?)?;
    Ok(())
}
