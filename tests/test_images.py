"""Image files, white balance, illuminant estimation, the demo and the white-balance command."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

import chromata as c
from chromata.cli import main

colour = pytest.importorskip("colour")


def run(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "chromata", *args], capture_output=True, text=True, cwd=cwd)


@pytest.mark.parametrize(
    "name, dtype, channels",
    [("a.png", np.uint16, 3), ("b.png", np.uint8, 4), ("c.tif", np.uint16, 3), ("d.tif", np.float32, 3),
     ("e.exr", np.float16, 3), ("f.exr", np.float32, 4), ("g.tif", np.uint8, 3)],
)
def test_round_trips_are_bit_exact(tmp_path, name, dtype, channels):
    rng = np.random.default_rng(0)
    if np.issubdtype(dtype, np.integer):
        img = rng.integers(0, np.iinfo(dtype).max + 1, (17, 23, channels)).astype(dtype)
    else:
        img = rng.normal(0.5, 2.0, (17, 23, channels)).astype(dtype)
    path = tmp_path / name
    c.write_image(path, img, color_space="ACEScg" if name.endswith(".exr") else None)
    back, info = c.read_image(path)
    assert back.dtype == img.dtype and back.shape == img.shape
    np.testing.assert_array_equal(back, img)
    assert info["alpha"] == (channels == 4)
    if name.endswith(".exr"):
        assert info["color_space"] == "ACEScg"
        np.testing.assert_allclose(info["adopted_neutral"], c.color_space("ACEScg").white, atol=1e-6)


def test_jpeg_and_conversions(tmp_path):
    img = np.linspace(0, 1, 16 * 16 * 3).reshape(16, 16, 3).astype(np.float32)
    c.write_image(tmp_path / "a.jpg", img, bit_depth=8)
    back, info = c.read_image(tmp_path / "a.jpg")
    assert back.dtype == np.uint8 and info["format"] == "JPEG"
    assert np.abs(back.astype(float) / 255 - img).max() < 0.05  # lossy
    c.write_image(tmp_path / "h.exr", img, bit_depth=16)
    assert c.read_image(tmp_path / "h.exr")[0].dtype == np.float16
    c.write_image(tmp_path / "i.png", img, bit_depth=16)
    back, _ = c.read_image(tmp_path / "i.png")
    np.testing.assert_array_equal(back, np.round(img * 65535).astype(np.uint16))


def test_bad_files_are_clear_errors(tmp_path):
    img = np.zeros((4, 4, 3), np.uint8)
    c.write_image(tmp_path / "ok.png", img)
    with pytest.raises(FileExistsError):
        c.write_image(tmp_path / "ok.png", img)
    data = (tmp_path / "ok.png").read_bytes()
    (tmp_path / "trunc.png").write_bytes(data[: len(data) // 2])
    with pytest.raises(ValueError, match="trunc.png"):
        c.read_image(tmp_path / "trunc.png")
    (tmp_path / "junk.tif").write_bytes(b"II*\0" + b"\xff" * 50)
    with pytest.raises(ValueError, match="junk.tif"):
        c.read_image(tmp_path / "junk.tif")
    with pytest.raises(FileNotFoundError):
        c.read_image(tmp_path / "missing.png")
    with pytest.raises(ValueError, match="unsupported image format"):
        c.write_image(tmp_path / "x.bmp", img)
    with pytest.raises(ValueError, match="8-bit"):
        c.write_image(tmp_path / "x.jpg", img.astype(np.uint16))
    with pytest.raises(OSError):
        c.write_image(tmp_path / "no-dir" / "x.png", img)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["junk.tif", "ok.png", "trunc.png"]  # nothing partial


def test_white_balance_equals_colour_science_pipeline_to_1_lsb():
    # decode (sRGB) → chromatic_adaptation (Bradford, A → D65 whites) → encode, in colour-science,
    # against chromata's fused 16-bit kernel with dither.
    rng = np.random.default_rng(1)
    img = rng.integers(0, 65536, (64, 48, 3)).astype(np.uint16)
    out = c.white_balance(img, "A", "D65", cat="Bradford", highlights="clip")
    srgb = colour.RGB_COLOURSPACES["sRGB"].copy()
    srgb.use_derived_transformation_matrices(True)
    lin = colour.models.eotf_sRGB(img / 65535.0)
    XYZ = colour.RGB_to_XYZ(lin, srgb, srgb.whitepoint, chromatic_adaptation_transform=None)
    w_a, w_d65 = colour.xy_to_XYZ(c.white_point("A")), colour.xy_to_XYZ(c.white_point("D65"))
    XYZ = colour.adaptation.chromatic_adaptation_VonKries(XYZ, w_a, w_d65, transform="Bradford")
    ref = colour.models.eotf_inverse_sRGB(colour.XYZ_to_RGB(XYZ, srgb, srgb.whitepoint, chromatic_adaptation_transform=None))
    ref16 = np.clip(ref, 0, 1) * 65535
    assert np.abs(out.astype(float) - ref16).max() <= 1.0
    assert out.dtype == np.uint16
    # Without dither it rounds.
    plain = c.white_balance(img, "A", "D65", cat="Bradford", dither=False, highlights="clip")
    assert np.abs(plain.astype(float) - ref16).max() <= 0.51


def test_grey_card_under_3200K_comes_back_neutral():
    srgb = c.color_space("sRGB")
    # A grey card (reflectance 0.18) under a 3200 K black body, as an sRGB camera without white
    # balance would record it.
    wl = np.arange(360.0, 831.0, 5.0)
    XYZ = c.sd_to_XYZ(c.Spectrum(wl, np.full(wl.size, 0.18)), illuminant=c.blackbody(3200.0, wl))
    rgb = c.XYZ_to_RGB(c.chromatic_adaptation(XYZ, [1 / 3, 1 / 3], srgb.white, "XYZ Scaling", degree=0.0) * 1.0, srgb, encode=True)
    img = np.broadcast_to(rgb.astype(np.float32), (8, 8, 3)).copy()
    out = c.white_balance(img, "3200K", "D65", cat="CAT16")
    lin = srgb.decode(out.astype(np.float64))
    xy = c.XYZ_to_xy(lin.reshape(-1, 3) @ srgb.matrix_RGB_to_XYZ.T)
    np.testing.assert_allclose(xy, np.broadcast_to(c.white_point("D65"), xy.shape), atol=2e-6)
    # Alpha passes through untouched; float16 keeps its dtype.
    rgba = np.concatenate([img, np.full((8, 8, 1), 0.25, np.float32)], -1)
    out4 = c.white_balance(rgba, "3200K")
    np.testing.assert_array_equal(out4[..., 3], 0.25)
    assert c.white_balance(img.astype(np.float16), "3200K").dtype == np.float16


def test_grey_images_are_refused_as_grey(tmp_path, capsys):
    """A grey (or grey + alpha) image has no colour to balance: said so, from Python and from the
    CLI (one line naming the file), instead of a bare shape complaint."""
    for channels in (1, 2):
        with pytest.raises(ValueError, match=r"a grey image \(shape \(4, 5, %d\)\) has no colour to balance" % channels):
            c.white_balance(np.zeros((4, 5, channels), np.uint8), source="A")
    c.write_image(tmp_path / "grey.png", np.zeros((4, 5, 1), np.uint8))
    assert main(["white-balance", str(tmp_path / "grey.png"), "-o", str(tmp_path / "o.png"), "--from", "A", "-q"]) == 1
    err = capsys.readouterr().err
    assert "grey.png: a grey image" in err and "white balance needs RGB" in err, err
    assert not (tmp_path / "o.png").exists()


def test_white_balance_sources():
    rng = np.random.default_rng(2)
    img = rng.integers(0, 256, (20, 30, 3)).astype(np.uint8)
    a = c.white_balance(img, "0.44758,0.40745", dither=False)
    b = c.white_balance(img, c.white_point("A"), dither=False)
    np.testing.assert_array_equal(a, b)
    # A neutral patch: make the top-left 5×5 a uniform colour and balance on it.
    img[:5, :5] = [200, 150, 100]
    out = c.white_balance(img, patch=(0, 0, 5, 5), dither=False)
    assert np.ptp(out[:5, :5].reshape(-1, 3).astype(int), axis=1).max() <= 1
    out2 = c.white_balance(img, neutral=[200, 150, 100], dither=False)
    np.testing.assert_array_equal(out, out2)
    with pytest.raises(ValueError, match="patch"):
        c.white_balance(img, patch=(25, 15, 10, 10))
    with pytest.raises(ValueError, match="unknown light"):
        c.white_balance(img, "A12")
    with pytest.raises(ValueError, match="source light"):
        c.white_balance(img)
    with pytest.raises(ValueError, match=r"\(H, W, C\)"):
        c.white_balance(img[..., 0], "A")
    for spec, expected in [("3200K", c.CCT_to_xy([[3200.0]])[0]), ("3200K,-0.003", c.CCT_to_xy([3200.0, -0.003])),
                           ("5500K/+10", c.temperature_tint_to_xy([5500.0, 10.0])), ("D50", c.white_point("D50"))]:
        np.testing.assert_allclose(c.light_xy(spec), expected, atol=0)


def test_estimate_illuminant_recovers_a_gray_world_scene():
    # A scene whose reflectances average to grey, rendered under a 4000 K black body (linear
    # sRGB, no white balance): gray-world recovers the CCT within 2 %.
    rng = np.random.default_rng(3)
    wl = np.arange(360.0, 831.0, 5.0)
    base = rng.uniform(0.05, 0.95, (500, wl.size))
    refl = np.concatenate([base, 1.0 - base])  # mean exactly 0.5 at every wavelength
    light = c.blackbody(4000.0, wl)
    XYZ = c.sd_to_XYZ(c.Spectrum(wl, refl), illuminant=light)
    white = c.sd_to_XYZ(c.Spectrum(wl, np.ones(wl.size)), illuminant=light)
    XYZ = XYZ / white[1]  # scale only: no adaptation
    srgb = c.color_space("sRGB")
    img = c.XYZ_to_RGB(XYZ, srgb).reshape(20, 50, 3)
    est = c.estimate_illuminant(img, "gray-world", encoded=False)
    assert abs(est["CCT"] - 4000) / 4000 < 0.02
    for m in c.ESTIMATION_METHODS:
        r = c.estimate_illuminant(np.clip(img, 0, 1), m, encoded=False)
        assert 2000 < r["CCT"] < 20000 and len(r["xy"]) == 2
    with pytest.raises(ValueError, match="gray-world, white-patch"):
        c.estimate_illuminant(img, "retinex")
    # British spelling, as in "colour"
    np.testing.assert_array_equal(c.estimate_illuminant(img, "grey-world")["xy"], c.estimate_illuminant(img, "gray-world")["xy"])


def test_demo_command(tmp_path):
    r = run("demo", "-o", str(tmp_path / "fig.png"))
    assert r.returncode == 0, r.stderr
    assert "Bradford" in r.stdout and (tmp_path / "fig.png").exists()
    fig, info = c.read_image(tmp_path / "fig.png")
    assert fig.dtype == np.uint8 and fig.shape[0] > 100
    # The default output is chromata-demo.png in the current directory.
    r = run("demo", cwd=tmp_path)
    assert r.returncode == 0 and (tmp_path / "chromata-demo.png").exists()
    # Like every other command, it does not replace a file without --force.
    r = run("demo", cwd=tmp_path)
    assert r.returncode == 2 and "exists; pass --force" in r.stderr
    assert run("demo", "--force", cwd=tmp_path).returncode == 0


def test_demo_photo_reproduces_figure_2_15(tmp_path):
    """`demo --photo`: the shipped photograph under D65, A, 3200 K, D50, E and F2 by CAT02 —
    each panel within 1 code of colour-science's own construction (sRGB decode, its sRGB
    matrix, its CAT02 chromatic_adaptation, encode)."""
    pytest.importorskip("matplotlib")
    colour = pytest.importorskip("colour")
    from chromata.demo import PHOTO_LIGHTS, _photo_panels

    panels = _photo_panels()
    assert [t for t, _ in panels] == [t for t, _ in PHOTO_LIGHTS]
    original = panels[0][1]
    assert original.dtype == np.uint8 and original.shape == (300, 256, 3)
    srgb = colour.RGB_COLOURSPACES["sRGB"]
    lin = colour.cctf_decoding(original / 255.0, "sRGB")
    XYZ = lin @ srgb.matrix_RGB_to_XYZ.T
    white = c.xy_to_XYZ(c.white_point("D65"))
    for (title, light), (_, panel) in zip(PHOTO_LIGHTS[1:], panels[1:]):
        target = c.xy_to_XYZ(c.light_xy(light))
        adapted = colour.chromatic_adaptation(XYZ, white, target, method="Von Kries", transform="CAT02")
        expected = np.round(np.clip(colour.cctf_encoding(np.clip(adapted @ srgb.matrix_XYZ_to_RGB.T, 0, 1), "sRGB"), 0, 1) * 255)
        diff = np.abs(panel.astype(float) - expected)
        assert diff.max() <= 1, (title, diff.max())
    # Warmer lights make the picture warmer: red over blue rises from D65 to A.
    ratio = [p[..., 0].mean() / p[..., 2].mean() for _, p in panels]
    assert ratio[1] > ratio[2] > ratio[3] > ratio[0]
    from chromata.cli import main

    assert main(["demo", "--photo", "-o", str(tmp_path / "photo.png"), "-q"]) == 0
    fig, _ = c.read_image(tmp_path / "photo.png")
    assert fig.shape[0] > 600
    assert main(["demo", "--photo", "-o", str(tmp_path / "photo.svg")]) == 2


def test_demo_figure_says_which_transform_won(tmp_path):
    import xml.etree.ElementTree as ET

    from chromata.demo import run_demo

    result = run_demo(tmp_path / "f.svg")
    best = min(result["rows"], key=lambda r: r[1])
    assert result["best"] == best[0]
    texts = [t.text for t in ET.parse(tmp_path / "f.svg").getroot().iter("{http://www.w3.org/2000/svg}text")]
    assert texts[0].startswith("ColorChecker (N. Ohta) under illuminant A") and "CIEDE2000" in texts[1]
    assert f"★ {best[0]}" in texts
    for name, mean, mx in result["rows"]:  # each chart's mean / max ΔE2000 is printed on it
        assert f"ΔE00 {mean:.2f} / {mx:.2f}" in texts
    # Without matplotlib: the default figure is SVG; a PNG is refused up front with the way out.
    code = "import sys; sys.modules['matplotlib'] = None; from chromata.cli import main; sys.exit(main(sys.argv[1:]))"
    r = subprocess.run([sys.executable, "-c", code, "demo"], cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 0 and (tmp_path / "chromata-demo.svg").exists() and not (tmp_path / "chromata-demo.png").exists()
    r = subprocess.run([sys.executable, "-c", code, "demo", "-o", "x.png"], cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 2 and "-o chromata-demo.svg" in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_demo_results_make_sense():
    from chromata.demo import run_demo

    import tempfile

    with tempfile.TemporaryDirectory() as d:
        rows = {name: (mean, mx) for name, mean, mx in run_demo(os.path.join(d, "f.png"))["rows"]}
    # Sharpened cone spaces beat scaling XYZ (the classic result; Fairchild, Color Appearance Models, ch. 9).
    assert rows["Bradford"][0] < rows["XYZ Scaling"][0] and rows["CAT02"][0] < rows["XYZ Scaling"][0]


def test_white_balance_command(tmp_path):
    img = (np.random.default_rng(4).uniform(0.2, 0.8, (12, 16, 3)) * 65535).astype(np.uint16)
    for name in ["a.png", "b.tif"]:
        c.write_image(tmp_path / name, img)
    (tmp_path / "bad.png").write_bytes(b"not an image")
    before = (tmp_path / "a.png").read_bytes()
    out = tmp_path / "out"
    report = tmp_path / "r.json"
    code = main(["white-balance", str(tmp_path / "a.png"), str(tmp_path / "b.tif"), str(tmp_path / "bad.png"),
                 "-o", str(out), "--from", "A", "--json", str(report)])
    assert code == 1  # one file failed, the others were done
    assert sorted(p.name for p in out.iterdir()) == ["a.png", "b.tif"]
    r = json.loads(report.read_text())
    ok = {os.path.basename(f["input"]): f for f in r["files"]}
    assert ok["a.png"]["ok"] and not ok["bad.png"]["ok"] and r["failed"] == 1
    np.testing.assert_allclose(ok["a.png"]["source_xy"], c.white_point("A"))
    # The report says what went in and came out: sample types and channels.
    assert (ok["a.png"]["input_samples"], ok["a.png"]["output_samples"], ok["a.png"]["channels"]) == ("uint16", "uint16", 3)
    balanced, _ = c.read_image(out / "a.png")
    np.testing.assert_array_equal(balanced, c.white_balance(img, "A", cat="CAT16"))
    assert (tmp_path / "a.png").read_bytes() == before  # input intact
    # Existing outputs and inputs are not overwritten without --force.
    r = run("white-balance", str(tmp_path / "a.png"), "-o", str(out / "a.png"), "--from", "A")
    assert r.returncode != 0 and "exists" in r.stderr
    r = run("white-balance", str(tmp_path / "a.png"), "-o", str(tmp_path / "a.png"), "--from", "A")
    assert r.returncode != 0 and "overwrite the input" in r.stderr and (tmp_path / "a.png").read_bytes() == before
    r = run("white-balance", str(tmp_path / "a.png"), "-o", str(tmp_path / "c.png"), "--auto", "gray-world")
    assert r.returncode == 0, r.stderr
    r = run("white-balance", str(tmp_path / "a.png"), "-o", str(tmp_path / "d.png"), "--from", "nope")
    assert r.returncode == 2 and "unknown light" in r.stderr and "Traceback" not in r.stderr
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        if not os.access(ro, os.W_OK):  # root may write anyway
            r = run("white-balance", str(tmp_path / "a.png"), "-o", str(ro) + os.sep, "--from", "A")
            assert r.returncode != 0 and "not writable" in r.stderr
    finally:
        ro.chmod(0o700)


def test_white_balance_report_names_the_written_sample_type(tmp_path):
    img = np.random.default_rng(5).uniform(0.1, 0.9, (6, 8, 4)).astype(np.float32)
    c.write_image(tmp_path / "f.exr", img)
    for out, depth, want in [("h.exr", "16", "float16"), ("i.tif", "16", "uint16"), ("b.png", "8", "uint8"), ("g.exr", None, "float32")]:
        report = tmp_path / (out + ".json")
        args = ["white-balance", str(tmp_path / "f.exr"), "-o", str(tmp_path / out), "--from", "A", "--json", str(report), "-q"]
        assert main(args + (["--bit-depth", depth] if depth else [])) == 0
        f = json.loads(report.read_text())["files"][0]
        assert (f["input_samples"], f["output_samples"], f["channels"]) == ("float32", want, 4), out
        assert c.read_image(tmp_path / out)[0].dtype == np.dtype(want), out


def test_white_balance_refuses_outputs_it_cannot_make_up_front(tmp_path):
    img = (np.random.default_rng(4).uniform(0.2, 0.8, (12, 16, 3)) * 65535).astype(np.uint16)
    for name in ["a.png", "b.tif"]:
        c.write_image(tmp_path / name, img)
    inputs = [str(tmp_path / "a.png"), str(tmp_path / "b.tif")]
    # Several inputs and an output that names an image file: a typo, not a folder to make.
    r = run("white-balance", *inputs, "-o", str(tmp_path / "result.tif"), "--from", "A")
    assert r.returncode == 2 and "names an image file" in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "result.tif").exists()
    # One output file in a folder that does not exist: refused before any work, with the fix.
    r = run("white-balance", inputs[0], "-o", str(tmp_path / "missing" / "x.png"), "--from", "A")
    assert r.returncode == 2 and "does not exist" in r.stderr and "mkdir -p" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and not (tmp_path / "missing").exists()
    # A folder without an image extension is still made for several inputs.
    r = run("white-balance", *inputs, "-o", str(tmp_path / "made"), "--from", "A")
    assert r.returncode == 0, r.stderr
    assert sorted(p.name for p in (tmp_path / "made").iterdir()) == ["a.png", "b.tif"]


def test_half_float_tiff_round_trips_and_tifffile_reads_it(tmp_path):
    """float16 data is written to TIFF as half floats (SampleFormat 3, BitsPerSample 16: Adobe's
    TIFF Technical Note 3), bit for bit, and tifffile (an independent reader) reads the same."""
    import tifffile

    bits = np.array([0x3C00, 0xBC00, 0x0001, 0x7BFF, 0x7C00, 0x0000, 0x3555, 0x8000, 0x4000], np.uint16)
    for shape in ((3, 4, 3), (3, 4, 1), (3, 4, 4)):
        half = np.resize(bits, shape).view(np.float16)
        path = tmp_path / f"h{shape[-1]}.tif"
        c.write_image(path, half)
        back, info = c.read_image(path)
        assert back.dtype == np.float16 and info["sample"] == "float" and info["bit_depth"] == 16
        np.testing.assert_array_equal(back.view(np.uint16), half.view(np.uint16))
        theirs = tifffile.imread(path)
        assert theirs.dtype == np.float16
        np.testing.assert_array_equal(theirs.reshape(shape).view(np.uint16), half.view(np.uint16))
    # PNG and JPEG cannot hold half floats: refused with the way out; bit_depth is checked.
    with pytest.raises(ValueError, match="half-float data can only be written to OpenEXR .* or TIFF .*; pass bit_depth=16 or 8"):
        c.write_image(tmp_path / "h.png", np.zeros((2, 2, 3), np.float16))
    c.write_image(tmp_path / "h16.png", np.full((2, 2, 3), 0.5, np.float16), bit_depth=16)
    assert c.read_image(tmp_path / "h16.png")[0].max() == 32768
    for bad in (12, 0, "16"):
        with pytest.raises(ValueError, match="bit_depth must be 8, 16 or 32"):
            c.write_image(tmp_path / "x.tif", np.zeros((2, 2, 3), np.float32), bit_depth=bad)
    # Integer codes as 32-bit float: divided by their largest code.
    c.write_image(tmp_path / "f.tif", np.array([[[0, 32768, 65535]]], np.uint16), bit_depth=32)
    np.testing.assert_array_equal(c.read_image(tmp_path / "f.tif")[0], np.array([[[0, 32768 / 65535, 1]]], np.float32))


def test_white_balance_bit_depth_option(tmp_path, capsys):
    """`--bit-depth`: an output format that cannot hold the samples is refused before the work,
    naming the option; with it, the samples are converted, float data clipped and counted so,
    and linear light in integers warned about. The report records the option."""
    rng = np.random.default_rng(5)
    c.write_image(tmp_path / "i16.tif", (rng.uniform(0.2, 0.8, (6, 8, 3)) * 65535).astype(np.uint16))
    c.write_image(tmp_path / "f.tif", rng.uniform(0, 1.2, (6, 8, 3)).astype(np.float16))
    wb = lambda src, dst, *more: main(["white-balance", str(tmp_path / src), "-o", str(tmp_path / dst), "--from", "A", *more])
    cases = [
        ("i16.tif", "a.jpg", "JPEG holds 8-bit samples and the output would have 16-bit integer samples; pass --bit-depth 8"),
        ("f.tif", "b.png", "PNG holds 8- or 16-bit integer samples and the output would have half-float samples; pass --bit-depth 16 or 8"),
        ("i16.tif", "c.exr", "OpenEXR holds float samples and the output would have 16-bit integer samples; write .tif or .png"),
    ]
    for src, dst, message in cases:
        assert wb(src, dst) == 1
        err = capsys.readouterr().err
        assert message in err and not (tmp_path / dst).exists(), err
    # An extension that names no format is refused up front (exit 2), as develop does.
    assert wb("i16.tif", "a.webp") == 2
    err = capsys.readouterr().err
    assert "a.webp: the output's extension decides its format: .tif, .png, .exr or .jpg" in err and err.count("\n") == 1, err
    assert wb("i16.tif", "a.jpg", "--bit-depth", "8", "-q") == 0
    assert c.read_image(tmp_path / "a.jpg")[0].dtype == np.uint8
    assert wb("f.tif", "b.png", "--bit-depth", "16", "--json", str(tmp_path / "r.json")) == 0
    err = capsys.readouterr().err
    assert "linear light written as 16-bit integers" in err, err
    record = json.loads((tmp_path / "r.json").read_text())["files"][0]
    assert record["options"]["bit_depth"] == 16
    out = c.read_image(tmp_path / "b.png")[0]
    assert out.dtype == np.uint16
    assert record["clipped_pixels"] == int(np.count_nonzero(((out == 0) | (out == 65535)).any(-1))) > 0
    # Half-float TIFF in, half-float TIFF out; --bit-depth 32 makes it float32.
    assert wb("f.tif", "h.tif", "-q") == 0 and c.read_image(tmp_path / "h.tif")[0].dtype == np.float16
    assert wb("f.tif", "s.tif", "--bit-depth", "32", "-q") == 0 and c.read_image(tmp_path / "s.tif")[0].dtype == np.float32


@pytest.mark.parametrize("space", ["sRGB", "Display P3", "Rec.2020", "Adobe RGB (1998)", "ProPhoto RGB"])
def test_icc_profiles_written_and_identified(tmp_path, space):
    img = np.random.default_rng(5).integers(0, 65536, (8, 8, 3)).astype(np.uint16)
    for ext in ("png", "tif"):
        path = tmp_path / f"a.{ext}"
        c.write_image(path, img, color_space=space, overwrite=True)
        back, info = c.read_image(path)
        assert info["icc_profile"] is not None and info["color_space"] == space
        np.testing.assert_array_equal(back, img)


def test_unknown_icc_profile_warns_not_guesses(tmp_path):
    from chromata import _core

    icc = bytearray(_core.icc_profile_for("sRGB"))
    img = np.zeros((4, 4, 3), np.uint8)
    # A profile with other primaries: write V-Gamut-like colorants by using a space without a
    # standard profile is not possible, so corrupt the data instead: unreadable → unknown.
    c.write_image(tmp_path / "u.png", img, icc_profile=bytes(icc[:200]))
    with pytest.warns(c.ChromataWarning, match="matches no built-in"):
        _, info = c.read_image(tmp_path / "u.png")
    assert info["color_space"] is None
    with pytest.warns(c.ChromataWarning, match="no standard ICC profile"):
        c.write_image(tmp_path / "v.png", img, color_space="V-Gamut")


@pytest.mark.parametrize("dtype", [np.uint8, np.uint16])
@pytest.mark.parametrize("encoded", [True, False])
def test_estimate_illuminant_of_codes_equals_the_definitions(dtype, encoded):
    """Issue 16: 8/16-bit images are estimated from their codes in the core (histograms) — the
    same as the definitions on the decoded float64 image (numpy here), to 1e-12."""
    top = np.iinfo(dtype).max
    rng = np.random.default_rng(7)
    img = rng.integers(0, top + 1, (123, 77, 4), dtype=dtype)
    img[::9, ::5, :3] = top  # clipped pixels, which white patch ignores
    cs = c.color_space("Display P3")
    lin = img[..., :3].astype(np.float64) / top
    lin = (cs.decode(lin) if encoded else lin).reshape(-1, 3)
    unclipped = lin[(lin < 0.999).all(-1)]
    expected = {
        "gray-world": lin.mean(0),
        "white-patch": unclipped.max(0),
        "shades-of-gray": np.mean(np.abs(lin) ** 3.5, axis=0) ** (1 / 3.5),
    }
    for method, rgb in expected.items():
        got = c.estimate_illuminant(img, method, "Display P3", encoded, p=3.5)
        np.testing.assert_allclose(got["RGB"], rgb, rtol=1e-12, atol=1e-15, err_msg=method)
        # The float path (the image as float64 values) gives the same light.
        floats = c.estimate_illuminant(img.astype(np.float64) / top, method, "Display P3", encoded, p=3.5)
        np.testing.assert_allclose(got["xy"], floats["xy"], atol=1e-12, err_msg=method)


def _png_with_chunks(path, rgb, gama=None, chrm=None):
    """An 8-bit RGB PNG built chunk by chunk (PNG 3rd edition 5.3, 11.2.1, 11.3.2.1-2), so
    the gAMA and cHRM values are the test's, not a writer's."""
    import struct
    import zlib

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    h, w, _ = rgb.shape
    raw = b"".join(b"\0" + rgb[y].tobytes() for y in range(h))
    body = chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
    if gama is not None:
        body += chunk(b"gAMA", struct.pack(">I", gama))
    if chrm is not None:
        body += chunk(b"cHRM", struct.pack(">8I", *chrm))
    body += chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")
    path.write_bytes(b"\x89PNG\r\n\x1a\n" + body)


def test_png_gama_and_chrm_are_read_and_decide_linear(tmp_path, capsys):
    """gAMA and cHRM are read (they were lost on reading before: png 0.18 fills other fields);
    a PNG whose gAMA is 1.0 is linear light for white-balance, and keeps its gAMA; another
    power law is warned about. Pillow, an independent reader, agrees on the chunks."""
    from PIL import Image

    rgb = np.random.default_rng(6).integers(20, 230, (4, 6, 3), dtype=np.uint8)
    rec2020 = [31270, 32900, 70800, 29200, 17000, 79700, 13100, 4600]  # white, red, green, blue ×10⁵ (ITU-R BT.2020)
    _png_with_chunks(tmp_path / "lin.png", rgb, gama=100000, chrm=rec2020)
    _png_with_chunks(tmp_path / "g18.png", rgb, gama=55556)
    _png_with_chunks(tmp_path / "g22.png", rgb, gama=45455)
    img, info = c.read_image(tmp_path / "lin.png")
    assert info["gamma"] == 1.0 == Image.open(tmp_path / "lin.png").info["gamma"]
    np.testing.assert_allclose(info["chromaticities"], [[0.708, 0.292], [0.17, 0.797], [0.131, 0.046], [0.3127, 0.329]])
    assert info["color_space"] == "Rec.2020"
    report = tmp_path / "r.json"
    assert main(["white-balance", str(tmp_path / "lin.png"), "-o", str(tmp_path / "o.png"), "--from", "A", "--json", str(report), "-q"]) == 0
    record = json.loads(report.read_text())["files"][0]
    assert record["encoded"] is False and record["space"] == "Rec.2020" and record["file_gamma"] == 1.0
    assert record["highlights"] == "clip"  # the default for linear data
    expected = c.white_balance(img, "A", space="Rec.2020", encoded=False, cat="CAT16", highlights="clip")
    np.testing.assert_array_equal(c.read_image(tmp_path / "o.png")[0], expected)
    assert Image.open(tmp_path / "o.png").info["gamma"] == 1.0
    assert main(["white-balance", str(tmp_path / "g18.png"), "-o", str(tmp_path / "o18.png"), "--from", "A"]) == 0
    assert "gAMA says gamma 1.80" in capsys.readouterr().err
    assert main(["white-balance", str(tmp_path / "g22.png"), "-o", str(tmp_path / "o22.png"), "--from", "A"]) == 0
    assert "gAMA" not in capsys.readouterr().err


@pytest.mark.parametrize("dtype", [np.uint8, np.uint16, np.float16, np.float32])
@pytest.mark.parametrize("shape", [(37, 53), (32, 53), (37, 48), (17, 16), (5, 3)])
def test_tiled_tiffs_with_separate_planes_read_as_tifffile_reads_them(tmp_path, dtype, shape):
    """Tiled TIFFs with PlanarConfiguration 2 (TIFF 6.0 sections 15 and 8): before, every one
    whose height was not a multiple of the tile length failed as "corrupt" (the tiff crate's
    image-rs/image-tiff#403); they are now read tile by tile. tifffile wrote them and is the
    reference; chunky tiled and planar striped files are the same pixels."""
    import tifffile

    rng = np.random.default_rng(7)
    planes = (rng.random((3, *shape)) * 200).astype(dtype)
    rgb = np.moveaxis(planes, 0, -1)
    for name, kw in {
        "planar_tiled": dict(planarconfig="separate", tile=(16, 16)),
        "chunky_tiled": dict(tile=(16, 16)),
        "planar_strips": dict(planarconfig="separate", rowsperstrip=5),
    }.items():
        path = tmp_path / f"{name}.tif"
        tifffile.imwrite(path, planes if "planar" in name else rgb, photometric="rgb", **kw)
        img, _ = c.read_image(path)
        assert img.dtype == dtype and img.shape == rgb.shape, name
        np.testing.assert_array_equal(img, rgb, err_msg=name)
    # Planar tiled RGBA (alpha as a fourth plane).
    rgba = (rng.random((4, *shape)) * 200).astype(dtype)
    tifffile.imwrite(tmp_path / "rgba.tif", rgba, photometric="rgb", planarconfig="separate", tile=(16, 16), extrasamples=["unassalpha"])
    np.testing.assert_array_equal(c.read_image(tmp_path / "rgba.tif")[0], np.moveaxis(rgba, 0, -1))
