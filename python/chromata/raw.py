"""Raw photographs: decoding and demosaicing by LibRaw (through rawpy, the optional
``chromata[raw]`` extra), colour by chromata's DNG model.

- `read_raw(path)`: the demosaiced camera-space image (linear, black subtracted, 1.0 at the white
  level, no white balance and no camera matrix applied by LibRaw) with its `CameraProfile` and
  as-shot white. For DNG files the profile and white come from the file's own tags, read by
  chromata; for proprietary raws (CR2/CR3, NEF, ARW, RAF, …) from LibRaw: its camera matrix as a
  one-calibration profile under D65 and its as-shot multipliers — ``source`` says which.
- `develop_raw(path, white="as-shot", ...)`: the image in an RGB space: camera → XYZ D50 at the
  chosen white (`matrix_camera_to_XYZ`, so the white becomes neutral), Bradford D50 → the space's
  white, the space's matrix, 2^(BaselineExposure + exposure), then highlights and encoding by the
  same compiled kernel as `white_balance`.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ._util import ChromataWarning, _pipeline
from .camera import CameraProfile, camera_neutral_to_xy, matrix_camera_to_XYZ, read_dng_info, xy_to_camera_neutral
from .colorimetry import xy_to_XYZ
from .adaptation import matrix_chromatic_adaptation
from .rgb import color_space

__all__ = ["RawImage", "develop_raw", "read_raw"]

_PCS_WHITE = (0.3457, 0.3585)


def _rawpy() -> Any:
    try:
        import rawpy
    except ImportError:
        raise ImportError("reading raw files needs rawpy (LibRaw): pip install 'chromata[raw]'") from None
    return rawpy


@dataclass
class RawImage:
    """A demosaiced raw image in its camera's own space, with what is needed to develop it.
    ``camera_codes`` are LibRaw's 16-bit output (65535 at the white level); ``camera_rgb`` the
    same as float32 in [0, 1].

    Examples
    --------
    >>> import os, tempfile, numpy as np, tifffile, chromata
    >>> srational = lambda m: [v for x in np.ravel(m) for v in (round(x * 10000), 10000)]
    >>> cm = [[0.6, -0.1, -0.05], [-0.5, 1.4, 0.1], [-0.1, 0.2, 0.7]]  # ColorMatrix1: XYZ → camera at D65
    >>> tags = [(50706, 'B', 4, (1, 4, 0, 0), True), (50707, 'B', 4, (1, 1, 0, 0), True), (50708, 's', 0, 'Example Camera', True), (271, 's', 0, 'chromata', True), (272, 's', 0, 'Example', True)]
    >>> tags += [(33421, 'H', 2, (2, 2), True), (33422, 'B', 4, (0, 1, 1, 2), True), (50710, 'B', 3, (0, 1, 2), True), (50711, 'H', 1, (1,), True), (50714, 'H', 1, (0,), True), (50717, 'H', 1, (65535,), True)]  # 2×2 RGGB mosaic, levels
    >>> tags += [(50721, '2i', 9, srational(cm), True), (50778, 'H', 1, (21,), True), (50728, '2I', 3, [5, 10, 10, 10, 7, 10], True)]  # ColorMatrix1 under D65, AsShotNeutral
    >>> path = os.path.join(tempfile.mkdtemp(), 'example.dng')
    >>> tifffile.imwrite(path, np.full((64, 64), 20000, np.uint16), photometric=32803, extratags=tags, subfiletype=0)
    >>> raw = chromata.read_raw(path)
    >>> type(raw).__name__, raw.camera_codes.dtype.name
    ('RawImage', 'uint16')
    """

    path: str
    camera_codes: NDArray[np.uint16]
    profile: CameraProfile
    as_shot_neutral: NDArray[np.float64] | None
    as_shot_xy: NDArray[np.float64] | None
    baseline_exposure: float
    source: str
    info: dict[str, Any] = field(default_factory=dict)

    @property
    def camera_rgb(self) -> NDArray[np.float32]:
        return self.camera_codes.astype(np.float32) * np.float32(1 / 65535)


def read_raw(path: str | os.PathLike[str], *, demosaic: str = "AHD", half_size: bool = False) -> RawImage:
    """Decodes and demosaics a raw file with LibRaw (`demosaic`: "AHD", "DCB", "VNG", "PPG",
    "linear", … — LibRaw's algorithms; `half_size` bins 2×2 instead) and returns the camera-space
    image with its profile: from the DNG tags for a DNG, else from LibRaw's camera matrix.

    Examples
    --------
    >>> import os, tempfile, numpy as np, tifffile, chromata
    >>> srational = lambda m: [v for x in np.ravel(m) for v in (round(x * 10000), 10000)]
    >>> cm = [[0.6, -0.1, -0.05], [-0.5, 1.4, 0.1], [-0.1, 0.2, 0.7]]  # ColorMatrix1: XYZ → camera at D65
    >>> tags = [(50706, 'B', 4, (1, 4, 0, 0), True), (50707, 'B', 4, (1, 1, 0, 0), True), (50708, 's', 0, 'Example Camera', True), (271, 's', 0, 'chromata', True), (272, 's', 0, 'Example', True)]
    >>> tags += [(33421, 'H', 2, (2, 2), True), (33422, 'B', 4, (0, 1, 1, 2), True), (50710, 'B', 3, (0, 1, 2), True), (50711, 'H', 1, (1,), True), (50714, 'H', 1, (0,), True), (50717, 'H', 1, (65535,), True)]  # 2×2 RGGB mosaic, levels
    >>> tags += [(50721, '2i', 9, srational(cm), True), (50778, 'H', 1, (21,), True), (50728, '2I', 3, [5, 10, 10, 10, 7, 10], True)]  # ColorMatrix1 under D65, AsShotNeutral
    >>> path = os.path.join(tempfile.mkdtemp(), 'example.dng')
    >>> tifffile.imwrite(path, np.full((64, 64), 20000, np.uint16), photometric=32803, extratags=tags, subfiletype=0)
    >>> raw = chromata.read_raw(path)  # decoded by rawpy (LibRaw); the colour tags read by chromata
    >>> raw.source, raw.profile.illuminants
    ('DNG tags', [21])
    """
    rawpy = _rawpy()
    path = os.fspath(path)
    dng = None
    try:
        dng = read_dng_info(path)
    except ValueError as e:
        # Only a file that is not a DNG at all (a CR2, NEF, … or no TIFF) gets LibRaw's profile;
        # a DNG whose colour tags are bad is an error, not a silent fallback to other colours.
        if "not a DNG" not in str(e) and "not a TIFF/DNG" not in str(e) and "BigTIFF" not in str(e):
            raise
        dng = None
    try:
        raw = rawpy.imread(path)
    except rawpy.LibRawError as e:
        raise ValueError(f"{path}: LibRaw cannot read it ({e})") from None
    with raw:
        algorithms = {a.name.lower(): a for a in rawpy.DemosaicAlgorithm}
        key = demosaic.lower().replace(" ", "_")
        if key not in algorithms:
            raise ValueError(f"unknown demosaic algorithm {demosaic!r}; known: {', '.join(sorted(algorithms))}")
        try:
            rgb16 = raw.postprocess(
                demosaic_algorithm=algorithms[key],
                half_size=half_size,
                output_color=rawpy.ColorSpace.raw,
                gamma=(1, 1),
                no_auto_bright=True,
                use_camera_wb=False,
                use_auto_wb=False,
                user_wb=[1.0, 1.0, 1.0, 1.0],
                output_bps=16,
                highlight_mode=rawpy.HighlightMode.Ignore,
            )
        except rawpy.LibRawError as e:
            raise ValueError(f"{path}: LibRaw cannot decode it ({e})") from None
        meta = {
            "black_level_per_channel": list(raw.black_level_per_channel),
            "white_level": int(raw.white_level),
            "color_desc": raw.color_desc.decode(errors="replace"),
            "sizes": {"raw": [raw.sizes.raw_width, raw.sizes.raw_height], "image": [raw.sizes.width, raw.sizes.height]},
        }
        if dng is not None:
            profile, neutral, xy = dng["profile"], dng["as_shot_neutral"], dng["as_shot_xy"]
            baseline = float(dng["baseline_exposure"])
            source = "DNG tags"
            meta["dng"] = {k: v for k, v in dng.items() if k != "profile"}
        else:
            cam_xyz = np.asarray(raw.rgb_xyz_matrix, dtype=float)[:3]
            if not np.all(np.isfinite(cam_xyz)) or abs(np.linalg.det(cam_xyz)) < 1e-9:
                raise ValueError(f"{path}: LibRaw has no colour matrix for this camera")
            profile = CameraProfile([cam_xyz], [21])
            wb = np.asarray(raw.camera_whitebalance, dtype=float)[:3]
            neutral = (1.0 / wb) / np.max(1.0 / wb) if np.all(wb > 0) else None
            xy = camera_neutral_to_xy(neutral, profile) if neutral is not None else None
            baseline = 0.0
            source = "LibRaw camera matrix (one calibration, D65) and its as-shot multipliers"
    return RawImage(
        path=path,
        camera_codes=np.ascontiguousarray(rgb16),
        profile=profile,
        as_shot_neutral=None if neutral is None else np.asarray(neutral, dtype=float),
        as_shot_xy=None if xy is None else np.asarray(xy, dtype=float),
        baseline_exposure=baseline,
        source=source,
        info=meta,
    )


def _white(raw: RawImage, white: Any, neutral: Any, patch: Any) -> tuple[NDArray[np.float64], str]:
    """The white xy to develop at, and how it was chosen."""
    from .image import light_xy

    if neutral is not None:
        n = np.asarray(neutral, dtype=float)
        if n.shape != (3,) or not np.all(np.isfinite(n) & (n > 0)):
            raise ValueError(f"neutral must be three positive camera values, got {neutral!r}")
        return camera_neutral_to_xy(n, raw.profile), "neutral"
    if patch is not None:
        x, y, w, h = (int(v) for v in patch)
        H, W = raw.camera_codes.shape[:2]
        if not (0 <= x < W and 0 <= y < H and w > 0 and h > 0 and x + w <= W and y + h <= H):
            raise ValueError(f"patch {patch!r} is not inside the {W}×{H} image")
        n = raw.camera_codes[y : y + h, x : x + w].reshape(-1, 3).astype(np.float64).mean(0) / 65535
        if not np.all(n > 0):
            raise ValueError(f"patch {patch!r} has a channel with no signal: {n}")
        return camera_neutral_to_xy(n, raw.profile), "patch"
    if isinstance(white, str) and white.lower().replace("_", "-") == "as-shot":
        if raw.as_shot_xy is None or not np.all(np.isfinite(raw.as_shot_xy)):
            raise ValueError(f"{raw.path}: has no as-shot white (AsShotNeutral/AsShotWhiteXY); pass white= or neutral=")
        return raw.as_shot_xy, "as shot"
    if isinstance(white, str) and white.lower() in ("auto", "gray-world", "grey-world"):
        img = raw.camera_codes.reshape(-1, 3)
        ok = np.all(img < 64224, axis=1) & np.all(img > 131, axis=1)  # 0.2 %–98 % of the white level
        if ok.sum() < 100:
            raise ValueError(f"{raw.path}: too few unclipped pixels to estimate the white")
        n = img[ok].astype(np.float64).mean(0) / 65535
        return camera_neutral_to_xy(n, raw.profile), "auto (gray world in camera space)"
    return np.asarray(light_xy(white), dtype=float), "given"


def develop_raw(
    source: str | os.PathLike[str] | RawImage,
    white: Any = "as-shot",
    *,
    neutral: Any = None,
    patch: Any = None,
    space: str = "ProPhoto RGB",
    exposure: float = 0.0,
    encoded: bool = True,
    highlights: str = "clip",
    dtype: str = "float32",
    consume: bool = False,
) -> tuple[NDArray[Any], dict[str, Any]]:
    """Develops a raw file (or a `RawImage`) into `space`: returns float32 `(H, W, 3)` pixels
    (encoded with the space's transfer function unless ``encoded=False``) and a dict of every
    parameter that decided them (white xy with CCT/Duv and DNG temperature/tint, how it was
    chosen, the camera → XYZ D50 and full matrices, exposure, profile source).

    `white`: "as-shot" (AsShotNeutral / AsShotWhiteXY, or LibRaw's multipliers), "auto" (gray
    world on the camera image), or any light `light_xy` takes ("D65", "5200K", "5200K/+10",
    "0.33,0.34"); `neutral=` a camera neutral; `patch=(x, y, w, h)` a region that should be
    neutral. `exposure` in EV is added to the file's BaselineExposure. `highlights`: "clip" (the
    plain matrix), "preserve" or "compress", as `white_balance`. ``dtype="uint16"`` returns 16-bit
    codes instead (the integer kernel, for 16-bit files), values outside [0, 1] clipped; with
    ``consume=True`` they are written over the `RawImage`'s camera codes (no second image in
    memory; the RawImage is spent). A path given as `source` is always developed that way.

    Examples
    --------
    >>> import os, tempfile, numpy as np, tifffile, chromata
    >>> srational = lambda m: [v for x in np.ravel(m) for v in (round(x * 10000), 10000)]
    >>> cm = [[0.6, -0.1, -0.05], [-0.5, 1.4, 0.1], [-0.1, 0.2, 0.7]]  # ColorMatrix1: XYZ → camera at D65
    >>> tags = [(50706, 'B', 4, (1, 4, 0, 0), True), (50707, 'B', 4, (1, 1, 0, 0), True), (50708, 's', 0, 'Example Camera', True), (271, 's', 0, 'chromata', True), (272, 's', 0, 'Example', True)]
    >>> tags += [(33421, 'H', 2, (2, 2), True), (33422, 'B', 4, (0, 1, 1, 2), True), (50710, 'B', 3, (0, 1, 2), True), (50711, 'H', 1, (1,), True), (50714, 'H', 1, (0,), True), (50717, 'H', 1, (65535,), True)]  # 2×2 RGGB mosaic, levels
    >>> tags += [(50721, '2i', 9, srational(cm), True), (50778, 'H', 1, (21,), True), (50728, '2I', 3, [5, 10, 10, 10, 7, 10], True)]  # ColorMatrix1 under D65, AsShotNeutral
    >>> path = os.path.join(tempfile.mkdtemp(), 'example.dng')
    >>> tifffile.imwrite(path, np.full((64, 64), 20000, np.uint16), photometric=32803, extratags=tags, subfiletype=0)
    >>> rgb, report = chromata.develop_raw(path, 'as-shot', space='sRGB')
    >>> rgb.dtype.name, rgb.shape[-1], report['white']['how']
    ('float32', 3, 'as shot')
    """
    from .temperature import uv_to_CCT, xy_to_temperature_tint
    from .colorimetry import xy_to_uv

    own = consume or not isinstance(source, RawImage)  # a RawImage made here can be converted in place
    raw = source if isinstance(source, RawImage) else read_raw(source)
    if not np.isfinite(exposure):
        raise ValueError(f"exposure must be a finite number of EV, got {exposure}")
    xy, how = _white(raw, white, neutral, patch)
    cs = color_space(space)
    camera_white = xy_to_camera_neutral(xy, raw.profile)
    to_pcs = matrix_camera_to_XYZ(xy, raw.profile)
    if dtype not in ("float32", "uint16"):
        raise ValueError(f"dtype must be 'float32' or 'uint16', got {dtype!r}")
    d50_to_space = matrix_chromatic_adaptation(xy_to_XYZ(_PCS_WHITE), cs.white_XYZ, "Bradford")
    ev = float(raw.baseline_exposure) + float(exposure)
    m = (2.0**ev) * (cs.matrix_XYZ_to_RGB @ d50_to_space @ to_pcs)
    transfer = cs.transfer if encoded else "linear"
    from .image import HIGHLIGHT_MODES

    if highlights not in HIGHLIGHT_MODES:
        raise ValueError(f"unknown highlight mode {highlights!r}; known: {', '.join(HIGHLIGHT_MODES)}")
    gamut = "compress" if highlights == "compress" else None
    blend = "preserve" if highlights == "preserve" else "clip"
    pipeline = _pipeline("linear", tuple(tuple(float(v) for v in r) for r in m), transfer, gamut, tuple(cs.matrix_RGB_to_XYZ[1]), blend)
    codes = raw.camera_codes
    if dtype == "uint16" and own:
        pipeline.apply_image_in_place(codes)  # no second 16-bit image, no fresh pages to fault in
        out = codes
    elif dtype == "uint16":
        out = np.asarray(pipeline.apply_image(codes, None, False))
    else:
        # The kernel decodes 16-bit codes itself (code / 65535); float32 output from a float32
        # input, converted in blocks to keep the peak memory at the two images.
        out = np.empty(codes.shape, np.float32)
        step = max(1, (1 << 22) // max(1, codes.shape[1]))
        for r in range(0, codes.shape[0], step):
            block = codes[r : r + step].astype(np.float32) * np.float32(1 / 65535)
            out[r : r + step] = np.asarray(pipeline.apply_image(block, None, False))
    cct, duv = uv_to_CCT(xy_to_uv(xy))
    temp, tint = xy_to_temperature_tint(xy)
    report = {
        "file": raw.path,
        "profile_source": raw.source,
        "profile": repr(raw.profile),
        "white": {"how": how, "xy": list(map(float, xy)), "camera_neutral": camera_white.tolist(), "CCT": float(cct), "Duv": float(duv), "dng_temperature": float(temp), "dng_tint": float(tint)},
        "space": cs.name,
        "encoded": bool(encoded),
        "exposure_EV": {"baseline": float(raw.baseline_exposure), "user": float(exposure), "total": ev},
        "highlights": highlights,
        "dtype": dtype,
        "camera_to_xyz_d50": to_pcs.tolist(),
        "matrix": m.tolist(),
    }
    return out, report
