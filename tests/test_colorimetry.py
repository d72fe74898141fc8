"""Observers, illuminants, integration to XYZ, chromaticity, CIELAB and ΔE."""

import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import chromata as c

FIVE_NM = (380, 780, 5)

# CIE 015:2004 Table T.3: white points of the CIE illuminants, computed by the CIE at 5 nm over
# 380–780 nm — except the 10° D65 entry (0.31382, 0.33100), computed at 1 nm; at 5 nm it is
# (0.31381, 0.33098), which is what this table holds.
CIE_WHITE_POINTS = {
    "CIE 1931 2": {
        "A": (0.44758, 0.40745),
        "C": (0.31006, 0.31616),
        "D50": (0.34567, 0.35851),
        "D55": (0.33243, 0.34744),
        "D65": (0.31272, 0.32903),
        "D75": (0.29903, 0.31488),
    },
    "CIE 1964 10": {
        "A": (0.45117, 0.40594),
        "C": (0.31039, 0.31905),
        "D50": (0.34773, 0.35952),
        "D55": (0.33412, 0.34877),
        "D65": (0.31381, 0.33098),
        "D75": (0.29968, 0.31740),
    },
}


@pytest.mark.parametrize("observer", list(CIE_WHITE_POINTS))
@pytest.mark.parametrize("name", ["A", "C", "D50", "D55", "D65", "D75"])
def test_white_points_equal_cie_015_2004_at_5nm(observer, name):
    xy = c.sd_white_point(c.illuminant(name), observer, shape=FIVE_NM)
    assert tuple(np.round(xy, 5)) == CIE_WHITE_POINTS[observer][name]


def test_tabulated_white_points():
    # CIE 015:2004 Table T.3.
    assert tuple(c.white_point("D65")) == (0.31272, 0.32903)
    assert tuple(c.white_point("A")) == (0.44758, 0.40745)
    assert tuple(c.white_point("d65", "CIE 1964 10")) == (0.31382, 0.33100)
    np.testing.assert_array_equal(c.white_point("E"), [1 / 3, 1 / 3])


@pytest.mark.parametrize("name", [n for n in c.ILLUMINANTS if n[:2] in ("FL", "HP", "LE")])
def test_tabulated_lamp_white_points_agree_with_their_spectra(name):
    # The 4-decimal 2° values of CIE 015:2004/2018 against an independent computation from the
    # tabulated SPD (5 nm, 380–780 nm): equal to the table's rounding (5e-5), plus a little
    # for the CIE's own rounding of the SPDs.
    tab = c.white_point(name)
    computed = c.sd_white_point(c.illuminant(name), shape=FIVE_NM)
    assert np.abs(tab - computed).max() < 6e-5


def test_untabulated_white_point_is_computed_from_the_spectrum():
    xy = c.white_point("LED-B3", "CIE 1964 10")
    np.testing.assert_allclose(xy, c.sd_white_point(c.illuminant("LED-B3"), "CIE 1964 10", FIVE_NM), atol=0)


@pytest.mark.parametrize("name, nominal", [("D50", 5000), ("D55", 5500), ("D65", 6500), ("D75", 7500)])
def test_daylight_rebuilds_the_tabulated_d_series(name, nominal):
    # CIE 015:2018 §3.1.3: the D illuminants are the daylight model at nominal × 1.4388/1.4380.
    d = c.daylight(nominal * 1.4388 / 1.4380)
    tab = c.illuminant(name)
    on_tab = d.interpolate(tab.wavelengths).values
    assert np.abs(on_tab - tab.values).max() <= 1e-3


def test_daylight_array_and_range():
    d = c.daylight([[5000, 6500], [7000, 9000]])
    assert d.shape == (2, 2) and d.interpolation == "Linear"
    with pytest.warns(c.ChromataWarning, match="4000–25000"):
        d = c.daylight([3000, 6500, 30000])
    assert np.isnan(d.values[0]).all() and np.isnan(d.values[2]).all() and np.isfinite(d.values[1]).all()
    d1 = c.daylight(6504, wavelengths=np.arange(400, 701, 1.0))
    assert d1.wavelengths[1] == 401


def test_daylight_chromaticity_follows_the_cie_formula():
    # Independent check: the daylight SPD's xy (summed at 5 nm, 380–780 nm, like CIE 015) is
    # the daylight locus point x_D = f(T), y_D = −3x² + 2.87x − 0.275 (CIE 015:2018 eq. 3.3–3.4)
    # up to the rounding of M1, M2 to three decimals.
    T = 6504.0
    x = -4.6070e9 / T**3 + 2.9678e6 / T**2 + 0.09911e3 / T + 0.244063
    y = -3.0 * x * x + 2.870 * x - 0.275
    xy = c.sd_white_point(c.daylight(T), shape=FIVE_NM)
    assert np.abs(xy - [x, y]).max() < 2e-4


def test_illuminant_a_formula_on_any_grid():
    wl = np.arange(360.0, 831.0, 0.5)
    a = c.illuminant("A", wavelengths=wl)
    # CIE 015:2018 eq. 3.1, written out here.
    c2 = 1.435e7
    expected = 100 * (560 / wl) ** 5 * (np.exp(c2 / (2848 * 560)) - 1) / (np.exp(c2 / (2848 * wl)) - 1)
    np.testing.assert_allclose(a.values, expected, rtol=1e-13)
    assert a.values[np.searchsorted(wl, 560)] == pytest.approx(100, abs=1e-12)


def test_unknown_names_list_what_is_allowed():
    with pytest.raises(ValueError, match=r'unknown illuminant "D66"; did you mean "D60" or "D65"\?; known: A, B, C, D50, D55, D60, D65'):
        c.illuminant("D66")
    with pytest.raises(ValueError, match="CIE 1931 2, CIE 1964 10, CIE 2015 2, CIE 2015 10"):
        c.observer("CIE 1931 3")
    assert c.observer("cie_1931-2").shape == (3,)
    assert c.illuminant("fl 3.10").values.shape == c.illuminant("FL3.10").values.shape


def test_observers():
    for name in c.OBSERVERS:
        cmf = c.observer(name)
        assert cmf.shape == (3,) and cmf.wavelengths[-1] == 830
    # CIE 015:2018 Table: ȳ(555 nm) = 1.0 for the 1931 observer.
    cmf = c.observer()
    assert cmf.values[1, np.searchsorted(cmf.wavelengths, 555)] == 1.0


def test_blackbody_is_plancks_law():
    wl = np.arange(380.0, 781.0, 10.0)
    T = np.array([1000.0, 2856.0, 6500.0, 1e5])
    got = c.blackbody(T, wl).values
    # CIE 015:2018 constants; radiance per nm.
    c1, c2 = 3.74177185e-16, 1.4388e-2
    lam = wl * 1e-9
    expected = c1 / np.pi / lam**5 / (np.exp(c2 / (lam * T[:, None])) - 1) * 1e-9
    np.testing.assert_allclose(got, expected, rtol=1e-12)
    bad = c.blackbody([0.0, -1.0, np.nan, np.inf], wl).values
    assert np.isnan(bad).all()


def test_blackbody_at_2856_K_is_close_to_illuminant_a():
    # A is a 2856 K Planckian radiator on the IPTS-48 scale (c2 = 1.435e-2): on today's c2 it is
    # 2848 × 1.4388/1.4350 ≈ 2855.5 K, so its xy sits within 1e-4 of a 2856 K black body.
    xy_bb = c.sd_white_point(c.blackbody(2856.0))
    xy_a = c.sd_white_point(c.illuminant("A", wavelengths=np.arange(360.0, 831.0)))
    assert np.abs(xy_bb - xy_a).max() < 1e-4


def test_sd_to_XYZ_scales():
    ill = c.illuminant("D65")
    flat = c.Spectrum(np.arange(380, 781, 5.0), np.ones(81))
    XYZ = c.sd_to_XYZ(flat, illuminant=ill)
    assert XYZ[1] == pytest.approx(1.0, abs=1e-14)
    # The white of a reflectance under D65 is D65's own white point.
    np.testing.assert_allclose(c.XYZ_to_xy(XYZ), c.sd_white_point(ill), atol=1e-14)
    # Lights: an equal-energy spectrum of value 1 has Y = 1 (relative) or 683 Σȳ (absolute).
    E = c.Spectrum([300.0, 900.0], [1.0, 1.0])
    assert c.sd_to_XYZ(E)[1] == pytest.approx(1.0, abs=1e-14)
    ybar = c.observer().values[1]
    assert c.sd_to_XYZ(E, scale="absolute")[1] == pytest.approx(683 * ybar.sum(), rel=1e-13)
    with pytest.raises(ValueError, match="relative, absolute"):
        c.sd_to_XYZ(E, scale="photometric")
    with pytest.raises(ValueError, match=r"\(start, end, step\)"):
        c.sd_to_XYZ(E, shape=(360, 830))
    with pytest.raises(ValueError, match="step > 0"):
        c.sd_to_XYZ(E, shape=(360, 830, 0))
    with pytest.raises(TypeError):
        c.sd_to_XYZ(np.ones(81))


def test_sd_to_XYZ_matches_colour_science_integration():
    # colour-science's "Integration" method (ASTM/CIE summation) with Sprague-interpolated
    # inputs is an independent implementation of the same CIE 015 computation. Its Y is
    # scaled to 100.
    colour = pytest.importorskip("colour")
    rng = np.random.default_rng(1)
    wl = np.arange(380.0, 781.0, 5.0)
    refl = rng.uniform(0.05, 0.95, (5, wl.size))
    fl2 = c.illuminant("FL2")
    sd_ill = colour.SpectralDistribution(dict(zip(fl2.wavelengths, fl2.values)))
    cmfs = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]
    shape = colour.SpectralShape(360, 830, 1)
    for r in refl:
        sd = colour.SpectralDistribution(dict(zip(wl, r)))
        ref = colour.sd_to_XYZ(sd, cmfs, sd_ill, method="Integration", shape=shape) / 100
        ours = c.sd_to_XYZ(c.Spectrum(wl, r), illuminant=fl2)
        np.testing.assert_allclose(ours, ref, atol=1e-12)


def test_sd_to_XYZ_batch_equals_single_and_nan_stays_local():
    wl = np.arange(380.0, 781.0, 5.0)
    rng = np.random.default_rng(2)
    values = rng.uniform(0, 1, (4, 3, wl.size))
    values[1, 2, 10] = np.nan
    batch = c.sd_to_XYZ(c.Spectrum(wl, values), illuminant="D65")
    assert batch.shape == (4, 3, 3)
    assert np.isnan(batch[1, 2]).all() and np.isfinite(np.delete(batch.reshape(-1, 3), 5, 0)).all()
    single = c.sd_to_XYZ(c.Spectrum(wl, values[3, 1]), illuminant="D65")
    np.testing.assert_allclose(batch[3, 1], single, rtol=1e-15)


def test_sd_to_XYZ_large_batch_parallel_path_is_correct():
    # Past the parallel threshold, results equal a float64 matrix product with the weights.
    wl = np.arange(380.0, 781.0, 5.0)
    rng = np.random.default_rng(3)
    values = rng.uniform(0, 1, (20000, wl.size))
    XYZ = c.sd_to_XYZ(c.Spectrum(wl, values), illuminant="D65", shape=FIVE_NM)
    ill = c.illuminant("D65").interpolate(wl).values
    cmf = c.observer().interpolate(wl).values
    w = (ill * cmf) / (ill * cmf[1]).sum()
    np.testing.assert_allclose(XYZ, values @ w.T, rtol=1e-12)


# -- conversions -----------------------------------------------------------------------------

finite_xy = st.tuples(st.floats(0.01, 0.8), st.floats(0.01, 0.85))


@settings(max_examples=300, deadline=None)
@given(finite_xy, st.floats(1e-3, 1e3))
def test_round_trips(xy, Y):
    xy = np.array(xy)
    np.testing.assert_allclose(c.uv_to_xy(c.xy_to_uv(xy)), xy, atol=1e-12, rtol=0)
    np.testing.assert_allclose(c.upvp_to_xy(c.xy_to_upvp(xy)), xy, atol=1e-12, rtol=0)
    XYZ = c.xyY_to_XYZ([*xy, Y])
    np.testing.assert_allclose(c.XYZ_to_xyY(XYZ), [*xy, Y], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(c.XYZ_to_xy(c.xy_to_XYZ(xy)), xy, atol=1e-12, rtol=0)
    np.testing.assert_allclose(c.XYZ_to_uv(XYZ), c.xy_to_uv(xy), atol=1e-12, rtol=0)
    np.testing.assert_allclose(c.XYZ_to_upvp(XYZ), c.xy_to_upvp(xy), atol=1e-12, rtol=0)
    Lab = c.XYZ_to_Lab(XYZ / (Y * 1.5))
    np.testing.assert_allclose(c.Lab_to_XYZ(Lab), XYZ / (Y * 1.5), atol=1e-12, rtol=0)


def test_conversion_formulas():
    # CIE 015:2018 §8.1: u′ = u, v′ = 1.5 v; CIE 1960 uv of D65.
    xy = np.array([0.31272, 0.32903])
    d = -2 * xy[0] + 12 * xy[1] + 3
    np.testing.assert_allclose(c.xy_to_uv(xy), [4 * xy[0] / d, 6 * xy[1] / d], rtol=1e-15)
    np.testing.assert_allclose(c.xy_to_upvp(xy), [4 * xy[0] / d, 9 * xy[1] / d], rtol=1e-15)
    assert c.xy_to_Luv_uv is c.xy_to_upvp


def test_lab_of_white_and_known_value():
    white = c.xy_to_XYZ(c.white_point("D65"))
    np.testing.assert_allclose(c.XYZ_to_Lab(white), [100, 0, 0], atol=1e-12)
    # Independent: CIE 015:2018 §8.2.1 formulas written out for one colour.
    XYZ = np.array([0.2, 0.15, 0.4])
    f = lambda t: np.where(t > 216 / 24389, np.cbrt(t), (24389 / 27 * t + 16) / 116)
    fx, fy, fz = f(XYZ / white)
    np.testing.assert_allclose(c.XYZ_to_Lab(XYZ, "D65"), [116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)], rtol=1e-14)
    np.testing.assert_allclose(c.XYZ_to_Lab(XYZ, white), c.XYZ_to_Lab(XYZ, c.white_point("D65")), rtol=1e-15)
    with pytest.raises(ValueError, match="white"):
        c.XYZ_to_Lab(XYZ, [1, 2, 3, 4])


def test_ciede2000_sharma_2005(data_dir):
    # Sharma, Wu & Dalal (2005) Table 1: all 34 pairs, to the table's 4 decimals, both orders.
    t = np.loadtxt(data_dir / "sharma2005_ciede2000.csv", delimiter=",", comments="#")
    assert t.shape == (34, 7)
    np.testing.assert_allclose(c.delta_E(t[:, :3], t[:, 3:6]), t[:, 6], atol=1e-4, rtol=0)
    np.testing.assert_allclose(c.delta_E(t[:, 3:6], t[:, :3]), t[:, 6], atol=1e-4, rtol=0)


def test_delta_e_1976_and_1994():
    a, b = np.array([50.0, 2.5, 0.0]), np.array([73.0, 25.0, -18.0])
    assert c.delta_E(a, b, "CIE 1976") == pytest.approx(np.linalg.norm(a - b), rel=1e-15)
    # CIE 116-1995 written out (graphic arts: kL = 1, K1 = 0.045, K2 = 0.015).
    C1, C2 = np.hypot(*a[1:]), np.hypot(*b[1:])
    dH2 = (a[1] - b[1]) ** 2 + (a[2] - b[2]) ** 2 - (C1 - C2) ** 2
    expected = np.sqrt((a[0] - b[0]) ** 2 + ((C1 - C2) / (1 + 0.045 * C1)) ** 2 + dH2 / (1 + 0.015 * C1) ** 2)
    assert c.delta_E(a, b, "cie-1994") == pytest.approx(expected, rel=1e-14)
    assert c.delta_E(a, b, "CIE 1994", textiles=True) != c.delta_E(a, b, "CIE 1994")
    # Broadcasting one colour against many.
    assert c.delta_E(a, np.stack([a, b, b])).shape == (3,)
    with pytest.raises(ValueError, match="CIE 2000, CIE 1976, CIE 1994"):
        c.delta_E(a, b, "CMC")


# -- arrays: layouts, dtypes, bad shapes, NaN ----------------------------------------------

CONVERSIONS = [
    (c.XYZ_to_xy, 3),
    (c.XYZ_to_xyY, 3),
    (c.xyY_to_XYZ, 3),
    (c.xy_to_XYZ, 2),
    (c.xy_to_uv, 2),
    (c.uv_to_xy, 2),
    (c.XYZ_to_uv, 3),
    (c.xy_to_upvp, 2),
    (c.upvp_to_xy, 2),
    (c.XYZ_to_upvp, 3),
    (c.XYZ_to_Lab, 3),
    (c.Lab_to_XYZ, 3),
]


@pytest.mark.parametrize("fn, k", CONVERSIONS)
def test_layouts_and_dtypes_give_identical_results(fn, k):
    rng = np.random.default_rng(4)
    a = rng.uniform(0.05, 0.6, (6, 5, k))
    ref = fn(np.ascontiguousarray(a))
    np.testing.assert_array_equal(fn(np.asfortranarray(a)), ref)
    big = rng.uniform(0.05, 0.6, (12, 10, 2 * k))
    strided = big[::2, ::2, ::2]
    np.testing.assert_array_equal(fn(strided), fn(np.ascontiguousarray(strided)))
    ro = a.copy()
    ro.flags.writeable = False
    np.testing.assert_array_equal(fn(ro), ref)
    # Every rank the native copy into C order handles with a fixed dimension (1–4 axes) and
    # the general path (5), reversed axes and a column slice of a wider array (RGBA → RGB).
    for shape in [(k,), (7, k), (3, 4, k), (2, 3, 4, k), (2, 2, 3, 2, k)]:
        x = rng.uniform(0.05, 0.6, shape)
        want = fn(np.ascontiguousarray(x))
        np.testing.assert_array_equal(fn(np.asfortranarray(x)), want)
        np.testing.assert_array_equal(fn(x[::-1].copy()[::-1]), want)
        wide = np.concatenate([x, x[..., :1]], axis=-1)
        np.testing.assert_array_equal(fn(wide[..., :k]), want)
    a32 = a.astype(np.float32)
    np.testing.assert_array_equal(fn(a32), fn(a32.astype(np.float64)))
    assert fn(a32).dtype == np.float64
    assert fn(a[0, 0].tolist()).shape == ref.shape[-1:]


@pytest.mark.parametrize("fn, k", CONVERSIONS)
def test_wrong_shapes_and_nan(fn, k):
    with pytest.raises(ValueError, match=rf"shape \(\.\.\., {k}\)"):
        fn(np.ones((4, k + 1)))
    with pytest.raises(ValueError):
        fn(5.0)
    with pytest.raises(ValueError, match="numeric"):
        fn(["a"] * k)
    a = np.full((3, k), 0.3)
    a[1, 0] = np.nan
    out = fn(a)
    assert np.isnan(out[1]).any() and np.isfinite(out[[0, 2]]).all()


def test_empty_arrays():
    assert c.XYZ_to_xy(np.zeros((0, 3))).shape == (0, 2)


def test_no_warnings_on_clean_paths():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        c.sd_to_XYZ(c.illuminant("D65"))
        c.daylight(6500)


# --- Planck's law with colour-science's signature (planck_law, sd_blackbody, Rayleigh–Jeans) ---


def test_planck_law_is_colours_with_cie_constants():
    """colour's planck_law with our defaults is the reference (its formula, numpy); chromata's
    default c1 is CIE 015:2018's 3.74177185e-16 where colour's is 3.741771e-16, so the default
    results are in exactly that ratio."""
    colour = pytest.importorskip("colour")
    rng = np.random.default_rng(7)
    wl = rng.uniform(100e-9, 20000e-9, 100)
    t = rng.uniform(500.0, 30000.0, 100)
    ours = c.planck_law(wl, t)
    theirs = colour.colorimetry.planck_law(wl, t)
    assert ours.shape == (100, 100)
    np.testing.assert_allclose(ours / theirs, 3.74177185 / 3.741771, rtol=1e-12)
    for n in (1.0, 1.00028, 1.5):
        np.testing.assert_allclose(c.planck_law(wl, t, 3.741771e-16, 1.4388e-2, n), colour.colorimetry.planck_law(wl, t, n=n), rtol=1e-12)
    # colour's layout: raveled, then squeezed; a float for one of each.
    assert isinstance(c.planck_law(500e-9, 5500), float)
    assert c.planck_law(np.full((2, 3), 500e-9), [5000, 6000]).shape == (6, 2)


def test_planck_law_bad_elements_are_nan_and_bad_constants_are_refused():
    out = c.planck_law([500e-9, 0.0, -1e-9, np.nan, 600e-9], [5500.0])
    assert np.isfinite(out[[0, 4]]).all() and np.isnan(out[1:4]).all()
    assert np.isnan(c.planck_law(500e-9, [0.0, -1.0, np.inf])).all()
    for bad in (dict(c1=0.0), dict(c2=-1.0), dict(n=np.nan)):
        with pytest.raises(ValueError, match="must be finite and positive"):
            c.planck_law(500e-9, 5500, **bad)


def test_sd_blackbody_is_blackbody_and_its_medium():
    bb = c.blackbody([2856.0, 6504.0])
    sd = c.sd_blackbody([2856.0, 6504.0])
    assert np.array_equal(sd.wavelengths, bb.wavelengths) and np.array_equal(sd.values, bb.values)
    # n³·L₁(nλ): the radiance in a medium from vacuum's (the exponent c2/(nλT) is vacuum's at nλ).
    n = 1.33
    inside = c.sd_blackbody(5000.0, (400, 700, 10), n=n).values
    vacuum = c.planck_law(np.arange(400, 701, 10) * 1e-9 * n, 5000.0) * 1e-9 * n**3
    np.testing.assert_allclose(inside, vacuum, rtol=1e-13)


def test_rayleigh_jeans_against_colour_and_planck():
    colour = pytest.importorskip("colour")
    rng = np.random.default_rng(8)
    wl, t = rng.uniform(1e-7, 1e-3, 200), rng.uniform(100.0, 3e4, 50)
    # colour uses k_B = 1.38065e-23; the SI's exact value is 1.380649e-23.
    np.testing.assert_allclose(c.rayleigh_jeans_law(wl, t) * (1.38065 / 1.380649), colour.colorimetry.rayleigh_jeans_law(wl, t), rtol=1e-12)
    # Planck's long-wavelength limit: ratio → c2/(hc/k) (CIE's c2 is ITS-90's 1.4388e-2) at λT ≫ c2.
    hc_over_k = 6.62607015e-34 * 299792458.0 / 1.380649e-23
    ratio = c.rayleigh_jeans_law(1.0, 1e4) / c.planck_law(1.0, 1e4)
    assert abs(ratio / (1.4388e-2 / hc_over_k * (2 * np.pi * 6.62607015e-34 * 299792458.0**2 / 3.74177185e-16)) - 1) < 1e-6
    sd = c.sd_rayleigh_jeans([3000.0, 6000.0], (500, 600, 50))
    assert sd.shape == (2,) and sd.values.shape == (2, 3)
    np.testing.assert_allclose(sd.values[1], c.rayleigh_jeans_law(np.array([500, 550, 600]) * 1e-9, 6000.0) * 1e-9, rtol=1e-15)


def test_sd_CIE_standard_illuminant_A_is_the_formula():
    # CIE 015:2018 Table 1 (illuminant A at 5 nm, formula values): 380 nm 9.7951, 780 nm 241.675.
    sd = c.sd_CIE_standard_illuminant_A((380, 780, 400))
    np.testing.assert_allclose(sd.values, [9.7951, 241.675], atol=5e-4)
    assert c.sd_CIE_standard_illuminant_A().wavelengths[[0, -1]].tolist() == [360.0, 830.0]


# --- colour-science's wavelength_to_XYZ and named collections ---


@pytest.mark.parametrize("name", ["CIE 1931 2", "CIE 1964 10", "CIE 2015 2", "CIE 2015 10"])
def test_wavelength_to_XYZ_against_colour(name):
    colour = pytest.importorskip("colour")
    cmfs = colour.MSDS_CMFS[f"{name} Degree Standard Observer"]
    lo, hi = cmfs.shape.start, cmfs.shape.end
    w = np.random.default_rng(3).uniform(lo, hi, 10_000)
    np.testing.assert_allclose(c.wavelength_to_XYZ(w, name), colour.wavelength_to_XYZ(w, cmfs), atol=1e-12)
    np.testing.assert_allclose(c.wavelength_to_XYZ(w, cmfs), colour.wavelength_to_XYZ(w, cmfs), atol=1e-12)  # colour's object
    out = c.wavelength_to_XYZ([[lo - 1, hi], [np.nan, hi + 0.5]], name)
    assert out.shape == (2, 2, 3)
    assert np.isnan(out[0, 0]).all() and np.isfinite(out[0, 1]).all() and np.isnan(out[1]).all()


def test_named_collections_are_chromatas_functions_and_colours_data():
    colour = pytest.importorskip("colour")
    assert list(c.SDS_ILLUMINANTS) == list(c.ILLUMINANTS) and len(c.MSDS_CMFS) == 4
    for name in c.ILLUMINANTS:
        if name == "E":  # chromata's E is 1, colour's 100 (both arbitrary: a relative distribution)
            continue
        ours, theirs = c.SDS_ILLUMINANTS[name], colour.SDS_ILLUMINANTS[name]
        common, i, j = np.intersect1d(ours.wavelengths, theirs.wavelengths, return_indices=True)
        assert common.size > (20 if name.startswith("ISO 7589") else 50), name  # ISO 7589: 10 nm
        # the same CIE tables (colour's C and B carry their CIE 015 values to fewer decimals)
        np.testing.assert_allclose(ours.values[i], theirs.values[j], rtol=1e-4, atol=1e-3, err_msg=name)
    np.testing.assert_array_equal(c.MSDS_CMFS["cie_2_1931"].values, c.observer("CIE 1931 2").values)
    np.testing.assert_array_equal(c.MSDS_CMFS["CIE 1964 10 Degree Standard Observer"].values.T, colour.MSDS_CMFS["cie_10_1964"].values)
    assert c.CCS_ILLUMINANTS["CIE 1931 2 Degree Standard Observer"]["d65"].tolist() == [0.31272, 0.32903]  # CIE 015 T.3
    for obs, key in (("CIE 1931 2", "CIE 1931 2 Degree Standard Observer"), ("CIE 1964 10", "CIE 1964 10 Degree Standard Observer")):
        for name in ("A", "C", "D50", "D55", "D75", "FL2", "FL11"):
            # (the 10° lamps: chromata sums their spectra at 5 nm as the CIE does; colour's
            # 10° lamp values, of no stated source, are up to 1.0e-4 away)
            tol = 2e-4 if obs == "CIE 1964 10" and name.startswith("FL") else 6e-5
            np.testing.assert_allclose(c.CCS_ILLUMINANTS[obs][name], colour.CCS_ILLUMINANTS[key][name], atol=tol, err_msg=name)
    assert "FL2" in c.SDS_ILLUMINANTS and "fl 2" in c.SDS_ILLUMINANTS and "D60" in c.SDS_ILLUMINANTS and "ISO 7589 Photoflood" in c.SDS_ILLUMINANTS
    with pytest.raises(KeyError, match='did you mean "D60" or "D65"'):
        c.SDS_ILLUMINANTS["D6"]
    with pytest.raises(KeyError, match="observer"):
        c.CCS_ILLUMINANTS["CIE 1931 3"]


def test_cie_1960_ucs_against_colour():
    """colour-science's CIE 1960 UCS functions on 10⁴ random inputs, and round trips."""
    colour = pytest.importorskip("colour")
    rng = np.random.default_rng(21)
    XYZ = rng.uniform(0.01, 1.0, (10_000, 3))
    uv = rng.uniform(0.05, 0.4, (10_000, 2))
    pairs = [
        (c.XYZ_to_UCS(XYZ), colour.XYZ_to_UCS(XYZ)),
        (c.UCS_to_XYZ(XYZ), colour.UCS_to_XYZ(XYZ)),
        (c.UCS_to_uv(XYZ), colour.UCS_to_uv(XYZ)),
        (c.uv_to_UCS(uv, 0.37), colour.uv_to_UCS(uv, 0.37)),
        (c.XYZ_to_CIE1960UCS(XYZ), colour.XYZ_to_CIE1960UCS(XYZ)),
        (c.CIE1960UCS_to_XYZ(np.concatenate([uv, XYZ[:, 1:2]], -1)), colour.CIE1960UCS_to_XYZ(np.concatenate([uv, XYZ[:, 1:2]], -1))),
        (c.UCS_uv_to_xy(uv), colour.UCS_uv_to_xy(uv)),
        (c.xy_to_UCS_uv(uv), colour.xy_to_UCS_uv(uv)),
    ]
    for k, (ours, theirs) in enumerate(pairs):
        np.testing.assert_allclose(ours, theirs, rtol=1e-12, atol=1e-14, err_msg=str(k))
    np.testing.assert_allclose(c.UCS_to_XYZ(c.XYZ_to_UCS(XYZ)), XYZ, atol=1e-15)
    np.testing.assert_allclose(c.CIE1960UCS_to_XYZ(c.XYZ_to_CIE1960UCS(XYZ)), XYZ, rtol=1e-13)
    # The same uv as the CIE 1960 formula from XYZ directly.
    np.testing.assert_allclose(c.UCS_to_uv(c.XYZ_to_UCS(XYZ)), c.XYZ_to_uv(XYZ), rtol=1e-14)
    assert np.isnan(c.UCS_to_uv([0.0, 0.0, 0.0])).all() and np.isnan(c.uv_to_UCS([0.2, 0.0])[[0, 2]]).all()


# --- bandpass correction, spectral uniformity, mesopic weighting ---------------------------------


def test_bandpass_correction_follows_stearns_and_differs_from_colour_where_colour_recurses():
    # Stearns & Stearns (1988): P_i = −α P′_{i−1} + (1 + 2α) P′_i − α P′_{i+1} from the measured P′.
    rng = np.random.default_rng(5)
    wl = np.arange(380.0, 781.0, 10.0)
    v = rng.uniform(0.05, 0.9, (3, wl.size))
    a = 0.083
    by_hand = np.empty_like(v)
    by_hand[:, 0] = (1 + a) * v[:, 0] - a * v[:, 1]
    by_hand[:, -1] = (1 + a) * v[:, -1] - a * v[:, -2]
    by_hand[:, 1:-1] = -a * v[:, :-2] + (1 + 2 * a) * v[:, 1:-1] - a * v[:, 2:]
    sd = c.Spectrum(wl, v)
    out = c.bandpass_correction_Stearns1988(sd)
    np.testing.assert_allclose(out.values, by_hand, rtol=1e-14)
    assert np.array_equal(sd.values, v)  # the input is not changed
    colour = pytest.importorskip("colour")
    theirs = colour.colorimetry.bandpass_correction_Stearns1988(colour.SpectralDistribution(v[0], wl))
    # colour-science updates in place: its first value agrees, the next ones use corrected neighbours.
    assert abs(theirs.values[0] - out.values[0, 0]) < 1e-15 and abs(theirs.values[1] - out.values[0, 1]) > 1e-6
    with pytest.raises(ValueError, match="Stearns 1988"):
        c.bandpass_correction(sd, "Stearns")


def test_spectral_uniformity_against_colour():
    colour = pytest.importorskip("colour")
    rng = np.random.default_rng(6)
    wl = np.arange(380.0, 781.0, 5.0)
    v = np.cumsum(rng.normal(0, 0.01, (20, wl.size)), axis=1) + 0.5
    msds = colour.MultiSpectralDistributions(v.T, wl)
    for second in (False, True):
        theirs = colour.colorimetry.spectral_uniformity(msds, second)
        np.testing.assert_allclose(c.spectral_uniformity(c.Spectrum(wl, v), second), theirs, rtol=1e-12)
        sds = [c.Spectrum(wl, row) for row in v]
        np.testing.assert_allclose(c.spectral_uniformity(sds, second), theirs, rtol=1e-12)
    # A flat spectrum is perfectly uniform.
    assert np.all(c.spectral_uniformity(c.Spectrum(wl, np.full(wl.size, 0.4))) == 0)
    with pytest.raises(ValueError, match="uniformly sampled"):
        c.spectral_uniformity(c.Spectrum([400.0, 410.0, 430.0], [0.1, 0.2, 0.3]))


def test_mesopic_weighting_against_colour_and_nan():
    from colour.colorimetry import mesopic_weighting_function

    w = np.random.default_rng(8).uniform(380, 780, 5000)
    for L_p in (0.005, 0.3, 5.0):
        for source in ("Blue Heavy", "Red Heavy"):
            for method in ("MOVE", "LRC"):
                np.testing.assert_allclose(
                    c.mesopic_weighting_function(w, L_p, source, method), mesopic_weighting_function(w, L_p, source, method), atol=1e-14
                )
    out = c.mesopic_weighting_function(np.array([np.nan, np.inf, 200.0, 900.0, 555.0]), 1.0)
    assert np.isnan(out[0]) and np.isnan(out[1]) and out[2] == 0 and out[3] == 0 and 0.8 < out[4] < 1
    with pytest.raises(ValueError, match="not supported"):
        c.mesopic_weighting_function(555, 1.0, photopic_lef=c.luminous_efficiency_function())


def test_lightness_and_luminance_dispatchers_against_colour():
    colour = pytest.importorskip("colour")
    Y = np.random.default_rng(10).uniform(0.5, 100, 10_000)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for method in c.LIGHTNESS_METHODS:
            np.testing.assert_allclose(c.lightness(Y, method), colour.colorimetry.lightness(Y, method), rtol=1e-12, err_msg=method)
        for method in c.LUMINANCE_METHODS:
            L = np.asarray(colour.colorimetry.lightness(Y, "CIE 1976" if method in ("Newhall 1943", "ASTM D1535") else method))
            np.testing.assert_allclose(c.luminance(L, method), colour.colorimetry.luminance(L, method), rtol=1e-11, err_msg=method)
        # Each lightness and its luminance give Y back.
        for method in ("CIE 1976", "Fairchild 2010", "Fairchild 2011", "Abebe 2017"):
            np.testing.assert_allclose(c.luminance(c.lightness(Y, method), method), Y, rtol=1e-10, err_msg=method)
    assert c.lightness(18, "Lstar1976") == c.lightness_CIE1976(18)
    with pytest.warns(c.ChromataWarning, match="1 % < Y < 98 %"):
        c.lightness_Wyszecki1963(99.5)
    with pytest.raises(ValueError, match='did you mean "hdr-CIELAB"'):
        c.lightness_Fairchild2011(0.5, method="hdr-CIELAV")


def test_d60_and_cie_184_indoor_daylight():
    colour = pytest.importorskip("colour")
    # D60: the daylight model at 6000 × 1.4388/1.4380 K, as colour-science builds its own table
    # (an independent implementation of CIE 015's model): equal to rounding.
    d60 = c.illuminant("D60")
    np.testing.assert_allclose(d60.values, colour.SDS_ILLUMINANTS["D60"].values, atol=1e-12)
    # ID65 and ID50 (CIE 184:2009), the data as colour-science transcribes it; linear between
    # the 5 nm values like the D series.
    for name in ("ID65", "ID50"):
        sd = c.illuminant(name)
        np.testing.assert_array_equal(sd.values, colour.SDS_ILLUMINANTS[name].values)
        assert sd.interpolation == "Linear"
        # White points computed as the CIE computes its tabulated ones (5 nm, 380–780 nm);
        # colour-science's CCS_ILLUMINANTS values, summed its own way, within 3e-5.
        xy = colour.CCS_ILLUMINANTS["CIE 1931 2 Degree Standard Observer"][name]
        np.testing.assert_allclose(c.white_point(name), xy, atol=3e-5)
    # Indoor daylight is bluer-cut than outdoor: ID65 has far less UV below 330 nm than D65.
    uv = lambda sd: sd.values[(sd.wavelengths >= 300) & (sd.wavelengths < 330)].sum()
    assert uv(c.illuminant("ID65")) < 0.2 * uv(c.illuminant("D65"))


def test_measured_lamps_are_colours_data():
    colour = pytest.importorskip("colour")
    assert len(c.LIGHT_SOURCES) == 56 and set(c.LIGHT_SOURCES) == set(colour.SDS_LIGHT_SOURCES)
    for name in c.LIGHT_SOURCES:
        ours, theirs = c.light_source(name), colour.SDS_LIGHT_SOURCES[name]
        np.testing.assert_array_equal(ours.wavelengths, theirs.wavelengths)
        np.testing.assert_array_equal(ours.values, theirs.values)
        assert ours.interpolation == "Linear"
    assert c.SDS_LIGHT_SOURCES["f32t8/tl841 (triphosphor)"].shape == ()
    assert c.light_source("HPS", [380.0, 555.0, 900.0]).values[2] == c.light_source("HPS").values[-1]  # end value beyond
    with pytest.raises(ValueError, match='did you mean "Neodimium Incandescent"'):
        c.light_source("Neodymium Incandescent")


def test_colour_science_integration_names_are_the_same_calls():
    """sd_to_XYZ_integration / msds_to_XYZ / msds_to_XYZ_integration (colour-science's names)
    give sd_to_XYZ's values, by either method; options of the other method are refused."""
    rng = np.random.default_rng(8)
    msds = c.Spectrum(np.arange(380.0, 781.0, 5.0), rng.uniform(0, 1, (4, 81)))
    ref = c.sd_to_XYZ(msds, "CIE 1964 10", "A")
    np.testing.assert_array_equal(c.sd_to_XYZ_integration(msds, "CIE 1964 10", "A"), ref)
    np.testing.assert_array_equal(c.msds_to_XYZ(msds, "CIE 1964 10", "A"), ref)
    np.testing.assert_array_equal(c.msds_to_XYZ_integration(msds, "CIE 1964 10", "A", shape=(380, 780, 5)),
                                  c.sd_to_XYZ(msds, "CIE 1964 10", "A", (380, 780, 5)))
    np.testing.assert_array_equal(c.msds_to_XYZ(msds, "CIE 1931 2", "D65", method="ASTM E308", use_practice_range=False),
                                  c.sd_to_XYZ_ASTME308(msds, "CIE 1931 2", "D65", use_practice_range=False))
    with pytest.raises(TypeError, match="shape"):
        c.msds_to_XYZ(msds, use_practice_range=False)


def test_every_luminous_efficiency_function_is_colours_and_gives_its_efficacy():
    """SDS_LEFS (colour-science's names and aliases) are colour's tables to 1e-12 on the same
    wavelengths; the luminous efficacy of a measured lamp with each equals colour's to 1e-12
    relative; "photopic" / "scotopic" still name V(λ) and V′(λ)."""
    import colour

    lamp = c.light_source("F32T8/TL841 (Triphosphor)")
    for name, theirs in colour.colorimetry.SDS_LEFS.items():
        ours = c.SDS_LEFS[name]
        np.testing.assert_array_equal(ours.wavelengths, theirs.wavelengths)
        np.testing.assert_allclose(ours.values, theirs.values, rtol=0, atol=1e-12, err_msg=name)
        np.testing.assert_allclose(c.luminous_efficacy(lamp, ours), colour.luminous_efficacy(lamp.to_colour(), theirs), rtol=1e-12)
    assert len(c.SDS_LEFS_PHOTOPIC) == 6 and list(c.SDS_LEFS_SCOTOPIC) == ["CIE 1951 Scotopic Standard Observer"]
    np.testing.assert_array_equal(c.luminous_efficiency_function("photopic").values, c.SDS_LEFS["cie_2_1924"].values)
    np.testing.assert_array_equal(c.luminous_efficiency_function("scotopic").values, c.SDS_LEFS["CIE 1951 Scotopic Standard Observer"].values)
    with pytest.raises(ValueError, match="Judd"):
        c.luminous_efficiency_function("Judd Modified CIE 1951 Photopic Standard Observr")
