"""Plots (the optional `plot` extra, matplotlib): chromaticity diagrams — CIE 1931 xy, CIE 1960
UCS uv, CIE 1976 UCS u′v′ — with the spectral locus and its wavelength ticks, the Planckian
locus with isotemperature lines and Duv bands, white points, RGB gamut triangles and an image's
pixel chromaticities; spectra over their own colours; the ANSI/IES TM-30 colour vector graphic
and a one-page TM-30 report.

Conventions follow colour-science's plotting: every ``plot_*`` function takes ``axes=`` (draw
into these axes) and returns ``(Figure, Axes)``. A figure made here is a pyplot figure, so
``plt.show()`` and notebooks display it; in a headless process matplotlib picks its Agg canvas.
Labels placed by these functions (wavelengths, temperatures, white-point names) are laid out
when the figure is drawn, each at the first of its candidate positions that overlaps no other
label, legend or the axes' edge; a label with no free position is left out."""

from __future__ import annotations

import os
from typing import Any, Sequence

import numpy as np

from .colorimetry import XYZ_to_xy, observer as _observer, sd_to_XYZ, white_point, xy_to_upvp, xy_to_uv
from .rgb import XYZ_to_RGB, color_space
from .spectral import Spectrum, as_spectrum
from .temperature import CCT_to_xy

__all__ = [
    "DIAGRAMS",
    "figure",
    "plot_chromaticity_diagram",
    "plot_planckian_locus",
    "plot_white_points",
    "plot_gamuts",
    "plot_image_chromaticities",
    "plot_spectrum",
    "plot_tm30",
    "plot_tm30_report",
    "save",
    "close",
]

DIAGRAMS = ("CIE 1931", "CIE 1960 UCS", "CIE 1976 UCS")

# The spectral locus is drawn over 380–700 nm (beyond, the CIE 1931 locus folds back on itself
# within a rounding error); these wavelengths are labelled, in order of priority.
_LOCUS_RANGE = (380.0, 700.0)
_LOCUS_TICKS = (460, 470, 480, 490, 500, 510, 520, 540, 560, 580, 600, 620, 700, 380)


def _mpl() -> Any:
    try:
        import matplotlib
        from matplotlib.figure import Figure
    except ImportError:  # pragma: no cover - only without the extra
        raise ImportError('plotting needs matplotlib: pip install "chromata[plot]"') from None
    return matplotlib, Figure


def _diagram(name: str) -> str:
    from ._util import resolve_name

    return resolve_name(name, DIAGRAMS, "diagram")


def _coords(xy: Any, diagram: str) -> Any:
    xy = np.asarray(xy, dtype=np.float64)
    if diagram == "CIE 1931":
        return xy
    return xy_to_uv(xy) if diagram == "CIE 1960 UCS" else xy_to_upvp(xy)


def _from_coords(pts: Any, diagram: str) -> Any:
    """xy of points given in `diagram`'s coordinates."""
    if diagram == "CIE 1931":
        return pts
    u, v = pts[..., 0], pts[..., 1] * (1.5 if diagram == "CIE 1960 UCS" else 1.0)
    d = 6 * u - 16 * v + 12
    return np.stack([9 * u / d, 4 * v / d], -1)


def figure(size: tuple[float, float] = (6.0, 6.0)) -> tuple[Any, Any]:
    """A new ``(Figure, Axes)`` pair made through pyplot, so that ``plt.show()`` and notebooks
    display it (close it with ``matplotlib.pyplot.close(fig)`` when done).

    Examples
    --------
    >>> from chromata.plotting import figure
    >>> fig, axes = figure((4.0, 3.0))
    >>> [float(v) for v in fig.get_size_inches()]
    [4.0, 3.0]
    """
    _mpl()
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=size, dpi=100)
    return fig, fig.add_subplot(1, 1, 1)


def _bare_figure(size: tuple[float, float]) -> tuple[Any, Any]:
    """A figure outside pyplot (for the notebook PNG repr, which must not leave an open figure
    behind for the inline backend to show a second time)."""
    _, Figure = _mpl()
    fig = Figure(figsize=size, dpi=100)
    return fig, fig.add_subplot(1, 1, 1)


def _target(axes: Any, size: tuple[float, float] = (6.0, 6.0)) -> tuple[Any, Any]:
    if axes is None:
        return figure(size)
    return axes.figure, axes


def save(fig: Any, path: str | os.PathLike[str], overwrite: bool = False) -> None:
    """Saves a figure (PNG, SVG, PDF by extension) atomically: into a unique temporary in the
    same folder, fsynced, then renamed over `path` (`overwrite=True`) or linked to it, which
    fails if the file exists — even when it appeared while the figure was being drawn.

    Examples
    --------
    >>> import os, tempfile
    >>> from chromata.plotting import plot_chromaticity_diagram, save
    >>> fig, axes = plot_chromaticity_diagram()
    >>> path = os.path.join(tempfile.mkdtemp(), "diagram.svg")
    >>> save(fig, path)
    >>> save(fig, path)
    Traceback (most recent call last):
    FileExistsError: ...: file exists; pass overwrite=True to replace it
    """
    from ._util import write_atomic

    path = os.fspath(path)
    ext = os.path.splitext(path)[1].lstrip(".").lower() or "png"
    write_atomic(path, lambda f: fig.savefig(f, format=ext), overwrite)


def close(fig: Any) -> None:
    """Closes a figure made here (releases it from pyplot).

    Examples
    --------
    >>> from chromata.plotting import close, figure
    >>> fig, _ = figure()
    >>> close(fig)
    """
    import matplotlib.pyplot as plt

    plt.close(fig)


# -- label layout ------------------------------------------------------------------------------


def _overlaps(a: Any, b: Any) -> bool:
    return bool(a.x0 < b.x1 and b.x0 < a.x1 and a.y0 < b.y1 and b.y0 < a.y1)


def _labeller(axes: Any) -> Any:
    """The axes' label placer: an invisible artist drawn before everything else in the axes
    (lowest z-order), when the layout is final, that moves each managed annotation to its first
    candidate offset whose text box lies inside the axes and clear of the labels already
    placed and of the legend, and hides the annotation if no candidate is free."""
    placer = getattr(axes, "_chromata_labeller", None)
    if placer is not None:
        return placer
    from matplotlib.artist import Artist

    class _Labeller(Artist):
        def __init__(self) -> None:
            super().__init__()
            self.entries: list[tuple[float, int, Any, list[tuple[float, float]]]] = []
            self.markers: list[tuple[tuple[float, float], float]] = []
            self.set_zorder(-1e9)

        def add(self, text: Any, candidates: list[tuple[float, float]], priority: float) -> None:
            self.entries.append((priority, len(self.entries), text, candidates))

        def add_marker(self, xy: Any, size: float) -> None:
            self.markers.append(((float(xy[0]), float(xy[1])), size))

        def draw(self, renderer: Any) -> None:
            from matplotlib.transforms import Bbox

            frame = axes.get_window_extent(renderer).padded(-1.0)
            taken = []
            for xy, size in self.markers:
                cx, cy = axes.transData.transform(xy)
                half = renderer.points_to_pixels(size) / 2
                taken.append(Bbox([[cx - half, cy - half], [cx + half, cy + half]]))
            legend = axes.get_legend()
            if legend is not None and legend.get_visible():
                taken.append(legend.get_window_extent(renderer))
            for _, _, text, candidates in sorted(self.entries, key=lambda e: (e[0], e[1])):
                text.set_visible(True)
                for dx, dy in candidates:
                    text.xyann = (dx, dy)
                    text.set_horizontalalignment("left" if dx > 0.5 else "right" if dx < -0.5 else "center")
                    text.set_verticalalignment("bottom" if dy > 0.5 else "top" if dy < -0.5 else "center")
                    box = text.get_window_extent(renderer)
                    inside = frame.x0 <= box.x0 and box.x1 <= frame.x1 and frame.y0 <= box.y0 and box.y1 <= frame.y1
                    if inside and not any(_overlaps(box, t) for t in taken):
                        taken.append(box.padded(1.0))
                        break
                else:
                    text.set_visible(False)
            self.stale = False

    placer = _Labeller()
    axes.add_artist(placer)
    axes._chromata_labeller = placer
    return placer


def _label(axes: Any, text: str, anchor: Any, candidates: list[tuple[float, float]], priority: float, **kw: Any) -> Any:
    """An annotation at data point `anchor`, offset (in points) by the first free candidate."""
    from matplotlib import patheffects

    ann = axes.annotate(
        text,
        tuple(float(v) for v in anchor),
        xytext=candidates[0],
        textcoords="offset points",
        path_effects=[patheffects.withStroke(linewidth=2.0, foreground="white", alpha=0.8)],
        zorder=7,
        **kw,
    )
    _labeller(axes).add(ann, candidates, priority)
    return ann


def _around(r: float = 4.0) -> list[tuple[float, float]]:
    """Offsets around a point: the four diagonals, then the four sides, then farther out."""
    out = []
    for s in (r, 2.5 * r):
        out += [(s, s), (-s, s), (s, -s), (-s, -s), (0.0, 1.5 * s), (0.0, -1.5 * s), (1.5 * s, 0.0), (-1.5 * s, 0.0)]
    return out


# -- chromaticity diagrams -----------------------------------------------------------------------


def _locus(observer: str, diagram: str, step: float = 1.0) -> tuple[Any, Any]:
    cmf = _observer(observer)
    wl = np.arange(_LOCUS_RANGE[0], _LOCUS_RANGE[1] + step / 2, step)
    XYZ = cmf.interpolate(wl).values.T
    return wl, _coords(XYZ_to_xy(XYZ), diagram)


def _inside_locus(pts: Any, observer: str, diagram: str) -> Any:
    from matplotlib.path import Path

    _, locus = _locus(observer, diagram)
    return Path(np.vstack([locus, locus[:1]])).contains_points(pts)


def plot_chromaticity_diagram(
    diagram: str = "CIE 1931", observer: str = "CIE 1931 2", axes: Any = None, fill: bool = True
) -> tuple[Any, Any]:
    """The spectral locus (380–700 nm) and the purple line, with wavelength ticks and labels,
    filled with approximate colours (clipped sRGB, normalised to the brightest channel).
    `diagram` is one of `DIAGRAMS`; `observer` names the CMFs. Returns ``(Figure, Axes)``.

    Examples
    --------
    >>> from chromata.plotting import plot_chromaticity_diagram
    >>> fig, axes = plot_chromaticity_diagram("CIE 1960 UCS", "CIE 1964 10")
    >>> axes.get_xlabel(), axes.get_ylabel()
    ('u', 'v')
    """
    diagram = _diagram(diagram)
    fig, axes = _target(axes)
    wl, locus = _locus(observer, diagram)
    closed = np.vstack([locus, locus[:1]])
    lo, hi = closed.min(0), closed.max(0)
    if fill:
        from matplotlib.path import Path

        n = 300
        gx, gy = np.meshgrid(np.linspace(lo[0], hi[0], n), np.linspace(lo[1], hi[1], n))
        pts = np.stack([gx.ravel(), gy.ravel()], -1)
        inside = Path(closed).contains_points(pts)
        xy = _from_coords(pts, diagram)
        XYZg = np.stack([xy[:, 0] / xy[:, 1], np.ones(len(xy)), (1 - xy.sum(1)) / xy[:, 1]], -1)
        rgb = XYZ_to_RGB(XYZg, "sRGB")
        rgb = np.clip(rgb / np.maximum(rgb.max(-1, keepdims=True), 1e-9), 0, 1)
        rgb = np.nan_to_num(color_space("sRGB").encode(rgb))
        rgba = np.concatenate([rgb, inside[:, None].astype(float)], -1).reshape(n, n, 4)
        axes.imshow(rgba, origin="lower", extent=(lo[0], hi[0], lo[1], hi[1]), interpolation="bilinear", zorder=0)
    axes.plot(closed[:, 0], closed[:, 1], color="black", lw=1, zorder=2)
    # Wavelength ticks: short strokes along the outward normal, labelled beyond them.
    span = float(np.max(hi - lo))
    centre = locus.mean(0)
    for rank, w in enumerate(_LOCUS_TICKS):
        k = int(np.argmin(np.abs(wl - w)))
        tangent = locus[min(k + 1, len(wl) - 1)] - locus[max(k - 1, 0)]
        normal = np.array([tangent[1], -tangent[0]])
        normal /= max(float(np.hypot(*normal)), 1e-12)
        if np.dot(normal, locus[k] - centre) < 0:
            normal = -normal
        tip = locus[k] + 0.015 * span * normal
        axes.plot([locus[k][0], tip[0]], [locus[k][1], tip[1]], color="black", lw=0.8, zorder=2)
        candidates = [(float(d * normal[0]), float(d * normal[1])) for d in (3.0, 7.0, 12.0)]
        _label(axes, f"{w}", tip, candidates, priority=rank, fontsize=7, color="#333333")
    labels = {"CIE 1931": ("x", "y"), "CIE 1960 UCS": ("u", "v"), "CIE 1976 UCS": ("u′", "v′")}[diagram]
    axes.set_xlabel(labels[0])
    axes.set_ylabel(labels[1])
    pad = 0.08 * span
    axes.set_xlim(lo[0] - pad, hi[0] + pad)
    axes.set_ylim(lo[1] - pad, hi[1] + pad)
    axes.set_title(f"{diagram} chromaticity diagram ({observer}°)" if observer[-1].isdigit() else f"{diagram} chromaticity diagram ({observer})")
    axes.set_aspect("equal")
    axes._chromata_observer = observer
    return fig, axes


def _diagram_target(axes: Any, diagram: str, observer: str | None) -> tuple[Any, Any]:
    """`axes` and its figure; without `axes`, a new chromaticity diagram to draw over."""
    if axes is None:
        return plot_chromaticity_diagram(diagram, observer or "CIE 1931 2")
    return axes.figure, axes


def _axes_observer(axes: Any, observer: str | None) -> str:
    """The observer asked for, else the one of the diagram already in `axes`, else CIE 1931 2°."""
    return observer or getattr(axes, "_chromata_observer", None) or "CIE 1931 2"


def plot_planckian_locus(
    diagram: str = "CIE 1931",
    axes: Any = None,
    temperatures: Sequence[float] = (1500, 2000, 2500, 3000, 4000, 5000, 6500, 10000),
    duv_bands: Sequence[float] = (-0.02, 0.02),
    observer: str | None = None,
) -> tuple[Any, Any]:
    """The Planckian locus (1000–100000 K), isotemperature lines (|Duv| ≤ 0.05) at
    `temperatures` and curves at the constant Duv of `duv_bands` (over a new chromaticity
    diagram unless `axes` is given), all clipped to the spectral
    locus and computed for `observer` (default: that of the diagram drawn in `axes`, else
    CIE 1931 2°). Each isotherm is labelled at its −Duv end when there is room. Returns
    ``(Figure, Axes)``.

    Examples
    --------
    >>> from chromata.plotting import plot_chromaticity_diagram, plot_planckian_locus
    >>> fig, axes = plot_chromaticity_diagram("CIE 1960 UCS")
    >>> fig, axes = plot_planckian_locus("CIE 1960 UCS", axes, temperatures=(2000, 4000, 6500))
    >>> sorted(t.get_text() for t in axes.texts if t.get_text().endswith("K"))
    ['2000 K', '4000 K', '6500 K']
    """
    diagram = _diagram(diagram)
    fig, axes = _diagram_target(axes, diagram, observer)
    observer = _axes_observer(axes, observer)

    def curve(T: Any, duv: Any) -> Any:
        pts = _coords(CCT_to_xy(np.stack([T, duv], -1), observer=observer), diagram)
        pts[~_inside_locus(pts, observer, diagram)] = np.nan
        return pts

    T = np.geomspace(1000, 100000, 400)
    axes.plot(*curve(T, np.zeros_like(T)).T, color="black", lw=1.2, label="Planckian locus", zorder=3)
    for d in duv_bands:
        axes.plot(*curve(T, np.full_like(T, d)).T, color="black", lw=0.6, ls="--", zorder=3)
    for rank, t in enumerate(temperatures):
        seg = curve(np.full(41, float(t)), np.linspace(-0.05, 0.05, 41))
        ok = np.isfinite(seg).all(-1)
        if ok.sum() < 2:
            continue
        seg = seg[ok]
        axes.plot(*seg.T, color="black", lw=0.6, zorder=3)
        end, direction = seg[0], seg[0] - seg[1]
        direction = direction / max(float(np.hypot(*direction)), 1e-12)
        side = np.array([-direction[1], direction[0]])
        candidates = [(float(d * direction[0] + s * side[0]), float(d * direction[1] + s * side[1])) for d in (3.0, 8.0) for s in (0.0, 6.0, -6.0)]
        _label(axes, f"{t:g} K", end, candidates, priority=100 + rank, fontsize=7)
    return fig, axes


def plot_white_points(
    names: Sequence[str] = ("A", "D50", "D65", "E"), diagram: str = "CIE 1931", axes: Any = None, observer: str | None = None
) -> tuple[Any, Any]:
    """The white points of named illuminants (`white_point`, for `observer`: default that of
    the diagram drawn in `axes`, else CIE 1931 2°), each marked and labelled. Returns
    ``(Figure, Axes)``.

    Examples
    --------
    >>> from chromata.plotting import plot_white_points
    >>> fig, axes = plot_white_points(("D50", "D65"), "CIE 1976 UCS", observer="CIE 1964 10")
    >>> [t.get_text() for t in axes.texts if t.get_text().startswith("D")]
    ['D50', 'D65']
    """
    diagram = _diagram(diagram)
    fig, axes = _diagram_target(axes, diagram, observer)
    observer = _axes_observer(axes, observer)
    for n in names:
        p = _coords(white_point(n, observer), diagram)
        axes.plot(*p, "o", color="white", mec="black", ms=5, zorder=5)
        _labeller(axes).add_marker(p, 6.0)
    for n in names:
        _label(axes, n, _coords(white_point(n, observer), diagram), _around(), priority=50, fontsize=8)
    return fig, axes


def plot_gamuts(spaces: Sequence[str] = ("sRGB", "Display P3", "Rec.2020"), diagram: str = "CIE 1931", axes: Any = None) -> tuple[Any, Any]:
    """The triangles of RGB colour spaces' primaries, with a legend. Returns ``(Figure, Axes)``.

    Examples
    --------
    >>> from chromata.plotting import plot_gamuts
    >>> fig, axes = plot_gamuts(("sRGB", "ACEScg"))
    >>> [t.get_text() for t in axes.get_legend().get_texts()]
    ['sRGB', 'ACEScg']
    """
    diagram = _diagram(diagram)
    fig, axes = _diagram_target(axes, diagram, None)
    for s in spaces:
        cs = color_space(s)
        tri = _coords(np.vstack([cs.primaries, cs.primaries[:1]]), diagram)
        axes.plot(*tri.T, lw=1.2, label=cs.name, zorder=4)
    axes.legend(fontsize=8, loc="upper right")
    return fig, axes


def plot_image_chromaticities(
    image: Any, space: str = "sRGB", encoded: bool = True, diagram: str = "CIE 1931", axes: Any = None, max_points: int = 20000
) -> tuple[Any, Any]:
    """A scatter of an image's pixel chromaticities (a random subset of at most `max_points`),
    each dot in the pixel's colour with a dark rim so that it reads over the diagram's fill.
    `image` is RGB in `space` (encoded unless `encoded=False`; uint8/uint16 scaled to [0, 1]).
    Returns ``(Figure, Axes)``.

    Examples
    --------
    >>> import numpy as np
    >>> from chromata.plotting import plot_image_chromaticities
    >>> image = np.array([[[255, 0, 0], [0, 255, 0], [0, 0, 255]]], dtype=np.uint8)
    >>> fig, axes = plot_image_chromaticities(image)
    >>> np.round(axes.collections[0].get_offsets(), 2).tolist()
    [[0.64, 0.33], [0.3, 0.6], [0.15, 0.06]]
    """
    diagram = _diagram(diagram)
    fig, axes = _diagram_target(axes, diagram, None)
    a = np.asarray(image)
    cs = color_space(space)
    scale = 255.0 if a.dtype == np.uint8 else 65535.0 if a.dtype == np.uint16 else 1.0
    rgb = a[..., :3].reshape(-1, 3).astype(np.float64) / scale
    if len(rgb) > max_points:
        rgb = rgb[np.random.default_rng(0).choice(len(rgb), max_points, replace=False)]
    lin = cs.decode(rgb) if encoded else rgb
    xy = XYZ_to_xy(lin @ cs.matrix_RGB_to_XYZ.T)
    ok = np.isfinite(xy).all(-1)
    colours = np.clip(cs.encode(np.clip(lin, 0, None)) if encoded else rgb, 0, 1)[ok]
    axes.scatter(*_coords(xy[ok], diagram).T, s=6, c=colours, edgecolors="black", linewidths=0.25, zorder=6)
    return fig, axes


def _spectral_band(wl: Any) -> Any:
    """sRGB colours of the monochromatic lights at `wl`, at equal brightness (for fills)."""
    band = np.clip(XYZ_to_RGB(_observer().interpolate(wl).values.T, "sRGB"), 0, None)
    band = band / np.maximum(band.max(-1, keepdims=True), 1e-12)
    # Fade towards white where the eye is insensitive, as the spectrum looks at its ends.
    y = _observer().interpolate(wl).values[1]
    weight = np.clip(y / 0.1, 0, 1)[:, None] ** 0.5
    band = band * weight + (1 - weight)
    return np.clip(color_space("sRGB").encode(band), 0, 1)


def plot_spectrum(
    sd: Spectrum, axes: Any = None, illuminant: Any = None, ylabel: str = "relative spectral power"
) -> tuple[Any, Any]:
    """Spectra as dark lines over fills of the spectral colours (one spectrum), or as lines of
    distinct dark colours with a legend (several; each line's label from `sd.labels`), with the
    axes labelled with their quantities and units. `illuminant` only matters for the legend's
    colour chips of reflectances. Returns ``(Figure, Axes)``.

    Examples
    --------
    >>> import chromata
    >>> from chromata.plotting import plot_spectrum
    >>> fig, axes = plot_spectrum(chromata.illuminant("D65"))
    >>> axes.get_xlabel()
    'wavelength λ (nm)'
    """
    sd = as_spectrum(sd)
    fig, axes = _target(axes, (7.0, 4.0))
    values = np.asarray(sd.values, dtype=float).reshape(-1, len(sd))
    wl = np.asarray(sd.wavelengths, dtype=float)
    top = float(np.nanmax(values)) if values.size and np.isfinite(values).any() else 1.0
    if len(values) == 1:
        from matplotlib.patches import Polygon

        band = _spectral_band(np.linspace(wl[0], wl[-1], max(2, int(wl[-1] - wl[0]) + 1)))
        image = axes.imshow(band[None, :, :], extent=(wl[0], wl[-1], 0, 1.05 * top), aspect="auto", interpolation="bilinear", zorder=1)
        under = Polygon(np.vstack([[wl[0], 0], np.c_[wl, np.nan_to_num(values[0])], [wl[-1], 0]]), closed=True, transform=axes.transData)
        image.set_clip_path(under)
        label = sd.labels[0] if sd.labels else None
        axes.plot(wl, values[0], color="#202020", lw=1.4, label=label, zorder=3)
    else:
        import matplotlib

        palette = matplotlib.colormaps["tab10"]
        for k, row in enumerate(values):
            label = sd.labels[k] if sd.labels and k < len(sd.labels) else None
            axes.plot(wl, row, color=palette(k % 10), lw=1.4, label=label, zorder=3)
    axes.set_xlim(wl[0], wl[-1])
    axes.set_ylim(min(0.0, float(np.nanmin(values))) if values.size else 0.0, 1.05 * top)
    axes.set_xlabel("wavelength λ (nm)")
    axes.set_ylabel(ylabel)
    if sd.labels:
        axes.legend(fontsize=7, ncol=2 if len(values) > 6 else 1)
    return fig, axes


def _spectrum_png(sd: Spectrum) -> bytes | None:
    try:
        import io

        fig, axes = _bare_figure((4.0, 2.4))
        plot_spectrum(sd, axes)
        fig.tight_layout()
        buf = io.BytesIO()
        fig.savefig(buf, format="png")
        return buf.getvalue()
    except ImportError:
        return None


class Swatch:
    """A colour shown as a swatch in Jupyter: `swatch(RGB, space)` (RGB encoded in `space`).

    Examples
    --------
    >>> from chromata.plotting import Swatch
    >>> Swatch([0.0, 0.0, 1.0], 'Display P3')._srgb().round(3).tolist()
    [[0.0, 0.0, 1.0]]
    """

    def __init__(self, RGB: Any, space: str = "sRGB") -> None:
        self.rgb = np.atleast_2d(np.asarray(RGB, dtype=np.float64))
        self.space = space

    def _srgb(self) -> Any:
        cs = color_space(self.space)
        lin = cs.decode(self.rgb)
        from .rgb import RGB_to_RGB

        return np.clip(RGB_to_RGB(lin, cs, "sRGB", encode=True), 0, 1)

    def _repr_html_(self) -> str:
        cells = "".join(
            f'<div style="display:inline-block;width:48px;height:48px;margin:2px;background:rgb({r * 255:.0f},{g * 255:.0f},{b * 255:.0f})"></div>'
            for r, g, b in self._srgb()
        )
        return f"<div>{cells}</div>"


def swatch(RGB: Any, space: str = "sRGB") -> Swatch:
    """Colours shown as swatches in Jupyter: RGB `(..., 3)` encoded in `space`, displayed
    through sRGB (clipped).

    Examples
    --------
    >>> from chromata.plotting import swatch
    >>> swatch([[1.0, 0.0, 0.0], [0.5, 0.5, 0.5]])._repr_html_().count('background:rgb')
    2
    """
    return Swatch(RGB, space)


__all__ += ["swatch", "Swatch"]


# TM-30 hue bins drawn in indicative colours: CAM02 hue 0°/90°/180°/270° (red, yellow,
# green-cyan, blue) mapped onto an HSV hue circle.
_CAM_HUE = [0.0, 90.0, 180.0, 270.0, 360.0]
_HSV_HUE = [0.0, 55.0, 150.0, 230.0, 360.0]


def _bin_colours(saturation: float = 0.75, value: float = 0.85) -> Any:
    import colorsys

    centres = 22.5 * np.arange(16) + 11.25
    hues = np.interp(centres, _CAM_HUE, _HSV_HUE) / 360.0
    return [colorsys.hsv_to_rgb(h, saturation, value) for h in hues]


def _tm30(sd: Any) -> Any:
    from .quality import colour_fidelity_index

    sd = as_spectrum(sd)
    if sd.shape != ():
        raise ValueError("plot_tm30 needs one spectrum (a Spectrum of shape ())")
    return colour_fidelity_index(sd, "ANSI/IES TM-30-20", additional_data=True)


def plot_tm30(sd: Spectrum, axes: Any = None, specification: Any = None) -> tuple[Any, Any]:
    """The ANSI/IES TM-30 colour vector graphic of a light: the reference's 16 hue-bin averages
    normalised onto the unit circle (black), the test light's at the same scale (red), an
    arrow per bin from reference to test. Returns (figure, axes).

    Each test point is the bin's unit reference direction plus (test − reference) / |reference|
    in CAM02-UCS a′b′, so saturation shifts read radially and hue shifts tangentially.

    Examples
    --------
    >>> import chromata
    >>> from chromata.plotting import plot_tm30
    >>> fig, axes = plot_tm30(chromata.illuminant('FL2'))
    >>> axes.get_title()
    'TM-30 colour vector graphic   Rf 70   Rg 86'
    """
    spec = specification if specification is not None else _tm30(sd)
    if axes is None:
        fig, axes = figure((6.0, 6.0))
    fig = axes.figure
    ref = np.asarray(spec.averages_reference, dtype=float)
    test = np.asarray(spec.averages_test, dtype=float)
    norm = np.hypot(ref[:, 0], ref[:, 1])[:, None]
    unit = ref / norm
    moved = unit + (test - ref) / norm
    colours = _bin_colours()
    for j in range(16):
        lo, hi = np.radians(22.5 * j), np.radians(22.5 * (j + 1))
        t = np.linspace(lo, hi, 12)
        wedge = np.concatenate([[[0.0, 0.0]], np.c_[1.5 * np.cos(t), 1.5 * np.sin(t)]])
        axes.fill(wedge[:, 0], wedge[:, 1], color=colours[j], alpha=0.35, lw=0)
        axes.annotate(
            "",
            xy=moved[j],
            xytext=unit[j],
            arrowprops={"arrowstyle": "-|>", "color": colours[j], "lw": 1.8, "shrinkA": 0, "shrinkB": 0},
        )
        c = 1.38 * np.array([np.cos((lo + hi) / 2), np.sin((lo + hi) / 2)])
        axes.text(c[0], c[1], str(j + 1), ha="center", va="center", fontsize=8)
    circle = np.linspace(0, 2 * np.pi, 361)
    axes.plot(np.cos(circle), np.sin(circle), color="black", lw=1.2, label="reference")
    closed = np.vstack([moved, moved[:1]])
    axes.plot(closed[:, 0], closed[:, 1], color="#c00000", lw=1.8, label="test")
    axes.set_xlim(-1.5, 1.5)
    axes.set_ylim(-1.5, 1.5)
    axes.set_aspect("equal")
    axes.set_xticks([])
    axes.set_yticks([])
    axes.set_title(f"TM-30 colour vector graphic   Rf {float(spec.R_f):.0f}   Rg {float(spec.R_g):.0f}", fontsize=10)
    axes.legend(loc="lower right", fontsize=8)
    return fig, axes


def plot_tm30_report(sd: Spectrum, name: str | None = None) -> tuple[Any, Any]:
    """A one-page ANSI/IES TM-30-20 report, laid out like the IES calculator's: the spectrum
    against its reference, the colour vector graphic, Rf,hj and Rcs,hj per hue bin, and the
    summary numbers (Rf, Rg, CCT, Duv, and CIE 13.3 Ra and R9 beside them). Returns
    (figure, axes array).

    Examples
    --------
    >>> import chromata
    >>> from chromata.plotting import plot_tm30_report
    >>> fig, axes = plot_tm30_report(chromata.illuminant('FL2'), 'FL2')
    >>> len(axes)
    4
    """
    from .quality import colour_rendering_index, reference_illuminant

    sd = as_spectrum(sd)
    spec = _tm30(sd)
    cri = colour_rendering_index(sd, additional_data=True)
    _mpl()
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(11.0, 8.5), dpi=100)
    grid = fig.add_gridspec(2, 2, width_ratios=[1.15, 1.0])
    ax_sd = fig.add_subplot(grid[0, 0])
    ax_cvg = fig.add_subplot(grid[:, 1])
    sub = grid[1, 0].subgridspec(2, 1, hspace=0.45)
    ax_rf, ax_rcs = fig.add_subplot(sub[0]), fig.add_subplot(sub[1])
    wl = sd.wavelengths
    keep = (wl >= 380) & (wl <= 780)
    test = Spectrum(wl[keep], sd.values[keep])
    reference = reference_illuminant(float(spec.CCT), "CIE 2017", wl[keep])
    # Both at the same luminous weight (Σ S ȳ), as the IES calculator draws them.
    def y(s: Spectrum) -> float:
        return float(sd_to_XYZ(s)[1])

    scale = np.nanmax(test.values) / y(test)
    ax_sd.plot(wl[keep], reference.values / y(reference) / scale, color="black", lw=1.2, label=f"reference ({spec.reference})")
    ax_sd.plot(wl[keep], test.values / y(test) / scale, color="#c00000", lw=1.6, label="test")
    ax_sd.set_xlabel("wavelength (nm)")
    ax_sd.set_ylabel("relative spectral power (test peak = 1)")
    ax_sd.set_xlim(380, 780)
    ax_sd.set_title("spectral power distribution", fontsize=10)
    ax_sd.legend(fontsize=8)
    plot_tm30(sd, ax_cvg, specification=spec)
    colours = _bin_colours()
    bins = np.arange(1, 17)
    ax_rf.bar(bins, spec.R_fs, color=colours)
    ax_rf.set_ylim(0, 100)
    ax_rf.set_ylabel("Rf,h")
    ax_rf.set_xticks(bins)
    ax_rf.set_title("local colour fidelity per hue bin", fontsize=10)
    for j, v in zip(bins, spec.R_fs):
        ax_rf.text(float(j), float(v) + 2, f"{v:.0f}", ha="center", fontsize=7)
    ax_rcs.bar(bins, spec.R_cs, color=colours)
    ax_rcs.axhline(0, color="black", lw=0.8)
    lim = max(30.0, float(np.nanmax(np.abs(spec.R_cs))) + 5)
    ax_rcs.set_ylim(-lim, lim)
    ax_rcs.set_ylabel("Rcs,h (%)")
    ax_rcs.set_xticks(bins)
    ax_rcs.set_xlabel("hue bin")
    ax_rcs.set_title("local chroma shift per hue bin", fontsize=10)
    title = name or "test light"
    fig.suptitle(
        f"ANSI/IES TM-30-20 — {title}:  Rf {float(spec.R_f):.0f}   Rg {float(spec.R_g):.0f}   "
        f"CCT {float(spec.CCT):.0f} K   Duv {float(spec.D_uv):+.4f}   (CIE 13.3 Ra {float(cri.Q_a):.0f}, R9 {float(cri.Q_as[8]):.0f})",
        fontsize=11,
    )
    fig.subplots_adjust(left=0.07, right=0.97, top=0.9, bottom=0.08, wspace=0.15, hspace=0.3)
    return fig, np.array([ax_sd, ax_cvg, ax_rf, ax_rcs])
