"""RGB colour spaces from primaries and a white point, conversions between them, and what to do
with colours that fall outside the target's range.

The matrices are derived, never copied: the normalized primary matrix of SMPTE RP 177
(K = the primaries' xyz as columns, W = (x_w/y_w, 1, z_w/y_w), V = K⁻¹W, M = K·diag(V)). The
published rounded matrices (IEC 61966-2-1's 4-decimal sRGB, SMPTE ST 2065-1's AP0, Academy
S-2014-004's AP1) are kept in `PUBLISHED_MATRICES` for comparison.

A conversion is compiled once into a `Transform` — decode → one fused 3×3 matrix (RGB → XYZ,
chromatic adaptation, XYZ → RGB) → gamut mapping → encode — and applied in one multi-threaded
pass; float32 in gives float32 out (transfer functions then run through lookup tables accurate
to ~1e-8), float64 runs the exact functions.
"""

from __future__ import annotations

import functools
from typing import Any, Callable, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _core
from .adaptation import _is_linear, chromatic_adaptation, matrix_chromatic_adaptation
from .colorimetry import XYZ_to_xy, xy_to_XYZ
from ._util import ChromataWarning, _pipeline, as_float64, native, same_buffer, warn_if_percent_scale

__all__ = [
    "sample_RGB_colourspace_volume_MonteCarlo",
    "RGB_colourspace_volume_MonteCarlo",
    "RGB_colourspace_limits",
    "RGB_colourspace_volume_coverage_MonteCarlo",
    "RGB_colourspace_pointer_gamut_coverage_MonteCarlo",
    "RGB_colourspace_visible_spectrum_coverage_MonteCarlo",
    "normalised_primary_matrix",
    "matrix_RGB_to_RGB",
    "chromatically_adapted_primaries",
    "XYZ_to_sRGB",
    "sRGB_to_XYZ",
    "COLOR_SPACES",
    "TRANSFER_FUNCTIONS",
    "GAMUT_METHODS",
    "PUBLISHED_MATRICES",
    "ColorSpace",
    "Transform",
    "color_space",
    "normalized_primary_matrix",
    "RGB_to_XYZ",
    "XYZ_to_RGB",
    "RGB_to_RGB",
    "gamut_map",
    "out_of_gamut",
    "cctf_encoding",
    "cctf_decoding",
    "log_encoding",
    "log_decoding",
    "LOG_CURVES",
    "gamma_function",
    "ootf_BT2100_PQ",
    "ootf_inverse_BT2100_PQ",
    "ootf_BT2100_HLG",
    "ootf_inverse_BT2100_HLG",
    "primaries_whitepoint",
    "EOTFS",
    "OETFS",
    "OOTFS",
    "eotf",
    "eotf_inverse",
    "oetf",
    "oetf_inverse",
    "ootf",
    "ootf_inverse",
    "oetf_SMPTE240M",
    "eotf_SMPTE240M",
    "oetf_ARIBSTDB67",
    "oetf_inverse_ARIBSTDB67",
    "oetf_BlackmagicFilmGeneration5",
    "oetf_inverse_BlackmagicFilmGeneration5",
    "eotf_DCDM",
    "eotf_inverse_DCDM",
    "eotf_DICOMGSDF",
    "eotf_inverse_DICOMGSDF",
    "oetf_H273_Log",
    "oetf_inverse_H273_Log",
    "oetf_H273_LogSqrt",
    "oetf_inverse_H273_LogSqrt",
    "oetf_H273_IEC61966_2",
    "oetf_inverse_H273_IEC61966_2",
    "eotf_H273_ST428_1",
    "eotf_inverse_H273_ST428_1",
    "eotf_BT1886",
    "eotf_inverse_BT1886",
    "eotf_ST2084",
    "eotf_inverse_ST2084",
    "oetf_BT2100_PQ",
    "oetf_inverse_BT2100_PQ",
    "eotf_BT2100_PQ",
    "eotf_inverse_BT2100_PQ",
    "oetf_BT2100_HLG",
    "oetf_inverse_BT2100_HLG",
    "eotf_BT2100_HLG",
    "eotf_inverse_BT2100_HLG",
    "oetf_BT601",
    "oetf_inverse_BT601",
    "oetf_BT709",
    "oetf_inverse_BT709",
    "oetf_BT2020",
    "oetf_inverse_BT2020",
    "eotf_sRGB",
    "eotf_inverse_sRGB",
    "oetf_DaVinciIntermediate",
    "oetf_inverse_DaVinciIntermediate",
    "log_encoding_ACEScc",
    "log_decoding_ACEScc",
    "log_encoding_ACEScct",
    "log_decoding_ACEScct",
    "log_encoding_ACESproxy",
    "log_decoding_ACESproxy",
    "log_encoding_ARRILogC3",
    "log_decoding_ARRILogC3",
    "log_encoding_ARRILogC4",
    "log_decoding_ARRILogC4",
    "log_encoding_SLog",
    "log_decoding_SLog",
    "log_encoding_SLog2",
    "log_decoding_SLog2",
    "log_encoding_SLog3",
    "log_decoding_SLog3",
    "log_encoding_VLog",
    "log_decoding_VLog",
    "RGB_luminance",
    "RGB_luminance_equation",
    "CV_range",
    "legal_to_full",
    "full_to_legal",
]

COLOR_SPACES: tuple[str, ...] = tuple(_core.color_space_names())
"""The names `color_space` accepts (aliases such as "BT.709", "AP1" also work)."""

TRANSFER_FUNCTIONS: tuple[str, ...] = (*_core.transfer_names(), "gamma <g>")
"""Transfer function names for `ColorSpace(transfer=...)`."""

GAMUT_METHODS: tuple[str, ...] = ("clip", "clip-preserve-hue", "compress")
"""`gamut=` choices besides None (keep values as they are)."""

PUBLISHED_MATRICES: dict[str, NDArray[np.float64]] = {name: np.array(m) for name, m in _core.published_matrices()}
"""The rounded matrices as their standards print them (not used for conversions)."""

_IDENTITY = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]


def normalized_primary_matrix(primaries: ArrayLike, white: ArrayLike) -> NDArray[np.float64]:
    """The 3×3 RGB → XYZ matrix of `primaries` (3, 2) xy and `white`, xy (2,) (taken with Y = 1)
    or XYZ (3,), by SMPTE RP 177's derivation, in float64. Collinear primaries raise ValueError.

    Examples
    --------
    >>> import chromata
    >>> m = chromata.normalized_primary_matrix([[0.64, 0.33], [0.30, 0.60], [0.15, 0.06]], [0.3127, 0.3290])
    >>> m.round(4).tolist()  # IEC 61966-2-1's sRGB matrix
    [[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]]
    """
    p = as_float64(primaries, "primaries")
    if p.shape != (3, 2):
        raise ValueError(f"primaries must have shape (3, 2) (x, y of red, green, blue), got {p.shape}")
    w = _white_xyz(white)
    return np.array(_core.normalized_primary_matrix(p.tolist(), w))


#: colour-science's spelling of `normalized_primary_matrix`.
normalised_primary_matrix = normalized_primary_matrix


def _primaries_3x2(primaries: ArrayLike) -> NDArray[np.float64]:
    p = as_float64(primaries, "primaries")
    if p.size != 6:
        raise ValueError(f"primaries must be 6 values (x, y of red, green, blue), got shape {p.shape}")
    return p.reshape(3, 2)


def RGB_luminance(RGB: ArrayLike, primaries: ArrayLike, whitepoint: ArrayLike) -> NDArray[np.float64]:
    """The luminance Y of linear RGB `(..., 3)` in the space of `primaries` (3 × xy, or colour's
    flat 6) and `whitepoint` (xy): the middle row of `normalized_primary_matrix` applied to it.
    colour-science's name and arguments. `(...)`.

    Examples
    --------
    >>> import chromata
    >>> p = [0.73470, 0.26530, 0.00000, 1.00000, 0.00010, -0.07700]  # ACES AP0
    >>> float(chromata.RGB_luminance([0.21959402, 0.06986677, 0.04703877], p, [0.32168, 0.33767]))  # colour-science: 0.1230145...
    0.123014...
    """
    row = normalized_primary_matrix(_primaries_3x2(primaries), whitepoint)[1]
    return _core.rgb_luminance(as_float64(RGB, "RGB"), [float(v) for v in row])[()]


def RGB_luminance_equation(primaries: ArrayLike, whitepoint: ArrayLike) -> str:
    """The luminance equation "Y = a(R) + b(G) + c(B)" of a space (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> chromata.RGB_luminance_equation([0.64, 0.33, 0.30, 0.60, 0.15, 0.06], [0.3127, 0.3290])  # sRGB
    'Y = 0.2126390058...(R) + 0.7151686787...(G) + 0.0721923153...(B)'
    """
    a, b, c = normalized_primary_matrix(_primaries_3x2(primaries), whitepoint)[1]
    return f"Y = {a}(R) + {b}(G) + {c}(B)"


def CV_range(bit_depth: int = 10, is_legal: bool = False, is_int: bool = False) -> NDArray[Any]:
    """The code-value range [black, white] at `bit_depth`: full [0, 2ⁿ − 1] or legal (studio
    swing) [16, 235]·2ⁿ⁻⁸, as codes (`is_int`) or normalised by 2ⁿ − 1 (ITU-R BT.601/709/2020's
    digital levels; colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> chromata.CV_range(8, True, True).tolist(), chromata.CV_range(10, True).round(6).tolist()
    ([16, 235], [0.062561, 0.918866])
    """
    n = int(bit_depth)
    if not 1 <= n <= 32:
        raise ValueError(f"bit_depth must be 1–32, got {bit_depth!r}")
    if is_legal and n < 8:
        raise ValueError(f"legal range is defined from 8 bits on, got bit_depth={n}")
    codes = np.array([16, 235], dtype=np.int64) * 2 ** (n - 8) if is_legal else np.array([0, 2**n - 1], dtype=np.int64)
    return codes if is_int else codes / (2**n - 1)


def _code_values(CV: ArrayLike, bit_depth: int, in_int: bool, out_int: bool, to_legal: bool) -> Any:
    n = int(bit_depth)
    if not 8 <= n <= 32:
        raise ValueError(f"bit_depth must be 8–32 (legal range is defined from 8 bits), got {bit_depth!r}")
    mv = 2**n - 1
    v = as_float64(CV, "CV")
    if in_int:
        v = np.asarray(v / mv)
    out = _core.code_value_range(v, n, to_legal)
    if out_int:
        return np.round(out * mv).astype(np.int64)[()]
    return out[()]


def legal_to_full(CV: ArrayLike, bit_depth: int = 10, in_int: bool = False, out_int: bool = False) -> Any:
    """A legal-range (studio swing) code value → full range (colour-science's name and
    arguments): (CV·(2ⁿ − 1) − 16·2ⁿ⁻⁸) / (219·2ⁿ⁻⁸), normalised; `in_int`/`out_int` for codes.

    Examples
    --------
    >>> import chromata
    >>> float(chromata.legal_to_full(64 / 1023)), int(chromata.legal_to_full(940, in_int=True, out_int=True))
    (0.0, 1023)
    """
    return _code_values(CV, bit_depth, in_int, out_int, False)


def full_to_legal(CV: ArrayLike, bit_depth: int = 10, in_int: bool = False, out_int: bool = False) -> Any:
    """A full-range code value → legal range (studio swing), the inverse of `legal_to_full`
    (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.full_to_legal(0.0)) * 1023, int(chromata.full_to_legal(1023, in_int=True, out_int=True))
    (64.0, 940)
    """
    return _code_values(CV, bit_depth, in_int, out_int, True)


def matrix_RGB_to_RGB(
    input_colourspace: str | ColorSpace, output_colourspace: str | ColorSpace, chromatic_adaptation_transform: Any = "CAT02"
) -> NDArray[np.float64]:
    """colour-science's `matrix_RGB_to_RGB`: the 3×3 matrix from linear RGB of one space to
    another, M_out⁻¹ · M_cat · M_in, adapting the input space's white to the output's by
    `chromatic_adaptation_transform` (default CAT02 as colour; None: no adaptation).
    `RGB_to_RGB` applies the same with Bradford by default, and curves.

    Examples
    --------
    >>> import chromata
    >>> (chromata.matrix_RGB_to_RGB("sRGB", "Display P3").round(4) + 0.0).tolist()
    [[0.8225, 0.1775, 0.0], [0.0332, 0.9668, 0.0], [0.0171, 0.0724, 0.9105]]
    """
    a, b = color_space(input_colourspace), color_space(output_colourspace)
    m = a.matrix_RGB_to_XYZ
    if chromatic_adaptation_transform is not None:
        m = matrix_chromatic_adaptation(a.white, b.white, chromatic_adaptation_transform) @ m
    return np.asarray(b.matrix_XYZ_to_RGB @ m)


def chromatically_adapted_primaries(
    primaries: ArrayLike, whitepoint_t: ArrayLike | str, whitepoint_r: ArrayLike | str, chromatic_adaptation_transform: Any = "CAT02"
) -> NDArray[np.float64]:
    """colour-science's `chromatically_adapted_primaries`: the xy `(3, 2)` of `primaries` (six values) seen
    under the test white `whitepoint_t` once adapted to the reference white `whitepoint_r` by
    `chromatic_adaptation_transform` (each white xy, XYZ or a name).

    Examples
    --------
    >>> import chromata
    >>> chromata.chromatically_adapted_primaries([[0.64, 0.33], [0.30, 0.60], [0.15, 0.06]], "D65", "D50", "Bradford").round(4).tolist()
    [[0.6484, 0.3309], [0.3211, 0.5979], [0.1559, 0.066]]
    """
    p = as_float64(primaries, "primaries")
    if p.size != 6:
        raise ValueError(f"primaries must be 6 values, shape (3, 2) (x, y of red, green, blue), got shape {p.shape}")
    p = p.reshape(3, 2)
    m = matrix_chromatic_adaptation(whitepoint_t, whitepoint_r, chromatic_adaptation_transform)
    return XYZ_to_xy(xy_to_XYZ(p) @ m.T)


def _white_xyz(white: Any) -> list[float]:
    w = as_float64(white, "white")
    if w.shape == (2,):
        if w[1] == 0:
            raise ValueError(f"white xy must have y ≠ 0, got {w.tolist()}")
        w = np.array([w[0] / w[1], 1.0, (1 - w[0] - w[1]) / w[1]])
    if w.shape != (3,):
        raise ValueError(f"white must be xy (2,) or XYZ (3,), got shape {w.shape}")
    return [float(v) for v in w]


class ColorSpace:
    """An RGB colour space: primaries (3, 2) xy, a white point xy, a transfer function.

    Build one from your own data, `ColorSpace("My space", primaries, white, transfer="gamma 2.2")`,
    or get a built-in one with `color_space(name)`. `transfer` is a name from
    `TRANSFER_FUNCTIONS` ("linear", "sRGB", "BT.709", "BT.2020", "BT.1886", "ST 2084", "HLG",
    "ROMM", "ACEScct", "DaVinci Intermediate", "ARRI LogC4", "S-Log3", "V-Log", "ACEScc",
    "ARRI LogC3", "S-Log", "S-Log2", "SMPTE 240M", "ARIB STD-B67", "Blackmagic Film Generation 5",
    "ST 428-1") or "gamma <g>".

    Examples
    --------
    >>> import chromata
    >>> srgb = chromata.color_space('sRGB')
    >>> srgb.name, srgb.white.tolist()
    ('sRGB', [0.3127, 0.329])
    >>> srgb.matrix_RGB_to_XYZ.round(4).tolist()[1]  # the luminance row: 0.2126, 0.7152, 0.0722 (ITU-R BT.709)
    [0.2126, 0.7152, 0.0722]
    """

    __slots__ = ("_name", "_primaries", "_white", "_transfer", "_to_xyz", "_from_xyz")

    def __init__(self, name: str, primaries: ArrayLike, white: ArrayLike, transfer: str = "linear") -> None:
        p = as_float64(primaries, "primaries")
        if p.shape != (3, 2):
            raise ValueError(f"primaries must have shape (3, 2) (x, y of red, green, blue), got {p.shape}")
        w = as_float64(white, "white")
        if w.shape != (2,):
            raise ValueError(f"white must be an xy chromaticity (2,), got shape {w.shape}")
        self._set(_core.make_color_space(str(name), p.tolist(), w.tolist(), str(transfer)))

    def _set(self, t: tuple[Any, ...]) -> None:
        name, primaries, white, transfer, to_xyz, from_xyz = t
        self._name = name
        self._primaries = np.array(primaries)
        self._white = np.array(white)
        self._transfer = transfer
        self._to_xyz = np.array(to_xyz)
        self._from_xyz = np.array(from_xyz)
        for a in (self._primaries, self._white, self._to_xyz, self._from_xyz):
            a.flags.writeable = False

    @classmethod
    def _builtin(cls, name: str) -> "ColorSpace":
        obj = cls.__new__(cls)
        obj._set(_core.color_space(name))
        return obj

    @property
    def name(self) -> str:
        return str(self._name)

    @property
    def primaries(self) -> NDArray[np.float64]:
        """xy of red, green, blue, shape (3, 2)."""
        return self._primaries

    @property
    def white(self) -> NDArray[np.float64]:
        """The white point xy (2,)."""
        return self._white

    @property
    def white_XYZ(self) -> NDArray[np.float64]:
        """The white point as XYZ with Y = 1."""
        return np.array(_white_xyz(self._white))

    @property
    def transfer(self) -> str:
        """The transfer function's name."""
        return str(self._transfer)

    @property
    def matrix_RGB_to_XYZ(self) -> NDArray[np.float64]:
        """Linear RGB → XYZ (Y = 1 at the white), derived from the primaries and white."""
        return self._to_xyz

    @property
    def matrix_XYZ_to_RGB(self) -> NDArray[np.float64]:
        return self._from_xyz

    def _key(self) -> tuple[Any, ...]:
        return (self._name, tuple(self._primaries.ravel()), tuple(self._white), self._transfer)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, ColorSpace) and self._key() == other._key()

    def __hash__(self) -> int:
        return hash(self._key())

    def __repr__(self) -> str:
        return f"ColorSpace({self._name!r}, white={tuple(self._white)}, transfer={self._transfer!r})"

    def __reduce__(self) -> Any:
        return (ColorSpace, (self._name, self._primaries.tolist(), self._white.tolist(), self._transfer))

    def _apply_transfer(self, values: ArrayLike, encode: bool) -> NDArray[Any]:
        a = _as_float(values)
        pipe = _pipeline(
            "linear" if encode else self._transfer, tuple(map(tuple, _IDENTITY)), self._transfer if encode else "linear", None, None
        )
        flat = np.ascontiguousarray(a).reshape(-1)
        pad = (-flat.size) % 3
        if pad:
            flat = np.concatenate([flat, np.zeros(pad, flat.dtype)])
        out = pipe.apply(flat.reshape(-1, 3)).reshape(-1)
        return np.asarray(out[: a.size].reshape(a.shape))

    def encode(self, linear: ArrayLike) -> NDArray[Any]:
        """Linear values → encoded with this space's transfer function (any shape)."""
        return self._apply_transfer(linear, True)

    def decode(self, encoded: ArrayLike) -> NDArray[Any]:
        """Encoded values → linear (any shape)."""
        return self._apply_transfer(encoded, False)


@functools.lru_cache(maxsize=None)
def _builtin_space(name: str) -> ColorSpace:
    return ColorSpace._builtin(name)


def color_space(name: str | ColorSpace) -> ColorSpace:
    """A built-in colour space by name (case- and punctuation-insensitive; see `COLOR_SPACES`),
    or a `ColorSpace` passed through. Unknown names raise ValueError listing the valid ones.

    Examples
    --------
    >>> import chromata
    >>> chromata.color_space('Rec.2020').primaries.tolist()  # ITU-R BT.2020
    [[0.708, 0.292], [0.17, 0.797], [0.131, 0.046]]
    >>> chromata.color_space('adobe rgb (1998)').name
    'Adobe RGB (1998)'
    """
    if isinstance(name, ColorSpace):
        return name
    if not isinstance(name, str):
        raise TypeError(f"a colour space is a name or a ColorSpace, got {type(name).__name__}")
    return _builtin_space(name)


def _warn_if_integer_numbers(a: NDArray[Any]) -> None:
    """Warns when an integer array other than uint8/uint16 holds values above 1: it is taken
    as numbers (as colour-science takes it), but such values are far more often image codes
    (int16, int32, uint32 from another library) than linear light. Lists of small integers
    (`[1, 0, 0]`) stay silent."""
    if a.dtype.kind in "iu" and a.dtype not in (np.uint8, np.uint16) and a.size and a.max() > 1:
        import warnings

        warnings.warn(
            f"RGB of type {a.dtype} is taken as numbers, not image codes (only uint8 and uint16 arrays are "
            f"codes; its largest value is {a.max()}): pass uint16 codes, or divide by the largest code",
            ChromataWarning,
            stacklevel=3,
        )


def _as_float(a: ArrayLike) -> NDArray[Any]:
    arr = native(np.asarray(a))
    if arr.dtype == np.float32 or arr.dtype == np.float64:
        return arr
    if arr.dtype == np.float16:
        return arr.astype(np.float32)
    return as_float64(arr, "RGB")


def _cat_key(cat: Any) -> Any:
    if cat is None or isinstance(cat, str):
        return cat
    m = as_float64(cat, "cat")
    if m.shape != (3, 3):
        raise ValueError(f"cat must be a transform name, a 3×3 matrix or None, got shape {m.shape}")
    return tuple(map(tuple, m.tolist()))


class Transform:
    """A compiled RGB → RGB conversion: decode → one fused 3×3 → gamut mapping → encode.

    Build once, apply many times (`t(RGB)` or `t.apply(RGB)`); picklable, so it can be sent to
    multiprocessing or Dask workers. `cat`: the chromatic adaptation transform between the two
    white points (a name from `CHROMATIC_ADAPTATION_TRANSFORMS`, a 3×3 cone matrix, or None for
    no adaptation); `degree` its degree of adaptation. `decode`/`encode`: apply the source's
    decoding and the target's encoding. `gamut`: None, "clip", "clip-preserve-hue" or "compress"
    (ACES Reference Gamut Compression), applied in the target's linear RGB.

    Examples
    --------
    >>> import numpy as np, chromata
    >>> t = chromata.Transform('sRGB', 'Display P3', decode=True, encode=True)
    >>> t.apply(np.array([1.0, 0.0, 0.0])).round(4).tolist()  # sRGB red inside P3
    [0.9175, 0.2003, 0.1386]
    >>> image = np.zeros((2, 2, 3), np.float32)
    >>> t.apply(image).dtype
    dtype('float32')
    """

    def __init__(
        self,
        source: str | ColorSpace,
        target: str | ColorSpace,
        cat: Any = "Bradford",
        decode: bool = False,
        encode: bool = False,
        gamut: str | None = None,
        degree: float = 1.0,
    ) -> None:

        self.source = color_space(source)
        self.target = color_space(target)
        self.cat = _cat_key(cat)
        self.decode = bool(decode)
        self.encode = bool(encode)
        self.gamut = gamut
        self.degree = degree
        src, dst = self.source, self.target
        self._nonlinear = self.cat is not None and not _is_linear(self.cat)
        if self.cat is None or self._nonlinear or np.array_equal(src.white, dst.white):
            adapt = np.eye(3)
        else:
            adapt = matrix_chromatic_adaptation(src.white_XYZ, dst.white_XYZ, cat, degree)
        if self._nonlinear:
            self.matrix = np.eye(3)
        else:
            self.matrix = dst.matrix_XYZ_to_RGB @ adapt @ src.matrix_RGB_to_XYZ
        luminance = tuple(dst.matrix_RGB_to_XYZ[1])
        if gamut is not None and not isinstance(gamut, str):
            raise TypeError(f"gamut must be None or one of {', '.join(GAMUT_METHODS)}")
        self._pipe = _pipeline(
            src.transfer if self.decode else "linear",
            tuple(map(tuple, self.matrix.tolist())),
            dst.transfer if self.encode else "linear",
            gamut,
            luminance,
        )

    def __call__(self, RGB: ArrayLike, out: NDArray[Any] | None = None) -> NDArray[Any]:
        return self.apply(RGB, out=out)

    def integer_kernel(self, channels: int = 3) -> str:
        """The kernel that converts this transform's uint8 / uint16 images of `channels`
        channels on this CPU: "AVX-512 arithmetic", "AVX2 arithmetic" (RGB codes whose curves
        are a linear toe and a power, computed) or "tables" (the others, and CPUs without
        AVX2). Their codes can differ by one where either rounds the other way.

        Examples
        --------
        >>> import chromata
        >>> chromata.Transform("sRGB", "Rec.2020", decode=True, encode=True).integer_kernel() in (
        ...     "AVX-512 arithmetic", "AVX2 arithmetic", "tables")
        True
        """
        return str(self._pipe.integer_kernel(int(channels)))

    def apply(self, RGB: ArrayLike, out: NDArray[Any] | None = None) -> NDArray[Any]:
        """Converts `(..., 3)` values; float32 in → float32 out, float64 in → float64 out.
        uint8 / uint16 arrays are image codes (value = code / 255 or / 65535): they go through
        the integer kernel and come back as codes of the same type, rounded to nearest
        (clipped to the code range, not dithered; `white_balance` and the image functions
        dither). Other integer arrays, and lists, are plain numbers (a `ChromataWarning` when
        an integer array holds values above 1: most likely codes of another type).

        `out`, as in numpy: an array of the result's shape and dtype, C-contiguous and
        writable, that receives the result (and is returned); `out=RGB` converts in place
        (no second image in memory, none of a fresh array's page faults). An `out` that
        partly overlaps the input gets the result as if the input had been read first.

        Examples
        --------
        >>> import numpy as np, chromata
        >>> t = chromata.Transform('sRGB', 'Display P3', decode=True, encode=True)
        >>> image = np.array([[[1.0, 0.0, 0.0]]], np.float32)
        >>> t.apply(image, out=image) is image  # in place
        True
        >>> image.astype(float).round(4).tolist()
        [[[0.9175, 0.2003, 0.1386]]]
        """
        if out is not None:
            return self._apply_out(RGB, out)
        codes = native(np.asarray(RGB))
        if codes.dtype == np.uint8 or codes.dtype == np.uint16:
            return self._apply_codes(codes)
        _warn_if_integer_numbers(codes)
        a = _as_float(codes)
        if not self._nonlinear:
            return np.asarray(self._pipe.apply(a))

        XYZ = RGB_to_XYZ(a.astype(np.float64), self.source, decode=self.decode)
        XYZ = chromatic_adaptation(XYZ, self.source.white_XYZ, self.target.white_XYZ, self.cat, self.degree)
        out = XYZ_to_RGB(XYZ, self.target, encode=False)
        if self.gamut is not None:
            out = gamut_map(out, self.gamut, self.target)
        if self.encode:
            out = self.target.encode(out)
        return out.astype(a.dtype, copy=False)

    def _apply_out(self, RGB: ArrayLike, out: NDArray[Any]) -> NDArray[Any]:
        if not isinstance(out, np.ndarray):
            raise TypeError(f"out must be a numpy array, got {type(out).__name__}")
        if not out.dtype.isnative:
            raise ValueError(f"out must be in native byte order, got {out.dtype.str}")
        src = native(np.asarray(RGB))
        _warn_if_integer_numbers(src)
        if src.dtype in (np.uint8, np.uint16, np.float32, np.float64):
            dtype = src.dtype
        else:
            dtype = np.dtype(np.float32) if src.dtype == np.float16 else np.dtype(np.float64)
        if out.dtype != dtype:
            raise TypeError(f"out must be {dtype.name} for {src.dtype.name} input, got {out.dtype.name}")
        if out.shape != src.shape:
            raise ValueError(f"out has shape {out.shape}, the input {src.shape}")
        if not (out.flags.c_contiguous and out.flags.writeable):
            raise ValueError("out must be a writable C-contiguous array")
        if self._nonlinear:
            # (Other integers as the float type they convert to: `apply` would warn again.)
            out[...] = self.apply(np.asarray(src, dtype=dtype))
            return out
        if same_buffer(out, src):
            self._pipe.apply_in_place(out)
            return out
        if np.shares_memory(out, src):
            src = src.copy()  # a partial overlap: read the input first, as numpy does
        self._pipe.apply_into(np.asarray(src, dtype=dtype), out)
        return out

    def _apply_codes(self, codes: NDArray[Any]) -> NDArray[Any]:
        if codes.shape[-1:] != (3,):
            raise ValueError(f"RGB must have shape (..., 3), got {codes.shape}")
        if not self._nonlinear:
            return np.asarray(self._pipe.apply_image(np.ascontiguousarray(codes)))
        top = float(np.iinfo(codes.dtype).max)
        out = self.apply(codes.astype(np.float64) / top)
        # Typed on its own line: mypy 2.5 with numpy 2.4's stubs types the chain as Any.
        coded: NDArray[Any] = np.clip(np.round(out * top), 0, top).astype(codes.dtype)
        return coded

    def __reduce__(self) -> Any:
        return (Transform, (self.source, self.target, self.cat, self.decode, self.encode, self.gamut, self.degree))

    def __repr__(self) -> str:
        return (
            f"Transform({self.source.name!r} → {self.target.name!r}, cat={self.cat!r}, decode={self.decode}, "
            f"encode={self.encode}, gamut={self.gamut!r})"
        )


@functools.lru_cache(maxsize=128)
def _cached_transform(source: Any, target: Any, cat: Any, decode: bool, encode: bool, gamut: Any, degree: float) -> Transform:
    return Transform(source, target, cat, decode, encode, gamut, degree)


def RGB_to_RGB(
    RGB: ArrayLike,
    source: str | ColorSpace,
    target: str | ColorSpace,
    cat: Any = "Bradford",
    decode: bool = False,
    encode: bool = False,
    gamut: str | None = None,
    *,
    degree: float = 1.0,
    out: NDArray[Any] | None = None,
) -> NDArray[Any]:
    """Converts RGB `(..., 3)` from `source` to `target` through one compiled, cached
    `Transform` (see there). float32 in → float32 out; `out=` as in `Transform.apply`
    (`out=RGB` for in place).

    Examples
    --------
    >>> import numpy as np, chromata
    >>> chromata.RGB_to_RGB([1.0, 0.0, 0.0], 'sRGB', 'ACEScg').round(4).tolist()
    [0.6131, 0.0702, 0.0206]
    >>> chromata.RGB_to_RGB(np.array([[0.5, 0.5, 0.5]], np.float32), 'sRGB', 'Rec.2020', decode=True, encode=True).dtype
    dtype('float32')
    """
    t = _cached_transform(color_space(source), color_space(target), _cat_key(cat), decode, encode, gamut, degree)
    return t.apply(RGB, out=out)


def RGB_to_XYZ(RGB: ArrayLike, space: str | ColorSpace, decode: bool = False) -> NDArray[Any]:
    """RGB `(..., 3)` → CIE XYZ relative to the space's own white (Y = 1 for RGB = 1), with the
    space's decoding first when `decode`.

    Examples
    --------
    >>> import chromata
    >>> chromata.RGB_to_XYZ([1.0, 1.0, 1.0], 'sRGB').round(4).tolist()  # the white, Y = 1
    [0.9505, 1.0, 1.0891]
    >>> round(float(chromata.RGB_to_XYZ([0.5, 0.5, 0.5], 'sRGB', decode=True)[1]), 4)  # code 0.5 is 21.4 % linear
    0.214
    """
    cs = color_space(space)
    pipe = _pipeline(cs.transfer if decode else "linear", tuple(map(tuple, cs.matrix_RGB_to_XYZ.tolist())), "linear", None, None)
    return np.asarray(pipe.apply(_as_float(RGB)))


def XYZ_to_RGB(XYZ: ArrayLike, space: str | ColorSpace, encode: bool = False) -> NDArray[Any]:
    """CIE XYZ (relative to the space's white, Y = 1) → RGB `(..., 3)`, encoded when `encode`.
    XYZ that looks 0–100-scaled (colour-science's scale) is warned about.

    Examples
    --------
    >>> import chromata
    >>> chromata.XYZ_to_RGB([0.9505, 1.0, 1.089], 'sRGB').round(3).tolist()
    [1.0, 1.0, 1.0]
    >>> chromata.XYZ_to_RGB([0.2, 0.2, 0.2], 'sRGB', encode=True).round(4).tolist()
    [0.5281, 0.4727, 0.4634]
    """
    cs = color_space(space)
    pipe = _pipeline("linear", tuple(map(tuple, cs.matrix_XYZ_to_RGB.tolist())), cs.transfer if encode else "linear", None, None)
    a = _as_float(XYZ)
    warn_if_percent_scale(a, 1.0, "XYZ_to_RGB")
    return np.asarray(pipe.apply(a))


#: colour-science's default illuminant of `XYZ_to_sRGB` / `sRGB_to_XYZ`: D65 as sRGB gives it.
_SRGB_ILLUMINANT = (0.3127, 0.3290)


def XYZ_to_sRGB(
    XYZ: ArrayLike,
    illuminant: ArrayLike | str = _SRGB_ILLUMINANT,
    chromatic_adaptation_transform: Any = "CAT02",
    apply_cctf_encoding: bool = True,
) -> NDArray[Any]:
    """colour-science's `XYZ_to_sRGB`: CIE XYZ `(..., 3)` (Y = 1 for white) seen under
    `illuminant` (xy, XYZ or a name; default D65 as sRGB's (0.3127, 0.3290)) → sRGB, adapted to
    sRGB's white by `chromatic_adaptation_transform` (any of `CHROMATIC_ADAPTATION_TRANSFORMS`;
    None: no adaptation) and encoded by the sRGB curve when `apply_cctf_encoding`. One fused
    matrix and the curve, in the core.

    chromata's sRGB matrix is derived from the primaries and white (IEC 61966-2-1's are rounded
    to four decimals; colour uses those, so results differ by up to ~2·10⁻⁴).

    Examples
    --------
    >>> import chromata
    >>> chromata.XYZ_to_sRGB([0.20654008, 0.12197225, 0.05136952]).round(4).tolist()
    [0.7058, 0.1923, 0.2235]
    """
    cs = color_space("sRGB")
    m = cs.matrix_XYZ_to_RGB
    if chromatic_adaptation_transform is not None:
        m = m @ matrix_chromatic_adaptation(illuminant, cs.white, chromatic_adaptation_transform)
    pipe = _pipeline("linear", tuple(map(tuple, m.tolist())), cs.transfer if apply_cctf_encoding else "linear", None, None)
    a = _as_float(XYZ)
    warn_if_percent_scale(a, 1.0, "XYZ_to_sRGB")
    return np.asarray(pipe.apply(a))


def sRGB_to_XYZ(
    RGB: ArrayLike,
    illuminant: ArrayLike | str = _SRGB_ILLUMINANT,
    chromatic_adaptation_transform: Any = "CAT02",
    apply_cctf_decoding: bool = True,
) -> NDArray[Any]:
    """colour-science's `sRGB_to_XYZ`, the inverse of `XYZ_to_sRGB`: sRGB `(..., 3)` (decoded by
    the sRGB curve when `apply_cctf_decoding`) → CIE XYZ under `illuminant`, adapted from sRGB's
    white by `chromatic_adaptation_transform` (None: no adaptation).

    Examples
    --------
    >>> import chromata
    >>> chromata.sRGB_to_XYZ([0.70573936, 0.19248266, 0.22354169]).round(4).tolist()
    [0.2065, 0.122, 0.0514]
    """
    cs = color_space("sRGB")
    m = cs.matrix_RGB_to_XYZ
    if chromatic_adaptation_transform is not None:
        m = matrix_chromatic_adaptation(cs.white, illuminant, chromatic_adaptation_transform) @ m
    pipe = _pipeline(cs.transfer if apply_cctf_decoding else "linear", tuple(map(tuple, m.tolist())), "linear", None, None)
    return np.asarray(pipe.apply(_as_float(RGB)))


def gamut_map(RGB: ArrayLike, method: str = "clip", space: str | ColorSpace = "sRGB") -> NDArray[Any]:
    """Brings linear RGB `(..., 3)` into [0, 1]: "clip" (per channel), "clip-preserve-hue" (towards
    the achromatic colour of the same luminance in `space`, keeping hue), or "compress" (ACES
    Reference Gamut Compression: thresholds 0.815/0.803/0.880, limits 1.147/1.264/1.312, power
    1.2; colours inside the thresholds are untouched). NaN stays NaN.

    Examples
    --------
    >>> import chromata
    >>> chromata.gamut_map([1.2, 0.5, -0.1], 'clip').tolist()
    [1.0, 0.5, 0.0]
    >>> chromata.gamut_map([0.5, 0.4, 0.3], 'compress').tolist()  # inside the thresholds: untouched
    [0.5, 0.4, 0.3]
    """
    cs = color_space(space)
    pipe = _pipeline("linear", tuple(map(tuple, _IDENTITY)), "linear", method, tuple(cs.matrix_RGB_to_XYZ[1]))
    return np.asarray(pipe.apply(_as_float(RGB)))


def out_of_gamut(RGB: ArrayLike, tolerance: float = 0.0) -> NDArray[np.bool_]:
    """Boolean mask `(...)`: True where any channel is below −tolerance, above 1 + tolerance, or
    NaN (no colour of the space; colour-science's reachability tests count NaN as outside too).

    Examples
    --------
    >>> import chromata
    >>> chromata.out_of_gamut([[0.2, 0.5, 1.0], [1.1, 0.5, 0.2]]).tolist()
    [False, True]
    """
    return np.asarray(_core.out_of_gamut(as_float64(RGB, "RGB"), float(tolerance)))


# -- the volume of an RGB space and what it covers (colour-science's `colour.volume`) -------------

_LAB_LIMITS = ([0.0, 100.0], [-150.0, 150.0], [-150.0, 150.0])
_D65_SRGB = (0.3127, 0.3290)
_MONTE_CARLO_CHUNK = 1_000_000


def _random_triplets(size: int, limits: Any = ([0, 1], [0, 1], [0, 1]), random_state: Any = None) -> NDArray[np.float64]:
    """colour-science's `random_triplet_generator`: `size` points uniform in the box `limits`,
    one axis after another from `random_state` (a `numpy.random.RandomState`; a fresh one if
    None), so the same state gives colour's points."""
    return np.stack(_random_planes(size, limits, random_state), axis=-1)


def _random_planes(size: int, limits: Any = ([0, 1], [0, 1], [0, 1]), random_state: Any = None) -> list[NDArray[np.float64]]:
    # `_random_triplets`'s points as its three axes, for the core's counts: no interleaving
    # pass (a third of the 10⁶-sample volume's time before).
    rs = random_state if random_state is not None else np.random.RandomState()
    lim = np.asarray(limits, dtype=np.float64)
    if lim.shape != (3, 2):
        raise ValueError(f"limits must be three (low, high) pairs, got shape {lim.shape}")
    return [rs.uniform(lim[k, 0], lim[k, 1], size=size) for k in range(3)]


def _samples(samples: Any) -> int:
    if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)) or samples < 1:
        raise ValueError(f"samples must be a positive whole number, got {samples!r}")
    return int(samples)


def sample_RGB_colourspace_volume_MonteCarlo(
    colourspace: str | ColorSpace,
    samples: int = 1_000_000,
    limits: Any = _LAB_LIMITS,
    illuminant_Lab: ArrayLike = _D65_SRGB,
    chromatic_adaptation_transform: str | None = "CAT02",
    random_generator: Callable[..., Any] | None = None,
    random_state: Any = None,
) -> int:
    """How many of `samples` CIELAB colours, uniform in the box `limits` (relative to the white
    `illuminant_Lab`, xy), fall inside the RGB space's cube: Lab → XYZ, adapted to the space's
    white by `chromatic_adaptation_transform` (None: not adapted), → linear RGB in [0, 1]
    (colour-science's `sample_RGB_colourspace_volume_MonteCarlo`; the same `random_state` gives
    colour's points and count). `random_generator(size, limits, random_state)` replaces the
    uniform sampler.

    Examples
    --------
    >>> import numpy as np, chromata
    >>> chromata.sample_RGB_colourspace_volume_MonteCarlo("sRGB", 1000, random_state=np.random.RandomState(1))
    86
    """
    cs = color_space(colourspace)
    n = _samples(samples)
    white = as_float64(illuminant_Lab, "illuminant_Lab")
    m = cs.matrix_XYZ_to_RGB
    if chromatic_adaptation_transform is not None:
        m = m @ matrix_chromatic_adaptation(white, cs.white, chromatic_adaptation_transform)
    from .colorimetry import _white_XYZ

    # Lab → XYZ → RGB and the count in one compiled pass, without the XYZ and RGB arrays (and
    # numpy's (n, 3) @ (3, 3), which goes through BLAS: 0.3 s a 10⁶).
    matrix, white_XYZ = m.tolist(), _white_XYZ(white)
    inside = 0
    for start in range(0, n, _MONTE_CARLO_CHUNK):
        size = min(_MONTE_CARLO_CHUNK, n - start)
        if random_generator is None:
            inside += _core.count_in_rgb_cube(_random_planes(size, limits, random_state), matrix, white_XYZ)
        else:
            Lab = np.asarray(random_generator(size, limits, random_state), dtype=np.float64)
            inside += _core.count_in_rgb_cube([Lab], matrix, white_XYZ)
    return inside


def RGB_colourspace_volume_MonteCarlo(
    colourspace: str | ColorSpace,
    samples: int = 1_000_000,
    limits: Any = _LAB_LIMITS,
    illuminant_Lab: ArrayLike = _D65_SRGB,
    chromatic_adaptation_transform: str | None = "CAT02",
    random_generator: Callable[..., Any] | None = None,
    random_state: Any = None,
) -> float:
    """The CIELAB volume of an RGB space's cube estimated from `samples` random colours:
    the box's volume × the fraction inside (`sample_RGB_colourspace_volume_MonteCarlo`),
    colour-science's `RGB_colourspace_volume_MonteCarlo`. Its standard error is about
    V·√((1 − p)/(p·samples)) for the fraction p (0.3 % for sRGB at 10⁶ samples). colour splits
    the samples over processes that each start from the same `random_state` (so they repeat one
    another's points); here one stream of `samples` points.

    Examples
    --------
    >>> import numpy as np, chromata
    >>> v = chromata.RGB_colourspace_volume_MonteCarlo("sRGB", 10**6, random_state=np.random.RandomState(2))
    >>> round(v, -4)  # sRGB's gamut is about 8.2·10⁵ in CIELAB units
    820000.0
    """
    count = sample_RGB_colourspace_volume_MonteCarlo(
        colourspace, samples, limits, illuminant_Lab, chromatic_adaptation_transform, random_generator, random_state
    )
    box = float(np.prod([np.sum(np.abs(x)) for x in np.asarray(limits, dtype=np.float64)]))
    return box * count / _samples(samples)


def RGB_colourspace_limits(colourspace: str | ColorSpace) -> NDArray[np.float64]:
    """The (min, max) of L*, a* and b* `(3, 2)` over the eight corners of an RGB space's cube,
    relative to the space's white (colour-science's `RGB_colourspace_limits`; the extremes of
    a* and b* over the whole cube can lie on its edges, beyond these).

    Examples
    --------
    >>> import chromata
    >>> chromata.RGB_colourspace_limits("sRGB").round(2).tolist()  # colour: −86.18, 98.26, −107.85, 94.49 with IEC's rounded matrix
    [[0.0, 100.0], [-86.18, 98.24], [-107.86, 94.48]]
    """
    from .colorimetry import XYZ_to_Lab

    cs = color_space(colourspace)
    corners = np.array([[r, g, b] for r in (0.0, 1.0) for g in (0.0, 1.0) for b in (0.0, 1.0)])
    Lab = XYZ_to_Lab(corners @ cs.matrix_RGB_to_XYZ.T, cs.white)
    return np.stack([Lab.min(axis=0), Lab.max(axis=0)], axis=-1)


def RGB_colourspace_volume_coverage_MonteCarlo(
    colourspace: str | ColorSpace,
    coverage_sampler: Callable[[NDArray[np.float64]], Any],
    samples: int = 1_000_000,
    random_generator: Callable[..., Any] | None = None,
    random_state: Any = None,
) -> float:
    """The percentage of the colours `coverage_sampler(XYZ)` accepts that the RGB space holds:
    `samples` XYZ uniform in [0, 1]³, those the sampler accepts converted to the space's linear
    RGB (XYZ relative to its white, not adapted), the share in [0, 1] (colour-science's
    `RGB_colourspace_volume_coverage_MonteCarlo`; the same `random_state` gives colour's
    points). NaN when the sampler accepts none.

    Examples
    --------
    >>> import numpy as np, chromata
    >>> p = chromata.RGB_colourspace_volume_coverage_MonteCarlo("sRGB", chromata.is_within_pointer_gamut, 10**5, random_state=np.random.RandomState(2))
    >>> round(p)  # percent of Pointer's gamut inside sRGB
    81
    """
    cs = color_space(colourspace)
    n = _samples(samples)
    generate = random_generator if random_generator is not None else _random_triplets
    matrix = cs.matrix_XYZ_to_RGB.tolist()
    accepted = inside = 0
    for start in range(0, n, _MONTE_CARLO_CHUNK):
        size = min(_MONTE_CARLO_CHUNK, n - start)
        XYZ = np.asarray(generate(size, random_state=random_state), dtype=np.float64)
        XYZ_vs = np.ascontiguousarray(XYZ[np.asarray(coverage_sampler(XYZ), dtype=bool)])
        accepted += len(XYZ_vs)
        inside += _core.count_in_rgb_cube([XYZ_vs], matrix)
    return 100.0 * inside / accepted if accepted else float("nan")


def RGB_colourspace_pointer_gamut_coverage_MonteCarlo(
    colourspace: str | ColorSpace, samples: int = 1_000_000, random_generator: Callable[..., Any] | None = None, random_state: Any = None
) -> float:
    """The percentage of Pointer's gamut (`is_within_pointer_gamut`) inside an RGB space,
    estimated from `samples` random XYZ (`RGB_colourspace_volume_coverage_MonteCarlo`).

    Examples
    --------
    >>> import numpy as np, chromata
    >>> round(chromata.RGB_colourspace_pointer_gamut_coverage_MonteCarlo("ITU-R BT.2020", 10**5, random_state=np.random.RandomState(2)))
    100
    """
    from .colorimetry import is_within_pointer_gamut

    return RGB_colourspace_volume_coverage_MonteCarlo(colourspace, is_within_pointer_gamut, samples, random_generator, random_state)


def RGB_colourspace_visible_spectrum_coverage_MonteCarlo(
    colourspace: str | ColorSpace, samples: int = 1_000_000, random_generator: Callable[..., Any] | None = None, random_state: Any = None
) -> float:
    """The percentage of the object colours (`is_within_visible_spectrum`, equal-energy white)
    inside an RGB space, estimated from `samples` random XYZ
    (`RGB_colourspace_volume_coverage_MonteCarlo`).

    Examples
    --------
    >>> import numpy as np, chromata
    >>> round(chromata.RGB_colourspace_visible_spectrum_coverage_MonteCarlo("sRGB", 10**5, random_state=np.random.RandomState(2)))
    49
    """
    from .colorimetry import is_within_visible_spectrum

    return RGB_colourspace_volume_coverage_MonteCarlo(colourspace, is_within_visible_spectrum, samples, random_generator, random_state)


# -- transfer functions and camera log curves on their own ---------------------------------------


def cctf_encoding(value: ArrayLike, function: str = "sRGB") -> NDArray[np.float64]:
    """Linear → encoded with a transfer function of `TRANSFER_FUNCTIONS` (any shape, float64),
    the exact curve (not a table). colour-science's name; its keyword options are the
    `log_encoding` ones here.

    Examples
    --------
    >>> import chromata
    >>> chromata.cctf_encoding([0.0, 0.18, 1.0], 'sRGB').round(6).tolist()
    [0.0, 0.461356, 1.0]
    """
    return _core.curve(as_float64(value, "value"), function, True)


def cctf_decoding(value: ArrayLike, function: str = "sRGB") -> NDArray[np.float64]:
    """Encoded → linear with a transfer function of `TRANSFER_FUNCTIONS` (see `cctf_encoding`).

    Examples
    --------
    >>> import chromata
    >>> chromata.cctf_decoding([0.461356], 'sRGB').round(5).tolist()
    [0.18]
    """
    return _core.curve(as_float64(value, "value"), function, False)


LOG_CURVES: tuple[str, ...] = ("ACEScc", "ACEScct", "ACESproxy", "ARRI LogC3", "ARRI LogC4", "DaVinci Intermediate", "S-Log", "S-Log2", "S-Log3", "V-Log")
"""The camera and ACES log curves `log_encoding` takes."""


def _log_options(function: str, bit_depth: int, normalised: bool, reflection: bool) -> tuple[str, int, bool, bool]:
    from ._util import resolve_name

    name = resolve_name(function, LOG_CURVES, "log curve")
    if name == "ACESproxy" and bit_depth not in (10, 12):
        raise ValueError(f"ACESproxy has 10- and 12-bit codes, got bit_depth={bit_depth}")
    return name, int(bit_depth), bool(normalised), bool(reflection)


def log_encoding(
    value: ArrayLike,
    function: str = "S-Log3",
    bit_depth: int = 10,
    out_normalised_code_value: bool = True,
    in_reflection: bool = True,
    out_int: bool = False,
    *,
    EI: int = 800,
    firmware: str = "SUP 3.x",
    method: str = "Linear Scene Exposure Factor",
) -> NDArray[Any]:
    """Scene linear → a camera or ACES log curve of `LOG_CURVES`, with the documents' coding
    options (colour-science's names and defaults): S-Log/S-Log2 as legal-range normalised code
    values (`out_normalised_code_value=False`: full range) from reflection (`in_reflection=False`:
    scene linear, ÷0.9 dropped); S-Log3/V-Log as the formula's normalised code values
    (False: mapped legal → full range) from reflection (False: × 0.9); ACESproxy as 10- or
    12-bit codes, divided by 2^bits − 1 unless `out_int=True`; ARRI LogC3 at any exposure index
    `EI` (160–1600), `firmware` ("SUP 3.x", "SUP 2.x") and `method` ("Linear Scene Exposure
    Factor", "Normalised Sensor Signal") of ARRI's tables. Other curves take no options.

    Examples
    --------
    >>> import chromata
    >>> float(chromata.log_encoding(0.18, 'S-Log3').round(6))  # 420 / 1023 (Sony)
    0.410557
    >>> int(chromata.log_encoding(0.18, 'ACESproxy', out_int=True))  # S-2013-001: 426
    426
    >>> float(chromata.log_encoding(0.18, 'ARRI LogC3').round(6))  # EI 800 (ARRI): 0.391007
    0.391007
    """
    name, bits, norm, refl = _log_options(function, bit_depth, out_normalised_code_value, in_reflection)
    logc3 = (int(EI), firmware, method) if name == "ARRI LogC3" else None
    out = _core.curve(as_float64(value, "value"), name, True, bits, norm, refl, logc3)
    if name == "ACESproxy":
        return out.astype(np.int64) if out_int else out / (2**bits - 1)
    return out


def log_decoding(
    value: ArrayLike,
    function: str = "S-Log3",
    bit_depth: int = 10,
    in_normalised_code_value: bool = True,
    out_reflection: bool = True,
    in_int: bool = False,
    *,
    EI: int = 800,
    firmware: str = "SUP 3.x",
    method: str = "Linear Scene Exposure Factor",
) -> NDArray[np.float64]:
    """A log curve's code values → scene linear (the inverse of `log_encoding`, same options).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.log_decoding(420 / 1023, 'S-Log3').round(6))
    0.18
    """
    name, bits, norm, refl = _log_options(function, bit_depth, in_normalised_code_value, out_reflection)
    v = as_float64(value, "value")
    if name == "ACESproxy" and not in_int:
        v = np.asarray(v * (2**bits - 1))
    logc3 = (int(EI), firmware, method) if name == "ARRI LogC3" else None
    return _core.curve(v, name, False, bits, norm, refl, logc3)


def gamma_function(a: ArrayLike, exponent: ArrayLike = 1.0, negative_number_handling: str = "Indeterminate") -> NDArray[np.float64]:
    """a^exponent with colour-science's negative-number handling: "Indeterminate" (the power
    as is: NaN for a non-integer exponent), "Mirror" (sign(a)|a|^p), "Preserve" (a where a ≤ 0),
    "Clamp" (0 where a ≤ 0).

    Examples
    --------
    >>> import chromata
    >>> chromata.gamma_function([-0.25, 0.25], 2.2, 'Preserve').round(6).tolist()
    [-0.25, 0.047366]
    >>> chromata.gamma_function([-0.25, 0.25], 2.2, 'Clamp').round(6).tolist()
    [0.0, 0.047366]
    """
    x, p = as_float64(a, "a"), as_float64(exponent, "exponent")
    if p.ndim == 0:
        # One exponent: the core's vectorised kernel, without a broadcast (numpy's
        # broadcast_arrays was 8 of a single value's 11 µs). The core takes the exponent as one
        # value for many, or in the values' own shape for a single one. (np.ascontiguousarray
        # makes 0-d arrays 1-d: reshaped back, so that a number gives a number.)
        return _core.gamma_function(np.ascontiguousarray(x).reshape(x.shape), p.reshape(x.shape if x.size == 1 else 1), negative_number_handling)
    x, p = np.broadcast_arrays(x, p)
    # (np.ascontiguousarray makes 0-d arrays 1-d: reshape back, so a number gives a number.)
    return _core.gamma_function(np.ascontiguousarray(x).reshape(x.shape), np.ascontiguousarray(p).reshape(p.shape), negative_number_handling)


def ootf_BT2100_PQ(E: ArrayLike) -> NDArray[np.float64]:
    """ITU-R BT.2100 PQ reference OOTF: scene linear E (0–1) → display light F_D (cd/m²),
    F_D = G1886(G709(59.5208 E)) = 100 (1.099 (59.5208 E)^0.45 − 0.099)^2.4.

    Examples
    --------
    >>> import chromata
    >>> float(chromata.ootf_BT2100_PQ(0.1).round(4))  # cd/m²; colour-science: 779.98836083
    779.9884
    """
    return _core.ootf(as_float64(E, "E"), "PQ", False, 0.0, 0.0)


def ootf_inverse_BT2100_PQ(F_D: ArrayLike) -> NDArray[np.float64]:
    """The inverse of `ootf_BT2100_PQ`.

    Examples
    --------
    >>> import chromata
    >>> float(chromata.ootf_inverse_BT2100_PQ(779.98836083).round(6))
    0.1
    """
    return _core.ootf(as_float64(F_D, "F_D"), "PQ", True, 0.0, 0.0)


def _hlg_gamma(L_W: float, gamma: float | None) -> float:
    return 1.2 + 0.42 * np.log10(L_W / 1000.0) if gamma is None else float(gamma)


def _hlg(values: ArrayLike, name: str, inverse: bool, L_B: float, L_W: float, gamma: float | None, method: str) -> NDArray[np.float64]:
    from ._util import resolve_name

    which = resolve_name(method, ("ITU-R BT.2100-1", "ITU-R BT.2100-2"), "BT.2100 revision")
    black = float(L_B) if which == "ITU-R BT.2100-1" else 0.0
    a = as_float64(values, name)
    grey = a.shape[-1:] != (3,)
    rgb = np.stack([a, a, a], axis=-1) if grey else a
    out = _core.ootf(np.ascontiguousarray(rgb), "HLG", inverse, float(L_W), _hlg_gamma(L_W, gamma), black)
    return out[..., 0] if grey else out


def ootf_BT2100_HLG(
    E: ArrayLike, L_B: float = 0.0, L_W: float = 1000.0, gamma: float | None = None, method: str = "ITU-R BT.2100-2"
) -> NDArray[np.float64]:
    """ITU-R BT.2100 HLG reference OOTF on scene RGB `(..., 3)`: F_D = (L_W − L_B) Y_S^(γ−1) E + L_B
    (`method="ITU-R BT.2100-1"`; BT.2100-2, the default, drops the black level L_B), with Y_S from
    BT.2020's luminance weights and the system gamma γ = 1.2 + 0.42 log10(L_W / 1000) unless
    given. colour's single-channel form (a grey) is `E` given as a scalar or `(...)` array,
    returned in the same shape. colour-science's name, arguments and defaults.

    Examples
    --------
    >>> import chromata
    >>> chromata.ootf_BT2100_HLG([0.1, 0.1, 0.1]).round(4).tolist()  # colour-science: 63.0957 each
    [63.0957, 63.0957, 63.0957]
    >>> float(chromata.ootf_BT2100_HLG(0.1, L_B=0.01, method='ITU-R BT.2100-1').round(4))  # colour: 63.1051
    63.1051
    """
    return _hlg(E, "E", False, L_B, L_W, gamma, method)


def ootf_inverse_BT2100_HLG(
    F_D: ArrayLike, L_B: float = 0.0, L_W: float = 1000.0, gamma: float | None = None, method: str = "ITU-R BT.2100-2"
) -> NDArray[np.float64]:
    """The inverse of `ootf_BT2100_HLG` (same arguments).

    Examples
    --------
    >>> import chromata
    >>> chromata.ootf_inverse_BT2100_HLG([63.09573445] * 3).round(6).tolist()
    [0.1, 0.1, 0.1]
    """
    return _hlg(F_D, "F_D", True, L_B, L_W, gamma, method)


def primaries_whitepoint(npm: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The primaries `(3, 2)` and white xy `(2,)` of a normalised primary matrix (RGB → XYZ):
    the chromaticities of its columns and of its row sums (colour-science's name). A column
    without a chromaticity (summing to 0, non-finite) gives NaN.

    Examples
    --------
    >>> import chromata
    >>> p, w = chromata.primaries_whitepoint(chromata.color_space('sRGB').matrix_RGB_to_XYZ)
    >>> p.round(4).tolist(), w.round(4).tolist()
    ([[0.64, 0.33], [0.3, 0.6], [0.15, 0.06]], [0.3127, 0.329])
    """
    m = as_float64(npm, "npm")
    if m.shape != (3, 3):
        raise ValueError(f"npm must be a 3×3 matrix, got shape {m.shape}")
    p, w = _core.primaries_whitepoint(m.tolist())
    return np.array(p), np.array(w)


# -- colour-science's EOTF / OETF / OOTF dispatchers ---------------------------------------------

EOTFS: tuple[str, ...] = (
    "DCDM",
    "DICOM GSDF",
    "ITU-R BT.1886",
    "ITU-R BT.2100 HLG",
    "ITU-R BT.2100 PQ",
    "ITU-T H.273 ST.428-1",
    "SMPTE 240M",
    "ST 2084",
    "sRGB",
)
"""The display curves `eotf` and `eotf_inverse` take (colour-science's `EOTFS` keys)."""

OETFS: tuple[str, ...] = (
    "ARIB STD-B67",
    "Blackmagic Film Generation 5",
    "DaVinci Intermediate",
    "ITU-R BT.2020",
    "ITU-R BT.2100 HLG",
    "ITU-R BT.2100 PQ",
    "ITU-R BT.601",
    "ITU-R BT.709",
    "ITU-T H.273 IEC 61966-2",
    "ITU-T H.273 Log",
    "ITU-T H.273 Log Sqrt",
    "SMPTE 240M",
)
"""The camera curves `oetf` and `oetf_inverse` take (colour-science's `OETFS` keys)."""

OOTFS: tuple[str, ...] = ("ITU-R BT.2100 HLG", "ITU-R BT.2100 PQ")
"""The BT.2100 reference OOTFs `ootf` and `ootf_inverse` take."""

_HLG_OPTIONS: dict[str, Any] = {"L_B": 0.0, "L_W": 1000.0, "gamma": None, "method": "ITU-R BT.2100-2"}


def _curve(
    values: ArrayLike, name: str, encode: bool, clamp_negative: bool = False, divisor: float = 1.0, scale: float = 1.0
) -> NDArray[np.float64]:
    # The core curve on any array-like (numpy arithmetic above may have made a scalar), of
    # max(values, 0) (if clamp_negative) / divisor, times scale: in the curve's own pass, the
    # same bits as numpy's steps without their arrays.
    return _core.curve(as_float64(values, "value"), name, encode, io=(clamp_negative, float(divisor), float(scale)))


def _options(kwargs: dict[str, Any], allowed: dict[str, Any], function: str) -> dict[str, Any]:
    # colour drops keywords a function does not take; a misspelt L_w silently ignored would give
    # a wrong picture, so chromata names it.
    if not kwargs:
        # (the common call: 0.05 against 0.4 µs, a tenth of a small curve call)
        return dict(allowed)
    unknown = sorted(set(kwargs) - set(allowed))
    if unknown:
        from ._util import suggestion

        hint = suggestion(unknown[0], list(allowed)) if allowed else ""
        takes = ", ".join(allowed) or "no options"
        raise TypeError(f"{function!r} takes {takes}; got {', '.join(unknown)}{hint}")
    return {**allowed, **kwargs}


def _resolve(function: str, known: tuple[str, ...], kind: str) -> str:
    from ._util import resolve_name

    return resolve_name(function, known, kind)


def _hlg_beta(L_B: float, L_W: float, gamma: float | None) -> float:
    # BT.2100-2's black level lift: β = √(3 (L_B / L_W)^(1/γ)).
    g = _hlg_gamma(L_W, gamma)
    return float(np.sqrt(3.0 * np.sign(L_B / L_W) * abs(L_B / L_W) ** (1.0 / g)))


def eotf(value: ArrayLike, function: str = "ITU-R BT.1886", **kwargs: Any) -> NDArray[Any]:
    """A display's electro-optical transfer function of `EOTFS`, non-linear signal → display
    light, as colour-science's `eotf` (its names, options and units): "sRGB" and "SMPTE 240M"
    relative; "ITU-R BT.1886" (`L_B=0, L_W=1`: L = a·max(V + b, 0)^2.4); "ST 2084"
    (`L_p=10000`) and "ITU-R BT.2100 PQ" in cd/m²; "ITU-R BT.2100 HLG" (`L_B=0, L_W=1000,
    gamma=None, method="ITU-R BT.2100-2"`, the OOTF of the inverse OETF, on RGB `(..., 3)` or a
    grey); "DCDM" (`in_int=False`: 12-bit codes) in cd/m², X = 52.37·X′^2.6; "DICOM GSDF"
    (`in_int=False`: JND indices 1…1023 rather than ÷ 1023) in cd/m², DICOM PS3.14 Eq. 7-1;
    "ITU-T H.273 ST.428-1" relative to 48 cd/m². Unknown keywords are refused (colour ignores
    them).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.eotf(0.5, 'ITU-R BT.1886').round(8))  # colour-science: 0.18946457
    0.18946457
    >>> float(chromata.eotf(0.508078421517399, 'ST 2084').round(6))  # 100 cd/m²
    100.0
    """
    name = _resolve(function, EOTFS, "EOTF")
    V = as_float64(value, "value")
    if name == "sRGB":
        _options(kwargs, {}, name)
        return _curve(V, "sRGB", False)
    if name == "SMPTE 240M":
        _options(kwargs, {}, name)
        return _curve(V, "SMPTE 240M", False)
    if name == "ITU-R BT.1886":
        o = _options(kwargs, {"L_B": 0.0, "L_W": 1.0}, name)
        return _core.bt1886(V, float(o["L_B"]), float(o["L_W"]), False)
    if name in ("ST 2084", "ITU-R BT.2100 PQ"):
        o = _options(kwargs, {"L_p": 10000.0} if name == "ST 2084" else {}, name)
        return _curve(V, "ST 2084", False, clamp_negative=True, scale=float(o.get("L_p", 10000.0)))
    if name == "ITU-R BT.2100 HLG":
        o = _options(kwargs, _HLG_OPTIONS, name)
        if _hlg_revision(o["method"]) == "ITU-R BT.2100-2":
            beta = _hlg_beta(o["L_B"], o["L_W"], o["gamma"])
            if beta != 0.0:
                V = (1.0 - beta) * V + beta
        return ootf_BT2100_HLG(_curve(V, "HLG", False), o["L_B"], o["L_W"], o["gamma"], o["method"])
    if name == "DICOM GSDF":
        o = _options(kwargs, {"in_int": False}, name)
        return _core.dicom_gsdf(V, False, 1.0 if o["in_int"] else 1023.0)
    if name == "DCDM":
        o = _options(kwargs, {"in_int": False}, name)
        return _curve(V, "ST 428-1", False, divisor=4095.0 if o["in_int"] else 1.0, scale=48.0)
    _options(kwargs, {}, name)  # ITU-T H.273 ST.428-1
    return _curve(V, "ST 428-1", False)


def eotf_inverse(value: ArrayLike, function: str = "ITU-R BT.1886", **kwargs: Any) -> NDArray[Any]:
    """The inverse of `eotf` (display light → signal), same names and options ("DCDM" and
    "DICOM GSDF" take `out_int=False`: 12-bit codes or JND indices, rounded, as integers;
    DICOM's inverse is PS3.14's own fit, Eq. 7-2, which inverts Eq. 7-1 to ~0.001 JND).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.eotf_inverse(100.0, 'ITU-R BT.2100 PQ').round(6))  # colour-science: 0.508078
    0.508078
    """
    name = _resolve(function, EOTFS, "EOTF")
    L = as_float64(value, "value")
    if name in ("sRGB", "SMPTE 240M", "ITU-T H.273 ST.428-1"):
        _options(kwargs, {}, name)
        return _curve(L, "ST 428-1" if name == "ITU-T H.273 ST.428-1" else name, True)
    if name == "ITU-R BT.1886":
        o = _options(kwargs, {"L_B": 0.0, "L_W": 1.0}, name)
        return _core.bt1886(L, float(o["L_B"]), float(o["L_W"]), True)
    if name in ("ST 2084", "ITU-R BT.2100 PQ"):
        o = _options(kwargs, {"L_p": 10000.0} if name == "ST 2084" else {}, name)
        return _curve(L, "ST 2084", True, divisor=float(o.get("L_p", 10000.0)))
    if name == "ITU-R BT.2100 HLG":
        o = _options(kwargs, _HLG_OPTIONS, name)
        E = _curve(ootf_inverse_BT2100_HLG(L, o["L_B"], o["L_W"], o["gamma"], o["method"]), "HLG", True)
        if _hlg_revision(o["method"]) == "ITU-R BT.2100-2":
            beta = _hlg_beta(o["L_B"], o["L_W"], o["gamma"])
            if beta != 0.0:
                E = (E - beta) / (1.0 - beta)
        return E
    if name == "DICOM GSDF":
        o = _options(kwargs, {"out_int": False}, name)
        if o["out_int"]:
            return np.round(_core.dicom_gsdf(L, True, 1.0)).astype(np.int64)
        return _core.dicom_gsdf(L, True, 1023.0)
    o = _options(kwargs, {"out_int": False}, name)  # DCDM
    X = _curve(L, "ST 428-1", True, divisor=48.0)
    return np.round(4095.0 * X).astype(np.int64) if o["out_int"] else X


def _hlg_revision(method: str) -> str:
    from ._util import resolve_name

    return resolve_name(method, ("ITU-R BT.2100-1", "ITU-R BT.2100-2"), "BT.2100 revision")


_OETF_CURVES = {
    "ARIB STD-B67": "ARIB STD-B67",
    "Blackmagic Film Generation 5": "Blackmagic Film Generation 5",
    "DaVinci Intermediate": "DaVinci Intermediate",
    "ITU-R BT.2020": "BT.2020",
    "ITU-R BT.2100 HLG": "HLG",
    "ITU-R BT.601": "BT.709",
    "ITU-R BT.709": "BT.709",
    # H.273 transfer 13 is sRGB with negatives mirrored, as chromata's sRGB curve is.
    "ITU-T H.273 IEC 61966-2": "sRGB",
    "ITU-T H.273 Log": "ITU-T H.273 Log",
    "ITU-T H.273 Log Sqrt": "ITU-T H.273 Log Sqrt",
    "SMPTE 240M": "SMPTE 240M",
}


def _oetf_options(name: str, kwargs: dict[str, Any]) -> None:
    if name == "ARIB STD-B67":
        o = _options(kwargs, {"r": 0.5}, name)
        if float(o["r"]) != 0.5:
            raise ValueError(f"ARIB STD-B67 with r={o['r']} is not implemented; chromata has the standard's r = 0.5")
    elif name == "ITU-R BT.2020":
        o = _options(kwargs, {"is_12_bits_system": False}, name)
        if o["is_12_bits_system"]:
            raise ValueError("the 12-bit constants of ITU-R BT.2020 (α = 1.0993, β = 0.0181) are not implemented; "
                             "chromata has the 10-bit ones (α = 1.099, β = 0.018)")
    else:
        _options(kwargs, {}, name)


def oetf(value: ArrayLike, function: str = "ITU-R BT.709", **kwargs: Any) -> NDArray[Any]:
    """A camera's opto-electronic transfer function of `OETFS`, scene light → signal, as
    colour-science's `oetf`: "ARIB STD-B67" takes E in [0, 12] (0.5·√E, then the logarithm);
    "ITU-R BT.2100 HLG" E in [0, 1]; "ITU-R BT.2100 PQ" is the PQ inverse EOTF of the PQ
    reference OOTF; "ITU-T H.273 Log" and "Log Sqrt" give 0 below their ranges (0.01 and
    √10/1000). ARIB's `r` other than 0.5 and BT.2020's 12-bit constants are refused.

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf(0.18, 'ITU-R BT.709').round(8))  # colour-science: 0.40900773
    0.40900773
    >>> float(chromata.oetf(0.18, 'ITU-T H.273 Log').round(8))  # colour-science: 0.62763625
    0.62763625
    """
    name = _resolve(function, OETFS, "OETF")
    E = as_float64(value, "value")
    if name == "ITU-R BT.2100 PQ":
        _options(kwargs, {}, name)
        return _curve(ootf_BT2100_PQ(E), "ST 2084", True, divisor=10000.0)
    _oetf_options(name, kwargs)
    return _curve(E, _OETF_CURVES[name], True)


def oetf_inverse(value: ArrayLike, function: str = "ITU-R BT.709", **kwargs: Any) -> NDArray[Any]:
    """The inverse of `oetf` (signal → scene light), same names and options.

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf_inverse(0.40900773, 'ITU-R BT.709').round(6))
    0.18
    """
    name = _resolve(function, OETFS, "OETF")
    V = as_float64(value, "value")
    if name == "ITU-R BT.2100 PQ":
        _options(kwargs, {}, name)
        return ootf_inverse_BT2100_PQ(_curve(V, "ST 2084", False, clamp_negative=True, scale=10000.0))
    _oetf_options(name, kwargs)
    return _curve(V, _OETF_CURVES[name], False)


def ootf(value: ArrayLike, function: str = "ITU-R BT.2100 PQ", **kwargs: Any) -> NDArray[np.float64]:
    """A BT.2100 reference OOTF of `OOTFS`: `ootf_BT2100_PQ` (no options) or `ootf_BT2100_HLG`
    (`L_B`, `L_W`, `gamma`, `method`), as colour-science's `ootf`.

    Examples
    --------
    >>> import chromata
    >>> float(chromata.ootf(0.1, 'ITU-R BT.2100 PQ').round(6))  # colour-science: 779.988361
    779.988361
    """
    return _ootf(value, function, kwargs, False)


def ootf_inverse(value: ArrayLike, function: str = "ITU-R BT.2100 PQ", **kwargs: Any) -> NDArray[np.float64]:
    """The inverse of `ootf`, same names and options.

    Examples
    --------
    >>> import chromata
    >>> float(chromata.ootf_inverse(779.98836, 'ITU-R BT.2100 PQ').round(6))
    0.1
    """
    return _ootf(value, function, kwargs, True)


def _ootf(value: ArrayLike, function: str, kwargs: dict[str, Any], inverse: bool) -> NDArray[np.float64]:
    name = _resolve(function, OOTFS, "OOTF")
    if name == "ITU-R BT.2100 PQ":
        _options(kwargs, {}, name)
        return ootf_inverse_BT2100_PQ(value) if inverse else ootf_BT2100_PQ(value)
    o = _options(kwargs, _HLG_OPTIONS, name)
    hlg = ootf_inverse_BT2100_HLG if inverse else ootf_BT2100_HLG
    return hlg(value, o["L_B"], o["L_W"], o["gamma"], o["method"])


# --- colour-science's per-curve names ---------------------------------------------------------------
#
# colour.models' transfer functions named after one curve, with its argument names and defaults,
# each a call of the dispatchers above (the same exact curves). colour's `constants=` overrides a
# standard's constants; chromata's curves are the standards', so a `constants` argument other
# than None is refused (a TypeError), as the dispatchers refuse it.


def _no_constants(constants: Any, name: str) -> None:
    if constants is not None:
        raise TypeError(f"{name}: constants= is not supported (chromata's curves use the standard's own constants)")


def oetf_SMPTE240M(L_c: ArrayLike) -> NDArray[Any]:
    """The SMPTE 240M OETF: `oetf(L_c, "SMPTE 240M")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf_SMPTE240M(0.18))  # colour-science's docstring value
    0.4022857...
    """
    return oetf(L_c, "SMPTE 240M")


def eotf_SMPTE240M(V_r: ArrayLike) -> NDArray[Any]:
    """The SMPTE 240M EOTF: `eotf(V_r, "SMPTE 240M")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.eotf_SMPTE240M(0.402285796753870))  # colour-science's docstring value
    0.1...
    """
    return eotf(V_r, "SMPTE 240M")


def oetf_ARIBSTDB67(E: ArrayLike, r: float = 0.5, constants: None = None) -> NDArray[Any]:
    """The ARIB STD-B67 (hybrid log-gamma) OETF: `oetf(E, "ARIB STD-B67", r=r)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf_ARIBSTDB67(0.18))  # colour-science's docstring value
    0.2121320...
    """
    _no_constants(constants, "oetf_ARIBSTDB67")
    return oetf(E, "ARIB STD-B67", r=r)


def oetf_inverse_ARIBSTDB67(E_p: ArrayLike, r: float = 0.5, constants: None = None) -> NDArray[Any]:
    """The inverse ARIB STD-B67 OETF: `oetf_inverse(E_p, "ARIB STD-B67", r=r)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf_inverse_ARIBSTDB67(0.212132034355964))  # colour-science's docstring value
    0.1799999...
    """
    _no_constants(constants, "oetf_inverse_ARIBSTDB67")
    return oetf_inverse(E_p, "ARIB STD-B67", r=r)


def oetf_BlackmagicFilmGeneration5(x: ArrayLike, constants: None = None) -> NDArray[Any]:
    """The Blackmagic Film Generation 5 OETF: `oetf(x, "Blackmagic Film Generation 5")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf_BlackmagicFilmGeneration5(0.18))  # colour-science's docstring value
    0.3835616...
    """
    _no_constants(constants, "oetf_BlackmagicFilmGeneration5")
    return oetf(x, "Blackmagic Film Generation 5")


def oetf_inverse_BlackmagicFilmGeneration5(y: ArrayLike, constants: None = None) -> NDArray[Any]:
    """The inverse Blackmagic Film Generation 5 OETF: `oetf_inverse(y, "Blackmagic Film Generation 5")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf_inverse_BlackmagicFilmGeneration5(0.38356164383561653))  # colour-science's docstring value
    0.1799999...
    """
    _no_constants(constants, "oetf_inverse_BlackmagicFilmGeneration5")
    return oetf_inverse(y, "Blackmagic Film Generation 5")


def eotf_DCDM(XYZ_p: ArrayLike, in_int: bool = False) -> NDArray[Any]:
    """The DCDM (SMPTE 428-1) EOTF: `eotf(XYZ_p, "DCDM", in_int=in_int)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.eotf_DCDM(0.11281860951766724))  # colour-science's docstring value
    0.18...
    """
    return eotf(XYZ_p, "DCDM", in_int=in_int)


def eotf_inverse_DCDM(XYZ: ArrayLike, out_int: bool = False) -> NDArray[Any]:
    """The inverse DCDM EOTF: `eotf_inverse(XYZ, "DCDM", out_int=out_int)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.eotf_inverse_DCDM(0.18))  # colour-science's docstring value
    0.1128186...
    """
    return eotf_inverse(XYZ, "DCDM", out_int=out_int)


def eotf_DICOMGSDF(J: ArrayLike, in_int: bool = False, constants: None = None) -> NDArray[Any]:
    """The DICOM PS 3.14 grayscale standard display function: `eotf(J, "DICOM GSDF", in_int=in_int)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.eotf_DICOMGSDF(0.500486263438448))  # colour-science's docstring value
    130.0628647...
    """
    _no_constants(constants, "eotf_DICOMGSDF")
    return eotf(J, "DICOM GSDF", in_int=in_int)


def eotf_inverse_DICOMGSDF(L: ArrayLike, out_int: bool = False, constants: None = None) -> NDArray[Any]:
    """The inverse DICOM GSDF: `eotf_inverse(L, "DICOM GSDF", out_int=out_int)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.eotf_inverse_DICOMGSDF(130.0662))  # colour-science's docstring value
    0.5004862...
    """
    _no_constants(constants, "eotf_inverse_DICOMGSDF")
    return eotf_inverse(L, "DICOM GSDF", out_int=out_int)


def oetf_H273_Log(L_c: ArrayLike) -> NDArray[Any]:
    """The ITU-T H.273 logarithmic OETF (100:1 range): `oetf(L_c, "ITU-T H.273 Log")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf_H273_Log(0.18))  # colour-science's docstring value
    0.6276362525516...
    """
    return oetf(L_c, "ITU-T H.273 Log")


def oetf_inverse_H273_Log(V: ArrayLike) -> NDArray[Any]:
    """The inverse ITU-T H.273 logarithmic OETF (100:1 range): `oetf_inverse(V, "ITU-T H.273 Log")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf_inverse_H273_Log(0.6276362525516))  # colour-science's docstring value
    0.17999999...
    """
    return oetf_inverse(V, "ITU-T H.273 Log")


def oetf_H273_LogSqrt(L_c: ArrayLike) -> NDArray[Any]:
    """The ITU-T H.273 logarithmic OETF (100·√10:1 range): `oetf(L_c, "ITU-T H.273 Log Sqrt")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf_H273_LogSqrt(0.18))  # colour-science's docstring value
    0.702109002041...
    """
    return oetf(L_c, "ITU-T H.273 Log Sqrt")


def oetf_inverse_H273_LogSqrt(V: ArrayLike) -> NDArray[Any]:
    """The inverse ITU-T H.273 logarithmic OETF (100·√10:1 range): `oetf_inverse(V, "ITU-T H.273 Log Sqrt")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf_inverse_H273_LogSqrt(0.702109002041))  # colour-science's docstring value
    0.1799999999...
    """
    return oetf_inverse(V, "ITU-T H.273 Log Sqrt")


def oetf_H273_IEC61966_2(L_c: ArrayLike) -> NDArray[Any]:
    """The ITU-T H.273 IEC 61966-2 (extended sRGB) OETF: `oetf(L_c, "ITU-T H.273 IEC 61966-2")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf_H273_IEC61966_2(0.18))  # colour-science's docstring value
    0.4613561295004...
    """
    return oetf(L_c, "ITU-T H.273 IEC 61966-2")


def oetf_inverse_H273_IEC61966_2(V: ArrayLike) -> NDArray[Any]:
    """The inverse ITU-T H.273 IEC 61966-2 (extended sRGB) OETF: `oetf_inverse(V, "ITU-T H.273 IEC 61966-2")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf_inverse_H273_IEC61966_2(0.461356129500))  # colour-science's docstring value
    0.1799999999...
    """
    return oetf_inverse(V, "ITU-T H.273 IEC 61966-2")


def eotf_H273_ST428_1(V: ArrayLike) -> NDArray[Any]:
    """The ITU-T H.273 ST.428-1 EOTF: `eotf(V, "ITU-T H.273 ST.428-1")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.eotf_H273_ST428_1(0.5000483377172))  # colour-science's docstring value
    0.1799999...
    """
    return eotf(V, "ITU-T H.273 ST.428-1")


def eotf_inverse_H273_ST428_1(L_o: ArrayLike) -> NDArray[Any]:
    """The inverse ITU-T H.273 ST.428-1 EOTF: `eotf_inverse(L_o, "ITU-T H.273 ST.428-1")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.eotf_inverse_H273_ST428_1(0.18))  # colour-science's docstring value
    0.5000483...
    """
    return eotf_inverse(L_o, "ITU-T H.273 ST.428-1")


def eotf_BT1886(V: ArrayLike, L_B: float = 0, L_W: float = 1) -> NDArray[Any]:
    """The ITU-R BT.1886 EOTF: `eotf(V, "ITU-R BT.1886", L_B=L_B, L_W=L_W)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.eotf_BT1886(0.409007728864150))  # colour-science's docstring value
    0.1169918...
    """
    return eotf(V, "ITU-R BT.1886", L_B=L_B, L_W=L_W)


def eotf_inverse_BT1886(L: ArrayLike, L_B: float = 0, L_W: float = 1) -> NDArray[Any]:
    """The inverse ITU-R BT.1886 EOTF: `eotf_inverse(L, "ITU-R BT.1886", L_B=L_B, L_W=L_W)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.eotf_inverse_BT1886(0.11699185725296059))  # colour-science's docstring value
    0.4090077...
    """
    return eotf_inverse(L, "ITU-R BT.1886", L_B=L_B, L_W=L_W)


def eotf_ST2084(N: ArrayLike, L_p: float = 10000, constants: None = None) -> NDArray[Any]:
    """The SMPTE ST 2084 (PQ) EOTF, in cd/m²: `eotf(N, "ST 2084", L_p=L_p)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.eotf_ST2084(0.508078421517399))  # colour-science's docstring value
    100.0000000...
    """
    _no_constants(constants, "eotf_ST2084")
    return eotf(N, "ST 2084", L_p=L_p)


def eotf_inverse_ST2084(C: ArrayLike, L_p: float = 10000, constants: None = None) -> NDArray[Any]:
    """The inverse SMPTE ST 2084 EOTF, from cd/m²: `eotf_inverse(C, "ST 2084", L_p=L_p)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.eotf_inverse_ST2084(100))  # colour-science's docstring value
    0.5080784...
    """
    _no_constants(constants, "eotf_inverse_ST2084")
    return eotf_inverse(C, "ST 2084", L_p=L_p)


def oetf_BT2100_PQ(E: ArrayLike) -> NDArray[Any]:
    """The ITU-R BT.2100 PQ OETF: `oetf(E, "ITU-R BT.2100 PQ")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf_BT2100_PQ(0.1))  # colour-science's docstring value
    0.7247698...
    """
    return oetf(E, "ITU-R BT.2100 PQ")


def oetf_inverse_BT2100_PQ(E_p: ArrayLike) -> NDArray[Any]:
    """The inverse ITU-R BT.2100 PQ OETF: `oetf_inverse(E_p, "ITU-R BT.2100 PQ")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf_inverse_BT2100_PQ(0.724769816665726))  # colour-science's docstring value
    0.0999999...
    """
    return oetf_inverse(E_p, "ITU-R BT.2100 PQ")


def eotf_BT2100_PQ(E_p: ArrayLike) -> NDArray[Any]:
    """The ITU-R BT.2100 PQ EOTF, in cd/m²: `eotf(E_p, "ITU-R BT.2100 PQ")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.eotf_BT2100_PQ(0.724769816665726))  # colour-science's docstring value
    779.9883608...
    """
    return eotf(E_p, "ITU-R BT.2100 PQ")


def eotf_inverse_BT2100_PQ(F_D: ArrayLike) -> NDArray[Any]:
    """The inverse ITU-R BT.2100 PQ EOTF: `eotf_inverse(F_D, "ITU-R BT.2100 PQ")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.eotf_inverse_BT2100_PQ(779.988360834085370))  # colour-science's docstring value
    0.7247698...
    """
    return eotf_inverse(F_D, "ITU-R BT.2100 PQ")


def oetf_BT2100_HLG(E: ArrayLike, constants: None = None) -> NDArray[Any]:
    """The ITU-R BT.2100 HLG OETF: `oetf(E, "ITU-R BT.2100 HLG")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf_BT2100_HLG(0.18 / 12))  # colour-science's docstring value
    0.2121320...
    """
    _no_constants(constants, "oetf_BT2100_HLG")
    return oetf(E, "ITU-R BT.2100 HLG")


def oetf_inverse_BT2100_HLG(E_p: ArrayLike, constants: None = None) -> NDArray[Any]:
    """The inverse ITU-R BT.2100 HLG OETF: `oetf_inverse(E_p, "ITU-R BT.2100 HLG")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf_inverse_BT2100_HLG(0.212132034355964))  # colour-science's docstring value
    0.0149999...
    """
    _no_constants(constants, "oetf_inverse_BT2100_HLG")
    return oetf_inverse(E_p, "ITU-R BT.2100 HLG")


def eotf_BT2100_HLG(E_p: ArrayLike, L_B: float = 0, L_W: float = 1000, gamma: float | None = None, constants: None = None, method: str = "ITU-R BT.2100-2") -> NDArray[Any]:
    """The ITU-R BT.2100 HLG EOTF (its OOTF on the inverse OETF), in cd/m²: `eotf(E_p, "ITU-R BT.2100 HLG", L_B=L_B, L_W=L_W, gamma=gamma, method=method)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.eotf_BT2100_HLG(0.212132034355964))  # colour-science's docstring value
    6.4760398...
    """
    _no_constants(constants, "eotf_BT2100_HLG")
    return eotf(E_p, "ITU-R BT.2100 HLG", L_B=L_B, L_W=L_W, gamma=gamma, method=method)


def eotf_inverse_BT2100_HLG(F_D: ArrayLike, L_B: float = 0, L_W: float = 1000, gamma: float | None = None, constants: None = None, method: str = "ITU-R BT.2100-2") -> NDArray[Any]:
    """The inverse ITU-R BT.2100 HLG EOTF: `eotf_inverse(F_D, "ITU-R BT.2100 HLG", L_B=L_B, L_W=L_W, gamma=gamma, method=method)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.eotf_inverse_BT2100_HLG(6.476039825649814))  # colour-science's docstring value
    0.2121320...
    """
    _no_constants(constants, "eotf_inverse_BT2100_HLG")
    return eotf_inverse(F_D, "ITU-R BT.2100 HLG", L_B=L_B, L_W=L_W, gamma=gamma, method=method)


def oetf_BT601(L: ArrayLike) -> NDArray[Any]:
    """The ITU-R BT.601 OETF: `oetf(L, "ITU-R BT.601")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf_BT601(0.18))  # colour-science's docstring value
    0.4090077...
    """
    return oetf(L, "ITU-R BT.601")


def oetf_inverse_BT601(E: ArrayLike) -> NDArray[Any]:
    """The inverse ITU-R BT.601 OETF: `oetf_inverse(E, "ITU-R BT.601")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf_inverse_BT601(0.409007728864150))  # colour-science's docstring value
    0.1...
    """
    return oetf_inverse(E, "ITU-R BT.601")


def oetf_BT709(L: ArrayLike) -> NDArray[Any]:
    """The ITU-R BT.709 OETF: `oetf(L, "ITU-R BT.709")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf_BT709(0.18))  # colour-science's docstring value
    0.4090077...
    """
    return oetf(L, "ITU-R BT.709")


def oetf_inverse_BT709(V: ArrayLike) -> NDArray[Any]:
    """The inverse ITU-R BT.709 OETF: `oetf_inverse(V, "ITU-R BT.709")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf_inverse_BT709(0.409007728864150))  # colour-science's docstring value
    0.1...
    """
    return oetf_inverse(V, "ITU-R BT.709")


def oetf_BT2020(E: ArrayLike, is_12_bits_system: bool = False, constants: None = None) -> NDArray[Any]:
    """The ITU-R BT.2020 OETF: `oetf(E, "ITU-R BT.2020", is_12_bits_system=is_12_bits_system)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf_BT2020(0.18))  # colour-science's docstring value
    0.4090077...
    """
    _no_constants(constants, "oetf_BT2020")
    return oetf(E, "ITU-R BT.2020", is_12_bits_system=is_12_bits_system)


def oetf_inverse_BT2020(E_p: ArrayLike, is_12_bits_system: bool = False, constants: None = None) -> NDArray[Any]:
    """The inverse ITU-R BT.2020 OETF: `oetf_inverse(E_p, "ITU-R BT.2020", is_12_bits_system=is_12_bits_system)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf_inverse_BT2020(0.705515089922121))  # colour-science's docstring value
    0.4999999...
    """
    _no_constants(constants, "oetf_inverse_BT2020")
    return oetf_inverse(E_p, "ITU-R BT.2020", is_12_bits_system=is_12_bits_system)


def eotf_sRGB(V: ArrayLike) -> NDArray[Any]:
    """The IEC 61966-2-1 sRGB EOTF: `eotf(V, "sRGB")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.eotf_sRGB(0.461356129500442))  # colour-science's docstring value
    0.1...
    """
    return eotf(V, "sRGB")


def eotf_inverse_sRGB(L: ArrayLike) -> NDArray[Any]:
    """The inverse IEC 61966-2-1 sRGB EOTF: `eotf_inverse(L, "sRGB")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.eotf_inverse_sRGB(0.18))  # colour-science's docstring value
    0.4613561...
    """
    return eotf_inverse(L, "sRGB")


def oetf_DaVinciIntermediate(L: ArrayLike, constants: None = None) -> NDArray[Any]:
    """The DaVinci Intermediate OETF: `oetf(L, "DaVinci Intermediate")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf_DaVinciIntermediate(0.18))  # colour-science's docstring value
    0.3360432...
    """
    _no_constants(constants, "oetf_DaVinciIntermediate")
    return oetf(L, "DaVinci Intermediate")


def oetf_inverse_DaVinciIntermediate(V: ArrayLike, constants: None = None) -> NDArray[Any]:
    """The inverse DaVinci Intermediate OETF: `oetf_inverse(V, "DaVinci Intermediate")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.oetf_inverse_DaVinciIntermediate(0.336043272384855))  # colour-science's docstring value
    0.1799999...
    """
    _no_constants(constants, "oetf_inverse_DaVinciIntermediate")
    return oetf_inverse(V, "DaVinci Intermediate")


def log_encoding_ACEScc(lin_AP1: ArrayLike) -> NDArray[Any]:
    """The ACEScc log encoding (Academy S-2014-003): `log_encoding(lin_AP1, "ACEScc")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.log_encoding_ACEScc(0.18))  # colour-science's docstring value
    0.4135884...
    """
    return log_encoding(lin_AP1, "ACEScc")


def log_decoding_ACEScc(ACEScc: ArrayLike) -> NDArray[Any]:
    """The ACEScc log decoding: `log_decoding(ACEScc, "ACEScc")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.log_decoding_ACEScc(0.413588402492442))  # colour-science's docstring value
    0.1799999...
    """
    return log_decoding(ACEScc, "ACEScc")


def log_encoding_ACEScct(lin_AP1: ArrayLike, constants: None = None) -> NDArray[Any]:
    """The ACEScct log encoding (Academy S-2016-001): `log_encoding(lin_AP1, "ACEScct")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.log_encoding_ACEScct(0.18))  # colour-science's docstring value
    0.4135884...
    """
    _no_constants(constants, "log_encoding_ACEScct")
    return log_encoding(lin_AP1, "ACEScct")


def log_decoding_ACEScct(ACEScct: ArrayLike, constants: None = None) -> NDArray[Any]:
    """The ACEScct log decoding: `log_decoding(ACEScct, "ACEScct")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.log_decoding_ACEScct(0.413588402492442))  # colour-science's docstring value
    0.1799999...
    """
    _no_constants(constants, "log_decoding_ACEScct")
    return log_decoding(ACEScct, "ACEScct")


def log_encoding_ACESproxy(lin_AP1: ArrayLike, bit_depth: int = 10, out_int: bool = False, constants: None = None) -> NDArray[Any]:
    """The ACESproxy log encoding (Academy S-2013-001), 10 or 12 bits: `log_encoding(lin_AP1, "ACESproxy", bit_depth, out_int=out_int)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.log_encoding_ACESproxy(0.18))  # colour-science's docstring value
    0.4164222...
    """
    _no_constants(constants, "log_encoding_ACESproxy")
    return log_encoding(lin_AP1, "ACESproxy", bit_depth, out_int=out_int)


def log_decoding_ACESproxy(ACESproxy: ArrayLike, bit_depth: int = 10, in_int: bool = False, constants: None = None) -> NDArray[Any]:
    """The ACESproxy log decoding: `log_decoding(ACESproxy, "ACESproxy", bit_depth, in_int=in_int)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.log_decoding_ACESproxy(0.416422287390029))  # colour-science's docstring value
    0.1...
    """
    _no_constants(constants, "log_decoding_ACESproxy")
    return log_decoding(ACESproxy, "ACESproxy", bit_depth, in_int=in_int)


def log_encoding_ARRILogC3(x: ArrayLike, firmware: str = "SUP 3.x", method: str = "Linear Scene Exposure Factor", EI: int = 800) -> NDArray[Any]:
    """The ARRI LogC3 log encoding: `log_encoding(x, "ARRI LogC3", EI=EI, firmware=firmware, method=method)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.log_encoding_ARRILogC3(0.18))  # colour-science's docstring value
    0.3910068...
    """
    return log_encoding(x, "ARRI LogC3", EI=EI, firmware=firmware, method=method)


def log_decoding_ARRILogC3(t: ArrayLike, firmware: str = "SUP 3.x", method: str = "Linear Scene Exposure Factor", EI: int = 800) -> NDArray[Any]:
    """The ARRI LogC3 log decoding: `log_decoding(t, "ARRI LogC3", EI=EI, firmware=firmware, method=method)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.log_decoding_ARRILogC3(0.391006832034084))  # colour-science's docstring value
    0.18...
    """
    return log_decoding(t, "ARRI LogC3", EI=EI, firmware=firmware, method=method)


def log_encoding_ARRILogC4(E_scene: ArrayLike, constants: None = None) -> NDArray[Any]:
    """The ARRI LogC4 log encoding: `log_encoding(E_scene, "ARRI LogC4")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.log_encoding_ARRILogC4(0.18))  # colour-science's docstring value
    0.2783958...
    """
    _no_constants(constants, "log_encoding_ARRILogC4")
    return log_encoding(E_scene, "ARRI LogC4")


def log_decoding_ARRILogC4(E_p: ArrayLike, constants: None = None) -> NDArray[Any]:
    """The ARRI LogC4 log decoding: `log_decoding(E_p, "ARRI LogC4")` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> round(float(chromata.log_decoding_ARRILogC4(0.27839583654826527)), 12)  # colour-science's docstring: 0.18...
    0.18
    """
    _no_constants(constants, "log_decoding_ARRILogC4")
    return log_decoding(E_p, "ARRI LogC4")


def log_encoding_SLog(x: ArrayLike, bit_depth: int = 10, out_normalised_code_value: bool = True, in_reflection: bool = True) -> NDArray[Any]:
    """The Sony S-Log log encoding: `log_encoding(x, "S-Log", bit_depth, out_normalised_code_value, in_reflection)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.log_encoding_SLog(0.18))  # colour-science's docstring value
    0.3849708...
    """
    return log_encoding(x, "S-Log", bit_depth, out_normalised_code_value, in_reflection)


def log_decoding_SLog(y: ArrayLike, bit_depth: int = 10, in_normalised_code_value: bool = True, out_reflection: bool = True) -> NDArray[Any]:
    """The Sony S-Log log decoding: `log_decoding(y, "S-Log", bit_depth, in_normalised_code_value, out_reflection)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.log_decoding_SLog(0.384970815928670))  # colour-science's docstring value
    0.1...
    """
    return log_decoding(y, "S-Log", bit_depth, in_normalised_code_value, out_reflection)


def log_encoding_SLog2(x: ArrayLike, bit_depth: int = 10, out_normalised_code_value: bool = True, in_reflection: bool = True) -> NDArray[Any]:
    """The Sony S-Log2 log encoding: `log_encoding(x, "S-Log2", bit_depth, out_normalised_code_value, in_reflection)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.log_encoding_SLog2(0.18))  # colour-science's docstring value
    0.3395325...
    """
    return log_encoding(x, "S-Log2", bit_depth, out_normalised_code_value, in_reflection)


def log_decoding_SLog2(y: ArrayLike, bit_depth: int = 10, in_normalised_code_value: bool = True, out_reflection: bool = True) -> NDArray[Any]:
    """The Sony S-Log2 log decoding: `log_decoding(y, "S-Log2", bit_depth, in_normalised_code_value, out_reflection)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.log_decoding_SLog2(0.339532524633774))  # colour-science's docstring value
    0.1...
    """
    return log_decoding(y, "S-Log2", bit_depth, in_normalised_code_value, out_reflection)


def log_encoding_SLog3(x: ArrayLike, bit_depth: int = 10, out_normalised_code_value: bool = True, in_reflection: bool = True) -> NDArray[Any]:
    """The Sony S-Log3 log encoding: `log_encoding(x, "S-Log3", bit_depth, out_normalised_code_value, in_reflection)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.log_encoding_SLog3(0.18))  # colour-science's docstring value
    0.4105571...
    """
    return log_encoding(x, "S-Log3", bit_depth, out_normalised_code_value, in_reflection)


def log_decoding_SLog3(y: ArrayLike, bit_depth: int = 10, in_normalised_code_value: bool = True, out_reflection: bool = True) -> NDArray[Any]:
    """The Sony S-Log3 log decoding: `log_decoding(y, "S-Log3", bit_depth, in_normalised_code_value, out_reflection)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.log_decoding_SLog3(0.410557184750733))  # colour-science's docstring value
    0.1...
    """
    return log_decoding(y, "S-Log3", bit_depth, in_normalised_code_value, out_reflection)


def log_encoding_VLog(L_in: ArrayLike, bit_depth: int = 10, out_normalised_code_value: bool = True, in_reflection: bool = True, constants: None = None) -> NDArray[Any]:
    """The Panasonic V-Log log encoding: `log_encoding(L_in, "V-Log", bit_depth, out_normalised_code_value, in_reflection)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.log_encoding_VLog(0.18))  # colour-science's docstring value
    0.4233114...
    """
    _no_constants(constants, "log_encoding_VLog")
    return log_encoding(L_in, "V-Log", bit_depth, out_normalised_code_value, in_reflection)


def log_decoding_VLog(V_out: ArrayLike, bit_depth: int = 10, in_normalised_code_value: bool = True, out_reflection: bool = True, constants: None = None) -> NDArray[Any]:
    """The Panasonic V-Log log decoding: `log_decoding(V_out, "V-Log", bit_depth, in_normalised_code_value, out_reflection)` (colour-science's name and arguments).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.log_decoding_VLog(0.423311448760136))  # colour-science's docstring value
    0.1799999...
    """
    _no_constants(constants, "log_decoding_VLog")
    return log_decoding(V_out, "V-Log", bit_depth, in_normalised_code_value, out_reflection)
