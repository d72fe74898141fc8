"""Observers, illuminants, light sources and the integration of spectra to colour.

References: CIE 015:2018 *Colorimetry*, 4th ed. (summation, illuminants, daylight model,
radiation constants); CIE 167:2005 (interpolation); CIE 170-2:2015 (the 2015 observers);
CIE 015:2004 Table T.3 (tabulated white points).
"""

from __future__ import annotations

import functools
import warnings
from typing import Any, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _core
from ._util import ChromataWarning, as_float64, warn_if_percent_scale
from .spectral import Spectrum, as_spectrum

__all__ = [
    "OBSERVERS",
    "ILLUMINANTS",
    "DEFAULT_SHAPE",
    "observer",
    "illuminant",
    "daylight",
    "blackbody",
    "sd_to_XYZ",
    "sd_white_point",
    "white_point",
    "XYZ_to_xy",
    "xy_to_XYZ",
    "XYZ_to_xyY",
    "xyY_to_XYZ",
    "xy_to_uv",
    "uv_to_xy",
    "XYZ_to_uv",
    "xy_to_upvp",
    "upvp_to_xy",
    "XYZ_to_upvp",
    "xy_to_Luv_uv",
    "Luv_uv_to_xy",
    "XYZ_to_Lab",
    "Lab_to_XYZ",
    "delta_E",
    "DELTA_E_METHODS",
]

OBSERVERS: tuple[str, ...] = tuple(_core.observer_names())
"""The observer names `observer` accepts."""

ILLUMINANTS: tuple[str, ...] = tuple(_core.illuminant_names())
"""The illuminant names `illuminant` accepts."""

DEFAULT_SHAPE: tuple[float, float, float] = (360.0, 830.0, 1.0)
"""CIE 015:2018 §7.1's summation grid: 1 nm over 360–830 nm."""

DELTA_E_METHODS: tuple[str, ...] = ("CIE 2000", "CIE 1976", "CIE 1994")


def observer(name: str = "CIE 1931 2") -> Spectrum:
    """The colour-matching functions x̄, ȳ, z̄ of a CIE standard observer, shape `(3, n)`, 1 nm.

    "CIE 1931 2" and "CIE 1964 10" (CIE 015:2018, 360–830 nm), "CIE 2015 2" and "CIE 2015 10"
    (CIE 170-2:2015, 390–830 nm). Names match case- and punctuation-insensitively.

    Examples
    --------
    >>> import chromata
    >>> cmf = chromata.observer('CIE 1931 2')
    >>> cmf.shape, cmf.labels
    ((3,), None)
    >>> cmf.interpolate([555]).values.ravel().round(6).tolist()  # ȳ(555 nm) = 1.0 (CIE 015 Table 1)
    [0.51205, 1.0, 0.00575]
    """
    _, wl, values = _core.observer(name)
    return Spectrum(wl, values, "sprague")


@functools.lru_cache(maxsize=8)
def _spectral_locus_xy(observer_name: str) -> NDArray[np.float64]:
    values = np.asarray(observer(observer_name).values, dtype=np.float64).T
    total = values.sum(-1)
    keep = total > 1e-9 * total.max()  # the far ends of the tables carry no chromaticity
    return np.asarray(values[keep, :2] / total[keep, None])


def _inside_spectral_locus(xy: ArrayLike, observer_name: str = "CIE 1931 2") -> NDArray[np.bool_]:
    """True where xy lies strictly inside the spectral locus closed by the purple line (the
    chromaticities a physical light can have); NaN gives False. Ray casting over the polygon of
    the observer's 1 nm locus."""
    p = np.asarray(xy, dtype=np.float64)
    poly = _spectral_locus_xy(observer_name)
    x, y = p[..., 0, None], p[..., 1, None]
    x0, y0 = poly[:, 0], poly[:, 1]
    x1, y1 = np.roll(x0, -1), np.roll(y0, -1)
    with np.errstate(divide="ignore", invalid="ignore"):
        crosses = ((y0 > y) != (y1 > y)) & (x < (x1 - x0) * (y - y0) / (y1 - y0) + x0)
    return np.asarray(np.count_nonzero(crosses, axis=-1) % 2 == 1)


def illuminant(name: str, wavelengths: ArrayLike | None = None) -> Spectrum:
    """A CIE illuminant's relative spectral distribution.

    Names: A, B, C, D50, D55, D65, D75, E, FL1–FL12, FL3.1–FL3.15, HP1–HP5, LED-B1…B5, LED-BH1,
    LED-RGB1, LED-V1, LED-V2 (`ILLUMINANTS`); case- and punctuation-insensitive. Tabulated at
    5 nm (CIE 015:2018 / CIE S 014-2); E is 1.0 on 300–830 nm.

    Interpolation: D50, D55, D65, D75 resample **linearly** (how the CIE's 1 nm D65 was made);
    all the others by Sprague (CIE 167:2005). With `wavelengths`, the result is on that grid:
    A evaluated from its defining formula (CIE 015:2018 eq. 3.1), the others resampled with
    constant extension at the ends.

    Examples
    --------
    >>> import chromata
    >>> d65 = chromata.illuminant('D65')
    >>> d65.interpolate([560]).values.tolist()  # 100 at 560 nm by definition (CIE 015)
    [100.0]
    """
    if wavelengths is None and isinstance(name, str):
        return _tabulated_illuminant(name)  # immutable, so shared
    wl_arg = None if wavelengths is None else np.ascontiguousarray(as_float64(wavelengths, "wavelengths")).tolist()
    _, wl, values, method = _core.illuminant(name, wl_arg)
    return Spectrum(wl, values, method)


@functools.lru_cache(maxsize=128)
def _tabulated_illuminant(name: str) -> Spectrum:
    _, wl, values, method = _core.illuminant(name, None)
    return Spectrum(wl, values, method)


def daylight(cct: ArrayLike, wavelengths: ArrayLike | None = None) -> Spectrum:
    """CIE daylight (the D series) at correlated colour temperature(s) `cct` in kelvin.

    Built from S0, S1, S2 with M1, M2 rounded to three decimals (CIE 015:2018 §3.1.3). CCTs are
    on the current (ITS-90) scale: D65 is `daylight(6500 * 1.4388 / 1.4380)`. `cct` may be an
    array: values have shape `cct.shape + (n,)`. On the basis' 5 nm grid (300–830 nm) unless
    `wavelengths` is given (S0, S1, S2 interpolated linearly). Interpolates linearly.

    Valid for 4000–25000 K: outside, that spectrum is NaN and a `ChromataWarning` is issued.

    Examples
    --------
    >>> import chromata
    >>> chromata.XYZ_to_xy(chromata.sd_to_XYZ(chromata.daylight(6504))).round(4).tolist()  # D65's xy, CIE 015 Table T.3: (0.3127, 0.3290)
    [0.3127, 0.329]
    """
    c = as_float64(cct, "cct")
    bad = ~((c >= 4000.0) & (c <= 25000.0))
    if np.any(bad):
        warnings.warn(
            "CIE daylight is defined for 4000–25000 K; spectra outside that range are NaN", ChromataWarning, stacklevel=2
        )
    wl_arg = None if wavelengths is None else np.ascontiguousarray(as_float64(wavelengths, "wavelengths")).tolist()
    wl, values = _core.daylight(c, wl_arg)
    return Spectrum(wl, values, "linear")


def blackbody(T: ArrayLike, wavelengths: ArrayLike | None = None) -> Spectrum:
    """Planck's law: black-body spectral radiance in W·sr⁻¹·m⁻²·nm⁻¹ at temperature(s) `T` (K).

    c1 = 3.74177185e-16 W·m², c2 = 1.4388e-2 m·K (CIE 015:2018), refractive index 1. Default
    wavelengths: 360–830 nm at 1 nm. `T` may be an array (values `T.shape + (n,)`); T <= 0 or
    non-finite gives NaN for that spectrum.

    Examples
    --------
    >>> import chromata
    >>> bb = chromata.blackbody([2856, 5000], [560.0])
    >>> bb.shape
    (2,)
    >>> chromata.sd_white_point(chromata.blackbody(2856)).round(4).tolist()  # A (0.4476, 0.4074) uses the older c2 = 1.435e-2
    [0.4475, 0.4074]
    """
    wl = np.arange(360.0, 831.0, 1.0) if wavelengths is None else as_float64(wavelengths, "wavelengths")
    wl = np.ascontiguousarray(wl)
    if wl.ndim != 1:
        raise ValueError(f"wavelengths must be 1-D, got shape {wl.shape}")
    values = _core.blackbody(as_float64(T, "T"), wl.tolist())
    return Spectrum(wl, values)


def _shape(shape: Sequence[float] | None) -> tuple[float, float, float]:
    if shape is None:
        return DEFAULT_SHAPE
    try:
        start, end, step = (float(v) for v in shape)
    except (TypeError, ValueError):
        raise ValueError(f"shape must be (start, end, step) in nm, got {shape!r}") from None
    return start, end, step


def _as_illuminant(ill: Spectrum | str) -> Spectrum:
    if isinstance(ill, str):
        return illuminant(ill)
    ill = as_spectrum(ill, "illuminant")
    if ill.shape != ():
        raise ValueError(f"illuminant must be a single spectrum, got batch shape {ill.shape}")
    return ill


def sd_to_XYZ(
    sd: Spectrum,
    observer: str = "CIE 1931 2",
    illuminant: Spectrum | str | None = None,
    shape: Sequence[float] | None = None,
    *,
    scale: str = "relative",
) -> NDArray[np.float64]:
    """CIE XYZ of spectra by summation (CIE 015:2018 §7), shape `sd.shape + (3,)`.

    With `illuminant` (a Spectrum or a name), `sd` is a reflectance or transmittance factor and
    XYZ is scaled so the perfect reflecting diffuser has Y = 1. Without, `sd` is a light:
    `scale="relative"` (default) gives k = 1/Σȳ(λ)Δλ, so an equal-energy light of spectral value
    1 has Y = 1 (a light's white point is then `XYZ / XYZ[..., 1:2]`); `scale="absolute"` gives
    k = K_m = 683 lm/W, so radiance in W·sr⁻¹·m⁻²·nm⁻¹ yields luminance in cd/m².

    `shape=(start, end, step)` is the summation grid; default 1 nm over 360–830 nm
    (CIE 015:2018). Each spectrum is resampled onto it by its own interpolation (see
    `Spectrum.interpolation`), extended by its end values; the observer by Sprague, zero outside
    its table. NaN in a spectrum gives NaN for that spectrum.

    Examples
    --------
    >>> import chromata
    >>> chromata.sd_to_XYZ(chromata.illuminant('E')).round(6).tolist()  # Y = 1; X, Z within 4e-4 (the CMFs' areas differ)
    [1.00008, 1.0, 1.000331]
    >>> patch = chromata.Spectrum([380, 780], [0.5, 0.5], interpolation='linear')
    >>> float(chromata.sd_to_XYZ(patch, illuminant='D65')[1].round(6))  # a 50 % grey under D65
    0.5
    """
    sd = as_spectrum(sd)
    ill = None
    if illuminant is not None:
        i = _as_illuminant(illuminant)
        ill = (i.wavelengths.tolist(), i.values.tolist(), i.interpolation)
    return _core.sd_to_xyz(
        sd.wavelengths.tolist(), sd.values, sd.interpolation, observer, ill, _shape(shape), scale
    )


def sd_white_point(
    sd: Spectrum, observer: str = "CIE 1931 2", shape: Sequence[float] | None = None
) -> NDArray[np.float64]:
    """The chromaticity (x, y) of a light from its spectrum, shape `sd.shape + (2,)`.

    Examples
    --------
    >>> import chromata
    >>> chromata.sd_white_point(chromata.illuminant('A')).round(4).tolist()  # CIE 015 Table T.3: (0.44758, 0.40745)
    [0.4476, 0.4074]
    """
    return XYZ_to_xy(sd_to_XYZ(sd, observer, None, shape))


def white_point(name: str, observer: str = "CIE 1931 2") -> NDArray[np.float64]:
    """The white point (x, y) of a named CIE illuminant.

    The CIE-tabulated value where there is one: A, B, C, D50, D55, D65, D75 for the 1931 2° and
    1964 10° observers from CIE 015:2004 Table T.3 (e.g. D65 2° = (0.31272, 0.32903)); FL1–FL12,
    FL3.x, HP and LED for the 2° observer from CIE 015:2004/2018 (4 decimals). Where the CIE
    tabulates none (those lamps for 10°, and the CIE 2015 observers) it is computed from the
    tabulated spectrum as the CIE computed its own: 5 nm summation over 380–780 nm.

    Examples
    --------
    >>> import chromata
    >>> chromata.white_point('D65').tolist()  # CIE 015:2004 Table T.3
    [0.31272, 0.32903]
    >>> chromata.white_point('D65', 'CIE 1964 10').tolist()
    [0.31382, 0.331]
    """
    xy = _core.tabulated_white_point(name, observer)
    if xy is not None:
        return np.array(xy)
    return sd_white_point(illuminant(name), observer, (380.0, 780.0, 5.0))


# -- chromaticity ----------------------------------------------------------------------------


def XYZ_to_xy(XYZ: ArrayLike) -> NDArray[np.float64]:
    """CIE XYZ `(..., 3)` → chromaticity xy `(..., 2)`. Black (X+Y+Z = 0) gives NaN.

    Examples
    --------
    >>> import chromata
    >>> chromata.XYZ_to_xy([0.95047, 1.0, 1.08883]).round(4).tolist()
    [0.3127, 0.329]
    >>> chromata.XYZ_to_xy([0.0, 0.0, 0.0]).tolist()  # black has no chromaticity
    [nan, nan]
    """
    return _core.xyz_to_xy(as_float64(XYZ, "XYZ"))


def xy_to_XYZ(xy: ArrayLike) -> NDArray[np.float64]:
    """Chromaticity xy `(..., 2)` → XYZ `(..., 3)` with Y = 1. y = 0 gives NaN.

    Examples
    --------
    >>> import chromata
    >>> chromata.xy_to_XYZ([0.3127, 0.3290]).round(5).tolist()  # Y = 1
    [0.95046, 1.0, 1.08906]
    """
    return _core.xy_to_xyz(as_float64(xy, "xy"))


def XYZ_to_xyY(XYZ: ArrayLike) -> NDArray[np.float64]:
    """CIE XYZ → xyY. Black gives NaN chromaticity (and Y = 0).

    Examples
    --------
    >>> import chromata
    >>> chromata.XYZ_to_xyY([0.2, 0.4, 0.4]).round(4).tolist()
    [0.2, 0.4, 0.4]
    """
    return _core.xyz_to_xyy(as_float64(XYZ, "XYZ"))


def xyY_to_XYZ(xyY: ArrayLike) -> NDArray[np.float64]:
    """xyY → CIE XYZ. y = 0 gives NaN.

    Examples
    --------
    >>> import chromata
    >>> chromata.xyY_to_XYZ([0.25, 0.5, 0.4]).round(4).tolist()
    [0.2, 0.4, 0.2]
    """
    return _core.xyy_to_xyz(as_float64(xyY, "xyY"))


def xy_to_uv(xy: ArrayLike) -> NDArray[np.float64]:
    """xy → CIE 1960 UCS uv: u = 4x/(−2x+12y+3), v = 6y/(−2x+12y+3).

    Examples
    --------
    >>> import chromata
    >>> chromata.xy_to_uv([0.3127, 0.3290]).round(5).tolist()  # CIE 1960 UCS
    [0.19783, 0.31221]
    """
    return _core.xy_to_uv(as_float64(xy, "xy"))


def uv_to_xy(uv: ArrayLike) -> NDArray[np.float64]:
    """CIE 1960 UCS uv → xy: x = 3u/(2u−8v+4), y = 2v/(2u−8v+4).

    Examples
    --------
    >>> import chromata
    >>> chromata.uv_to_xy([0.19783, 0.31221]).round(4).tolist()
    [0.3127, 0.329]
    """
    return _core.uv_to_xy(as_float64(uv, "uv"))


def XYZ_to_uv(XYZ: ArrayLike) -> NDArray[np.float64]:
    """XYZ → CIE 1960 UCS uv: u = 4X/(X+15Y+3Z), v = 6Y/(X+15Y+3Z).

    Examples
    --------
    >>> import chromata
    >>> chromata.XYZ_to_uv([0.95047, 1.0, 1.08883]).round(5).tolist()
    [0.19784, 0.31222]
    """
    return _core.xyz_to_uv(as_float64(XYZ, "XYZ"))


def xy_to_upvp(xy: ArrayLike) -> NDArray[np.float64]:
    """xy → CIE 1976 UCS u′v′: u′ = 4x/(−2x+12y+3), v′ = 9y/(−2x+12y+3).

    Examples
    --------
    >>> import chromata
    >>> chromata.xy_to_upvp([0.3127, 0.3290]).round(5).tolist()  # CIE 1976 UCS: v′ = 1.5 v
    [0.19783, 0.46832]
    """
    return _core.xy_to_upvp(as_float64(xy, "xy"))


def upvp_to_xy(upvp: ArrayLike) -> NDArray[np.float64]:
    """CIE 1976 UCS u′v′ → xy: x = 9u′/(6u′−16v′+12), y = 4v′/(6u′−16v′+12).

    Examples
    --------
    >>> import chromata
    >>> chromata.upvp_to_xy([0.19783, 0.46832]).round(4).tolist()
    [0.3127, 0.329]
    """
    return _core.upvp_to_xy(as_float64(upvp, "u'v'"))


def XYZ_to_upvp(XYZ: ArrayLike) -> NDArray[np.float64]:
    """XYZ → CIE 1976 UCS u′v′.

    Examples
    --------
    >>> import chromata
    >>> chromata.XYZ_to_upvp([0.95047, 1.0, 1.08883]).round(5).tolist()
    [0.19784, 0.46834]
    """
    return _core.xyz_to_upvp(as_float64(XYZ, "XYZ"))


xy_to_Luv_uv = xy_to_upvp
"""colour-science's name for `xy_to_upvp`."""
Luv_uv_to_xy = upvp_to_xy
"""colour-science's name for `upvp_to_xy`."""


# -- CIELAB ----------------------------------------------------------------------------------


def _white_XYZ(white: Any) -> list[float]:
    if white is None:
        white = "D65"
    if isinstance(white, str):
        white = white_point(white)
    w = as_float64(white, "white").ravel()
    if w.shape == (2,):
        w = xy_to_XYZ(w)
    if w.shape != (3,):
        raise ValueError(f"white must be an illuminant name, xy (2,) or XYZ (3,), got shape {np.shape(white)}")
    return [float(v) for v in w]


def XYZ_to_Lab(XYZ: ArrayLike, white: ArrayLike | str | None = None) -> NDArray[np.float64]:
    """CIE XYZ → CIE 1976 L*a*b* (CIE 015:2018 §8.2.1) relative to `white`.

    `white`: an illuminant name, xy `(2,)` (taken with Y = 1) or XYZ `(3,)` on the same scale as
    `XYZ`; default the CIE D65 2° white point (0.31272, 0.32903), Y = 1. XYZ that looks
    0–100-scaled against a Y = 1 white (colour-science's scale) is warned about.

    Examples
    --------
    >>> import chromata
    >>> chromata.XYZ_to_Lab(chromata.xy_to_XYZ(chromata.white_point('D65'))).round(6).tolist()  # the white: L* = 100
    [100.0, 0.0, 0.0]
    >>> round(float(chromata.XYZ_to_Lab([0.18, 0.18, 0.18], white=[1.0, 1.0, 1.0])[0]), 2)  # 18 % grey: L* = 116·0.18^(1/3) − 16
    49.5
    """
    a, w = as_float64(XYZ, "XYZ"), _white_XYZ(white)
    warn_if_percent_scale(a, w[1], "XYZ_to_Lab")
    return _core.xyz_to_lab(a, w)


def Lab_to_XYZ(Lab: ArrayLike, white: ArrayLike | str | None = None) -> NDArray[np.float64]:
    """CIE 1976 L*a*b* → CIE XYZ relative to `white` (see `XYZ_to_Lab`).

    Examples
    --------
    >>> import chromata
    >>> chromata.Lab_to_XYZ([100.0, 0.0, 0.0], 'D50').round(5).tolist()  # the D50 white, Y = 1
    [0.96419, 1.0, 0.82514]
    """
    return _core.lab_to_xyz(as_float64(Lab, "Lab"), _white_XYZ(white))


def delta_E(
    Lab1: ArrayLike, Lab2: ArrayLike, method: str = "CIE 2000", *, textiles: bool = False
) -> NDArray[np.float64]:
    """Colour difference between L*a*b* colours (broadcast against each other).

    `method`: "CIE 2000" (CIEDE2000, CIE 142-2001, as in Sharma, Wu & Dalal 2005), "CIE 1976"
    (Euclidean ΔE*ab) or "CIE 1994" (CIE 116-1995; graphic-arts weights, or textile weights with
    `textiles=True`; Lab1 is the reference). Returns shape `(...)`.

    Examples
    --------
    >>> import chromata
    >>> # Sharma, Wu & Dalal (2005), Table 1, pair 1: ΔE00 = 2.0425
    >>> float(chromata.delta_E([50.0, 2.6772, -79.7751], [50.0, 0.0, -82.7485], 'CIE 2000').round(4))
    2.0425
    >>> float(chromata.delta_E([50.0, 0.0, 0.0], [50.0, 3.0, 4.0], 'CIE 1976'))
    5.0
    """
    a = as_float64(Lab1, "Lab1")
    b = as_float64(Lab2, "Lab2")
    if a.shape[-1:] != (3,) or b.shape[-1:] != (3,):
        raise ValueError(f"Lab1 and Lab2 must have shape (..., 3), got {a.shape} and {b.shape}")
    try:
        a, b = np.broadcast_arrays(a, b)
    except ValueError:
        raise ValueError(f"Lab1 {a.shape} and Lab2 {b.shape} do not broadcast") from None
    result = _core.delta_e(np.ascontiguousarray(a), np.ascontiguousarray(b), method, textiles)
    return result
