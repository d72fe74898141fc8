"""Chromatic adaptation: von Kries-type transforms M = M_cat⁻¹ · diag(ρD/ρS, γD/γS, βD/βS) · M_cat,
incomplete adaptation, the two-step CAT16 (Zhai & Luo 2018), the non-linear Bradford transform
(Lam 1985), and their evaluation on Breneman's (1987) corresponding colours.

Transforms (`CHROMATIC_ADAPTATION_TRANSFORMS`, names case/punctuation-insensitive):
"XYZ Scaling"; "von Kries" (Hunt–Pointer–Estévez, equal-energy normalised, the classic
derivation — colour-science's "Von Kries" is the D65-normalised HPE); "Bradford" (Lam 1985);
"Sharp" (Süsstrunk et al. 2000); "CMCCAT97" (the linear part of CMCCAT97 = the Bradford matrix,
Luo & Hunt 1998 — colour-science's CMCCAT97 matrix is its transpose); "CMCCAT2000" (Li et al.
2002); "CAT02" (CIE 159:2004); "CAT02 Brill 2008"; "CAT16" (Li et al. 2017); "Bianco 2010",
"Bianco PC 2010" (Bianco & Schettini 2010); "Fairchild" (Fairchild's YSh matrix); "CAT16
two-step" (Zhai & Luo 2018, through the equal-energy white, `degree=(D_source, D_target)`); "Bradford non-linear" (Lam 1985 with the blue
exponent; not a matrix). A 3×3 cone matrix can be passed instead of a name.

Incomplete adaptation: the gains are D·ρD/ρS + (1 − D)·Y_D/Y_S, so D = 1 is full von Kries and
D = 0 only rescales luminance; `degree_of_adaptation(F, L_A)` gives CIECAM02/CAM16's D.

The models beyond a matrix, with colour-science's names and arguments (XYZ on chromata's 0–1
scale, as colour's `chromatic_adaptation` takes them; luminances in cd/m², illuminances in lx):
`chromatic_adaptation_CIE1994` (CIE 109-1994), `chromatic_adaptation_Fairchild1990`
(Fairchild 1991 — the degrees of adaptation from the adapting white, as the paper; colour
computes them from the sample), `chromatic_adaptation_vK20` (Fairchild 2020),
`chromatic_adaptation_Zhai2018` (any transform, any baseline white),
`chromatic_adaptation_CMCCAT2000` (with its viewing-condition degree) and
`chromatic_adaptation_Li2025`. Every argument broadcasts against the others.
"""

from __future__ import annotations

import functools
import json
import pathlib
from typing import Any, NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _core
from ._util import _pipeline, as_float64
from .colorimetry import XYZ_to_upvp, upvp_to_xy, white_point, xyY_to_XYZ

__all__ = [
    "CHROMATIC_ADAPTATION_TRANSFORMS",
    "matrix_chromatic_adaptation",
    "chromatic_adaptation",
    "degree_of_adaptation",
    "evaluate_cat",
    "COLOUR_ADAPTATION_METHODS",
    "VK20_CONDITIONS",
    "CONDITIONS_DEGREE_OF_ADAPTATION_VK20",
    "CAT_CAT16_INVERSE",
    "chromatic_adaptation_CIE1994",
    "chromatic_adaptation_Fairchild1990",
    "chromatic_adaptation_vK20",
    "matrix_chromatic_adaptation_vk20",
    "chromatic_adaptation_Zhai2018",
    "chromatic_adaptation_CMCCAT2000",
    "chromatic_adaptation_Li2025",
    "CHROMATIC_ADAPTATION_METHODS",
    "CAT_XYZ_SCALING",
    "CAT_VON_KRIES",
    "CAT_BRADFORD",
    "CAT_SHARP",
    "CAT_FAIRCHILD",
    "CAT_CMCCAT97",
    "CAT_CMCCAT2000",
    "CAT_CAT02",
    "CAT_CAT02_BRILL2008",
    "CAT_CAT16",
    "CAT_BIANCO2010",
    "CAT_PC_BIANCO2010",
    "matrix_chromatic_adaptation_VonKries",
    "chromatic_adaptation_VonKries",
    "InductionFactors_CMCCAT2000",
    "VIEWING_CONDITIONS_CMCCAT2000",
    "chromatic_adaptation_forward_CMCCAT2000",
    "chromatic_adaptation_inverse_CMCCAT2000",
]

CHROMATIC_ADAPTATION_TRANSFORMS: tuple[str, ...] = tuple(_core.cat_names())


def _white(w: Any, which: str) -> list[float]:
    if isinstance(w, str):
        w = white_point(w)
    a = as_float64(w, f"{which} white")
    if a.shape == (2,):
        if a[1] == 0:
            raise ValueError(f"the {which} white xy must have y ≠ 0")
        a = np.array([a[0] / a[1], 1.0, (1 - a[0] - a[1]) / a[1]])
    if a.shape != (3,):
        raise ValueError(f"the {which} white must be xy (2,), XYZ (3,) or an illuminant name, got shape {a.shape}")
    return [float(v) for v in a]


def _transform(transform: Any) -> Any:
    if isinstance(transform, str):
        return transform
    m = as_float64(transform, "transform")
    if m.shape != (3, 3):
        raise ValueError(f"transform must be a name or a 3×3 matrix, got shape {m.shape}")
    return m.tolist()


def _degrees(degree: Any) -> tuple[float, float]:
    d = as_float64(degree, "degree").ravel()
    if d.size == 1:
        return float(d[0]), float(d[0])
    if d.size == 2:
        return float(d[0]), float(d[1])
    raise ValueError(f"degree must be a number or (D_source, D_target), got {degree!r}")


def _is_linear(transform: Any) -> bool:
    return bool(_core.cat_is_linear(_transform(transform)))


def matrix_chromatic_adaptation(
    source_white: ArrayLike | str, target_white: ArrayLike | str, transform: Any = "Bradford", degree: Any = 1.0
) -> NDArray[np.float64]:
    """The 3×3 XYZ → XYZ adaptation matrix from `source_white` to `target_white` (each xy (2,),
    taken with Y = 1, XYZ (3,), or an illuminant name), M = M_cat⁻¹·diag(gains)·M_cat.

    Examples
    --------
    >>> import chromata
    >>> m = chromata.matrix_chromatic_adaptation('D65', 'D50', 'Bradford')
    >>> m.round(4).tolist()  # Lindbloom's D65 → D50 Bradford matrix
    [[1.0478, 0.0229, -0.0501], [0.0296, 0.9905, -0.0171], [-0.0092, 0.015, 0.7521]]
    """
    return np.array(
        _core.matrix_chromatic_adaptation(
            _white(source_white, "source"), _white(target_white, "target"), _transform(transform), _degrees(degree)
        )
    )


COLOUR_ADAPTATION_METHODS: tuple[str, ...] = (
    "Von Kries", "CIE 1994", "CMCCAT2000", "Fairchild 1990", "Fairchild 2020", "vK20", "Li 2025", "Zhai 2018"
)
"""colour-science's `chromatic_adaptation` methods, all accepted by `chromatic_adaptation(method=...)`."""

VK20_CONDITIONS: dict[str, tuple[float, float, float]] = {name: (d[0], d[1], d[2]) for name, d in _core.vk20_conditions()}
"""Fairchild 2020's degree-of-adaptation coefficients (D_n, D_r, D_p) by condition."""

CONDITIONS_DEGREE_OF_ADAPTATION_VK20: dict[str, tuple[float, float, float]] = VK20_CONDITIONS
"""colour-science's name for `VK20_CONDITIONS` (its entries are (D_n, D_r, D_p) named tuples;
these are plain tuples in the same order)."""

VK20_BASELINE = (0.97941176, 1.0, 1.73235294)
"""vK20's baseline white XYZ_r (Fairchild 2020)."""

CMCCAT2000_SURROUNDS: dict[str, float] = {"Average": 1.0, "Dim": 0.8, "Dark": 0.8}


def _stack(*parts: tuple[Any, int, str]) -> NDArray[np.float64]:
    """Broadcasts each argument (with its last-axis width k; k = 0 for scalars) against the
    others and stacks them into rows `(..., Σk)` for the core."""
    arrays = []
    for value, k, name in parts:
        a = as_float64(value, name)
        if k:
            if a.shape[-1:] != (k,):
                raise ValueError(f"{name} must have shape (..., {k}), got {a.shape}")
        else:
            a = a[..., None]
        arrays.append(a)
    try:
        lead = np.broadcast_shapes(*(a.shape[:-1] for a in arrays))
    except ValueError:
        raise ValueError("the arguments do not broadcast: " + ", ".join(f"{n} {a.shape}" for (_, _, n), a in zip(parts, arrays))) from None
    return np.concatenate([np.broadcast_to(a, lead + a.shape[-1:]) for a in arrays], axis=-1)


def _linear_model(model: str, XYZ: ArrayLike, name: str, params: list[tuple[Any, int, str]], **core_kw: Any) -> NDArray[np.float64]:
    """A model that is linear in XYZ for fixed whites and parameters (all but CIE 1994): with
    one white/parameter set it is one 3×3 matrix, built by applying the model to the basis and
    then applied to every colour by the matrix kernel; per-colour parameters run row by row."""
    if all(as_float64(v, n).ndim == (1 if k else 0) for v, k, n in params):
        basis = _core.adaptation_model(model, _stack((np.eye(3), 3, name), *params), **core_kw)
        if not np.isfinite(basis).all():
            shown = ", ".join(f"{n}={np.asarray(v).tolist()}" for v, _, n in params)
            raise ValueError(f"{model}: these whites and parameters give no finite adaptation ({shown})")
        a = as_float64(XYZ, name)
        if a.shape[-1:] != (3,):
            raise ValueError(f"{name} must have shape (..., 3), got {a.shape}")
        m = tuple(map(tuple, basis.T))
        return np.asarray(_pipeline("linear", m, "linear", None, None).apply(a))
    return _core.adaptation_model(model, _stack((XYZ, 3, name), *params), **core_kw)


def chromatic_adaptation_CIE1994(
    XYZ_1: ArrayLike, xy_o1: ArrayLike, xy_o2: ArrayLike, Y_o: ArrayLike, E_o1: ArrayLike, E_o2: ArrayLike, n: ArrayLike = 1
) -> NDArray[np.float64]:
    """CIE 109-1994's chromatic adaptation: XYZ_1 (0–1) seen on a background of luminance factor
    `Y_o` (0.18–1) under a field of chromaticity `xy_o1` and illuminance `E_o1` (lx) → the
    corresponding colour under `xy_o2`, `E_o2`; `n` is the noise term. colour-science's own
    function takes XYZ_1 and Y_o on 0–100 (its `chromatic_adaptation` dispatcher takes 0–1).

    Examples
    --------
    >>> import chromata
    >>> # colour-science's test vector (its 0–100 values ÷ 100): 0.24033795, 0.21156212, 0.17643012
    >>> chromata.chromatic_adaptation_CIE1994([0.2800, 0.2126, 0.0527], [0.4476, 0.4074], [0.3127, 0.3290], 0.20, 1000, 1000).round(8).tolist()
    [0.24033795, 0.21156212, 0.17643012]
    """
    fields = [(xy_o1, 2, "xy_o1"), (xy_o2, 2, "xy_o2"), (Y_o, 0, "Y_o"), (E_o1, 0, "E_o1"), (E_o2, 0, "E_o2"), (n, 0, "n")]
    single = [as_float64(v, name) for v, _, name in fields]
    a = as_float64(XYZ_1, "XYZ_1")
    if a.ndim >= 1 and a.shape[-1] == 3 and all(f.shape == ((k,) if k else ()) for f, (_, k, _) in zip(single, fields)):
        # One pair of fields for every colour: the model is built once (no per-colour stacking).
        return _core.cie1994(a, [float(v) for f in single for v in np.ravel(f)])
    rows = _stack((XYZ_1, 3, "XYZ_1"), *fields)
    return _core.adaptation_model("CIE 1994", rows)


def chromatic_adaptation_Fairchild1990(
    XYZ_1: ArrayLike, XYZ_n: ArrayLike, XYZ_r: ArrayLike, Y_n: ArrayLike, discount_illuminant: bool = False
) -> NDArray[np.float64]:
    """Fairchild 1990 (Fairchild 1991, Color Res. Appl. 16(4)): XYZ_1 under the adapting white
    `XYZ_n` of luminance `Y_n` (cd/m²) → its corresponding colour under `XYZ_r`, with incomplete
    adaptation (complete with `discount_illuminant=True`).

    The degrees of adaptation p_L, p_M, p_S are computed from each field's white, as the paper
    and Fairchild's *Color Appearance Models* give them (the model is then one 3×3 matrix).
    colour-science 0.4.7 computes them from the sample's cone responses instead; its test value
    (23.3252634, 23.3245581, 76.1159375) for the example below becomes (22.38, 24.77, 60.12)
    here (docs/accuracy.md). Its C matrices cancel, as in colour, since one Y_n serves both fields.

    Examples
    --------
    >>> import chromata
    >>> XYZ_1, XYZ_n, XYZ_r = [0.1953, 0.2307, 0.2497], [1.1115, 1.0, 0.3520], [0.9481, 1.0, 1.0730]
    >>> chromata.chromatic_adaptation_Fairchild1990(XYZ_1, XYZ_n, XYZ_r, 200).round(4).tolist()
    [0.2238, 0.2477, 0.6012]
    >>> chromata.chromatic_adaptation_Fairchild1990(XYZ_n, XYZ_n, XYZ_r, 200, discount_illuminant=True).round(6).tolist()  # complete
    [0.9481, 1.0, 1.073]
    """
    params = [(XYZ_n, 3, "XYZ_n"), (XYZ_r, 3, "XYZ_r"), (Y_n, 0, "Y_n")]
    return _linear_model("Fairchild 1990", XYZ_1, "XYZ_1", params, flag=bool(discount_illuminant))


def _vk20_coefficients(coefficients: Any) -> tuple[float, float, float]:
    if isinstance(coefficients, str):
        from ._util import resolve_name

        return VK20_CONDITIONS[resolve_name(coefficients, tuple(VK20_CONDITIONS), "vK20 condition")]
    # colour's Coefficients_DegreeOfAdaptation_vK20 carries them in `.values`.
    values = getattr(coefficients, "values", coefficients)
    d = [float(v) for v in (values() if callable(values) else values)]
    if len(d) != 3:
        raise ValueError(f"vK20 coefficients are (D_n, D_r, D_p), got {coefficients!r}")
    return d[0], d[1], d[2]


def matrix_chromatic_adaptation_vk20(
    XYZ_p: ArrayLike, XYZ_n: ArrayLike, XYZ_r: ArrayLike | None = None, transform: Any = "CAT02", coefficients: Any = "Fairchild"
) -> NDArray[np.float64]:
    """The vK20 adaptation matrix (Fairchild 2020): M⁻¹ diag(1 / (D_n LMS_n + D_r LMS_r + D_p LMS_p)) M
    for the previous white `XYZ_p`, the current one `XYZ_n` and the baseline `XYZ_r` (default
    `VK20_BASELINE`); `coefficients` a `VK20_CONDITIONS` name or (D_n, D_r, D_p).

    Examples
    --------
    >>> import chromata
    >>> m = chromata.matrix_chromatic_adaptation_vk20([0.9504, 1.0, 1.0888], [0.9642, 1.0, 0.8251])
    >>> m.shape
    (3, 3)
    """
    XYZ_r = VK20_BASELINE if XYZ_r is None else XYZ_r
    eye = np.eye(3)
    cols = [
        chromatic_adaptation_vK20(eye[k], XYZ_p, XYZ_n, XYZ_r, transform, coefficients) for k in range(3)
    ]
    return np.stack(cols, axis=-1)


def chromatic_adaptation_vK20(
    XYZ: ArrayLike, XYZ_p: ArrayLike, XYZ_n: ArrayLike, XYZ_r: ArrayLike | None = None, transform: Any = "CAT02", coefficients: Any = "Fairchild"
) -> NDArray[np.float64]:
    """XYZ adapted by vK20 (Fairchild 2020), see `matrix_chromatic_adaptation_vk20`.

    Examples
    --------
    >>> import chromata
    >>> # colour-science gives 0.21468842, 0.12456164, 0.04662558
    >>> chromata.chromatic_adaptation_vK20([0.20654008, 0.12197225, 0.05136952], [0.95045593, 1.0, 1.08905775], [0.96429568, 1.0, 0.82510460]).round(8).tolist()
    [0.21468842, 0.12456164, 0.04662558]
    """
    XYZ_r = VK20_BASELINE if XYZ_r is None else XYZ_r
    params = [(XYZ_p, 3, "XYZ_p"), (XYZ_n, 3, "XYZ_n"), (XYZ_r, 3, "XYZ_r")]
    return _linear_model("vK20", XYZ, "XYZ", params, transform=_transform(transform), coefficients=_vk20_coefficients(coefficients))


def chromatic_adaptation_Zhai2018(
    XYZ_b: ArrayLike,
    XYZ_wb: ArrayLike,
    XYZ_wd: ArrayLike,
    D_b: ArrayLike = 1,
    D_d: ArrayLike = 1,
    XYZ_wo: ArrayLike | None = None,
    transform: Any = "CAT02",
) -> NDArray[np.float64]:
    """Zhai & Luo 2018's two-step adaptation: XYZ_b under `XYZ_wb` (degree `D_b`) → under `XYZ_wd`
    (degree `D_d`) through the baseline white `XYZ_wo` (default equal energy), in the cone space
    of any linear `transform` (their paper: CAT02 or CAT16).

    Examples
    --------
    >>> import chromata
    >>> # colour-science (its 0–100 values ÷ 100): 0.38774457, 0.35521968, 0.16926978
    >>> chromata.chromatic_adaptation_Zhai2018([0.4841, 0.3751, 0.0525], [1.0985, 1.0, 0.3558], [0.9504, 1.0, 1.0888]).round(8).tolist()
    [0.38774457, 0.35521968, 0.16926978]
    """
    XYZ_wo = (1.0, 1.0, 1.0) if XYZ_wo is None else XYZ_wo
    params = [(XYZ_wb, 3, "XYZ_wb"), (XYZ_wd, 3, "XYZ_wd"), (D_b, 0, "D_b"), (D_d, 0, "D_d"), (XYZ_wo, 3, "XYZ_wo")]
    return _linear_model("Zhai 2018", XYZ_b, "XYZ_b", params, transform=_transform(transform))


def chromatic_adaptation_CMCCAT2000(
    XYZ: ArrayLike,
    XYZ_w: ArrayLike,
    XYZ_wr: ArrayLike,
    L_A1: ArrayLike,
    L_A2: ArrayLike,
    surround: Any = "Average",
    direction: str = "Forward",
) -> NDArray[np.float64]:
    """CMCCAT2000 (Li, Luo, Rigg & Hunt 2002) with its viewing-condition degree of adaptation
    D = F (0.08 log10((L_A1 + L_A2)/2) + 0.76 − 0.45 (L_A1 − L_A2)/(L_A1 + L_A2)) in [0, 1];
    `surround`: "Average" (F = 1), "Dim", "Dark" (0.8), a number F, or colour's
    InductionFactors_CMCCAT2000; `direction` "Forward" (test → reference) or "Inverse".

    Examples
    --------
    >>> import chromata
    >>> # colour-science (its 0–100 values ÷ 100): 0.19526983, 0.2306834, 0.24971752
    >>> chromata.chromatic_adaptation_CMCCAT2000([0.2248, 0.2274, 0.0854], [1.1115, 1.0, 0.3520], [0.9481, 1.0, 1.0730], 200, 200).round(8).tolist()
    [0.19526983, 0.2306834, 0.24971752]
    """
    from ._util import resolve_name

    if isinstance(surround, str):
        F = CMCCAT2000_SURROUNDS[resolve_name(surround, tuple(CMCCAT2000_SURROUNDS), "CMCCAT2000 surround")]
    else:
        F = getattr(surround, "F", surround)
    inverse = resolve_name(direction, ("Forward", "Inverse"), "direction") == "Inverse"
    params = [(XYZ_w, 3, "XYZ_w"), (XYZ_wr, 3, "XYZ_wr"), (L_A1, 0, "L_A1"), (L_A2, 0, "L_A2"), (F, 0, "surround F")]
    return _linear_model("CMCCAT2000", XYZ, "XYZ", params, flag=inverse)


def chromatic_adaptation_Li2025(
    XYZ_s: ArrayLike, XYZ_ws: ArrayLike, XYZ_wd: ArrayLike, L_A: ArrayLike, F_surround: ArrayLike, discount_illuminant: bool = False
) -> NDArray[np.float64]:
    """Li et al. 2025: CAM16's one-step transform with luminance-ratio gains and D from the
    surround `F_surround` and adapting luminance `L_A` (cd/m²), or D = 1 when discounting.

    Examples
    --------
    >>> import chromata
    >>> # colour-science (its 0–100 values ÷ 100): 0.4041593, 0.37419126, 0.17976949
    >>> chromata.chromatic_adaptation_Li2025([0.4841, 0.3751, 0.0525], [1.0985, 1.0, 0.3558], [0.9504, 1.0, 1.0888], 318.31, 1.0).round(8).tolist()
    [0.4041593, 0.37419126, 0.17976949]
    """
    params = [(XYZ_ws, 3, "XYZ_ws"), (XYZ_wd, 3, "XYZ_wd"), (L_A, 0, "L_A"), (F_surround, 0, "F_surround")]
    return _linear_model("Li 2025", XYZ_s, "XYZ_s", params, flag=bool(discount_illuminant))


def chromatic_adaptation(
    XYZ: ArrayLike,
    source_white: ArrayLike | str,
    target_white: ArrayLike | str,
    transform: Any = None,
    degree: Any = 1.0,
    *,
    method: str | None = None,
    **kwargs: Any,
) -> NDArray[np.float64]:
    """XYZ `(..., 3)` seen under `source_white`, adapted to `target_white` (see
    `matrix_chromatic_adaptation`; "Bradford non-linear" is applied colour by colour).
    `transform` defaults to Bradford.

    colour-science's keywords work too: ``method="Von Kries"`` with ``transform=`` (default
    then CAT02, as in colour), and its other methods with their keywords as colour maps them:
    "CIE 1994" (`Y_o`, `E_o1`, `E_o2`, `n`; the whites' xy), "Fairchild 1990" (`Y_n`,
    `discount_illuminant`), "CMCCAT2000" (`L_A1`, `L_A2`, `surround`, `direction`), "Li 2025"
    (`L_A`, `F_surround`, `discount_illuminant`), "Zhai 2018" (`D_b`, `D_d`, `XYZ_wo`,
    `transform`), "vK20"/"Fairchild 2020" (source white = the previous, target = the current;
    `XYZ_r`, `transform`, `coefficients`).

    Examples
    --------
    >>> import numpy as np
    >>> import chromata
    >>> XYZ = [0.20654008, 0.12197225, 0.05136952]  # colour-science's own test colour
    >>> np.round(chromata.chromatic_adaptation(XYZ, [0.95045593, 1.0, 1.08905775], [0.96429568, 1.0, 0.82510460], method="Von Kries"), 8).tolist()
    [0.21638819, 0.1257, 0.03847494]
    """
    if method is not None:
        from ._util import resolve_name

        method = resolve_name(method, COLOUR_ADAPTATION_METHODS, "chromatic adaptation method")
        if method != "Von Kries":
            return _colour_method(method, XYZ, source_white, target_white, transform, kwargs)
        transform = "CAT02" if transform is None else transform
    if kwargs:
        raise TypeError(f"chromatic_adaptation got unexpected keyword arguments {sorted(kwargs)} (they belong to method=...)")
    transform = "Bradford" if transform is None else transform
    a = as_float64(XYZ, "XYZ")
    if a.shape[-1:] != (3,):
        raise ValueError(f"XYZ must have shape (..., 3), got {a.shape}")
    src, dst = _white(source_white, "source"), _white(target_white, "target")
    if not _is_linear(transform):
        d = _degrees(degree)[0]
        if not 0 <= d <= 1:
            raise ValueError(f"the degree of adaptation must be in [0, 1], got {d}")
        return np.asarray(_core.bradford_non_linear(a, src, dst, d))
    m = _core.matrix_chromatic_adaptation(src, dst, _transform(transform), _degrees(degree))
    return np.asarray(_pipeline("linear", tuple(map(tuple, m)), "linear", None, None).apply(a))


def _colour_method(method: str, XYZ: ArrayLike, source: Any, target: Any, transform: Any, kwargs: dict[str, Any]) -> NDArray[np.float64]:
    """colour-science's `chromatic_adaptation(XYZ, XYZ_w, XYZ_wr, method, **kwargs)` mapping."""
    w = as_float64(source, "source white") if not isinstance(source, str) else np.array(_white(source, "source"))
    wr = as_float64(target, "target white") if not isinstance(target, str) else np.array(_white(target, "target"))
    try:
        if method == "CIE 1994":
            from .colorimetry import XYZ_to_xy

            return chromatic_adaptation_CIE1994(XYZ, XYZ_to_xy(w), XYZ_to_xy(wr), **kwargs)
        if method == "Fairchild 1990":
            return chromatic_adaptation_Fairchild1990(XYZ, w, wr, **kwargs)
        if method == "CMCCAT2000":
            return chromatic_adaptation_CMCCAT2000(XYZ, w, wr, **kwargs)
        if method == "Li 2025":
            return chromatic_adaptation_Li2025(XYZ, w, wr, **kwargs)
        if method == "Zhai 2018":
            return chromatic_adaptation_Zhai2018(XYZ, w, wr, transform="CAT02" if transform is None else transform, **kwargs)
        return chromatic_adaptation_vK20(XYZ, w, wr, transform="CAT02" if transform is None else transform, **kwargs)
    except TypeError as e:
        raise TypeError(f"chromatic_adaptation(method={method!r}): {e}") from None


# --- colour-science's per-method names and constants -----------------------------------------------

CHROMATIC_ADAPTATION_METHODS = COLOUR_ADAPTATION_METHODS
"""colour-science's name for the `chromatic_adaptation(method=...)` names."""


def _cat_matrix(name: str) -> NDArray[np.float64]:
    m = np.array(_core.cat_matrix(name))
    m.setflags(write=False)
    return m


CAT_XYZ_SCALING = _cat_matrix("XYZ Scaling")
"""XYZ scaling's cone matrix (the identity)."""
CAT_VON_KRIES = _cat_matrix("von Kries")
"""Hunt–Pointer–Estévez, equal-energy normalised (colour-science's is D65-normalised; the guide's table)."""
CAT_BRADFORD = _cat_matrix("Bradford")
"""Bradford (Lam 1985)."""
CAT_SHARP = _cat_matrix("Sharp")
"""Sharp (Süsstrunk, Holm & Finlayson 2000)."""
CAT_FAIRCHILD = _cat_matrix("Fairchild")
"""Fairchild's YSh cone matrix."""
CAT_CMCCAT97 = _cat_matrix("CMCCAT97")
"""CMCCAT97's linear part, Bradford's matrix as Luo & Hunt (1998) give it (colour-science's is its transpose)."""
CAT_CMCCAT2000 = _cat_matrix("CMCCAT2000")
"""CMCCAT2000 (Li, Luo, Rigg & Hunt 2002)."""
CAT_CAT02 = _cat_matrix("CAT02")
"""CAT02 (CIE 159:2004)."""
CAT_CAT02_BRILL2008 = _cat_matrix("CAT02 Brill 2008")
"""CAT02 with Brill & Süsstrunk's 2008 third row."""
CAT_CAT16 = _cat_matrix("CAT16")
CAT_CAT16_INVERSE = np.linalg.inv(CAT_CAT16)
"""colour-science's `CAT_CAT16_INVERSE`: the inverse of the CAT16 matrix."""
"""CAT16 (Li et al. 2017)."""
CAT_BIANCO2010 = _cat_matrix("Bianco 2010")
"""Bianco & Schettini (2010)."""
CAT_PC_BIANCO2010 = _cat_matrix("Bianco PC 2010")
"""Bianco & Schettini (2010), the positivity-constrained matrix."""


def matrix_chromatic_adaptation_VonKries(XYZ_w: ArrayLike, XYZ_wr: ArrayLike, transform: Any = "CAT02") -> NDArray[np.float64]:
    """The full von Kries adaptation matrix from white `XYZ_w` to `XYZ_wr` (colour-science's
    name, arguments and CAT02 default): one (3, 3) matrix for one pair of whites, `(..., 3, 3)`
    for arrays of them (a pair with a zero or non-finite cone response gives NaN there; one such
    pair alone is a ValueError, as `matrix_chromatic_adaptation`).

    Examples
    --------
    >>> import chromata
    >>> m = chromata.matrix_chromatic_adaptation_VonKries([0.95045593, 1.0, 1.08905775], [0.96429568, 1.0, 0.82510460])
    >>> m.round(8).tolist()[0]  # colour-science's docstring: 1.0425738..., 0.0308910..., -0.0528125...
    [1.04257389, 0.03089108, -0.05281257]
    """
    w, wr = as_float64(XYZ_w, "XYZ_w"), as_float64(XYZ_wr, "XYZ_wr")
    if w.shape == (3,) and wr.shape == (3,):
        return matrix_chromatic_adaptation(w, wr, transform)
    for a, name in ((w, "XYZ_w"), (wr, "XYZ_wr")):
        if a.shape[-1:] != (3,):
            raise ValueError(f"{name} must have shape (..., 3), got {a.shape}")
    rows = _stack((np.eye(3), 3, "basis"), (w[..., None, :], 3, "XYZ_w"), (wr[..., None, :], 3, "XYZ_wr"))
    columns = _core.adaptation_model("Von Kries", rows, transform=_transform(transform), flag=False)
    return np.swapaxes(columns, -1, -2)


def chromatic_adaptation_VonKries(XYZ: ArrayLike, XYZ_w: ArrayLike, XYZ_wr: ArrayLike, transform: Any = "CAT02") -> NDArray[np.float64]:
    """XYZ `(..., 3)` adapted from white `XYZ_w` to `XYZ_wr` by the full von Kries transform
    (colour-science's name, arguments and CAT02 default); whites may be given per colour
    (broadcast against `XYZ`; a pair that cannot be adapted gives NaN for its colour).

    Examples
    --------
    >>> import chromata
    >>> XYZ = [0.20654008, 0.12197225, 0.05136952]  # colour-science's docstring
    >>> chromata.chromatic_adaptation_VonKries(XYZ, [0.95045593, 1.0, 1.08905775], [0.96429568, 1.0, 0.82510460]).round(8).tolist()
    [0.21638819, 0.1257, 0.03847494]
    """
    w, wr = as_float64(XYZ_w, "XYZ_w"), as_float64(XYZ_wr, "XYZ_wr")
    if w.shape == (3,) and wr.shape == (3,):
        return chromatic_adaptation(XYZ, w, wr, transform)
    return _core.adaptation_model("Von Kries", _stack((XYZ, 3, "XYZ"), (w, 3, "XYZ_w"), (wr, 3, "XYZ_wr")), transform=_transform(transform), flag=False)


class InductionFactors_CMCCAT2000(NamedTuple):
    """CMCCAT2000's surround induction factor F (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> chromata.VIEWING_CONDITIONS_CMCCAT2000["Dim"]
    InductionFactors_CMCCAT2000(F=0.8)
    """

    F: float


VIEWING_CONDITIONS_CMCCAT2000: dict[str, InductionFactors_CMCCAT2000] = {
    name: InductionFactors_CMCCAT2000(F) for name, F in CMCCAT2000_SURROUNDS.items()
}
"""CMCCAT2000's surrounds (Li et al. 2002): Average F = 1, Dim and Dark F = 0.8."""


def chromatic_adaptation_forward_CMCCAT2000(
    XYZ: ArrayLike, XYZ_w: ArrayLike, XYZ_wr: ArrayLike, L_A1: ArrayLike, L_A2: ArrayLike, surround: Any = VIEWING_CONDITIONS_CMCCAT2000["Average"]
) -> NDArray[np.float64]:
    """`chromatic_adaptation_CMCCAT2000(..., direction="Forward")` (colour-science's name; XYZ on
    chromata's 0–1 scale).

    Examples
    --------
    >>> import chromata
    >>> chromata.chromatic_adaptation_forward_CMCCAT2000([0.2248, 0.2274, 0.0854], [1.1115, 1.0, 0.3520], [0.9481, 1.0, 1.0730], 200, 200).round(8).tolist()
    [0.19526983, 0.2306834, 0.24971752]
    """
    return chromatic_adaptation_CMCCAT2000(XYZ, XYZ_w, XYZ_wr, L_A1, L_A2, surround, "Forward")


def chromatic_adaptation_inverse_CMCCAT2000(
    XYZ_c: ArrayLike, XYZ_w: ArrayLike, XYZ_wr: ArrayLike, L_A1: ArrayLike, L_A2: ArrayLike, surround: Any = VIEWING_CONDITIONS_CMCCAT2000["Average"]
) -> NDArray[np.float64]:
    """`chromatic_adaptation_CMCCAT2000(..., direction="Inverse")` (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> chromata.chromatic_adaptation_inverse_CMCCAT2000([0.19526983, 0.2306834, 0.24971752], [1.1115, 1.0, 0.3520], [0.9481, 1.0, 1.0730], 200, 200).round(6).tolist()
    [0.2248, 0.2274, 0.0854]
    """
    return chromatic_adaptation_CMCCAT2000(XYZ_c, XYZ_w, XYZ_wr, L_A1, L_A2, surround, "Inverse")


def degree_of_adaptation(F: ArrayLike, L_A: ArrayLike) -> NDArray[np.float64]:
    """CIECAM02 / CAM16: D = F·(1 − (1/3.6)·exp((−L_A − 42)/92)), for surround factor F (1.0
    average, 0.9 dim, 0.8 dark) and adapting luminance L_A in cd/m².

    Examples
    --------
    >>> import chromata
    >>> chromata.degree_of_adaptation([1.0, 0.8], [318.31, 20.0]).round(4).tolist()  # CIE 159: average and dark surrounds
    [0.9945, 0.6867]
    """
    f, la = np.broadcast_arrays(as_float64(F, "F"), as_float64(L_A, "L_A"))
    return np.asarray(_core.degree_of_adaptation(np.array(f, order="C"), np.array(la, order="C")))


@functools.lru_cache(maxsize=1)
def _breneman() -> dict[str, Any]:
    path = pathlib.Path(__file__).parent / "data" / "breneman1987.json"
    data: dict[str, Any] = json.loads(path.read_text())
    return data


def evaluate_cat(transform: Any = "Bradford", dataset: str = "Breneman 1987", degree: Any = 1.0) -> dict[str, Any]:
    """How well a transform predicts corresponding colours.

    For each of Breneman's (1987) chromatic-adaptation experiments (1, 2, 3, 4, 6, 8, 9, 11, 12:
    those with an illuminant pair; 5, 7 and 10 change only the luminance level and are skipped),
    each test colour's u′v′ under the test illuminant (taken with Y = 1: the data are
    chromaticities) is adapted from the test to the reference illuminant's white and compared
    with the observers' match. `degree="auto"` uses D = degree_of_adaptation(1, L_A) with L_A =
    20 % of the experiment's adapting luminance.

    Returns {"experiments": {id: {"mean": Δu′v′, "max": Δu′v′, "n": colours}}, "mean", "max"}.

    Examples
    --------
    >>> import chromata
    >>> r = chromata.evaluate_cat('CAT02')
    >>> sorted(r) == ['experiments', 'max', 'mean']
    True
    >>> 0 < r['mean'] < 0.02  # mean Δu′v′ over Breneman's corresponding colours
    True
    """
    from ._util import resolve_name

    resolve_name(dataset, ("Breneman 1987", "Breneman"), "corresponding-colour dataset")
    data = _breneman()
    results: dict[str, Any] = {}
    all_d: list[float] = []
    for exp_id, colours in data["experiments"].items():
        if colours[0]["name"] != "Illuminant":
            continue
        w_t = xyY_to_XYZ([*upvp_to_xy(colours[0]["uv_t"]), 1.0])
        w_m = xyY_to_XYZ([*upvp_to_xy(colours[0]["uv_m"]), 1.0])
        if isinstance(degree, str):
            if degree != "auto":
                raise ValueError('degree must be a number, (D_source, D_target) or "auto"')
            d: Any = float(degree_of_adaptation(1.0, 0.2 * data["primaries"][exp_id]["Y"]))
        else:
            d = degree
        uv_t = np.array([c["uv_t"] for c in colours[1:]])
        uv_m = np.array([c["uv_m"] for c in colours[1:]])
        XYZ = xyY_to_XYZ(np.concatenate([upvp_to_xy(uv_t), np.ones((len(uv_t), 1))], -1))
        predicted = XYZ_to_upvp(chromatic_adaptation(XYZ, w_t, w_m, transform, d))
        dist = np.hypot(*(predicted - uv_m).T)
        results[exp_id] = {"mean": float(dist.mean()), "max": float(dist.max()), "n": int(dist.size)}
        all_d.extend(dist.tolist())
    return {"experiments": results, "mean": float(np.mean(all_d)), "max": float(np.max(all_d))}
