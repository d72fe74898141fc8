"""chromata against colour-science 0.4.7 on 10⁴ random inputs for the functions of issue 17
(colour's own unit tests are in tests/test_colour_suite.py). Where chromata follows the paper
and colour does not, the comparison is of what both define, and the difference is shown in
docs/accuracy.md.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import chromata as c

colour = pytest.importorskip("colour")
N = 10_000
D65 = np.array([0.3127, 0.3290])


@pytest.fixture
def rng():
    return np.random.default_rng(17)


def _xyz(rng, n=N):
    return rng.uniform(0.0, 1.0, (n, 3)) * np.array([0.95, 1.0, 1.09])


def test_luv_uvw_lch_xyy(rng):
    XYZ = _xyz(rng)
    white = rng.uniform([0.28, 0.29], [0.45, 0.42], 2)
    np.testing.assert_allclose(c.XYZ_to_Luv(XYZ, white=white), colour.XYZ_to_Luv(XYZ, white), atol=1e-10, rtol=0)
    Luv = colour.XYZ_to_Luv(XYZ, white)
    np.testing.assert_allclose(c.Luv_to_XYZ(Luv, white=white), colour.Luv_to_XYZ(Luv, white), atol=1e-12, rtol=0)
    np.testing.assert_allclose(c.Luv_to_uv(Luv, white=white), colour.Luv_to_uv(Luv, white), atol=1e-12, rtol=0)
    uv = colour.Luv_to_uv(Luv, white)
    L = Luv[:, 0]
    np.testing.assert_allclose(c.uv_to_Luv(uv, white=white, L=L), colour.uv_to_Luv(uv, white, L), atol=1e-9, rtol=0)
    np.testing.assert_allclose(c.XYZ_to_UVW(XYZ, white=white), colour.XYZ_to_UVW(XYZ * 100, white), atol=1e-10, rtol=0)
    UVW = colour.XYZ_to_UVW(XYZ * 100, white)
    np.testing.assert_allclose(c.UVW_to_XYZ(UVW, white=white) * 100, colour.UVW_to_XYZ(UVW, white), atol=1e-9, rtol=0)
    Lab = colour.XYZ_to_Lab(XYZ)
    np.testing.assert_allclose(c.Lab_to_LCHab(Lab), colour.Lab_to_LCHab(Lab), atol=1e-10, rtol=0)
    LCH = colour.Lab_to_LCHab(Lab)
    np.testing.assert_allclose(c.LCHab_to_Lab(LCH), colour.LCHab_to_Lab(LCH), atol=1e-10, rtol=0)
    np.testing.assert_allclose(c.Luv_to_LCHuv(Luv), colour.Luv_to_LCHuv(Luv), atol=1e-10, rtol=0)
    xyY = colour.XYZ_to_xyY(XYZ)
    np.testing.assert_array_equal(c.xyY_to_xy(xyY), colour.xyY_to_xy(xyY))
    np.testing.assert_array_equal(c.xy_to_xyY(xyY[:, :2], 0.4), colour.xy_to_xyY(xyY[:, :2], 0.4))
    np.testing.assert_allclose(c.xy_to_z(xyY[:, :2]), 1 - xyY[:, 0] - xyY[:, 1], atol=0)


def test_jzazbz_and_oklab(rng):
    """Jzazbz (XYZ as absolute cd/m², here 0–1000) and Oklab (white Y = 1) both ways, with some
    negative values (sign-preserving powers in both); colour takes the cube root as x^(1/3),
    chromata by cbrt, and the ST 2084 powers differ in their last bits — Jzazbz's exponent
    m₂ = 134 multiplies a last-bit difference 134 times and az, bz are differences of such
    powers, hence 2e-13 there (J up to ~0.2)."""
    XYZ = _xyz(rng)
    for scale in (1.0, 100.0, 1000.0):
        np.testing.assert_allclose(c.XYZ_to_Jzazbz(XYZ * scale), colour.XYZ_to_Jzazbz(XYZ * scale), rtol=1e-12, atol=2e-13)
    Jab = colour.XYZ_to_Jzazbz(XYZ * 100)
    # The inverse is ill-conditioned where a cone signal is small (the powers 1/m₂ and 1/m₁):
    # both agree to 5e-8 on XYZ up to 109; round trips XYZ → Jzazbz → XYZ here lose at worst
    # 8e-6 relative in chromata and 2.8e-4 in colour (on components near 0), 5e-14 typically.
    np.testing.assert_allclose(c.Jzazbz_to_XYZ(Jab), colour.Jzazbz_to_XYZ(Jab), rtol=1e-10, atol=5e-8)
    rt_ours, rt_colour = c.Jzazbz_to_XYZ(c.XYZ_to_Jzazbz(XYZ * 100)), colour.Jzazbz_to_XYZ(Jab)
    assert np.abs(rt_ours - XYZ * 100).max() <= np.abs(rt_colour - XYZ * 100).max()
    mixed = XYZ - 0.05  # some negative tristimulus values (out of the spectral locus)
    np.testing.assert_allclose(c.XYZ_to_Oklab(mixed), colour.XYZ_to_Oklab(mixed), rtol=0, atol=1e-14)
    Lab = colour.XYZ_to_Oklab(mixed)
    np.testing.assert_allclose(c.Oklab_to_XYZ(Lab), colour.Oklab_to_XYZ(Lab), rtol=0, atol=1e-14)


def test_dominant_wavelength_and_purity(rng):
    # Chromaticities inside the spectral locus (a random mix of locus points and the white), seen
    # from D65 and from a random white.
    locus = colour.XYZ_to_xy(colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"].values)
    i = rng.integers(0, 340, N)  # 360–700 nm: where the tabulated points are distinct
    t = rng.uniform(0.05, 0.95, N)[:, None]
    xy = t * locus[i] + (1 - t) * D65
    wl, xy_wl, xy_cw = c.dominant_wavelength(xy, D65)
    cwl, cxy_wl, cxy_cw = colour.dominant_wavelength(xy, D65)
    # colour's segment intersection misses the locus for a few points (NaN point, 360 nm):
    # 74 of these 10⁴, where chromata's answer is the construction's (checked below).
    ok = np.isfinite(cxy_wl).all(-1)
    assert ok.sum() > 0.99 * N
    # Below 380 nm the tabulated locus runs within 1e-3 of the purple line and its samples nearly
    # coincide: whether a ray there leaves through the locus or the purple line is decided by
    # rounding in both (and differently); the independent check below covers those points.
    ok &= i >= 20
    # At the red end (x > 0.7346, beyond ~695 nm) the tabulated locus doubles back on itself by
    # ~1e-7; the ray meets several of its segments and chromata takes the outermost, colour the
    # first of its sorted intersections.
    # There the purple line also starts (at 830 nm): colour calls some of those rays purple
    # (its test is "does the extended ray cross the purple line anywhere") and negates their
    # wavelength; chromata takes where the ray leaves the closed locus, a locus point.
    red = xy_wl[:, 0] > 0.7346
    np.testing.assert_allclose(xy_wl[ok & ~red], cxy_wl[ok & ~red], atol=1e-12)
    np.testing.assert_allclose(xy_cw[ok & ~red], cxy_cw[ok & ~red], atol=1e-12)
    np.testing.assert_allclose(xy_wl[ok & red], cxy_wl[ok & red], atol=2e-7)
    ok &= ~red
    # colour reports the nearest tabulated wavelength; chromata interpolates between them.
    assert np.all(np.abs(wl[ok] - cwl[ok]) <= 0.5 + 1e-9)
    np.testing.assert_allclose(c.excitation_purity(xy, D65)[ok], colour.excitation_purity(xy, D65)[ok], atol=1e-11)
    np.testing.assert_allclose(c.colorimetric_purity(xy, D65)[ok], colour.colorimetric_purity(xy, D65)[ok], atol=1e-11)
    # Independent construction: a mix of the locus point at λ and the white has dominant
    # wavelength λ and excitation purity t.
    np.testing.assert_allclose(wl, 360.0 + i, atol=1e-9)
    np.testing.assert_allclose(c.excitation_purity(xy, D65), t[:, 0], atol=1e-12)
    # Purples: the complementary wavelength, negated, and its point agree with colour's.
    purple = t * np.array([0.45723147, 0.13628148]) + (1 - t) * D65
    pw, p_wl, p_cw = c.dominant_wavelength(purple[:200], D65)
    qw, q_wl, q_cw = colour.dominant_wavelength(purple[:200], D65)
    assert np.all(pw < 0) and np.all(np.abs(pw - qw) <= 0.5 + 1e-9)
    # colour's purple-line point lies 1.7e-8 off the purple line (chromata's lies on it and on
    # the ray to 1e-16: checked here), hence the wider tolerance.
    np.testing.assert_allclose(p_wl, q_wl, atol=3e-8)
    np.testing.assert_allclose(p_cw, q_cw, atol=1e-12)
    p0, p1 = locus[0], locus[-1]
    e = p1 - p0
    assert np.abs((e[0] * (p_wl[:, 1] - p0[1]) - e[1] * (p_wl[:, 0] - p0[0])) / np.hypot(*e)).max() < 1e-15


def test_photometry_and_generation(rng):
    peaks = rng.uniform(420, 680, (200, 3))
    widths = rng.uniform(10, 40, (200, 3))
    ratios = rng.uniform(0.2, 1.5, (200, 3))
    ours = c.sd_multi_leds(peaks, widths, ratios, shape=(360, 780, 1))
    for k in range(0, 200, 20):
        theirs = colour.sd_multi_leds(peaks[k], half_spectral_widths=widths[k], peak_power_ratios=ratios[k])
        np.testing.assert_allclose(ours.values[k], theirs.values, atol=1e-14)
        np.testing.assert_allclose(c.luminous_flux(ours[k]), colour.luminous_flux(theirs), rtol=1e-12)
        np.testing.assert_allclose(c.luminous_efficacy(ours[k]), colour.luminous_efficacy(theirs), rtol=1e-12)
    # A batch: one call, the same as spectrum by spectrum.
    np.testing.assert_allclose(c.luminous_efficiency(ours)[:3], [c.luminous_efficiency(ours[k]) for k in range(3)], rtol=1e-15)
    # On a coarse grid (5 nm) and with the scotopic function as lef.
    sd5 = colour.SDS_ILLUMINANTS["FL11"]
    scot = colour.colorimetry.SDS_LEFS_SCOTOPIC["CIE 1951 Scotopic Standard Observer"]
    np.testing.assert_allclose(c.luminous_flux(sd5, scot), colour.luminous_flux(sd5, scot), rtol=1e-12)
    for lp in (0.005, 0.05, 0.3, 2.0, 50.0):
        for source in ("Blue Heavy", "Red Heavy"):
            for method in ("MOVE", "LRC"):
                a = c.sd_mesopic_luminous_efficiency_function(lp, source, method)
                b = colour.sd_mesopic_luminous_efficiency_function(lp, source, method)
                np.testing.assert_allclose(a.values, b.values, atol=1e-15)
    mu, sigma = rng.uniform(380, 780, 50), rng.uniform(5, 80, 50)
    g = c.sd_gaussian(mu, sigma, shape=(360, 780, 1), method="FWHM")
    for k in range(0, 50, 7):
        np.testing.assert_allclose(g.values[k], colour.sd_gaussian(mu[k], sigma[k], method="FWHM").values, atol=1e-15)


def test_cct_inverses_and_mired(rng):
    T = rng.uniform(2000, 14000, N)
    np.testing.assert_allclose(c.CCT_to_mired(T), colour.temperature.CCT_to_mired(T), rtol=1e-15)
    np.testing.assert_allclose(c.mired_to_CCT(1e6 / T), colour.temperature.mired_to_CCT(1e6 / T), rtol=1e-15)
    x = rng.uniform(0.25, 0.45, N)
    np.testing.assert_allclose(c.daylight_locus_function(x), colour.colorimetry.daylight_locus_function(x), atol=1e-15)
    # Kang 2002 and Krystek 1985 inverses: colour minimises the same distance with Nelder–Mead
    # (fatol 1e-10, so its CCT stops within a few mK); 200 points keep its optimiser's time low.
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        Tk = rng.uniform(1700, 24000, 200)
        xy = colour.temperature.CCT_to_xy_Kang2002(Tk) + rng.normal(0, 0.002, (200, 2))
        ours = c.xy_to_CCT(xy, "Kang 2002")[:, 0]
        theirs = colour.temperature.xy_to_CCT_Kang2002(xy)
        # colour's optimiser also walks past the formula's 1667–25000 K (extrapolating it);
        # chromata gives NaN there.
        inside = (theirs > 1667) & (theirs < 25000)
        assert np.all(np.isnan(ours[~inside]))
        np.testing.assert_allclose(ours[inside], theirs[inside], rtol=2e-6)
        Tr = rng.uniform(1100, 14000, 200)
        uv = colour.temperature.CCT_to_uv_Krystek1985(Tr) + rng.normal(0, 0.001, (200, 2))
        ours = c.uv_to_CCT(uv, "Krystek 1985")[:, 0]
        theirs = colour.temperature.uv_to_CCT_Krystek1985(uv)
        inside = (theirs > 1000) & (theirs < 15000)
        assert np.all(np.isnan(ours[~inside]))
        np.testing.assert_allclose(ours[inside], theirs[inside], rtol=2e-6)
    # On the curves themselves the inverse gives the CCT back (independent of colour).
    Tk = rng.uniform(1700, 24000, N)
    xy = c.CCT_to_xy(np.stack([Tk, np.zeros(N)], -1), "Kang 2002")
    np.testing.assert_allclose(c.xy_to_CCT(xy, "Kang 2002")[:, 0], Tk, rtol=1e-9)


def test_adaptation_models(rng):
    XYZ = _xyz(rng)
    w = np.array([1.09850, 1.0, 0.35585]) * rng.uniform(0.9, 1.1)
    wr = np.array([0.95047, 1.0, 1.08883])
    A = colour.adaptation
    np.testing.assert_allclose(
        c.chromatic_adaptation_CIE1994(XYZ, c.XYZ_to_xy(w), c.XYZ_to_xy(wr), 0.2, 1000, 500),
        A.chromatic_adaptation_CIE1994(XYZ * 100, colour.XYZ_to_xy(w), colour.XYZ_to_xy(wr), 20, 1000, 500) / 100,
        rtol=1e-12, atol=1e-14,
    )
    for direction in ("Forward", "Inverse"):
        np.testing.assert_allclose(
            c.chromatic_adaptation_CMCCAT2000(XYZ, w, wr, 200, 50, "Dim", direction),
            A.chromatic_adaptation_CMCCAT2000(XYZ * 100, w * 100, wr * 100, 200, 50, A.VIEWING_CONDITIONS_CMCCAT2000["Dim"], direction) / 100,
            rtol=1e-12, atol=1e-15,
        )
    for cond in ("Fairchild", "Hands", "Ma et al."):
        np.testing.assert_allclose(
            c.chromatic_adaptation_vK20(XYZ, w, wr, coefficients=cond, transform="CAT16"),
            A.chromatic_adaptation_vK20(XYZ, w, wr, transform="CAT16", coefficients=A.CONDITIONS_DEGREE_OF_ADAPTATION_VK20[cond]),
            rtol=1e-12, atol=1e-15,
        )
    for transform in ("CAT02", "CAT16"):
        np.testing.assert_allclose(
            c.chromatic_adaptation_Zhai2018(XYZ, w, wr, 0.9, 0.8, [0.95, 1.0, 1.05], transform),
            A.chromatic_adaptation_Zhai2018(XYZ * 100, w * 100, wr * 100, 0.9, 0.8, np.array([95.0, 100.0, 105.0]), transform) / 100,
            rtol=1e-12, atol=1e-15,
        )
    # Any transform, not only colour's two (Zhai & Luo's model in Bradford's cone space): full
    # adaptation maps the source white onto the target white's chromaticity, keeping its Y.
    np.testing.assert_allclose(c.chromatic_adaptation_Zhai2018(w, w, wr, transform="Bradford"), wr * w[1] / wr[1], atol=1e-12)
    for discount in (False, True):
        np.testing.assert_allclose(
            c.chromatic_adaptation_Li2025(XYZ, w, wr, 64.0, 0.9, discount),
            A.chromatic_adaptation_Li2025(XYZ * 100, w * 100, wr * 100, 64.0, 0.9, discount) / 100,
            rtol=1e-12, atol=1e-15,
        )
    # Fairchild 1990: colour computes the degrees from the sample, the paper from the white;
    # with the illuminant discounted (complete adaptation) there are no degrees and the two agree.
    np.testing.assert_allclose(
        c.chromatic_adaptation_Fairchild1990(XYZ, w, wr, 200, True),
        A.chromatic_adaptation_Fairchild1990(XYZ * 100, w * 100, wr * 100, 200, True) / 100,
        rtol=1e-12, atol=1e-15,
    )
    # The paper's model is one matrix: linear in the sample.
    a = c.chromatic_adaptation_Fairchild1990(XYZ[:2], w, wr, 200)
    np.testing.assert_allclose(c.chromatic_adaptation_Fairchild1990(XYZ[0] + XYZ[1], w, wr, 200), a[0] + a[1], rtol=1e-12)


def test_reachability(rng):
    V = colour.volume
    # Object colour solid: chromata's exact zonotope test against colour's triangulation of
    # the band-pass colours, on colours near its surface (random reflectances pushed outward).
    refl = rng.uniform(0, 1, (4000, 85)) ** 0.3
    w = np.arange(360, 785, 5)
    cmfs = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"].copy().align(colour.SpectralShape(360, 780, 5))
    XYZ = refl @ cmfs.values / cmfs.values[:, 1].sum()
    XYZ = np.concatenate([XYZ, XYZ * 1.05, rng.uniform(0, 1, (4000, 3))])
    ours = c.is_within_visible_spectrum(XYZ)
    theirs = V.is_within_visible_spectrum(XYZ)
    assert ours[:4000].all()  # real reflectances are object colours (independent of colour)
    # Points within 1e-9 of the surface may go either way in a triangulation; none here are.
    np.testing.assert_array_equal(ours, theirs)
    # Under another illuminant: the perfect reflector under A, and a colour beyond it.
    A = colour.SDS_ILLUMINANTS["A"]
    wA = colour.sd_to_XYZ(colour.sd_ones(colour.SpectralShape(360, 780, 5)), cmfs, A.copy().align(colour.SpectralShape(360, 780, 5))) / 100
    assert c.is_within_visible_spectrum(wA * 0.999, illuminant="A")
    assert not c.is_within_visible_spectrum(wA * 1.01, illuminant="A")
    for ill in ("A", "C", "D65"):
        xyY = np.column_stack([rng.uniform(0.05, 0.75, N), rng.uniform(0.05, 0.8, N), rng.uniform(0.05, 0.95, N)])
        np.testing.assert_array_equal(c.is_within_macadam_limits(xyY, ill), V.is_within_macadam_limits(xyY, ill), err_msg=ill)
    XYZ = rng.uniform(0, 1, (N, 3))
    np.testing.assert_array_equal(c.is_within_pointer_gamut(XYZ), V.is_within_pointer_gamut(XYZ))



def test_outer_surface(rng):
    V = colour.volume
    # The solid's surface points against colour's (which sums each pulse wave's spectrum with
    # msds_to_XYZ) under E, A, D65 and a random smooth illuminant, every order, on its default
    # 5 nm grid and a coarser one; the pulse waves themselves for 2–40 bins (colour fails on 1).
    w = np.arange(300, 831, 10)
    random_ill = colour.SpectralDistribution(50 + 40 * np.sin(w / rng.uniform(20, 60)), w)
    for ill in (None, colour.SDS_ILLUMINANTS["A"], colour.SDS_ILLUMINANTS["D65"], random_ill):
        for shape in ((360, 780, 5), (380, 780, 20)):
            cmfs = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"].copy().align(colour.SpectralShape(*shape))
            for order, jagged in (("Bins", False), ("Pulse Wave Width", False), ("Pulse Wave Width", True)):
                colour.utilities.CACHE_REGISTRY.clear_all_caches()
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    theirs = V.XYZ_outer_surface(cmfs, None if ill is None else ill.copy(), order, jagged)
                ours = c.XYZ_outer_surface("CIE 1931 2", None if ill is None else c.Spectrum.from_colour(ill), order, jagged, shape)
                np.testing.assert_allclose(ours, theirs, atol=1e-14, rtol=1e-12, err_msg=f"{shape} {order} {jagged}")
    for bins in range(2, 41):
        for order, jagged in (("Bins", False), ("Pulse Wave Width", False), ("Pulse Wave Width", True)):
            np.testing.assert_array_equal(c.generate_pulse_waves(bins, order, jagged), V.generate_pulse_waves(bins, order, jagged))
    assert c.solid_RoschMacAdam is c.XYZ_outer_surface
    # Grids too fine for the point limit are refused up front, not allocated.
    with pytest.raises(ValueError, match="coarser grid"):
        c.XYZ_outer_surface(shape=(360, 830, 0.1))
    with pytest.raises(ValueError, match="pulse-wave values"):
        c.generate_pulse_waves(1000)
    with pytest.raises(ValueError, match="positive whole number"):
        c.generate_pulse_waves(0)


def test_astm_e308(rng):
    # ASTM E308 against colour's sd_to_XYZ_ASTME308 (÷ 100), every interval and option, three
    # illuminants, full and partial ranges (colour's illuminant objects, so both interpolate
    # them to 1 nm the same way).
    for ill_name in ("A", "D65", "FL2"):
        ill = colour.SDS_ILLUMINANTS[ill_name]
        for a, b, step in ((360, 780, 10), (400, 700, 10), (380, 780, 20), (400, 700, 20), (360, 780, 5), (380, 730, 5), (360, 830, 1), (400, 700, 1)):
            w = np.arange(a, b + step, step)
            R = rng.uniform(0, 1, (3, w.size))
            for kw in ({}, dict(mi_5nm_omission_method=False, mi_20nm_interpolation_method=False), dict(use_practice_range=False)):
                ours = c.sd_to_XYZ_ASTME308(c.Spectrum(w, R), "CIE 1931 2", c.Spectrum.from_colour(ill), **kw)
                for k in range(3):
                    theirs = colour.colorimetry.sd_to_XYZ_ASTME308(colour.SpectralDistribution(R[k], w), colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"], ill, **kw) / 100
                    np.testing.assert_allclose(ours[k], theirs, atol=1e-14, err_msg=f"{ill_name} {a}-{b}/{step} {kw}")
    # k= (E308 §7.1's X = k·Σ S·x̄·R·Δλ): colour divides its k sums by 100 (its illuminants and
    # its default E are tabulated to 100), so with an illuminant its value is chromata's ÷ 100 and
    # without one the same; every interval and option, random spectra.
    ill = colour.SDS_ILLUMINANTS["D65"]
    for a, b, step in ((360, 780, 10), (400, 700, 20), (380, 780, 20), (360, 780, 5), (400, 700, 1)):
        w = np.arange(a, b + step, step)
        R = rng.uniform(0, 1, w.size)
        for kw in ({}, dict(mi_5nm_omission_method=False, mi_20nm_interpolation_method=False)):
            sd = colour.SpectralDistribution(R, w)
            ours = c.sd_to_XYZ_ASTME308(c.Spectrum(w, R), "CIE 1931 2", c.Spectrum.from_colour(ill), k=683, **kw)
            theirs = colour.colorimetry.sd_to_XYZ_ASTME308(sd, illuminant=ill, k=683, **kw)
            np.testing.assert_allclose(ours / 100, theirs, rtol=1e-13, err_msg=f"{a}-{b}/{step} {kw}")
            np.testing.assert_allclose(
                c.sd_to_XYZ_ASTME308(c.Spectrum(w, R), k=683, **kw), colour.colorimetry.sd_to_XYZ_ASTME308(sd, k=683, **kw), rtol=1e-13
            )
    with pytest.raises(ValueError, match="k must be finite"):
        c.sd_to_XYZ_ASTME308(c.Spectrum(w, R), k=float("nan"))
    with pytest.raises(ValueError, match="replaces scale"):
        c.sd_to_XYZ(c.Spectrum(w, R), scale="absolute", k=683)
    # Weighting factors for every interval against colour's (which match ASTM E308's Table 5, its test).
    cmfs = colour.MSDS_CMFS["CIE 1964 10 Degree Standard Observer"]
    for interval in (5, 10, 20):
        A = colour.sd_CIE_standard_illuminant_A(cmfs.shape)
        W = colour.colorimetry.tristimulus_weighting_factors_ASTME2022(cmfs, A, colour.SpectralShape(360, 830, interval))
        np.testing.assert_allclose(c.tristimulus_weighting_factors_ASTME2022("CIE 1964 10", c.Spectrum.from_colour(A), (360, 830, interval)), W, atol=1e-12)
    # Through sd_to_XYZ(method=...) and for colour's own objects; 10 nm data off the tens is refused.
    w = np.arange(400, 710, 10)
    sd = c.Spectrum(w, rng.uniform(0, 1, w.size))
    np.testing.assert_array_equal(c.sd_to_XYZ(sd, illuminant="D65", method="ASTM E308"), c.sd_to_XYZ_ASTME308(sd, illuminant="D65"))
    with pytest.raises(ValueError, match="multiple of 10"):
        c.sd_to_XYZ_ASTME308(c.Spectrum(w + 1, sd.values))
    with pytest.raises(ValueError, match="1, 5, 10 or 20 nm"):
        c.sd_to_XYZ_ASTME308(c.Spectrum(np.arange(400, 701, 3), np.ones(101)))



def test_otsu2018(rng):
    from colour.recovery import otsu2018 as O

    ds = O.DATASET_REFERENCE_OTSU2018
    # The decision tree picks colour's cluster for every chromaticity.
    xy = rng.uniform([0.05, 0.05], [0.7, 0.8], (N, 2))
    picked = c.XYZ_to_sd_Otsu2018(c.xy_to_XYZ(xy) * 0.3, clip=False)
    # (cluster identity via the mean: the spectrum minus its basis part is the cluster's mean)
    for k in range(0, N, 97):
        cl = ds.select(xy[k])
        B, mu = ds.cluster(xy[k])
        resid = picked.values[k] - mu
        w, *_ = np.linalg.lstsq(B.T, resid, rcond=None)
        assert np.abs(B.T @ w - resid).max() < 1e-9, (k, cl)
    # Colour checker colours: each recovered spectrum reproduces its colour under chromata's
    # model exactly, and is close to colour's own recovery (its model integrates differently).
    d65 = colour.SDS_ILLUMINANTS["D65"]
    for name, sd in colour.SDS_COLOURCHECKERS["ColorChecker N Ohta"].items():
        XYZ = c.sd_to_XYZ(sd, illuminant="D65")
        ours = c.XYZ_to_sd_Otsu2018(XYZ, clip=False)
        np.testing.assert_allclose(c.sd_to_XYZ(ours, illuminant="D65"), XYZ, atol=1e-12, err_msg=name)
        theirs = O.XYZ_to_sd_Otsu2018(XYZ, clip=False)
        assert np.abs(ours.values - theirs.values).max() < 5e-3, name
    assert np.isnan(c.XYZ_to_sd_Otsu2018([0.0, 0.0, 0.0]).values).all()


def test_jakob_lightness_scale():
    from colour.recovery.jakob2019 import lightness_scale

    from chromata.upsampling import Jakob2019Table

    t = Jakob2019Table.build("sRGB", resolution=8)
    # float32 as stored; colour's in float64.
    np.testing.assert_allclose(t.scale, lightness_scale(8), atol=3e-8)



def test_meng2015_from_xyz(rng):
    # Colours of real reflectances: the exact colour back (chromata's own check), in [0, 1], and
    # close to colour's SLSQP solution (which stops at its tolerance).
    w = np.arange(380, 740, 10)
    refl = rng.uniform(0.05, 0.95, (200, w.size))
    XYZ = c.sd_to_XYZ(c.Spectrum(w, refl), illuminant="D65", shape=(380, 730, 10))
    sd = c.XYZ_to_sd_Meng2015(XYZ, shape=(380, 730, 10))
    assert np.isfinite(sd.values).all() and (sd.values >= -1e-12).all() and (sd.values <= 1 + 1e-12).all()
    np.testing.assert_allclose(c.sd_to_XYZ(sd, illuminant="D65", shape=(380, 730, 10)), XYZ, atol=1e-10)
    shape = colour.SpectralShape(380, 730, 10)
    cm = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"].copy().align(shape)
    il = colour.SDS_ILLUMINANTS["D65"].copy().align(shape)
    for k in range(3):
        theirs = colour.recovery.XYZ_to_sd_Meng2015(XYZ[k], cm, il)
        assert np.abs(theirs.values - sd.values[k]).max() < 2e-3
    assert np.isnan(c.XYZ_to_sd_Meng2015([2.0, 2.0, 2.0]).values).all()  # no reflectance is that bright


def test_logc3_every_exposure_index_and_hlg_1(rng):
    from colour.models.rgb.transfer_functions.arri import DATA_ALEXA_LOG_C_CURVE_CONVERSION as D

    x = rng.uniform(-0.05, 2.0, 2000)
    M = colour.models
    for fw in D:
        for method in D[fw]:
            for ei in D[fw][method]:
                kw = dict(EI=ei, firmware=fw, method=method)
                np.testing.assert_allclose(c.log_encoding(x, "ARRI LogC3", **kw), M.log_encoding_ARRILogC3(x, **kw), atol=1e-13, err_msg=str(kw))
                t = M.log_encoding_ARRILogC3(x, **kw)
                np.testing.assert_allclose(c.log_decoding(t, "ARRI LogC3", **kw), M.log_decoding_ARRILogC3(t, **kw), rtol=1e-12, atol=1e-13)
    rgb = rng.uniform(0, 1, (N, 3))
    for L_B, L_W in ((0.0, 1000.0), (0.01, 1000.0), (0.05, 2000.0)):
        a = c.ootf_BT2100_HLG(rgb, L_B, L_W, method="ITU-R BT.2100-1")
        np.testing.assert_allclose(a, M.ootf_BT2100_HLG(rgb, L_B, L_W, method="ITU-R BT.2100-1"), rtol=1e-12)
        np.testing.assert_allclose(c.ootf_inverse_BT2100_HLG(a, L_B, L_W, method="ITU-R BT.2100-1"), rgb, atol=1e-12)
        np.testing.assert_allclose(c.ootf_BT2100_HLG(rgb, L_B, L_W), M.ootf_BT2100_HLG(rgb, L_B, L_W), rtol=1e-12)



def test_xyz_to_sd_dispatcher(rng):
    XYZ = c.sd_to_XYZ(c.Spectrum(np.arange(380, 740, 10), rng.uniform(0.1, 0.9, (5, 36))), illuminant="D65", shape=(380, 730, 10))
    np.testing.assert_array_equal(c.XYZ_to_sd(XYZ, shape=(380, 730, 10)).values, c.XYZ_to_sd_Meng2015(XYZ, shape=(380, 730, 10)).values)
    np.testing.assert_array_equal(c.XYZ_to_sd(XYZ, "Otsu 2018").values, c.XYZ_to_sd_Otsu2018(XYZ).values)
    sd = c.XYZ_to_sd(XYZ, "Jakob 2019", optimisation_kwargs={"max_error": None})
    np.testing.assert_array_equal(sd.values, c.XYZ_to_sd_Jakob2019(XYZ, optimisation_kwargs={"max_error": None}).values)
    np.testing.assert_allclose(c.sd_to_XYZ(sd, illuminant="D65", shape=(360, 780, 5)), XYZ, atol=1e-9)
    for method in ("Smits 1999", "Mallett 2019"):
        sd = c.XYZ_to_sd(XYZ, method)
        np.testing.assert_array_equal(sd.values, c.RGB_to_sd(c.XYZ_to_RGB(XYZ, "sRGB"), "sRGB", method).values)
        if method != "Smits 1999":  # (Smits' seven spectra only approximate a colour)
            # the sRGB it was made for comes back (XYZ relative to sRGB's white)
            np.testing.assert_allclose(c.sd_to_RGB(sd, "sRGB"), c.XYZ_to_RGB(XYZ, "sRGB"), atol=2e-3, err_msg=method)
    with pytest.raises(ValueError, match='did you mean "Otsu 2018"'):
        c.XYZ_to_sd(XYZ, "Otsu")


def test_sd_CIE_illuminant_D_series_reproduces_the_CIE_tables_and_colour():
    """colour-science's own test (colour/colorimetry/tests/test_illuminants.py): the D series at
    the nominal CCTs × 1.4388/1.4380 equals CIE 015's tabulated D50, D55, D65, D75 within 0.001;
    and the same spectra as colour 0.4.7's function on 10⁴ random daylight chromaticities, with
    and without the three-decimal rounding of M1, M2."""
    for name, cct in (("D50", 5000), ("D55", 5500), ("D65", 6500), ("D75", 7500)):
        xy = c.CCT_to_xy(cct * 1.4388 / 1.4380, method="CIE D series")
        table = c.illuminant(name)
        ours = c.sd_CIE_illuminant_D_series(xy, wavelengths=table.wavelengths)
        np.testing.assert_allclose(ours.values, table.values, rtol=0.001, atol=0.001, err_msg=name)
    rng = np.random.default_rng(17)
    xy = colour.temperature.CCT_to_xy_CIE_D(rng.uniform(4000, 25000, 10_000)) + rng.normal(0, 0.002, (10_000, 2))
    for rounding in (True, False):
        ours = c.sd_CIE_illuminant_D_series(xy, M1_M2_rounding=rounding)
        theirs = np.array([colour.sd_CIE_illuminant_D_series(p, M1_M2_rounding=rounding).values for p in xy])
        assert ours.values.shape == (10_000, 107) and theirs.shape == ours.values.shape
        np.testing.assert_allclose(ours.values, theirs, rtol=1e-12, atol=1e-10)
    np.testing.assert_array_equal(ours.wavelengths, colour.sd_CIE_illuminant_D_series(xy[0]).wavelengths)
    # A degenerate chromaticity (zero denominator of M1, M2) gives NaN for that spectrum only.
    x = 0.3
    y = (0.0241 + 0.2562 * x) / 0.7341
    both = c.sd_CIE_illuminant_D_series([[x, y], [0.3127, 0.3290]]).values
    assert np.isnan(both[0]).all() and np.isfinite(both[1]).all()


def _random_signal(rng, name, n=N):
    # Inputs over each curve's own domain, with its edges: ARIB STD-B67 takes E in [0, 12];
    # display light in cd/m² for the PQ curves, DCDM and HLG; relative light otherwise.
    hi = {"ARIB STD-B67": 12.0, "ST 2084": 10000.0, "ITU-R BT.2100 PQ": 10000.0, "DCDM": 52.37, "ITU-R BT.2100 HLG": 1000.0}
    if name == "DICOM GSDF":  # its range, 0.05–3993 cd/m²
        return rng.uniform(0.05, 3990.0, n)
    x = rng.uniform(0.0, hi.get(name, 1.0), n)
    x[:4] = [0.0, hi.get(name, 1.0), 1e-6, 0.5]
    return x


@pytest.mark.parametrize("direction", ["eotf", "oetf", "ootf"])
def test_eotf_oetf_ootf_dispatchers(rng, direction):
    # Every name of chromata's dispatchers, both ways, against colour's own dispatcher
    # (colour.eotf, colour.oetf_inverse, …) on 10⁴ random inputs, with the options they take.
    names = {"eotf": c.EOTFS, "oetf": c.OETFS, "ootf": c.OOTFS}[direction]
    options = {
        "ITU-R BT.1886": [{}, {"L_B": 0.01, "L_W": 120.0}],
        "ST 2084": [{}, {"L_p": 1000.0}],
        "ITU-R BT.2100 HLG": [{}, {"L_B": 0.005, "L_W": 600.0, "method": "ITU-R BT.2100-1"}, {"L_B": 0.005, "L_W": 2000.0}],
    }
    colour_forward, colour_inverse = getattr(colour, direction), getattr(colour, direction + "_inverse")
    forward, inverse = getattr(c, direction), getattr(c, direction + "_inverse")
    for name in names:
        for kw in options.get(name, [{}]) if direction != "oetf" else [{}]:
            # The signal side in [0, 1] (scene light for OETFs and OOTFs); the other side over
            # the curve's range.
            signal = rng.uniform(0.0, 1.0, N)
            signal[:3] = [0.0, 1.0, 0.5]
            if name == "DICOM GSDF":  # JND indices 1…1023, ÷ 1023
                signal = rng.uniform(1.0, 1023.0, N) / 1023.0
            light = _random_signal(rng, name) * (kw.get("L_W", 1.0) if name == "ITU-R BT.1886" else 1.0)
            if direction == "oetf":
                fwd_in, inv_in = (light if name == "ARIB STD-B67" else signal), signal
            else:
                fwd_in, inv_in = signal, light
            if name == "ITU-R BT.2100 HLG" and direction != "oetf":
                # RGB, as the HLG OOTF takes.
                fwd_in, inv_in = (np.stack([x, 0.8 * x, 0.3 * x], -1) for x in (fwd_in, inv_in))
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                want_f = colour_forward(fwd_in, name, **kw)
                if name == "SMPTE 240M":
                    # colour has no inverse entries for SMPTE 240M: its EOTF is the OETF's inverse.
                    other = colour.models.oetf_SMPTE240M if direction == "eotf" else colour.models.eotf_SMPTE240M
                    want_i = other(inv_in)
                else:
                    want_i = colour_inverse(inv_in, name, **kw)
            got_f, got_i = forward(fwd_in, name, **kw), inverse(inv_in, name, **kw)
            err_f = np.abs(got_f - want_f) / np.maximum(np.abs(want_f), 1.0)
            err_i = np.abs(got_i - want_i) / np.maximum(np.abs(want_i), 1.0)
            assert err_f.max() <= 1e-12, (direction, name, kw, err_f.max())
            assert err_i.max() <= 1e-12, (direction + "_inverse", name, kw, err_i.max())


def test_dispatchers_refuse_what_they_do_not_have():
    with pytest.raises(ValueError, match="12-bit"):
        c.oetf(0.5, "ITU-R BT.2020", is_12_bits_system=True)
    with pytest.raises(ValueError, match="r = 0.5"):
        c.oetf(0.5, "ARIB STD-B67", r=0.6)
    # A misspelt option is named, not ignored as colour does.
    with pytest.raises(TypeError, match='L_w.*did you mean "L_W"'):
        c.eotf(0.5, "ITU-R BT.1886", L_w=100.0)
    with pytest.raises(ValueError, match='did you mean "SMPTE 240M"'):
        c.oetf(0.5, "SMPTE 204M")
    assert c.eotf_inverse(0.18, "DCDM", out_int=True) == 462  # colour's test_dcdm value
    assert c.eotf_inverse(130.0662, "DICOM GSDF", out_int=True) == 512  # colour's test_dicom_gsdf
    assert abs(c.eotf(512, "DICOM GSDF", in_int=True) - 130.0662) < 1e-3  # DICOM PS3.14 Annex B


def test_is_within_mesh_volume(rng):
    """`is_within_mesh_volume` (a quickhull in the core) against colour's (scipy's Delaunay of
    the same points) on 200 random meshes of 4–300 points — in a cube, on a sphere, on a 4³
    grid (many coplanar and repeated points), flattened to 1e-6 and scaled by 10⁻²⁰…10²⁰ —
    with 500 points each around them: the same decisions. (Slabs 1e-9 thick differ at their
    faces, where the two tolerances, chromata's relative to the mesh's extent and colour's
    barycentric, are wider than the slab: 3 of 250 000 points in such a run.) A flat mesh
    is a ValueError (scipy's qhull raises too)."""
    from colour.volume import is_within_mesh_volume

    for trial in range(200):
        kind, n = trial % 5, int(rng.integers(4, 300))
        if kind == 0:
            mesh = rng.random((n, 3))
        elif kind == 1:
            v = rng.normal(size=(n, 3))
            mesh = v / np.linalg.norm(v, axis=1)[:, None]
        elif kind == 2:
            mesh = np.round(rng.random((n, 3)) * 3) / 3
        elif kind == 3:
            mesh = rng.random((n, 3)) * [1.0, 1.0, 1e-6]
        else:
            mesh = rng.random((n, 3)) * 10.0 ** rng.integers(-20, 20)
        pts = (rng.random((500, 3)) * 1.4 - 0.2) * (mesh.max(0) - mesh.min(0)) + mesh.min(0)
        np.testing.assert_array_equal(c.is_within_mesh_volume(pts, mesh), is_within_mesh_volume(pts, mesh), err_msg=f"kind {kind}, {n} points")
    with pytest.raises(ValueError, match="span no volume"):
        c.is_within_mesh_volume([0.1, 0.1, 0.0], np.c_[rng.random((20, 2)), np.zeros(20)])
    with pytest.raises(ValueError, match="not finite"):
        c.is_within_mesh_volume([0.1, 0.1, 0.0], [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, np.nan]])
    assert c.is_within_mesh_volume([[np.nan, 0.1, 0.1]], rng.random((10, 3))).tolist() == [False]
