"""RGB colour spaces, transfer functions, conversions and gamut mapping."""

import os
import pickle
import warnings

import numpy as np
import pytest

import chromata as c

colour = pytest.importorskip("colour")


def colour_space(name):
    # colour-science ships the rounded IEC sRGB matrix by default; compare with its derived ones.
    cs = colour.RGB_COLOURSPACES[name].copy()
    cs.use_derived_transformation_matrices(True)
    return cs


def test_npm_against_published_matrices():
    # IEC 61966-2-1:1999 §5.2 (4 decimals), SMPTE ST 2065-1:2012 (10 decimals), Academy S-2014-004.
    np.testing.assert_allclose(c.color_space("sRGB").matrix_RGB_to_XYZ, c.PUBLISHED_MATRICES["sRGB RGB_to_XYZ IEC 61966-2-1"], atol=5e-5)
    np.testing.assert_allclose(c.color_space("ACES2065-1").matrix_RGB_to_XYZ, c.PUBLISHED_MATRICES["AP0 RGB_to_XYZ SMPTE ST 2065-1"], atol=1e-10, rtol=0)
    np.testing.assert_allclose(c.color_space("ACES2065-1").matrix_XYZ_to_RGB, c.PUBLISHED_MATRICES["AP0 XYZ_to_RGB SMPTE ST 2065-1"], atol=1e-10, rtol=0)
    np.testing.assert_allclose(c.color_space("ACEScg").matrix_RGB_to_XYZ, c.PUBLISHED_MATRICES["AP1 RGB_to_XYZ Academy S-2014-004"], atol=1e-10, rtol=0)
    # The IEC matrix's Y row is the BT.709 luminance coefficients 0.2126, 0.7152, 0.0722.
    np.testing.assert_allclose(c.color_space("Rec.709").matrix_RGB_to_XYZ[1], [0.2126, 0.7152, 0.0722], atol=5e-5)


def test_npm_equals_independent_construction_on_random_primaries():
    # P·diag(P⁻¹W) with numpy, P the primaries' xyz as columns.
    rng = np.random.default_rng(0)
    for _ in range(200):
        xy = rng.uniform(0.02, 0.7, (3, 2))
        P = np.stack([xy[:, 0], xy[:, 1], 1 - xy.sum(1)])
        if abs(np.linalg.det(P)) < 1e-3:
            continue
        w = rng.uniform(0.25, 0.4, 2)
        W = np.array([w[0] / w[1], 1, (1 - w.sum()) / w[1]])
        expected = P @ np.diag(np.linalg.solve(P, W))
        # 1e-14 relative to the matrix's largest element (near-degenerate primaries make large ones).
        tol = 1e-14 * np.abs(expected).max()
        np.testing.assert_allclose(c.normalized_primary_matrix(xy, w), expected, atol=tol, rtol=0)
        np.testing.assert_allclose(c.normalized_primary_matrix(xy, W), expected, atol=tol, rtol=0)


def test_npm_errors():
    with pytest.raises(ValueError, match="collinear"):
        c.normalized_primary_matrix([[0.1, 0.1], [0.2, 0.2], [0.3, 0.3]], [0.3127, 0.329])
    with pytest.raises(ValueError, match=r"shape \(3, 2\)"):
        c.normalized_primary_matrix([[0.1, 0.1], [0.2, 0.2]], [0.3127, 0.329])
    with pytest.raises(ValueError, match="xy"):
        c.normalized_primary_matrix([[0.64, 0.33], [0.3, 0.6], [0.15, 0.06]], [0.3, 0.3, 0.3, 0.1])


@pytest.mark.parametrize("name", c.COLOR_SPACES)
def test_every_built_in_space(name):
    cs = c.color_space(name)
    np.testing.assert_allclose(cs.matrix_XYZ_to_RGB @ cs.white_XYZ, [1, 1, 1], atol=1e-12)
    np.testing.assert_allclose(cs.matrix_XYZ_to_RGB @ cs.matrix_RGB_to_XYZ, np.eye(3), atol=1e-12)
    x = np.linspace(-0.2, 1.2, 301)
    np.testing.assert_allclose(cs.decode(cs.encode(x)), x, atol=1e-12, rtol=1e-12)


# colour-science 0.4.7's spaces and transfer functions, to compare with (same primaries, white
# and curve); our "Rec.709"/"Rec.2020" use the BT.709/BT.2020 OETFs like colour's BT.709/BT.2020.
SAME_AS_COLOUR = {
    "sRGB": "sRGB",
    "Display P3": "Display P3",
    "DCI-P3": "DCI-P3",
    "Rec.709": "ITU-R BT.709",
    "Rec.2020": "ITU-R BT.2020",
    "Adobe RGB (1998)": "Adobe RGB (1998)",
    "ProPhoto RGB": "ProPhoto RGB",
    "ACES2065-1": "ACES2065-1",
    "ACEScg": "ACEScg",
    "ACEScct": "ACEScct",
    "DaVinci Wide Gamut": "DaVinci Wide Gamut",
    "ARRI Wide Gamut 4": "ARRI Wide Gamut 4",
    "S-Gamut3": "S-Gamut3",
    "V-Gamut": "V-Gamut",
    "CIE RGB": "CIE RGB",
}


@pytest.mark.parametrize("ours, theirs", SAME_AS_COLOUR.items())
def test_spaces_and_curves_equal_colour_science(ours, theirs):
    a, b = c.color_space(ours), colour_space(theirs)
    np.testing.assert_allclose(a.primaries, b.primaries, atol=0)
    np.testing.assert_allclose(a.white, b.whitepoint, atol=0)
    np.testing.assert_allclose(a.matrix_RGB_to_XYZ, b.matrix_RGB_to_XYZ, atol=1e-12, rtol=0)
    x = np.linspace(0.0, 1.0, 1001)
    np.testing.assert_allclose(a.encode(x), b.cctf_encoding(x), atol=1e-12, rtol=1e-12)
    np.testing.assert_allclose(a.decode(x), b.cctf_decoding(x), atol=1e-12, rtol=1e-12)


def test_pq_and_hlg_curves_equal_colour_science():
    from colour.models import eotf_inverse_ST2084, eotf_ST2084, oetf_BT2100_HLG, oetf_inverse_BT2100_HLG

    # Our PQ works on linear 1 = 10000 cd/m².
    pq = c.color_space("Rec.2100 PQ")
    L = np.geomspace(1e-4, 1.0, 200)
    np.testing.assert_allclose(pq.encode(L), eotf_inverse_ST2084(L * 10000), rtol=1e-12)
    E = np.linspace(0, 1, 200)
    np.testing.assert_allclose(pq.decode(E) * 10000, eotf_ST2084(E), rtol=1e-11, atol=1e-12)
    hlg = c.color_space("Rec.2100 HLG")
    np.testing.assert_allclose(hlg.encode(E), oetf_BT2100_HLG(E), atol=1e-12)
    np.testing.assert_allclose(hlg.decode(E), oetf_inverse_BT2100_HLG(E), atol=1e-12)


def test_transfer_functions_mirror_negative_values():
    for name in ["sRGB", "Rec.709", "Adobe RGB (1998)", "ProPhoto RGB", "Rec.2100 PQ"]:
        cs = c.color_space(name)
        x = np.array([0.01, 0.2, 0.9])
        np.testing.assert_array_equal(cs.encode(-x), -cs.encode(x))
        np.testing.assert_array_equal(cs.decode(-x), -cs.decode(x))
    # Log curves continue their linear toe below zero (their standards define it).
    cct = c.color_space("ACEScct")
    assert cct.encode(-0.01) == pytest.approx(10.5402377416545 * -0.01 + 0.0729055341958355, rel=1e-14)


def test_srgb_curve_is_iec_61966_2_1():
    cs = c.color_space("sRGB")
    x = np.array([0.0, 0.001, 0.0031308, 0.01, 0.5, 1.0])
    expected = np.where(x <= 0.0031308, 12.92 * x, 1.055 * x ** (1 / 2.4) - 0.055)
    np.testing.assert_allclose(cs.encode(x), expected, rtol=1e-15, atol=0)


@pytest.mark.parametrize(
    "src, dst, theirs_src, theirs_dst, cctf",
    [
        ("sRGB", "ACEScg", "sRGB", "ACEScg", False),
        ("sRGB", "ACEScg", "sRGB", "ACEScg", True),
        ("Display P3", "Rec.2020", "Display P3", "ITU-R BT.2020", False),
        ("Display P3", "Rec.2020", "Display P3", "ITU-R BT.2020", True),
    ],
)
def test_RGB_to_RGB_equals_colour_science(src, dst, theirs_src, theirs_dst, cctf):
    rng = np.random.default_rng(1)
    rgb = rng.uniform(0, 1, (50_000, 3))
    ref = colour.RGB_to_RGB(
        rgb,
        colour_space(theirs_src),
        colour_space(theirs_dst),
        chromatic_adaptation_transform="Bradford",
        apply_cctf_decoding=cctf,
        apply_cctf_encoding=cctf,
    )
    ours = c.RGB_to_RGB(rgb, src, dst, cat="Bradford", decode=cctf, encode=cctf)
    np.testing.assert_allclose(ours, ref, atol=1e-12, rtol=0)
    ours32 = c.RGB_to_RGB(rgb.astype(np.float32), src, dst, cat="Bradford", decode=cctf, encode=cctf)
    assert ours32.dtype == np.float32
    np.testing.assert_allclose(ours32, ref, atol=1e-6, rtol=0)


def test_RGB_to_XYZ_and_back():
    rgb = np.random.default_rng(2).uniform(0, 1, (100, 3))
    XYZ = c.RGB_to_XYZ(rgb, "sRGB", decode=True)
    np.testing.assert_allclose(XYZ, c.color_space("sRGB").decode(rgb) @ c.color_space("sRGB").matrix_RGB_to_XYZ.T, atol=1e-15)
    np.testing.assert_allclose(c.XYZ_to_RGB(XYZ, "sRGB", encode=True), rgb, atol=1e-12)
    # White: RGB 1 ↔ the space's white with Y = 1.
    np.testing.assert_allclose(c.RGB_to_XYZ([1, 1, 1], "Display P3"), c.color_space("Display P3").white_XYZ, atol=1e-15)


def test_transform_is_compiled_cached_and_picklable():
    t = c.Transform("sRGB", "Rec.2020", decode=True, encode=True)
    rgb = np.random.default_rng(3).uniform(0, 1, (7, 5, 3)).astype(np.float32)
    out = t(rgb)
    assert out.shape == rgb.shape and out.dtype == np.float32
    t2 = pickle.loads(pickle.dumps(t))
    np.testing.assert_array_equal(t2(rgb), out)
    np.testing.assert_array_equal(c.RGB_to_RGB(rgb, "sRGB", "Rec.2020", decode=True, encode=True), out)
    custom = c.ColorSpace("wide", [[0.72, 0.28], [0.15, 0.82], [0.12, 0.04]], [0.3127, 0.329], "gamma 2.4")
    t3 = pickle.loads(pickle.dumps(c.Transform("sRGB", custom, encode=True)))
    np.testing.assert_array_equal(t3(rgb), c.Transform("sRGB", custom, encode=True)(rgb))
    # The fused matrix is XYZ→RGB(target) · CAT · RGB→XYZ(source).
    t4 = c.Transform("sRGB", "ProPhoto RGB", cat="CAT02")
    expected = (
        c.color_space("ProPhoto RGB").matrix_XYZ_to_RGB
        @ c.matrix_chromatic_adaptation(c.color_space("sRGB").white, c.color_space("ProPhoto RGB").white, "CAT02")
        @ c.color_space("sRGB").matrix_RGB_to_XYZ
    )
    np.testing.assert_allclose(t4.matrix, expected, atol=1e-15)
    # cat=None: no adaptation.
    t5 = c.Transform("sRGB", "ProPhoto RGB", cat=None)
    np.testing.assert_allclose(t5.matrix, c.color_space("ProPhoto RGB").matrix_XYZ_to_RGB @ c.color_space("sRGB").matrix_RGB_to_XYZ)


def test_non_linear_bradford_transform_path():
    rgb = np.random.default_rng(4).uniform(0.05, 1, (20, 3))
    out = c.RGB_to_RGB(rgb, "sRGB", "ProPhoto RGB", cat="Bradford non-linear")
    XYZ = c.RGB_to_XYZ(rgb, "sRGB")
    expected = c.XYZ_to_RGB(
        c.chromatic_adaptation(XYZ, c.color_space("sRGB").white, c.color_space("ProPhoto RGB").white, "Bradford non-linear"),
        "ProPhoto RGB",
    )
    np.testing.assert_allclose(out, expected, atol=1e-15)


def test_layouts_dtypes_and_bad_input():
    rgb = np.random.default_rng(5).uniform(0, 1, (40, 30, 3))
    ref = c.RGB_to_RGB(rgb, "sRGB", "ACEScg", decode=True)
    np.testing.assert_array_equal(c.RGB_to_RGB(np.asfortranarray(rgb), "sRGB", "ACEScg", decode=True), ref)
    big = np.random.default_rng(6).uniform(0, 1, (80, 60, 6))
    view = big[::2, ::2, ::2]
    np.testing.assert_array_equal(c.RGB_to_RGB(view, "sRGB", "ACEScg"), c.RGB_to_RGB(np.ascontiguousarray(view), "sRGB", "ACEScg"))
    ro = rgb.copy()
    ro.flags.writeable = False
    np.testing.assert_array_equal(c.RGB_to_RGB(ro, "sRGB", "ACEScg", decode=True), ref)
    # uint8/uint16 are image codes: codes of the same type out (issue 16; they were taken as
    # plain numbers), within 1 code of the float pipeline on code / 255.
    codes = (rgb * 255).astype(np.uint8)
    out = c.RGB_to_RGB(codes, "sRGB", "ACEScg")
    assert out.dtype == np.uint8
    assert np.abs(out - np.clip(c.RGB_to_RGB(codes / 255.0, "sRGB", "ACEScg") * 255, 0, 255)).max() <= 1
    with pytest.warns(c.ChromataWarning, match="taken as numbers"):  # other integers: numbers
        assert c.RGB_to_RGB(codes.astype(np.int64), "sRGB", "ACEScg").dtype == np.float64
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 3\)"):
        c.RGB_to_RGB(np.ones((4, 4)), "sRGB", "ACEScg")
    with pytest.raises(ValueError, match="ACEScg"):
        c.RGB_to_RGB(rgb, "sRBG", "ACEScg")
    with pytest.raises(ValueError, match="Bradford"):
        c.RGB_to_RGB(rgb, "sRGB", "ACEScg", cat="Bradfurd")
    with pytest.raises(ValueError, match="clip-preserve-hue"):
        c.RGB_to_RGB(rgb, "sRGB", "ACEScg", gamut="squash")
    with pytest.raises(ValueError, match="transfer function"):
        c.ColorSpace("x", [[0.64, 0.33], [0.3, 0.6], [0.15, 0.06]], [0.3127, 0.329], "Cineon")
    nan = rgb.copy()
    nan[3, 4] = [np.nan, 0.5, np.inf]
    out = c.RGB_to_RGB(nan, "sRGB", "ACEScg", decode=True, encode=False)
    assert not np.isfinite(out[3, 4]).all() and np.isfinite(np.delete(out.reshape(-1, 3), 3 * 30 + 4, 0)).all()
    out32 = c.RGB_to_RGB(nan.astype(np.float32), "sRGB", "Rec.2020", decode=True, encode=True)
    assert not np.isfinite(out32[3, 4]).all()


def test_gamut_mapping():
    rgb = c.RGB_to_RGB([[0.0, 1.0, 0.0], [0.3, 0.4, 0.5], [1.0, 0.0, 0.0]], "Rec.2020", "sRGB")
    mask = c.out_of_gamut(rgb)
    assert mask.tolist() == [True, False, True]
    for method in c.GAMUT_METHODS:
        mapped = c.gamut_map(rgb, method)
        # In-gamut colours are untouched (for "compress": inside its thresholds; near the
        # boundary the ACES RGC compresses in-gamut colours a little too, by design).
        np.testing.assert_array_equal(mapped[1], rgb[1])
        if method != "compress":
            assert not c.out_of_gamut(mapped).any()
    clipped = c.RGB_to_RGB([[0.0, 1.0, 0.0]], "Rec.2020", "sRGB", gamut="clip")
    np.testing.assert_array_equal(clipped, np.clip(rgb[:1], 0, 1))
    # clip-preserve-hue keeps the luminance where it can and moves towards grey.
    hue = c.gamut_map(rgb, "clip-preserve-hue")
    w = c.color_space("sRGB").matrix_RGB_to_XYZ[1]
    Y = rgb @ w
    a = np.clip(Y, 0, 1)
    for i in (0, 2):
        d_in, d_out = rgb[i] - a[i], hue[i] - a[i]
        k = d_out[np.argmax(np.abs(d_in))] / d_in[np.argmax(np.abs(d_in))]
        np.testing.assert_allclose(d_out, k * d_in, atol=1e-12)
    # ACES RGC: published parameters; a distance at the limit maps onto the boundary.
    lim = np.array([1.147, 1.264, 1.312])
    at_limit = np.array([[1 - lim[0], 1.0, 1.0], [1.0, 1 - lim[1], 1 - lim[2]]])  # achromatic = 1
    out = c.gamut_map(at_limit, "compress")
    np.testing.assert_allclose(out, [[0.0, 1.0, 1.0], [1.0, 0.0, 0.0]], atol=1e-12)
    # Independent construction of the compression curve at one distance beyond the threshold.
    thr, p, d = 0.815, 1.2, 1.05
    s_ = (lim[0] - thr) / (((1 - thr) / (lim[0] - thr)) ** -p - 1) ** (1 / p)
    f = thr + (d - thr) / (1 + ((d - thr) / s_) ** p) ** (1 / p)
    np.testing.assert_allclose(c.gamut_map([[1 - d, 1.0, 1.0]], "compress")[0, 0], 1 - f, atol=1e-14)
    # A NaN channel is no colour of the space: out of gamut (the volume code's count agrees).
    assert c.out_of_gamut([[np.nan, 0.5, 0.5], [0.5, 0.5, np.inf], [0.0, 1.0, 0.5]]).tolist() == [True, True, False]


@pytest.mark.parametrize("dtype", [np.uint8, np.uint16])
@pytest.mark.parametrize("space", ["sRGB", "Rec.709", "Rec.2020", "Display P3", "Adobe RGB (1998)", "ProPhoto RGB"])
def test_integer_arrays_are_codes_within_one_code_of_the_exact_pipeline(space, dtype):
    """Issue 16: uint8/uint16 arrays are image codes through the integer kernel (not the raw
    numbers through the float path). Every code of every channel (alone, and as a grey), to
    another space and back to the same one, against the float64 pipeline on code / max,
    clipped and rounded: within 1 code."""
    top = np.iinfo(dtype).max
    k = np.arange(top + 1)
    zeros = np.zeros_like(k)
    codes = np.concatenate([np.stack(p, -1) for p in ((k, zeros, zeros), (zeros, k, zeros), (zeros, zeros, k), (k, k, k))]).astype(dtype)
    for target in ("Rec.2020", space):
        got = c.RGB_to_RGB(codes, space, target, decode=True, encode=True)
        assert got.dtype == dtype and got.shape == codes.shape
        exact = np.clip(c.RGB_to_RGB(codes.astype(np.float64) / top, space, target, decode=True, encode=True) * top, 0, top)
        assert np.abs(got - exact).max() <= 1.0, (space, target, np.abs(got - exact).max())
    # Linear codes (no transfer functions) too, and a single pixel.
    got = c.RGB_to_RGB(codes, space, "ACEScg")
    exact = np.clip(c.RGB_to_RGB(codes.astype(np.float64) / top, space, "ACEScg") * top, 0, top)
    assert np.abs(got - exact).max() <= 1.0
    assert c.RGB_to_RGB(np.array([top, top, top], dtype), space, space, decode=True, encode=True).tolist() == [top, top, top]


@pytest.mark.parametrize("dtype", ["u1", "u2", "f4", "f8"])
def test_big_endian_arrays_convert_as_their_native_twins(dtype):
    """Issue 16 (integer arrays must be codes, never raw numbers through the float path): a
    big-endian uint16 array is codes too, and a big-endian float32 array stays float32. Found
    by trying byte orders this session: '>u2' came back as float64 numbers from 0 to 65535
    (the float path on the raw codes), because `dtype == np.uint16` is False for '>u2'. A
    non-native `out` is refused with the reason (one-byte codes have no byte order)."""
    top = {"u1": 255, "u2": 65535}.get(dtype, 1)
    x = (np.random.default_rng(4).uniform(0, 1, (7, 5, 3)) * top).astype("<" + dtype)
    big = x.astype(">" + dtype)
    t = c.Transform("sRGB", "Display P3", decode=True, encode=True)
    want = t.apply(x)
    for got in (t.apply(big), c.RGB_to_RGB(big, "sRGB", "Display P3", decode=True, encode=True), t.apply(big, out=np.empty_like(x))):
        assert got.dtype == want.dtype and got.dtype.isnative
        np.testing.assert_array_equal(got, want)
    if dtype != "u1":
        with pytest.raises(ValueError, match="native byte order"):
            t.apply(x, out=np.empty(x.shape, ">" + dtype))


def test_other_integer_arrays_are_numbers_with_a_warning_when_they_look_like_codes():
    """Only uint8/uint16 arrays are image codes; other integer arrays are numbers, as in
    colour-science. Values above 1 there are most likely codes of another type, so they warn
    (the result is still the numbers'); a list of small integers does not."""
    t = c.Transform("sRGB", "Display P3", decode=True, encode=True)
    for a in (np.array([[-5, 100, 30000]], np.int16), np.array([[1, 2, 3]], np.uint32), [[255, 128, 0]]):
        with pytest.warns(c.ChromataWarning, match="taken as numbers"):
            got = t.apply(a)
        np.testing.assert_array_equal(got, t.apply(np.asarray(a, dtype=np.float64)))
        with pytest.warns(c.ChromataWarning, match="taken as numbers"):
            c.RGB_to_RGB(a, "sRGB", "Display P3", decode=True, encode=True, out=np.empty(np.shape(a)))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        t.apply([1, 0, 0])
        t.apply(np.zeros((0, 3), np.int32))


def test_integer_kernel_names_the_kernel_this_cpu_runs():
    """Issue 16: which kernel converts 8/16-bit images: the AVX-512 arithmetic where the CPU
    has AVX-512 (and CHROMATA_AVX512 is not 0), else the AVX2 arithmetic where it has AVX2
    and FMA, for RGB codes with toe-and-power curves; the tables for gamut mapping, for
    other channel counts, and on other CPUs."""
    flags = set()
    if os.path.exists("/proc/cpuinfo"):
        for line in open("/proc/cpuinfo"):
            if line.startswith("flags"):
                flags = set(line.split(":", 1)[1].split())
                break
    wide = {"avx512f", "avx512bw", "avx512dq", "avx512vl", "popcnt"} <= flags and os.environ.get("CHROMATA_AVX512") != "0"
    expected = "AVX-512 arithmetic" if wide else "AVX2 arithmetic" if {"avx2", "fma"} <= flags else "tables"
    if not flags:
        pytest.skip("no /proc/cpuinfo to read the CPU's features from")
    t = c.Transform("sRGB", "Rec.2020", decode=True, encode=True)
    assert t.integer_kernel() == expected
    assert c.Transform("Adobe RGB (1998)", "ProPhoto RGB", decode=True, encode=True).integer_kernel() == expected
    assert t.integer_kernel(4) == "tables"
    assert c.Transform("sRGB", "Rec.2020", decode=True, encode=True, gamut="clip").integer_kernel() == "tables"


@pytest.mark.parametrize("dtype", [np.float32, np.float64, np.uint8, np.uint16])
def test_out_receives_the_result_and_out_equal_to_the_input_converts_in_place(dtype):
    """Issue 16: `out=` as in numpy on Transform.apply / RGB_to_RGB / white_balance — the same
    values as a fresh result, in a given array or in place; wrong arrays refused."""
    top = {np.uint8: 255, np.uint16: 65535}.get(dtype, 1)
    x = (np.random.default_rng(3).uniform(-0.05 if top == 1 else 0, 1, (37, 41, 3)) * top).astype(dtype)
    t = c.Transform("sRGB", "Rec.2020", decode=True, encode=True)
    fresh = t.apply(x)
    given = np.empty_like(x)
    assert t.apply(x, out=given) is given
    np.testing.assert_array_equal(given, fresh)
    inplace = x.copy()
    assert c.RGB_to_RGB(inplace, "sRGB", "Rec.2020", decode=True, encode=True, out=inplace) is inplace
    np.testing.assert_array_equal(inplace, fresh)
    # A partly overlapping out gets the result as if the input was read first.
    flat = x.reshape(-1, 3).copy()
    t.apply(flat[1:], out=flat[:-1])
    np.testing.assert_array_equal(flat[:-1], fresh.reshape(-1, 3)[1:])
    # The non-linear transform (colour by colour) honours out too.
    nl = c.Transform("sRGB", "Rec.2020", cat="Bradford non-linear", decode=True, encode=True)
    o = np.empty_like(x)
    np.testing.assert_array_equal(nl.apply(x, out=o), nl.apply(x))
    with pytest.raises(TypeError, match="out must be"):
        t.apply(x, out=np.empty(x.shape, np.float16))
    with pytest.raises(ValueError, match="shape"):
        t.apply(x, out=np.empty((2, 3), dtype))
    with pytest.raises(ValueError, match="C-contiguous"):
        t.apply(x, out=np.empty((41, 37, 3), dtype).transpose(1, 0, 2))
    # white_balance, with and without alpha.
    for channels in (3, 4):
        img = (np.random.default_rng(channels).uniform(0, 1, (23, 19, channels)) * top).astype(dtype)
        ref = c.white_balance(img, "A")
        inplace = img.copy()
        assert c.white_balance(inplace, "A", out=inplace) is inplace
        np.testing.assert_array_equal(inplace, ref)
        given = np.empty_like(img)
        np.testing.assert_array_equal(c.white_balance(img, "A", out=given), ref)
    with pytest.raises(ValueError, match="out must be"):
        c.white_balance(img, "A", out=np.empty((2, 2, 3), dtype))


def test_gamma_function_one_exponent_matches_an_exponent_per_value():
    # The one-exponent call runs the core's vectorised kernel; an exponent array per value runs
    # value by value. Both give the same numbers, in every shape, with negatives, zero and NaN.
    rng = np.random.default_rng(5)
    for shape in [(), (1,), (1, 1), (3, 4), (1001,)]:
        a = rng.uniform(-1.0, 2.0, shape)
        if a.size > 2:
            a.flat[0], a.flat[1] = 0.0, np.nan
        for mode in ("Indeterminate", "Mirror", "Preserve", "Clamp"):
            one = c.gamma_function(a, 2.2, mode)
            each = c.gamma_function(a, np.full(np.shape(a), 2.2), mode)
            assert np.shape(one) == np.shape(a)
            np.testing.assert_array_equal(one, each)
    # colour-science 0.4.7's vectors (colour/models/rgb/transfer_functions/tests/test_gamma.py).
    assert abs(float(c.gamma_function(0.18, 2.2)) - 0.022993204992707) < 1e-12
    assert float(c.gamma_function(-0.18, 2.0)) == pytest.approx(0.0324, abs=1e-12)


# --- colour-science's XYZ_to_sRGB / sRGB_to_XYZ / matrix_RGB_to_RGB / normalised_primary_matrix ---


def _colour_derived(colour, name):
    """colour's space with its matrices derived from primaries and white, as chromata's are
    (colour's sRGB otherwise uses IEC 61966-2-1's four-decimal matrices)."""
    cs = colour.RGB_COLOURSPACES[name].copy()
    cs.use_derived_transformation_matrices(True)
    return cs


@pytest.mark.parametrize("illuminant", [(0.3127, 0.3290), (0.3457, 0.3585), (0.44757, 0.40745)])
@pytest.mark.parametrize("cat", ["CAT02", "Bradford", None])
def test_XYZ_to_sRGB_against_colour(illuminant, cat):
    colour = pytest.importorskip("colour")
    XYZ = np.random.default_rng(11).uniform(0, 1, (10_000, 3))
    srgb = _colour_derived(colour, "sRGB")
    for encode in (True, False):
        ours = c.XYZ_to_sRGB(XYZ, np.array(illuminant), cat, encode)
        theirs = colour.XYZ_to_RGB(XYZ, srgb, np.array(illuminant), cat, apply_cctf_encoding=encode)
        # Negative linear values: colour extends the curve's linear toe (−0.5 → −6.46), chromata
        # mirrors the curve (−0.5 → −0.735; guide's table): compared through the decoding.
        linear = colour.XYZ_to_RGB(XYZ, srgb, np.array(illuminant), cat)
        neg = linear < 0
        assert 0.01 < neg.mean() < 0.5
        np.testing.assert_allclose(ours[~neg], theirs[~neg], rtol=1e-12, atol=1e-12)
        expected_neg = -colour.cctf_encoding(-linear[neg], "sRGB") if encode else linear[neg]
        np.testing.assert_allclose(ours[neg], expected_neg, rtol=1e-12, atol=1e-12)
        back = c.sRGB_to_XYZ(ours, np.array(illuminant), cat, encode)
        np.testing.assert_allclose(back, XYZ, atol=1e-12)
        rgb = np.random.default_rng(12).uniform(0, 1, (10_000, 3))
        np.testing.assert_allclose(
            c.sRGB_to_XYZ(rgb, np.array(illuminant), cat, encode),
            colour.RGB_to_XYZ(rgb, srgb, np.array(illuminant), cat, apply_cctf_decoding=encode),
            rtol=1e-12, atol=1e-12,
        )


def test_XYZ_to_sRGB_colours_published_values():
    """colour's own expectations (colour/models/rgb/tests/test_common.py), made with IEC
    61966-2-1's rounded matrices: chromata's derived matrix lands within 2·10⁻⁴ of them."""
    cases = [
        (([0.20654008, 0.12197225, 0.05136952],), [0.70573936, 0.19248266, 0.22354169]),
        (([0.14222010, 0.23042768, 0.10495772],), [0.25847003, 0.58276102, 0.29718877]),
        (([0.07818780, 0.06157201, 0.28099326], [0.34570, 0.35850]), [0.09838967, 0.25404426, 0.65130925]),
        (([0.20654008, 0.12197225, 0.05136952], [0.44757, 0.40745], "Bradford"), [0.60873814, 0.23259548, 0.43714892]),
        (([0.20654008, 0.12197225, 0.05136952], (0.3127, 0.3290), "CAT02", False), [0.45620520, 0.03081070, 0.04091953]),
    ]
    for args, expected in cases:
        np.testing.assert_allclose(c.XYZ_to_sRGB(*args), expected, atol=2e-4)
    np.testing.assert_allclose(c.sRGB_to_XYZ([0.70573936, 0.19248266, 0.22354169]), [0.20654290, 0.12197943, 0.05137140], atol=2e-4)
    assert np.array_equal(c.XYZ_to_sRGB([[0.0, 0.0, 0.0]], "A"), [[0.0, 0.0, 0.0]])


@pytest.mark.parametrize("pair", [("sRGB", "Display P3"), ("ITU-R BT.2020", "sRGB"), ("ACES2065-1", "ProPhoto RGB"), ("Adobe RGB (1998)", "ITU-R BT.709")])
# (not "Von Kries": colour's HPE is normalised to D65, chromata's to E, the guide's table)
@pytest.mark.parametrize("cat", ["CAT02", "Bradford", None])
def test_matrix_RGB_to_RGB_against_colour(pair, cat):
    colour = pytest.importorskip("colour")
    a, b = (_colour_derived(colour, name) for name in pair)
    np.testing.assert_allclose(c.matrix_RGB_to_RGB(pair[0], pair[1], cat), colour.matrix_RGB_to_RGB(a, b, cat), atol=1e-13)


def test_normalised_primary_matrix_is_the_same_function():
    assert c.normalised_primary_matrix is c.normalized_primary_matrix
