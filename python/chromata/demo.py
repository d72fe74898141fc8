"""`chromata demo`: the 24 ColorChecker patches (N. Ohta's reflectances) rendered under
illuminant A, adapted to D65 with every chromatic adaptation transform, and compared with the
chart rendered directly under D65 (CIEDE2000, D65 white). Writes a PNG figure: the chart under A
as a camera without white balance would show it, one chart per transform, and the D65 reference.
Needs nothing but the package (labels use a built-in 3×5 pixel font)."""

from __future__ import annotations

import os
import pathlib
from typing import Any

import numpy as np

from .adaptation import CHROMATIC_ADAPTATION_TRANSFORMS, chromatic_adaptation
from .colorimetry import XYZ_to_Lab, delta_E, sd_to_XYZ
from .image import write_image
from .rgb import XYZ_to_RGB, color_space
from .spectral import Spectrum

__all__ = ["run_demo"]

DATA = pathlib.Path(__file__).parent / "data" / "colorchecker" / "colorchecker_n_ohta.csv"

# A 3×5 pixel font: each glyph is five rows of three bits.
_FONT = {
    "A": "010101111101101", "B": "110101110101110", "C": "011100100100011", "D": "110101101101110",
    "E": "111100110100111", "F": "111100110100100", "G": "011100101101011", "H": "101101111101101",
    "I": "111010010010111", "J": "001001001101010", "K": "101101110101101", "L": "100100100100111",
    "M": "101111111101101", "N": "110101101101101", "O": "010101101101010", "P": "110101110100100",
    "Q": "010101101110011", "R": "110101110101101", "S": "011100010001110", "T": "111010010010010",
    "U": "101101101101111", "V": "101101101101010", "W": "101101111111101", "X": "101101010101101",
    "Y": "101101010010010", "Z": "111001010100111", "0": "111101101101111", "1": "010110010010111",
    "2": "110001010100111", "3": "110001010001110", "4": "101101111001001", "5": "111100110001110",
    "6": "011100111101111", "7": "111001010010010", "8": "111101111101111", "9": "111101111001110",
    " ": "000000000000000", ".": "000000000000010", "-": "000000111000000", ":": "000010000010000",
}


def _text(canvas: Any, x: int, y: int, text: str, scale: int = 2) -> None:
    for k, ch in enumerate(text.upper()):
        glyph = _FONT.get(ch, _FONT[" "])
        for r in range(5):
            for c in range(3):
                if glyph[r * 3 + c] == "1":
                    x0, y0 = x + (k * 4 + c) * scale, y + r * scale
                    canvas[y0 : y0 + scale, x0 : x0 + scale] = 0.92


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


def run_demo(output: str | os.PathLike[str] = "chromata-demo.png", overwrite: bool = True) -> dict[str, Any]:
    """Runs the demo; returns {"rows": [(transform, mean ΔE2000, max ΔE2000)], "output": path}."""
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
        return XYZ_to_RGB(adapted, srgb, encode=True)

    rows = []
    charts = [("UNDER A NO ADAPTATION", show(XYZ_A / W_A[1] * W_D65[1]))]
    for name in CHROMATIC_ADAPTATION_TRANSFORMS:
        adapted = chromatic_adaptation(XYZ_A, W_A, W_D65, name)
        d = delta_E(XYZ_to_Lab(adapted, W_D65), lab_ref)
        rows.append((name, float(d.mean()), float(d.max())))
        charts.append((name, show(adapted)))
    charts.append(("REFERENCE D65", show(XYZ_D65)))

    tiles = [_chart(c) for _, c in charts]
    th, tw = tiles[0].shape[:2]
    label = 18
    cols = 5
    nrows = -(-len(tiles) // cols)
    pad = 10
    canvas = np.full((pad + nrows * (th + label + pad), pad + cols * (tw + pad), 3), 0.06)
    for k, ((name, _), tile) in enumerate(zip(charts, tiles)):
        r, q = divmod(k, cols)
        y, x = pad + r * (th + label + pad), pad + q * (tw + pad)
        _text(canvas, x, y + 2, name[:28])
        canvas[y + label : y + label + th, x : x + tw] = tile
    write_image(output, canvas.astype(np.float32), bit_depth=8, overwrite=overwrite)
    return {"rows": rows, "output": os.fspath(output)}
