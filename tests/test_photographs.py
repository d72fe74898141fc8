"""Real-photograph behaviour of `chromata white-balance` (issue 11, first part): the working space
is the one the file identifies, and float data is linear light."""

import json
import subprocess
import sys

import numpy as np
import pytest

import chromata as c


def run(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "chromata", *args], capture_output=True, text=True, cwd=cwd)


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
