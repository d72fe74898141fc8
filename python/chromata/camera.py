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


# -- colour correction from a chart (colour-science's `colour.characterisation` correction) ------

POLYNOMIAL_EXPANSION_METHODS: tuple[str, ...] = ("Cheung 2004", "Finlayson 2015", "Vandermonde")
"""The expansions of the colour correction functions (colour-science's method names; there
mappings to functions, here the names `method=` takes)."""
MATRIX_COLOUR_CORRECTION_METHODS: tuple[str, ...] = POLYNOMIAL_EXPANSION_METHODS
"""The methods of `matrix_colour_correction` (`POLYNOMIAL_EXPANSION_METHODS`)."""
APPLY_MATRIX_COLOUR_CORRECTION_METHODS: tuple[str, ...] = POLYNOMIAL_EXPANSION_METHODS
"""The methods of `apply_matrix_colour_correction` (`POLYNOMIAL_EXPANSION_METHODS`)."""
COLOUR_CORRECTION_METHODS: tuple[str, ...] = POLYNOMIAL_EXPANSION_METHODS
"""The methods of `colour_correction` (`POLYNOMIAL_EXPANSION_METHODS`)."""

_CORRECTION_KEYWORDS = {"terms", "degree", "root_polynomial_expansion"}


def _expansion(method: str, kwargs: dict[str, Any], caller: str) -> tuple[str, int, bool]:
    """(method, size, root) of a dispatcher's keywords: `terms` for Cheung 2004, `degree` and
    `root_polynomial_expansion` for the others; a keyword of another method is ignored, as
    colour-science's dispatchers ignore it; an unknown one is a TypeError."""
    from ._util import resolve_name

    unknown = set(kwargs) - _CORRECTION_KEYWORDS
    if unknown:
        raise TypeError(f"{caller}() got unexpected keyword(s) {sorted(unknown)}; it takes {sorted(_CORRECTION_KEYWORDS)}")
    name = resolve_name(method, POLYNOMIAL_EXPANSION_METHODS, "colour correction method")
    size = kwargs.get("terms", 3) if name == "Cheung 2004" else kwargs.get("degree", 1)
    return name, _count(size, "terms" if name == "Cheung 2004" else "degree"), bool(kwargs.get("root_polynomial_expansion", True))


def _count(value: Any, what: str) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 0:
        raise ValueError(f"{what} must be a non-negative whole number, got {value!r}")
    return int(value)


def polynomial_expansion(a: ArrayLike, method: str = "Cheung 2004", **kwargs: Any) -> NDArray[np.float64]:
    """RGB `(..., 3)` expanded into polynomial terms `(..., terms)` by `method`, colour-science's
    `polynomial_expansion`: "Cheung 2004" (`terms=3`), "Finlayson 2015" (`degree=1`,
    `root_polynomial_expansion=True`) or "Vandermonde" (`degree=1`).

    Examples
    --------
    >>> import chromata
    >>> chromata.polynomial_expansion([0.5, 0.25, 0.1], "Cheung 2004", terms=4).tolist()
    [0.5, 0.25, 0.1, 1.0]
    """
    name, size, root = _expansion(method, kwargs, "polynomial_expansion")
    return _core.colour_correction_expand(as_float64(a, "RGB"), name, size, root)


def matrix_augmented_Cheung2004(RGB: ArrayLike, terms: int = 3) -> NDArray[np.float64]:
    """Cheung et al. (2004)'s augmented matrix of RGB `(..., 3)`: `(..., terms)` for `terms` in
    3, 4, 5, 7, 8, 10, 11, 14, 16, 17, 19, 20, 22, 35 (colour-science's term order; another
    count is a ValueError naming the nearest).

    Examples
    --------
    >>> import chromata
    >>> chromata.matrix_augmented_Cheung2004([0.5, 0.25, 0.1], 5).tolist()  # R, G, B, RGB, 1
    [0.5, 0.25, 0.1, 0.0125, 1.0]
    """
    return polynomial_expansion(RGB, "Cheung 2004", terms=terms)


def polynomial_expansion_Finlayson2015(
    RGB: ArrayLike, degree: int = 1, root_polynomial_expansion: bool = True
) -> NDArray[np.float64]:
    """Finlayson, Mackiewicz & Hurlbert (2015)'s expansion of RGB `(..., 3)` of `degree` 1–4:
    root-polynomial terms (each the k-th root of a degree-k monomial, signed: exposure
    invariant) or, with `root_polynomial_expansion=False`, the plain polynomial.

    Examples
    --------
    >>> import chromata
    >>> chromata.polynomial_expansion_Finlayson2015([0.5, 0.5, 0.125], 2).tolist()  # R G B √RG √GB √RB
    [0.5, 0.5, 0.125, 0.5, 0.25, 0.25]
    """
    return polynomial_expansion(RGB, "Finlayson 2015", degree=degree, root_polynomial_expansion=root_polynomial_expansion)


def polynomial_expansion_Vandermonde(a: ArrayLike, degree: int = 1) -> NDArray[np.float64]:
    """The Vandermonde expansion of RGB `(..., 3)`: R^d, G^d, B^d, …, R, G, B, 1 (3·degree + 1
    terms, degree 0–16), as colour-science's `polynomial_expansion_Vandermonde`.

    Examples
    --------
    >>> import chromata
    >>> chromata.polynomial_expansion_Vandermonde([0.5, 0.25, 0.1], 2).tolist()
    [0.25, 0.0625, 0.010000000000000002, 0.5, 0.25, 0.1, 1.0]
    """
    return polynomial_expansion(a, "Vandermonde", degree=degree)


def matrix_colour_correction(M_T: ArrayLike, M_R: ArrayLike, method: str = "Cheung 2004", **kwargs: Any) -> NDArray[np.float64]:
    """The colour correction matrix `(3, terms)` that maps the test colours `M_T` `(n, 3)` (the
    camera RGB of a chart's patches), expanded by `method`, onto the reference colours `M_R`
    `(n, 3)` in the least-squares sense (colour-science's `matrix_colour_correction`): the
    minimal-norm solution by the pseudo-inverse (numpy's `pinv` cut-off), so also with more
    terms than patches. Non-finite patches or different counts are a ValueError.

    Examples
    --------
    >>> import numpy as np, chromata
    >>> M_T = np.array([[0.2, 0.1, 0.05], [0.5, 0.6, 0.3], [0.1, 0.3, 0.7], [0.9, 0.8, 0.7]])
    >>> CCM = chromata.matrix_colour_correction(M_T, M_T * [1.0, 0.5, 2.0])
    >>> (CCM.round(12) + 0.0).tolist()  # a diagonal fits it exactly
    [[1.0, 0.0, 0.0], [0.0, 0.5, 0.0], [0.0, 0.0, 2.0]]
    """
    name, size, root = _expansion(method, kwargs, "matrix_colour_correction")
    test, reference = np.asarray(as_float64(M_T, "M_T")), np.asarray(as_float64(M_R, "M_R"))
    if test.ndim != 2 or reference.ndim != 2:
        raise ValueError(f"M_T and M_R must be (n, 3) arrays of patches, got shapes {test.shape} and {reference.shape}")
    return _core.colour_correction_fit(test, reference, name, size, root)


def matrix_colour_correction_Cheung2004(M_T: ArrayLike, M_R: ArrayLike, terms: int = 3) -> NDArray[np.float64]:
    """`matrix_colour_correction(M_T, M_R, "Cheung 2004", terms=terms)`.

    Examples
    --------
    >>> import numpy as np, chromata
    >>> M_T = np.array([[0.2, 0.1, 0.05], [0.5, 0.6, 0.3], [0.1, 0.3, 0.7], [0.9, 0.8, 0.7], [0.3, 0.3, 0.3]])
    >>> chromata.matrix_colour_correction_Cheung2004(M_T, M_T * 2, terms=4).shape
    (3, 4)
    """
    return matrix_colour_correction(M_T, M_R, "Cheung 2004", terms=terms)


def matrix_colour_correction_Finlayson2015(
    M_T: ArrayLike, M_R: ArrayLike, degree: int = 1, root_polynomial_expansion: bool = True
) -> NDArray[np.float64]:
    """`matrix_colour_correction(M_T, M_R, "Finlayson 2015", degree=…, root_polynomial_expansion=…)`.

    Examples
    --------
    >>> import numpy as np, chromata
    >>> M_T = np.array([[0.2, 0.1, 0.05], [0.5, 0.6, 0.3], [0.1, 0.3, 0.7], [0.9, 0.8, 0.7], [0.3, 0.3, 0.3]])
    >>> chromata.matrix_colour_correction_Finlayson2015(M_T, M_T * 2, degree=2).shape
    (3, 6)
    """
    return matrix_colour_correction(M_T, M_R, "Finlayson 2015", degree=degree, root_polynomial_expansion=root_polynomial_expansion)


def matrix_colour_correction_Vandermonde(M_T: ArrayLike, M_R: ArrayLike, degree: int = 1) -> NDArray[np.float64]:
    """`matrix_colour_correction(M_T, M_R, "Vandermonde", degree=degree)`.

    Examples
    --------
    >>> import numpy as np, chromata
    >>> M_T = np.array([[0.2, 0.1, 0.05], [0.5, 0.6, 0.3], [0.1, 0.3, 0.7], [0.9, 0.8, 0.7], [0.3, 0.3, 0.3]])
    >>> (chromata.matrix_colour_correction_Vandermonde(M_T, M_T * 2).round(9) + 0.0).tolist()[0]  # R·2 + 0
    [2.0, 0.0, 0.0, 0.0]
    """
    return matrix_colour_correction(M_T, M_R, "Vandermonde", degree=degree)


def apply_matrix_colour_correction(RGB: ArrayLike, CCM: ArrayLike, method: str = "Cheung 2004", **kwargs: Any) -> NDArray[np.float64]:
    """RGB `(..., 3)` (an image too: multi-threaded, the GIL released) through a colour
    correction matrix `CCM` `(3, terms)` of `method`'s expansion (colour-science's
    `apply_matrix_colour_correction`). A NaN channel gives a NaN colour for that pixel.

    Examples
    --------
    >>> import chromata
    >>> chromata.apply_matrix_colour_correction([0.5, 0.25, 0.1], [[1, 0, 0, 0.1], [0, 1, 0, 0], [0, 0, 1, 0]], terms=4).tolist()
    [0.6, 0.25, 0.1]
    """
    name, size, root = _expansion(method, kwargs, "apply_matrix_colour_correction")
    m = np.asarray(as_float64(CCM, "CCM"))
    if m.ndim != 2 or m.shape[0] != 3:
        raise ValueError(f"CCM must be a (3, terms) matrix, got shape {m.shape}")
    return _core.colour_correction_apply(as_float64(RGB, "RGB"), m.ravel().tolist(), name, size, root)


def apply_matrix_colour_correction_Cheung2004(RGB: ArrayLike, CCM: ArrayLike, terms: int = 3) -> NDArray[np.float64]:
    """`apply_matrix_colour_correction(RGB, CCM, "Cheung 2004", terms=terms)`.

    Examples
    --------
    >>> import numpy as np, chromata
    >>> chromata.apply_matrix_colour_correction_Cheung2004([0.5, 0.25, 0.1], 2 * np.eye(3)).tolist()
    [1.0, 0.5, 0.2]
    """
    return apply_matrix_colour_correction(RGB, CCM, "Cheung 2004", terms=terms)


def apply_matrix_colour_correction_Finlayson2015(
    RGB: ArrayLike, CCM: ArrayLike, degree: int = 1, root_polynomial_expansion: bool = True
) -> NDArray[np.float64]:
    """`apply_matrix_colour_correction(RGB, CCM, "Finlayson 2015", degree=…, root_polynomial_expansion=…)`.

    Examples
    --------
    >>> import numpy as np, chromata
    >>> chromata.apply_matrix_colour_correction_Finlayson2015([0.5, 0.25, 0.1], 2 * np.eye(3)).tolist()
    [1.0, 0.5, 0.2]
    """
    return apply_matrix_colour_correction(RGB, CCM, "Finlayson 2015", degree=degree, root_polynomial_expansion=root_polynomial_expansion)


def apply_matrix_colour_correction_Vandermonde(RGB: ArrayLike, CCM: ArrayLike, degree: int = 1) -> NDArray[np.float64]:
    """`apply_matrix_colour_correction(RGB, CCM, "Vandermonde", degree=degree)`.

    Examples
    --------
    >>> import numpy as np, chromata
    >>> chromata.apply_matrix_colour_correction_Vandermonde([0.5, 0.25, 0.1], np.hstack([2 * np.eye(3), np.ones((3, 1))])).tolist()
    [2.0, 1.5, 1.2]
    """
    return apply_matrix_colour_correction(RGB, CCM, "Vandermonde", degree=degree)


def colour_correction(RGB: ArrayLike, M_T: ArrayLike, M_R: ArrayLike, method: str = "Cheung 2004", **kwargs: Any) -> NDArray[np.float64]:
    """RGB `(..., 3)` corrected by the matrix fitted from `M_T` to `M_R` (colour-science's
    `colour_correction`): `matrix_colour_correction` then `apply_matrix_colour_correction`. To
    correct many images with one chart, fit once and apply the matrix.

    Examples
    --------
    >>> import numpy as np, chromata
    >>> M_T = np.array([[0.2, 0.1, 0.05], [0.5, 0.6, 0.3], [0.1, 0.3, 0.7], [0.9, 0.8, 0.7]])
    >>> chromata.colour_correction([0.4, 0.4, 0.4], M_T, M_T * [1.0, 0.5, 2.0]).round(12).tolist()
    [0.4, 0.2, 0.8]
    """
    CCM = matrix_colour_correction(M_T, M_R, method, **kwargs)
    return apply_matrix_colour_correction(RGB, CCM, method, **kwargs)


def colour_correction_Cheung2004(RGB: ArrayLike, M_T: ArrayLike, M_R: ArrayLike, terms: int = 3) -> NDArray[np.float64]:
    """`colour_correction(RGB, M_T, M_R, "Cheung 2004", terms=terms)`.

    Examples
    --------
    >>> import numpy as np, chromata
    >>> M_T = np.array([[0.2, 0.1, 0.05], [0.5, 0.6, 0.3], [0.1, 0.3, 0.7], [0.9, 0.8, 0.7], [0.3, 0.3, 0.3]])
    >>> chromata.colour_correction_Cheung2004([0.4, 0.4, 0.4], M_T, M_T * 2).round(9).tolist()
    [0.8, 0.8, 0.8]
    """
    return colour_correction(RGB, M_T, M_R, "Cheung 2004", terms=terms)


def colour_correction_Finlayson2015(
    RGB: ArrayLike, M_T: ArrayLike, M_R: ArrayLike, degree: int = 1, root_polynomial_expansion: bool = True
) -> NDArray[np.float64]:
    """`colour_correction(RGB, M_T, M_R, "Finlayson 2015", degree=…, root_polynomial_expansion=…)`.

    Examples
    --------
    >>> import numpy as np, chromata
    >>> M_T = np.array([[0.2, 0.1, 0.05], [0.5, 0.6, 0.3], [0.1, 0.3, 0.7], [0.9, 0.8, 0.7], [0.3, 0.3, 0.3]])
    >>> chromata.colour_correction_Finlayson2015([0.4, 0.4, 0.4], M_T, M_T * 2).round(9).tolist()
    [0.8, 0.8, 0.8]
    """
    return colour_correction(RGB, M_T, M_R, "Finlayson 2015", degree=degree, root_polynomial_expansion=root_polynomial_expansion)


def colour_correction_Vandermonde(RGB: ArrayLike, M_T: ArrayLike, M_R: ArrayLike, degree: int = 1) -> NDArray[np.float64]:
    """`colour_correction(RGB, M_T, M_R, "Vandermonde", degree=degree)`.

    Examples
    --------
    >>> import numpy as np, chromata
    >>> M_T = np.array([[0.2, 0.1, 0.05], [0.5, 0.6, 0.3], [0.1, 0.3, 0.7], [0.9, 0.8, 0.7], [0.3, 0.3, 0.3]])
    >>> chromata.colour_correction_Vandermonde([0.4, 0.4, 0.4], M_T, M_T * 2).round(9).tolist()
    [0.8, 0.8, 0.8]
    """
    return colour_correction(RGB, M_T, M_R, "Vandermonde", degree=degree)


__all__ += [
    "POLYNOMIAL_EXPANSION_METHODS",
    "MATRIX_COLOUR_CORRECTION_METHODS",
    "APPLY_MATRIX_COLOUR_CORRECTION_METHODS",
    "COLOUR_CORRECTION_METHODS",
    "polynomial_expansion",
    "matrix_augmented_Cheung2004",
    "polynomial_expansion_Finlayson2015",
    "polynomial_expansion_Vandermonde",
    "matrix_colour_correction",
    "matrix_colour_correction_Cheung2004",
    "matrix_colour_correction_Finlayson2015",
    "matrix_colour_correction_Vandermonde",
    "apply_matrix_colour_correction",
    "apply_matrix_colour_correction_Cheung2004",
    "apply_matrix_colour_correction_Finlayson2015",
    "apply_matrix_colour_correction_Vandermonde",
    "colour_correction",
    "colour_correction_Cheung2004",
    "colour_correction_Finlayson2015",
    "colour_correction_Vandermonde",
]


# -- ACES input transforms from camera spectral sensitivities (RAW to ACES v1, P-2013-001) ------

SPECTRAL_SHAPE_RAWTOACES: tuple[float, float, float] = (380.0, 780.0, 5.0)
"""RAW to ACES v1's spectral grid (colour-science's `SPECTRAL_SHAPE_RAWTOACES`)."""


def _grid_of(sd: Any, what: str) -> Any:
    """A Spectrum of `sd`: a chromata Spectrum, colour-science's distribution, or (for an
    illuminant) a name `illuminant` knows."""
    from .spectral import as_spectrum

    if isinstance(sd, str):
        from .colorimetry import illuminant

        return illuminant(sd)
    return as_spectrum(sd, what)


def _rows3(sd: Any, what: str) -> Any:
    s = _grid_of(sd, what)
    if s.shape != (3,):
        raise ValueError(f"{what} must be a Spectrum of 3 rows (R, G, B or x̄, ȳ, z̄), got batch shape {s.shape}")
    return s


def _on(sd: Any, wavelengths: NDArray[np.float64], what: str) -> NDArray[np.float64]:
    """`sd`'s values on `wavelengths` (its own interpolation; unchanged when already there)."""
    s = _grid_of(sd, what)
    if s.wavelengths.shape == wavelengths.shape and np.array_equal(s.wavelengths, wavelengths):
        return np.asarray(s.values)
    return np.asarray(s.interpolate(wavelengths).values)


def read_training_data_rawtoaces_v1() -> Any:
    """RAW to ACES v1's 190 training reflectances (the Academy's rawtoaces, 380–780 nm at 5 nm) as
    a Spectrum `(190, 81)` (colour-science's `read_training_data_rawtoaces_v1`).

    Examples
    --------
    >>> import chromata
    >>> chromata.read_training_data_rawtoaces_v1().values.shape
    (190, 81)
    """
    from .spectral import Spectrum

    wl, values = _core.camera_data("training")
    return Spectrum(wl, values, _owned=True)


def generate_illuminants_rawtoaces_v1() -> dict[str, Any]:
    """RAW to ACES v1's candidate illuminants by name, on 380–780 nm at 5 nm (colour-science's
    `generate_illuminants_rawtoaces_v1`): CIE daylight "D40" … "D250" (the D series at
    4000–25000 K in 500 K steps, each CCT × 1.4388/1.4380, named by the hundreds of that CCT;
    D250's 25013.9 K is beyond the CIE formula's range, so it is the D series at 25000 K),
    blackbodies "1000K Blackbody" … "3500K Blackbody", and rawtoaces' ISO 7589 studio tungsten
    "iso7589". For `best_illuminant`.

    Examples
    --------
    >>> import chromata
    >>> lights = chromata.generate_illuminants_rawtoaces_v1()
    >>> len(lights), lights["D55"].values.shape
    (50, (81,))
    """
    from .colorimetry import sd_blackbody, sd_CIE_illuminant_D_series
    from .spectral import Spectrum
    from .temperature import CCT_to_xy_CIE_D

    start, end, step = SPECTRAL_SHAPE_RAWTOACES
    w = _core.grid(start, end, step)
    lights: dict[str, Any] = {}
    for t in range(4000, 25001, 500):
        cct = t * 1.4388 / 1.4380
        # D250's CCT, 25013.9 K, is beyond the CIE daylight formula's 4000–25000 K (rawtoaces and
        # colour extrapolate it, colour with a warning): taken at 25000 K, the end of its domain.
        sd = sd_CIE_illuminant_D_series(CCT_to_xy_CIE_D(min(cct, 25000.0)))
        lights[f"D{int(cct / 100):d}"] = Spectrum(w, _on(sd, w, "illuminant"), sd.interpolation)
    for t in range(1000, 4000, 500):
        lights[f"{t}K Blackbody"] = sd_blackbody(float(t), SPECTRAL_SHAPE_RAWTOACES)
    wl, values = _core.camera_data("iso7589")
    lights["iso7589"] = Spectrum(wl, values[0], _owned=True)
    return lights


def _aces_ricd() -> Any:
    from .spectral import Spectrum

    wl, values = _core.camera_data("ricd")
    values.flags.writeable = False  # shared: `MSDS_ACES_RICD` is read-only
    return Spectrum(wl, values, _owned=True)


MSDS_ACES_RICD: Any = _aces_ricd()
"""The ACES Reference Input Capture Device's spectral sensitivities r̄, ḡ, b̄ (Academy
TB-2014-004), 360–830 nm at 1 nm, a read-only Spectrum of 3 rows (colour-science's
`MSDS_ACES_RICD`)."""

def _camera_sensitivities(name: str) -> Any:
    from .spectral import Spectrum

    wl, values = _core.camera_data(name)
    return Spectrum(wl, values, _owned=True)


def _camera_sensitivities_mapping() -> Any:
    from ._util import resolve_name
    from .colorimetry import _Named

    names = tuple(_core.camera_sensitivity_names())
    return _Named(names, _camera_sensitivities, lambda key: resolve_name(key, names, "camera"), "measured camera sensitivities")


MSDS_CAMERA_SENSITIVITIES: Any = _camera_sensitivities_mapping()
"""colour-science's `MSDS_CAMERA_SENSITIVITIES`: measured spectral sensitivities r̄, ḡ, b̄ of
two cameras by Darrodi, Finlayson, Goodman & Mackiewicz (2015, JOSA A 32(3), measured at NPL),
each a Spectrum of 3 rows (resampled by Sprague, as colour's): "Nikon 5100 (NPL)" (the Nikon D5100, 380–780 nm
at 5 nm) and "Sigma SDMerill (NPL)" (the Sigma SD1 Merrill, 400–680 nm at 10 nm). Any of them
is a `sensitivities` for `matrix_idt`.

Examples
--------
>>> import chromata
>>> list(chromata.MSDS_CAMERA_SENSITIVITIES)
['Nikon 5100 (NPL)', 'Sigma SDMerill (NPL)']
>>> chromata.MSDS_CAMERA_SENSITIVITIES["nikon 5100 (npl)"].values.shape
(3, 81)
"""

FLARE_PERCENTAGE: float = 0.005
"""The ACES system's flare, 0.5 % (colour-science's `FLARE_PERCENTAGE`)."""
S_FLARE_FACTOR: float = 0.18 / (0.18 + FLARE_PERCENTAGE)
"""The flare modulation factor 0.18 / (0.18 + 0.005) (colour-science's `S_FLARE_FACTOR`)."""


def sd_to_aces_relative_exposure_values(sd: Any, illuminant: Any = None, chromatic_adaptation_transform: str | None = "CAT02") -> NDArray[np.float64]:
    """ACES2065-1 relative exposure values `(..., 3)` of reflectances `sd` lit by `illuminant`
    (default D65), as the ACES Reference Input Capture Device (`MSDS_ACES_RICD`) records them
    (Academy TB-2014-004; colour-science's `sd_to_aces_relative_exposure_values`): both spectra
    on the RICD's 360–830 nm 1 nm grid (their own interpolation, constant beyond their ends),
    each channel normalised by the illuminant's own exposure, the ACES flare added (0.5 %, then
    × 0.18/0.185), then — with `chromatic_adaptation_transform` — the RICD's RGB, whose white is
    the illuminant's (its chromaticity by ASTM E308), adapted to the ACES white. A batch of
    reflectances gives a row each.

    Examples
    --------
    >>> import chromata
    >>> grey = chromata.Spectrum([360.0, 830.0], [0.18, 0.18], "linear")
    >>> chromata.sd_to_aces_relative_exposure_values(grey).round(6).tolist()  # an 18 % grey stays 0.18
    [0.18, 0.18, 0.18]
    """
    from .colorimetry import XYZ_to_xy, sd_to_XYZ, xy_to_XYZ
    from .spectral import Spectrum

    ricd = MSDS_ACES_RICD
    w = ricd.wavelengths
    s = _grid_of(sd, "sd")
    values = np.ascontiguousarray(_on(s, w, "sd").reshape(-1, w.size))
    ill = _grid_of("D65" if illuminant is None else illuminant, "illuminant")
    e = _on(ill, w, "illuminant")
    white = xy_to_XYZ(XYZ_to_xy(sd_to_XYZ(Spectrum(w, e), method="ASTM E308"))).tolist()
    out = _core.idt_aces_relative_exposure(values, e.tolist(), ricd.values.T.ravel().tolist(), white, chromatic_adaptation_transform)
    return np.asarray(out).reshape(s.shape + (3,))


sd_to_ACES2065_1 = sd_to_aces_relative_exposure_values


def white_balance_multipliers(sensitivities: Any, illuminant: Any) -> NDArray[np.float64]:
    """The white-balance multipliers `(3,)` of camera `sensitivities` (a Spectrum of 3 rows, R, G,
    B) under `illuminant` (taken on the sensitivities' grid): 1 / Σ S·E per channel, the smallest
    1 (colour-science's `white_balance_multipliers`).

    Examples
    --------
    >>> import numpy as np, chromata
    >>> w = np.arange(400.0, 701.0, 10.0)
    >>> cam = chromata.Spectrum(w, [np.exp(-((w - p) / 40) ** 2) for p in (600, 540, 450)])
    >>> chromata.white_balance_multipliers(cam, chromata.illuminant("A")).round(3).tolist()  # tungsten: blue lifted most
    [1.0, 1.491, 3.776]
    """
    s = _rows3(sensitivities, "sensitivities")
    e = _on(illuminant, s.wavelengths, "illuminant")
    return np.array(_core.idt_white_balance_multipliers(s.values.T.ravel().tolist(), e.tolist()))


def normalise_illuminant(illuminant: Any, sensitivities: Any) -> Any:
    """`illuminant` on the sensitivities' grid, scaled so that the channel with the highest peak
    sensitivity sums to 1 under it (colour-science's `normalise_illuminant`).

    Examples
    --------
    >>> import numpy as np, chromata
    >>> w = np.arange(400.0, 701.0, 10.0)
    >>> cam = chromata.Spectrum(w, [np.exp(-((w - p) / 40) ** 2) for p in (600, 540, 450)])
    >>> e = chromata.normalise_illuminant(chromata.illuminant("D65"), cam)
    >>> round(float((e.values * cam.values[0]).sum()), 12)
    1.0
    """
    from .spectral import Spectrum

    s = _rows3(sensitivities, "sensitivities")
    e = _on(illuminant, s.wavelengths, "illuminant")
    return Spectrum(s.wavelengths, _core.idt_normalise_illuminant(e.tolist(), s.values.T.ravel().tolist()))


def best_illuminant(RGB_w: ArrayLike, sensitivities: Any, illuminants: Any) -> Any:
    """Of `illuminants` (a mapping of Spectra, or a sequence), the one whose white-balance
    multipliers are nearest `RGB_w` (least Σ (m/RGB_w − 1)²), colour-science's
    `best_illuminant`.

    Examples
    --------
    >>> import numpy as np, chromata
    >>> w = np.arange(400.0, 701.0, 10.0)
    >>> cam = chromata.Spectrum(w, [np.exp(-((w - p) / 40) ** 2) for p in (600, 540, 450)])
    >>> lights = {name: chromata.illuminant(name) for name in ("A", "D50", "D65")}
    >>> m = chromata.white_balance_multipliers(cam, lights["D50"])
    >>> chromata.best_illuminant(m, cam, lights) is lights["D50"]
    True
    """
    target = as_float64(RGB_w, "RGB_w")
    candidates = list(illuminants.values()) if hasattr(illuminants, "values") and callable(illuminants.values) else list(illuminants)
    if not candidates:
        raise ValueError("illuminants is empty")
    errors = [float(np.sum((white_balance_multipliers(sensitivities, e) / target - 1) ** 2)) for e in candidates]
    return candidates[int(np.argmin(errors))]


def training_data_sds_to_RGB(training_data: Any, sensitivities: Any, illuminant: Any) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """White-balanced camera RGB `(m, 3)` of the training reflectances (a Spectrum of m rows)
    under `illuminant` through `sensitivities`, on the sensitivities' grid, and the multipliers
    (colour-science's `training_data_sds_to_RGB`).

    Examples
    --------
    >>> import numpy as np, chromata
    >>> w = np.arange(400.0, 701.0, 10.0)
    >>> cam = chromata.Spectrum(w, [np.exp(-((w - p) / 40) ** 2) for p in (600, 540, 450)])
    >>> grey = chromata.Spectrum(w, [np.full(w.size, 0.5)])
    >>> RGB, RGB_w = chromata.training_data_sds_to_RGB(grey, cam, chromata.illuminant("A"))
    >>> bool(np.allclose(RGB, RGB[0, 0]))  # a grey is neutral after white balance
    True
    """
    s = _rows3(sensitivities, "sensitivities")
    t = np.ascontiguousarray(_on(training_data, s.wavelengths, "training_data").reshape(-1, s.wavelengths.size))
    e = _on(illuminant, s.wavelengths, "illuminant")
    rgb, w = _core.idt_training_rgb(t, s.values.T.ravel().tolist(), e.tolist())
    return rgb, np.array(w)


def _cmfs_spectrum(cmfs: Any) -> Any:
    from .colorimetry import observer as observer_cmfs
    from .spectral import Spectrum

    if cmfs is None or isinstance(cmfs, str):
        start, end, step = SPECTRAL_SHAPE_RAWTOACES
        w = _core.grid(start, end, step)
        return Spectrum(w, observer_cmfs("CIE 1931 2" if cmfs is None else cmfs).interpolate(w).values)
    return _rows3(cmfs, "cmfs")


def training_data_sds_to_XYZ(training_data: Any, cmfs: Any, illuminant: Any, chromatic_adaptation_transform: str | None = "CAT02") -> NDArray[np.float64]:
    """XYZ `(m, 3)` (the perfect reflector's Y = 1) of the training reflectances under
    `illuminant` through `cmfs` (an observer's name — then on RAW to ACES' 380–780 nm, 5 nm
    grid — or a Spectrum of 3 rows, on its grid), adapted from the illuminant's white to the
    ACES white by `chromatic_adaptation_transform` (None: not adapted), colour-science's
    `training_data_sds_to_XYZ`.

    Examples
    --------
    >>> import numpy as np, chromata
    >>> w = np.arange(380.0, 781.0, 5.0)
    >>> white = chromata.Spectrum(w, [np.ones(w.size)])
    >>> chromata.training_data_sds_to_XYZ(white, "CIE 1931 2", chromata.illuminant("D65")).round(5).tolist()  # the ACES white
    [[0.95265, 1.0, 1.00883]]
    """
    from .rgb import color_space

    c = _cmfs_spectrum(cmfs)
    t = np.ascontiguousarray(_on(training_data, c.wavelengths, "training_data").reshape(-1, c.wavelengths.size))
    e = _on(illuminant, c.wavelengths, "illuminant")
    aces = color_space("ACES2065-1").white_XYZ.tolist()
    return _core.idt_training_xyz(t, c.values.T.ravel().tolist(), e.tolist(), chromatic_adaptation_transform, aces)


def whitepoint_preserving_matrix(M: ArrayLike, RGB_w: ArrayLike = (1, 1, 1)) -> NDArray[np.float64]:
    """`M` with its last column replaced so that each row sums to the entry of `RGB_w`: a matrix
    that keeps the white (colour-science's `whitepoint_preserving_matrix`; a copy, `M` untouched).

    Examples
    --------
    >>> import chromata
    >>> chromata.whitepoint_preserving_matrix([[0.9, 0.2, 0.0], [0.1, 0.8, 0.0], [0.0, 0.1, 0.0]]).tolist()
    [[0.9, 0.2, -0.10000000000000009], [0.1, 0.8, 0.09999999999999998], [0.0, 0.1, 0.9]]
    """
    m = np.array(as_float64(M, "M"), dtype=np.float64)
    if m.ndim < 2 or m.shape[-1] == 0:
        raise ValueError(f"M must be a matrix (..., rows, columns), got shape {m.shape}")
    w = as_float64(RGB_w, "RGB_w")
    m[..., -1] = w - np.sum(m[..., :-1], axis=-1)
    return m


# colour-science's IDT optimisation factories: each gives (x_0, objective_function(M, RGB, target),
# XYZ_to_optimization_colour_model(XYZ), finaliser_function(M)) as colour's do, so that a matrix
# can be scored as colour scores it; `matrix_idt` fits each objective in the core.


def _aces_rgb_to_xyz() -> NDArray[np.float64]:
    from .rgb import color_space

    return color_space("ACES2065-1").matrix_RGB_to_XYZ


def _idt_finaliser(columns: int) -> Any:
    def finaliser_function(M: ArrayLike) -> NDArray[np.float64]:
        """B from its free entries: `columns − 1` a row, the last making each row sum to 1."""
        free = np.reshape(as_float64(M, "M"), (3, columns - 1))
        return np.hstack([free, 1.0 - free.sum(axis=1, keepdims=True)])

    return finaliser_function


def _idt_factory(columns: int, to_model: Any, sum_of_distances: bool) -> tuple[NDArray[np.float64], Any, Any, Any]:
    finaliser_function = _idt_finaliser(columns)
    x_0 = np.array([1.0 if c == r else 0.0 for r in range(3) for c in range(columns - 1)])

    def objective_function(M: ArrayLike, RGB: ArrayLike, target: ArrayLike) -> float:
        """The objective at free entries `M` for white-balanced camera `RGB` `(n, 3)` and the
        training colours `target` in the objective's colour model."""
        B = finaliser_function(M)
        rgb = as_float64(RGB, "RGB")
        terms = rgb if columns == 3 else polynomial_expansion_Finlayson2015(rgb, 2, True)
        XYZ = terms @ B.T @ _aces_rgb_to_xyz().T
        d = to_model(XYZ) - as_float64(target, "target")
        return float(np.sum(np.linalg.norm(d, axis=-1))) if sum_of_distances else float(np.linalg.norm(d))

    return x_0, objective_function, to_model, finaliser_function


def optimisation_factory_rawtoaces_v1() -> tuple[NDArray[np.float64], Any, Any, Any]:
    """colour-science's RAW to ACES v1 IDT objective, `matrix_idt`'s default: x_0 (the six free
    entries of the identity), the objective (the root of the summed squared ΔE*ab between the
    fitted and the training colours, CIELAB against the ACES white), XYZ → that CIELAB, and the
    finaliser (the 3×3 B whose rows sum to 1).

    Examples
    --------
    >>> import chromata
    >>> x_0, objective, to_Lab, finaliser = chromata.optimisation_factory_rawtoaces_v1()
    >>> finaliser(x_0).tolist()
    [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    """
    from .colorimetry import XYZ_to_Lab
    from .rgb import color_space

    white = color_space("ACES2065-1").white

    def XYZ_to_optimization_colour_model(XYZ: ArrayLike) -> NDArray[np.float64]:
        return XYZ_to_Lab(XYZ, white)

    return _idt_factory(3, XYZ_to_optimization_colour_model, False)


def optimisation_factory_Jzazbz() -> tuple[NDArray[np.float64], Any, Any, Any]:
    """colour-science's Jzazbz IDT objective: the sum of the training patches' Jzazbz distances
    (Safdar et al. 2017, the XYZ taken as absolute as colour takes them), B 3×3 with rows
    summing to 1; (x_0, objective, XYZ → Jzazbz, finaliser) as colour's.

    Examples
    --------
    >>> import chromata
    >>> x_0, objective, to_Jzazbz, finaliser = chromata.optimisation_factory_Jzazbz()
    >>> x_0.tolist()
    [1.0, 0.0, 0.0, 1.0, 0.0, 0.0]
    """
    from .colorimetry import XYZ_to_Jzazbz

    return _idt_factory(3, XYZ_to_Jzazbz, True)


def optimisation_factory_Oklab_15() -> tuple[NDArray[np.float64], Any, Any, Any]:
    """colour-science's Oklab IDT objective: the sum of the training patches' Oklab distances
    (Ottosson 2020), B 3×6 on Finlayson et al. 2015's root-polynomial terms of degree 2 (R, G,
    B, √RG, √GB, √RB), its rows summing to 1 (fifteen free entries); (x_0, objective,
    XYZ → Oklab, finaliser) as colour's.

    Examples
    --------
    >>> import chromata
    >>> x_0, objective, to_Oklab, finaliser = chromata.optimisation_factory_Oklab_15()
    >>> finaliser(x_0).shape
    (3, 6)
    """
    from .colorimetry import XYZ_to_Oklab

    return _idt_factory(6, XYZ_to_Oklab, True)


_IDT_OBJECTIVES = {
    "optimisation_factory_rawtoaces_v1": "rawtoaces v1",
    "optimisation_factory_Jzazbz": "Jzazbz",
    "optimisation_factory_Oklab_15": "Oklab 15",
}


def _idt_objective(factory: Any) -> str:
    """The core's objective for `factory`: None or one of the three factories (chromata's, or
    colour-science's of the same name); anything else is a ValueError."""
    if factory is None:
        return "rawtoaces v1"
    name, module = getattr(factory, "__name__", None), getattr(factory, "__module__", "") or ""
    if name in _IDT_OBJECTIVES and module.split(".")[0] in ("chromata", "colour"):
        return _IDT_OBJECTIVES[name]
    raise ValueError(
        f"matrix_idt fits colour-science's three objectives only (optimisation_factory_rawtoaces_v1, "
        f"optimisation_factory_Jzazbz, optimisation_factory_Oklab_15, chromata's or colour's), not {factory!r}"
    )


def matrix_idt(
    sensitivities: Any,
    illuminant: Any,
    training_data: Any = None,
    cmfs: Any = None,
    optimisation_factory: Any = None,
    optimisation_kwargs: dict[str, Any] | None = None,
    chromatic_adaptation_transform: str | None = "CAT02",
    additional_data: bool = False,
) -> Any:
    """The ACES Input Device Transform of a camera by RAW to ACES v1 and P-2013-001
    (colour-science's `matrix_idt` with its default `optimisation_factory_rawtoaces_v1`):
    returns (B `(3, 3)`, the white-balance multipliers `(3,)`), with `additional_data=True` also
    the training XYZ and white-balanced RGB. B maps white-balanced camera RGB to ACES2065-1, its
    rows summing to 1 (the neutral kept), fitted by least squares on the CIELAB differences of
    the training reflectances (`training_data`, default `read_training_data_rawtoaces_v1()`)
    under `illuminant` (scaled by `normalise_illuminant`), their XYZ through `cmfs` (default the
    CIE 1931 2° observer on 380–780 nm at 5 nm) adapted to the ACES white by
    `chromatic_adaptation_transform`. Every spectrum is taken on the CMFs' grid. The fit is
    Levenberg–Marquardt to convergence (rawtoaces: Ceres; colour: BFGS); only this objective is
    `optimisation_factory` chooses the objective: None or `optimisation_factory_rawtoaces_v1`
    (the above), `optimisation_factory_Jzazbz` or `optimisation_factory_Oklab_15` (chromata's or
    colour-science's; B is then 3×6 on root-polynomial terms); the sums of distances are fitted
    by damped Newton steps to convergence (colour: BFGS). `optimisation_kwargs` (colour's
    options for scipy's minimiser) must be empty.

    Examples
    --------
    >>> import numpy as np, chromata
    >>> w = np.arange(380.0, 781.0, 5.0)
    >>> cam = chromata.Spectrum(w, [np.exp(-((w - p) / 45) ** 2) for p in (600, 540, 455)])
    >>> B, b = chromata.matrix_idt(cam, chromata.illuminant("D55"))
    >>> B.sum(axis=1).round(12).tolist()  # the neutral is kept
    [1.0, 1.0, 1.0]
    """
    from .spectral import Spectrum

    objective = _idt_objective(optimisation_factory)
    if optimisation_kwargs:
        raise ValueError(f"optimisation_kwargs (options for colour's scipy minimiser) must be empty, got {optimisation_kwargs!r}")
    # The steps, every spectrum on the CMFs' grid.
    c = _cmfs_spectrum(cmfs)
    sens = Spectrum(c.wavelengths, _on(_rows3(sensitivities, "sensitivities"), c.wavelengths, "sensitivities"))
    training = read_training_data_rawtoaces_v1() if training_data is None else training_data
    light = normalise_illuminant(illuminant, sens)
    RGB, b = training_data_sds_to_RGB(training, sens, light)
    XYZ = training_data_sds_to_XYZ(training, c, light, chromatic_adaptation_transform)
    m, _ = _core.idt_matrix(RGB, XYZ, objective)
    B = np.array(m).reshape(3, -1)
    return (B, b, XYZ, RGB) if additional_data else (B, b)


def camera_RGB_to_ACES2065_1(RGB: ArrayLike, B: ArrayLike, b: ArrayLike, k: float = 1, clip: bool = False) -> NDArray[np.float64]:
    """Camera RGB `(..., 3)` → ACES2065-1 relative exposure values by P-2013-001: k·B·(b ⊙ RGB /
    min b), the white-balanced RGB clipped to at most 1 first with `clip` (so that saturated
    sensor values stay neutral); multi-threaded (colour-science's `camera_RGB_to_ACES2065_1`).

    Examples
    --------
    >>> import numpy as np, chromata
    >>> chromata.camera_RGB_to_ACES2065_1([0.1, 0.2, 0.3], np.eye(3), [2.0, 1.0, 1.5]).round(6).tolist()
    [0.2, 0.2, 0.45]
    """
    m = np.asarray(as_float64(B, "B"))
    if m.shape != (3, 3):
        raise ValueError(f"B must be a 3 × 3 matrix, got shape {m.shape}")
    mult = as_float64(b, "b")
    if mult.shape != (3,) or not (np.all(np.isfinite(mult)) and np.all(mult > 0)):
        raise ValueError(f"b must be three positive white-balance multipliers, got {mult.tolist()}")
    return _core.idt_camera_rgb_to_aces(as_float64(RGB, "RGB"), m.ravel().tolist(), mult.tolist(), float(k), bool(clip))


__all__ += [
    "SPECTRAL_SHAPE_RAWTOACES",
    "read_training_data_rawtoaces_v1",
    "generate_illuminants_rawtoaces_v1",
    "MSDS_ACES_RICD",
    "MSDS_CAMERA_SENSITIVITIES",
    "optimisation_factory_rawtoaces_v1",
    "optimisation_factory_Jzazbz",
    "optimisation_factory_Oklab_15",
    "FLARE_PERCENTAGE",
    "S_FLARE_FACTOR",
    "sd_to_aces_relative_exposure_values",
    "sd_to_ACES2065_1",
    "white_balance_multipliers",
    "normalise_illuminant",
    "best_illuminant",
    "training_data_sds_to_RGB",
    "training_data_sds_to_XYZ",
    "whitepoint_preserving_matrix",
    "matrix_idt",
    "camera_RGB_to_ACES2065_1",
]
