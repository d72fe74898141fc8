//! Colorimetry: chromaticity coordinates, CIELAB and ΔE, tristimulus integration (`chromata::colorimetry`).
//! Conversion only: arrays in, the GIL released, the core called, arrays out.

use crate::arrays::{input, output, same_shape, single_spectrum, spectrum, to_py_err, SpectrumParts};
use crate::{detach, Out};
use chromata::colorimetry::dominant::{self, SpectralLocus};
use chromata::colorimetry::lab::DeltaE;
use chromata::colorimetry::{chromaticity as chroma, lab, luv, photometry as photo, uvw};
use chromata::colorimetry::{Scale, SpectralShape, TristimulusWeights};
use chromata::parallel::{for_each_chunk, for_each_row, map_chunks, map_row_pairs, map_rows};
use chromata::spectral::generation;
use chromata::spectral::illuminant as ill;
use chromata::spectral::interpolation::Interpolation;
use chromata::Observer;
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
pointwise!(xyy_to_xy, "xyY", 3, 2, chroma::xyy_to_xy);
pointwise!(xyz_to_ucs, "XYZ", 3, 3, chroma::xyz_to_ucs);
pointwise!(ucs_to_xyz, "UVW", 3, 3, chroma::ucs_to_xyz);
pointwise!(ucs_to_uv, "UVW", 3, 2, chroma::ucs_to_uv);
pointwise!(xyz_to_uvv, "XYZ", 3, 3, chroma::xyz_to_uvv);
pointwise!(uvv_to_xyz, "uvV", 3, 3, chroma::uvv_to_xyz);

#[pyfunction]
fn uv_to_ucs<'py>(py: Python<'py>, a: PyReadonlyArrayDyn<'py, f64>, big_v: f64) -> Out<'py> {
    let a = input(&a, Some(2), "uv")?;
    let out = detach(py, || map_rows::<2, 3, _>(a.data(), |v| chroma::uv_to_ucs(v, big_v)));
    output(py, out, a.lead(), Some(3))
}
#[pyfunction]
fn lab_to_lch<'py>(py: Python<'py>, a: PyReadonlyArrayDyn<'py, f64>) -> Out<'py> {
    let a = input(&a, Some(3), "Lab")?;
    let out = detach(py, || map_chunks(a.data(), 3, 3, lab::to_polar_rows));
    output(py, out, a.lead(), Some(3))
}
pointwise!(lch_to_lab, "LCh", 3, 3, lab::from_polar);

#[pyfunction]
fn xy_to_z<'py>(py: Python<'py>, a: PyReadonlyArrayDyn<'py, f64>) -> Out<'py> {
    let a = input(&a, Some(2), "xy")?;
    let out = detach(py, || map_rows::<2, 1, _>(a.data(), |v| [chroma::xy_to_z(v)]));
    output(py, out, a.lead(), None)
}

#[pyfunction]
fn xy_to_xyy<'py>(py: Python<'py>, a: PyReadonlyArrayDyn<'py, f64>, big_y: f64) -> Out<'py> {
    let a = input(&a, Some(2), "xy")?;
    let out = detach(py, || map_rows::<2, 3, _>(a.data(), |v| chroma::xy_to_xyy(v, big_y)));
    output(py, out, a.lead(), Some(3))
}

/// Defines a binding for a conversion `(..., 3)` → `(..., M)` relative to a reference white XYZ.
macro_rules! against_white {
    ($name:ident, $label:literal, $m:literal, $f:path) => {
        #[pyfunction]
        fn $name<'py>(py: Python<'py>, a: PyReadonlyArrayDyn<'py, f64>, white: [f64; 3]) -> Out<'py> {
            let white = white3(white)?;
            let a = input(&a, Some(3), $label)?;
            let out = detach(py, || map_rows::<3, $m, _>(a.data(), |v| $f(v, white)));
            output(py, out, a.lead(), Some($m))
        }
    };
}

/// Like `against_white!` for a core kernel over whole runs of rows (vectorised inside).
macro_rules! rows_against_white {
    ($name:ident, $label:literal, $m:literal, $f:path) => {
        #[pyfunction]
        fn $name<'py>(py: Python<'py>, a: PyReadonlyArrayDyn<'py, f64>, white: [f64; 3]) -> Out<'py> {
            let white = white3(white)?;
            let a = input(&a, Some(3), $label)?;
            let out = detach(py, || map_chunks(a.data(), 3, $m, |src, dst| $f(src, white, dst)));
            output(py, out, a.lead(), Some($m))
        }
    };
}

rows_against_white!(xyz_to_lab, "XYZ", 3, lab::xyz_to_lab_rows);
against_white!(lab_to_xyz, "Lab", 3, lab::lab_to_xyz);
rows_against_white!(xyz_to_luv, "XYZ", 3, luv::xyz_to_luv_rows);
rows_against_white!(luv_to_xyz, "Luv", 3, luv::luv_to_xyz_rows);
against_white!(luv_to_upvp, "Luv", 2, luv::luv_to_upvp);
against_white!(upvp_l_to_luv, "u'v'L", 3, upvp_l_to_luv_row);
rows_against_white!(xyz_to_uvw, "XYZ", 3, uvw::xyz_to_uvw_rows);
against_white!(uvw_to_xyz, "UVW", 3, uvw::uvw_to_xyz);

/// A uniform colour space conversion `(..., 3)` → `(..., 3)` by name: "XYZ to Jzazbz",
/// "Jzazbz to XYZ", "XYZ to Oklab", "Oklab to XYZ".
#[pyfunction]
fn uniform_space<'py>(py: Python<'py>, a: PyReadonlyArrayDyn<'py, f64>, which: &str) -> Out<'py> {
    use chromata::colorimetry::uniform as u;
    let (f, label): (fn([f64; 3]) -> [f64; 3], &str) = match which {
        "XYZ to Jzazbz" => (u::xyz_to_jzazbz, "XYZ"),
        "Jzazbz to XYZ" => (u::jzazbz_to_xyz, "Jzazbz"),
        "XYZ to Oklab" => (u::xyz_to_oklab, "XYZ"),
        "Oklab to XYZ" => (u::oklab_to_xyz, "Oklab"),
        _ => return Err(pyo3::exceptions::PyValueError::new_err(format!("unknown conversion {which:?}"))),
    };
    let a = input(&a, Some(3), label)?;
    let out = match which {
        // Jzazbz both ways and Oklab forward by their row kernels (the powers vectorised).
        "XYZ to Jzazbz" => detach(py, || map_chunks(a.data(), 3, 3, u::xyz_to_jzazbz_rows)),
        "XYZ to Oklab" => detach(py, || map_chunks(a.data(), 3, 3, u::xyz_to_oklab_rows)),
        "Jzazbz to XYZ" => detach(py, || map_chunks(a.data(), 3, 3, u::jzazbz_to_xyz_rows)),
        _ => detach(py, || map_rows::<3, 3, _>(a.data(), f)),
    };
    output(py, out, a.lead(), Some(3))
}

fn upvp_l_to_luv_row([u, v, l]: [f64; 3], white: [f64; 3]) -> [f64; 3] {
    luv::upvp_to_luv([u, v], l, white)
}

/// [wavelength, x_wl, y_wl, x_cw, y_cw] `(..., 5)` of xy `(..., 2)` from whites xy_n of the
/// same shape (the Python side broadcasts).
#[pyfunction]
fn dominant_wavelength<'py>(
    py: Python<'py>,
    xy: PyReadonlyArrayDyn<'py, f64>,
    xy_n: PyReadonlyArrayDyn<'py, f64>,
    observer: &str,
    complementary: bool,
) -> Out<'py> {
    let locus = SpectralLocus::of(Observer::from_name(observer).map_err(to_py_err)?);
    let (a, b) = (input(&xy, Some(2), "xy")?, input(&xy_n, Some(2), "xy_n")?);
    same_shape(&a, &b, "xy and xy_n")?;
    let out = detach(py, || {
        map_row_pairs::<2, 5, _>(a.data(), b.data(), |p, w| dominant::dominant_wavelength(p, w, &locus, complementary))
    });
    output(py, out, a.lead(), Some(5))
}

/// Excitation (`colorimetric = false`) or colorimetric purity `(...)` of xy from whites xy_n.
#[pyfunction]
fn purity<'py>(
    py: Python<'py>,
    xy: PyReadonlyArrayDyn<'py, f64>,
    xy_n: PyReadonlyArrayDyn<'py, f64>,
    observer: &str,
    colorimetric: bool,
) -> Out<'py> {
    let locus = SpectralLocus::of(Observer::from_name(observer).map_err(to_py_err)?);
    let (a, b) = (input(&xy, Some(2), "xy")?, input(&xy_n, Some(2), "xy_n")?);
    same_shape(&a, &b, "xy and xy_n")?;
    let f = if colorimetric { dominant::colorimetric_purity } else { dominant::excitation_purity };
    let out = detach(py, || map_row_pairs::<2, 1, _>(a.data(), b.data(), |p, w| [f(p, w, &locus)]));
    output(py, out, a.lead(), None)
}

/// Luminous flux, efficiency or efficacy `(...)` of spectra `values (..., n)`.
#[pyfunction]
#[pyo3(signature = (wavelengths, values, interpolation, quantity, lef, k_m))]
fn photometry<'py>(
    py: Python<'py>,
    wavelengths: Vec<f64>,
    values: PyReadonlyArrayDyn<'py, f64>,
    interpolation: &str,
    quantity: &str,
    lef: Option<SpectrumParts>,
    k_m: f64,
) -> Out<'py> {
    let v = input(&values, Some(wavelengths.len()), "spectral values")?;
    let sd = spectrum(wavelengths, v.data().to_vec(), v.lead().to_vec(), interpolation)?;
    let lef = single_spectrum(lef)?;
    let out = detach(py, || match quantity {
        "flux" => photo::luminous_flux(&sd, lef.as_ref(), k_m),
        "efficiency" => photo::luminous_efficiency(&sd, lef.as_ref()),
        _ => photo::luminous_efficacy(&sd, lef.as_ref()),
    });
    output(py, out.map_err(to_py_err)?, v.lead(), None)
}

/// (wavelengths, values) of a named luminous efficiency function or the mesopic one at L_p.
#[pyfunction]
#[pyo3(signature = (name, l_p=None, source="Blue Heavy", method="MOVE"))]
fn luminous_efficiency_function(
    name: &str,
    l_p: Option<f64>,
    source: &str,
    method: &str,
) -> PyResult<(Vec<f64>, Vec<f64>)> {
    let sd = match (name, l_p) {
        ("photopic", _) => photo::photopic_lef(),
        ("scotopic", _) => photo::scotopic_lef(),
        (_, Some(l)) => photo::mesopic_lef(l, source, method).map_err(to_py_err)?,
        (_, None) => return Err(pyo3::exceptions::PyValueError::new_err("the mesopic function needs L_p")),
    };
    Ok((sd.wavelengths().to_vec(), sd.values().to_vec()))
}

/// A lightness or luminance model of `chromata::colorimetry::lightness` on every value, with
/// scalar parameters `a` (Y_n or ε), `b` (Fairchild 2011's maximum), `flag` (Abebe's Stevens).
#[pyfunction]
fn lightness_model<'py>(
    py: Python<'py>,
    values: PyReadonlyArrayDyn<'py, f64>,
    model: &str,
    a: f64,
    b: f64,
    flag: bool,
) -> Out<'py> {
    let m = chromata::colorimetry::lightness::Model::from_name(model, a, b, flag).map_err(to_py_err)?;
    let v = input(&values, None, "values")?;
    let out = detach(py, || map_chunks(v.data(), 1, 1, |src, dst| m.eval_slice(src, dst)));
    output(py, out, v.shape(), None)
}

/// The same on rows (value, a): a parameter per value.
#[pyfunction]
fn lightness_model_rows<'py>(
    py: Python<'py>,
    rows: PyReadonlyArrayDyn<'py, f64>,
    model: &str,
    b: f64,
    flag: bool,
) -> Out<'py> {
    let m = chromata::colorimetry::lightness::Model::from_name(model, 0.0, b, flag).map_err(to_py_err)?;
    let a = input(&rows, Some(2), "rows")?;
    let out = detach(py, || map_rows::<2, 1, _>(a.data(), |[v, p]| [m.with_parameter(p).eval(v)]));
    output(py, out, a.lead(), None)
}

/// CIE 191:2010's mesopic weighting V_m at each wavelength (any shape), not normalised.
#[pyfunction]
fn mesopic_weighting<'py>(
    py: Python<'py>,
    wavelengths: PyReadonlyArrayDyn<'py, f64>,
    l_p: f64,
    source: &str,
    method: &str,
) -> Out<'py> {
    let w = input(&wavelengths, None, "wavelength")?;
    let shape = w.shape().to_vec();
    let data = w.data().to_vec();
    let v = detach(py, || photo::mesopic_weighting(&data, l_p, source, method)).map_err(to_py_err)?;
    output(py, v, &shape, None)
}

/// A luminous efficiency function by name (`colorimetry::photometry::LEF_NAMES`): (canonical
/// name, wavelengths, values (n,)).
#[pyfunction]
fn named_lef<'py>(
    py: Python<'py>,
    name: &str,
) -> PyResult<(&'static str, Vec<f64>, Bound<'py, numpy::PyArrayDyn<f64>>)> {
    let canonical = photo::canonical_lef_name(name).map_err(to_py_err)?;
    let s = photo::luminous_efficiency_function(canonical).map_err(to_py_err)?;
    let n = s.wavelengths().len();
    Ok((canonical, s.wavelengths().to_vec(), output(py, s.values().to_vec(), &[], Some(n))?))
}

#[pyfunction]
fn lef_names() -> Vec<&'static str> {
    photo::LEF_NAMES.to_vec()
}

#[pyfunction]
fn canonical_lef(name: &str) -> PyResult<&'static str> {
    photo::canonical_lef_name(name).map_err(to_py_err)
}

/// A whiteness or yellowness index (`colorimetry::whiteness`) of `rows` `(n, k)`, the caller's
/// arrays broadcast and side by side: "Berger 1959" / "Taube 1960" (X Y Z X₀ Y₀ Z₀), "Stensby
/// 1968" (L* a* b*), "ASTM E313" whiteness, "ASTM D1925", "ASTM E313 Alternative" (X Y Z),
/// "ASTM E313 yellowness" (X Y Z C_X C_Z) → `(n,)`; "Ganz 1979" (x y Y) and "CIE 2004 2" /
/// "CIE 2004 10" (x y Y x_n y_n) → W and T `(n, 2)`.
#[pyfunction]
fn surface_index<'py>(py: Python<'py>, method: &str, rows: PyReadonlyArrayDyn<'py, f64>) -> Out<'py> {
    use chromata::colorimetry::whiteness as w;
    fn by_rows<'py, const N: usize, const M: usize>(
        py: Python<'py>,
        rows: &PyReadonlyArrayDyn<'py, f64>,
        f: impl Fn([f64; N]) -> [f64; M] + Sync + Send,
    ) -> Out<'py> {
        let v = input(rows, Some(N), "rows")?;
        let out = detach(py, || map_rows::<N, M, _>(v.data(), f));
        output(py, out, v.lead(), (M > 1).then_some(M))
    }
    let three = |r: [f64; 6]| ([r[0], r[1], r[2]], [r[3], r[4], r[5]]);
    match method {
        "Berger 1959" | "Taube 1960" => {
            let f = if method == "Berger 1959" { w::berger_1959 } else { w::taube_1960 };
            by_rows(py, &rows, move |r: [f64; 6]| {
                let (xyz, white) = three(r);
                [f(xyz, white)]
            })
        }
        "Stensby 1968" => by_rows(py, &rows, |r| [w::stensby_1968(r)]),
        "ASTM E313" => by_rows(py, &rows, |r| [w::astm_e313_whiteness(r)]),
        "ASTM D1925" => by_rows(py, &rows, |r| [w::astm_d1925_yellowness(r)]),
        "ASTM E313 Alternative" => by_rows(py, &rows, |r| [w::astm_e313_alternative_yellowness(r)]),
        "ASTM E313 yellowness" => {
            by_rows(py, &rows, |r: [f64; 5]| [w::astm_e313_yellowness([r[0], r[1], r[2]], [r[3], r[4]])])
        }
        "Ganz 1979" => by_rows(py, &rows, |r: [f64; 3]| w::ganz_1979([r[0], r[1]], r[2])),
        "CIE 2004 2" | "CIE 2004 10" => {
            let ten = method.ends_with("10");
            by_rows(py, &rows, move |r: [f64; 5]| w::cie_2004([r[0], r[1]], r[2], [r[3], r[4]], ten))
        }
        _ => Err(pyo3::exceptions::PyValueError::new_err(format!("unknown index {method:?}"))),
    }
}

/// ASTM E313's yellowness coefficients (C_X, C_Z) for an observer and illuminant.
#[pyfunction]
fn astm_e313_coefficients(observer: &str, illuminant: &str) -> PyResult<(f64, f64)> {
    let o = Observer::from_name(observer).map_err(to_py_err)?;
    let [a, b] = chromata::colorimetry::whiteness::astm_e313_coefficients(o, illuminant).map_err(to_py_err)?;
    Ok((a, b))
}

/// A CIE observer from the functions it was made of (`colorimetry::cmf_transformations`):
/// `which` is "RGB 2 to XYZ 2", "RGB 10 to XYZ 10", "RGB 10 to LMS 10", "LMS 2 to XYZ 2" or
/// "LMS 10 to XYZ 10"; wavelengths `(...)` → `(..., 3)`.
#[pyfunction]
fn cmf_transformation<'py>(py: Python<'py>, wavelengths: PyReadonlyArrayDyn<'py, f64>, which: &str) -> Out<'py> {
    use chromata::colorimetry::cmf_transformations as t;
    let f = match which {
        "RGB 2 to XYZ 2" => t::rgb_2_degree_to_xyz_2_degree,
        "RGB 10 to XYZ 10" => t::rgb_10_degree_to_xyz_10_degree,
        "RGB 10 to LMS 10" => t::rgb_10_degree_to_lms_10_degree,
        "LMS 2 to XYZ 2" => t::lms_2_degree_to_xyz_2_degree,
        "LMS 10 to XYZ 10" => t::lms_10_degree_to_xyz_10_degree,
        _ => return Err(pyo3::exceptions::PyValueError::new_err(format!("unknown transformation {which:?}"))),
    };
    let w = input(&wavelengths, None, "wavelength")?;
    let shape = w.shape().to_vec();
    let data = w.data().to_vec();
    let v = detach(py, || f(&data)).map_err(to_py_err)?;
    output(py, v.into_iter().flatten().collect(), &shape, Some(3))
}

/// Whether XYZ `(..., 3)` lies within "visible" (the object colour solid of `observer` under
/// `illuminant`, default E), "pointer" or "macadam <A|C|D65>"; `(...)` booleans.
#[pyfunction]
#[pyo3(signature = (xyz, kind, observer, illuminant, tolerance))]
fn within<'py>(
    py: Python<'py>,
    xyz: PyReadonlyArrayDyn<'py, f64>,
    kind: &str,
    observer: &str,
    illuminant: Option<SpectrumParts>,
    tolerance: f64,
) -> PyResult<Bound<'py, numpy::PyArrayDyn<bool>>> {
    use chromata::colorimetry::solid;
    let a = input(&xyz, Some(3), "XYZ")?;
    let test: Box<dyn Fn([f64; 3]) -> bool + Send + Sync> = if kind == "visible" {
        let o = Observer::from_name(observer).map_err(to_py_err)?;
        match illuminant {
            None => {
                let s = solid::visible_spectrum(o);
                Box::new(move |p| s.contains(p, tolerance))
            }
            Some(parts) => {
                let ill = single_spectrum(Some(parts))?;
                let s = solid::ObjectColourSolid::new(o, ill.as_ref()).map_err(to_py_err)?;
                Box::new(move |p| s.contains(p, tolerance))
            }
        }
    } else {
        // The tabulated hulls: their planes a vector at a time, a run of points per thread.
        let s = if kind == "pointer" {
            solid::pointer_gamut()
        } else {
            solid::macadam_limits(kind.trim_start_matches("macadam ")).map_err(to_py_err)?
        };
        let mut out = vec![false; a.data().len() / 3];
        detach(py, || for_each_chunk(a.data(), 3, &mut out, 1, |p, o| s.contains_rows(p, tolerance, o)));
        return output(py, out, a.lead(), None);
    };
    let mut out = vec![false; a.data().len() / 3];
    detach(py, || for_each_row(a.data(), 3, &mut out, 1, |p, o| o[0] = test([p[0], p[1], p[2]])));
    output(py, out, a.lead(), None)
}

/// Whether points `(..., 3)` lie within the convex hull of `mesh` `(m, 3)` (colour's
/// `is_within_mesh_volume`), allowing `tolerance` (relative to the mesh's extent) outside a
/// facet; `(...)` booleans.
#[pyfunction]
fn within_mesh<'py>(
    py: Python<'py>,
    points: PyReadonlyArrayDyn<'py, f64>,
    mesh: PyReadonlyArrayDyn<'py, f64>,
    tolerance: f64,
) -> PyResult<Bound<'py, numpy::PyArrayDyn<bool>>> {
    let (a, m) = (input(&points, Some(3), "points")?, input(&mesh, Some(3), "mesh")?);
    let vertices: Vec<[f64; 3]> = m.data().chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
    let hull = detach(py, || chromata::colorimetry::solid::MeshVolume::new(&vertices)).map_err(to_py_err)?;
    let mut out = vec![false; a.data().len() / 3];
    detach(py, || for_each_chunk(a.data(), 3, &mut out, 1, |p, o| hull.contains_rows(p, tolerance, o)));
    output(py, out, a.lead(), None)
}

/// The object colour solid's surface points `(m, 3)` (colour's `XYZ_outer_surface`).
#[pyfunction]
fn outer_surface<'py>(
    py: Python<'py>,
    observer: &str,
    illuminant: Option<SpectrumParts>,
    shape: (f64, f64, f64),
    order: &str,
    filter_jagged: bool,
) -> Out<'py> {
    use chromata::colorimetry::solid;
    let o = Observer::from_name(observer).map_err(to_py_err)?;
    let order = solid::PulseOrder::from_name(order).map_err(to_py_err)?;
    let ill = single_spectrum(illuminant)?;
    let shape = SpectralShape { start: shape.0, end: shape.1, step: shape.2 };
    let out = detach(py, || {
        solid::generators(o, ill.as_ref(), shape).and_then(|g| solid::outer_surface(&g, order, filter_jagged))
    })
    .map_err(to_py_err)?;
    let m = out.len();
    output(py, out.into_iter().flatten().collect(), &[m], Some(3))
}

/// Pulse waves `(m, bins)` of zeros and ones (colour's `generate_pulse_waves`).
#[pyfunction]
fn pulse_waves<'py>(py: Python<'py>, bins: usize, order: &str, filter_jagged: bool) -> Out<'py> {
    use chromata::colorimetry::solid;
    let order = solid::PulseOrder::from_name(order).map_err(to_py_err)?;
    let out = detach(py, || solid::pulse_wave_rows(bins, order, filter_jagged)).map_err(to_py_err)?;
    let m = out.len() / bins.max(1);
    output(py, out, &[m], Some(bins))
}

/// Gaussians `(..., n)` from (μ, σ) rows `(..., 2)` on `wavelengths`.
#[pyfunction]
fn gaussians<'py>(py: Python<'py>, wavelengths: Vec<f64>, params: PyReadonlyArrayDyn<'py, f64>) -> Out<'py> {
    let p = input(&params, Some(2), "Gaussian parameters")?;
    let n = wavelengths.len();
    let out = detach(py, || generation::gaussians(&wavelengths, p.data())).map_err(to_py_err)?;
    output(py, out, p.lead(), Some(n))
}

/// Sums of Ohno 2005 LEDs `(..., n)` from (peak, half width, power) triples `(..., k, 3)`.
#[pyfunction]
fn multi_leds<'py>(py: Python<'py>, wavelengths: Vec<f64>, params: PyReadonlyArrayDyn<'py, f64>) -> Out<'py> {
    let p = input(&params, Some(3), "LED parameters")?;
    let shape = p.shape().to_vec();
    if shape.len() < 2 {
        return Err(pyo3::exceptions::PyValueError::new_err("LED parameters must have shape (..., k, 3)"));
    }
    let k = shape[shape.len() - 2];
    let rows: usize = shape[..shape.len() - 2].iter().product();
    let n = wavelengths.len();
    let out = detach(py, || generation::multi_leds(&wavelengths, p.data(), rows, k)).map_err(to_py_err)?;
    output(py, out, &shape[..shape.len() - 2], Some(n))
}

fn white3(white: [f64; 3]) -> PyResult<[f64; 3]> {
    if white.iter().all(|v| v.is_finite() && *v > 0.0) {
        Ok(white)
    } else {
        Err(pyo3::exceptions::PyValueError::new_err(format!(
            "the reference white must be three finite positive XYZ values, got {white:?}"
        )))
    }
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
    same_shape(&a, &b, "Lab1 and Lab2")?;
    let out = detach(py, || map_row_pairs::<3, 1, _>(a.data(), b.data(), |x, y| [lab::delta_e(x, y, method)]));
    output(py, out, a.lead(), None)
}

/// XYZ `(..., 3)` of spectra `values (..., n)` on `wavelengths`.
#[pyfunction]
#[pyo3(signature = (wavelengths, values, interpolation, observer, illuminant, shape, scale, k=None))]
#[allow(clippy::too_many_arguments)]
fn sd_to_xyz<'py>(
    py: Python<'py>,
    wavelengths: Vec<f64>,
    values: PyReadonlyArrayDyn<'py, f64>,
    interpolation: &str,
    observer: &str,
    illuminant: Option<SpectrumParts>,
    shape: (f64, f64, f64),
    scale: &str,
    k: Option<f64>,
) -> Out<'py> {
    let method = Interpolation::from_name(interpolation).map_err(to_py_err)?;
    let observer = Observer::from_name(observer).map_err(to_py_err)?;
    let scale = match k {
        Some(k) => Scale::Constant(k),
        None => Scale::from_name(scale).map_err(to_py_err)?,
    };
    let shape = SpectralShape { start: shape.0, end: shape.1, step: shape.2 };
    let illuminant = single_spectrum(illuminant)?;
    let v = input(&values, Some(wavelengths.len()), "spectral values")?;
    let out = detach(py, || {
        TristimulusWeights::cached(&wavelengths, method, observer, illuminant.as_ref(), shape, scale)
            .map(|w| w.apply(v.data()))
    });
    output(py, out.map_err(to_py_err)?, v.lead(), Some(3))
}

/// ASTM E308 XYZ `(..., 3)` (0–1) of spectra `values (..., n)` on `wavelengths`.
#[pyfunction]
#[pyo3(signature = (wavelengths, values, interpolation, observer, illuminant, use_practice_range, mi_5nm_omission_method, mi_20nm_interpolation_method, k=None))]
#[allow(clippy::too_many_arguments)]
fn sd_to_xyz_astm_e308<'py>(
    py: Python<'py>,
    wavelengths: Vec<f64>,
    values: PyReadonlyArrayDyn<'py, f64>,
    interpolation: &str,
    observer: &str,
    illuminant: Option<SpectrumParts>,
    use_practice_range: bool,
    mi_5nm_omission_method: bool,
    mi_20nm_interpolation_method: bool,
    k: Option<f64>,
) -> Out<'py> {
    use chromata::colorimetry::astm::E308Options;
    let method = Interpolation::from_name(interpolation).map_err(to_py_err)?;
    let observer = Observer::from_name(observer).map_err(to_py_err)?;
    let illuminant = single_spectrum(illuminant)?;
    let options = E308Options { use_practice_range, mi_5nm_omission_method, mi_20nm_interpolation_method };
    let v = input(&values, Some(wavelengths.len()), "spectral values")?;
    let out = detach(py, || {
        TristimulusWeights::astm_e308(&wavelengths, method, observer, illuminant.as_ref(), options, k)
            .map(|w| w.apply(v.data()))
    });
    output(py, out.map_err(to_py_err)?, v.lead(), Some(3))
}

/// ASTM E2022 weighting factors `(rows, 3)` for `interval` over [start, end] (1 nm observer and
/// illuminant), scaled by `k` (default: Σ W_y = 100).
#[pyfunction]
#[pyo3(signature = (observer, illuminant, start, end, interval, k=None))]
fn weighting_factors_astm_e2022<'py>(
    py: Python<'py>,
    observer: &str,
    illuminant: Option<SpectrumParts>,
    start: f64,
    end: f64,
    interval: usize,
    k: Option<f64>,
) -> Out<'py> {
    use chromata::colorimetry::astm;
    let o = Observer::from_name(observer).map_err(to_py_err)?;
    let t = o.table();
    let (lo, hi) = (t.wavelengths[0], *t.wavelengths.last().unwrap_or(&0.0));
    if !(start >= lo && end <= hi && end > start && start.fract() == 0.0 && end.fract() == 0.0) {
        return Err(pyo3::exceptions::PyValueError::new_err(format!(
            "the range must be whole nm within the observer's {lo}–{hi} nm, got {start}–{end}"
        )));
    }
    let ill = single_spectrum(illuminant)?;
    let w = astm::one_nm_tables(o, ill.as_ref(), (start, end))
        .and_then(|(cmf, s)| astm::weighting_factors_e2022(&cmf, &s, interval, k));
    let w = w.map_err(to_py_err)?;
    let rows = w.len();
    output(py, w.into_iter().flatten().collect(), &[rows], Some(3))
}

/// ASTM E2022's Lagrange coefficients `(interval − 1, 4 or 3)`: "inner" or "boundary".
#[pyfunction]
fn lagrange_coefficients_astm_e2022<'py>(py: Python<'py>, interval: usize, inner: bool) -> Out<'py> {
    let rows = chromata::colorimetry::astm::lagrange_table(interval, inner);
    let (n, width) = (rows.len(), if inner { 4 } else { 3 });
    output(py, rows.into_iter().flatten().collect(), &[n], Some(width))
}

/// The CIE-tabulated (x, y) of a named illuminant, or None where the CIE tabulates none.
#[pyfunction]
fn tabulated_white_point(name: &str, observer: &str) -> PyResult<Option<(f64, f64)>> {
    let o = Observer::from_name(observer).map_err(to_py_err)?;
    Ok(ill::tabulated_white_point(name, o).map_err(to_py_err)?.map(|[x, y]| (x, y)))
}

/// CIE 015:2018's tabulated XYZ (Y = 100) of a named illuminant, or None where it tabulates none.
#[pyfunction]
fn tabulated_tristimulus(name: &str, observer: &str) -> PyResult<Option<(f64, f64, f64)>> {
    let o = Observer::from_name(observer).map_err(to_py_err)?;
    Ok(ill::tabulated_tristimulus(name, o).map_err(to_py_err)?.map(|[x, y, z]| (x, y, z)))
}

/// The illuminants with CIE 015:2018 tabulated tristimulus values.
#[pyfunction]
fn tabulated_tristimulus_names() -> Vec<&'static str> {
    ill::tabulated_tristimulus_names()
}

/// A lamp's published (x, y), or None for an observer its source did not publish.
#[pyfunction]
fn light_source_chromaticity(name: &str, observer: &str) -> PyResult<Option<(f64, f64)>> {
    let o = Observer::from_name(observer).map_err(to_py_err)?;
    let xy = chromata::spectral::light_sources::published_chromaticity(name, o).map_err(to_py_err)?;
    Ok(xy.map(|[x, y]| (x, y)))
}

/// The tabulated optimal colour stimuli xyY (Y in %) under "A", "C" or "D65", `(n, 3)`.
#[pyfunction]
fn optimal_colour_stimuli<'py>(py: Python<'py>, illuminant: &str) -> Out<'py> {
    let v = chromata::colorimetry::solid::optimal_colour_stimuli(illuminant).map_err(to_py_err)?;
    let n = v.len();
    output(py, v.into_iter().flatten().collect(), &[n], Some(3))
}

/// Adds this domain's functions and classes to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(xyz_to_xy, m)?)?;
    m.add_function(wrap_pyfunction!(xyz_to_xyy, m)?)?;
    for f in [
        wrap_pyfunction!(xyz_to_ucs, m)?,
        wrap_pyfunction!(ucs_to_xyz, m)?,
        wrap_pyfunction!(ucs_to_uv, m)?,
        wrap_pyfunction!(uv_to_ucs, m)?,
        wrap_pyfunction!(xyz_to_uvv, m)?,
        wrap_pyfunction!(uvv_to_xyz, m)?,
    ] {
        m.add_function(f)?;
    }
    m.add_function(wrap_pyfunction!(xyy_to_xyz, m)?)?;
    m.add_function(wrap_pyfunction!(xy_to_xyz, m)?)?;
    m.add_function(wrap_pyfunction!(xy_to_uv, m)?)?;
    m.add_function(wrap_pyfunction!(uv_to_xy, m)?)?;
    m.add_function(wrap_pyfunction!(xyz_to_uv, m)?)?;
    m.add_function(wrap_pyfunction!(xy_to_upvp, m)?)?;
    m.add_function(wrap_pyfunction!(upvp_to_xy, m)?)?;
    m.add_function(wrap_pyfunction!(xyz_to_upvp, m)?)?;
    m.add_function(wrap_pyfunction!(xyz_to_lab, m)?)?;
    m.add_function(wrap_pyfunction!(xyy_to_xy, m)?)?;
    m.add_function(wrap_pyfunction!(xy_to_xyy, m)?)?;
    m.add_function(wrap_pyfunction!(xy_to_z, m)?)?;
    m.add_function(wrap_pyfunction!(lab_to_lch, m)?)?;
    m.add_function(wrap_pyfunction!(lch_to_lab, m)?)?;
    m.add_function(wrap_pyfunction!(xyz_to_luv, m)?)?;
    m.add_function(wrap_pyfunction!(uniform_space, m)?)?;
    m.add_function(wrap_pyfunction!(within_mesh, m)?)?;
    m.add_function(wrap_pyfunction!(luv_to_xyz, m)?)?;
    m.add_function(wrap_pyfunction!(luv_to_upvp, m)?)?;
    m.add_function(wrap_pyfunction!(upvp_l_to_luv, m)?)?;
    m.add_function(wrap_pyfunction!(xyz_to_uvw, m)?)?;
    m.add_function(wrap_pyfunction!(uvw_to_xyz, m)?)?;
    m.add_function(wrap_pyfunction!(dominant_wavelength, m)?)?;
    m.add_function(wrap_pyfunction!(purity, m)?)?;
    m.add_function(wrap_pyfunction!(photometry, m)?)?;
    m.add_function(wrap_pyfunction!(luminous_efficiency_function, m)?)?;
    m.add_function(wrap_pyfunction!(mesopic_weighting, m)?)?;
    m.add_function(wrap_pyfunction!(lightness_model, m)?)?;
    m.add_function(wrap_pyfunction!(lightness_model_rows, m)?)?;
    m.add_function(wrap_pyfunction!(gaussians, m)?)?;
    m.add_function(wrap_pyfunction!(within, m)?)?;
    m.add_function(wrap_pyfunction!(multi_leds, m)?)?;
    m.add_function(wrap_pyfunction!(lab_to_xyz, m)?)?;
    m.add_function(wrap_pyfunction!(delta_e, m)?)?;
    m.add_function(wrap_pyfunction!(sd_to_xyz, m)?)?;
    m.add_function(wrap_pyfunction!(sd_to_xyz_astm_e308, m)?)?;
    m.add_function(wrap_pyfunction!(outer_surface, m)?)?;
    m.add_function(wrap_pyfunction!(pulse_waves, m)?)?;
    m.add_function(wrap_pyfunction!(weighting_factors_astm_e2022, m)?)?;
    m.add_function(wrap_pyfunction!(lagrange_coefficients_astm_e2022, m)?)?;
    m.add_function(wrap_pyfunction!(cmf_transformation, m)?)?;
    m.add_function(wrap_pyfunction!(surface_index, m)?)?;
    m.add_function(wrap_pyfunction!(astm_e313_coefficients, m)?)?;
    m.add_function(wrap_pyfunction!(named_lef, m)?)?;
    m.add_function(wrap_pyfunction!(lef_names, m)?)?;
    m.add_function(wrap_pyfunction!(canonical_lef, m)?)?;
    m.add_function(wrap_pyfunction!(tabulated_white_point, m)?)?;
    m.add_function(wrap_pyfunction!(tabulated_tristimulus, m)?)?;
    m.add_function(wrap_pyfunction!(tabulated_tristimulus_names, m)?)?;
    m.add_function(wrap_pyfunction!(light_source_chromaticity, m)?)?;
    m.add_function(wrap_pyfunction!(optimal_colour_stimuli, m)?)?;
    Ok(())
}
