"""Spectrum from colour: spectra that reproduce an RGB colour, never negative where the method
promises it, with the achieved colour error reported.

Forward model (`sd_to_RGB`): a reflectance lit by the space's white illuminant (CIE D65 for the
D65 spaces, D50 for ProPhoto RGB, CIE daylight at 6000 K for the ACES white, E for XYZ and CIE
RGB), seen by the CIE 1931 2° observer through the library's own integration (CIE 015 1 nm
summation), Bradford-adapted from the illuminant's exact white to the space's nominal white,
then XYZ → linear RGB. A flat reflectance of 1 gives (1, 1, 1) to 1e-12 in every built-in space.
An emission E(λ) is seen as the reflectance E/S. All RGB here is *linear* (decode first).

Methods (`UPSAMPLING_METHODS`):

- "Jakob 2019" (default): sigmoid of a quadratic polynomial (Jakob & Hanika 2019) from a
  3 × 64³ coefficient table (`Jakob2019Table`, built on first use and cached in the user cache
  directory); `exact=True` refines each colour by its own solve. Reflectances in (0, 1).
- "Glassner 1989": three basis functions, by default unit samples at 450, 550, 610 nm
  (`basis=` to give your own three spectra on `wavelengths`); exact colour, may be negative —
  flagged, never clipped.
- "Smits 1999": Smits' seven piecewise spectra.
- "Mallett 2019": three basis spectra, regenerated for this forward model by a linear
  programme; sRGB only (infeasible for wider spaces, which raises ValueError).
- "Meng 2015": the smoothest spectrum that reproduces the colour, ≥ 0 (and ≤ 1 for
  reflectances).

`kind="emission"`: any chromaticity inside the spectral locus at any luminance, non-negative.
With Jakob 2019, `emission="full"` (default) fits S(λ)·exp(quadratic) to the colour's
chromaticity and luminance; `emission="pbrt"` scales a reflectance fit of RGB/(2·max) by
2·max·S(λ), as pbrt-v4 and Mitsuba do (for parity; it cannot reach saturated colours). Other
methods make emission S(λ)·(their reflectance-type solution).
"""

from __future__ import annotations

import functools
import hashlib
import os
import pathlib
import threading
import warnings
from typing import Any, Callable, Sequence

try:
    import fcntl
except ImportError:  # Windows: no cross-process lock, only atomic writes
    fcntl = None  # type: ignore[assignment]

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _core
from ._util import ChromataWarning, as_float64, as_wavelengths, resolve_name
from .colorimetry import JND_CIE1976
from .rgb import ColorSpace, color_space
from .spectral import Spectrum, as_spectrum

__all__ = [
    "UPSAMPLING_METHODS",
    "Jakob2019Table",
    "RGB_to_sd",
    "sd_to_RGB",
    "sigmoid_polynomial",
    "is_reflectance_reachable",
    "XYZ_to_sd_Otsu2018",
    "RGB_to_sd_Smits1999",
    "XYZ_to_RGB_Smits1999",
    "RGB_to_sd_Mallett2019",
    "MSDS_BASIS_FUNCTIONS_sRGB_MALLETT2019",
    "SPECTRAL_SHAPE_sRGB_MALLETT2019",
    "sd_Jakob2019",
    "XYZ_to_sd_Meng2015",
    "XYZ_to_sd_Jakob2019",
    "find_coefficients_Jakob2019",
    "XYZ_to_sd",
    "XYZ_TO_SD_METHODS",
]

UPSAMPLING_METHODS: tuple[str, ...] = ("Jakob 2019", "Glassner 1989", "Smits 1999", "Mallett 2019", "Meng 2015")

DEFAULT_WAVELENGTHS = np.arange(360.0, 831.0, 5.0)
"""The default output grid: 360–830 nm in 5 nm steps."""


def _space_arg(cs: ColorSpace) -> tuple[str, list[list[float]], list[float], str]:
    return (cs.name, cs.primaries.tolist(), cs.white.tolist(), cs.transfer)


def sigmoid_polynomial(coefficients: ArrayLike, wavelengths: ArrayLike) -> NDArray[np.float64]:
    """σ(c0·λ² + c1·λ + c2) with σ(x) = ½ + x/(2√(1 + x²)), λ in nm: coefficients `(..., 3)` →
    values `(..., n)`.

    Examples
    --------
    >>> from chromata.upsampling import sigmoid_polynomial
    >>> sigmoid_polynomial([0.0, 0.0, 0.0], [400.0, 700.0]).tolist()  # S(0) = 1/2 everywhere
    [0.5, 0.5]
    """
    wl = as_wavelengths(as_float64(wavelengths, "wavelengths").ravel())
    return np.asarray(_core.sigmoid_polynomial(as_float64(coefficients, "coefficients"), wl.tolist()))


class Jakob2019Table:
    """A Jakob & Hanika (2019) coefficient table for one colour space.

    `Jakob2019Table.build(color_space, resolution=64)` fits 3·res³ colours (multi-threaded,
    identical bytes for any thread count; about 2.5 s for sRGB at 64 on 2 cores). `.save(path)`
    writes a versioned, checksummed binary atomically; `Jakob2019Table.load(path)` reads it (a
    corrupt or truncated file raises ValueError). `.coefficients(RGB)` looks up coefficients (nm)
    by trilinear interpolation; greys get the exact closed form.

    Examples
    --------
    >>> from chromata.upsampling import Jakob2019Table
    >>> table = Jakob2019Table.build('sRGB', resolution=8)
    >>> table.coefficients([[0.5, 0.5, 0.5]]).shape
    (1, 3)
    """

    def __init__(self, native: Any) -> None:
        self._native = native

    @classmethod
    def build(
        cls, color_space: str | ColorSpace = "sRGB", resolution: int = 64, progress: Callable[[int, int], Any] | None = None
    ) -> "Jakob2019Table":
        """Builds the table of `color_space` at `resolution`³ nodes per lightness slice
        (multi-threaded, 3–12 s at 64 on two cores; the same bytes for any thread count).
        `progress(done, total)` is called from the worker threads, at most ~200 times, as
        the 3·resolution² continuation chains finish (for a progress bar).

        Examples
        --------
        >>> from chromata.upsampling import Jakob2019Table
        >>> calls = []
        >>> table = Jakob2019Table.build("sRGB", resolution=8, progress=lambda done, total: calls.append(total))
        >>> table.resolution, calls[-1]
        (8, 192)
        """
        cs = _space(color_space)
        return cls(_core.JakobTable.build(_space_arg(cs), int(resolution), progress))

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> "Jakob2019Table":
        """Reads a table written by `save` (a corrupt, truncated or foreign file is a
        ValueError naming it).

        Examples
        --------
        >>> import os, tempfile
        >>> from chromata.upsampling import Jakob2019Table
        >>> path = os.path.join(tempfile.mkdtemp(), "srgb8.bin")
        >>> Jakob2019Table.build("sRGB", resolution=8).save(path)
        >>> Jakob2019Table.load(path).resolution
        8
        """
        return cls(_core.JakobTable.load(os.fspath(path)))

    def save(self, path: str | os.PathLike[str], overwrite: bool = False) -> None:
        """Writes the table atomically (a unique temporary, fsynced, renamed); an existing
        file is kept unless `overwrite=True` (FileExistsError).

        Examples
        --------
        >>> import os, tempfile
        >>> from chromata.upsampling import Jakob2019Table
        >>> table, path = Jakob2019Table.build("sRGB", resolution=4), os.path.join(tempfile.mkdtemp(), "t.bin")
        >>> table.save(path)
        >>> table.save(path)
        Traceback (most recent call last):
        FileExistsError: ...: file exists; pass overwrite=True to replace it
        """
        if not overwrite and os.path.exists(path):
            raise FileExistsError(f"{os.fspath(path)}: file exists; pass overwrite=True to replace it")
        self._native.save(os.fspath(path), overwrite)

    @property
    def resolution(self) -> int:
        return int(self._native.resolution)

    @property
    def scale(self) -> NDArray[np.float64]:
        """The lightness axis' nodes, smoothstep(smoothstep(k / (resolution − 1))) for
        k = 0 … resolution − 1 (Jakob & Hanika 2019; colour-science's `lightness_scale`), as the
        table stores them (float32).

        Examples
        --------
        >>> from chromata.upsampling import Jakob2019Table
        >>> Jakob2019Table.build("sRGB", resolution=4).scale.round(6).tolist()
        [0.0, 0.166794, 0.833206, 1.0]
        """
        return np.array(self._native.scale)

    @property
    def color_space(self) -> ColorSpace:
        name, primaries, white, transfer = self._native.space
        return ColorSpace(name, primaries, white, transfer)

    def coefficients(self, RGB: ArrayLike) -> NDArray[np.float64]:
        """Sigmoid-polynomial coefficients (nm) `(..., 3)` for linear RGB `(..., 3)`, by trilinear
        lookup in float32 (NaN for non-finite input; greys by the closed form; see the guide)."""
        return np.asarray(self._native.coefficients(as_float64(RGB, "RGB")))

    def __repr__(self) -> str:
        return f"Jakob2019Table({self.color_space.name!r}, resolution={self.resolution})"


def _space(cs: str | ColorSpace) -> ColorSpace:
    return color_space(cs)


def _cache_dir() -> pathlib.Path:
    env = os.environ.get("CHROMATA_CACHE_DIR")
    if env:
        return pathlib.Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return pathlib.Path(base) / "chromata"


_TABLES: dict[tuple[ColorSpace, int], Jakob2019Table] = {}
_TABLE_LOCKS: dict[tuple[ColorSpace, int], threading.Lock] = {}
_TABLE_LOCKS_GUARD = threading.Lock()


def _reset_locks_in_child() -> None:
    # A lock held by another thread at fork time would never be released in the child.
    global _TABLE_LOCKS_GUARD
    _TABLE_LOCKS_GUARD = threading.Lock()
    _TABLE_LOCKS.clear()


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_reset_locks_in_child)


# Set by the command line: called as (space name, resolution, cache path) when a default table
# is about to be built (first use), returning a `progress(done, total)` callable (with an
# optional `close()`) or None. The library itself stays silent.
FIRST_BUILD_PROGRESS: Callable[[str, int, Any], Any] | None = None


def _default_table(cs: ColorSpace, resolution: int = 64) -> Jakob2019Table:
    """The default table of a space: built once per process (other threads wait for it), and
    cached on disk, where one process builds it while others wait on a file lock and then load
    it (the file is written atomically, so a reader never sees half a table)."""
    key = (cs, resolution)
    table = _TABLES.get(key)
    if table is not None:
        return table
    with _TABLE_LOCKS_GUARD:
        lock = _TABLE_LOCKS.setdefault(key, threading.Lock())
    with lock:
        table = _TABLES.get(key)
        if table is None:
            table = _TABLES[key] = _load_or_build(cs, resolution)
    return table


def _load_or_build(cs: ColorSpace, resolution: int) -> Jakob2019Table:
    digest = hashlib.sha256(repr((_space_arg(cs), resolution, "v1")).encode()).hexdigest()[:16]
    slug = "".join(ch if ch.isalnum() else "-" for ch in cs.name)
    path = _cache_dir() / f"jakob2019-{slug}-{resolution}-{digest}.bin"

    def load() -> Jakob2019Table | None:
        if not path.exists():
            return None
        try:
            return Jakob2019Table.load(path)
        except (ValueError, OSError):
            return None  # a stale or corrupt cache file is rebuilt

    table = load()
    if table is not None:
        return table
    lock_file = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        lock_file = open(path.with_suffix(".lock"), "a+b")  # noqa: SIM115 (held while building)
        if fcntl is not None:
            fcntl.flock(lock_file.fileno(), fcntl.LOCK_EX)
        table = load()  # another process may have built it while we waited
    except OSError:
        pass  # an unwritable cache only costs a rebuild
    try:
        if table is None:
            progress = FIRST_BUILD_PROGRESS(cs.name, resolution, path) if FIRST_BUILD_PROGRESS is not None else None
            try:
                table = Jakob2019Table.build(cs, resolution, progress)
            finally:
                getattr(progress, "close", lambda: None)()
            try:
                table.save(path, overwrite=True)
            except OSError:
                pass
        return table
    finally:
        if lock_file is not None:
            lock_file.close()  # releases the lock


def RGB_to_sd(
    RGB: ArrayLike,
    color_space: str | ColorSpace = "sRGB",
    method: str = "Jakob 2019",
    kind: str = "reflectance",
    wavelengths: ArrayLike | None = None,
    exact: bool = False,
    *,
    strict: bool = False,
    emission: str = "full",
    table: Jakob2019Table | None = None,
    basis: ArrayLike | None = None,
    return_error: bool = False,
) -> Any:
    """A spectrum whose colour is the linear RGB `(..., 3)` in `color_space`: a Spectrum with
    values `(..., n)` on `wavelengths` (default 360–830 nm, 5 nm).

    A reflectance that no physical surface can have (outside the object-colour solid, see
    `is_reflectance_reachable`) gets the spectrum nearest to it in CIELAB that the method
    reaches; a `ChromataWarning` reports how many and the largest ΔE2000, or, with
    `strict=True`, a ValueError is raised. `return_error=True` also returns the achieved ΔE2000
    per colour. NaN or infinite RGB gives NaN spectra. Glassner's negative spectra are flagged
    by a warning. See the module documentation for methods and kinds.

    Examples
    --------
    >>> import chromata
    >>> sd = chromata.RGB_to_sd([0.2, 0.5, 0.3], 'sRGB', 'Smits 1999')
    >>> bool((sd.values >= 0).all())  # never negative
    True
    >>> chromata.sd_to_RGB(sd, 'sRGB').round(3).tolist()  # reproduces the colour
    [0.21, 0.5, 0.319]
    """
    cs = _space(color_space)
    name = _core_method_name(method)
    rgb = as_float64(RGB, "RGB")
    if rgb.shape[-1:] != (3,):
        raise ValueError(f"RGB must have shape (..., 3), got {rgb.shape}")
    wl = DEFAULT_WAVELENGTHS if wavelengths is None else as_wavelengths(wavelengths)
    if wl.ndim != 1:
        raise ValueError(f"wavelengths must be 1-D, got shape {wl.shape}")
    _core.validate_wavelengths(np.ascontiguousarray(wl))
    kind_key = resolve_name(kind, ("reflectance", "emission"), "kind")
    if strict and kind_key == "reflectance":
        reach = is_reflectance_reachable(rgb, cs)
        finite = np.all(np.isfinite(rgb), axis=-1)
        if np.any(~reach & finite):
            raise ValueError(
                f"{int(np.sum(~reach & finite))} of the colours cannot be a reflectance in {cs.name} "
                "(outside the object-colour solid of its illuminant); strict=False returns the nearest spectra"
            )
    native_table = None
    if name == "Jakob 2019":
        if table is not None and not isinstance(table, Jakob2019Table):
            raise TypeError(f"table must be a Jakob2019Table (from Jakob2019Table.build or .load), got {type(table).__name__}")
        t = table if table is not None else _default_table(cs)
        if t.color_space != cs and table is not None:
            raise ValueError(f"the table is for {t.color_space.name}, not {cs.name}")
        native_table = t._native
    basis_arg = None
    if basis is not None:
        if name != "Glassner 1989":
            raise TypeError("basis= is for the Glassner 1989 method")
        b = as_float64(basis, "basis")
        if b.shape != (3, wl.size):
            raise ValueError(f"basis must have shape (3, {wl.size}) (three spectra on the wavelengths), got {b.shape}")
        basis_arg = [list(map(float, row)) for row in b]
    # Only solves that aim at the exact colour report a miss (a table lookup's own interpolation
    # error is documented, not warned about), so the achieved error is measured only for them or
    # when asked for.
    aims_exact = (name == "Jakob 2019" and (exact or kind_key == "emission")) or name == "Meng 2015"
    values, error, out_of_range = _core.rgb_to_sd(
        _space_arg(cs), rgb, wl.tolist(), name, kind_key, bool(exact), emission, native_table, basis_arg,
        measure_error=return_error or aims_exact,
    )
    if name == "Glassner 1989" and np.any(out_of_range):
        warnings.warn(
            f"Glassner 1989: {int(np.sum(out_of_range))} spectra are negative or above 1 (the method's exact "
            "colour needs them); they are returned as they are",
            ChromataWarning,
            stacklevel=2,
        )
    with np.errstate(invalid="ignore"):
        missed = np.isfinite(error) & (error > 1e-3)
    if np.any(missed) and aims_exact:
        warnings.warn(
            f"{int(np.sum(missed))} colours could not be reproduced (outside what the method reaches as "
            f"{'an' if kind_key == 'emission' else 'a'} {kind_key}); the nearest spectra are returned, largest "
            f"ΔE2000 {float(np.nanmax(error)):.3g}",
            ChromataWarning,
            stacklevel=2,
        )
    # A finite colour with no spectrum at all (an emission outside the spectral locus: nothing
    # non-negative has that colour) comes back as NaN, and is said so.
    # The core returns an unsolved colour's spectrum as NaN throughout, so one sample per
    # spectrum tells (a second pass over all the values would cost a third of a large call).
    unsolved = np.isnan(values[..., 0]) & np.all(np.isfinite(rgb), axis=-1) if values.shape[-1] else np.zeros(values.shape[:-1], bool)
    if np.any(unsolved):
        warnings.warn(
            f"{int(np.sum(unsolved))} colours have no {kind_key} spectrum with this method (for an emission: "
            "a chromaticity outside the spectral locus); their spectra are NaN",
            ChromataWarning,
            stacklevel=2,
        )
    sd = Spectrum(wl, values, _owned=True)
    return (sd, error) if return_error else sd


def _core_method_name(method: str) -> str:
    m = resolve_name(method, UPSAMPLING_METHODS + ("Jakob Hanika 2019", "Mallett Yuksel 2019"), "spectral upsampling method")
    return {"Jakob Hanika 2019": "Jakob 2019", "Mallett Yuksel 2019": "Mallett 2019"}.get(m, m)


def sd_to_RGB(sd: Spectrum, color_space: str | ColorSpace = "sRGB", kind: str = "reflectance") -> NDArray[np.float64]:
    """Linear RGB `(..., 3)` of spectra under `color_space`'s forward model (see the module
    documentation); `kind="emission"` treats `sd` as a light.

    Examples
    --------
    >>> import chromata
    >>> flat = chromata.Spectrum([360, 830], [1.0, 1.0], interpolation='linear')
    >>> chromata.sd_to_RGB(flat, 'sRGB').round(6).tolist()  # the perfect white reflector
    [1.0, 1.0, 1.0]
    """
    sd = as_spectrum(sd)
    cs = _space(color_space)
    return np.asarray(_core.sd_to_rgb(_space_arg(cs), sd.wavelengths.tolist(), sd.values, sd.interpolation, kind))


def is_reflectance_reachable(RGB: ArrayLike, color_space: str | ColorSpace = "sRGB", tolerance: float = 1e-9) -> NDArray[np.bool_]:
    """Whether linear RGB `(..., 3)` can be the colour of a reflectance in [0, 1] under the space's
    illuminant: membership in the object-colour solid (MacAdam limits) of the forward model on
    the 5 nm grid, tested exactly against all its facets. NaN gives False.

    Examples
    --------
    >>> from chromata.upsampling import is_reflectance_reachable
    >>> is_reflectance_reachable([[0.5, 0.5, 0.5], [1.0, 0.0, 0.0], [2.0, 2.0, 2.0]]).tolist()
    [True, True, False]
    """
    cs = _space(color_space)
    return np.asarray(_core.reflectance_reachable(_space_arg(cs), as_float64(RGB, "RGB"), float(tolerance)))


def mallett_basis(color_space: str | ColorSpace = "sRGB", wavelengths: ArrayLike | None = None) -> NDArray[np.float64]:
    """The Mallett & Yuksel (2019) basis regenerated for this library's forward model, `(3, n)`;
    ValueError when no such basis exists (the space's primaries are not reflectance colours).

    Examples
    --------
    >>> from chromata.upsampling import mallett_basis
    >>> basis = mallett_basis('sRGB')
    >>> basis.shape
    (3, 95)
    >>> bool((basis >= 0).all()) and bool(abs(basis.sum(0) - 1).max() < 1e-6)  # non-negative, sums to 1
    False
    """
    cs = _space(color_space)
    wl = DEFAULT_WAVELENGTHS if wavelengths is None else as_wavelengths(wavelengths)
    return np.asarray(_core.mallett_basis(_space_arg(cs), wl.tolist()))


__all__.append("mallett_basis")


def _illuminant_needed(illuminant: Spectrum | str) -> tuple[list[float], list[float], str]:
    from .colorimetry import _illuminant_parts

    parts = _illuminant_parts(illuminant)
    if parts is None:
        raise ValueError("an illuminant is needed: a name such as 'D65' or a Spectrum")
    return parts


def RGB_to_sd_Smits1999(RGB: ArrayLike) -> Spectrum:
    """Smits (1999) as colour-science's `RGB_to_sd_Smits1999` gives it: the seven published
    spectra combined by the ordering of linear RGB `(..., 3)` (in Smits' space: sRGB's
    primaries, equal-energy white; `XYZ_to_RGB_Smits1999`), on their ten wavelengths
    (380–720 nm), values `(..., 10)`, linearly interpolated. Taken as they are (no
    reachability check; `RGB_to_sd(..., method="Smits 1999")` fits chromata's forward model
    instead). NaN in a colour gives a NaN spectrum.

    Examples
    --------
    >>> import chromata
    >>> RGB = chromata.XYZ_to_RGB_Smits1999([0.20654008, 0.12197225, 0.05136952])
    >>> chromata.RGB_to_sd_Smits1999(RGB).values[[0, 9]].round(7).tolist()  # colour-science's docstring: 0.0787830, 0.3835649
    [0.078783, 0.3835649]
    """
    wl, values = _core.smits1999(as_float64(RGB, "RGB"))
    return Spectrum(wl, values, "linear")


SPECTRAL_SHAPE_sRGB_MALLETT2019: tuple[float, float, float] = (380.0, 780.0, 5.0)
"""The grid of Mallett & Yuksel's published basis (colour-science's
`SPECTRAL_SHAPE_sRGB_MALLETT2019`)."""


def _mallett_published() -> Spectrum:
    wl, values = _core.mallett2019_published()
    values.flags.writeable = False  # shared: `MSDS_BASIS_FUNCTIONS_sRGB_MALLETT2019` is read-only
    return Spectrum(wl, values, "sprague", _owned=True)


def RGB_to_sd_Mallett2019(RGB: ArrayLike, basis_functions: Spectrum | None = None) -> Spectrum:
    """Mallett & Yuksel (2019) as colour-science's `RGB_to_sd_Mallett2019`: linear RGB `(..., 3)`
    times the three basis spectra, R·b_red + G·b_green + B·b_blue — by default the authors'
    published sRGB basis (`MSDS_BASIS_FUNCTIONS_sRGB_MALLETT2019`, 380–780 nm at 5 nm), else
    `basis_functions`, a Spectrum of three rows (red, green, blue), on its grid. Taken as
    published (no reachability check; `RGB_to_sd(..., method="Mallett 2019")` uses a basis
    regenerated for chromata's forward model, `mallett_basis`). Values in [0, 1] for RGB in
    [0, 1]; NaN in a colour gives a NaN spectrum.

    Examples
    --------
    >>> import chromata
    >>> chromata.RGB_to_sd_Mallett2019([0.4, 0.2, 0.1]).values[:2].round(6).tolist()
    [0.231423, 0.230094]
    """
    basis = MSDS_BASIS_FUNCTIONS_sRGB_MALLETT2019 if basis_functions is None else as_spectrum(basis_functions, "basis_functions")
    if basis.shape != (3,):
        raise ValueError(f"basis_functions must be a Spectrum of 3 rows (red, green, blue), got batch shape {basis.shape}")
    rgb = as_float64(RGB, "RGB")
    if rgb.shape[-1:] != (3,):
        raise ValueError(f"RGB must end in 3 values, got shape {rgb.shape}")
    return Spectrum(basis.wavelengths, rgb @ basis.values, basis.interpolation, _owned=True)


MSDS_BASIS_FUNCTIONS_sRGB_MALLETT2019: Spectrum = _mallett_published()
"""Mallett & Yuksel (2019)'s published sRGB basis, red, green and blue rows on 380–780 nm at
5 nm (colour-science's `MSDS_BASIS_FUNCTIONS_sRGB_MALLETT2019`; values read-only). Each row's
colour under chromata's forward model is its sRGB primary to 1.4e-4."""


def XYZ_to_RGB_Smits1999(XYZ: ArrayLike) -> NDArray[np.float64]:
    """XYZ `(..., 3)` → linear RGB in Smits' space (sRGB's primaries and the equal-energy white
    E, no adaptation), colour-science's `XYZ_to_RGB_Smits1999`.

    Examples
    --------
    >>> import chromata
    >>> chromata.XYZ_to_RGB_Smits1999([0.21781186, 0.12541048, 0.04697113]).round(6).tolist()  # colour's: 0.4063959, 0.0275289, 0.0398219
    [0.406396, 0.027529, 0.039822]
    """
    return np.asarray(as_float64(XYZ, "XYZ") @ _smits_xyz_to_rgb().T)


@functools.lru_cache(maxsize=1)
def _smits_xyz_to_rgb() -> NDArray[np.float64]:
    """XYZ → RGB of Smits' space (sRGB's primaries, white E), built once."""
    from .rgb import normalised_primary_matrix

    return np.asarray(np.linalg.inv(normalised_primary_matrix(color_space("sRGB").primaries, [1 / 3, 1 / 3])), dtype=np.float64)


def sd_Jakob2019(coefficients: ArrayLike, shape: Sequence[float] = (360, 780, 5)) -> Spectrum:
    """Jakob & Hanika (2019)'s spectrum of sigmoid-polynomial coefficients `(..., 3)` (c₀, c₁,
    c₂ in nm: σ(c₀λ² + c₁λ + c₂), `sigmoid_polynomial`) on `shape` = (start, end, step) nm,
    colour-science's `sd_Jakob2019`.

    Examples
    --------
    >>> import chromata
    >>> sd = chromata.sd_Jakob2019([0.0, 0.0, 0.0], (400, 700, 100))
    >>> sd.wavelengths.tolist(), sd.values.tolist()  # σ(0) = ½ everywhere
    ([400.0, 500.0, 600.0, 700.0], [0.5, 0.5, 0.5, 0.5])
    """
    start, end, step = (float(v) for v in shape)
    if not (step > 0 and end >= start):
        raise ValueError(f"shape must be (start, end, step) with step > 0 and end ≥ start, got {tuple(shape)}")
    wl = start + step * np.arange(int(np.floor((end - start) / step + 1e-9)) + 1)
    c = as_float64(coefficients, "coefficients")
    return Spectrum(wl, sigmoid_polynomial(c, wl).reshape(c.shape[:-1] + (wl.size,)), "sprague")


def XYZ_to_sd_Otsu2018(
    XYZ: ArrayLike, observer: str = "CIE 1931 2", illuminant: Spectrum | str = "D65", clip: bool = True
) -> Spectrum:
    """Otsu, Yamamoto & Hachisuka (2018): the reflectance of XYZ `(..., 3)` (perfect reflector
    Y = 1 under `illuminant`) from the authors' eight clusters of measured reflectances (a mean
    and three PCA bases on 380–730 nm at 10 nm, picked by a decision tree on xy), the weights
    solved so the spectrum has exactly the colour, then clipped to [0, 1] (`clip=False`: not).

    The colour is exact under chromata's summation (`sd_to_XYZ` of an unclipped result returns
    `XYZ` to 1e-12); colour-science integrates by ASTM E308 from CMFs sampled at 10 nm, so its
    spectra differ by ~1e-3 (docs/accuracy.md). Black and non-finite XYZ give NaN.

    Examples
    --------
    >>> import chromata
    >>> sd = chromata.XYZ_to_sd_Otsu2018([0.20654008, 0.12197225, 0.05136952], clip=False)
    >>> chromata.sd_to_XYZ(sd, illuminant='D65').round(8).tolist()  # the colour back
    [0.20654008, 0.12197225, 0.05136952]
    """
    values = _core.xyz_to_sd_otsu2018(as_float64(XYZ, "XYZ"), observer, _illuminant_needed(illuminant), bool(clip))
    return Spectrum(_core.otsu2018_wavelengths(), values, _owned=True)


def XYZ_to_sd_Meng2015(
    XYZ: ArrayLike,
    observer: str | Spectrum = "CIE 1931 2",
    illuminant: Spectrum | str = "D65",
    shape: Sequence[float] = (360.0, 780.0, 5.0),
) -> Spectrum:
    """Meng, Simon, Hanika & Dachsbacher (2015) from XYZ with a caller's observer (a CIE
    observer's name, or colour-matching functions as a Spectrum of three rows — colour's
    `cmfs=`), illuminant and spectral grid: the smoothest reflectance in [0, 1] on `shape` (start, end, step) whose
    XYZ — summed at those wavelengths under `illuminant`, the perfect reflector at Y = 1 — is
    exactly `XYZ`, by an exact active-set solve (colour-science runs SLSQP). NaN where no
    reflectance has the colour. (`RGB_to_sd(..., method="Meng 2015")` is the same for RGB.)

    Examples
    --------
    >>> import chromata
    >>> sd = chromata.XYZ_to_sd_Meng2015([0.20654008, 0.12197225, 0.05136952], shape=(380, 730, 10))
    >>> bool((sd.values >= 0).all() and (sd.values <= 1).all()), sd.values.shape
    (True, (36,))
    """
    from .colorimetry import _shape as _colorimetry_shape

    start, end, step = _colorimetry_shape(shape)
    w = _core.grid(start, end, step)
    cmfs = None
    if not isinstance(observer, str):
        cm = as_spectrum(observer, "observer")
        if cm.shape != (3,):
            raise ValueError(f"colour-matching functions must be a Spectrum of 3 rows, got batch shape {cm.shape}")
        cmfs = (cm.wavelengths.tolist(), cm.values.ravel().tolist(), cm.interpolation)
        observer = "CIE 1931 2"
    values = _core.xyz_to_sd_meng2015(
        as_float64(XYZ, "XYZ"), observer, _illuminant_needed(illuminant), w.tolist(), cmfs
    )
    return Spectrum(w, values, _owned=True)


def find_coefficients_Jakob2019(
    XYZ: ArrayLike,
    cmfs: str | Spectrum | None = None,
    illuminant: Spectrum | str | None = None,
    coefficients_0: ArrayLike = (0, 0, 0),
    max_error: float | None = JND_CIE1976 / 100,
    dimensionalise: bool = True,
) -> tuple[NDArray[np.float64], Any]:
    """Jakob & Hanika (2019)'s coefficients of the reflectance σ(c₀λ² + c₁λ + c₂) whose colour is
    XYZ `(..., 3)` (perfect reflector Y = 1) under `illuminant` (default D65) through `cmfs` (an
    observer's name — then 360–780 nm at 5 nm, colour-science's `SPECTRAL_SHAPE_JAKOB2019` —
    or colour-matching functions as a Spectrum of three rows, summed on their own grid), as
    colour-science's `find_coefficients_Jakob2019`. Returns (coefficients `(..., 3)`, ΔE*ab
    `(...)`): the CIE 1976 difference between XYZ and the spectrum's colour in CIELAB relative
    to the illuminant's white (a float for one colour, as colour gives).

    The fit is Levenberg–Marquardt on that Lab difference from `coefficients_0` (dimensionless,
    on the grid's range; broadcast against XYZ), then from greys and along a path from the grey
    of XYZ's lightness (colour: L-BFGS-B after a similar continuation, and it does not use
    `coefficients_0`); it stops once ΔE*ab ≤ `max_error` (None: 1e-10, converged). Coefficients
    are in nm with `dimensionalise=True`, else on the grid's range (u = (λ − start)/(end −
    start), colour's dimensionless form). A colour no reflectance has — outside the
    object-colour solid, e.g. Y above the perfect reflector's — gets the nearest spectrum found
    and a `ChromataWarning` with the worst ΔE*ab; NaN XYZ gives NaN.

    Examples
    --------
    >>> import chromata
    >>> c, error = chromata.find_coefficients_Jakob2019([0.20654008, 0.12197225, 0.05136952])
    >>> c.round(6).tolist(), bool(error <= 0.023)  # colour-science's docstring: 1.3723791e-04, -1.3514399e-01, 3.0838973e+01
    ([0.000137, -0.135181, 30.847227], True)
    """
    wavelengths, observer, cm = _jakob_grid(cmfs)
    xyz = as_float64(XYZ, "XYZ")
    start = as_float64(coefficients_0, "coefficients_0")
    if xyz.shape[-1:] != (3,) or start.shape[-1:] != (3,):
        raise ValueError(f"XYZ and coefficients_0 must end in 3 values, got shapes {xyz.shape} and {start.shape}")
    try:
        xyz, start = np.broadcast_arrays(xyz, start)
    except ValueError:
        raise ValueError(f"XYZ {xyz.shape} and coefficients_0 {start.shape} do not broadcast") from None
    tolerance = 1e-10 if max_error is None else float(max_error)
    if not tolerance >= 0:
        raise ValueError(f"max_error must be ≥ 0 or None, got {max_error!r}")
    ill = _illuminant_needed("D65" if illuminant is None else illuminant)
    rows = np.ascontiguousarray(np.concatenate([xyz, start], axis=-1))
    out = _core.jakob2019_xyz(rows, observer, ill, wavelengths.tolist(), cm, tolerance, bool(dimensionalise))
    coefficients, error = out[..., :3].copy(), out[..., 3].copy()
    worst = np.nanmax(error) if np.isfinite(error).any() else np.nan
    if worst > tolerance:
        warnings.warn(
            f"find_coefficients_Jakob2019: {int(np.count_nonzero(error > tolerance))} colour(s) have no reflectance "
            f"within ΔE*ab {tolerance:g} (worst {worst:.3g}): the nearest spectrum found is returned",
            ChromataWarning,
            stacklevel=2,
        )
    return coefficients, (float(error) if error.ndim == 0 else error)


def _jakob_grid(cmfs: str | Spectrum | None) -> tuple[NDArray[np.float64], str, tuple[list[float], list[float], str] | None]:
    """The grid, observer name and caller's CMFs (parts for the core) of Jakob 2019's XYZ fit."""
    if cmfs is None or isinstance(cmfs, str):
        return _core.grid(360.0, 780.0, 5.0), "CIE 1931 2" if cmfs is None else cmfs, None
    cm = as_spectrum(cmfs, "cmfs")
    if cm.shape != (3,):
        raise ValueError(f"colour-matching functions must be a Spectrum of 3 rows, got batch shape {cm.shape}")
    return cm.wavelengths, "CIE 1931 2", (cm.wavelengths.tolist(), cm.values.ravel().tolist(), cm.interpolation)


def XYZ_to_sd_Jakob2019(
    XYZ: ArrayLike,
    cmfs: str | Spectrum | None = None,
    illuminant: Spectrum | str | None = None,
    optimisation_kwargs: dict[str, Any] | None = None,
    additional_data: bool = False,
) -> Any:
    """The Jakob & Hanika (2019) reflectance whose colour is XYZ `(..., 3)` under `illuminant`
    through `cmfs`, on the CMFs' grid (360–780 nm at 5 nm for an observer's name), as
    colour-science's `XYZ_to_sd_Jakob2019`: `find_coefficients_Jakob2019(XYZ, cmfs, illuminant,
    **optimisation_kwargs)` then `sd_Jakob2019`. With `additional_data=True`, (spectrum, ΔE*ab).

    Examples
    --------
    >>> import chromata
    >>> sd = chromata.XYZ_to_sd_Jakob2019([0.20654008, 0.12197225, 0.05136952])
    >>> chromata.sd_to_XYZ(sd, illuminant="D65", shape=(360, 780, 5)).round(4).tolist()
    [0.2065, 0.122, 0.0514]
    """
    kwargs = dict(optimisation_kwargs or {})
    unknown = set(kwargs) - {"coefficients_0", "max_error"}
    if unknown:
        raise TypeError(
            f"XYZ_to_sd_Jakob2019: optimisation_kwargs takes coefficients_0 and max_error, got {sorted(unknown)}"
        )
    wavelengths, _, _ = _jakob_grid(cmfs)
    coefficients, error = find_coefficients_Jakob2019(XYZ, cmfs, illuminant, dimensionalise=True, **kwargs)
    sd = Spectrum(wavelengths, sigmoid_polynomial(coefficients, wavelengths), "sprague")
    return (sd, error) if additional_data else sd


XYZ_TO_SD_METHODS: tuple[str, ...] = ("Meng 2015", "Otsu 2018", "Jakob 2019", "Mallett 2019", "Smits 1999")
"""The methods `XYZ_to_sd` takes (colour-science's list)."""


def XYZ_to_sd(XYZ: ArrayLike, method: str = "Meng 2015", **kwargs: Any) -> Any:
    """A reflectance whose colour is XYZ `(..., 3)`, by `method` (colour-science's dispatcher and
    default): "Meng 2015", "Otsu 2018" and "Jakob 2019" take XYZ itself (`XYZ_to_sd_Meng2015`,
    `XYZ_to_sd_Otsu2018`, `XYZ_to_sd_Jakob2019`, their keywords); "Mallett 2019" and "Smits 1999" work in
    linear sRGB, so XYZ is taken relative to sRGB's D65 white and converted by its matrix, then
    `RGB_to_sd(..., "sRGB", method, **kwargs)`. Returns a Spectrum (with `return_error=True`
    for the RGB methods, `RGB_to_sd`'s pair; `additional_data=True` for Jakob 2019, its pair).

    Examples
    --------
    >>> import chromata
    >>> XYZ = [0.20654008, 0.12197225, 0.05136952]
    >>> sd = chromata.XYZ_to_sd(XYZ, 'Otsu 2018', clip=False)
    >>> chromata.sd_to_XYZ(sd, illuminant='D65').round(6).tolist()
    [0.20654, 0.121972, 0.05137]
    """
    name = resolve_name(method, XYZ_TO_SD_METHODS, "XYZ to spectrum method")
    if name == "Meng 2015":
        return XYZ_to_sd_Meng2015(XYZ, **kwargs)
    if name == "Otsu 2018":
        return XYZ_to_sd_Otsu2018(XYZ, **kwargs)
    if name == "Jakob 2019":
        return XYZ_to_sd_Jakob2019(XYZ, **kwargs)
    from .rgb import XYZ_to_RGB

    rgb = XYZ_to_RGB(as_float64(XYZ, "XYZ"), "sRGB")
    return RGB_to_sd(rgb, "sRGB", name, **kwargs)
