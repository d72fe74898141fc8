"""Image files and white balance.

`read_image` / `write_image` cover PNG (8/16-bit), TIFF (8/16-bit, 32-bit float), OpenEXR
(half/float, with its `chromaticities` and `adoptedNeutral` attributes) and JPEG (8-bit). Writes
are atomic and never replace an existing file unless `overwrite=True`.

`white_balance` adapts an image from the light it was shot under to another (decode → one
fused chromatic-adaptation matrix → encode, one multi-threaded pass; 8/16-bit data goes through
a fused integer kernel in float32 with rectangular dither when quantising back, so peak memory
is the input plus the output). `estimate_illuminant` guesses the light from the image.
"""

from __future__ import annotations

import functools
import os
import re
import warnings
from typing import Any, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _core
from ._util import ChromataWarning, as_float64, image_array, same_buffer
from .adaptation import matrix_chromatic_adaptation
from .colorimetry import ILLUMINANTS, XYZ_to_xy, _inside_spectral_locus, white_point, xy_to_XYZ
from ._util import _pipeline
from .rgb import COLOR_SPACES, ColorSpace, color_space
from .temperature import CCT_to_xy, temperature_tint_to_xy, xy_to_CCT, xy_to_temperature_tint

__all__ = ["read_image", "write_image", "METADATA_KEYS", "HIGHLIGHT_MODES", "white_balance", "estimate_illuminant", "light_xy", "ESTIMATION_METHODS"]

ESTIMATION_METHODS: tuple[str, ...] = ("gray-world", "white-patch", "shades-of-gray", "gray-edge")


def read_image(path: str | os.PathLike[str]) -> tuple[NDArray[Any], dict[str, Any]]:
    """Reads an image: `(H, W, C)` samples (uint8, uint16, float16 or float32, as stored) and a
    dict with "format", "bit_depth", "sample" ("uint" or "float"), "channels", "alpha", the
    file's metadata — "icc_profile" (bytes), "exif" (TIFF-structured bytes, PNG/JPEG), "xmp"
    (bytes), "dpi" ((x, y) pixels per inch), "chromaticities" (EXR chromaticities or PNG cHRM: xy
    of red, green, blue, white), "adopted_neutral" (EXR), "gamma" (PNG gAMA), "srgb_intent" (PNG
    sRGB) — each None when absent, and "color_space" (the built-in space the file identifies by
    its ICC profile, sRGB chunk or chromaticities, else None). Pass the dict as
    `write_image(..., metadata=info)` to keep it. A missing file is FileNotFoundError; a
    truncated, corrupt or unsupported one ValueError.

    Examples
    --------
    >>> import os, tempfile, numpy as np, chromata
    >>> path = os.path.join(tempfile.mkdtemp(), 'grey.png')
    >>> chromata.write_image(path, np.full((2, 3, 3), 128, np.uint8))
    >>> image, info = chromata.read_image(path)
    >>> image.shape, image.dtype.name, info['format']
    ((2, 3, 3), 'uint8', 'PNG')
    """
    arr, kind, info = _core.read_image(os.fspath(path))
    if kind == "f16":
        arr = arr.view(np.float16)
    info["bit_depth"] = {"u8": 8, "u16": 16, "f16": 16, "f32": 32}[kind]
    info["sample"] = "uint" if kind in ("u8", "u16") else "float"
    info["channels"] = int(arr.shape[-1])
    info["alpha"] = arr.shape[-1] in (2, 4)
    info["color_space"] = _identify(info)
    return arr, info


METADATA_KEYS: tuple[str, ...] = ("icc_profile", "exif", "xmp", "dpi", "chromaticities", "adopted_neutral", "gamma", "srgb_intent")
"""The keys of `read_image`'s info that `write_image(metadata=...)` writes back."""

_COLOUR_IDENTITY = ("icc_profile", "chromaticities", "adopted_neutral", "gamma", "srgb_intent")


def _identify(info: dict[str, Any]) -> str | None:
    name: str | None
    if info.get("icc_profile") is None and info.get("srgb_intent") is not None:
        return "sRGB"  # the PNG sRGB chunk
    chroma = info.get("chromaticities")
    if chroma is not None and info.get("icc_profile") is None:
        for name in COLOR_SPACES:
            cs = color_space(name)
            ref = np.vstack([cs.primaries, cs.white])
            if np.allclose(np.array(chroma), ref, atol=2e-4):
                return name
        warnings.warn("the file's chromaticities match no built-in colour space; not guessing one", ChromataWarning, stacklevel=3)
        return None
    icc = info.get("icc_profile")
    if icc is not None:
        try:
            name = _core.icc_identify(icc)
        except ValueError:
            name = None
        if name is None:
            warnings.warn(
                "the file embeds an ICC profile that matches no built-in colour space; its colour space is not guessed",
                ChromataWarning,
                stacklevel=3,
            )
        return name
    return None


def write_image(
    path: str | os.PathLike[str],
    image: ArrayLike,
    bit_depth: int | None = None,
    color_space: str | ColorSpace | None = None,
    *,
    overwrite: bool = False,
    icc_profile: bytes | None = None,
    metadata: dict[str, Any] | None = None,
) -> None:
    """Writes `(H, W)` or `(H, W, C)` samples (C = 1–4; 2 and 4 carry alpha) by the file's
    extension. uint8/uint16 are written as they are; float32 as 32-bit float and float16 as half
    float (TIFF, EXR) unless `bit_depth` asks otherwise: 16 → half float in EXR, uint16 in
    PNG/TIFF (values in [0, 1] scaled, rounded); 8 → uint8; 32 → 32-bit float (integer codes
    divided by their largest, so in [0, 1]). `color_space` records the space's chromaticities
    and white in EXR, or embeds the space's standard ICC profile in PNG, TIFF and JPEG (sRGB, Display P3,
    DCI-P3, Rec.2020, Rec.2100 PQ/HLG, Adobe RGB, ProPhoto RGB, ACES2065-1, ACEScg).
    `metadata` (the info dict of `read_image`) writes the source file's ICC profile, EXIF, XMP,
    resolution and colour chunks back (those the format holds); `color_space` then replaces its
    colour identity (ICC profile, chromaticities, gamma, sRGB chunk) and keeps the rest.
    Atomic; an existing file is replaced only with `overwrite=True`.

    Examples
    --------
    >>> import os, tempfile, numpy as np, chromata
    >>> path = os.path.join(tempfile.mkdtemp(), 'ramp.tif')
    >>> chromata.write_image(path, np.linspace(0, 1, 12, dtype=np.float32).reshape(2, 2, 3), bit_depth=16)
    >>> chromata.read_image(path)[0].dtype.name
    'uint16'
    """
    a = image_array(image)
    ext = os.path.splitext(os.fspath(path))[1].lower()
    if bit_depth not in (None, 8, 16, 32):
        raise ValueError(f"bit_depth must be 8, 16 or 32, got {bit_depth!r}")
    if not overwrite and os.path.lexists(path):
        raise FileExistsError(f"{os.fspath(path)}: file exists; pass overwrite=True to replace it")
    half = False
    if a.dtype.kind == "f":
        if bit_depth in (8, 16) and not (bit_depth == 16 and ext == ".exr"):
            scale = 255.0 if bit_depth == 8 else 65535.0
            a = np.clip(np.nan_to_num(a.astype(np.float32)) * scale + 0.5, 0, scale).astype(np.uint8 if bit_depth == 8 else np.uint16)
        elif bit_depth == 16 or (bit_depth is None and a.dtype == np.float16):
            # Half floats as they are: EXR, or TIFF (SampleFormat 3, 16 bits).
            if ext not in (".exr", ".tif", ".tiff"):
                raise ValueError(f"half-float data can only be written to OpenEXR (.exr) or TIFF (.tif); pass bit_depth=16 or 8 to write integer {ext or 'samples'}")
            a, half = a.astype(np.float16, copy=False).view(np.uint16), True
        else:
            a = a.astype(np.float32, copy=False)
    elif bit_depth == 32:
        # Integer codes as float in [0, 1] (still encoded, as the codes were).
        a = a.astype(np.float32) / np.float32(np.iinfo(a.dtype).max)
    else:
        if bit_depth == 8 and a.dtype == np.uint16:
            a = ((a.astype(np.uint32) * 255 + 32767) // 65535).astype(np.uint8)
        elif bit_depth == 16 and a.dtype == np.uint8:
            a = a.astype(np.uint16) * 257
    meta: dict[str, Any] = {k: None for k in METADATA_KEYS}
    if metadata is not None:
        meta.update({k: metadata.get(k) for k in METADATA_KEYS})
    if color_space is not None:
        cs = _space(color_space)
        meta.update({k: None for k in _COLOUR_IDENTITY})
        if ext == ".exr":
            meta["chromaticities"] = [list(map(float, p)) for p in cs.primaries] + [list(map(float, cs.white))]
            meta["adopted_neutral"] = list(map(float, cs.white))
        elif icc_profile is None:
            icc_profile = _core.icc_profile_for(cs.name)
            if icc_profile is None:
                warnings.warn(f"no standard ICC profile for {cs.name}; the file is written untagged", ChromataWarning, stacklevel=2)
    if icc_profile is not None:
        meta["icc_profile"] = icc_profile
    _core.write_image(os.fspath(path), np.ascontiguousarray(a), half, meta, overwrite)


def _space(cs: str | ColorSpace) -> ColorSpace:
    return color_space(cs)


_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_CCT = re.compile(rf"^\s*({_NUMBER})\s*[kK]\s*$")
_CCT_DUV = re.compile(rf"^\s*({_NUMBER})\s*[kK]\s*,\s*({_NUMBER})\s*$")
_TEMP_TINT = re.compile(rf"^\s*({_NUMBER})\s*[kK]\s*/\s*({_NUMBER})\s*$")
_XY = re.compile(rf"^\s*({_NUMBER})\s*,\s*({_NUMBER})\s*$")

CCT_RANGE: tuple[float, float] = (1000.0, 100000.0)
"""Temperatures a light spec may name (K): the Planckian locus as computed here."""
DUV_LIMIT: float = 0.05
"""Largest |Duv| of a light spec: CIE 015 calls a CCT meaningless beyond it."""
DNG_TEMPERATURE_RANGE: tuple[float, float] = (2000.0, 50000.0)
"""Temperatures of DNG temperature/tint specs (K): the range of the Adobe DNG SDK's controls."""
DNG_TINT_LIMIT: float = 150.0
"""Largest |tint| of a DNG temperature/tint spec: the range of the DNG SDK's tint control."""


def _check_cct(T: float, spec: str) -> None:
    lo, hi = CCT_RANGE
    if not lo <= T <= hi:
        raise ValueError(f"light {spec!r}: {T:g} K is outside the {lo:g}–{hi:g} K a CCT may have")


def _check_xy(xy: NDArray[np.float64], spec: Any) -> NDArray[np.float64]:
    if not np.all(np.isfinite(xy)) or not bool(_inside_spectral_locus(xy)):
        raise ValueError(
            f"light {spec!r}: xy ({xy[0]:g}, {xy[1]:g}) is not a chromaticity a light can have "
            "(it must lie inside the spectral locus: x > 0, y > 0, x + y < 1, e.g. 0.3127,0.3290)"
        )
    return xy


def light_xy(spec: Any) -> NDArray[np.float64]:
    """The chromaticity xy of a light given as an illuminant name ("A", "D65", "FL2"), a CCT
    ("3200K", on the Planckian locus, 1000–100000 K), a CCT with Duv ("3200K,-0.003",
    |Duv| ≤ 0.05), DNG temperature/tint ("5500K/+10", 2000–50000 K, |tint| ≤ 150), an xy pair
    ("0.44758,0.40745" or (x, y)), or XYZ (3,). "D65" is the CIE illuminant (0.31272, 0.32903),
    not an RGB space's rounded white. An impossible light (outside the spectral locus, out of
    range, NaN) is a ValueError saying what is allowed.

    Examples
    --------
    >>> import chromata
    >>> chromata.light_xy('D65').tolist()
    [0.31272, 0.32903]
    >>> chromata.light_xy('3200K').round(4).tolist()
    [0.4234, 0.399]
    >>> chromata.light_xy('0.31,0.32').tolist()
    [0.31, 0.32]
    """
    if isinstance(spec, str):
        m = _CCT_DUV.match(spec)
        if m:
            T, duv = float(m[1]), float(m[2])
            _check_cct(T, spec)
            if not abs(duv) <= DUV_LIMIT:
                raise ValueError(f"light {spec!r}: |Duv| = {abs(duv):g} is more than the {DUV_LIMIT} a CCT allows")
            return _check_xy(np.asarray(CCT_to_xy([T, duv]), dtype=np.float64), spec)
        m = _TEMP_TINT.match(spec)
        if m:
            T, tint = float(m[1]), float(m[2])
            lo, hi = DNG_TEMPERATURE_RANGE
            if not lo <= T <= hi or not abs(tint) <= DNG_TINT_LIMIT:
                raise ValueError(
                    f"light {spec!r}: DNG temperature/tint takes {lo:g}–{hi:g} K and a tint within ±{DNG_TINT_LIMIT:g}"
                )
            return _check_xy(np.asarray(temperature_tint_to_xy([T, tint]), dtype=np.float64), spec)
        m = _CCT.match(spec)
        if m:
            T = float(m[1])
            _check_cct(T, spec)
            return _check_xy(np.asarray(CCT_to_xy([[T]])[0], dtype=np.float64), spec)
        m = _XY.match(spec)
        if m:
            return _check_xy(np.array([float(m[1]), float(m[2])]), spec)
        try:
            return white_point(spec)
        except ValueError as e:
            hint = re.search(r"did you mean ([^?]*)\?", str(e))
            raise ValueError(
                f"unknown light {spec!r}{f'; did you mean {hint[1]}?' if hint else ''}: give an illuminant name ({', '.join(ILLUMINANTS[:8])}, …), "
                'a CCT ("3200K"), CCT with Duv ("3200K,-0.003"), temperature/tint ("5500K/+10") or "x,y"'
            ) from None
    a = as_float64(spec, "light")
    if a.shape == (2,):
        return _check_xy(a, a.tolist())
    if a.shape == (3,):
        if not (np.all(np.isfinite(a)) and a[1] > 0):
            raise ValueError(f"light XYZ {a.tolist()}: needs finite values and Y > 0")
        return _check_xy(XYZ_to_xy(a), a.tolist())
    raise ValueError(f"a light is a name or spec string, xy (2,) or XYZ (3,); got shape {a.shape}")


def _linear(image: NDArray[Any], cs: ColorSpace, encoded: bool) -> NDArray[np.float64]:
    a = image_array(image)
    if a.dtype == np.uint8:
        v = a[..., :3].astype(np.float64) / 255.0
    elif a.dtype == np.uint16:
        v = a[..., :3].astype(np.float64) / 65535.0
    else:
        v = a[..., :3].astype(np.float64)
    return cs.decode(v) if encoded else v


def _neutral_xy(rgb_linear: NDArray[np.float64], cs: ColorSpace) -> NDArray[np.float64]:
    if not np.all(np.isfinite(rgb_linear)) or np.all(rgb_linear <= 0):
        raise ValueError(f"the neutral reference {rgb_linear.tolist()} has no usable colour")
    return XYZ_to_xy(cs.matrix_RGB_to_XYZ @ rgb_linear)


HIGHLIGHT_MODES: tuple[str, ...] = ("preserve", "clip", "compress")
"""How `white_balance` treats colours at the top of the range: "preserve" (the default for
encoded 8/16-bit images: near-clip highlights blend back to the input so that whites stay white;
formula in the guide), "clip" (the plain adaptation, clipped per channel on quantisation; the
default for float data, which is not clipped at all), "compress" (ACES reference gamut
compression of the adapted colours)."""


def white_balance(
    image: ArrayLike,
    source: Any = None,
    target: Any = None,
    cat: str = "CAT16",
    space: str | ColorSpace = "sRGB",
    degree: float = 1.0,
    *,
    patch: Sequence[int] | None = None,
    neutral: ArrayLike | None = None,
    encoded: bool = True,
    dither: bool = True,
    highlights: str | None = None,
    to_space: str | ColorSpace | None = None,
    out: NDArray[Any] | None = None,
) -> NDArray[Any]:
    """Adapts an image shot under `source` to `target` light.

    `image`: `(H, W, C)` uint8/uint16/float16/float32/float64, C ≥ 3 (a 4th channel, alpha, is
    copied untouched), in `space`, encoded with its transfer function unless `encoded=False`.
    `source`: a light (see `light_xy`: "A", "3200K", "3200K,-0.003", "5500K/+10", "x,y", xy,
    XYZ), or give `neutral=` (an RGB of the image, encoded like it, that should be neutral) or
    `patch=(x, y, w, h)` (a region that should be neutral). `target`: a light; by default the
    working space's own white (sRGB's is 0.3127, 0.3290), so that a neutral comes out exactly
    neutral ("D65" names the CIE illuminant, 0.31272, 0.32903). The work is linear: decode →
    one fused matrix (RGB → XYZ, `cat` from source to target white with `degree`, XYZ → RGB of
    `to_space`, default `space`) → encode. `highlights`: see `HIGHLIGHT_MODES` (default "preserve"
    for encoded 8/16-bit images, "clip" otherwise). Integer images are processed in float32 and
    quantised back with ±½ LSB dither (error ≤ 1 LSB) unless `dither=False`. Returns an array of
    the input's dtype and shape: a new one, or `out` (an array of the image's shape and dtype,
    C-contiguous and writable, as in numpy; `out=image` converts in place).

    Examples
    --------
    >>> import numpy as np, chromata
    >>> grey = chromata.XYZ_to_RGB(chromata.xy_to_XYZ(chromata.white_point('A')) * 0.2, 'sRGB')  # a 20 % grey card lit by A
    >>> card = chromata.color_space('sRGB').encode(np.clip(grey, 0, 1)).reshape(1, 1, 3).astype(np.float32)
    >>> card.astype(float).round(3).tolist()  # warm, as a camera without white balance records it
    [[[0.641, 0.443, 0.239]]]
    >>> chromata.white_balance(card, 'A', dither=False).astype(float).round(3).tolist()  # neutral again
    [[[0.485, 0.485, 0.485]]]
    """
    return _white_balance(image, source, target, cat, space, degree, patch, neutral, encoded, dither, highlights, to_space, out)[0]


def _white_balance(
    image: ArrayLike,
    source: Any,
    target: Any,
    cat: str,
    space: str | ColorSpace,
    degree: float,
    patch: Sequence[int] | None,
    neutral: ArrayLike | None,
    encoded: bool,
    dither: bool,
    highlights: str | None,
    to_space: str | ColorSpace | None,
    into: NDArray[Any] | None = None,
) -> tuple[NDArray[Any], dict[str, Any]]:
    """`white_balance` and what decided its result (the CLI's report)."""
    a = image_array(image)
    if a.ndim == 3 and a.shape[-1] in (1, 2):
        raise ValueError(f"a grey image (shape {a.shape}) has no colour to balance; white balance needs RGB (C ≥ 3)")
    if a.ndim != 3 or a.shape[-1] < 3:
        raise ValueError(f"an image must have shape (H, W, C) with C ≥ 3, got {a.shape}")
    cs = _space(space)
    out_cs = cs if to_space is None else _space(to_space)
    integer = a.dtype in (np.uint8, np.uint16)
    mode = highlights if highlights is not None else ("preserve" if integer and encoded else "clip")
    if mode not in HIGHLIGHT_MODES:
        raise ValueError(f"unknown highlight mode {mode!r}; known: {', '.join(HIGHLIGHT_MODES)}")
    if patch is not None:
        x, y, w, h = (int(v) for v in patch)
        if w <= 0 or h <= 0 or x < 0 or y < 0 or x + w > a.shape[1] or y + h > a.shape[0]:
            raise ValueError(f"patch {tuple(patch)} is not inside the {a.shape[1]}×{a.shape[0]} image")
        src_xy = _neutral_xy(_linear(a[y : y + h, x : x + w], cs, encoded).reshape(-1, 3).mean(0), cs)
    elif neutral is not None:
        n = np.asarray(neutral)
        scale = 255.0 if a.dtype == np.uint8 else 65535.0 if a.dtype == np.uint16 else 1.0
        lin = cs.decode(as_float64(n) / scale) if encoded else as_float64(n) / scale
        src_xy = _neutral_xy(lin, cs)
    elif source is not None:
        src_xy = light_xy(source)
    else:
        raise ValueError("give the source light (source=...), a neutral RGB (neutral=...) or a neutral patch (patch=...)")
    dst_xy = np.asarray(cs.white, dtype=np.float64) if target is None else light_xy(target)
    m = out_cs.matrix_XYZ_to_RGB @ matrix_chromatic_adaptation(src_xy, dst_xy, cat, degree) @ cs.matrix_RGB_to_XYZ
    dec = cs.transfer if encoded else "linear"
    enc = out_cs.transfer if encoded else "linear"
    gamut = "compress" if mode == "compress" else None
    blend = "preserve" if mode == "preserve" else "clip"
    pipe = _pipeline(dec, tuple(map(tuple, m.tolist())), enc, gamut, tuple(out_cs.matrix_RGB_to_XYZ[1]), blend)
    clipped: int | None = None
    seed = 0x5EED if dither else None
    if into is not None:
        if not isinstance(into, np.ndarray) or into.dtype != a.dtype or into.shape != a.shape:
            raise ValueError(f"out must be a {a.dtype.name} array of shape {a.shape} (the image's)")
        if not (into.flags.c_contiguous and into.flags.writeable):
            raise ValueError("out must be a writable C-contiguous array")
    in_place = into is not None and (integer or (a.dtype == np.float32 and a.shape[-1] == 3))
    if in_place and into is not None:
        # Into the caller's array: the image copied there first unless it is the image
        # itself, then converted in place (the same results as a fresh output).
        if not same_buffer(into, a):
            np.copyto(into, a.copy() if np.shares_memory(into, a) else a)
        if integer:
            clipped = pipe.apply_image_in_place(into, seed)
        else:
            pipe.apply_in_place(into)
        out = into
    elif integer:
        out, clipped = pipe.apply_image(a, seed, count=True)
        out = np.asarray(out)
    elif a.dtype == np.float32:
        out = np.asarray(pipe.apply_image(a))
    elif a.dtype == np.float16:
        out = np.asarray(pipe.apply_image(a.astype(np.float32))).astype(np.float16)
    else:
        f = as_float64(a, "image")
        out = f.copy()
        out[..., :3] = pipe.apply(np.ascontiguousarray(f[..., :3]))
    if into is not None and not in_place:
        into[...] = out
        out = into
    details = {
        "space": cs.name,
        "output_space": out_cs.name,
        "encoded": bool(encoded),
        "source_xy": [float(v) for v in src_xy],
        "target_xy": [float(v) for v in dst_xy],
        "cat": cat,
        "degree": float(degree),
        "matrix": m.tolist(),
        "highlights": mode,
        "dither": bool(dither) if integer else None,
        "integer_kernel": pipe.integer_kernel(a.shape[-1]) if integer else None,
        "clipped_pixels": clipped,
        "pixels": int(a.shape[0] * a.shape[1]),
    }
    return out, details


def _estimation_method(method: Any) -> str:
    """The name in ESTIMATION_METHODS that `method` spells, British "grey" too (as "colour");
    a ValueError suggesting the closest otherwise."""
    from ._util import resolve_name

    spelled = method.lower().replace("grey", "gray") if isinstance(method, str) else method
    return resolve_name(spelled, ESTIMATION_METHODS, "illuminant estimation method")


def estimate_illuminant(
    image: ArrayLike,
    method: str = "gray-world",
    space: str | ColorSpace = "sRGB",
    encoded: bool = True,
    *,
    p: float = 6.0,
) -> dict[str, Any]:
    """Estimates the scene light of an image: {"RGB", "xy", "CCT", "Duv", "temperature_tint"}.

    Methods (on linear RGB): "gray-world" (the mean is grey), "white-patch" (the per-channel
    maximum is white, ignoring clipped pixels), "shades-of-gray" (Minkowski p-norm mean, p = 6;
    Finlayson & Trezzi 2004), "gray-edge" (the p-norm of the image's gradients is grey; van de
    Weijer et al. 2007, first order, no pre-smoothing). `encoded=False` for linear data.

    Examples
    --------
    >>> import numpy as np, chromata
    >>> image = np.full((4, 4, 3), [0.6, 0.5, 0.3], np.float32)
    >>> r = chromata.estimate_illuminant(image, 'gray-world', encoded=False)
    >>> sorted(r)[:3]
    ['CCT', 'Duv', 'RGB']
    >>> round(float(r['CCT'])), round(float(r['Duv']), 4)  # the light the grey world implies
    (4675, 0.0077)
    """
    cs = _space(space)
    a = image_array(image)
    if a.ndim < 2 or a.shape[-1] < 3:
        raise ValueError(f"an image must have shape (..., C) with C ≥ 3, got {a.shape}")
    name = _estimation_method(method)
    key = "".join(ch for ch in name if ch.isalnum())
    if a.dtype in (np.uint8, np.uint16) and key != "grayedge":
        # 8/16-bit codes: statistics of the codes in the core (histograms, one pass), only
        # the 256 or 65,536 code values decoded; no float copy of the image.
        rgb = np.array(_core.estimate_light_rgb(np.ascontiguousarray(a), _code_values(a.dtype, cs, encoded), name, float(p)))
        return _estimate_result(rgb, cs)
    lin = _linear(a, cs, encoded).reshape(a.shape[:-1] + (3,))
    flat = lin.reshape(-1, 3)
    if key == "grayworld":
        rgb = flat.mean(0)
    elif key == "whitepatch":
        ok = flat[(flat < 0.999).all(-1)]
        rgb = (ok if ok.size else flat).max(0)
    elif key == "shadesofgray":
        rgb = np.mean(np.abs(flat) ** p, axis=0) ** (1 / p)
    elif key == "grayedge":
        if lin.ndim != 3:
            raise ValueError("gray-edge needs an (H, W, C) image")
        gy, gx = np.gradient(lin, axis=(0, 1))
        mag = np.sqrt(gx**2 + gy**2).reshape(-1, 3)
        rgb = np.mean(mag**p, axis=0) ** (1 / p)
    else:
        raise ValueError(f"unknown estimation method {method!r}; known: {', '.join(ESTIMATION_METHODS)}")
    return _estimate_result(rgb, cs)


@functools.lru_cache(maxsize=32)
def _code_values(dtype: Any, cs: ColorSpace, encoded: bool) -> NDArray[np.float64]:
    """The linear value of every 8- or 16-bit code (float64, exactly as `_linear` decodes)."""
    top = 255.0 if dtype == np.uint8 else 65535.0
    v = np.arange(int(top) + 1, dtype=np.float64) / top
    out: NDArray[np.float64] = np.ascontiguousarray(cs.decode(v) if encoded else v)
    out.flags.writeable = False
    return out


def _estimate_result(rgb: NDArray[np.float64], cs: ColorSpace) -> dict[str, Any]:
    xy = _neutral_xy(rgb, cs)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ChromataWarning)
        cct = xy_to_CCT(xy)
    return {
        "RGB": rgb.tolist(),
        "xy": xy.tolist(),
        "CCT": float(cct[0]),
        "Duv": float(cct[1]),
        "temperature_tint": xy_to_temperature_tint(xy).tolist(),
    }
