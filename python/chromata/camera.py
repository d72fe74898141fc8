"""Camera raw colour as the Adobe DNG specification defines it (DNG 1.7 chapter 6) and the Adobe
DNG SDK's ``dng_color_spec`` implements it.

A `CameraProfile` holds 1–3 calibrations — ColorMatrix (XYZ → camera), CameraCalibration,
ForwardMatrix (white-balanced camera → XYZ D50) under a calibration illuminant — and the
AnalogBalance. From it:

- `camera_neutral_to_xy(neutral, profile)`: the white of a camera neutral (AsShotNeutral), by
  the SDK's fixed-point iteration from D50 (stop when |Δx| + |Δy| < 1e-7, at most 30 passes);
- `xy_to_camera_neutral(xy, profile)`: the camera neutral of a white (largest entry 1);
- `matrix_camera_to_XYZ(xy, profile)`: camera → XYZ D50 for a white, as the SDK's CameraToPCS
  (through the ForwardMatrix when the profile has one, else the ColorMatrix inverse with the
  SDK's Bradford white mapping, scaled so that D50 just saturates the largest channel);
- `matrix_XYZ_to_camera(xy, profile)`: the interpolated AB · CC · CM;
- `camera_neutral_to_temperature_tint` / `temperature_tint_to_camera_neutral`: the white as DNG
  temperature and tint (what a raw converter's sliders show) and back.

Two calibrations are interpolated linearly in inverse temperature (the SDK's DNG temperature of
the white), clamped outside their range; three (DNG 1.6) by the SDK's inverse-distance weights.
Illuminants are EXIF LightSource codes (`int`: 17 = A, 21 = D65, 23 = D50, …; 0 "unknown" makes a
dual profile single-illuminant, as the SDK does), colour temperatures in kelvin (`float`), or the
white chromaticity of an "other" light (DNG 1.6 IlluminantData, a pair ``(x, y)``).

`CameraProfile.from_dng(path)` and `read_dng_info(path)` read the tags from a DNG file's TIFF
structure (no camera tables): the profile, AsShotNeutral / AsShotWhiteXY, BaselineExposure, and
the raw IFD's black and white levels and CFA layout.
"""

from __future__ import annotations

import os
from typing import Any, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _core
from ._util import as_float64
from .temperature import temperature_tint_to_xy, xy_to_temperature_tint

__all__ = [
    "CameraProfile",
    "LIGHT_SOURCES",
    "camera_neutral_to_temperature_tint",
    "camera_neutral_to_xy",
    "matrix_XYZ_to_camera",
    "matrix_camera_to_XYZ",
    "read_dng_info",
    "temperature_tint_to_camera_neutral",
    "xy_to_camera_neutral",
]

#: EXIF 2.32 LightSource codes (DNG CalibrationIlluminant values).
LIGHT_SOURCES = {
    0: "unknown", 1: "daylight", 2: "fluorescent", 3: "tungsten", 4: "flash", 9: "fine weather",
    10: "cloudy weather", 11: "shade", 12: "daylight fluorescent", 13: "day white fluorescent",
    14: "cool white fluorescent", 15: "white fluorescent", 16: "warm white fluorescent",
    17: "standard light A", 18: "standard light B", 19: "standard light C", 20: "D55", 21: "D65",
    22: "D75", 23: "D50", 24: "ISO studio tungsten", 255: "other",
}


def _matrix(m: Any, what: str) -> list[float]:
    a = as_float64(m, what)
    if a.shape != (3, 3):
        raise ValueError(f"{what} must be a 3×3 matrix, got shape {a.shape}")
    return [float(v) for v in a.ravel()]


def _light(value: Any, n: int) -> tuple[str, list[float]]:
    if isinstance(value, (bool, np.bool_)):
        raise TypeError(f"illuminant {n}: {value!r} is neither an EXIF code nor a temperature")
    if isinstance(value, (int, np.integer)):
        if not 0 <= int(value) <= 65535:
            raise ValueError(f"illuminant {n}: EXIF LightSource codes are 0–65535, got {value}")
        if int(value) == 255:
            raise ValueError(f"illuminant {n}: code 255 (other) needs its white: pass (x, y) instead")
        return "exif", [float(value)]
    if isinstance(value, (float, np.floating)):
        return "temperature", [float(value)]
    xy = np.asarray(value, dtype=float)
    if xy.shape == (2,):
        return "other", [float(xy[0]), float(xy[1])]
    raise TypeError(f"illuminant {n}: give an EXIF code (int), a temperature in K (float) or a white (x, y), got {value!r}")


class CameraProfile:
    """A DNG camera profile: 1–3 calibrations and the AnalogBalance (three-colour cameras).

    ``CameraProfile(color_matrices, illuminants, camera_calibrations=None, analog_balance=None,
    forward_matrices=None)``: lists of 1–3 3×3 matrices; illuminants as EXIF LightSource codes
    (int), CCTs in K (float) or whites ``(x, y)`` ("other"). Missing camera calibrations are
    identity, a missing analog balance (1, 1, 1). Checked on construction: finite, invertible
    matrices, forward matrices that can be normalised to D50, a positive analog balance.

    Examples
    --------
    >>> import chromata
    >>> cm1 = [[0.5309, -0.0229, -0.0336], [-0.6241, 1.3265, 0.3337], [-0.0817, 0.1215, 0.6664]]
    >>> cm2 = [[0.4716, 0.0603, -0.0830], [-0.7798, 1.5474, 0.2480], [-0.1496, 0.1937, 0.6651]]
    >>> profile = chromata.CameraProfile([cm1, cm2], [17, 21])
    >>> profile.model
    'dual'
    >>> chromata.camera_neutral_to_xy([0.4, 1.0, 0.7], profile).round(4).tolist()
    [0.3185, 0.3338]
    """

    def __init__(
        self,
        color_matrices: Sequence[ArrayLike],
        illuminants: Sequence[Any],
        camera_calibrations: Sequence[ArrayLike] | None = None,
        analog_balance: ArrayLike | None = None,
        forward_matrices: Sequence[ArrayLike | None] | None = None,
    ) -> None:
        cms = list(color_matrices)
        n = len(cms)
        if not 1 <= n <= 3:
            raise ValueError(f"a camera profile has 1–3 color matrices, got {n}")
        lights = list(illuminants)
        if len(lights) != n:
            raise ValueError(f"{n} color matrices need {n} illuminants, got {len(lights)}")
        ccs = list(camera_calibrations) if camera_calibrations is not None else [np.eye(3)] * n
        fms = list(forward_matrices) if forward_matrices is not None else [None] * n
        if len(ccs) != n or len(fms) != n:
            raise ValueError(f"{n} color matrices need {n} camera calibrations and forward matrices (or none)")
        ab = np.ones(3) if analog_balance is None else as_float64(analog_balance, "analog_balance")
        if ab.shape != (3,):
            raise ValueError(f"analog_balance must be three gains, got shape {ab.shape}")
        self._calibrations = [
            (
                *_light(lights[i], i + 1),
                _matrix(cms[i], f"color_matrices[{i}]"),
                _matrix(ccs[i], f"camera_calibrations[{i}]"),
                None if fms[i] is None else _matrix(fms[i], f"forward_matrices[{i}]"),
            )
            for i in range(n)
        ]
        self._analog_balance = [float(v) for v in ab]
        self._model, self._temperatures = _core.camera_profile_check(self._calibrations, self._analog_balance)

    @classmethod
    def _from_core(cls, calibrations: list[Any], analog_balance: list[float]) -> "CameraProfile":
        p = cls.__new__(cls)
        p._calibrations = [(k, list(v), list(cm), list(cc), None if fm is None else list(fm)) for k, v, cm, cc, fm in calibrations]
        p._analog_balance = list(analog_balance)
        p._model, p._temperatures = _core.camera_profile_check(p._calibrations, p._analog_balance)
        return p

    @classmethod
    def from_dng(cls, path: str | os.PathLike[str]) -> "CameraProfile":
        """The camera profile of a DNG file (its ColorMatrix, CameraCalibration — applied when
        its signature matches the profile's —, ForwardMatrix, CalibrationIlluminant and
        IlluminantData tags, and AnalogBalance)."""
        info = _core.read_dng_info(os.fspath(path))
        return cls._from_core(info["calibrations"], info["analog_balance"])

    @property
    def model(self) -> str:
        """How the calibrations are combined: "single", "dual" or "triple"."""
        return str(self._model)

    @property
    def color_matrices(self) -> list[NDArray[np.float64]]:
        return [np.array(c[2]).reshape(3, 3) for c in self._calibrations]

    @property
    def camera_calibrations(self) -> list[NDArray[np.float64]]:
        return [np.array(c[3]).reshape(3, 3) for c in self._calibrations]

    @property
    def forward_matrices(self) -> list[NDArray[np.float64] | None]:
        return [None if c[4] is None else np.array(c[4]).reshape(3, 3) for c in self._calibrations]

    @property
    def analog_balance(self) -> NDArray[np.float64]:
        return np.array(self._analog_balance)

    @property
    def illuminants(self) -> list[Any]:
        """Each calibration's illuminant: an EXIF code, a temperature (K) or a white (x, y)."""
        out: list[Any] = []
        for kind, value, *_ in self._calibrations:
            out.append(int(value[0]) if kind == "exif" else float(value[0]) if kind == "temperature" else tuple(value))
        return out

    @property
    def temperatures(self) -> list[float]:
        """The temperature (K) the DNG SDK gives each illuminant (0 for unknown)."""
        return [float(t) for t in self._temperatures]

    def illuminant_names(self) -> list[str]:
        names = []
        for kind, value, *_ in self._calibrations:
            if kind == "exif":
                names.append(LIGHT_SOURCES.get(int(value[0]), f"EXIF light source {int(value[0])}"))
            elif kind == "temperature":
                names.append(f"{value[0]:g} K")
            else:
                names.append(f"other ({value[0]:.4f}, {value[1]:.4f})")
        return names

    def __repr__(self) -> str:
        lights = ", ".join(f"{n} ({t:.0f} K)" for n, t in zip(self.illuminant_names(), self.temperatures))
        fm = "with" if any(c[4] is not None for c in self._calibrations) else "without"
        return f"CameraProfile({self.model}: {lights}; {fm} forward matrices)"

    def _args(self) -> tuple[list[Any], list[float]]:
        return self._calibrations, self._analog_balance


def _profile(profile: Any) -> CameraProfile:
    if not isinstance(profile, CameraProfile):
        raise TypeError(f"profile must be a CameraProfile, got {type(profile).__name__}")
    return profile


def camera_neutral_to_xy(
    neutral: ArrayLike, profile: CameraProfile, *, tolerance: float = 1e-7, max_passes: int = 30
) -> NDArray[np.float64]:
    """The white chromaticity (x, y) of camera neutral(s) `(..., 3)` → `(..., 2)`, by the DNG SDK's
    iteration (defaults: its convergence rule and limit). NaN for a neutral that is not finite
    and positive.

    Examples
    --------
    >>> import chromata
    >>> cm1 = [[0.5309, -0.0229, -0.0336], [-0.6241, 1.3265, 0.3337], [-0.0817, 0.1215, 0.6664]]
    >>> cm2 = [[0.4716, 0.0603, -0.0830], [-0.7798, 1.5474, 0.2480], [-0.1496, 0.1937, 0.6651]]
    >>> profile = chromata.CameraProfile([cm1, cm2], [17, 21])  # calibrated under A and D65
    >>> chromata.camera_neutral_to_xy([0.4, 1.0, 0.7], profile).round(4).tolist()
    [0.3185, 0.3338]
    """
    if not (tolerance > 0 and int(max_passes) >= 1):
        raise ValueError(f"tolerance must be > 0 and max_passes ≥ 1, got {tolerance}, {max_passes}")
    cals, ab = _profile(profile)._args()
    return _core.camera_neutral_to_xy(cals, ab, as_float64(neutral, "neutral"), float(tolerance), int(max_passes))


def xy_to_camera_neutral(xy: ArrayLike, profile: CameraProfile) -> NDArray[np.float64]:
    """The camera neutral(s) of white(s) `(..., 2)` → `(..., 3)`, largest entry 1.

    Examples
    --------
    >>> import chromata
    >>> cm1 = [[0.5309, -0.0229, -0.0336], [-0.6241, 1.3265, 0.3337], [-0.0817, 0.1215, 0.6664]]
    >>> cm2 = [[0.4716, 0.0603, -0.0830], [-0.7798, 1.5474, 0.2480], [-0.1496, 0.1937, 0.6651]]
    >>> profile = chromata.CameraProfile([cm1, cm2], [17, 21])  # calibrated under A and D65
    >>> chromata.xy_to_camera_neutral(chromata.white_point('D65'), profile).round(4).tolist()
    [0.3885, 1.0, 0.7207]
    """
    cals, ab = _profile(profile)._args()
    return _core.xy_to_camera_neutral(cals, ab, as_float64(xy, "xy"))


def matrix_camera_to_XYZ(xy: ArrayLike, profile: CameraProfile) -> NDArray[np.float64]:
    """Camera → XYZ D50 for white(s) `(..., 2)` → `(..., 3, 3)`: the SDK's CameraToPCS. Applied
    to camera values it gives XYZ relative to D50 (the white maps to D50), as a raw converter's
    colour step does before the output space.

    Examples
    --------
    >>> import chromata
    >>> cm1 = [[0.5309, -0.0229, -0.0336], [-0.6241, 1.3265, 0.3337], [-0.0817, 0.1215, 0.6664]]
    >>> cm2 = [[0.4716, 0.0603, -0.0830], [-0.7798, 1.5474, 0.2480], [-0.1496, 0.1937, 0.6651]]
    >>> profile = chromata.CameraProfile([cm1, cm2], [17, 21])  # calibrated under A and D65
    >>> import numpy as np
    >>> neutral = chromata.xy_to_camera_neutral([0.3457, 0.3585], profile)
    >>> (chromata.matrix_camera_to_XYZ([0.3457, 0.3585], profile) @ neutral).round(4).tolist()  # the neutral goes to the D50 white
    [0.9643, 1.0, 0.8251]
    """
    cals, ab = _profile(profile)._args()
    return _core.camera_matrices(cals, ab, as_float64(xy, "xy"), "camera_to_pcs")


def matrix_XYZ_to_camera(xy: ArrayLike, profile: CameraProfile) -> NDArray[np.float64]:
    """The interpolated XYZ → camera matrix (AnalogBalance · CameraCalibration · ColorMatrix) for
    white(s) `(..., 2)` → `(..., 3, 3)`.

    Examples
    --------
    >>> import chromata
    >>> cm1 = [[0.5309, -0.0229, -0.0336], [-0.6241, 1.3265, 0.3337], [-0.0817, 0.1215, 0.6664]]
    >>> cm2 = [[0.4716, 0.0603, -0.0830], [-0.7798, 1.5474, 0.2480], [-0.1496, 0.1937, 0.6651]]
    >>> profile = chromata.CameraProfile([cm1, cm2], [17, 21])  # calibrated under A and D65
    >>> m = chromata.matrix_XYZ_to_camera(chromata.white_point('D65'), profile)
    >>> bool((m.round(4) == cm2).all())  # at D65 it is ColorMatrix2
    True
    """
    cals, ab = _profile(profile)._args()
    return _core.camera_matrices(cals, ab, as_float64(xy, "xy"), "xyz_to_camera")


def camera_neutral_to_temperature_tint(neutral: ArrayLike, profile: CameraProfile) -> NDArray[np.float64]:
    """The DNG temperature (K) and tint of camera neutral(s) — what Adobe Camera Raw shows for
    "As Shot" — `(..., 3)` → `(..., 2)`.

    Examples
    --------
    >>> import chromata
    >>> cm1 = [[0.5309, -0.0229, -0.0336], [-0.6241, 1.3265, 0.3337], [-0.0817, 0.1215, 0.6664]]
    >>> cm2 = [[0.4716, 0.0603, -0.0830], [-0.7798, 1.5474, 0.2480], [-0.1496, 0.1937, 0.6651]]
    >>> profile = chromata.CameraProfile([cm1, cm2], [17, 21])  # calibrated under A and D65
    >>> chromata.camera_neutral_to_temperature_tint([0.4, 1.0, 0.7], profile).round(1).tolist()
    [6170.1, 8.6]
    """
    return xy_to_temperature_tint(camera_neutral_to_xy(neutral, profile))


def temperature_tint_to_camera_neutral(temperature_tint: ArrayLike, profile: CameraProfile) -> NDArray[np.float64]:
    """The camera neutral(s) of DNG temperature/tint pairs `(..., 2)` → `(..., 3)`.

    Examples
    --------
    >>> import chromata
    >>> cm1 = [[0.5309, -0.0229, -0.0336], [-0.6241, 1.3265, 0.3337], [-0.0817, 0.1215, 0.6664]]
    >>> cm2 = [[0.4716, 0.0603, -0.0830], [-0.7798, 1.5474, 0.2480], [-0.1496, 0.1937, 0.6651]]
    >>> profile = chromata.CameraProfile([cm1, cm2], [17, 21])  # calibrated under A and D65
    >>> n = chromata.temperature_tint_to_camera_neutral([5000, 0.0], profile)
    >>> n.round(4).tolist()
    [0.4569, 1.0, 0.6211]
    >>> (chromata.camera_neutral_to_temperature_tint(n, profile).round(1) + 0.0).tolist()  # back again
    [5000.0, 0.0]
    """
    return xy_to_camera_neutral(temperature_tint_to_xy(temperature_tint), profile)


def read_dng_info(path: str | os.PathLike[str]) -> dict[str, Any]:
    """The DNG tags chromata uses, read from the file: ``profile`` (a `CameraProfile`),
    ``as_shot_neutral``, ``as_shot_white_xy`` (either may be None), ``as_shot_xy`` (the white
    either gives), ``baseline_exposure``, ``dng_version``, ``unique_camera_model``,
    ``profile_name``, ``camera_calibration_applied`` and ``raw`` (size, bits, black and white
    levels, CFA pattern; None without a raw IFD). Bad tags are a ValueError naming the file and
    the tag.

    Examples
    --------
    >>> import os, tempfile, numpy as np, tifffile, chromata
    >>> srational = lambda m: [v for x in np.ravel(m) for v in (round(x * 10000), 10000)]
    >>> cm = [[0.6, -0.1, -0.05], [-0.5, 1.4, 0.1], [-0.1, 0.2, 0.7]]  # ColorMatrix1: XYZ → camera at D65
    >>> tags = [(50706, 'B', 4, (1, 4, 0, 0), True), (50708, 's', 0, 'Example Camera', True), (33421, 'H', 2, (2, 2), True), (33422, 'B', 4, (0, 1, 1, 2), True), (50717, 'H', 1, (65535,), True), (50721, '2i', 9, srational(cm), True), (50778, 'H', 1, (21,), True), (50728, '2I', 3, [5, 10, 10, 10, 7, 10], True)]
    >>> path = os.path.join(tempfile.mkdtemp(), 'example.dng')
    >>> tifffile.imwrite(path, np.full((16, 16), 20000, np.uint16), photometric=32803, extratags=tags, subfiletype=0)
    >>> info = chromata.read_dng_info(path)
    >>> info['unique_camera_model'], info['profile'].model, info['as_shot_neutral']
    ('Example Camera', 'single', [0.5, 1.0, 0.7])
    """
    info = dict(_core.read_dng_info(os.fspath(path)))
    info["dng_version"] = list(info["dng_version"])
    if info["raw"] is not None:
        info["raw"] = dict(info["raw"], cfa_pattern=list(info["raw"]["cfa_pattern"]), cfa_plane_color=list(info["raw"]["cfa_plane_color"]))
    profile = CameraProfile._from_core(info.pop("calibrations"), info.pop("analog_balance"))
    info["profile"] = profile
    if info["as_shot_white_xy"] is not None:
        info["as_shot_xy"] = np.array(info["as_shot_white_xy"])
    elif info["as_shot_neutral"] is not None:
        info["as_shot_xy"] = camera_neutral_to_xy(np.array(info["as_shot_neutral"]), profile)
    else:
        info["as_shot_xy"] = None
    return info
