"""Spectrum: construction, resampling, arithmetic, CSV files."""

import numpy as np
import pytest
from scipy.interpolate import CubicSpline

import chromata as c


def test_construction_validates_grid_and_shape():
    with pytest.raises(ValueError, match="strictly increasing"):
        c.Spectrum([400, 400, 410], [1, 2, 3])
    with pytest.raises(ValueError, match="not finite"):
        c.Spectrum([400, np.nan], [1, 2])
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 3\)"):
        c.Spectrum([400, 410, 420], [1, 2])
    with pytest.raises(ValueError, match="1-D"):
        c.Spectrum([[400, 410]], [1, 2])
    with pytest.raises(ValueError, match="numeric"):
        c.Spectrum([400, 410], ["a", "b"])
    with pytest.raises(ValueError, match="empty"):
        c.Spectrum([], [])


def test_spectrum_is_immutable_and_owns_its_data():
    values = np.array([1.0, 2.0, 3.0])
    s = c.Spectrum([400, 410, 420], values)
    values[0] = 99
    assert s.values[0] == 1.0
    with pytest.raises(ValueError):
        s.values[0] = 5
    with pytest.raises(ValueError):
        s.wavelengths[0] = 5


def test_default_interpolation_follows_cie_167():
    assert c.Spectrum(np.arange(400, 460, 10), np.ones(6)).interpolation == "Sprague"
    assert c.Spectrum([400, 410, 430, 460], np.ones(4)).interpolation == "Cubic"
    assert c.Spectrum([400, 410], [1, 2]).interpolation == "Linear"
    assert c.illuminant("D65").interpolation == "Linear"
    assert c.illuminant("FL2").interpolation == "Sprague"


def test_sprague_matches_the_published_construction():
    # Independent construction of CIE 167:2005's Sprague interpolation: the boundary extension
    # and the quintic written out directly from the published coefficients.
    x = np.arange(380.0, 781.0, 20.0)
    y = np.sin(x / 37.0) + np.cos(x / 13.0)
    ext = np.concatenate(
        [
            [np.dot([884, -1960, 3033, -2648, 1080, -180], y[:6]) / 209, np.dot([508, -540, 488, -367, 144, -24], y[:6]) / 209],
            y,
            [np.dot([-24, 144, -367, 488, -540, 508], y[-6:]) / 209, np.dot([-180, 1080, -2648, 3033, -1960, 884], y[-6:]) / 209],
        ]
    )
    xi = np.arange(380.0, 781.0, 1.0)
    expected = []
    for w in xi:
        i = min(int((w - 380) // 20), len(x) - 2)
        t = (w - x[i]) / 20.0
        p = ext[i : i + 6]
        a = [
            p[2],
            (2 * p[0] - 16 * p[1] + 16 * p[3] - 2 * p[4]) / 24,
            (-p[0] + 16 * p[1] - 30 * p[2] + 16 * p[3] - p[4]) / 24,
            (-9 * p[0] + 39 * p[1] - 70 * p[2] + 66 * p[3] - 33 * p[4] + 7 * p[5]) / 24,
            (13 * p[0] - 64 * p[1] + 126 * p[2] - 124 * p[3] + 61 * p[4] - 12 * p[5]) / 24,
            (-5 * p[0] + 25 * p[1] - 50 * p[2] + 50 * p[3] - 25 * p[4] + 5 * p[5]) / 24,
        ]
        expected.append(sum(a[d] * t**d for d in range(6)))
    got = c.Spectrum(x, y).interpolate(xi, "sprague").values
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-12)


def test_cubic_matches_scipy_not_a_knot_spline():
    x = np.array([400.0, 415, 423, 450, 470, 500, 520, 560, 600])
    y = np.sin(x / 30)
    xi = np.linspace(400, 600, 333)
    np.testing.assert_allclose(c.Spectrum(x, y).interpolate(xi).values, CubicSpline(x, y)(xi), atol=1e-13)


def test_interpolation_choices_and_errors():
    s = c.Spectrum([400, 410, 430, 460], [1.0, 2.0, 4.0, 3.0])
    assert s.interpolate([405], "linear").values.tolist() == [1.5]
    # Extrapolation: constant ends (CIE 015) or zero.
    assert s.interpolate([390, 470]).values.tolist() == [1.0, 3.0]
    assert s.interpolate([390, 470], extrapolation="zero").values.tolist() == [0.0, 0.0]
    with pytest.raises(ValueError, match="at least 6 points"):
        s.interpolate([405], "sprague")
    irregular = c.Spectrum([400, 410, 430, 460, 470, 480], np.ones(6))
    with pytest.raises(ValueError, match="uniformly spaced"):
        irregular.interpolate([405], "sprague")
    with pytest.raises(ValueError, match="Sprague, Cubic, Linear"):
        s.interpolate([405], "spline-ish")
    with pytest.raises(ValueError, match="Constant, Zero"):
        s.interpolate([405], extrapolation="mirror")
    # Batches resample row by row.
    b = c.Spectrum([400, 410, 420], [[0, 1, 2], [2, 4, 6]])
    np.testing.assert_array_equal(b.interpolate([405, 415], "linear").values, [[0.5, 1.5], [3, 5]])


def test_trim_arithmetic_normalize_and_indexing():
    s = c.Spectrum([400, 410, 420, 430], [1.0, 2.0, 4.0, 3.0])
    assert s.trim(405, 425).wavelengths.tolist() == [410, 420]
    with pytest.raises(ValueError, match="leaves no wavelengths"):
        s.trim(500, 600)
    assert (s * 2).values.tolist() == [2, 4, 8, 6]
    assert (2 * s + s).values.tolist() == [3, 6, 12, 9]
    assert (s / s).values.tolist() == [1, 1, 1, 1]
    with pytest.raises(ValueError, match="different wavelength grids"):
        s * c.Spectrum([400, 410, 420, 440], [1, 1, 1, 1])
    assert s.normalize().values.max() == 1.0
    np.testing.assert_allclose(s.normalize("wavelength", 100, wavelength=410).values, [50, 100, 200, 150])
    batch = c.Spectrum([400, 410], [[1, 2], [3, 4], [5, 6]], labels=["a", "b", "c"])
    assert batch["b"].values.tolist() == [3, 4]
    assert batch[1:].labels == ("b", "c")
    assert (batch * c.Spectrum([400, 410], [10, 100])).values.tolist() == [[10, 200], [30, 400], [50, 600]]


def test_csv_round_trip(tmp_path):
    s = c.Spectrum([380, 385.5, 400], [[0.1 + 0.2, 1 / 3, 2.0], [1, 2, 3]], labels=["first", "second"])
    path = tmp_path / "s.csv"
    s.write_csv(path)
    back = c.Spectrum.read_csv(path)
    np.testing.assert_array_equal(back.values, s.values)
    np.testing.assert_array_equal(back.wavelengths, s.wavelengths)
    assert back.labels == ("first", "second")
    with pytest.raises(FileExistsError):
        s.write_csv(path)
    s.write_csv(path, overwrite=True)
    # No temporary file is left behind.
    assert [p.name for p in tmp_path.iterdir()] == ["s.csv"]


@pytest.mark.parametrize(
    "text, message",
    [
        ("", "no data rows"),
        ("wavelength,value\n", "no data rows"),
        ("400,1\n410,abc\n", "line 2: column 2: \"abc\" is not a number"),
        ("400,1\n410,2\n405,3\n", "line 3: wavelength 405 does not increase"),
        # Long to short is read (reversed); a turn back is not.
        ("400,1\n390,2\n395,3\n", "line 3: wavelength 395 does not decrease"),
        ("400,1\n400,2\n", "line 2: wavelength 400 does not increase"),
        ("400,1,2\n410,2\n", "line 2: expected 3 fields"),
    ],
)
def test_malformed_csv_names_file_line_and_problem(tmp_path, text, message):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(ValueError) as e:
        c.Spectrum.read_csv(path)
    assert str(path) in str(e.value) and message in str(e.value)


def test_csv_from_long_to_short_wavelengths_is_the_same_spectrum(tmp_path):
    (tmp_path / "up.csv").write_text("400,1\n410,2\n420,4\n")
    (tmp_path / "down.csv").write_text("420,4\n410,2\n400,1\n")
    up, down = c.Spectrum.read_csv(tmp_path / "up.csv"), c.Spectrum.read_csv(tmp_path / "down.csv")
    np.testing.assert_array_equal(down.wavelengths, [400, 410, 420])
    np.testing.assert_array_equal(down.values, up.values)


def test_missing_csv_is_file_not_found(tmp_path):
    with pytest.raises(FileNotFoundError, match="nope.csv"):
        c.Spectrum.read_csv(tmp_path / "nope.csv")


def test_unwritable_destination_raises_oserror(tmp_path):
    s = c.Spectrum([400, 410], [1, 2])
    with pytest.raises(OSError):
        s.write_csv(tmp_path / "no-such-dir" / "s.csv")
