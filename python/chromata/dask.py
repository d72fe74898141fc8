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
    """`transform` applied to a dask array `(..., 3)` block by block (lazily).

    Examples
    --------
    >>> import numpy as np, dask.array as da, chromata
    >>> from chromata.dask import apply_transform
    >>> t = chromata.Transform('sRGB', 'Rec.2020', decode=True, encode=True)
    >>> image = da.from_array(np.full((64, 64, 3), 0.5, np.float32), chunks=(32, 32, 3))
    >>> bool((apply_transform(image, t).compute() == t.apply(image.compute())).all())
    True
    """
    arr = _channels_whole(_da().asarray(arr))
    return arr.map_blocks(transform.apply, dtype=np.float32 if arr.dtype == np.float32 else np.float64)


def _wb_block(block: Any, kwargs: dict[str, Any]) -> Any:
    from .image import white_balance as wb

    return wb(block, **kwargs)


def white_balance(arr: Any, source: Any, target: Any = None, **kwargs: Any) -> Any:
    """`chromata.white_balance` over a dask array `(H, W, C)` with a fixed source light (a
    light spec or xy; estimation and patches need the whole image, use the in-memory function).
    Dithering is deterministic per block.

    Examples
    --------
    >>> import numpy as np, dask.array as da, chromata
    >>> from chromata.dask import white_balance
    >>> image = np.full((32, 32, 3), 30000, np.uint16)
    >>> out = white_balance(da.from_array(image, chunks=(16, 32, 3)), 'A', dither=False).compute()
    >>> bool((out == chromata.white_balance(image, 'A', dither=False)).all())
    True
    """
    if "patch" in kwargs or "neutral" in kwargs:
        raise TypeError("patch= and neutral= need the whole image; give the source light instead")
    da = _da()
    arr = _channels_whole(da.asarray(arr))
    if arr.ndim != 3:
        raise ValueError(f"an image must have shape (H, W, C), got {arr.shape}")
    return arr.map_blocks(_wb_block, {"source": source, "target": target, **kwargs}, dtype=arr.dtype)


def _wb_file(path: str, output_dir: str, settings: dict[str, Any], options: dict[str, Any], threads: int | None) -> dict[str, Any]:
    import pathlib
    import warnings

    from . import _core
    from ._util import ChromataWarning
    from .cli import _batch_record, _white_balance_work

    if threads:
        _core.set_num_threads(threads)
    os.makedirs(output_dir, exist_ok=True)  # on this worker's file system too
    dest = pathlib.Path(output_dir) / os.path.basename(path)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", ChromataWarning)
        record = _batch_record(pathlib.Path(path), dest, _white_balance_work(settings), options, settings["force"])
    for w in caught:
        if issubclass(w.category, ChromataWarning) and str(w.message) not in record["warnings"]:
            record["warnings"].append(str(w.message))
    return record


def _jsonable(v: Any) -> Any:
    return np.asarray(v).tolist() if v is not None and not isinstance(v, str) else v


def white_balance_files(
    paths: Sequence[str | os.PathLike[str]],
    output_dir: str | os.PathLike[str],
    source: Any = None,
    target: Any = None,
    *,
    auto: str | None = None,
    patch: Sequence[int] | None = None,
    cat: str = "CAT16",
    space: str | None = None,
    encoded: bool | None = None,
    highlights: str | None = None,
    to_space: str | None = None,
    bit_depth: int | None = None,
    overwrite: bool = False,
    threads: int | None = 1,
    npartitions: int | None = None,
) -> Any:
    """A `dask.bag` that white-balances each file into `output_dir` (created if missing; same
    names; an existing file is kept unless `overwrite=True`) and yields one record per file,
    the same record `chromata white-balance --json` writes (input, output, options, the
    source and target white, CCT/Duv, what was clipped, warnings, ok or error). `.compute()`
    runs it (on a `dask.distributed` client if one is active). As the CLI: one of `source`,
    `auto` or `patch`; the space is the file's own unless `space=`; `threads` is chromata's
    thread count in each worker; `bit_depth` as `write_image`'s (the CLI's `--bit-depth`). Names
    are checked here, before any file is read.

    Examples
    --------
    >>> import os, tempfile
    >>> import numpy as np, chromata
    >>> from chromata.dask import white_balance_files
    >>> folder = tempfile.mkdtemp()
    >>> chromata.write_image(os.path.join(folder, "a.png"), np.full((4, 4, 3), 128, np.uint8))
    >>> [record] = white_balance_files([os.path.join(folder, "a.png")], os.path.join(folder, "out"), "A").compute(scheduler="sync")
    >>> record["ok"], record["space"], os.path.exists(record["output"])
    (True, 'sRGB', True)
    """
    try:
        import dask.bag as db
    except ImportError:  # pragma: no cover
        raise ImportError('chromata.dask needs dask: pip install "chromata[dask]"') from None
    from .adaptation import matrix_chromatic_adaptation
    from .image import light_xy
    from .rgb import color_space

    if sum(x is not None for x in (source, auto, patch)) != 1:
        raise ValueError("give exactly one of source, auto= or patch=")
    matrix_chromatic_adaptation([0.3127, 0.329], [0.3127, 0.329], cat)
    for name in (space, to_space):
        if name is not None:
            color_space(name)
    if source is not None:
        light_xy(source)
    if bit_depth not in (None, 8, 16, 32):
        raise ValueError(f"bit_depth must be 8, 16 or 32, got {bit_depth!r}")
    settings = {
        "source": source, "auto": auto, "patch": None if patch is None else tuple(int(v) for v in patch),
        "target_xy": None if target is None else light_xy(target), "cat": cat, "space": space, "encoded": encoded,
        "highlights": highlights, "to_space": to_space, "force": overwrite, "bit_depth": bit_depth,
    }
    options = {
        "cat": cat,
        "target": _jsonable(target),
        "options": {"highlights": highlights, "space": space, "to_space": to_space, "encoded": encoded, "bit_depth": bit_depth},
    }
    os.makedirs(output_dir, exist_ok=True)
    files = [os.fspath(p) for p in paths]
    bag = db.from_sequence(files, npartitions=npartitions or max(1, min(len(files), 64)))  # type: ignore[no-untyped-call]
    return bag.map(_wb_file, os.fspath(output_dir), settings, options, threads)
