//! Camera raw colour: the DNG colour model and the DNG tag reader (`chromata::camera`).
//! Conversion only: a profile as plain tuples in, the GIL released, the core called.

use crate::arrays::{input, output, to_py_err};
use crate::{detach, Out};
use chromata::camera::correction::{ColourCorrection, Expansion};
use chromata::camera::light_source::LightSource;
use chromata::camera::{dng, idt, Calibration, CameraProfile};
use chromata::math::Mat3;
use chromata::parallel::map_rows;
use numpy::PyReadonlyArrayDyn;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// One calibration from Python: (light kind "exif" | "other" | "temperature", light value,
/// ColorMatrix, CameraCalibration, ForwardMatrix or None), matrices row-major 9 values.
type PyCalibration = (String, Vec<f64>, [f64; 9], [f64; 9], Option<[f64; 9]>);

fn mat(v: [f64; 9]) -> Mat3 {
    Mat3([[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]])
}

fn flat(m: &Mat3) -> Vec<f64> {
    m.0.iter().flatten().copied().collect()
}

fn profile_from(calibrations: Vec<PyCalibration>, analog_balance: [f64; 3]) -> PyResult<CameraProfile> {
    let mut out = Vec::new();
    for (kind, value, cm, cc, fm) in calibrations {
        let light = match (kind.as_str(), value.as_slice()) {
            ("exif", [code]) if *code >= 0.0 && *code <= 65535.0 && code.fract() == 0.0 => {
                LightSource::Exif(*code as u16)
            }
            ("other", [x, y]) => LightSource::Other([*x, *y]),
            ("temperature", [t]) => LightSource::Temperature(*t),
            _ => return Err(PyValueError::new_err(format!("bad calibration illuminant {kind} {value:?}"))),
        };
        out.push(Calibration {
            light,
            color_matrix: mat(cm),
            camera_calibration: mat(cc),
            forward_matrix: fm.map(mat),
        });
    }
    CameraProfile::new(out, analog_balance).map_err(to_py_err)
}

/// The profile's interpolation model and each calibration's temperature (checks the profile).
#[pyfunction]
fn camera_profile_check(calibrations: Vec<PyCalibration>, analog_balance: [f64; 3]) -> PyResult<(String, Vec<f64>)> {
    let p = profile_from(calibrations, analog_balance)?;
    let model = match p.color_spec().model {
        chromata::camera::Model::Single => "single",
        chromata::camera::Model::Dual(..) => "dual",
        chromata::camera::Model::Triple(..) => "triple",
    };
    Ok((model.to_string(), p.calibrations.iter().map(|c| c.light.temperature()).collect()))
}

#[pyfunction]
fn camera_neutral_to_xy<'py>(
    py: Python<'py>,
    calibrations: Vec<PyCalibration>,
    analog_balance: [f64; 3],
    neutral: PyReadonlyArrayDyn<'py, f64>,
    tolerance: f64,
    max_passes: usize,
) -> Out<'py> {
    let spec = profile_from(calibrations, analog_balance)?.color_spec();
    let a = input(&neutral, Some(3), "camera neutral")?;
    let out = detach(py, || {
        map_rows::<3, 2, _>(a.data(), |n| spec.neutral_to_xy(n, tolerance, max_passes).unwrap_or([f64::NAN; 2]))
    });
    output(py, out, a.lead(), Some(2))
}

#[pyfunction]
fn xy_to_camera_neutral<'py>(
    py: Python<'py>,
    calibrations: Vec<PyCalibration>,
    analog_balance: [f64; 3],
    xy: PyReadonlyArrayDyn<'py, f64>,
) -> Out<'py> {
    let spec = profile_from(calibrations, analog_balance)?.color_spec();
    let a = input(&xy, Some(2), "xy")?;
    let out = detach(py, || map_rows::<2, 3, _>(a.data(), |w| spec.xy_to_neutral(w)));
    output(py, out, a.lead(), Some(3))
}

/// Per white: "camera_to_pcs" (camera → XYZ D50, the SDK's CameraToPCS), "xyz_to_camera" (the
/// interpolated AB·CC·CM), "forward" (the interpolated, normalised ForwardMatrix or NaN).
#[pyfunction]
fn camera_matrices<'py>(
    py: Python<'py>,
    calibrations: Vec<PyCalibration>,
    analog_balance: [f64; 3],
    xy: PyReadonlyArrayDyn<'py, f64>,
    which: &str,
) -> Out<'py> {
    let spec = profile_from(calibrations, analog_balance)?.color_spec();
    let a = input(&xy, Some(2), "xy")?;
    let nan = Mat3([[f64::NAN; 3]; 3]);
    let f: Box<dyn Fn([f64; 2]) -> Mat3 + Sync + Send> = match which {
        "camera_to_pcs" => Box::new(|w| spec.camera_to_pcs(w).unwrap_or(nan)),
        "xyz_to_camera" => Box::new(|w| spec.xyz_to_camera(w)),
        "forward" => Box::new(|w| spec.forward_matrix(w).unwrap_or(nan)),
        "weights" => Box::new(|w| Mat3([spec.weights(w), [0.0; 3], [0.0; 3]])),
        other => return Err(PyValueError::new_err(format!("unknown matrix {other:?}"))),
    };
    let out = detach(py, || {
        map_rows::<2, 9, _>(a.data(), |w| {
            let m = f(w);
            let v = flat(&m);
            std::array::from_fn(|i| v[i])
        })
    });
    let mut lead = a.lead().to_vec();
    lead.push(3);
    output(py, out, &lead, Some(3))
}

/// The DNG tags of a file as a dict (profile as calibration tuples, as-shot white, levels, CFA).
#[pyfunction]
fn read_dng_info<'py>(py: Python<'py>, path: std::path::PathBuf) -> PyResult<Bound<'py, PyDict>> {
    let info = detach(py, || dng::read_dng(&path)).map_err(to_py_err)?;
    let d = PyDict::new(py);
    d.set_item("dng_version", info.dng_version.to_vec())?;
    d.set_item("unique_camera_model", info.unique_camera_model)?;
    d.set_item("profile_name", info.profile_name)?;
    let cals: Vec<(String, Vec<f64>, Vec<f64>, Vec<f64>, Option<Vec<f64>>)> = info
        .profile
        .calibrations
        .iter()
        .map(|c| {
            let (kind, value) = match c.light {
                LightSource::Exif(code) => ("exif", vec![code as f64]),
                LightSource::Other(xy) => ("other", xy.to_vec()),
                LightSource::Temperature(t) => ("temperature", vec![t]),
            };
            (
                kind.to_string(),
                value,
                flat(&c.color_matrix),
                flat(&c.camera_calibration),
                c.forward_matrix.as_ref().map(flat),
            )
        })
        .collect();
    d.set_item("calibrations", cals)?;
    d.set_item("analog_balance", info.profile.analog_balance.to_vec())?;
    d.set_item("camera_calibration_applied", info.camera_calibration_applied)?;
    d.set_item("as_shot_neutral", info.as_shot_neutral.map(|v| v.to_vec()))?;
    d.set_item("as_shot_white_xy", info.as_shot_white_xy.map(|v| v.to_vec()))?;
    d.set_item("baseline_exposure", info.baseline_exposure)?;
    if let Some(raw) = info.raw {
        let r = PyDict::new(py);
        r.set_item("size", raw.size.to_vec())?;
        r.set_item("bits_per_sample", raw.bits_per_sample)?;
        r.set_item("photometric", raw.photometric)?;
        r.set_item("black_level_repeat", raw.black_level_repeat.to_vec())?;
        r.set_item("black_level", raw.black_level)?;
        r.set_item("white_level", raw.white_level)?;
        r.set_item("cfa_repeat", raw.cfa_repeat.to_vec())?;
        r.set_item("cfa_pattern", raw.cfa_pattern)?;
        r.set_item("cfa_plane_color", raw.cfa_plane_color)?;
        d.set_item("raw", r)?;
    } else {
        d.set_item("raw", py.None())?;
    }
    Ok(d)
}

/// The expansion of a colour correction method ("Cheung 2004" terms, "Finlayson 2015" or
/// "Vandermonde" degree).
fn expansion(method: &str, size: usize, root: bool) -> PyResult<Expansion> {
    Expansion::from_name(method, size, root).map_err(to_py_err)
}

/// RGB `(..., 3)` expanded into the method's terms `(..., terms)`.
#[pyfunction]
fn colour_correction_expand<'py>(
    py: Python<'py>,
    rgb: PyReadonlyArrayDyn<'py, f64>,
    method: &str,
    size: usize,
    root: bool,
) -> Out<'py> {
    let e = expansion(method, size, root)?;
    let a = input(&rgb, Some(3), "RGB")?;
    let t = e.terms();
    let mut out =
        chromata::parallel::try_zeros(a.data().len() / 3, t, || "the expanded terms".to_string()).map_err(to_py_err)?;
    detach(py, || chromata::parallel::for_each_row(a.data(), 3, &mut out, t, |x, o| e.expand([x[0], x[1], x[2]], o)));
    output(py, out, a.lead(), Some(t))
}

/// The least-squares correction matrix `(3, terms)` from test `(n, 3)` to reference `(n, 3)`.
#[pyfunction]
fn colour_correction_fit<'py>(
    py: Python<'py>,
    test: PyReadonlyArrayDyn<'py, f64>,
    reference: PyReadonlyArrayDyn<'py, f64>,
    method: &str,
    size: usize,
    root: bool,
) -> Out<'py> {
    let e = expansion(method, size, root)?;
    let (t, r) = (input(&test, Some(3), "M_T")?, input(&reference, Some(3), "M_R")?);
    let (t, r) = (triples(t.data(), "M_T")?, triples(r.data(), "M_R")?);
    let c = detach(py, || ColourCorrection::fit(&t, &r, e)).map_err(to_py_err)?;
    output(py, c.matrix, &[3], Some(e.terms()))
}

/// RGB `(..., 3)` through a correction matrix `(3, terms)` of the method.
#[pyfunction]
fn colour_correction_apply<'py>(
    py: Python<'py>,
    rgb: PyReadonlyArrayDyn<'py, f64>,
    matrix: Vec<f64>,
    method: &str,
    size: usize,
    root: bool,
) -> Out<'py> {
    let c = ColourCorrection::new(expansion(method, size, root)?, matrix).map_err(to_py_err)?;
    let a = input(&rgb, Some(3), "RGB")?;
    // (The output zeroed by the threads that fill it: one memory pass fewer on this one.)
    let out = detach(py, || chromata::parallel::map_chunks(a.data(), 3, 3, |x, o| c.apply_rows(x, o)));
    output(py, out, a.lead(), Some(3))
}

/// The chromatic adaptation transform of a name, or None for none.
fn optional_cat(transform: Option<&str>) -> PyResult<Option<chromata::adaptation::Cat>> {
    transform.map(chromata::adaptation::Cat::from_name).transpose().map_err(to_py_err)
}

/// Rows of three from a flat list (R, G, B per wavelength).
fn triples(v: &[f64], what: &str) -> PyResult<Vec<[f64; 3]>> {
    if v.len() % 3 != 0 {
        return Err(PyValueError::new_err(format!("{what} must be three values per wavelength, got {}", v.len())));
    }
    Ok(v.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect())
}

/// White-balance multipliers of sensitivities (R G B per wavelength) under an illuminant.
#[pyfunction]
fn idt_white_balance_multipliers(sensitivities: Vec<f64>, illuminant: Vec<f64>) -> PyResult<[f64; 3]> {
    idt::white_balance_multipliers(&triples(&sensitivities, "sensitivities")?, &illuminant).map_err(to_py_err)
}

/// The illuminant scaled so the most sensitive channel sums to 1.
#[pyfunction]
fn idt_normalise_illuminant(illuminant: Vec<f64>, sensitivities: Vec<f64>) -> PyResult<Vec<f64>> {
    idt::normalise_illuminant(&illuminant, &triples(&sensitivities, "sensitivities")?).map_err(to_py_err)
}

/// White-balanced camera RGB `(m, 3)` of training reflectances `(m, n)` and the multipliers.
#[pyfunction]
fn idt_training_rgb<'py>(
    py: Python<'py>,
    training: PyReadonlyArrayDyn<'py, f64>,
    sensitivities: Vec<f64>,
    illuminant: Vec<f64>,
) -> PyResult<(Bound<'py, numpy::PyArrayDyn<f64>>, [f64; 3])> {
    let t = input(&training, None, "training data")?;
    let (rgb, w) =
        idt::training_rgb(t.data(), &triples(&sensitivities, "sensitivities")?, &illuminant).map_err(to_py_err)?;
    let m = rgb.len();
    Ok((output(py, rgb.into_iter().flatten().collect(), &[m], Some(3))?, w))
}

/// XYZ `(m, 3)` of training reflectances `(m, n)` through CMFs (X Y Z per wavelength) under an
/// illuminant, adapted to `target_white` by the named transform (None: not adapted).
#[pyfunction]
#[pyo3(signature = (training, cmfs, illuminant, transform, target_white))]
fn idt_training_xyz<'py>(
    py: Python<'py>,
    training: PyReadonlyArrayDyn<'py, f64>,
    cmfs: Vec<f64>,
    illuminant: Vec<f64>,
    transform: Option<&str>,
    target_white: [f64; 3],
) -> Out<'py> {
    let cat = optional_cat(transform)?;
    let t = input(&training, None, "training data")?;
    let xyz =
        idt::training_xyz(t.data(), &triples(&cmfs, "cmfs")?, &illuminant, cat, target_white).map_err(to_py_err)?;
    let m = xyz.len();
    output(py, xyz.into_iter().flatten().collect(), &[m], Some(3))
}

/// The IDT matrix of white-balanced camera RGB `(m, 3)` and adapted XYZ `(m, 3)` fitted by
/// `objective` ("rawtoaces v1", "Jzazbz", "Oklab 15"): (B row-major, 3 × 3 or 3 × 6 values, the
/// objective's value).
#[pyfunction]
fn idt_matrix<'py>(
    py: Python<'py>,
    rgb: PyReadonlyArrayDyn<'py, f64>,
    xyz: PyReadonlyArrayDyn<'py, f64>,
    objective: &str,
) -> PyResult<(Vec<f64>, f64)> {
    let objective = idt::IdtObjective::from_name(objective).map_err(to_py_err)?;
    let aces = chromata::rgb::color_space("ACES2065-1").map_err(to_py_err)?;
    let (a, b) = (input(&rgb, Some(3), "RGB")?, input(&xyz, Some(3), "XYZ")?);
    let (a, b) = (triples(a.data(), "RGB")?, triples(b.data(), "XYZ")?);
    detach(py, || idt::idt_matrix(&a, &b, aces.rgb_to_xyz, aces.white_xyz(), objective)).map_err(to_py_err)
}

/// Camera RGB `(..., 3)` → ACES2065-1 by P-2013-001 with IDT matrix B (9 values), multipliers b.
#[pyfunction]
fn idt_camera_rgb_to_aces<'py>(
    py: Python<'py>,
    rgb: PyReadonlyArrayDyn<'py, f64>,
    b_matrix: [f64; 9],
    multipliers: [f64; 3],
    k: f64,
    clip: bool,
) -> Out<'py> {
    let (m, a) = (mat(b_matrix), input(&rgb, Some(3), "RGB")?);
    let out = detach(py, || map_rows::<3, 3, _>(a.data(), |x| idt::camera_rgb_to_aces(x, &m, multipliers, k, clip)));
    output(py, out, a.lead(), Some(3))
}

/// ACES2065-1 relative exposure values `(m, 3)` of reflectances `(m, n)` under an illuminant (n)
/// through the RICD (R G B per wavelength), the illuminant's white XYZ, adapted by `transform`.
#[pyfunction]
#[pyo3(signature = (reflectances, illuminant, ricd, illuminant_white, transform))]
fn idt_aces_relative_exposure<'py>(
    py: Python<'py>,
    reflectances: PyReadonlyArrayDyn<'py, f64>,
    illuminant: Vec<f64>,
    ricd: Vec<f64>,
    illuminant_white: [f64; 3],
    transform: Option<&str>,
) -> Out<'py> {
    let cat = optional_cat(transform)?;
    let r = input(&reflectances, None, "reflectances")?;
    let ricd = triples(&ricd, "ricd")?;
    let e = detach(py, || idt::aces_relative_exposure_values(r.data(), &illuminant, &ricd, illuminant_white, cat))
        .map_err(to_py_err)?;
    let m = e.len();
    output(py, e.into_iter().flatten().collect(), &[m], Some(3))
}

/// The camera data tables: "training" (RAW to ACES v1's 190 reflectances, `(190, n)`),
/// "iso7589" (its studio tungsten illuminant, `(1, n)`), "ricd" (the RICD, `(3, n)`) or a
/// measured camera's sensitivities by its name in `CAMERA_SENSITIVITIES` (`(3, n)`), with their
/// wavelengths.
#[pyfunction]
fn camera_data<'py>(py: Python<'py>, which: &str) -> PyResult<(Vec<f64>, Bound<'py, numpy::PyArrayDyn<f64>>)> {
    use chromata::spectral::data;
    let camera = data::CAMERA_SENSITIVITIES.iter().find(|(n, _)| *n == which);
    let t = match (which, camera) {
        (_, Some((_, table))) => table(),
        ("training", _) => data::rawtoaces_training(),
        ("iso7589", _) => data::rawtoaces_iso7589_tungsten(),
        ("ricd", _) => data::aces_ricd(),
        _ => return Err(PyValueError::new_err(format!("no camera table {which:?}"))),
    };
    let n = t.wavelengths.len();
    let mut v = Vec::with_capacity(t.names.len() * n);
    for name in &t.names {
        v.extend_from_slice(t.column(name).ok_or_else(|| PyValueError::new_err("the training table lost a column"))?);
    }
    Ok((t.wavelengths.clone(), output(py, v, &[t.names.len()], Some(n))?))
}

/// The measured cameras whose sensitivities are compiled in (colour-science's names).
#[pyfunction]
fn camera_sensitivity_names() -> Vec<&'static str> {
    chromata::spectral::data::CAMERA_SENSITIVITIES.iter().map(|(n, _)| *n).collect()
}

/// Adds this domain's functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(camera_profile_check, m)?)?;
    m.add_function(wrap_pyfunction!(camera_neutral_to_xy, m)?)?;
    m.add_function(wrap_pyfunction!(xy_to_camera_neutral, m)?)?;
    m.add_function(wrap_pyfunction!(camera_matrices, m)?)?;
    m.add_function(wrap_pyfunction!(read_dng_info, m)?)?;
    m.add_function(wrap_pyfunction!(colour_correction_expand, m)?)?;
    m.add_function(wrap_pyfunction!(colour_correction_fit, m)?)?;
    m.add_function(wrap_pyfunction!(colour_correction_apply, m)?)?;
    m.add_function(wrap_pyfunction!(idt_white_balance_multipliers, m)?)?;
    m.add_function(wrap_pyfunction!(idt_normalise_illuminant, m)?)?;
    m.add_function(wrap_pyfunction!(idt_training_rgb, m)?)?;
    m.add_function(wrap_pyfunction!(idt_training_xyz, m)?)?;
    m.add_function(wrap_pyfunction!(idt_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(idt_camera_rgb_to_aces, m)?)?;
    m.add_function(wrap_pyfunction!(camera_data, m)?)?;
    m.add_function(wrap_pyfunction!(camera_sensitivity_names, m)?)?;
    m.add_function(wrap_pyfunction!(idt_aces_relative_exposure, m)?)?;
    Ok(())
}
