"""Hostile and unlucky input: files that lie about their size, truncated and corrupt files, odd
file types, racing writers, forked processes, odd arrays and names, and CLI misuse. Each test
rebuilds one defect reported in issue 10 and checks that it is now an error (or a correct result),
never a crash, a hang, a silent wrong answer or a mixed file."""

import multiprocessing
import os
import pathlib
import struct
import subprocess
import sys
import threading
import zlib

import numpy as np
import pytest

import chromata as c

HOSTILE = os.path.join(os.path.dirname(__file__), "data", "hostile")


def run(*args, cwd=None, timeout=120):
    return subprocess.run(
        [sys.executable, "-m", "chromata", *args], capture_output=True, text=True, cwd=cwd, timeout=timeout
    )


def peak_rss_mb_of_read(path, reader="c.read_image"):
    """Reads `path` with `reader` in a fresh process; returns ("ok" or the error, peak RSS in MB)."""
    code = (
        "import resource, chromata as c\n"
        f"try:\n    {reader}(%r); r = 'ok'\n"
        "except Exception as e:\n    r = type(e).__name__ + ': ' + str(e)\n"
        "print(r); print([int(l.split()[1]) // 1024 for l in open('/proc/self/status') if l.startswith('VmHWM')][0])\n" % str(path)
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    result, rss = out.stdout.strip().splitlines()[-2:]
    return result, int(rss)


def baseline_rss_mb():
    code = "import resource, chromata\nprint([int(l.split()[1]) // 1024 for l in open('/proc/self/status') if l.startswith('VmHWM')][0])"
    return int(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True).stdout)


# --- files that lie about their size ------------------------------------------------------------


def patch_exr_data_window(src, dst, xmax, ymax):
    data = bytearray(open(src, "rb").read())
    at = data.index(b"dataWindow\0box2i\0") + len(b"dataWindow\0box2i\0") + 4
    data[at + 8 : at + 16] = struct.pack("<ii", xmax, ymax)
    open(dst, "wb").write(bytes(data))


def test_exr_claiming_ten_billion_pixels_is_refused_without_allocating(tmp_path):
    small = tmp_path / "small.exr"
    c.write_image(small, np.zeros((2, 2, 3), np.float16))
    big = tmp_path / "big.exr"
    patch_exr_data_window(small, big, 99999, 99999)
    result, rss = peak_rss_mb_of_read(big)
    assert result.startswith("ValueError") and "big.exr" in result and "cannot hold" in result, result
    assert rss < baseline_rss_mb() + 64
    # A tile far larger than the image (found by the fuzzer: the exr crate allocated 2 GB).
    result, rss = peak_rss_mb_of_read(os.path.join(HOSTILE, "exr_tile_larger_than_memory.exr"))
    assert result.startswith("ValueError"), result
    assert rss < baseline_rss_mb() + 64


def test_exr_inverted_data_window_is_an_error(tmp_path):
    small = tmp_path / "small.exr"
    c.write_image(small, np.zeros((4, 4, 3), np.float32))
    bad = tmp_path / "inverted.exr"
    patch_exr_data_window(small, bad, -5, -5)
    with pytest.raises(ValueError, match="inverted.exr"):
        c.read_image(bad)


def png_with_size(path, width, height):
    """A valid-looking 8-bit RGB PNG header claiming width × height, with a few bytes of data."""
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))

    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    data = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(b"\0" * 16)) + chunk(b"IEND", b"")
    open(path, "wb").write(data)


def test_png_claiming_40000_squared_is_refused(tmp_path):
    path = tmp_path / "huge.png"
    png_with_size(path, 40000, 40000)
    assert os.path.getsize(path) < 100
    result, rss = peak_rss_mb_of_read(path)
    assert result.startswith("ValueError") and "cannot hold" in result, result
    assert rss < baseline_rss_mb() + 64


def test_decoded_size_limit_is_settable(tmp_path):
    path = tmp_path / "a.png"
    c.write_image(path, np.zeros((64, 64, 3), np.uint8))
    old = c.get_max_decoded_bytes()
    assert old == 2 << 30
    try:
        c.set_max_decoded_bytes(1000)
        with pytest.raises(ValueError, match="limit of 1000"):
            c.read_image(path)
    finally:
        c.set_max_decoded_bytes(old)
    assert c.read_image(path)[0].shape == (64, 64, 3)


def test_jpeg_truncated_or_lying_is_an_error(tmp_path):
    from PIL import Image

    rng = np.random.default_rng(1)
    good = tmp_path / "good.jpg"
    Image.fromarray(rng.integers(0, 256, (64, 64, 3), dtype=np.uint8)).save(good, quality=90)
    data = open(good, "rb").read()
    cut = tmp_path / "cut.jpg"
    open(cut, "wb").write(data[: len(data) // 2])
    with pytest.raises(ValueError, match="cut.jpg.*truncated or corrupt"):
        c.read_image(cut)
    # Pillow agrees that the file is truncated.
    with pytest.raises(OSError, match="truncated"):
        Image.open(cut).load()
    # A SOF claiming 16384 × 65535 in a file of a few kB.
    sof = data.index(b"\xff\xc0") + 5
    huge = bytearray(data)
    huge[sof : sof + 4] = struct.pack(">HH", 65535, 16384)
    lying = tmp_path / "lying.jpg"
    open(lying, "wb").write(bytes(huge))
    result, rss = peak_rss_mb_of_read(lying)
    assert result.startswith("ValueError"), result
    assert rss < baseline_rss_mb() + 64


def test_cmyk_jpeg_is_refused_not_misread(tmp_path):
    """A CMYK JPEG (a print file, here with a printer profile: sRGB's with class 'prtr' and
    colour space 'CMYK' in the ICC header, ICC.1:2022 7.2.5-7.2.6) is refused by name, as CMYK
    TIFFs are. Decoding it to RGB by the naive formula would keep a CMYK profile on RGB pixels,
    and the white-balanced JPEG written from it embedded that profile (seen before this test)."""
    from PIL import Image

    profile = bytearray(open(pathlib.Path(__file__).parents[1] / "fuzz/seeds/icc/sRGB.icc", "rb").read())
    profile[12:20] = b"prtrCMYK"
    rgb = np.random.default_rng(2).integers(0, 256, (32, 48, 3), dtype=np.uint8)
    for name, icc in (("plain.jpg", None), ("profiled.jpg", bytes(profile))):
        path = tmp_path / name
        Image.fromarray(rgb).convert("CMYK").save(path, **({"icc_profile": icc} if icc else {}))
        assert Image.open(path).mode == "CMYK"
        with pytest.raises(ValueError, match=f"{name}: CMYK JPEGs are not supported; grey and RGB"):
            c.read_image(path)
    # The same pixels as an RGB JPEG read as before.
    Image.fromarray(rgb).save(tmp_path / "rgb.jpg")
    assert c.read_image(tmp_path / "rgb.jpg")[0].shape == (32, 48, 3)


def test_planar_tiled_tiff_claiming_huge_tiles_is_refused(tmp_path):
    """Tiles far larger than the image, in a tiled TIFF with separate planes: the later planes'
    bottom tiles are decoded at full size, so a TileLength of 2²⁰ rows on a 16-row image would
    cost that memory (or a deflate stream could fill it). Refused before any tile is read; a
    real tile larger than the image (256 × 256 on 37 × 53) still reads."""
    import tifffile

    planes = (np.random.default_rng(3).random((3, 16, 53)) * 200).astype(np.uint16)
    good = tmp_path / "good.tif"
    tifffile.imwrite(good, planes, photometric="rgb", planarconfig="separate", tile=(16, 16), compression="zlib")
    with tifffile.TiffFile(good) as t:
        offset = t.pages[0].tags["TileLength"].valueoffset
    data = bytearray(good.read_bytes())
    data[offset : offset + 4] = struct.pack("<I", 1 << 20)  # still one tile down: the counts agree
    hostile = tmp_path / "hostile.tif"
    hostile.write_bytes(bytes(data))
    with pytest.raises(ValueError, match=r"hostile.tif: tiles of 16×1048576 for an image of 53×16 pixels"):
        c.read_image(hostile)
    big_tiles = tmp_path / "big_tiles.tif"
    small = (np.random.default_rng(4).random((3, 37, 53)) * 200).astype(np.uint16)
    tifffile.imwrite(big_tiles, small, photometric="rgb", planarconfig="separate", tile=(256, 256))
    np.testing.assert_array_equal(c.read_image(big_tiles)[0], np.moveaxis(small, 0, -1))


def test_csv_of_100_MB_on_one_line_is_refused_in_bounded_memory(tmp_path):
    path = tmp_path / "wide.csv"
    with open(path, "w") as f:
        f.write("1," * (50 * 1024 * 1024))
    result, rss = peak_rss_mb_of_read(path, "c.Spectrum.read_csv")
    assert result.startswith("ValueError") and "wide.csv: line 1" in result, result
    assert rss < baseline_rss_mb() + 64


# --- TIFF: sample formats, panics, layouts ------------------------------------------------------


def tiff(entries, data, path):
    """A little-endian baseline TIFF: `entries` (tag, type, values), `data` after the header. Type
    3 = SHORT, 4 = LONG. StripOffsets/TileOffsets values of None point at the data."""
    header = 8
    n = len(entries)
    ifd_size = 2 + 12 * n + 4
    extra = b""
    body_at = header + ifd_size
    out_entries = []
    # Out-of-line values come first after the IFD, then the data.
    extra_len = sum(len(v) * (2 if t == 3 else 4) for _, t, v in entries if v is not None and len(v) * (2 if t == 3 else 4) > 4)
    data_at = body_at + extra_len
    for tag, typ, values in sorted(entries, key=lambda e: e[0]):
        if values is None:
            values = [data_at]
        packed = b"".join(struct.pack("<H" if typ == 3 else "<I", v) for v in values)
        if len(packed) <= 4:
            field = packed.ljust(4, b"\0")
        else:
            field = struct.pack("<I", body_at + len(extra))
            extra += packed
        out_entries.append(struct.pack("<HHI", tag, typ, len(values)) + field)
    blob = b"II*\0" + struct.pack("<I", header) + struct.pack("<H", n) + b"".join(out_entries) + b"\0\0\0\0" + extra + data
    open(path, "wb").write(blob)


def test_uint32_tiff_without_sample_format_is_refused_not_misread(tmp_path):
    path = tmp_path / "u32.tif"
    data = struct.pack("<3I", 1, 2, 3)
    entries = [(256, 4, [1]), (257, 4, [1]), (258, 3, [32, 32, 32]), (259, 3, [1]), (262, 3, [2]),
               (273, 4, None), (277, 3, [3]), (278, 4, [1]), (279, 4, [len(data)])]
    tiff(entries, data, path)
    with pytest.raises(ValueError, match="32-bit unsigned integer samples are not supported"):
        c.read_image(path)


def test_tiled_tiff_with_patched_width_is_an_error_not_a_panic(tmp_path):
    # 32 × 32 tiles declared, but ImageWidth says 100 and PlanarConfiguration 2 (separate planes).
    tile = bytes(16 * 16 * 3)
    path = tmp_path / "tiled.tif"
    entries = [(256, 4, [100]), (257, 4, [16]), (258, 3, [8, 8, 8]), (259, 3, [1]), (262, 3, [2]),
               (277, 3, [3]), (284, 3, [2]), (322, 4, [16]), (323, 4, [16]), (324, 4, None), (325, 4, [len(tile)])]
    tiff(entries, tile, path)
    with pytest.raises(ValueError, match="tiled.tif"):
        c.read_image(path)


def test_grey_alpha_round_trips_in_tiff_and_exr(tmp_path):
    rng = np.random.default_rng(3)
    for name, arr in [("ga.tif", rng.integers(0, 65536, (5, 7, 2)).astype(np.uint16)),
                      ("ga8.tif", rng.integers(0, 256, (5, 7, 2)).astype(np.uint8)),
                      ("ga.exr", rng.random((5, 7, 2)).astype(np.float32)),
                      ("g.exr", rng.random((5, 7, 1)).astype(np.float32)),
                      ("gf.tif", rng.random((5, 7, 1)).astype(np.float32))]:
        c.write_image(tmp_path / name, arr)
        back, info = c.read_image(tmp_path / name)
        np.testing.assert_array_equal(back, arr, err_msg=name)
        assert info["alpha"] == (arr.shape[-1] == 2)


# --- odd files -----------------------------------------------------------------------------------


def test_fifo_symlink_loop_and_folder_are_errors_that_say_why(tmp_path):
    fifo = tmp_path / "pipe.png"
    os.mkfifo(fifo)
    with pytest.raises(OSError, match="pipe.png: not a regular file"):
        c.read_image(fifo)  # would block forever if opened
    loop = tmp_path / "loop.png"
    os.symlink(loop, loop)
    with pytest.raises(OSError, match="symbolic links"):
        c.read_image(loop)
    with pytest.raises(IsADirectoryError):
        c.read_image(tmp_path)
    with pytest.raises(FileNotFoundError, match="missing.png: No such file or directory$"):
        c.read_image(tmp_path / "missing.png")


# --- writes that race or clobber -----------------------------------------------------------------


def test_eight_threads_writing_one_path_leave_exactly_one_image(tmp_path):
    path = tmp_path / "out.tif"
    images = [np.full((300, 400, 3), 1000 * (k + 1), np.uint16) for k in range(8)]
    errors = []

    def write(k):
        try:
            c.write_image(path, images[k], overwrite=True)
        except Exception as e:  # noqa: BLE001
            errors.append(e)

    for _ in range(5):
        threads = [threading.Thread(target=write, args=(k,)) for k in range(8)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        back, _ = c.read_image(path)
        assert any(np.array_equal(back, im) for im in images), "a mix of several images"
    assert errors == []
    assert sorted(os.listdir(tmp_path)) == ["out.tif"], "temporary files left behind"


def _write_new(path, value, barrier):
    import chromata

    barrier.wait()
    try:
        chromata.write_image(path, np.full((200, 200, 3), value, np.uint8))
        return "ok"
    except FileExistsError:
        return "exists"


def test_two_processes_without_overwrite_exactly_one_wins(tmp_path):
    ctx = multiprocessing.get_context("spawn")
    for trial in range(4):
        path = str(tmp_path / f"new{trial}.png")
        with ctx.Manager() as m:
            barrier = m.Barrier(2)
            with ctx.Pool(2) as pool:
                results = pool.starmap(_write_new, [(path, 10, barrier), (path, 200, barrier)])
        assert sorted(results) == ["exists", "ok"], results
    assert all(not n.startswith(".") for n in os.listdir(tmp_path))


def test_stale_temporaries_of_killed_writers_are_removed(tmp_path):
    stale = tmp_path / ".out.png.chromata-4194399-abcdef.tmp"  # pid above Linux's pid_max
    stale.write_bytes(b"x" * 1000)
    live = tmp_path / f".out.png.chromata-{os.getpid()}-abcdef.tmp"  # ours: another write may be using it
    live.write_bytes(b"x")
    c.write_image(tmp_path / "out.png", np.zeros((2, 2, 3), np.uint8))
    assert not stale.exists() and live.exists()


def test_full_disk_is_an_os_error_naming_the_path(tmp_path):
    mnt = tmp_path / "small"
    mnt.mkdir()
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(mnt)], capture_output=True).returncode:
        pytest.skip("cannot mount a small tmpfs here")
    try:
        with pytest.raises(OSError, match="full.tif.*No space left on device") as err:
            c.write_image(mnt / "full.tif", np.zeros((200, 200, 3), np.uint16))
        assert not isinstance(err.value, ValueError)
        assert os.listdir(mnt) == []
    finally:
        subprocess.run(["umount", str(mnt)])


# --- processes -----------------------------------------------------------------------------------


def _cct_in_child(T):
    import chromata

    return float(chromata.uv_to_CCT(chromata.CCT_to_uv(np.full((100_000, 1), T)))[0, 0])


@pytest.mark.parametrize("method", ["fork", "forkserver", "spawn"])
def test_children_after_a_parallel_call_get_correct_results(method):
    # A large call first, so the parent's thread pool exists when the children are made.
    c.uv_to_CCT(c.CCT_to_uv(np.full((100_000, 1), 5000.0)))
    ctx = multiprocessing.get_context(method)
    with ctx.Pool(2) as pool:
        got = pool.map_async(_cct_in_child, [3000.0, 4000.0, 6500.0]).get(timeout=120)
    np.testing.assert_allclose(got, [3000.0, 4000.0, 6500.0], rtol=1e-9)


def test_default_table_is_built_once_by_concurrent_threads(tmp_path, monkeypatch):
    from chromata import upsampling

    monkeypatch.setenv("CHROMATA_CACHE_DIR", str(tmp_path))
    builds = []
    real = upsampling.Jakob2019Table.build

    def counting(space, resolution=64, progress=None):
        builds.append(resolution)
        return real(space, resolution, progress)

    monkeypatch.setattr(upsampling.Jakob2019Table, "build", staticmethod(counting))
    cs = c.color_space("Rec.709")
    tables = []
    threads = [threading.Thread(target=lambda: tables.append(upsampling._default_table(cs, 6))) for _ in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert builds == [6] and len({id(t) for t in tables}) == 1
    assert [p.name for p in tmp_path.iterdir() if p.suffix == ".bin"], "cached on disk"


# --- arrays and names ----------------------------------------------------------------------------


def test_one_bad_value_leaves_its_neighbours_alone():
    cs = c.color_space("sRGB")
    out = cs.decode([0.5, np.inf, 0.2])
    np.testing.assert_allclose(out[[0, 2]], cs.decode([0.5, 0.2]), rtol=1e-15)
    assert np.isinf(out[1])
    out = cs.encode(np.array([0.5, np.nan, 0.2], np.float32))
    assert np.isnan(out[1]) and np.all(np.isfinite(out[[0, 2]]))
    g = c.gamut_map([[np.nan, 0.5, 0.2], [1.5, 0.5, -0.1]], "clip")
    np.testing.assert_array_equal(g, [[np.nan, 0.5, 0.2], [1.0, 0.5, 0.0]])


def test_acescct_keeps_nan_and_is_not_capped():
    cct = c.color_space("ACEScct")
    out = cct.decode([np.nan, 0.5, 1.6])
    assert np.isnan(out[0])
    # Academy CTL CSC.Academy.ACEScct_to_ACES: lin = 2^(y·17.52 − 9.72) above the toe, no cap.
    np.testing.assert_allclose(out[1:], 2.0 ** (np.array([0.5, 1.6]) * 17.52 - 9.72), rtol=1e-12)
    rgb = c.RGB_to_RGB([[np.nan, 0.4, 0.4]], "ACEScct", "sRGB")
    assert np.isnan(rgb[0, 0])


@pytest.mark.parametrize("name", ["gamma -2.2", "gamma 1/2.2", "gamma 0", "gamma nan", "gamma 2.2.2"])
def test_gamma_names_are_real_numbers(name):
    with pytest.raises(ValueError):
        c.ColorSpace("g", [[0.64, 0.33], [0.3, 0.6], [0.15, 0.06]], [0.3127, 0.329], name)


def test_gamma_name_value():
    cs = c.ColorSpace("g", [[0.64, 0.33], [0.3, 0.6], [0.15, 0.06]], [0.3127, 0.329], "gamma 1e-1")
    np.testing.assert_allclose(cs.decode([0.5]), [0.5**0.1], rtol=1e-14)


def test_ciede2000_textiles_matches_colour_science():
    colour = pytest.importorskip("colour")
    rng = np.random.default_rng(5)
    a = rng.uniform([0, -80, -80], [100, 80, 80], (500, 3))
    b = a + rng.normal(0, 5, (500, 3))
    np.testing.assert_allclose(
        c.delta_E(a, b, "CIE 2000", textiles=True), colour.delta_E(a, b, "CIE 2000", textiles=True), atol=1e-10
    )
    assert not np.allclose(c.delta_E(a, b, "CIE 2000", textiles=True), c.delta_E(a, b, "CIE 2000"))
    with pytest.raises(ValueError, match="textiles"):
        c.delta_E(a, b, "CIE 1976", textiles=True)


def test_xyz_to_xy_does_not_overflow():
    np.testing.assert_allclose(c.XYZ_to_xy([1e308, 1e308, 1e308]), [1 / 3, 1 / 3], rtol=1e-15)


def test_image_byte_orders_and_types():
    rng = np.random.default_rng(2)
    img = rng.integers(0, 65536, (8, 9, 3)).astype(np.uint16)
    native = c.white_balance(img, "A")
    np.testing.assert_array_equal(c.white_balance(img.astype(">u2"), "A"), native)
    est = c.estimate_illuminant(img)
    assert c.estimate_illuminant(img.astype(">u2"))["xy"] == est["xy"]
    for bad in (img.astype(np.int32), img.astype(bool), img.astype(np.complex64)):
        with pytest.raises(ValueError, match="not supported"):
            c.white_balance(bad, "A")
        with pytest.raises(ValueError, match="not supported"):
            c.estimate_illuminant(bad)


def test_write_image_takes_big_endian_and_refuses_the_rest(tmp_path):
    img = np.arange(2 * 3 * 3, dtype=">u2").reshape(2, 3, 3)
    c.write_image(tmp_path / "be.png", img)
    np.testing.assert_array_equal(c.read_image(tmp_path / "be.png")[0], img)
    for k, bad in enumerate([img.astype(np.int32), img.astype(bool), img.astype(np.complex64), np.array([["a"]])]):
        with pytest.raises(ValueError, match="not supported"):
            c.write_image(tmp_path / f"bad{k}.png", bad)


@pytest.mark.parametrize("value", [[1 + 2j, 0, 0], [True, False, True], ["0.1", "0.2", "0.3"]])
def test_arrays_of_non_numbers_are_refused(value):
    with pytest.raises(ValueError, match="numeric"):
        c.XYZ_to_xy(np.array(value))


# --- the CLI -------------------------------------------------------------------------------------


def one_line_error(r, code=2):
    lines = r.stderr.strip().splitlines()
    return r.returncode == code and len(lines) == 1 and "Traceback" not in r.stderr and lines[0].startswith("chromata: ")


@pytest.mark.parametrize(
    "args, message",
    [
        (["table", "build", "-o", "t.bin", "--resolution", "-3"], "3–256"),
        (["table", "build", "-o", "t.bin", "--resolution", "1e20"], "invalid int value"),
        (["locus", "1e300"], "kelvin"),
        (["locus", "3000", "--duv", "nan"], "--duv"),
        (["cct", "-1", "-1"], "not a valid chromaticity"),
        (["cct", "0.5", "0.6"], "not a valid chromaticity"),
        (["spectrum", "nan", "0", "0"], "finite"),
        (["nonsense"], "invalid choice"),
        (["white-balance", "in.png", "-o", "o.png", "--from", "5,5"], "spectral locus"),
        (["white-balance", "in.png", "-o", "o.png", "--from", "0.9,0.9"], "spectral locus"),
        (["white-balance", "in.png", "-o", "o.png", "--from", "800K"], "1000–100000 K"),
        (["white-balance", "in.png", "-o", "o.png", "--from", "3200K,0.1"], "Duv"),
        (["white-balance", "in.png", "-o", "o.png", "--from", "1000000K/+10"], "2000–50000 K"),
    ],
)
def test_cli_user_errors_are_one_line_with_exit_2(tmp_path, args, message):
    r = run(*args, cwd=tmp_path)
    assert one_line_error(r), r.stderr
    assert message in r.stderr, r.stderr


def test_cli_validates_options_before_touching_files(tmp_path):
    rng = np.random.default_rng(0)
    for k in range(3):
        c.write_image(tmp_path / f"in{k}.png", rng.integers(0, 256, (4, 4, 3), dtype=np.uint8))
    ins = [f"in{k}.png" for k in range(3)]
    for bad in (["--cat", "Bradfrod"], ["--space", "sRBG"], ["--auto", "grey-wrld"]):
        extra = ["--from", "A"] if bad[0] != "--auto" else []
        r = run("white-balance", *ins, "-o", "out", *extra, *bad, cwd=tmp_path)
        assert one_line_error(r), r.stderr
        assert not (tmp_path / "out").exists()
    (tmp_path / "reports").mkdir()
    r = run("white-balance", *ins, "-o", "out", "--from", "A", "--json", "reports", cwd=tmp_path)
    assert one_line_error(r) and "is a folder" in r.stderr, r.stderr
    assert not (tmp_path / "out").exists() and os.listdir(tmp_path / "reports") == []


def test_cli_batch_survives_a_bad_file_and_reports_it(tmp_path):
    rng = np.random.default_rng(0)
    c.write_image(tmp_path / "good.png", rng.integers(0, 256, (4, 4, 3), dtype=np.uint8))
    png_with_size(tmp_path / "huge.png", 40000, 40000)
    (tmp_path / "cut.jpg").write_bytes(b"\xff\xd8\xff\xe0\0\x10JFIF")
    r = run("white-balance", "good.png", "huge.png", "cut.jpg", "-o", "out", "--from", "A", "--json", "r.json", cwd=tmp_path)
    assert r.returncode == 1 and "Traceback" not in r.stderr
    import json

    report = json.load(open(tmp_path / "r.json"))
    assert [f["ok"] for f in report["files"]] == [True, False, False]
    assert "huge.png: huge.png" not in r.stderr and "cannot hold" in report["files"][1]["error"]
    assert sorted(os.listdir(tmp_path / "out")) == ["good.png"]
    r = run("white-balance", "good.png", "-o", "out2.png", "--from", "A", "--json", "-", cwd=tmp_path)
    assert r.returncode == 0 and json.loads(r.stdout)["files"][0]["ok"]
    assert (os.stat(tmp_path / "r.json").st_mode & 0o777) == (os.stat(tmp_path / "out" / "good.png").st_mode & 0o777)


@pytest.mark.parametrize("name, dtype", [("a.png", np.uint16), ("a.tif", np.uint16), ("a.jpg", np.uint8), ("a.exr", np.float16), ("b.tif", np.float32)])
def test_peak_memory_reading_a_valid_file_is_bounded(tmp_path, name, dtype):
    # Issue 10's bound: peak memory ≤ 2 × the decoded size + 64 MB.
    rng = np.random.default_rng(0)
    shape = (1500, 2000, 3)
    img = rng.integers(0, 256, shape).astype(dtype) if dtype == np.uint8 else (rng.random(shape) * (65535 if dtype == np.uint16 else 1)).astype(dtype)
    c.write_image(tmp_path / name, img)
    result, rss = peak_rss_mb_of_read(tmp_path / name)
    assert result == "ok", result
    assert rss - baseline_rss_mb() <= 2 * img.nbytes / 2**20 + 64


@pytest.mark.parametrize("call, typo, right", [
    (lambda n: c.chromatic_adaptation([0.5, 0.5, 0.5], "A", "D65", n), "Bradfrod", "Bradford"),
    (c.color_space, "sRBG", "sRGB"),
    (c.white_point, "D56", "D65"),
    # Exact or refused: FL31 is not silently FL3.1 (a decimal point between digits counts).
    (c.illuminant, "FL31", "FL3.1"),
    (c.white_point, "FL31", "FL3.1"),
    (lambda n: c.estimate_illuminant(np.full((2, 2, 3), 0.5), n), "grey-wrld", "gray-world"),
    (lambda n: c.RGB_to_sd([0.5, 0.5, 0.5], method=n), "Smitz 1999", "Smits 1999"),
    (lambda n: c.chromatic_adaptation([0.5, 0.5, 0.5], "A", "D65", method=n), "Von Kreis", "Von Kries"),
    (lambda n: c.illuminant("A").normalize(n), "maxx", "max"),
])
def test_misspelled_names_get_a_suggestion(call, typo, right):
    with pytest.raises(ValueError, match=f'did you mean .*"{right}"'):
        call(typo)


def test_cli_misspelled_names_get_a_suggestion(tmp_path):
    for args, right in [(["--cat", "Bradfrod"], "Bradford"), (["--space", "sRBG"], "sRGB"), (["--to", "D56"], "D65")]:
        r = run("white-balance", "in.png", "-o", "o.png", "--from", "A", *args, cwd=tmp_path)
        assert one_line_error(r) and f'"{right}"' in r.stderr, r.stderr
    r = run("whitepoint", "FL31", cwd=tmp_path)
    assert one_line_error(r) and '"FL3.1"' in r.stderr, r.stderr
    assert run("whitepoint", "fl 3.1", cwd=tmp_path).returncode == 0
    r = run("white-balance", "in.png", "-o", "o.png", "--auto", "grey-wrld", cwd=tmp_path)
    assert one_line_error(r) and '"gray-world"' in r.stderr, r.stderr


def test_a_batch_error_about_the_output_names_the_output(tmp_path):
    c.write_image(tmp_path / "in.png", np.zeros((2, 2, 3), np.uint8))
    (tmp_path / "out.png").write_bytes(b"keep me")
    r = run("white-balance", "in.png", "-o", "out.png", "--from", "A", cwd=tmp_path)
    assert r.returncode == 1 and "out.png: exists; pass --force" in r.stderr, r.stderr
    assert (tmp_path / "out.png").read_bytes() == b"keep me"


def test_written_files_have_the_usual_permissions(tmp_path):
    # tempfile's temporaries are private (0600); the final file must be like any new file.
    plain = tmp_path / "plain"
    plain.write_bytes(b"")
    c.write_image(tmp_path / "a.png", np.zeros((2, 2, 3), np.uint8))
    assert (os.stat(tmp_path / "a.png").st_mode & 0o777) == (os.stat(plain).st_mode & 0o777)


def test_issue17_functions_on_degenerate_input():
    # A zero adapting luminance or a singular caller's transform is a per-colour NaN with
    # per-colour parameters (never a Rust panic), and a clear error with one parameter set.
    out = c.chromatic_adaptation_Fairchild1990([0.2] * 3, [[1, 1, 1], [1, 1, 1]], [0.95, 1, 1.09], [0, 200])
    assert np.isnan(out[0]).all() and np.isfinite(out[1]).all()
    with pytest.raises(ValueError, match="no finite adaptation"):
        c.chromatic_adaptation_Fairchild1990([0.2] * 3, [1, 1, 1], [0.95, 1, 1.09], 0)
    singular = [[1, 0, 0], [1, 0, 0], [0, 0, 1]]
    assert np.isnan(c.chromatic_adaptation_Zhai2018([0.2] * 3, [[1, 1, 1]], [1, 1, 1], transform=singular)).all()
    # No LEDs sum to a zero spectrum; NaN colours give NaN spectra beside good ones.
    assert (c.sd_multi_leds(np.zeros((5, 0)), np.zeros((5, 0))).values == 0).all()
    sd = c.XYZ_to_sd_Otsu2018([[np.nan, 0, 0], [0.2, 0.2, 0.2]])
    assert np.isnan(sd.values[0]).all() and np.isfinite(sd.values[1]).all()
    assert c.is_within_visible_spectrum([[np.nan, 0, 0], [0.3, 0.3, 0.3]]).tolist() == [False, True]


def test_outer_surface_and_k_refuse_impossible_requests():
    # Reversed, empty-step or NaN grids, a batch or dark illuminant, a mistyped order: each a
    # ValueError saying what, never an allocation sized by the request (a 0.01 nm grid would be
    # 1.8·10¹¹ points: refused before anything is built).
    for kw in (dict(shape=(780, 360, 5)), dict(shape=(360, 780, 0)), dict(shape=(360, 780, float("nan"))),
               dict(shape=(360, 830, 0.01)), dict(point_order="Bin"),
               dict(illuminant=c.Spectrum([400, 500, 600], np.ones((2, 3)))),
               dict(illuminant=c.Spectrum([400, 500, 600], np.zeros(3)))):
        with pytest.raises(ValueError):
            c.XYZ_outer_surface(**kw)
    for bins in (0, -1, 3.5, True, 2**40):
        with pytest.raises(ValueError):
            c.generate_pulse_waves(bins)
    d65 = c.illuminant("D65")
    for k in ("abc", [1, 2], float("inf"), float("nan")):
        with pytest.raises(ValueError, match="k must be"):
            c.sd_to_XYZ(d65, k=k)
    with pytest.raises(ValueError, match="replaces scale"):
        c.sd_to_XYZ(d65, scale="absolute", k=683)
    # NaN in a spectrum stays that spectrum's NaN with k, as without.
    w = np.arange(360, 790, 10.0)
    batch = c.Spectrum(w, np.stack([np.full(w.size, np.nan), np.full(w.size, 0.5)]))
    xyz = c.sd_to_XYZ_ASTME308(batch, k=683)
    assert np.isnan(xyz[0]).all() and np.isfinite(xyz[1]).all()


def test_tables_past_memory_are_a_memory_error_not_an_abort():
    """Outputs whose size is the product of two arguments (every wavelength at every
    temperature, every parameter row on every wavelength) are reserved fallibly: a request for
    terabytes raises MemoryError at once, as numpy does, instead of aborting the process."""
    import numpy as np

    many = np.full(10**6, 5000.0)
    wide = np.arange(1.0, 10**6 + 1.0)
    cases = [
        lambda: c.planck_law(np.full(10**6, 5e-7), many),
        lambda: c.rayleigh_jeans_law(np.full(10**6, 5e-7), many),
        lambda: c.blackbody(many, wide),
        lambda: c.sd_blackbody(many, (1, 10**6, 1)),
        lambda: c.sd_gaussian(np.full(10**6, 555.0), 10.0, (1, 10**6, 1)),
        lambda: c.sd_multi_leds(np.full((10**6, 2), 555.0), np.full((10**6, 2), 10.0), shape=(1, 10**6, 1)),
    ]
    for make in cases:
        with pytest.raises(MemoryError, match="out of memory for"):
            make()


def test_more_than_ten_million_wavelengths_are_refused_before_any_work():
    import numpy as np

    too_many = np.linspace(360.0, 830.0, 10**7 + 1)
    for make in (
        lambda: c.illuminant("A", too_many),
        lambda: c.blackbody(5000.0, too_many),
        lambda: c.Spectrum(too_many, np.zeros(too_many.size)),
        lambda: c.observer("CIE 1931 2").interpolate(too_many),
        lambda: c.daylight(6500.0, too_many),
    ):
        with pytest.raises(ValueError, match="at most 10\\^7"):
            make()


def test_every_public_function_refuses_hostile_arguments_with_an_ordinary_error():
    # A sweep over the whole public namespace (a bigger one, 35 000 calls with two arguments,
    # was run by hand on 2026-12-25): hostile values give a result or a ValueError/TypeError-like
    # error, never a Rust panic (PanicException), a SystemError, or numpy's IndexError/
    # AttributeError leaking out of a shape the function did not check.
    import inspect
    import warnings

    files = {"read_image", "write_image", "set_num_threads", "set_max_decoded_bytes", "develop_raw", "read_raw", "read_dng_info",
             "read_training_data_rawtoaces_v1"}
    nan = float("nan")
    hostile = [nan, -1, 1e308, None, "nope", np.array([]), np.zeros((0, 3)), np.array(5.0), np.full(3, np.inf), np.ones((2, 2)),
               np.array([1, 2, 3], dtype=object), np.ones(3, complex), {}]
    leaked = (IndexError, AttributeError, KeyError, ZeroDivisionError, SystemError)
    bad = []
    names = sorted(n for n in dir(c) if not n.startswith("_") and n not in files and callable(getattr(c, n)) and not inspect.isclass(getattr(c, n)))
    assert len(names) > 300
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for name in names:
            for args in [(v,) for v in hostile] + [(np.array([0.3127, 0.329]), v) for v in hostile]:
                try:
                    getattr(c, name)(*args)
                except BaseException as e:
                    if isinstance(e, leaked) or type(e).__name__ == "PanicException" or not isinstance(e, Exception):
                        bad.append(f"{name}{tuple(type(a).__name__ for a in args)}: {type(e).__name__}: {e}")
    assert not bad, "\n".join(bad[:20])
