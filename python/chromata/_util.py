"""Small helpers shared by the public modules: array conversion and warnings."""

from __future__ import annotations

import functools
import math
import os
from typing import Any, Sequence

import numpy as np
from numpy.typing import NDArray

from . import _core

__all__ = ["ChromataWarning", "as_float64", "as_float", "image_array"]


class ChromataWarning(UserWarning):
    """Warned when a result is computed but lies outside a model's documented validity
    (e.g. a daylight CCT outside 4000–25000 K, or |Duv| > 0.05 for a CCT)."""


# numpy's dtypes of native float64 and float32 (singletons: `is` compares them in nanoseconds;
# a byte-swapped array has another dtype object and takes the converting path).
_FLOAT64 = np.dtype(np.float64)
_FLOAT32 = np.dtype(np.float32)

_NOT_NUMBERS = {"b": "booleans", "c": "complex numbers", "U": "strings", "S": "bytes", "O": "Python objects", "V": "records", "M": "dates", "m": "time spans"}


#: The most wavelengths a spectrum or a `wavelengths=` argument may have: the core's limit on
#: a (start, end, step) grid, 10⁷ (0.1 pm steps over 1000 nm).
MAX_WAVELENGTHS = 10**7


def as_wavelengths(values: Any, what: str = "wavelengths") -> NDArray[np.float64]:
    """`values` as a C-contiguous 1-D float64 array of at most `MAX_WAVELENGTHS`, checked
    before anything is sized by it (a list of 10⁹ wavelengths exhausted memory on its way to
    the core)."""
    wl = np.ascontiguousarray(as_float64(values, what))
    if wl.ndim != 1:
        raise ValueError(f"{what} must be 1-D, got shape {wl.shape}")
    if wl.size > MAX_WAVELENGTHS:
        raise ValueError(f"{what}: {wl.size} wavelengths; at most 10^7 are allowed")
    return wl


def as_float64(a: Any, what: str = "input") -> NDArray[np.float64]:
    """`a` as a float64 array without copying when it already is one (any memory layout: the
    native side copies non-C-contiguous arrays into C order). Integers and floats of any size
    and byte order are converted; booleans, complex numbers, strings and objects are refused
    (converting them would silently drop an imaginary part or read text as numbers)."""
    if type(a) is np.ndarray and a.dtype is _FLOAT64:
        # Already one (native byte order: numpy's singleton dtype): 0.25 against 0.66 µs.
        return a
    try:
        arr = np.asarray(a)
    except (TypeError, ValueError) as e:
        raise ValueError(f"{what} must be numeric: {e}") from None
    if arr.dtype.kind in _NOT_NUMBERS:
        if arr.dtype.kind == "O":
            try:
                return np.asarray(arr.astype(np.float64))
            except (TypeError, ValueError):
                pass
        raise ValueError(f"{what} must be numeric (real numbers), got an array of {_NOT_NUMBERS[arr.dtype.kind]} ({arr.dtype})")
    return arr.astype(np.float64, copy=False)


def broadcast_pair(a: NDArray[Any], b: NDArray[Any], what: str) -> tuple[NDArray[Any], NDArray[Any]]:
    """`a` and `b` broadcast against each other (as they are when their shapes already agree:
    numpy's `broadcast_arrays` was most of a single colour's call), or a ValueError naming
    `what` ("Lab1 and Lab2") and both shapes."""
    if a.shape == b.shape:
        return a, b
    try:
        x, y = np.broadcast_arrays(a, b)
    except ValueError:
        raise ValueError(f"{what} do not broadcast: {a.shape} and {b.shape}") from None
    return x, y


def native(a: NDArray[Any]) -> NDArray[Any]:
    """`a` in native byte order: itself when it is, else a converted copy (the core reads
    native numbers only, and dtype comparisons such as `== np.uint16` fail on '>u2')."""
    if a.dtype.kind in "uif" and not a.dtype.isnative:
        return a.astype(a.dtype.newbyteorder("="))
    return a


def as_float(a: Any, what: str = "input") -> NDArray[Any]:
    """`a` as a float32 or float64 array (float32 stays float32, everything else float64)."""
    if type(a) is np.ndarray and (a.dtype is _FLOAT64 or a.dtype is _FLOAT32):
        return a
    arr = np.asarray(a)
    if arr.dtype == np.float32 or arr.dtype == np.float64:
        return arr.astype(arr.dtype.newbyteorder("="), copy=False)
    return as_float64(arr, what)


def image_array(image: Any, what: str = "image") -> NDArray[Any]:
    """An image's samples as an array of a supported type (uint8, uint16, float16, float32,
    float64) in native byte order; other types are refused with what to do instead."""
    a = native(np.asarray(image))
    if a.dtype in (np.uint8, np.uint16, np.float16, np.float32, np.float64):
        return a
    if a.dtype.kind in "iu":
        hint = "scale it to uint16 or to float in [0, 1] first"
    else:
        hint = "images are numbers"
    raise ValueError(f"{what}: samples of type {a.dtype} are not supported (uint8, uint16, float16, float32 or float64); {hint}")


@functools.lru_cache(maxsize=256)
def _pipeline(
    decode: str,
    matrix: tuple[tuple[float, ...], ...],
    encode: str,
    gamut: str | None,
    luminance: tuple[float, ...] | None,
    highlights: str = "clip",
) -> Any:
    """A compiled native transform (decode → 3×3 → gamut → encode), built once per parameters
    and shared by the colour-space, adaptation and image functions."""
    return _core.Pipeline(decode, [list(r) for r in matrix], encode, gamut, list(luminance or (0.2126, 0.7152, 0.0722)), highlights)


@functools.lru_cache(maxsize=4096)
def _canon(s: str) -> str:
    """A name as the core's names::canonical sees it: lower case, letters and digits only but
    for a "." between digits (cached: every named call goes through here)."""
    s = s.lower()
    return "".join(
        ch for k, ch in enumerate(s) if ch.isalnum() or (ch == "." and 0 < k < len(s) - 1 and s[k - 1].isdigit() and s[k + 1].isdigit())
    )


def resolve_name(name: Any, known: Sequence[str], kind: str) -> str:
    """The entry of `known` that `name` spells, ignoring case, spaces and punctuation but for a
    decimal point between digits (the rule the core's name lookup follows); otherwise a
    ValueError naming the closest entry."""
    canon = _canon
    if isinstance(name, str):
        if name in known:  # spelled as listed: the common case, without canonicalising
            return name
        wanted = canon(name)
        for entry in known:
            if canon(entry) == wanted:
                return entry
    raise ValueError(f"unknown {kind} {name!r}{suggestion(str(name), known)} (known: {', '.join(known)})")


def suggestion(name: str, known: Sequence[str]) -> str:
    """'; did you mean "A" or "B"?' for the entries of `known` closest to `name` (the core's
    rule, `names::suggest`), or "" when none is close."""
    close = _core.suggest_names(name, list(known))
    return "; did you mean " + " or ".join(f'"{c}"' for c in close) + "?" if close else ""


def warn_if_percent_scale(XYZ: NDArray[Any], white_Y: float, func: str) -> None:
    """Warns when XYZ looks like colour-science's 0–100 scale where chromata's 0–1 is expected:
    more than half of (a strided sample of at most 1024) colours with a finite Y have Y above
    1.5 × the white's Y (their median above it), which photographs and colour charts (median
    near 0.2) never reach. The result is still computed. A count, not a sort: on 10⁵ colours the
    median of 4096 was an eighth of an XYZ → L*u*v* call."""
    import warnings

    flat = XYZ.reshape(-1, XYZ.shape[-1]) if XYZ.ndim and XYZ.shape[-1] == 3 else None
    if flat is None or len(flat) == 0:
        return
    limit = 1.5 * white_Y
    if len(flat) <= 64:
        # A few colours: counted in plain Python (the same decision; numpy's calls cost 6 µs of
        # a one-colour XYZ → L*a*b* that otherwise takes 5).
        ys = [y for y in flat[:, 1].tolist() if math.isfinite(y)]
        if 2 * sum(y > limit for y in ys) <= len(ys):
            return
    sample = flat[:: max(1, -(-len(flat) // 1024)), 1]
    finite = np.isfinite(sample)
    # (NaN compares false; +∞ is above but not finite.)
    if 2 * np.count_nonzero(finite & (sample > limit)) > np.count_nonzero(finite):
        median = float(np.median(sample[finite]))
        warnings.warn(
            f"{func}: XYZ looks 0–100-scaled (median Y = {median:.4g}, white Y = {white_Y:g}); "
            "chromata's XYZ is on a 0–1 scale (the white has Y = 1): divide colour-science's XYZ by 100",
            ChromataWarning,
            stacklevel=3,
        )


# The process's umask, read once at import: reading it means setting it, which per call would
# race with other threads creating files.
_UMASK = os.umask(0)
os.umask(_UMASK)


def same_buffer(a: NDArray[Any], b: NDArray[Any]) -> bool:
    """Whether two arrays are the same data: same start, dtype and strides (so an operation of
    one into the other is in place, not a partial overlap)."""
    return bool(
        a.dtype == b.dtype
        and a.strides == b.strides
        and a.__array_interface__["data"][0] == b.__array_interface__["data"][0]
        and np.shares_memory(a, b)
    )


def write_atomic(path: str, write: Any, overwrite: bool) -> None:
    """Writes a file atomically: `write(binary_file)` fills a unique temporary in the same
    folder, which is fsynced, given the umask's permissions (mkstemp's are private), then
    renamed over `path` (`overwrite=True`) or hard-linked to it, which fails if the file
    exists — even when it appeared while writing (FileExistsError). No temporary is left."""
    import tempfile

    if not overwrite and os.path.lexists(path):
        raise FileExistsError(f"{path}: file exists; pass overwrite=True to replace it")
    fd, tmp = tempfile.mkstemp(prefix=f".{os.path.basename(path)}.", suffix=".tmp", dir=os.path.dirname(os.path.abspath(path)))
    try:
        os.chmod(tmp, 0o666 & ~_UMASK)
        with os.fdopen(fd, "wb") as f:
            write(f)
            f.flush()
            os.fsync(f.fileno())
        if overwrite:
            os.replace(tmp, path)
        else:
            try:
                os.link(tmp, path)
            except FileExistsError:
                raise FileExistsError(f"{path}: file exists; pass overwrite=True to replace it") from None
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
