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
    "UV_TO_CCT_METHODS",
    "CCT_TO_UV_METHODS",
    "XY_TO_CCT_METHODS",
    "CCT_TO_XY_METHODS",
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
    "xy_to_CCT_McCamy1992",
    "CCT_to_xy_McCamy1992",
    "xy_to_CCT_Hernandez1999",
    "CCT_to_xy_Hernandez1999",
    "CCT_to_xy_Kang2002",
    "xy_to_CCT_Kang2002",
    "CCT_to_uv_Krystek1985",
    "uv_to_CCT_Krystek1985",
    "CCT_to_xy_CIE_D",
    "xy_to_CCT_CIE_D",
    "uv_to_CCT_Ohno2013",
    "XYZ_to_CCT_Ohno2013",
    "CCT_to_uv_Ohno2013",
    "CCT_to_XYZ_Ohno2013",
    "uv_to_CCT_Robertson1968",
    "CCT_to_uv_Robertson1968",
    "uv_to_CCT_Planck1900",
    "CCT_to_uv_Planck1900",
]

CCT_METHODS: tuple[str, ...] = tuple(_core.cct_method_names())
"""The `method=` names of the CCT functions."""

UV_TO_CCT_METHODS: tuple[str, ...] = CCT_METHODS
"""colour-science's `UV_TO_CCT_METHODS`: every method works in every direction in chromata
(each converts between uv and xy as needed), so all four lists are `CCT_METHODS`; colour's
spellings ("Planck 1900", "CIE Illuminant D Series", "daylight", …) are taken too."""
CCT_TO_UV_METHODS: tuple[str, ...] = CCT_METHODS
"""colour-science's `CCT_TO_UV_METHODS` (`CCT_METHODS`)."""
XY_TO_CCT_METHODS: tuple[str, ...] = CCT_METHODS
"""colour-science's `XY_TO_CCT_METHODS` (`CCT_METHODS`)."""
CCT_TO_XY_METHODS: tuple[str, ...] = CCT_METHODS
"""colour-science's `CCT_TO_XY_METHODS` (`CCT_METHODS`)."""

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


# --- colour-science's per-method names -------------------------------------------------------------
#
# colour.temperature's functions named after one method, with its signatures and return shapes
# (CCT alone where colour returns CCT alone, [CCT, Duv] where it returns both) and its default
# locus grid (CIE 1931 2°, 1 nm over 360–780 nm), each a call of the dispatchers above. Where colour
# runs an optimiser (`optimisation_kwargs`), chromata inverts the formula exactly, so the
# argument has nothing to set: given, it is ignored with a ChromataWarning.

_COLOUR_SHAPE = (360.0, 780.0, 1.0)  # colour-science's SPECTRAL_SHAPE_DEFAULT


def _no_optimiser(optimisation_kwargs: Any, name: str) -> None:
    if optimisation_kwargs is not None:
        warnings.warn(
            f"{name}: optimisation_kwargs ignored (chromata inverts the formula exactly, with no optimiser)",
            ChromataWarning,
            stacklevel=3,
        )


def _colour_cmfs(cmfs: Any) -> tuple[str, tuple[float, float, float]]:
    """colour's `cmfs=` (None, an observer name, or one of its standard observers' tables) as
    chromata's observer name and summation grid."""
    if cmfs is None:
        return "CIE 1931 2", _COLOUR_SHAPE
    if isinstance(cmfs, str):
        return _core.canonical_observer(cmfs), _COLOUR_SHAPE
    name, shape = getattr(cmfs, "name", None), getattr(cmfs, "shape", None)
    if isinstance(name, str) and shape is not None:
        try:
            observer = _core.canonical_observer(name)
        except ValueError:
            raise ValueError(f"cmfs {name!r}: chromata's loci are for the CIE standard observers; pass one of them") from None
        return observer, (float(shape.start), float(shape.end), float(shape.interval))
    raise TypeError(f"cmfs must be None, an observer name or a colour-science standard observer, got {type(cmfs).__name__}")


def _CCT_alone(CCT: ArrayLike) -> NDArray[np.float64]:
    t = as_float64(CCT, "CCT")
    return np.stack([t, np.zeros_like(t)], axis=-1)


def xy_to_CCT_McCamy1992(xy: ArrayLike) -> NDArray[np.float64]:
    """CCT of xy by McCamy (1992)'s cubic (colour-science's name): `xy_to_CCT(xy, "McCamy 1992")[..., 0]`.

    Examples
    --------
    >>> import chromata
    >>> float(chromata.xy_to_CCT_McCamy1992([0.3127, 0.3290]).round(2))
    6505.08
    """
    return _core.cct_formula(as_float64(xy, "xy"), "McCamy 1992")[()]


def CCT_to_xy_McCamy1992(CCT: ArrayLike, optimisation_kwargs: Any = None) -> NDArray[np.float64]:
    """xy on the Planckian locus (Duv 0) whose McCamy 1992 CCT is `CCT` (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> chromata.CCT_to_xy_McCamy1992(6500).round(5).tolist()
    [0.31352, 0.32362]
    """
    _no_optimiser(optimisation_kwargs, "CCT_to_xy_McCamy1992")
    return CCT_to_xy(_CCT_alone(CCT), "McCamy 1992")


def xy_to_CCT_Hernandez1999(xy: ArrayLike) -> NDArray[np.float64]:
    """CCT of xy by Hernández-Andrés et al. (1999) (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.xy_to_CCT_Hernandez1999([0.3127, 0.3290]).round(2))
    6500.74
    """
    return _core.cct_formula(as_float64(xy, "xy"), "Hernandez 1999")[()]


def CCT_to_xy_Hernandez1999(CCT: ArrayLike, optimisation_kwargs: Any = None) -> NDArray[np.float64]:
    """xy on the Planckian locus (Duv 0) whose Hernández-Andrés 1999 CCT is `CCT` (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> chromata.CCT_to_xy_Hernandez1999(6500).round(5).tolist()
    [0.31354, 0.32364]
    """
    _no_optimiser(optimisation_kwargs, "CCT_to_xy_Hernandez1999")
    return CCT_to_xy(_CCT_alone(CCT), "Hernandez 1999")


def CCT_to_xy_Kang2002(CCT: ArrayLike) -> NDArray[np.float64]:
    """xy of Kang et al. (2002)'s cubic splines, 1667–25000 K (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> chromata.CCT_to_xy_Kang2002(6500).round(5).tolist()
    [0.31349, 0.32366]
    """
    return _core.cct_formula(as_float64(CCT, "CCT"), "Kang 2002")


def xy_to_CCT_Kang2002(xy: ArrayLike, optimisation_kwargs: Any = None) -> NDArray[np.float64]:
    """CCT of the nearest point (in xy) of Kang 2002's curve (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.xy_to_CCT_Kang2002([0.3135, 0.3237]).round(1))
    6498.6
    """
    _no_optimiser(optimisation_kwargs, "xy_to_CCT_Kang2002")
    return xy_to_CCT(xy, "Kang 2002")[..., 0]


def CCT_to_uv_Krystek1985(CCT: ArrayLike) -> NDArray[np.float64]:
    """uv of Krystek (1985)'s rational approximation of the Planckian locus, 1000–15000 K
    (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> chromata.CCT_to_uv_Krystek1985(6500).round(5).tolist()
    [0.20049, 0.31032]
    """
    return _core.cct_formula(as_float64(CCT, "CCT"), "Krystek 1985")


def uv_to_CCT_Krystek1985(uv: ArrayLike, optimisation_kwargs: Any = None) -> NDArray[np.float64]:
    """CCT of the nearest point (in uv) of Krystek 1985's curve (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.uv_to_CCT_Krystek1985([0.1978, 0.3122]).round(1))
    6510.2
    """
    _no_optimiser(optimisation_kwargs, "uv_to_CCT_Krystek1985")
    return uv_to_CCT(uv, "Krystek 1985")[..., 0]


def CCT_to_xy_CIE_D(CCT: ArrayLike) -> NDArray[np.float64]:
    """xy of the CIE daylight locus at CCT, 4000–25000 K (CIE 015:2018 §3.1.3; colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> chromata.CCT_to_xy_CIE_D(6504).round(5).tolist()
    [0.31271, 0.32912]
    """
    return _core.cct_formula(as_float64(CCT, "CCT"), "CIE D")


def xy_to_CCT_CIE_D(xy: ArrayLike, optimisation_kwargs: Any = None) -> NDArray[np.float64]:
    """CCT of the nearest point of the CIE daylight locus (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.xy_to_CCT_CIE_D([0.31271, 0.32902]).round(0))
    6507.0
    """
    _no_optimiser(optimisation_kwargs, "xy_to_CCT_CIE_D")
    return _core.cct_formula(as_float64(xy, "xy"), "CIE D xy")[()]


def _ohno(start: float | None, end: float | None, spacing: float | None) -> dict[str, float]:
    # colour-science's default table spacing (CCT_DEFAULT_SPACING_OHNO2013), 0.1 %: ten times
    # finer than the paper's 1 % table, which `uv_to_CCT(uv, "Ohno 2013")` keeps.
    given = {"start": start, "end": end, "spacing": 1.001 if spacing is None else spacing}
    return {k: float(v) for k, v in given.items() if v is not None}


def uv_to_CCT_Ohno2013(
    uv: ArrayLike, cmfs: Any = None, start: float | None = None, end: float | None = None, spacing: float | None = None
) -> NDArray[np.float64]:
    """[CCT, Duv] of uv by Ohno (2013) (colour-science's name and defaults: CIE 1931 2° on 1 nm
    over 360–780 nm; `start`, `end`, `spacing` of the Planckian table, default 1000 K, 100000 K
    and 1.001). colour-science builds its table with a spacing that narrows towards 100000 K;
    chromata's keeps the spacing: the two agree to 1.1e-5 relative (0.3 K at 30000 K), each within
    1e-5 of the exact CCT (docs/accuracy.md).

    Examples
    --------
    >>> import chromata
    >>> chromata.uv_to_CCT_Ohno2013([0.1978, 0.3122]).round(4).tolist()
    [6507.4754, 0.0032]
    """
    observer, shape = _colour_cmfs(cmfs)
    return uv_to_CCT(uv, "Ohno 2013", observer, shape, **_ohno(start, end, spacing))


def XYZ_to_CCT_Ohno2013(
    XYZ: ArrayLike, cmfs: Any = None, start: float | None = None, end: float | None = None, spacing: float | None = None
) -> NDArray[np.float64]:
    """[CCT, Duv] of XYZ by Ohno (2013) (colour-science's name); see `uv_to_CCT_Ohno2013`.

    Examples
    --------
    >>> import chromata
    >>> chromata.XYZ_to_CCT_Ohno2013([0.95047, 1.0, 1.08883]).round(4).tolist()
    [6502.6992, 0.0032]
    """
    observer, shape = _colour_cmfs(cmfs)
    return XYZ_to_CCT(XYZ, "Ohno 2013", observer, shape, **_ohno(start, end, spacing))


def CCT_to_uv_Ohno2013(CCT_D_uv: ArrayLike, cmfs: Any = None) -> NDArray[np.float64]:
    """uv of [CCT, Duv] on the exact locus and its normal (colour-science's name and locus grid).

    Examples
    --------
    >>> import chromata
    >>> chromata.CCT_to_uv_Ohno2013([6507.47, 0.0032]).round(5).tolist()
    [0.19782, 0.31219]
    """
    observer, shape = _colour_cmfs(cmfs)
    return CCT_to_uv(CCT_D_uv, "Ohno 2013", observer, shape)


def CCT_to_XYZ_Ohno2013(CCT_D_uv: ArrayLike, cmfs: Any = None) -> NDArray[np.float64]:
    """XYZ (Y = 1) of [CCT, Duv]; see `CCT_to_uv_Ohno2013` (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> chromata.CCT_to_XYZ_Ohno2013([6507.47, 0.0032]).round(5).tolist()
    [0.95048, 1.0, 1.0896]
    """
    from .colorimetry import xy_to_XYZ

    return xy_to_XYZ(uv_to_xy(CCT_to_uv_Ohno2013(CCT_D_uv, cmfs)))


def uv_to_CCT_Robertson1968(uv: ArrayLike) -> NDArray[np.float64]:
    """[CCT, Duv] of uv by Robertson (1968)'s isotemperature lines (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> chromata.uv_to_CCT_Robertson1968([0.1978, 0.3122]).round(4).tolist()
    [6506.8782, 0.0033]
    """
    return uv_to_CCT(uv, "Robertson 1968", shape=_COLOUR_SHAPE)


def CCT_to_uv_Robertson1968(CCT_D_uv: ArrayLike) -> NDArray[np.float64]:
    """uv of [CCT, Duv] by Robertson (1968) (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> chromata.CCT_to_uv_Robertson1968([6500.0, 0.0083]).round(5).tolist()
    [0.19377, 0.3152]
    """
    return CCT_to_uv(CCT_D_uv, "Robertson 1968", shape=_COLOUR_SHAPE)


def uv_to_CCT_Planck1900(uv: ArrayLike, cmfs: Any = None, optimisation_kwargs: Any = None) -> NDArray[np.float64]:
    """CCT of uv: the nearest point of the Planckian locus from Planck's law, which
    chromata's "exact" method finds (colour-science's name; it minimises numerically).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.uv_to_CCT_Planck1900([0.225109670227493, 0.334387366663923]).round(6))
    4000.0
    """
    _no_optimiser(optimisation_kwargs, "uv_to_CCT_Planck1900")
    observer, shape = _colour_cmfs(cmfs)
    return uv_to_CCT(uv, "exact", observer, shape)[..., 0]


def CCT_to_uv_Planck1900(CCT: ArrayLike, cmfs: Any = None) -> NDArray[np.float64]:
    """uv of a black body at CCT (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> chromata.CCT_to_uv_Planck1900(4000).round(6).tolist()
    [0.22511, 0.334387]
    """
    observer, shape = _colour_cmfs(cmfs)
    return CCT_to_uv(_CCT_alone(CCT), "exact", observer, shape)
