"""Correlated colour temperature (CCT) and Duv, both directions.

The CCT of a chromaticity is the temperature of the black body whose chromaticity is nearest in
the CIE 1960 UCS (u, v) (CIE 015:2018 §9.5); Duv is that distance, positive above the Planckian
locus (larger v, greener) per ANSI C78.377: D65 has Duv ≈ +0.0032, illuminant E ≈ −0.0044.

Methods (`method=`, case- and punctuation-insensitive):

- ``"exact"`` (default, both directions): the true nearest point of the Planckian locus for the
  chosen observer and summation grid. The locus is computed from Planck's law (CIE 015:2018
  constants) with analytic temperature derivatives, tabulated densely in ln T and joined by
  quintic Hermite segments (interpolation error < 2e-15 in uv); a bracketing search and a
  safeguarded Newton iteration on the distance then give T and Duv. Valid 1000 K–10⁶ K.
- ``"Ohno 2013"`` (Ohno, LEUKOS 10(1), 2014): the 1 % Planckian table (``start=1000``,
  ``end=100000``, ``spacing=1.01``), triangular solution for |Duv| < 0.002, parabolic otherwise
  with the published T × 0.99991 correction; ``cascade=N`` adds N passes of a 10-point table
  between the neighbours of the nearest entry (then uncorrected). CCT → uv: the exact locus
  and its normal.
- ``"Robertson 1968"``: the 31 isotemperature lines (Wyszecki & Stiles), with the corrected
  u = 0.24792 at 325 mired; ``table="DNG"`` uses the Adobe DNG SDK's 0.24702.
- ``"McCamy 1992"``, ``"Hernandez 1999"``: closed forms xy → CCT. CCT → chromaticity by their
  numerical inverse: the point at the requested Duv from the exact locus whose formula CCT is
  the requested one (the formula gives the CCT back to 1e-9 K). colour-science runs
  Nelder–Mead from D65 instead, which stops at an arbitrary point of the iso-CCT line; both
  satisfy the formula (docs/accuracy.md).
- ``"Krystek 1985"``, ``"Kang 2002"``: closed forms CCT → chromaticity (1000–15000 K,
  1667–25000 K). Chromaticity → CCT by their inverse: the CCT of the nearest point of the
  formula's curve (in uv for Krystek, xy for Kang, as colour-science's objective), exact;
  NaN when the nearest point is an end of the range.
- ``"CIE D series"``: the CIE daylight locus (CIE 015:2018 §3.1.3), 4000–25000 K, both ways.

For the closed forms and the daylight locus, Duv is the signed distance to the exact locus
point at their CCT, and a Duv given to the CCT → chromaticity forms offsets the point along the
exact locus normal at that CCT.

Per-element problems give NaN: non-finite input, T ≤ 0, a chromaticity whose nearest locus point
is outside 500 K–2·10⁶ K (exact) or outside a closed form's range. Results with |Duv| > 0.05
(where CIE 015 calls CCT meaningless) or CCT outside 1000 K–10⁶ K are still computed and
a `ChromataWarning` says so.
"""

from __future__ import annotations

import math
import warnings
from typing import Any, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _core
from ._util import ChromataWarning, as_float64
from .colorimetry import XYZ_to_uv, _shape, sd_to_XYZ, uv_to_xy, xy_to_uv
from .spectral import Spectrum

__all__ = [
    "CCT_METHODS",
    "uv_to_CCT",
    "xy_to_CCT",
    "XYZ_to_CCT",
    "sd_to_CCT",
    "CCT_to_uv",
    "CCT_to_xy",
    "planckian_locus",
    "xy_to_temperature_tint",
    "temperature_tint_to_xy",
    "CCT_to_mired",
    "mired_to_CCT",
    "daylight_locus_function",
]

CCT_METHODS: tuple[str, ...] = tuple(_core.cct_method_names())
"""The `method=` names of the CCT functions."""

_OPTIONS = {
    "Robertson 1968": {"table"},
    "Ohno 2013": {"start", "end", "spacing", "cascade"},
}


def _options(method: str, options: dict[str, Any]) -> tuple[str, dict[str, Any]]:
    name = _core.cct_method_name(method)
    allowed = _OPTIONS.get(name, set())
    unknown = set(options) - allowed
    if unknown:
        raise TypeError(
            f"{name} takes no option {', '.join(sorted(unknown))}"
            + (f"; its options are: {', '.join(sorted(allowed))}" if allowed else "")
        )
    return name, options


def _warn_validity(result: NDArray[np.float64], method: str | None) -> None:
    """Warns where [CCT, Duv] lie outside what CIE 015 calls meaningful (|Duv| > 0.05) or the
    method's range; `method=None` checks Duv only."""
    if result.size <= 64:
        # Plain Python for a few colours: numpy's per-call overhead would dominate the call.
        pairs = result.reshape(-1, 2).tolist()
        far = any(math.isfinite(d) and abs(d) > 0.05 + 1e-9 for _, d in pairs)
        outside = method == "exact" and any(t < 1000 * (1 - 1e-9) or t > 1e6 * (1 + 1e-9) for t, _ in pairs)
    else:
        T, duv = result[..., 0], result[..., 1]
        with np.errstate(invalid="ignore"):
            far = bool(np.any(np.isfinite(duv) & (np.abs(duv) > 0.05 + 1e-9)))
            outside = method == "exact" and bool(np.any((T < 1000 * (1 - 1e-9)) | (T > 1e6 * (1 + 1e-9))))
    if far:
        warnings.warn(
            "|Duv| > 0.05 for some colours: CCT is not meaningful that far from the Planckian locus (CIE 015)",
            ChromataWarning,
            stacklevel=3,
        )
    if outside:
        warnings.warn("some CCTs lie outside the exact method's valid 1000 K–10⁶ K", ChromataWarning, stacklevel=3)


def uv_to_CCT(
    uv: ArrayLike,
    method: str = "exact",
    observer: str = "CIE 1931 2",
    shape: Sequence[float] | None = None,
    **options: Any,
) -> NDArray[np.float64]:
    """[CCT in K, Duv] `(..., 2)` of CIE 1960 uv chromaticities `(..., 2)`.

    `observer` and `shape` (the summation grid, default 1 nm over 360–830 nm) define the
    Planckian locus used by "exact" and "Ohno 2013" and for the closed forms' Duv. Method
    options: Ohno 2013 `start`, `end`, `spacing`, `cascade`; Robertson 1968 `table`
    ("Robertson" or "DNG"). See the module documentation for the methods.

    Examples
    --------
    >>> import chromata
    >>> chromata.uv_to_CCT(chromata.xy_to_uv(chromata.white_point('A'))).round(1).tolist()  # [CCT K, Duv]
    [2855.5, 0.0]
    """
    name, opts = _options(method, options)
    result = _core.uv_to_cct(as_float64(uv, "uv"), name, observer, _shape(shape), **opts)
    _warn_validity(result, name)
    return result


def xy_to_CCT(
    xy: ArrayLike,
    method: str = "exact",
    observer: str = "CIE 1931 2",
    shape: Sequence[float] | None = None,
    **options: Any,
) -> NDArray[np.float64]:
    """[CCT, Duv] of CIE 1931 xy chromaticities; see `uv_to_CCT`.

    Examples
    --------
    >>> import chromata
    >>> cct, duv = chromata.xy_to_CCT(chromata.white_point('D65'))
    >>> round(float(cct), 1), round(float(duv), 4)  # D65: nominally 6504 K (the D series' CCT on the 1968 scale)
    (6503.0, 0.0032)
    """
    name, opts = _options(method, options)
    result = _core.uv_to_cct(xy_to_uv(xy), name, observer, _shape(shape), **opts)
    _warn_validity(result, name)
    return result


def XYZ_to_CCT(
    XYZ: ArrayLike,
    method: str = "exact",
    observer: str = "CIE 1931 2",
    shape: Sequence[float] | None = None,
    **options: Any,
) -> NDArray[np.float64]:
    """[CCT, Duv] of CIE XYZ tristimulus values; see `uv_to_CCT`.

    Examples
    --------
    >>> import chromata
    >>> round(float(chromata.XYZ_to_CCT(chromata.xy_to_XYZ([0.4476, 0.4074]))[0]))  # about 2856 K (illuminant A)
    2855
    """
    name, opts = _options(method, options)
    result = _core.uv_to_cct(XYZ_to_uv(XYZ), name, observer, _shape(shape), **opts)
    _warn_validity(result, name)
    return result


def sd_to_CCT(
    sd: Spectrum,
    method: str = "exact",
    observer: str = "CIE 1931 2",
    shape: Sequence[float] | None = None,
    **options: Any,
) -> NDArray[np.float64]:
    """[CCT, Duv] of lights given as spectra (summed on `shape` for `observer`, the same grid and
    observer as the locus); see `uv_to_CCT`.

    Examples
    --------
    >>> import chromata
    >>> cct, duv = chromata.sd_to_CCT(chromata.blackbody(3000))
    >>> round(float(cct), 6), abs(float(duv)) < 1e-9  # a black body lies on the locus
    (3000.0, True)
    """
    XYZ = sd_to_XYZ(sd, observer, None, shape)
    return XYZ_to_CCT(XYZ, method, observer, shape, **options)


def _cct_duv(CCT_Duv: ArrayLike) -> NDArray[np.float64]:
    a = as_float64(CCT_Duv, "CCT_Duv")
    if a.ndim >= 1 and a.shape[-1] == 2:
        duv = a[..., 1]
        if a.size <= 64:
            # Plain Python for a few colours, as in `_warn_validity` (NaN compares false).
            too_far = any(1 < abs(d) < math.inf for d in duv.ravel().tolist())
        else:
            with np.errstate(invalid="ignore"):
                too_far = bool(np.any(np.isfinite(duv) & (np.abs(duv) > 1)))
        if too_far:
            raise ValueError(
                "the last axis holds [CCT, Duv], but some Duv values exceed 1 in magnitude: to convert "
                "CCTs alone, pass them with a last axis other than 2 (e.g. shape (n, 1)) or as "
                "np.stack([cct, np.zeros_like(cct)], -1)"
            )
        return a
    if a.ndim >= 1 and a.shape[-1] == 1:
        a = a[..., 0]
    return np.stack([a, np.zeros_like(a)], axis=-1)


def CCT_to_uv(
    CCT_Duv: ArrayLike,
    method: str = "exact",
    observer: str = "CIE 1931 2",
    shape: Sequence[float] | None = None,
    **options: Any,
) -> NDArray[np.float64]:
    """CIE 1960 uv `(..., 2)` of [CCT, Duv] `(..., 2)`, or of CCTs alone (any other last axis,
    meaning Duv = 0). The point is offset by Duv along the locus normal.

    Examples
    --------
    >>> import chromata
    >>> chromata.CCT_to_uv([6500, 0.0]).round(5).tolist()
    [0.20045, 0.31036]
    >>> chromata.CCT_to_uv([[3000, 0.01], [3000, -0.01]]).round(5).tolist()
    [[0.24701, 0.35693], [0.25413, 0.33825]]
    """
    name, opts = _options(method, options)
    cct_duv = _cct_duv(CCT_Duv)
    _warn_validity(cct_duv, None)
    return _core.cct_to_uv(cct_duv, name, observer, _shape(shape), **opts)


def CCT_to_xy(
    CCT_Duv: ArrayLike,
    method: str = "exact",
    observer: str = "CIE 1931 2",
    shape: Sequence[float] | None = None,
    **options: Any,
) -> NDArray[np.float64]:
    """CIE 1931 xy of [CCT, Duv] (or CCTs alone); see `CCT_to_uv`.

    Examples
    --------
    >>> import chromata
    >>> chromata.CCT_to_xy(2856).round(4).tolist()  # Planckian, like illuminant A
    [0.4475, 0.4074]
    >>> chromata.CCT_to_xy([5000, 0.005]).round(4).tolist()
    [0.3461, 0.3625]
    """
    return uv_to_xy(CCT_to_uv(CCT_Duv, method, observer, shape, **options))


def planckian_locus(
    T: ArrayLike, observer: str = "CIE 1931 2", shape: Sequence[float] | None = None, normal: bool = False
) -> Any:
    """CIE 1960 uv `T.shape + (2,)` of a black body at temperature(s) `T` (K), computed by
    summing Planck's law against the observer on `shape` (default 1 nm, 360–830 nm). With
    `normal=True`, also the unit normal to the locus pointing to larger v (positive Duv).
    T <= 0 or non-finite gives NaN.

    Examples
    --------
    >>> import chromata
    >>> uv, normal = chromata.planckian_locus([2000, 6500], normal=True)
    >>> uv.round(5).tolist()
    [[0.30505, 0.35907], [0.20045, 0.31036]]
    >>> normal.round(4).tolist()
    [[-0.088, 0.9961], [-0.8094, 0.5872]]
    """
    uv, n = _core.planckian_locus(as_float64(T, "T"), observer, _shape(shape))
    return (uv, n) if normal else uv


def xy_to_temperature_tint(xy: ArrayLike, table: str = "DNG") -> NDArray[np.float64]:
    """[temperature K, tint] of xy `(..., 2)` in the Adobe DNG convention used by photo software:
    Robertson's isotherms in CIE 1960 uv, tint = −3000 × the offset along the isotherm, so that
    tint > 0 for lights above the Planckian locus (greenish; D65 is +9.8) and tint = 3000 × the
    Robertson Duv. `table="DNG"` (the DNG SDK's table, u = 0.24702 at 325 mired, default) or
    "Robertson" (the corrected 0.24792).

    Examples
    --------
    >>> import chromata
    >>> chromata.xy_to_temperature_tint(chromata.white_point('D65')).round(1).tolist()  # Adobe's convention: D65 ≈ 6504 K, tint +9.8
    [6502.4, 9.8]
    """
    return _core.xy_to_temperature_tint(as_float64(xy, "xy"), table)


def temperature_tint_to_xy(temperature_tint: ArrayLike, table: str = "DNG") -> NDArray[np.float64]:
    """CIE 1931 xy of [temperature K, tint] in the Adobe DNG convention; see
    `xy_to_temperature_tint`. The two directions interpolate Robertson's table differently, so
    a round trip agrees to about 1e-6, as in the DNG SDK.

    Examples
    --------
    >>> import chromata
    >>> chromata.temperature_tint_to_xy([5000, 0.0]).round(4).tolist()
    [0.3451, 0.3516]
    """
    return _core.temperature_tint_to_xy(as_float64(temperature_tint, "temperature_tint"), table)


def CCT_to_mired(CCT: ArrayLike) -> NDArray[np.float64]:
    """Micro reciprocal degrees 10⁶ / CCT, elementwise.

    Examples
    --------
    >>> import chromata
    >>> chromata.CCT_to_mired([6500.0, 2000.0]).round(4).tolist()
    [153.8462, 500.0]
    """
    return _core.mired(as_float64(CCT, "CCT"))


def mired_to_CCT(mired: ArrayLike) -> NDArray[np.float64]:
    """CCT in kelvin 10⁶ / mired, elementwise.

    Examples
    --------
    >>> import chromata
    >>> chromata.mired_to_CCT(153.84615385).round(4).tolist()
    6500.0
    """
    return _core.mired(as_float64(mired, "mired"))


def daylight_locus_function(x_D: ArrayLike) -> NDArray[np.float64]:
    """y of the CIE daylight locus at x: y_D = −3.000 x_D² + 2.870 x_D − 0.275 (CIE 015:2018 eq. 4.8).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.daylight_locus_function(0.3127).round(5))
    0.32911
    """
    return _core.daylight_locus_y(as_float64(x_D, "x_D"))
