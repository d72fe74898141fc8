"""colour-science interop: spectral objects both ways, colour's objects accepted directly, the
0–100 XYZ warning, and colour's chromatic_adaptation keywords. Reference values are
colour-science 0.4.7's own results on its own data (it is the peer being interoperated with)."""

import warnings

import numpy as np
import pytest

import chromata as c

colour = pytest.importorskip("colour")


def test_spectrum_from_colour_round_trips_exactly():
    sd = colour.SDS_ILLUMINANTS["D65"]
    s = c.Spectrum.from_colour(sd)
    assert s.shape == () and s.interpolation == "Linear"  # colour gives its illuminants a linear interpolator
    np.testing.assert_array_equal(s.wavelengths, sd.wavelengths)
    np.testing.assert_array_equal(s.values, sd.values)
    back = s.to_colour()
    assert type(back) is colour.SpectralDistribution
    np.testing.assert_array_equal(back.wavelengths, sd.wavelengths)
    np.testing.assert_array_equal(back.values, sd.values)
    # colour computes the same XYZ from the round-tripped object as from its own.
    np.testing.assert_array_equal(colour.sd_to_XYZ(back), colour.sd_to_XYZ(sd))


def test_multi_spectral_distributions_keep_labels_and_order():
    cmfs = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]
    s = c.Spectrum.from_colour(cmfs)
    assert s.shape == (3,) and s.labels == ("x_bar", "y_bar", "z_bar") and s.interpolation == "Sprague"
    np.testing.assert_array_equal(s.values, cmfs.values.T)
    np.testing.assert_array_equal(s["y_bar"].values, cmfs.values[:, 1])
    back = s.to_colour()
    assert isinstance(back, colour.MultiSpectralDistributions) and list(back.labels) == ["x_bar", "y_bar", "z_bar"]
    np.testing.assert_array_equal(back.values, cmfs.values)
    unlabelled = c.Spectrum([400.0, 500.0, 600.0, 700.0], np.eye(4)[:2], interpolation="linear").to_colour()
    assert list(unlabelled.labels) == ["0", "1"] and unlabelled.interpolator is colour.LinearInterpolator
    with pytest.raises(ValueError, match="1-D batch"):
        c.Spectrum([400.0, 500.0], np.ones((2, 2, 2))).to_colour()
    with pytest.raises(TypeError, match="colour-science SpectralDistribution"):
        c.Spectrum.from_colour(np.ones(3))


def test_chromata_functions_accept_colour_objects():
    fl2 = colour.SDS_ILLUMINANTS["FL2"]
    mine = c.Spectrum.from_colour(fl2)
    np.testing.assert_array_equal(c.sd_to_XYZ(fl2), c.sd_to_XYZ(mine))
    np.testing.assert_array_equal(c.sd_to_XYZ(colour.SDS_ILLUMINANTS["D65"], illuminant=None), c.sd_to_XYZ(c.Spectrum.from_colour(colour.SDS_ILLUMINANTS["D65"])))
    patch = colour.SDS_COLOURCHECKERS["ColorChecker N Ohta"]["dark skin"]
    np.testing.assert_array_equal(c.sd_to_XYZ(patch, illuminant=fl2), c.sd_to_XYZ(c.Spectrum.from_colour(patch), illuminant=mine))
    np.testing.assert_array_equal(c.sd_to_CCT(fl2), c.sd_to_CCT(mine))
    assert c.colour_rendering_index(fl2) == c.colour_rendering_index(mine)
    assert c.colour_fidelity_index(fl2) == c.colour_fidelity_index(mine)
    np.testing.assert_array_equal(c.sd_to_RGB(patch), c.sd_to_RGB(c.Spectrum.from_colour(patch)))
    # The same light's chromaticity as colour integrates it (both resample it linearly to 1 nm and
    # sum over 360–830 nm; colour's 1931 CMFs are the CIE's 1 nm table, as ours).
    np.testing.assert_allclose(c.XYZ_to_xy(c.sd_to_XYZ(fl2)), colour.XYZ_to_xy(colour.sd_to_XYZ(fl2, method="Integration")), atol=1e-12)
    with pytest.raises(TypeError, match="chromata Spectrum or a colour-science"):
        c.sd_to_XYZ([1.0, 2.0])


def test_colour_given_a_chromata_spectrum_is_told_to_convert():
    with pytest.raises(AttributeError, match=r"to_colour\(\)"):
        colour.sd_to_XYZ(c.illuminant("A"))
    with pytest.raises(AttributeError, match=r"to_colour\(\)"):
        c.illuminant("A").domain  # noqa: B018
    assert c.illuminant("A").shape == () and c.Spectrum([1.0, 2.0], np.ones((3, 2))).shape == (3,)


def test_percent_scaled_xyz_is_warned_about():
    with pytest.warns(c.ChromataWarning, match="0–100-scaled"):
        L = c.XYZ_to_Lab([95.047, 100.0, 108.883])
    assert L[0] > 500  # still computed, as asked
    with pytest.warns(c.ChromataWarning, match="divide colour-science's XYZ by 100"):
        c.XYZ_to_RGB(np.full((10, 3), 40.0), "sRGB")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        # 0–1 data, bright highlights included, and 0–100 data against a 0–100 white: no warning.
        c.XYZ_to_Lab(np.r_[np.random.default_rng(0).uniform(0, 1, (100, 3)), [[3.0, 3.0, 3.0]]])
        c.XYZ_to_Lab([95.047, 100.0, 108.883], white=[95.047, 100.0, 108.883])
        c.XYZ_to_RGB(np.random.default_rng(1).uniform(0, 1.2, (1000, 3)), "sRGB")
        c.XYZ_to_Lab(np.full((10, 3), np.nan))  # no finite Y: nothing to judge
    # Only finite Y are counted: 0–100 data with NaN rows between them still warns, also when
    # the sample is strided (10⁵ colours, 1024 sampled).
    bad = np.full((100_000, 3), np.nan)
    bad[::2] = 50.0
    with pytest.warns(c.ChromataWarning, match="median Y = 50"):
        c.XYZ_to_Lab(bad)


def test_percent_scale_check_of_a_few_colours_decides_as_the_vectorised_one():
    # Up to 64 colours are counted in plain Python, more with numpy: the same rows tiled 16
    # times (≤ 1024 rows, every row sampled, the same proportions) must give the same verdict.
    from chromata._util import warn_if_percent_scale

    def warned(XYZ):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            warn_if_percent_scale(XYZ, 1.0, "test")
        return any(issubclass(w.category, c.ChromataWarning) for w in caught)

    rng = np.random.default_rng(5)
    specials = np.array([np.nan, np.inf, -np.inf, 1.5, np.nextafter(1.5, 2.0), 0.0, 100.0])
    verdicts = set()
    for _ in range(400):
        n = int(rng.integers(1, 65))
        XYZ = rng.uniform(0, 3, (n, 3))
        pick = rng.random(n) < 0.3
        XYZ[pick, 1] = rng.choice(specials, pick.sum())
        small = warned(XYZ)
        assert small == warned(np.tile(XYZ, (16, 1))), XYZ[:, 1]
        verdicts.add(small)
    assert verdicts == {True, False}  # both verdicts were exercised
    # At the edges: Y exactly 1.5 × the white's is not above it, a tie is not a majority, and
    # only finite Y count.
    for ys, verdict in (([1.5, 1.5, 0.1], False), ([1.6, 0.1], False), ([1.6, 1.6, 0.1], True),
                        ([np.nan, np.nan, 2.0], True), ([np.inf, 0.1, 0.1], False), ([np.nan], False)):
        XYZ = np.column_stack([np.zeros(len(ys)), ys, np.zeros(len(ys))])
        assert warned(XYZ) == verdict == warned(np.tile(XYZ, (16, 1))), ys


def test_chromatic_adaptation_takes_colour_keywords():
    rng = np.random.default_rng(3)
    XYZ = rng.uniform(0.05, 0.9, (50, 3))
    w, wr = colour.xy_to_XYZ([0.31270, 0.32900]), colour.xy_to_XYZ([0.34570, 0.35850])
    np.testing.assert_allclose(c.chromatic_adaptation(XYZ, w, wr, method="Von Kries"), colour.chromatic_adaptation(XYZ, w, wr), rtol=1e-12)
    # ("Von Kries" is left out: colour's is the D65-normalised HPE matrix, ours the
    # equal-energy one; docs/guide.md lists the difference.)
    for transform in ("Bradford", "CAT16", "XYZ Scaling", "Sharp", "CMCCAT2000", "Bianco 2010"):
        np.testing.assert_allclose(
            c.chromatic_adaptation(XYZ, w, wr, method="Von Kries", transform=transform),
            colour.chromatic_adaptation(XYZ, w, wr, method="Von Kries", transform=transform),
            rtol=1e-10,
            err_msg=transform,
        )
    np.testing.assert_array_equal(c.chromatic_adaptation(XYZ, w, wr), c.chromatic_adaptation(XYZ, w, wr, "Bradford"))
    # colour's other methods through the same dispatcher and keywords (10⁴ colours in
    # tests/test_colour_parity.py; Fairchild 1990 differs by design, see there).
    for method, kw in (
        ("CIE 1994", dict(Y_o=0.2, E_o1=1000, E_o2=1000)),
        ("CMCCAT2000", dict(L_A1=200, L_A2=100)),
        ("Li 2025", dict(L_A=318.31, F_surround=1.0)),
        ("Zhai 2018", dict(D_b=0.9, D_d=0.95)),
        ("vK20", dict()),
    ):
        np.testing.assert_allclose(
            c.chromatic_adaptation(XYZ, w, wr, method=method, **kw), colour.chromatic_adaptation(XYZ, w, wr, method=method, **kw), rtol=1e-10, err_msg=method
        )
    with pytest.raises(TypeError, match="missing 3 required positional arguments"):
        c.chromatic_adaptation(XYZ, w, wr, method="CIE 1994")
    with pytest.raises(ValueError, match='did you mean "Von Kries"'):
        c.chromatic_adaptation(XYZ, w, wr, method="Von Kreis")
