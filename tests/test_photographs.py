"""Real-photograph behaviour of `chromata white-balance` (issue 11, first part): the working space
is the one the file identifies, and float data is linear light."""

import json
import os
import struct
import subprocess
import sys

import numpy as np
import pytest

import chromata as c


def run(*args, cwd=None, env=None):
    return subprocess.run([sys.executable, "-m", "chromata", *args], capture_output=True, text=True, cwd=cwd, env=env)


def test_exr_is_white_balanced_as_linear_light_by_default(tmp_path):
    rng = np.random.default_rng(4)
    img = (rng.random((20, 30, 3)) * 2).astype(np.float32)  # scene-linear, above 1 too
    c.write_image(tmp_path / "scene.exr", img)  # no chromaticities: Rec.709 primaries
    r = run("white-balance", "scene.exr", "-o", "out.exr", "--from", "A", "--json", "r.json", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    out, _ = c.read_image(tmp_path / "out.exr")
    # Independent construction: XYZ of Rec.709 linear → CAT16 from A to D65's xy → back, in float64.
    cs = c.color_space("Rec.709")
    # The default target is the working space's own white (Rec.709: 0.3127, 0.3290).
    m = cs.matrix_XYZ_to_RGB @ c.matrix_chromatic_adaptation(c.white_point("A"), cs.white, "CAT16") @ cs.matrix_RGB_to_XYZ
    expected = img.astype(np.float64) @ m.T
    np.testing.assert_allclose(out, expected, rtol=1e-6, atol=1e-6)
    record = json.load(open(tmp_path / "r.json"))["files"][0]
    assert record["encoded"] is False and record["space"] == "Rec.709"


def test_adobe_rgb_jpeg_is_processed_in_adobe_rgb(tmp_path):
    rng = np.random.default_rng(5)
    img = rng.integers(0, 256, (16, 16, 3), dtype=np.uint8)
    c.write_image(tmp_path / "adobe.jpg", img, color_space="Adobe RGB (1998)")
    decoded, info = c.read_image(tmp_path / "adobe.jpg")
    assert info["color_space"] == "Adobe RGB (1998)"
    r = run("white-balance", "adobe.jpg", "-o", "out.png", "--from", "3200K", "--json", "r.json", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    out, _ = c.read_image(tmp_path / "out.png")
    api = c.white_balance(decoded, "3200K", space="Adobe RGB (1998)", dither=False)
    assert np.abs(out.astype(int) - api.astype(int)).max() <= 1
    assert json.load(open(tmp_path / "r.json"))["files"][0]["detected_space"] == "Adobe RGB (1998)"


def test_linear_and_encoded_flags_override(tmp_path):
    img = np.full((4, 4, 3), 0.25, np.float32)
    c.write_image(tmp_path / "f.tif", img)
    r = run("white-balance", "f.tif", "-o", "o.tif", "--from", "A", "--encoded", "--space", "sRGB", "--json", "-", cwd=tmp_path)
    rec = json.loads(r.stdout)["files"][0]
    assert r.returncode == 0 and rec["encoded"] is True and rec["space"] == "sRGB"
    r = run("white-balance", "f.tif", "-o", "o2.tif", "--from", "A", "--linear", "--encoded", cwd=tmp_path)
    assert r.returncode == 2 and "not allowed with" in r.stderr


def photo_with_metadata(path, fmt):
    """A photograph as a camera or editor writes it: an Adobe RGB ICC profile, EXIF (Make, Model,
    exposure, ISO, a GPS position), 300 dpi and, where the format holds one, XMP."""
    from PIL import Image

    rng = np.random.default_rng(7)
    img = Image.fromarray(rng.integers(30, 220, (24, 32, 3), dtype=np.uint8))
    exif = Image.Exif()
    exif[271], exif[272], exif[274] = "Canon", "Canon EOS 5D Mark II", 1
    sub = exif.get_ifd(0x8769)
    sub[0x829A] = 1 / 250  # ExposureTime
    sub[0x8827] = 400  # ISO
    sub[0x9003] = "2026:12:15 10:00:00"
    exif.get_ifd(0x8825)[2] = (52.0, 30.0, 0.0)  # GPS latitude
    icc = c._core.icc_profile_for("Adobe RGB (1998)")
    xmp = b'<x:xmpmeta xmlns:x="adobe:ns:meta/"><rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#"/></x:xmpmeta>'
    kwargs = {"exif": exif.tobytes(), "icc_profile": icc, "dpi": (300, 300)}
    if fmt == "JPEG":
        kwargs.update(quality=95, xmp=xmp)
    img.save(path, fmt, **kwargs)
    return icc


def exif_of(im):
    e = im.getexif()
    gps = {k: tuple(float(x) for x in v) if isinstance(v, tuple) else v for k, v in e.get_ifd(0x8825).items()}
    return {k: e.get(k) for k in (271, 272, 274)}, dict(e.get_ifd(0x8769)), gps


@pytest.mark.parametrize("name, fmt", [("photo.jpg", "JPEG"), ("photo.png", "PNG"), ("photo.tif", "TIFF")])
def test_white_balance_keeps_profile_exif_xmp_and_dpi(tmp_path, name, fmt):
    from PIL import Image

    icc = photo_with_metadata(tmp_path / name, fmt)
    out = "out" + os.path.splitext(name)[1]
    r = run("white-balance", name, "-o", out, "--from", "3200K", "--json", "r.json", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    src, dst = Image.open(tmp_path / name), Image.open(tmp_path / out)
    assert dst.info["icc_profile"] == icc
    assert exif_of(dst) == exif_of(src)
    np.testing.assert_allclose([float(v) for v in dst.info["dpi"]], [float(v) for v in src.info["dpi"]], rtol=1e-4)
    if fmt == "JPEG":
        assert dst.info.get("xmp") == src.info.get("xmp")
    record = json.load(open(tmp_path / "r.json"))["files"][0]
    assert record["detected_space"] == "Adobe RGB (1998)" and record["space"] == "Adobe RGB (1998)"
    for key in ("source_xy", "target_xy", "CCT", "Duv", "target_CCT", "cat", "degree", "matrix", "highlights", "clipped_pixels"):
        assert key in record, key
    # Which integer kernel made the codes (they can differ by one): Adobe RGB's pure power takes
    # the AVX-512 arithmetic where the CPU has it, and CHROMATA_AVX512=0 the AVX2 arithmetic
    # (the tables on a CPU without AVX2).
    assert record["integer_kernel"] in ("AVX-512 arithmetic", "AVX2 arithmetic", "tables")
    env = dict(os.environ, CHROMATA_AVX512="0")
    r = run("white-balance", name, "-o", "tables" + os.path.splitext(name)[1], "--from", "3200K", "--json", "t.json", cwd=tmp_path, env=env)
    assert r.returncode == 0, r.stderr
    assert json.load(open(tmp_path / "t.json"))["files"][0]["integer_kernel"] in ("AVX2 arithmetic", "tables")
    assert json.load(open(tmp_path / "r.json"))["chromata_version"] == c.__version__


def test_to_space_converts_and_retags(tmp_path):
    from PIL import Image

    photo_with_metadata(tmp_path / "p.jpg", "JPEG")
    r = run("white-balance", "p.jpg", "-o", "p2.png", "--from", "D50", "--to-space", "sRGB", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    out = Image.open(tmp_path / "p2.png")
    assert c._core.icc_identify(out.info["icc_profile"]) == "sRGB"
    assert exif_of(out)[0][271] == "Canon"  # the camera data stays
    decoded, _ = c.read_image(tmp_path / "p.jpg")
    api = c.white_balance(decoded, "D50", space="Adobe RGB (1998)", to_space="sRGB", dither=False)
    assert np.abs(np.asarray(out).astype(int) - api.astype(int)).max() <= 1


def test_exr_keeps_its_chromaticities(tmp_path):
    img = np.random.default_rng(1).random((8, 8, 3)).astype(np.float16)
    c.write_image(tmp_path / "a.exr", img, color_space="ACEScg")
    r = run("white-balance", "a.exr", "-o", "b.exr", "--from", "D50", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert c.read_image(tmp_path / "b.exr")[1]["color_space"] == "ACEScg"


def test_unknown_profile_is_a_visible_warning_or_with_strict_an_error(tmp_path):
    icc = bytearray(c._core.icc_profile_for("sRGB"))
    # Move the red colorant (the rXYZ tag's X, ICC.1 §9.2.44) so the profile matches no built-in space.
    tags = struct.unpack(">I", icc[128:132])[0]
    for k in range(tags):
        sig, off, size = struct.unpack(">4sII", icc[132 + 12 * k : 144 + 12 * k])
        if sig == b"rXYZ":
            icc[off + 8 : off + 12] = struct.pack(">i", struct.unpack(">i", icc[off + 8 : off + 12])[0] + 3000)
    c.write_image(tmp_path / "odd.png", np.full((4, 4, 3), 128, np.uint8), icc_profile=bytes(icc))
    r = run("white-balance", "odd.png", "-o", "o.png", "--from", "A", cwd=tmp_path)
    assert r.returncode == 0 and "warning" in r.stderr and "processed as sRGB" in r.stderr, r.stderr
    r = run("white-balance", "odd.png", "-o", "o2.png", "--from", "A", "--strict", cwd=tmp_path)
    assert r.returncode == 1 and "--strict" in r.stderr, r.stderr
    r = run("white-balance", "odd.png", "-o", "o3.png", "--from", "A", "--quiet", cwd=tmp_path)
    assert r.returncode == 0 and r.stderr == "", r.stderr


def test_highlights_preserve_keeps_white_and_matches_clip_below_the_knee():
    rng = np.random.default_rng(9)
    img = rng.integers(0, 256, (64, 64, 3)).astype(np.uint8)
    img[:8] = 255  # a white background
    img[8:16] = [250, 248, 245]  # a near-white
    preserve = c.white_balance(img, "3200K")
    clip = c.white_balance(img, "3200K", highlights="clip")
    assert np.abs(preserve[:8].astype(int) - 255).max() <= 1
    assert clip[:8, :, 0].max() < 200  # the plain adaptation turns white cyan
    # Below the knee (darkest linear channel ≤ 0.8, i.e. sRGB code ≤ 231) the two agree exactly.
    lin_min = c.color_space("sRGB").decode(img / 255.0).min(-1)
    below = lin_min <= 0.8
    assert below.sum() > 3000
    np.testing.assert_array_equal(preserve[below], clip[below])
    # The near-white keeps a smooth, unclipped colour and the blend adds no clipped pixel.
    assert preserve[8:16].min() > 200
    _, d_clip = c.image._white_balance(img, "3200K", None, "CAT16", "sRGB", 1.0, None, None, True, True, "clip", None)
    _, d_keep = c.image._white_balance(img, "3200K", None, "CAT16", "sRGB", 1.0, None, None, True, True, "preserve", None)
    assert d_keep["clipped_pixels"] < d_clip["clipped_pixels"]
    # "compress" maps out-of-range colours smoothly into the gamut.
    comp = c.white_balance(img.astype(np.uint16) * 257, "3200K", highlights="compress")
    assert comp.dtype == np.uint16


def test_highlights_preserve_adapts_bright_neutrals_that_are_not_clipped():
    # A white card (reflectance 0.9) under 3200 K: its red channel is near the clip level, but it
    # is not clipped, so it is adapted to neutral like a mid grey; only true whites are preserved.
    srgb = c.color_space("sRGB")
    src = c.XYZ_to_RGB(c.xy_to_XYZ(c.CCT_to_xy([3200.0, 0.0])), srgb, encode=False)
    card = srgb.encode(0.9 * src / src.max())
    img = np.round(np.broadcast_to(card, (4, 4, 3)) * 255).astype(np.uint8)
    out = c.white_balance(img, "3200K", dither=False)
    assert np.ptp(out[0, 0].astype(int)) <= 2, out[0, 0]
    np.testing.assert_array_equal(out, c.white_balance(img, "3200K", highlights="clip", dither=False))
