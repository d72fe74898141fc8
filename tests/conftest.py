import pathlib

import pytest

DATA = pathlib.Path(__file__).parent / "data"
SHARED = pathlib.Path(__file__).resolve().parents[1] / "python" / "chromata" / "data"


@pytest.fixture
def data_dir() -> pathlib.Path:
    return DATA

# Tables built on first use go to a throwaway cache, not the user's, removed when the run ends
# (only by the process that made it: test subprocesses and xdist workers inherit the variable).
import atexit
import os
import shutil
import tempfile

if "CHROMATA_CACHE_DIR" not in os.environ:
    _cache = tempfile.mkdtemp(prefix="chromata-test-cache-")
    os.environ["CHROMATA_CACHE_DIR"] = _cache
    _owner = os.getpid()
    # A forked child (the fork tests) must not remove the parent's cache at its own exit.
    atexit.register(lambda: os.getpid() == _owner and shutil.rmtree(_cache, ignore_errors=True))
