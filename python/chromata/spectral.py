"""`Spectrum`: one or a batch of spectral distributions on one wavelength grid.

Wavelengths are in nanometres, 1-D, strictly increasing and finite; values have shape
`(..., n)` with the wavelength on the last axis, so a set of colour-matching functions is a
Spectrum of shape `(3, n)`. A Spectrum is immutable: its arrays are read-only copies.

Each spectrum carries the interpolation its data calls for, used whenever it is resampled
(e.g. for integration on CIE 015:2018's 1 nm grid): by CIE 167:2005's recommendation Sprague
for uniformly spaced data and a cubic spline for irregular data, except that the CIE D series
is interpolated linearly (see `chromata.illuminant`).
"""

from __future__ import annotations

import os
from typing import Any, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _core
from ._util import as_float64, as_wavelengths

__all__ = ["Spectrum"]


class _BatchShape(tuple):  # type: ignore[type-arg]
    """A plain tuple that explains itself to colour-science code expecting a SpectralShape."""

    __slots__ = ()

    def __getattr__(self, name: str) -> Any:
        if name.startswith("__"):
            raise AttributeError(name)
        raise AttributeError(
            f"Spectrum.shape is chromata's batch shape {tuple(self)}, not a colour SpectralShape (no {name!r}); "
            "to pass a chromata Spectrum to colour-science, convert it with .to_colour()"
        )


def _colour_kind(obj: Any) -> str | None:
    """"single" or "multi" for colour-science spectral objects (by class, without importing
    colour), else None."""
    names = {f"{c.__module__}.{c.__name__}" for c in type(obj).__mro__}
    if "colour.colorimetry.spectrum.MultiSpectralDistributions" in names:
        return "multi"
    if "colour.colorimetry.spectrum.SpectralDistribution" in names:
        return "single"
    return None


def as_spectrum(sd: Any, what: str = "sd") -> "Spectrum":
    """`sd` as a Spectrum: itself, or a colour-science spectral object converted."""
    if isinstance(sd, Spectrum):
        return sd
    if _colour_kind(sd) is not None:
        return Spectrum.from_colour(sd)
    raise TypeError(f"{what} must be a chromata Spectrum or a colour-science spectral distribution, got {type(sd).__name__}")


def _readonly(a: NDArray[np.float64]) -> NDArray[np.float64]:
    a.flags.writeable = False
    return a


class Spectrum:
    """Spectral distribution(s) on one wavelength grid.

    Parameters
    ----------
    wavelengths
        1-D, strictly increasing, finite, in nm.
    values
        Shape `(..., n)`, `n = len(wavelengths)`.
    interpolation
        How this data is resampled: "sprague" (CIE 167:2005; uniform spacing only), "cubic"
        (not-a-knot cubic spline) or "linear". Default: Sprague for uniform data with at least
        six points, else cubic (at least four points), else linear.
    labels
        Optional names of the spectra along the first batch axis (e.g. CSV column names).

    Examples
    --------
    >>> import chromata
    >>> sd = chromata.Spectrum([400, 500, 600, 700], [0.2, 0.5, 0.8, 0.6])
    >>> sd
    Spectrum(400–700 nm, 4 points, shape=(), interpolation='Cubic')
    >>> sd.interpolate([450, 550]).values.round(4).tolist()
    [0.3188, 0.6812]
    >>> (sd * 2).values.tolist()
    [0.4, 1.0, 1.6, 1.2]
    """

    __slots__ = ("_wavelengths", "_values", "_interpolation", "_labels")

    def __init__(
        self,
        wavelengths: ArrayLike,
        values: ArrayLike,
        interpolation: str | None = None,
        labels: Sequence[str] | None = None,
        *,
        _owned: bool = False,
    ) -> None:
        # `_owned`: `values` is a C-ordered float64 array this package has just made, used in
        # place (made read-only) instead of copied.
        wl = np.array(as_wavelengths(wavelengths), dtype=np.float64, order="C", copy=True)
        _core.validate_wavelengths(wl)
        v = np.array(as_float64(values, "values"), dtype=np.float64, order="C", copy=not _owned)
        if v.ndim == 0 or v.shape[-1] != wl.shape[0]:
            raise ValueError(
                f"values must have shape (..., {wl.shape[0]}) to match {wl.shape[0]} wavelengths, got shape {v.shape}"
            )
        self._wavelengths = _readonly(wl)
        self._values = _readonly(v)
        self._interpolation = (
            _core.interpolation_for_grid(wl.tolist()) if interpolation is None else _core.interpolation_name(interpolation)
        )
        if labels is not None:
            labels = tuple(str(s) for s in labels)
            if v.ndim < 2 or len(labels) != v.shape[0]:
                raise ValueError(f"{len(labels)} labels given for values of shape {v.shape}")
        self._labels = labels

    # -- properties ---------------------------------------------------------------------------
    @property
    def wavelengths(self) -> NDArray[np.float64]:
        """The wavelengths in nm (read-only)."""
        return self._wavelengths

    @property
    def values(self) -> NDArray[np.float64]:
        """The values, shape `(..., n)` (read-only)."""
        return self._values

    @property
    def shape(self) -> tuple[int, ...]:
        """The batch shape (`values.shape[:-1]`); `()` for a single spectrum."""
        return _BatchShape(self._values.shape[:-1])

    @property
    def interpolation(self) -> str:
        """The interpolation used when this data is resampled."""
        return self._interpolation

    @property
    def labels(self) -> tuple[str, ...] | None:
        """Names of the spectra along the first batch axis, if any."""
        return self._labels

    def __len__(self) -> int:
        return int(self._wavelengths.shape[0])

    def __getitem__(self, index: Any) -> "Spectrum":
        """A sub-batch (indexing the batch axes only)."""
        if not self.shape:
            raise IndexError("a single spectrum has no batch axis to index")
        if isinstance(index, str):
            if self._labels is None or index not in self._labels:
                raise KeyError(f"no spectrum labelled {index!r}; labels: {self._labels}")
            index = self._labels.index(index)
        if not isinstance(index, tuple):
            index = (index,)
        values = self._values[index + (Ellipsis, slice(None))]
        labels = None
        if self._labels is not None and values.ndim == self._values.ndim:
            labels = list(np.asarray(self._labels, dtype=object)[index[0]])
        return Spectrum(self._wavelengths, values, self._interpolation, labels)

    def __repr__(self) -> str:
        wl = self._wavelengths
        step = "" if len(wl) < 2 else f", {len(wl)} points"
        return f"Spectrum({wl[0]:g}–{wl[-1]:g} nm{step}, shape={self.shape}, interpolation={self._interpolation!r})"

    def _repr_png_(self) -> bytes | None:
        """A small plot for Jupyter (None without matplotlib)."""
        from .plotting import _spectrum_png

        return _spectrum_png(self)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Spectrum):
            return NotImplemented
        return (
            np.array_equal(self._wavelengths, other._wavelengths)
            and np.array_equal(self._values, other._values, equal_nan=True)
            and self._interpolation == other._interpolation
        )

    __hash__ = None  # type: ignore[assignment]

    # -- resampling ---------------------------------------------------------------------------
    def interpolate(
        self, wavelengths: ArrayLike, method: str | None = None, extrapolation: str = "constant"
    ) -> "Spectrum":
        """Resampled onto `wavelengths`.

        `method`: "sprague", "cubic" or "linear" (default: this spectrum's own). Outside the
        data, `extrapolation="constant"` repeats the end values (CIE 015:2018 §7.2.2) and
        `"zero"` gives zero. The result keeps this spectrum's interpolation method.
        """
        wl = as_wavelengths(wavelengths)
        values = _core.resample(
            self._wavelengths.tolist(), self._values, wl.tolist(), method or self._interpolation, extrapolation
        )
        return Spectrum(wl, values, self._interpolation, self._labels)

    def trim(self, start: float, end: float) -> "Spectrum":
        """The part of the data with start <= wavelength <= end."""
        keep = (self._wavelengths >= start) & (self._wavelengths <= end)
        if not keep.any():
            raise ValueError(
                f"trimming to [{start}, {end}] leaves no wavelengths (the data spans "
                f"{self._wavelengths[0]:g}–{self._wavelengths[-1]:g} nm)"
            )
        return Spectrum(self._wavelengths[keep], self._values[..., keep], self._interpolation, self._labels)

    def normalize(self, method: str = "max", factor: float = 1.0, wavelength: float | None = None) -> "Spectrum":
        """Each spectrum scaled so that its maximum (`method="max"`), its value at `wavelength`
        (`"wavelength"`, interpolated) or its sum over the grid (`"sum"`) equals `factor`."""
        from ._util import resolve_name

        key = resolve_name(method, ("max", "sum", "wavelength"), "normalisation method")
        if key == "max":
            ref = np.max(self._values, axis=-1, keepdims=True)
        elif key == "sum":
            ref = np.sum(self._values, axis=-1, keepdims=True)
        elif key == "wavelength":
            if wavelength is None:
                raise ValueError('normalize(method="wavelength") needs wavelength=')
            ref = self.interpolate([wavelength])._values
        else:
            raise ValueError(f'unknown normalization {method!r}; known: "max", "sum", "wavelength"')
        with np.errstate(divide="ignore", invalid="ignore"):
            return Spectrum(self._wavelengths, self._values * (factor / ref), self._interpolation, self._labels)

    # -- arithmetic ---------------------------------------------------------------------------
    def _operand(self, other: Any) -> Any:
        if isinstance(other, Spectrum):
            if not np.array_equal(self._wavelengths, other._wavelengths):
                raise ValueError(
                    "spectra are on different wavelength grids; interpolate one onto the other first, "
                    "e.g. a * b.interpolate(a.wavelengths)"
                )
            return other._values
        if np.ndim(other) != 0:
            raise TypeError("a Spectrum combines with a scalar or a Spectrum on the same grid")
        return float(other)

    def _combine(self, other: Any, op: Any) -> "Spectrum":
        try:
            operand = self._operand(other)
        except TypeError:
            return NotImplemented  # type: ignore[no-any-return]
        try:
            values = op(self._values, operand)
        except ValueError as e:
            raise ValueError(f"batch shapes do not broadcast: {e}") from None
        return Spectrum(self._wavelengths, values, self._interpolation)

    def __mul__(self, other: Any) -> "Spectrum":
        return self._combine(other, np.multiply)

    def __rmul__(self, other: Any) -> "Spectrum":
        return self._combine(other, np.multiply)

    def __add__(self, other: Any) -> "Spectrum":
        return self._combine(other, np.add)

    def __radd__(self, other: Any) -> "Spectrum":
        return self._combine(other, np.add)

    def __sub__(self, other: Any) -> "Spectrum":
        return self._combine(other, np.subtract)

    def __rsub__(self, other: Any) -> "Spectrum":
        return self._combine(other, lambda a, b: b - a)

    def __truediv__(self, other: Any) -> "Spectrum":
        return self._combine(other, np.divide)

    # -- colour-science interop -----------------------------------------------------------------
    @classmethod
    def from_colour(cls, sd: Any) -> "Spectrum":
        """A Spectrum holding a colour-science ``SpectralDistribution`` (shape ``()``) or
        ``MultiSpectralDistributions`` (shape ``(m,)``, labelled by its ``labels``), with the
        same wavelengths and values exactly. colour-science stays optional: it is only needed
        to make the object passed in.

        Interpolation is colour's as its resampling would apply it: its ``LinearInterpolator``
        (which colour gives e.g. ``SDS_ILLUMINANTS``) becomes "linear"; its Sprague and cubic
        spline interpolators mean the CIE 167:2005 rule both libraries follow (Sprague for
        uniform data, else cubic spline). Another interpolator class is refused.

        Examples
        --------
        >>> import colour, numpy as np
        >>> from chromata import Spectrum
        >>> d65 = Spectrum.from_colour(colour.SDS_ILLUMINANTS["D65"])
        >>> d65
        Spectrum(300–780 nm, 97 points, shape=(), interpolation='Linear')
        >>> bool(np.array_equal(d65.values, colour.SDS_ILLUMINANTS["D65"].values))
        True
        """
        kind = _colour_kind(sd)
        if kind is None:
            raise TypeError(f"expected a colour-science SpectralDistribution or MultiSpectralDistributions, got {type(sd).__name__}")
        wl = np.asarray(sd.wavelengths, dtype=np.float64)
        values = np.asarray(sd.values, dtype=np.float64)
        interpolator = getattr(getattr(sd, "interpolator", None), "__name__", None)
        if interpolator in ("SpragueInterpolator", "CubicSplineInterpolator", None):
            interpolation = None
        elif interpolator == "LinearInterpolator":
            interpolation = "linear"
        else:
            raise ValueError(f"colour's {interpolator} has no chromata equivalent (Sprague, cubic spline, linear); set sd.interpolator first")
        if kind == "multi":
            return cls(wl, values.T, interpolation, labels=list(sd.labels))
        return cls(wl, values, interpolation)

    def to_colour(self) -> Any:
        """This data as a colour-science object (colour must be installed): a
        ``SpectralDistribution`` for one spectrum, a ``MultiSpectralDistributions`` for a 1-D
        batch (labels kept, else "0", "1", …). Its ``interpolator`` is the one this spectrum
        names (Sprague, cubic spline or linear; colour resamples uniform data given a cubic
        spline interpolator by Sprague, as CIE 167:2005 recommends).

        Examples
        --------
        >>> import colour, numpy as np
        >>> import chromata
        >>> sd = chromata.illuminant("A").to_colour()
        >>> type(sd).__name__, sd.shape
        ('SpectralDistribution', SpectralShape(300.0, 780.0, 5.0))
        >>> np.round(colour.XYZ_to_xy(colour.sd_to_XYZ(sd, method="Integration")), 4).tolist()
        [0.4476, 0.4074]
        """
        try:
            import colour
            from colour.algebra import CubicSplineInterpolator, LinearInterpolator, SpragueInterpolator
        except ImportError:
            raise ImportError("Spectrum.to_colour needs colour-science: pip install colour-science") from None
        interpolator = {"sprague": SpragueInterpolator, "cubic": CubicSplineInterpolator, "linear": LinearInterpolator}[self._interpolation.lower()]
        if self.shape == ():
            return colour.SpectralDistribution(self._values.copy(), self._wavelengths.copy(), interpolator=interpolator)
        if len(self.shape) != 1:
            raise ValueError(f"colour-science holds one spectrum or a 1-D batch; this Spectrum has batch shape {self.shape}")
        labels = list(self._labels) if self._labels is not None else [str(k) for k in range(self.shape[0])]
        return colour.MultiSpectralDistributions(self._values.T.copy(), self._wavelengths.copy(), labels=labels, interpolator=interpolator)

    def __getattr__(self, name: str) -> Any:
        # Only reached for attributes a Spectrum lacks: colour-science code handed a chromata
        # Spectrum asks for its own (shape as SpectralShape, domain, range, …).
        if name.startswith("__") or name in ("_wavelengths", "_values", "_interpolation", "_labels"):
            raise AttributeError(name)
        raise AttributeError(
            f"chromata.Spectrum has no attribute {name!r}; to pass it to colour-science, convert it with .to_colour()"
        )

    # -- files --------------------------------------------------------------------------------
    @classmethod
    def read_csv(cls, path: str | os.PathLike[str], interpolation: str | None = None) -> "Spectrum":
        """Reads a CSV file: a wavelength column (nm) and one or more value columns, with an
        optional header row. One value column gives a single spectrum, k columns a batch of
        shape `(k,)` labelled by the header. A malformed file raises ValueError naming the file,
        the line and the problem."""
        names, wl, values = _core.read_spectral_csv(os.fspath(path))
        if values.shape[0] == 1:
            return cls(wl, values[0], interpolation)
        return cls(wl, values, interpolation, names)

    def write_csv(self, path: str | os.PathLike[str], overwrite: bool = False) -> None:
        """Writes a header row and one column per spectrum (a batch is flattened to 2-D),
        atomically; an existing file is replaced only with `overwrite=True`."""
        values = self._values.reshape(-1, len(self))
        if self._labels is not None and len(self._labels) == values.shape[0]:
            names = list(self._labels)
        else:
            names = ["value"] if values.shape[0] == 1 else [f"value{i + 1}" for i in range(values.shape[0])]
        if not overwrite and os.path.exists(path):
            raise FileExistsError(f"{os.fspath(path)}: file exists; pass overwrite=True to replace it")
        _core.write_spectral_csv(os.fspath(path), names, self._wavelengths.tolist(), values, overwrite)
