"""Spectrum from colour: Jakob 2019 tables and solves, the classic methods, emission,
reachability, and the forward model."""

import pathlib
import warnings

import numpy as np
import pytest

import chromata as c

WL = np.arange(360.0, 831.0, 5.0)
OHTA = pathlib.Path(c.__file__).parent / "data" / "colorchecker" / "colorchecker_n_ohta.csv"


def grid33():
    g = np.linspace(0, 1, 33)
    return np.stack(np.meshgrid(g, g, g, indexing="ij"), -1).reshape(-1, 3)


def de2000(space, a, b):
    cs = c.color_space(space)
    return c.delta_E(c.XYZ_to_Lab(c.RGB_to_XYZ(a, cs), cs.white_XYZ), c.XYZ_to_Lab(c.RGB_to_XYZ(b, cs), cs.white_XYZ))


def test_sigmoid_polynomial_published_values():
    # Values stated in the project's spectral-upsampling issue, c = (−9e−5, 8.5e−2, −20), λ in nm.
    expected = [0.3143046, 0.4133320, 0.4880034, 0.5279562, 0.5319346, 0.5, 0.4326202, 0.3373544, 0.2353056,
                0.1507665, 0.0931332, 0.0577434, 0.0367011, 0.0240879, 0.0163316, 0.0114118]
    got = c.sigmoid_polynomial([-9e-5, 8.5e-2, -20], np.arange(400, 701, 20))
    np.testing.assert_allclose(got, expected, atol=1e-6)
    # Its definition, σ(x) = ½ + x/(2√(1 + x²)), written out.
    lam = np.arange(380, 781, 7.0)
    x = -9e-5 * lam**2 + 8.5e-2 * lam - 20
    np.testing.assert_allclose(c.sigmoid_polynomial([-9e-5, 8.5e-2, -20], lam), 0.5 + x / (2 * np.sqrt(1 + x * x)), atol=1e-15)


@pytest.mark.parametrize("space", c.COLOR_SPACES)
def test_flat_reflectance_is_white_in_every_space(space):
    rgb = c.sd_to_RGB(c.Spectrum(WL, np.ones(WL.size)), space)
    np.testing.assert_allclose(rgb, [1, 1, 1], atol=1e-6)


def test_forward_model_is_the_librarys_integration():
    # sd_to_RGB = XYZ_to_RGB(Bradford(D65 white → sRGB white)(sd_to_XYZ under D65)).
    rng = np.random.default_rng(0)
    sd = c.Spectrum(WL, rng.uniform(0, 1, (10, WL.size)))
    XYZ = c.sd_to_XYZ(sd, illuminant="D65")
    white = c.sd_to_XYZ(c.Spectrum(WL, np.ones(WL.size)), illuminant="D65")
    expected = c.XYZ_to_RGB(c.chromatic_adaptation(XYZ, white, c.color_space("sRGB").white_XYZ, "Bradford"), "sRGB")
    np.testing.assert_allclose(c.sd_to_RGB(sd, "sRGB"), expected, atol=1e-12)


def test_greys_are_constant_spectra():
    v = np.array([0.0, 1e-4, 0.05, 0.18, 0.5, 0.9, 1.0])
    sd = c.RGB_to_sd(np.stack([v, v, v], -1))
    np.testing.assert_allclose(sd.values, np.broadcast_to(v[:, None], sd.values.shape), atol=1e-7)
    # Greys to float32 resolution (the lookup's precision) get the closed form too, not the
    # table's fitted grey, in any batch size (the AVX2 kernel takes eight at a time).
    near = np.array([0.5, 0.5 + 1e-12, 0.5 - 1e-12])
    for n in (1, 7, 8, 9, 100):
        sd = c.RGB_to_sd(np.broadcast_to(near, (n, 3)))
        np.testing.assert_allclose(sd.values, 0.5, atol=1e-12)


def test_srgb_table_lookup_accuracy_and_exact_solve():
    rgb = grid33()
    sd = c.RGB_to_sd(rgb, "sRGB")
    d = de2000("sRGB", rgb, c.sd_to_RGB(sd, "sRGB"))
    # Targets stated in the project's issue (rgb2spec's figures on sRGB).
    assert np.sqrt(np.mean(d**2)) <= 0.011 and d.max() <= 0.13
    assert sd.values.min() >= 0 and sd.values.max() <= 1
    hard = np.array([[1, 1, 0.969], [0.8, 0.03, 0.03], [0.0, 1.0, 0.0], [1.0, 0.0, 1.0], [0.02, 0.9, 0.95]])
    sub = rgb[::37]
    exact, err = c.RGB_to_sd(np.concatenate([hard, sub]), "sRGB", exact=True, return_error=True)
    assert err.max() <= 1e-4
    np.testing.assert_array_less(de2000("sRGB", np.concatenate([hard, sub]), c.sd_to_RGB(exact, "sRGB")), 1e-4)


def test_table_build_save_load_and_determinism(tmp_path):
    t = c.Jakob2019Table.build("sRGB", resolution=8)
    assert t.resolution == 8 and t.color_space.name == "sRGB"
    path = tmp_path / "t.bin"
    t.save(path)
    back = c.Jakob2019Table.load(path)
    rgb = np.random.default_rng(1).uniform(0, 1, (100, 3))
    np.testing.assert_array_equal(back.coefficients(rgb), t.coefficients(rgb))
    with pytest.raises(FileExistsError):
        t.save(path)
    # Deterministic: identical bytes with 1 thread and with several.
    threads = c.get_num_threads()
    try:
        c.set_num_threads(1)
        c.Jakob2019Table.build("sRGB", resolution=12).save(tmp_path / "t1.bin")
        c.set_num_threads(4)
        c.Jakob2019Table.build("sRGB", resolution=12).save(tmp_path / "t4.bin")
    finally:
        c.set_num_threads(threads)
    assert (tmp_path / "t1.bin").read_bytes() == (tmp_path / "t4.bin").read_bytes()
    # Corrupt and truncated files are clear errors.
    data = bytearray(path.read_bytes())
    data[200] ^= 0xFF
    (tmp_path / "bad.bin").write_bytes(bytes(data))
    with pytest.raises(ValueError, match="checksum"):
        c.Jakob2019Table.load(tmp_path / "bad.bin")
    (tmp_path / "short.bin").write_bytes(bytes(data[:100]))
    with pytest.raises(ValueError, match="corrupt or truncated|checksum"):
        c.Jakob2019Table.load(tmp_path / "short.bin")
    (tmp_path / "other.bin").write_bytes(b"hello world, not a table at all")
    with pytest.raises(ValueError, match="magic"):
        c.Jakob2019Table.load(tmp_path / "other.bin")
    with pytest.raises(FileNotFoundError):
        c.Jakob2019Table.load(tmp_path / "missing.bin")


def test_bounds_hold_for_many_random_inputs():
    # 10⁶ random inputs (in chunks, to keep memory small), including NaN, ±inf and huge values.
    rng = np.random.default_rng(2)
    for chunk in range(5):
        rgb = rng.uniform(-0.5, 2.0, (200_000, 3))
        rgb[:50] = [np.nan, 0.5, 0.5]
        rgb[50:100] = [np.inf, 0.1, 0.2]
        rgb[100:150] = [1e30, -1e30, 3.0]
        rgb[150:200] = [-np.inf, 0.3, 0.3]
        v = c.RGB_to_sd(rgb, "sRGB").values
        finite = np.isfinite(rgb).all(-1)
        assert np.isnan(v[~finite]).all()
        assert (v[finite] >= 0).all() and (v[finite] <= 1).all()
        # Emissions of the same 10⁶ inputs (scaled up, so also far above 1) in the pbrt mode;
        # the full-locus mode fits each colour (~0.3 ms apiece), so a sample of them.
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", c.ChromataWarning)
            em = c.RGB_to_sd(rgb * 10, "sRGB", kind="emission", emission="pbrt").values
            assert np.isnan(em[~finite]).all() and (em[finite] >= 0).all()
        # Colours outside the spectral locus have no emission at all: NaN, with a warning.
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", c.ChromataWarning)
            em = c.RGB_to_sd(rgb[::400] * 10, "sRGB", kind="emission").values
        assert np.isnan(em[~finite[::400]]).all() and (np.nan_to_num(em, nan=0.0) >= 0).all()
        unsolved = np.isnan(em).any(-1) & finite[::400]
        assert any(f"{unsolved.sum()} colours have no emission" in str(w.message) for w in caught)
        assert not c.is_reflectance_reachable(rgb[::400][unsolved] / 1e3, "sRGB").any()


def test_reachability():
    # The sRGB primaries are reflectance colours under D65; Rec.2020's red at half intensity is
    # not (its primary lies on the spectral locus).
    assert c.is_reflectance_reachable(np.eye(3), "sRGB").all()
    assert not c.is_reflectance_reachable([0.5, 0, 0], "Rec.2020")
    assert not c.is_reflectance_reachable([1.01, 1.0, 1.0], "sRGB")
    assert not c.is_reflectance_reachable([np.nan, 0.2, 0.2], "sRGB")
    # Independent check with random reflectances: their colours must be inside.
    rng = np.random.default_rng(3)
    refl = c.Spectrum(WL, rng.uniform(0, 1, (200, WL.size)) ** 3)
    assert c.is_reflectance_reachable(c.sd_to_RGB(refl, "Rec.2020"), "Rec.2020").all()
    with pytest.raises(ValueError, match="cannot be a reflectance"):
        c.RGB_to_sd([[0.5, 0, 0]], "Rec.2020", strict=True)
    with pytest.warns(c.ChromataWarning, match="could not be reproduced"):
        _, err = c.RGB_to_sd([[0.5, 0, 0]], "Rec.2020", exact=True, return_error=True)
    assert err[0] > 1e-3


def test_rec2020_reachable_colours_reach_1e_3_exactly():
    rng = np.random.default_rng(4)
    refl = c.Spectrum(WL, np.clip(rng.normal(0.5, 0.25, (30, WL.size)), 0, 1))
    # Smooth them so the colours are ordinary surface colours inside the solid.
    kernel = np.ones(9) / 9
    smooth = np.array([np.convolve(r, kernel, mode="same") for r in refl.values])
    rgb = c.sd_to_RGB(c.Spectrum(WL, smooth), "Rec.2020")
    assert c.is_reflectance_reachable(rgb, "Rec.2020").all()
    _, err = c.RGB_to_sd(rgb, "Rec.2020", exact=True, return_error=True)
    assert err.max() <= 1e-3


def test_colorchecker_round_trip():
    # N. Ohta's 24 ColorChecker reflectances under D65: RGB (linear sRGB, may be outside [0, 1]) →
    # spectrum → RGB, ΔE2000 ≤ 1e-3.
    patches = c.Spectrum.read_csv(OHTA)
    rgb = c.sd_to_RGB(patches, "sRGB")
    sd, err = c.RGB_to_sd(rgb, "sRGB", exact=True, return_error=True)
    assert err.max() <= 1e-3
    assert de2000("sRGB", rgb, c.sd_to_RGB(sd, "sRGB")).max() <= 1e-3


def test_glassner():
    rgb = np.array([[0.8, 0.2, 0.1], [0.9, 0.02, 0.02], [0.3, 0.3, 0.3]])
    with pytest.warns(c.ChromataWarning, match="negative or above 1"):
        sd, err = c.RGB_to_sd(rgb, method="Glassner 1989", return_error=True)
    np.testing.assert_allclose(c.sd_to_RGB(sd, "sRGB"), rgb, atol=1e-10)
    # A user's basis: three Gaussians; saturated colours need negative weights.
    basis = np.stack([np.exp(-0.5 * ((WL - m) / 40) ** 2) for m in (450, 540, 610)])
    with pytest.warns(c.ChromataWarning):
        sd = c.RGB_to_sd([[0.05, 0.9, 0.05]], method="Glassner 1989", basis=basis)
    np.testing.assert_allclose(c.sd_to_RGB(sd, "sRGB"), [[0.05, 0.9, 0.05]], atol=1e-10)
    assert sd.values.min() < 0
    with pytest.raises(ValueError, match=r"shape \(3, 95\)"):
        c.RGB_to_sd([[0.5, 0.5, 0.5]], method="Glassner 1989", basis=basis[:2])


def test_smits_written_out():
    # Smits (1999): for r ≤ g ≤ b the spectrum is r·white + (g − r)·cyan + (b − g)·blue.
    t = c.Spectrum.read_csv(pathlib.Path(__file__).resolve().parents[1] / "crates" / "chromata" / "data" / "upsampling" / "smits1999_basis.csv")
    basis = t.interpolate(WL, "linear").values
    r, g, b = 0.1, 0.3, 0.6
    expected = r * basis[0] + (g - r) * basis[1] + (b - g) * basis[6]
    np.testing.assert_allclose(c.RGB_to_sd([r, g, b], method="Smits 1999").values, expected, atol=1e-15)


def test_mallett():
    B = c.mallett_basis("sRGB")
    assert B.shape == (3, WL.size) and B.min() >= 0 and B.sum(0).max() <= 1 + 1e-12
    # The regenerated basis reproduces the primaries in this library's forward model (to the LP
    # solver's tolerance).
    np.testing.assert_allclose(c.sd_to_RGB(c.Spectrum(WL, B), "sRGB"), np.eye(3), atol=1e-6)
    rgb = np.random.default_rng(5).uniform(0, 1, (50, 3))
    sd = c.RGB_to_sd(rgb, method="Mallett 2019")
    np.testing.assert_allclose(c.sd_to_RGB(sd, "sRGB"), rgb, atol=1e-6)
    assert sd.values.min() >= 0 and sd.values.max() <= 1 + 1e-9
    for space in ["Display P3", "Rec.2020"]:
        with pytest.raises(ValueError, match="infeasible"):
            c.mallett_basis(space)


def test_meng():
    rgb = np.array([[0.8, 0.2, 0.1], [0.2, 0.5, 0.7], [0.05, 0.05, 0.9]])
    sd, err = c.RGB_to_sd(rgb, method="Meng 2015", return_error=True)
    assert err.max() < 1e-9
    assert sd.values.min() >= 0 and sd.values.max() <= 1
    # Smoothest: no other spectrum with the same colour and bounds has smaller Σ(Δs)²; check
    # against random feasible perturbations along the colour's null space.
    W = np.array([c.sd_to_RGB(c.Spectrum(WL, np.eye(WL.size)[k]), "sRGB") for k in range(WL.size)]).T
    null = np.linalg.svd(W)[2][3:]
    s0 = sd.values[0]
    rough = lambda s: np.sum(np.diff(s) ** 2)
    rng = np.random.default_rng(6)
    for _ in range(200):
        s = s0 + 0.01 * rng.normal(size=null.shape[0]) @ null
        if (s >= 0).all() and (s <= 1).all():
            assert rough(s) >= rough(s0) - 1e-12


def test_jakob2019_from_xyz():
    """`find_coefficients_Jakob2019` / `XYZ_to_sd_Jakob2019` (colour-science's names): the fit
    reproduces the colour under its illuminant and observer, on the CMFs' grid; colour-science's
    docstring example (its spectrum at 360 / 550 / 780 nm, 10 nm CMFs: 0.4893773, 0.0538256,
    0.9968976, a fit it stops at ΔE 0.014) within that fit's tolerance."""
    XYZ = np.array([0.20654008, 0.12197225, 0.05136952])
    cmfs10 = c.MSDS_CMFS["CIE 1931 2"].interpolate(np.arange(360.0, 781.0, 10.0))
    sd, error = c.XYZ_to_sd_Jakob2019(XYZ, cmfs10, "D65", additional_data=True)
    assert sd.wavelengths.tolist() == np.arange(360.0, 781.0, 10.0).tolist() and error <= 0.023
    np.testing.assert_allclose(sd.values[[0, 19, 42]], [0.4893773, 0.0538256, 0.9968976], atol=3e-3)
    # Converged, the colour is exact under the same summation (ΔE*ab 1e-10 ↔ XYZ ~1e-12).
    sd = c.XYZ_to_sd_Jakob2019(XYZ, optimisation_kwargs={"max_error": None})
    np.testing.assert_allclose(c.sd_to_XYZ(sd, illuminant="D65", shape=(360, 780, 5)), XYZ, atol=1e-11)
    # Another observer and illuminant: the colour under them.
    XYZ_A = c.sd_to_XYZ(c.Spectrum(WL, 0.2 + 0.6 * (WL > 550)), "CIE 1964 10", illuminant="A", shape=(360, 780, 5))
    sd = c.XYZ_to_sd_Jakob2019(XYZ_A, "CIE 1964 10", "A", optimisation_kwargs={"max_error": None})
    np.testing.assert_allclose(c.sd_to_XYZ(sd, "CIE 1964 10", illuminant="A", shape=(360, 780, 5)), XYZ_A, atol=1e-11)
    # Vectorised, starts broadcast, NaN for its colour only, the unreachable warned about.
    batch = np.array([XYZ, [np.nan, 0.1, 0.1], XYZ * 0.5])
    with pytest.warns(c.ChromataWarning, match=r"1 colour\(s\) have no reflectance"):
        k, e = c.find_coefficients_Jakob2019(np.vstack([batch, [[1.2, 1.3, 1.4]]]), coefficients_0=[0, 0, 0])
    assert k.shape == (4, 3) and e.shape == (4,)
    assert np.isnan(k[1]).all() and np.isnan(e[1]) and np.isfinite(k[[0, 2, 3]]).all() and e[3] > 1
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        k1, e1 = c.find_coefficients_Jakob2019(XYZ)
    assert k1.shape == (3,) and isinstance(e1, float)
    np.testing.assert_array_equal(k[0], k1)
    # Refused up front.
    with pytest.raises(ValueError, match="max_error"):
        c.find_coefficients_Jakob2019(XYZ, max_error=-1)
    with pytest.raises(ValueError, match="end in 3 values"):
        c.find_coefficients_Jakob2019([0.1, 0.2])
    with pytest.raises(ValueError, match="do not broadcast"):
        c.find_coefficients_Jakob2019(np.zeros((4, 3)), coefficients_0=np.zeros((3, 3)))
    with pytest.raises(ValueError, match="3 rows"):
        c.find_coefficients_Jakob2019(XYZ, c.Spectrum(WL, np.ones((2, WL.size))))
    with pytest.raises(TypeError, match="optimisation_kwargs takes"):
        c.XYZ_to_sd_Jakob2019(XYZ, optimisation_kwargs={"method": "L-BFGS-B"})
    with pytest.raises(ValueError, match="observer"):
        c.find_coefficients_Jakob2019(XYZ, "CIE 1931 3")
    cm = c.MSDS_CMFS["CIE 1931 2"]
    with pytest.raises(ValueError, match="must be uniform with at least 2"):  # plain sums need equal bands
        c.find_coefficients_Jakob2019(XYZ, cm.interpolate(np.r_[np.arange(360.0, 500.0, 5.0), np.arange(500.0, 781.0, 10.0)]))
    with pytest.raises(ValueError, match="must be uniform with at least 2"):
        c.find_coefficients_Jakob2019(XYZ, cm.interpolate([550.0]))
    with pytest.raises(ValueError, match="not finite on the grid"):
        c.find_coefficients_Jakob2019(XYZ, illuminant=c.Spectrum([400.0, 700.0], [1.0, np.inf]))
    with pytest.raises(ValueError, match="no overlap"):
        c.find_coefficients_Jakob2019(XYZ, illuminant=c.Spectrum([400.0, 700.0], [0.0, 0.0]))


def test_emission_modes():
    # Saturated colours of a wide space: the full-locus emission reaches them; pbrt's scaled
    # reflectance cannot.
    rgb = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [3.0, 2.0, 0.5], [0.2, 0.2, 0.2]])
    sd, err = c.RGB_to_sd(rgb, "sRGB", kind="emission", return_error=True)
    assert err.max() < 1e-6 and (sd.values >= 0).all()
    np.testing.assert_allclose(c.sd_to_RGB(sd, "sRGB", kind="emission"), rgb, atol=1e-6)
    # Inside the spectral locus at any luminance: chromaticities a little inside the primaries of
    # Display P3 and Rec.2020 (whose reds lie on the locus itself, z = 0), at luminance 0.01 and 100.
    inner = 0.95 * np.eye(3) + 0.05 / 3
    for space in ["Display P3", "Rec.2020"]:
        for scale in (0.01, 100.0):
            sd, err = c.RGB_to_sd(scale * inner, space, kind="emission", return_error=True)
            assert err.max() < 1e-6 and (sd.values >= 0).all(), (space, err)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", c.ChromataWarning)
        _, err_p = c.RGB_to_sd(rgb[:3], "Rec.2020", kind="emission", emission="pbrt", return_error=True)
    assert err_p.max() > 1.0
    sd_p, err_p = c.RGB_to_sd([[0.3, 0.5, 0.2]], "sRGB", kind="emission", emission="pbrt", exact=True, return_error=True)
    assert err_p[0] < 1e-6
    # pbrt's construction: 2·max · S(λ) · reflectance(RGB / (2·max)).
    refl = c.RGB_to_sd(np.array([[0.3, 0.5, 0.2]]) / 1.0, "sRGB", exact=True)
    d65 = c.illuminant("D65", WL).values
    np.testing.assert_allclose(sd_p.values, 1.0 * d65 * refl.values, rtol=1e-6)


def test_bad_input():
    with pytest.raises(ValueError, match="Jakob 2019, Glassner 1989"):
        c.RGB_to_sd([0.5, 0.5, 0.5], method="Smith")
    with pytest.raises(ValueError, match="reflectance"):
        c.RGB_to_sd([0.5, 0.5, 0.5], kind="light")
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 3\)"):
        c.RGB_to_sd([0.5, 0.5])
    with pytest.raises(TypeError):
        c.sd_to_RGB(np.ones(95))
    with pytest.raises(ValueError, match="full, pbrt"):
        c.RGB_to_sd([0.5, 0.5, 0.5], kind="emission", emission="mitsuba")


def test_a_table_that_is_not_a_table_is_a_type_error():
    # Found by a sweep of every public function with odd arguments: table="sRGB" was an
    # AttributeError from inside the function.
    for bad in ("sRGB", 1.0, np.zeros(3), object()):
        with pytest.raises(TypeError, match="table must be a Jakob2019Table"):
            c.RGB_to_sd([0.5, 0.5, 0.5], table=bad)
