"""`chromata demo`: the 24 ColorChecker patches (N. Ohta's reflectances) rendered under
illuminant A, adapted to D65 with every chromatic adaptation transform, and compared with the
chart rendered directly under D65 (CIEDE2000, D65 white). Writes a figure: the chart under A as
a camera without white balance would show it, one chart per transform with its mean and maximum
ΔE2000 (the best transform marked), and the D65 reference, under a title. PNG or PDF figures are
drawn with matplotlib (the `plot` extra); an SVG figure needs nothing but the package (its text
is real text, set by the viewer's fonts)."""

from __future__ import annotations

import os
import pathlib
from typing import Any

import numpy as np

from .adaptation import CHROMATIC_ADAPTATION_TRANSFORMS, chromatic_adaptation
from .colorimetry import XYZ_to_Lab, delta_E, sd_to_XYZ
from .rgb import XYZ_to_RGB, color_space
from .spectral import Spectrum

__all__ = ["run_demo"]

DATA = pathlib.Path(__file__).parent / "data" / "colorchecker" / "colorchecker_n_ohta.csv"
PHOTO = pathlib.Path(__file__).parent / "data" / "photos" / "hopper.jpg"

# The lights of the lecture's Figure 2.15: one photograph, taken as seen under D65, shown as it
# would look under each light to an observer adapted to D65 (CAT02 from D65 to the light).
PHOTO_LIGHTS = (("D65 (as shot)", "D65"), ("incandescent: A, 2856 K", "A"), ("tungsten halogen, 3200 K", "3200K"), ("D50", "D50"), ("equal energy: E", "E"), ("fluorescent: F2", "FL2"))

def _chart(srgb: Any, patch: int = 28, gap: int = 4) -> Any:
    """A 4 × 6 chart image from 24 encoded sRGB colours."""
    h = 4 * patch + 5 * gap
    w = 6 * patch + 7 * gap
    img = np.full((h, w, 3), 0.12)
    for i, c in enumerate(np.clip(srgb, 0, 1)):
        r, q = divmod(i, 6)
        y, x = gap + r * (patch + gap), gap + q * (patch + gap)
        img[y : y + patch, x : x + patch] = c
    return img


def _results() -> tuple[list[tuple[str, float, float]], list[tuple[str, Any]]]:
    patches = Spectrum.read_csv(DATA)
    flat = Spectrum(patches.wavelengths, np.ones(len(patches)))
    XYZ_A = sd_to_XYZ(patches, illuminant="A")
    XYZ_D65 = sd_to_XYZ(patches, illuminant="D65")
    W_A = sd_to_XYZ(flat, illuminant="A")
    W_D65 = sd_to_XYZ(flat, illuminant="D65")
    srgb = color_space("sRGB")
    lab_ref = XYZ_to_Lab(XYZ_D65, W_D65)

    def show(XYZ: Any) -> Any:
        # XYZ relative to the D65 white → sRGB, adapted (Bradford) to sRGB's nominal white.
        adapted = chromatic_adaptation(XYZ, W_D65, srgb.white_XYZ, "Bradford")
        return np.clip(XYZ_to_RGB(adapted, srgb, encode=True), 0, 1)

    rows = []
    charts = [("under A, no adaptation", show(XYZ_A / W_A[1] * W_D65[1]))]
    for name in CHROMATIC_ADAPTATION_TRANSFORMS:
        adapted = chromatic_adaptation(XYZ_A, W_A, W_D65, name)
        d = delta_E(XYZ_to_Lab(adapted, W_D65), lab_ref)
        rows.append((name, float(d.mean()), float(d.max())))
        charts.append((name, show(adapted)))
    charts.append(("reference: under D65", show(XYZ_D65)))
    return rows, charts


_TITLE = "ColorChecker (N. Ohta) under illuminant A, adapted to D65 by each transform"
_SUBTITLE = "CIEDE2000 against the chart rendered under D65 (mean / max); ★ the lowest mean"


def _caption(name: str, rows: list[tuple[str, float, float]], best: str) -> tuple[str, str]:
    stats = {n: (m, x) for n, m, x in rows}
    if name not in stats:
        return name, ""
    m, x = stats[name]
    return ("★ " if name == best else "") + name, f"ΔE00 {m:.2f} / {x:.2f}"


def _figure_matplotlib(rows: list[tuple[str, float, float]], charts: list[tuple[str, Any]], best: str) -> Any:
    from matplotlib.figure import Figure

    cols = 5
    nrows = -(-len(charts) // cols)
    fig = Figure(figsize=(2.6 * cols, 2.15 * nrows + 0.9), dpi=110)
    fig.suptitle(f"{_TITLE}\n{_SUBTITLE}", fontsize=11)
    for k, (name, srgb) in enumerate(charts):
        ax = fig.add_subplot(nrows, cols, k + 1)
        ax.imshow(_chart(srgb), interpolation="nearest")
        ax.set_xticks([])
        ax.set_yticks([])
        title, stats = _caption(name, rows, best)
        ax.set_title(title, fontsize=9, fontweight="bold" if name == best else "normal")
        if stats:
            ax.set_xlabel(stats, fontsize=8)
        if name == best:
            for side in ax.spines.values():
                side.set_edgecolor("#d08000")
                side.set_linewidth(3)
    fig.subplots_adjust(left=0.01, right=0.99, bottom=0.03, top=1 - 0.9 / (2.15 * nrows + 0.9), wspace=0.06, hspace=0.35)
    return fig


def _figure_svg(rows: list[tuple[str, float, float]], charts: list[tuple[str, Any]], best: str) -> str:
    from xml.sax.saxutils import escape

    patch, gap, cols = 26, 4, 5
    tw, th = 6 * patch + 7 * gap, 4 * patch + 5 * gap
    cell_w, cell_h = tw + 24, th + 56
    top = 64
    nrows = -(-len(charts) // cols)
    width, height = cols * cell_w + 16, top + nrows * cell_h
    out = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" viewBox="0 0 {width} {height}" font-family="sans-serif">',
        f'<rect width="{width}" height="{height}" fill="white"/>',
        f'<text x="{width / 2}" y="24" font-size="16" text-anchor="middle">{escape(_TITLE)}</text>',
        f'<text x="{width / 2}" y="46" font-size="13" text-anchor="middle">{escape(_SUBTITLE)}</text>',
    ]
    for k, (name, srgb) in enumerate(charts):
        r, q = divmod(k, cols)
        x0, y0 = 16 + q * cell_w, top + r * cell_h
        title, stats = _caption(name, rows, best)
        weight = ' font-weight="bold"' if name == best else ""
        out.append(f'<text x="{x0 + tw / 2}" y="{y0 + 14}" font-size="12" text-anchor="middle"{weight}>{escape(title)}</text>')
        border = ' stroke="#d08000" stroke-width="3"' if name == best else ""
        out.append(f'<rect x="{x0}" y="{y0 + 20}" width="{tw}" height="{th}" fill="#1f1f1f"{border}/>')
        for i, c in enumerate(np.clip(srgb, 0, 1)):
            pr, pq = divmod(i, 6)
            rgb = ",".join(str(int(round(v * 255))) for v in c)
            out.append(f'<rect x="{x0 + gap + pq * (patch + gap)}" y="{y0 + 20 + gap + pr * (patch + gap)}" width="{patch}" height="{patch}" fill="rgb({rgb})"/>')
        if stats:
            out.append(f'<text x="{x0 + tw / 2}" y="{y0 + 20 + th + 16}" font-size="11" text-anchor="middle">{escape(stats)}</text>')
    out.append("</svg>")
    return "\n".join(out) + "\n"


def _photo_panels() -> list[tuple[str, Any]]:
    from .image import read_image, white_balance

    image, _ = read_image(PHOTO)
    panels = []
    for title, light in PHOTO_LIGHTS:
        shown = image if light == "D65" else white_balance(image, "D65", light, "CAT02", highlights="clip", dither=False)
        panels.append((title, shown))
    return panels


def _photo_figure_matplotlib(panels: list[tuple[str, Any]]) -> Any:
    from matplotlib.figure import Figure

    fig = Figure(figsize=(9.0, 7.4), dpi=110)
    fig.suptitle("One photograph under six lights: CAT02 from D65 to each light's white\n(as an observer adapted to D65 would see it)", fontsize=11)
    for k, (title, image) in enumerate(panels):
        ax = fig.add_subplot(2, 3, k + 1)
        ax.imshow(image, interpolation="lanczos")
        ax.set_title(title, fontsize=9)
        ax.set_xticks([])
        ax.set_yticks([])
    fig.text(0.5, 0.015, "Photograph: Commodore Grace M. Hopper, U.S. Navy (public domain)", ha="center", fontsize=7, color="#555555")
    fig.subplots_adjust(left=0.02, right=0.98, bottom=0.05, top=0.88, wspace=0.05, hspace=0.15)
    return fig


def run_demo(output: str | os.PathLike[str] = "chromata-demo.png", overwrite: bool = True, photo: bool = False) -> dict[str, Any]:
    """Runs the demo and writes its figure to `output` (PNG or PDF through matplotlib; SVG
    with no dependency), atomically; returns ``{"rows": [(transform, mean ΔE2000, max
    ΔE2000)], "best": transform, "output": path}``. With `photo=True` the figure is instead
    the lecture's Figure 2.15: a photograph (shipped with the package, public domain) shown
    under D65, A, 3200 K tungsten, D50, E and F2 by CAT02 from D65 (matplotlib).

    Examples
    --------
    >>> import os, tempfile
    >>> from chromata.demo import run_demo
    >>> result = run_demo(os.path.join(tempfile.mkdtemp(), "demo.svg"))
    >>> result["best"] in [name for name, _, _ in result["rows"]]
    True
    """
    rows, charts = _results()
    best = min(rows, key=lambda r: r[1])[0]
    path = os.fspath(output)
    if photo:
        # The figure of the photograph under each light (PNG or PDF, matplotlib); the
        # ColorChecker results are still returned (and printed by the CLI).
        from .plotting import save

        save(_photo_figure_matplotlib(_photo_panels()), path, overwrite=overwrite)
        return {"rows": rows, "best": best, "output": path, "photo": [light for _, light in PHOTO_LIGHTS]}
    if path.lower().endswith(".svg"):
        from ._util import write_atomic

        svg = _figure_svg(rows, charts, best).encode()
        write_atomic(path, lambda f: f.write(svg), overwrite)
    else:
        try:
            import matplotlib  # noqa: F401
        except ImportError:
            raise ImportError(
                f'{path}: the demo draws PNG and PDF figures with matplotlib (pip install "chromata[plot]"); '
                "without it, write an SVG figure: -o chromata-demo.svg"
            ) from None
        from .plotting import save

        save(_figure_matplotlib(rows, charts, best), path, overwrite=overwrite)
    return {"rows": rows, "best": best, "output": path}
