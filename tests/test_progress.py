"""Progress reporting: tqdm bars for batches and table builds, redrawn on a terminal, silent
when stderr is not a terminal or with --quiet; the first-use table build says what it does."""

import fcntl
import os
import pty
import struct
import termios
import subprocess
import sys

import numpy as np

import chromata as c


def _run_on_terminal(args, env=None):
    """Runs `python -m chromata ARGS` with stdout/stderr on a pseudo-terminal; its output."""
    master, slave = pty.openpty()
    # A new pseudo-terminal is 0 columns wide (tqdm would draw an empty bar): size it as a
    # terminal window is.
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 100, 0, 0))
    proc = subprocess.Popen([sys.executable, "-m", "chromata", *args], stdout=slave, stderr=slave, env=env)
    os.close(slave)
    chunks = []
    while True:
        try:
            data = os.read(master, 65536)
        except OSError:  # EIO: the child closed the terminal
            break
        if not data:
            break
        chunks.append(data)
    os.close(master)
    assert proc.wait(timeout=300) == 0, b"".join(chunks).decode(errors="replace")
    return b"".join(chunks).decode(errors="replace")


def _images(tmp_path, n=3):
    paths = []
    for k in range(n):
        p = tmp_path / f"in{k}.png"
        c.write_image(p, np.full((8, 8, 3), 100 + k, np.uint8))
        paths.append(str(p))
    return paths


def test_table_build_reports_every_chain():
    from chromata.upsampling import Jakob2019Table

    seen = []
    Jakob2019Table.build("sRGB", resolution=10, progress=lambda done, total: seen.append((done, total)))
    assert seen and all(total == 3 * 10 * 10 for _, total in seen)
    assert max(done for done, _ in seen) == 300 and len({d for d, _ in seen}) == len(seen)
    # A callback that raises does not stop the build.
    table = Jakob2019Table.build("sRGB", resolution=4, progress=lambda done, total: 1 / 0)
    assert table.resolution == 4


def test_batch_bar_on_a_terminal_and_silence_elsewhere(tmp_path):
    paths = _images(tmp_path)
    out = _run_on_terminal(["white-balance", *paths, "-o", str(tmp_path / "a"), "--from", "A"])
    assert "files:" in out and "/3 [" in out and "%|" in out  # a tqdm bar was drawn (and cleared)
    assert "[1/3]" not in out
    # Not a terminal: no bar and no per-file counter lines; the results still print.
    r = subprocess.run([sys.executable, "-m", "chromata", "white-balance", *paths, "-o", str(tmp_path / "b"), "--from", "A"], capture_output=True, text=True)
    assert r.returncode == 0 and "%|" not in r.stderr and "[1/3]" not in r.stderr and r.stdout.count("→") == 3
    # --quiet on a terminal: no bar either.
    out = _run_on_terminal(["white-balance", *paths, "-o", str(tmp_path / "c"), "--from", "A", "-q"])
    assert "%|" not in out


def test_table_build_and_first_use_show_progress_on_a_terminal(tmp_path):
    out = _run_on_terminal(["table", "build", "--space", "sRGB", "--resolution", "12", "-o", str(tmp_path / "t.bin")])
    assert "Jakob 2019 table (sRGB)" in out and "%|" in out and "built a 12³" in out
    env = {**os.environ, "CHROMATA_CACHE_DIR": str(tmp_path / "cache")}
    out = _run_on_terminal(["spectrum", "0.2", "0.5", "0.3"], env=env)
    assert "building the 64³ Jakob 2019 table for sRGB (first use; cached in" in out and "%|" in out
    out = _run_on_terminal(["spectrum", "0.2", "0.5", "0.3"], env=env)  # cached now: nothing to say
    assert "building" not in out
