"""Chromatic adaptation: von Kries-type transforms M = M_cat⁻¹ · diag(ρD/ρS, γD/γS, βD/βS) · M_cat,
incomplete adaptation, the two-step CAT16 (Zhai & Luo 2018), the non-linear Bradford transform
(Lam 1985), and their evaluation on Breneman's (1987) corresponding colours.

Transforms (`CHROMATIC_ADAPTATION_TRANSFORMS`, names case/punctuation-insensitive):
"XYZ Scaling"; "von Kries" (Hunt–Pointer–Estévez, equal-energy normalised, the classic
derivation — colour-science's "Von Kries" is the D65-normalised HPE); "Bradford" (Lam 1985);
"Sharp" (Süsstrunk et al. 2000); "CMCCAT97" (the linear part of CMCCAT97 = the Bradford matrix,
Luo & Hunt 1998 — colour-science's CMCCAT97 matrix is its transpose); "CMCCAT2000" (Li et al.
2002); "CAT02" (CIE 159:2004); "CAT02 Brill 2008"; "CAT16" (Li et al. 2017); "Bianco 2010",
"Bianco PC 2010" (Bianco & Schettini 2010); "CAT16 two-step" (Zhai & Luo 2018, through the
equal-energy white, `degree=(D_source, D_target)`); "Bradford non-linear" (Lam 1985 with the blue
exponent; not a matrix). A 3×3 cone matrix can be passed instead of a name.

Incomplete adaptation: the gains are D·ρD/ρS + (1 − D)·Y_D/Y_S, so D = 1 is full von Kries and
D = 0 only rescales luminance; `degree_of_adaptation(F, L_A)` gives CIECAM02/CAM16's D.
"""

from __future__ import annotations

import functools
import json
import pathlib
from typing import Any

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


COLOUR_ADAPTATION_METHODS = ("Von Kries", "CIE 1994", "CMCCAT2000", "Fairchild 1990", "Fairchild 2020", "vK20", "Li 2025", "Zhai 2018")


def chromatic_adaptation(
    XYZ: ArrayLike,
    source_white: ArrayLike | str,
    target_white: ArrayLike | str,
    transform: Any = None,
    degree: Any = 1.0,
    *,
    method: str | None = None,
) -> NDArray[np.float64]:
    """XYZ `(..., 3)` seen under `source_white`, adapted to `target_white` (see
    `matrix_chromatic_adaptation`; "Bradford non-linear" is applied colour by colour).
    `transform` defaults to Bradford.

    colour-science's keywords work too: ``method="Von Kries"`` with ``transform=`` (default
    then CAT02, as in colour). colour's other methods (CIE 1994, CMCCAT2000 with viewing
    conditions, Fairchild 1990/2020, Li 2025, Zhai 2018) are not implemented and are refused
    by name.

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
            raise ValueError(
                f"chromatic adaptation method {method!r} is not implemented; "
                "use method='Von Kries' with a transform= (e.g. 'CAT02', 'CAT16', 'Bradford', 'CMCCAT2000')"
            )
        transform = "CAT02" if transform is None else transform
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
