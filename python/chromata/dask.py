"""chromata at scale with Dask: transforms and white balance over dask arrays (`map_blocks`,
with the channel axis in one chunk), and white balance of many files as a `dask.bag`, e.g. on
a `dask.distributed` cluster. Needs the `dask` extra (`pip install "chromata[dask]"`).

Each worker runs chromata's multi-threaded kernels; set `threads=` (or call
`chromata.set_num_threads` in the workers) so that workers × threads does not exceed the cores.
"""

from __future__ import annotations

import os
from typing import Any, Sequence

import numpy as np

from .rgb import Transform

__all__ = ["apply_transform", "white_balance", "white_balance_files"]


def _da() -> Any:
    try:
        import dask.array as da
    except ImportError:  # pragma: no cover - exercised only without the extra
        raise ImportError('chromata.dask needs dask: pip install "chromata[dask]"') from None
    return da


def _channels_whole(arr: Any) -> Any:
    if arr.ndim < 1 or arr.shape[-1] < 3:
        raise ValueError(f"the last axis must hold the colour channels (≥ 3), got shape {arr.shape}")
    if len(arr.chunks[-1]) != 1:
        arr = arr.rechunk({arr.ndim - 1: -1})
    return arr


def apply_transform(arr: Any, transform: Transform) -> Any:
    """`transform` applied to a dask array `(..., 3)` block by block (lazily)."""
    arr = _channels_whole(_da().asarray(arr))
    return arr.map_blocks(transform.apply, dtype=np.float32 if arr.dtype == np.float32 else np.float64)


def _wb_block(block: Any, kwargs: dict[str, Any]) -> Any:
    from .image import white_balance as wb

    return wb(block, **kwargs)


def white_balance(arr: Any, source: Any, target: Any = None, **kwargs: Any) -> Any:
    """`chromata.white_balance` over a dask array `(H, W, C)` with a fixed source light (a
    light spec or xy; estimation and patches need the whole image, use the in-memory function).
    Dithering is deterministic per block."""
    if "patch" in kwargs or "neutral" in kwargs:
        raise TypeError("patch= and neutral= need the whole image; give the source light instead")
    da = _da()
    arr = _channels_whole(da.asarray(arr))
    if arr.ndim != 3:
        raise ValueError(f"an image must have shape (H, W, C), got {arr.shape}")
    return arr.map_blocks(_wb_block, {"source": source, "target": target, **kwargs}, dtype=arr.dtype)


def _wb_file(path: str, output_dir: str, options: dict[str, Any], threads: int | None) -> dict[str, Any]:
    from . import _core
    from .image import read_image, white_balance as wb, write_image

    if threads:
        _core.set_num_threads(threads)
    dest = os.path.join(output_dir, os.path.basename(path))
    try:
        image, info = read_image(path)
        write_image(dest, wb(image, **options), metadata=info)
        return {"input": path, "output": dest, "ok": True}
    except (ValueError, OSError) as e:
        return {"input": path, "output": dest, "ok": False, "error": str(e)}


def white_balance_files(
    paths: Sequence[str | os.PathLike[str]],
    output_dir: str | os.PathLike[str],
    source: Any,
    target: Any = None,
    *,
    threads: int | None = 1,
    npartitions: int | None = None,
    **kwargs: Any,
) -> Any:
    """A `dask.bag` that white-balances each file into `output_dir` (same names, never replacing
    an existing file) and yields one report dict per file; `.compute()` runs it (on a
    `dask.distributed` client if one is active). `threads` is chromata's thread count in each
    worker."""
    try:
        import dask.bag as db
    except ImportError:  # pragma: no cover
        raise ImportError('chromata.dask needs dask: pip install "chromata[dask]"') from None
    files = [os.fspath(p) for p in paths]
    options = {"source": source, "target": target, **kwargs}
    bag = db.from_sequence(files, npartitions=npartitions or max(1, min(len(files), 64)))  # type: ignore[no-untyped-call]
    return bag.map(_wb_file, os.fspath(output_dir), options, threads)
