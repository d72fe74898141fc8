"""Side-by-side benchmarks: chromata and colour-science on the same inputs, in the same process.

    python benches/bench.py            # prints the table
    python benches/bench.py --markdown # the same as a Markdown table (for docs/benchmarks.md)
    CHROMATA_BENCH=rgb python benches/bench.py   # one group: xyz, cct, rgb, images, kernels, upsampling, quality, raw or models

Needs the `bench` extra (`pip install ".[bench]"`). Each workload reports the best of several
runs (wall clock), the peer's time, and the ratio peer / chromata (> 1: chromata is faster).
Results are checked against each other before timing, so a fast wrong answer cannot pass.
"""

from __future__ import annotations

import argparse
import os
import platform
import time
import warnings
from typing import Any, Callable

import numpy as np

warnings.filterwarnings("ignore")

import chromata as ch  # noqa: E402

try:
    import colour  # noqa: E402
except ImportError:  # pragma: no cover
    raise SystemExit("colour-science is needed: pip install '.[bench]'") from None


# Seconds to wait before each timing (see `best_of`): longer than OpenBLAS's spin.
SETTLE = 0.2
# At most this many rounds: for a call of tens of µs, 200 rounds were 5 ms, short against
# the host's slow spells.
ROUNDS = 1000


def best_of(fn: Callable[[], Any], repeat: int = 5, min_time: float = 0.2) -> float:
    """Best wall-clock time of `fn` over at least `repeat` rounds, and for a fast `fn` more
    (up to `ROUNDS`) until the rounds add up to `min_time` (as timeit does); a slow `fn` stops early
    once the rounds add up to 10 × `min_time`.

    First it waits for the threads of the previous timing to settle: numpy's OpenBLAS threads
    busy-wait for about 0.1 s (2²⁸ cycles) after each matrix product of the peer's, and on a
    two-core machine one of them takes a core from whatever is timed next (chromata's second
    thread: `CCT_to_mired` 10⁵ 45.6 µs right after colour's call, 22.3 µs with OpenBLAS on one
    thread, in two runs of the models group on 2026-12-24)."""
    time.sleep(SETTLE)
    fn()  # warm up (tables, caches, thread pool)
    times: list[float] = []
    while len(times) < ROUNDS:
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
        total = sum(times)
        if (len(times) >= repeat and total >= min_time) or (total > 10 * min_time and len(times) >= 2):
            break
    return min(times)


def best_of_interleaved(fns: list[Callable[[], Any]], rounds: int = 7) -> list[float]:
    """Best wall-clock time of each of `fns`, run in turn `rounds` times (after a warm-up of
    each), so that the machine's drift between minutes (up to 1.5–2× on the project machine)
    falls on all of them alike: a ratio of two of them compares the same moments."""
    time.sleep(SETTLE)
    for fn in fns:
        fn()
    best = [float("inf")] * len(fns)
    for _ in range(rounds):
        for k, fn in enumerate(fns):
            t0 = time.perf_counter()
            fn()
            best[k] = min(best[k], time.perf_counter() - t0)
    return best


ROWS: list[tuple[str, str, float, float, str]] = []


def duration(seconds: float) -> str:
    """A time in ms, in µs below 0.1 ms (so a per-colour solve does not print as 0.00 ms), and
    in s from 10 s (colour's scaled Kang 2002 inversion)."""
    if seconds < 1e-4:
        return f"{seconds * 1e6:.2f} µs"
    return f"{seconds * 1e3:.2f} ms" if seconds < 10 else f"{seconds:.1f} s"


def record(workload: str, peer: str, t_ours: float, t_peer: float, note: str = "") -> None:
    ROWS.append((workload, peer, t_ours, t_peer, note))


def bench_sd_to_XYZ(n: int = 100_000) -> None:
    wl = np.arange(380.0, 781.0, 5.0)
    rng = np.random.default_rng(0)
    values = rng.uniform(0.0, 1.0, (n, wl.size))
    sd = ch.Spectrum(wl, values)
    d65 = ch.illuminant("D65")
    shape5 = colour.SpectralShape(380, 780, 5)
    cmfs = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"].copy().align(shape5)
    ill = colour.SDS_ILLUMINANTS["D65"].copy().align(shape5)

    def peer_integration() -> Any:
        return colour.colorimetry.msds_to_XYZ_integration(values, cmfs, ill, shape=shape5)

    def peer_astm() -> Any:
        return colour.colorimetry.msds_to_XYZ_ASTME308(
            colour.MultiSpectralDistributions(values.T, wl), cmfs, ill
        )

    ours5 = ch.sd_to_XYZ(sd, illuminant=d65, shape=(380, 780, 5))
    ref = peer_integration() / 100
    assert np.abs(ours5 - ref).max() < 1e-9, np.abs(ours5 - ref).max()
    t_int = best_of(peer_integration)
    t_astm = best_of(peer_astm, repeat=2)
    peer_best, peer_name = min((t_int, "msds_to_XYZ_integration (ndarray)"), (t_astm, "msds_to_XYZ_ASTME308"))
    t5 = best_of(lambda: ch.sd_to_XYZ(sd, illuminant=d65, shape=(380, 780, 5)))
    record(f"sd_to_XYZ, {n:,} spectra 380–780/5 nm, 5 nm sum", peer_name, t5, peer_best)
    t1 = best_of(lambda: ch.sd_to_XYZ(sd, illuminant=d65))
    record(f"sd_to_XYZ, {n:,} spectra, CIE 1 nm 360–830 sum (Sprague)", peer_name + " at 5 nm", t1, peer_best,
           "chromata does more work: resampling to 1 nm folded into the weights")
    w = np.random.default_rng(1).uniform(size=(3, wl.size))
    t_np = best_of(lambda: values @ w.T)
    record(f"  floor: bare numpy float64 matmul ({n:,}×81 · 81×3)", "numpy", t5, t_np)


ACCURACY: list[tuple[str, float, float]] = []


def bench_cct(n: int = 100_000) -> None:
    """10⁵ chromaticities, T log-uniform over 1500–25000 K, |Duv| ≤ 0.02; truth points built from
    the directly summed locus (`planckian_locus`) plus Duv along its normal."""
    rng = np.random.default_rng(0)
    T = np.exp(rng.uniform(np.log(1500), np.log(25000), n))
    D = rng.uniform(-0.02, 0.02, n)
    uv0, normal = ch.planckian_locus(T, normal=True)
    uv = uv0 + D[:, None] * normal
    truth = np.stack([T, D], -1)

    ours = ch.uv_to_CCT(uv)
    t_exact = best_of(lambda: ch.uv_to_CCT(uv))
    t_rob_ours = best_of(lambda: ch.uv_to_CCT(uv, "Robertson 1968"))
    rob = colour.temperature.uv_to_CCT_Robertson1968(uv)
    t_rob = best_of(lambda: colour.temperature.uv_to_CCT_Robertson1968(uv))
    t0 = time.perf_counter()
    ohno = colour.temperature.uv_to_CCT_Ohno2013(uv)
    t_ohno = time.perf_counter() - t0
    record(f"uv_to_CCT exact, {n:,} chromaticities", "colour uv_to_CCT_Ohno2013", t_exact, t_ohno, "peer timed once")
    record(f"uv_to_CCT exact, {n:,} chromaticities", "colour uv_to_CCT_Robertson1968", t_exact, t_rob)
    record(f"uv_to_CCT Robertson 1968, {n:,}", "colour uv_to_CCT_Robertson1968", t_rob_ours, t_rob)
    t_ohno_ours = best_of(lambda: ch.uv_to_CCT(uv, "Ohno 2013"))
    record(f"uv_to_CCT Ohno 2013 (1 % table), {n:,}", "colour uv_to_CCT_Ohno2013", t_ohno_ours, t_ohno, "peer timed once")
    back = ch.CCT_to_uv(truth)
    t_inv = best_of(lambda: ch.CCT_to_uv(truth))
    t_inv_peer = best_of(lambda: colour.temperature.CCT_to_uv_Ohno2013(truth), repeat=2)
    inv_peer = colour.temperature.CCT_to_uv_Ohno2013(truth)
    record(f"CCT_to_uv exact, {n:,}", "colour CCT_to_uv_Ohno2013", t_inv, t_inv_peer)

    def err(r: Any) -> tuple[float, float]:
        return float(np.abs(r[:, 0] - T).max()), float(np.abs(r[:, 1] - D).max())

    ACCURACY.append(("chromata exact", *err(ours)))
    ACCURACY.append(("chromata Ohno 2013 (1 % table, 0.99991)", *err(ch.uv_to_CCT(uv, "Ohno 2013"))))
    ACCURACY.append(("chromata Ohno 2013, cascade=6", *err(ch.uv_to_CCT(uv, "Ohno 2013", cascade=6))))
    ACCURACY.append(("chromata Robertson 1968", *err(ch.uv_to_CCT(uv, "Robertson 1968"))))
    ACCURACY.append(("colour-science Ohno 2013 (its 360–780 nm grid)", *err(ohno)))
    ACCURACY.append(("colour-science Robertson 1968", *err(rob)))
    ACCURACY.append(("chromata CCT_to_uv exact: max |Δuv|", float(np.abs(back - uv).max()), float("nan")))
    ACCURACY.append(("colour-science CCT_to_uv_Ohno2013: max |Δuv|", float(np.abs(inv_peer - uv).max()), float("nan")))


MEMORY: list[tuple[str, float]] = []


def peak_mib(fn: Callable[[], Any]) -> float:
    """Peak traced allocation (numpy's allocations are traced) during `fn`, in MiB."""
    import tracemalloc

    tracemalloc.start()
    tracemalloc.reset_peak()
    fn()
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    return peak / 2**20


def bench_rgb() -> None:
    """A 24-megapixel float32 image (4000×6000×3): sRGB → Rec.2020 linear, and with sRGB decode +
    Rec.2020 encode; colour-science RGB_to_RGB and a bare numpy float32 matmul side by side."""
    rng = np.random.default_rng(0)
    img = rng.uniform(0.0, 1.0, (4000, 6000, 3)).astype(np.float32)
    src = colour.RGB_COLOURSPACES["sRGB"].copy()
    src.use_derived_transformation_matrices(True)
    dst = colour.RGB_COLOURSPACES["ITU-R BT.2020"].copy()
    dst.use_derived_transformation_matrices(True)
    lin = ch.Transform("sRGB", "Rec.2020")
    full = ch.Transform("sRGB", "Rec.2020", decode=True, encode=True)
    M = lin.matrix.astype(np.float32).T.copy()

    # Agreement first (on a slice, float64 reference).
    ref = colour.RGB_to_RGB(img[:50].astype(np.float64), src, dst, apply_cctf_decoding=True, apply_cctf_encoding=True)
    assert np.abs(full(img[:50]) - ref).max() < 1e-6

    t_lin = best_of(lambda: lin(img), repeat=5)
    t_full = best_of(lambda: full(img), repeat=5)
    t_np = best_of(lambda: img @ M, repeat=5)
    t_cs_lin = best_of(lambda: colour.RGB_to_RGB(img, src, dst), repeat=2)
    t_cs_full = best_of(lambda: colour.RGB_to_RGB(img, src, dst, apply_cctf_decoding=True, apply_cctf_encoding=True), repeat=2)
    record("RGB_to_RGB sRGB → Rec.2020 linear, 24 MP float32", "colour RGB_to_RGB", t_lin, t_cs_lin)
    record("RGB_to_RGB sRGB → Rec.2020 linear, 24 MP float32", "numpy float32 img @ M", t_lin, t_np)
    record("RGB_to_RGB sRGB → Rec.2020 decode + encode, 24 MP float32", "colour RGB_to_RGB", t_full, t_cs_full)
    size = img.nbytes / 2**20
    MEMORY.append((f"input image ({img.dtype})", size))
    MEMORY.append(("chromata linear: peak allocated", peak_mib(lambda: lin(img))))
    MEMORY.append(("chromata decode + encode: peak allocated", peak_mib(lambda: full(img))))
    MEMORY.append(("numpy img @ M: peak allocated", peak_mib(lambda: img @ M)))
    MEMORY.append(
        (
            "colour RGB_to_RGB decode + encode: peak allocated",
            peak_mib(lambda: colour.RGB_to_RGB(img, src, dst, apply_cctf_decoding=True, apply_cctf_encoding=True)),
        )
    )


UPSAMPLING: list[tuple[str, float, float, float]] = []


def bench_upsampling() -> None:
    """Jakob 2019 table build, lookups against colour-science's LUT3D_Jakob2019 (filled with our
    coefficients: the lookup cost does not depend on the values), its per-colour solve, the
    per-wavelength evaluation cost, and every method's round-trip ΔE2000 on the sRGB 33³ grid."""
    import time as _time

    t0 = _time.perf_counter()
    table = ch.Jakob2019Table.build("sRGB", 64)
    t_build = _time.perf_counter() - t0
    record("Jakob 2019 table build, sRGB 64³ (3·64³ fits)", "rgb2spec (issue's figure, 13 s)", t_build, 13.0, "peer not run here")

    rng = np.random.default_rng(0)
    rgb = rng.uniform(0, 1, (100_000, 3))
    lut = colour.recovery.LUT3D_Jakob2019()
    lut._size = table.resolution
    lut._lightness_scale = np.asarray(table._native_scale()) if hasattr(table, "_native_scale") else colour.recovery.jakob2019.lightness_scale(64)
    lut._coefficients = np.zeros((3, 64, 64, 64, 3))
    lut._create_interpolator()
    t_ours = best_of(lambda: table.coefficients(rgb))
    t_peer = best_of(lambda: lut.RGB_to_coefficients(rgb), repeat=3)
    record("Jakob 2019 coefficients lookup, 10⁵ colours", "colour LUT3D_Jakob2019.RGB_to_coefficients", t_ours, t_peer)
    t_sd = best_of(lambda: ch.RGB_to_sd(rgb, "sRGB", table=table))
    record("RGB_to_sd (lookup + 95-sample spectra), 10⁵ colours", "colour LUT3D_Jakob2019.RGB_to_coefficients", t_sd, t_peer, "ours does more: evaluates the spectra")
    few = rng.uniform(0.05, 0.95, (5, 3))
    XYZ = colour.RGB_to_XYZ(few, "sRGB")
    t0 = _time.perf_counter()
    for x in XYZ:
        colour.recovery.XYZ_to_sd_Jakob2019(x)
    t_solve_peer = (_time.perf_counter() - t0) / len(XYZ)
    many = rng.uniform(0.05, 0.95, (2000, 3))
    t_solve = best_of(lambda: ch.RGB_to_sd(many, "sRGB", table=table, exact=True), repeat=3) / len(many)
    record("per-colour exact Jakob 2019 solve (exact=True)", "colour XYZ_to_sd_Jakob2019 (per colour)", t_solve, t_solve_peer)
    # The same problem as colour's: XYZ under D65 through the 1931 CMFs on 360–780 nm at 5 nm,
    # both stopping at colour's default max_error (ΔE*ab 0.023), the same XYZ for both.
    t_xyz = best_of(lambda: ch.XYZ_to_sd_Jakob2019(XYZ)) / len(XYZ)
    record("XYZ_to_sd_Jakob2019, per colour (the same 5)", "colour XYZ_to_sd_Jakob2019 (per colour)", t_xyz, t_solve_peer, "both stop at ΔE*ab 0.023")
    wl = np.arange(360.0, 831.0, 1.0)
    coef = table.coefficients(rgb[:20000])
    t_eval = best_of(lambda: ch.sigmoid_polynomial(coef, wl))
    UPSAMPLING.append(("sigmoid_polynomial evaluation, ns per wavelength", t_eval / (coef.shape[0] * wl.size) * 1e9, float("nan"), float("nan")))

    g = np.linspace(0, 1, 33)
    grid = np.stack(np.meshgrid(g, g, g, indexing="ij"), -1).reshape(-1, 3)
    cs = ch.color_space("sRGB")

    def de(a: Any, b: Any) -> Any:
        return ch.delta_E(ch.XYZ_to_Lab(ch.RGB_to_XYZ(a, cs), cs.white_XYZ), ch.XYZ_to_Lab(ch.RGB_to_XYZ(b, cs), cs.white_XYZ))

    for method, exact in [("Jakob 2019", False), ("Jakob 2019", True), ("Glassner 1989", False), ("Smits 1999", False),
                          ("Mallett 2019", False), ("Meng 2015", False)]:
        pts = grid if not (exact or method == "Meng 2015") else grid[::7]
        sd = ch.RGB_to_sd(pts, "sRGB", method, exact=exact, table=table if method == "Jakob 2019" else None)
        d = de(pts, ch.sd_to_RGB(sd, "sRGB"))
        label = method + (" exact" if exact else " table lookup" if method == "Jakob 2019" else "")
        UPSAMPLING.append((f"{label} ({len(pts)} colours)", float(np.sqrt(np.mean(d**2))), float(d.max()), float(sd.values.min())))


def bench_images() -> None:
    """A 24-megapixel 16-bit TIFF white-balanced end to end (read → adapt → write): the
    `chromata white-balance` command against tifffile + colour-science in Python; and the
    in-memory `white_balance` of a 24 MP float32 image against a bare numpy float32 matmul."""
    import subprocess
    import sys
    import tempfile
    import time as _time

    try:
        import tifffile
    except ImportError:
        print("tifffile is not installed: skipping the image benchmark (pip install '.[bench]')")
        return
    rng = np.random.default_rng(0)
    img16 = rng.integers(0, 65536, (4000, 6000, 3), dtype=np.uint16)
    with tempfile.TemporaryDirectory() as d:
        src = os.path.join(d, "in.tif")
        ch.write_image(src, img16)
        out = os.path.join(d, "out.tif")
        # A small launcher runs the command and reports its peak RSS (a child forked from this
        # large process would count this process's pages too).
        launcher = (
            "import resource, subprocess, sys, time; t = time.perf_counter(); "
            "r = subprocess.run(sys.argv[1:]); t = time.perf_counter() - t; "
            "print(t, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024); sys.exit(r.returncode)"
        )
        def cli(output: str, *options: str) -> tuple[float, float]:
            r = subprocess.run([sys.executable, "-c", launcher, sys.executable, "-m", "chromata", "white-balance", src, "-o", output,
                                "--from", "A", "--cat", "Bradford", "--force", *options], capture_output=True, text=True)
            assert r.returncode == 0, r.stderr
            t, peak = (float(v) for v in r.stdout.split()[-2:])
            return t, peak

        # The plain adaptation to the CIE D65 white, as colour-science computes it.
        t_cli, peak_cli = min(cli(out, "--highlights", "clip", "--to", "D65") for _ in range(3))
        # Highlight preservation (the default for 8/16-bit images) against the plain result,
        # interleaved, best of three each.
        keep, plain = [], []
        for k in range(4):  # alternating which goes first, so neither always meets a cold cache
            order = [(keep, ()), (plain, ("--highlights", "clip"))]
            for times, options in order if k % 2 == 0 else order[::-1]:
                times.append(cli(os.path.join(d, f"hl{len(times)}.tif"), *options)[0])
        t_keep, t_plain = min(keep), min(plain)

        def peer() -> None:
            a = tifffile.imread(src)
            lin = colour.models.eotf_sRGB(a / 65535.0)
            srgb = colour.RGB_COLOURSPACES["sRGB"].copy()
            srgb.use_derived_transformation_matrices(True)
            XYZ = colour.RGB_to_XYZ(lin, srgb, srgb.whitepoint, chromatic_adaptation_transform=None)
            XYZ = colour.adaptation.chromatic_adaptation_VonKries(
                XYZ, colour.xy_to_XYZ(ch.white_point("A")), colour.xy_to_XYZ(ch.white_point("D65")), transform="Bradford")
            enc = colour.models.eotf_inverse_sRGB(colour.XYZ_to_RGB(XYZ, srgb, srgb.whitepoint, chromatic_adaptation_transform=None))
            tifffile.imwrite(os.path.join(d, "peer.tif"), (np.clip(enc, 0, 1) * 65535 + 0.5).astype(np.uint16))

        t0 = _time.perf_counter()
        peak_peer = peak_mib(peer)
        t_peer = _time.perf_counter() - t0
        mine = ch.read_image(out)[0].astype(np.int32)
        theirs = tifffile.imread(os.path.join(d, "peer.tif")).astype(np.int32)
        assert np.abs(mine - theirs).max() <= 2, np.abs(mine - theirs).max()
    record("white-balance 24 MP 16-bit TIFF end to end (CLI, incl. Python start-up)", "tifffile + colour-science", t_cli, t_peer)
    record("white-balance CLI 24 MP 16-bit, --highlights preserve (default)", "the same with --highlights clip", t_keep, t_plain,
           "ratio < 1: preserve is slower by 1/ratio")
    t_k = best_of(lambda: ch.white_balance(img16, "A"))
    t_c = best_of(lambda: ch.white_balance(img16, "A", highlights="clip"))
    record("white_balance in memory, 24 MP uint16, highlights preserve", "the same, highlights clip", t_k, t_c,
           "random codes")
    MEMORY.append(("decoded 24 MP 16-bit image", img16.nbytes / 2**20))
    MEMORY.append(("chromata white-balance command: peak RSS of the process", peak_cli))
    MEMORY.append(("tifffile + colour-science: peak allocated", peak_peer))

    f32 = rng.uniform(0, 1, (4000, 6000, 3)).astype(np.float32)
    M = np.eye(3, dtype=np.float32)
    t_wb = best_of(lambda: ch.white_balance(f32, "A", encoded=False))
    t_np = best_of(lambda: f32 @ M)
    record("white_balance in memory, 24 MP float32 (linear)", "numpy float32 img @ M", t_wb, t_np)
    t_wb2 = best_of(lambda: ch.white_balance(f32, "A"))
    record("white_balance in memory, 24 MP float32 (sRGB decode/encode)", "numpy float32 img @ M", t_wb2, t_np)


def bench_quality(n: int = 10_000, n_peer: int = 40) -> None:
    """CIE 13.3 CRI, CIE 224 Rf and TM-30 (Rf, Rg, hue bins) of n LED-like white spectra (sums
    of Gaussians at 5 nm, as tests/test_quality.py makes them). colour-science computes one
    spectrum per call; it is timed on the first n_peer spectra and its time scaled to n (it does
    the same work for every spectrum). Both are checked against each other first."""
    import sys

    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests"))
    import test_quality as tq  # the test's random spectra and its aligned comparison

    wl, values = tq.random_white_leds(n, seed=11)
    fine = np.arange(380.0, 781.0)
    values = np.array([np.interp(fine, wl, v) for v in values])
    sd = ch.Spectrum(fine, values, "linear")
    peer_sds = [colour.SpectralDistribution(v, fine, interpolator=colour.algebra.LinearInterpolator) for v in values[:n_peer]]

    class _Patch:
        def setattr(self, mod: Any, name: str, value: Any) -> None:
            setattr(mod, name, value)

    aligned = tq.aligned_colour.__wrapped__(_Patch())  # colour with the standards' choices put in
    worst = tq.compare_with_colour(aligned, fine, values[:5])
    assert max(worst.values()) < 1e-6, worst
    importlib_reload = __import__("importlib").reload
    import colour.quality.cfi2017 as cfi
    import colour.quality.cri as cri

    importlib_reload(cri)  # time colour-science as shipped, not the aligned copy
    importlib_reload(cfi)

    def ours() -> Any:
        ch.colour_rendering_index(sd, True, shape=(360, 780, 1))
        return ch.colour_fidelity_index(sd, "ANSI/IES TM-30-18", True)

    def peer() -> Any:
        for s in peer_sds:
            colour.colour_rendering_index(s, additional_data=True)
            colour.colour_fidelity_index(s, additional_data=True, method="ANSI/IES TM-30-18")

    t_ours = best_of(ours, repeat=3)
    t_peer = best_of(peer, repeat=2) * n / n_peer
    record(f"CRI + TM-30 (Rf, Rg, bins), {n:,} LED spectra, 1 nm", f"colour-science, per spectrum × {n:,}", t_ours, t_peer,
           f"peer timed on {n_peer} spectra and scaled")
    t_cri = best_of(lambda: ch.colour_rendering_index(sd), repeat=3)
    t_peer_cri = best_of(lambda: [colour.colour_rendering_index(s) for s in peer_sds], repeat=2) * n / n_peer
    record(f"  CIE 13.3 Ra, {n:,} spectra", "colour_rendering_index", t_cri, t_peer_cri)
    t_rf = best_of(lambda: ch.colour_fidelity_index(sd), repeat=3)
    t_peer_rf = best_of(lambda: [colour.colour_fidelity_index(s) for s in peer_sds], repeat=2) * n / n_peer
    record(f"  CIE 224 Rf, {n:,} spectra", "colour_fidelity_index", t_rf, t_peer_rf)
    # NIST CQS 9.0 (checked against colour-science with the same choices in tests/test_quality.py).
    t_cqs = best_of(lambda: ch.colour_quality_scale(sd, True), repeat=3)
    t_peer_cqs = best_of(lambda: [colour.colour_quality_scale(s, True) for s in peer_sds], repeat=2) * n / n_peer
    record(f"  NIST CQS 9.0 (Qa, Qf, Qg, 15 samples), {n:,} spectra", "colour_quality_scale", t_cqs, t_peer_cqs,
           f"peer timed on {n_peer} spectra and scaled")


def bench_raw(width: int = 6000, height: int = 4000) -> None:
    """Developing a 24 MP DNG (the test suite's synthetic ColorChecker camera, scaled up): LibRaw
    decodes and demosaics for both. rawpy's own postprocess with the camera's white balance and
    LibRaw's colour, written as a 16-bit TIFF by tifffile, against chromata's read_raw +
    develop_raw (DNG model, sRGB) + write_image 16-bit TIFF. Peak RSS of each in its own process."""
    import subprocess
    import sys
    import tempfile

    try:
        import rawpy  # noqa: F401
        import tifffile  # noqa: F401
    except ImportError:
        print("raw: skipped (needs rawpy and tifffile)")
        return
    tmp = tempfile.mkdtemp(prefix="chromata-bench-")
    dng = os.path.join(tmp, "big.dng")
    make = (
        "import sys, pathlib, numpy as np; sys.path.insert(0, %r);"
        "import test_camera as T;"
        "T.colorchecker_dng(pathlib.Path(%r), size=%d)"
    ) % (os.path.join(os.path.dirname(__file__), "..", "tests"), dng, min(width // 6, height // 4))
    subprocess.run([sys.executable, "-c", make], check=True)
    peer = (
        "import rawpy, tifffile, time, sys;"
        "t=time.perf_counter(); r=rawpy.imread(%r); img=r.postprocess(use_camera_wb=True, output_bps=16);"
        "tifffile.imwrite(%r, img); dt=time.perf_counter()-t;"
        "rss=[l for l in open('/proc/self/status') if l.startswith('VmHWM')][0].split()[1];"
        "print(dt, int(rss)/1024)"
    )
    # The same, with the TIFF fsynced before the clock stops, as chromata's atomic write does.
    peer_synced = (
        "import rawpy, tifffile, time, sys, os;"
        "t=time.perf_counter(); r=rawpy.imread(%r); img=r.postprocess(use_camera_wb=True, output_bps=16);"
        "f=open(%r, 'wb'); tifffile.imwrite(f, img); f.flush(); os.fsync(f.fileno()); f.close(); dt=time.perf_counter()-t;"
        "rss=[l for l in open('/proc/self/status') if l.startswith('VmHWM')][0].split()[1];"
        "print(dt, int(rss)/1024)"
    )
    ours = (
        "import chromata, time;"
        "t=time.perf_counter(); raw=chromata.read_raw(%r); px,_=chromata.develop_raw(raw, space='sRGB', dtype='uint16', consume=True);"
        "chromata.write_image(%r, px, color_space='sRGB', overwrite=True); dt=time.perf_counter()-t;"
        "rss=[l for l in open('/proc/self/status') if l.startswith('VmHWM')][0].split()[1];"
        "print(dt, int(rss)/1024)"
    )
    runs: dict[str, list[tuple[float, float]]] = {"peer": [], "peer_synced": [], "ours": []}
    for _ in range(3):  # interleaved, best of three
        for name, code, out in (("peer", peer, "peer.tif"), ("peer_synced", peer_synced, "synced.tif"), ("ours", ours, "ours.tif")):
            dest = os.path.join(tmp, out)
            if os.path.exists(dest):
                os.remove(dest)
            res = subprocess.run([sys.executable, "-c", code % (dng, dest)], capture_output=True, text=True, check=True)
            t, rss = (float(v) for v in res.stdout.split())
            runs[name].append((t, rss))
    t_ours, rss_ours = min(runs["ours"])
    t_peer, rss_peer = min(runs["peer"])
    mp = width * height / 1e6
    record(f"develop a {mp:.0f} MP DNG → 16-bit TIFF (decode, demosaic, colour, write)", "rawpy postprocess (camera WB) + tifffile", t_ours, t_peer,
           "both demosaic with LibRaw (AHD); tifffile's file not synced, chromata's fsynced")
    record(f"develop a {mp:.0f} MP DNG, both files fsynced", "rawpy postprocess (camera WB) + tifffile + fsync", t_ours,
           min(runs["peer_synced"])[0], "the same durability: the peer's TIFF fsynced before its clock stops")
    MEMORY.append((f"develop {mp:.0f} MP DNG: chromata peak RSS", rss_ours))
    MEMORY.append((f"develop {mp:.0f} MP DNG: rawpy + tifffile peak RSS", rss_peer))
    for f in os.listdir(tmp):
        os.remove(os.path.join(tmp, f))
    os.rmdir(tmp)


def bench_kernels(width: int = 6000, height: int = 4000) -> None:
    """The image kernels against OpenColorIO (2 Python threads on halves of the image, in
    place, its optimised CPU processor for the bit depth) and Little CMS (Pillow's ImageCms, 2
    threads on halves), 24 MP, and against a plain copy of the image (the memory limit)."""
    from concurrent.futures import ThreadPoolExecutor

    rng = np.random.default_rng(1)
    threads = ch.get_num_threads()
    pool = ThreadPoolExecutor(max(threads, 1))

    def halves(fn: Callable[[np.ndarray], Any], image: np.ndarray) -> None:
        rows = image.shape[0] // 2
        list(pool.map(fn, [image[:rows], image[rows:]]))

    def ocio_apply(cpu: Any, depth: Any) -> Callable[[np.ndarray], None]:
        # OCIO's own image path (a PackedImageDesc over the numpy buffer, in place). Its Python
        # applyRGB(array) is 10× slower (it goes through a float list), so it is not used.
        def run(part: np.ndarray) -> None:
            h, w, _ = part.shape
            item = part.dtype.itemsize
            cpu.apply(ocio.PackedImageDesc(part, w, h, ocio.CHANNEL_ORDERING_RGB, depth, item, 3 * item, 3 * item * w))
        return run

    t_srgb = ch.Transform("sRGB", "Rec.2020", decode=True, encode=True)
    t_lin = ch.Transform("sRGB", "Rec.2020")
    m = t_lin.matrix
    try:
        import PyOpenColorIO as ocio
    except ImportError:
        ocio = None
        print("OpenColorIO is not installed: skipping it (pip install opencolorio)")
    copies: dict[str, float] = {}
    for dtype, depth_name in ((np.uint16, "UINT16"), (np.uint8, "UINT8"), (np.float32, "F32")):
        if dtype == np.float32:
            img = rng.uniform(0, 1, (height, width, 3)).astype(np.float32)
        else:
            img = rng.integers(0, np.iinfo(dtype).max + 1, (height, width, 3), dtype=dtype)
        name = np.dtype(dtype).name
        work = img.copy()
        # The copies and the kernel interleaved, so that their ratio compares the same moments.
        copies[name], t_copy_pre, t_ours, t_inplace = best_of_interleaved(
            [lambda: img.copy(), lambda: np.copyto(work, img), lambda: t_srgb.apply(img), lambda: t_srgb.apply(work, out=work)]
        )
        record(f"sRGB decode → matrix → Rec.2020 encode, 24 MP {name}, {threads} threads (fresh output)", "a numpy copy of the image (fresh pages)",
               t_ours, copies[name], f"kernel = {t_ours / copies[name]:.1f}× a fresh copy, {t_ours / t_copy_pre:.1f}× a copy into existing pages"
               + ("" if dtype == np.float32 else f"; {t_srgb.integer_kernel()}"))
        if ocio is not None:
            # sRGB and BT.2020 as OCIO's ExponentWithLinear (forward: encoded → linear).
            srgb_curve = ocio.ExponentWithLinearTransform(gamma=[2.4] * 3 + [1.0], offset=[0.055] * 3 + [0.0])
            a = 1.09929682680944
            bt2020 = ocio.ExponentWithLinearTransform(gamma=[1 / 0.45] * 3 + [1.0], offset=[a - 1] * 3 + [0.0], direction=ocio.TRANSFORM_DIR_INVERSE)
            mat = ocio.MatrixTransform(matrix=[m[0][0], m[0][1], m[0][2], 0, m[1][0], m[1][1], m[1][2], 0, m[2][0], m[2][1], m[2][2], 0, 0, 0, 0, 1])
            group = ocio.GroupTransform([srgb_curve, mat, bt2020])
            depth = getattr(ocio, f"BIT_DEPTH_{depth_name}")
            cpu = ocio.Config.CreateRaw().getProcessor(group).getOptimizedCPUProcessor(depth, depth, ocio.OPTIMIZATION_DEFAULT)
            # Both checked against the exact float64 pipeline first (in codes for integers).
            sample = img[:64]
            top = 1.0 if dtype == np.float32 else float(np.iinfo(dtype).max)
            exact = np.clip(t_srgb.apply(sample.astype(np.float64) / top) * top, 0 if dtype != np.float32 else -np.inf, top if dtype != np.float32 else np.inf)
            theirs = sample.copy()
            ocio_apply(cpu, depth)(theirs)
            err_ours = float(np.abs(t_srgb.apply(sample).astype(float) - exact).max())
            err_ocio = float(np.abs(theirs.astype(float) - exact).max())
            assert err_ours <= (1e-5 if dtype == np.float32 else 1.0), err_ours
            assert err_ocio <= (1e-3 if dtype == np.float32 else 32.0), err_ocio
            unit = "" if dtype == np.float32 else " codes"
            accuracy = f"max error vs the exact pipeline: chromata {err_ours:.2g}{unit}, OCIO {err_ocio:.2g}{unit}"
            t_ocio = best_of(lambda: halves(ocio_apply(cpu, depth), work), repeat=3)
            record(f"sRGB → Rec.2020, 24 MP {name}, {threads} threads, in place", f"OpenColorIO {ocio.__version__}, {threads} threads, in place",
                   t_inplace, t_ocio, accuracy)
            if dtype == np.uint16:
                # A dark photograph's codes: 40 % of the rows black, 20 % near black (codes / 400).
                dark = img.copy()
                dark[: 2 * height // 5] = 0
                dark[2 * height // 5 : 3 * height // 5] //= 400
                dark_ocio = dark.copy()
                t_dark, t_dark_ocio = best_of_interleaved([lambda: t_srgb.apply(dark, out=dark), lambda: halves(ocio_apply(cpu, depth), dark_ocio)], rounds=5)
                record(f"the same, a dark 24 MP uint16 photograph (40 % black, 20 % near black), in place", f"OpenColorIO {ocio.__version__}, {threads} threads, in place",
                       t_dark, t_dark_ocio, "black and near-black values on the tables (no exact fallback)")
            if dtype == np.float32:
                mat_only = ocio.Config.CreateRaw().getProcessor(mat).getOptimizedCPUProcessor(depth, depth, ocio.OPTIMIZATION_DEFAULT)
                t_ocio_lin = best_of(lambda: halves(ocio_apply(mat_only, depth), work), repeat=3)
                t_lin_ours = best_of(lambda: t_lin.apply(work, out=work), repeat=3)
                t_lin_fresh = best_of(lambda: t_lin.apply(img), repeat=3)
                record(f"linear matrix only, 24 MP float32, {threads} threads, in place", f"OpenColorIO {ocio.__version__}, {threads} threads, in place", t_lin_ours, t_ocio_lin,
                       f"chromata into a fresh array: {duration(t_lin_fresh)}")
    try:
        from PIL import Image, ImageCms
        import io

        img8 = rng.integers(0, 256, (height, width, 3), dtype=np.uint8)
        pro = ImageCms.ImageCmsProfile(io.BytesIO(ch._core.icc_profile_for("ProPhoto RGB")))
        srgb = ImageCms.createProfile("sRGB")
        lcms = ImageCms.buildTransform(srgb, pro, "RGB", "RGB", renderingIntent=ImageCms.Intent.RELATIVE_COLORIMETRIC)
        pil_halves = [Image.fromarray(img8[: height // 2]), Image.fromarray(img8[height // 2 :])]
        t_lcms = best_of(lambda: list(pool.map(lambda im: ImageCms.applyTransform(im, lcms), pil_halves)), repeat=3)
        t_pro = ch.Transform("sRGB", "ProPhoto RGB", decode=True, encode=True)
        t_ours8 = best_of(lambda: t_pro.apply(img8), repeat=3)
        record(f"sRGB → ProPhoto RGB, 24 MP uint8, {threads} threads", f"Little CMS {ImageCms.core.littlecms_version} (Pillow ImageCms), {threads} threads",
               t_ours8, t_lcms, "chromata: Bradford D65→D50 and exact curves; lcms: its ICC pipeline")
    except ImportError:
        print("Pillow is not installed: skipping Little CMS")
    pool.shutdown()


def bench_models(n: int = 100_000) -> None:
    """Issue 17's vectorised functions on 10⁵ inputs (the optimiser-based ones of colour on a
    smaller sample, scaled per element, as noted)."""
    rng = np.random.default_rng(17)
    XYZ = rng.uniform(0.0, 1.0, (n, 3)) * np.array([0.95, 1.0, 1.09])
    white = np.array([0.3127, 0.3290])
    wX = np.array([0.95045593, 1.0, 1.08905775])
    wr = np.array([0.96429568, 1.0, 0.82510460])

    def pair(
        name: str, ours: Callable[[], Any], theirs: Callable[[], Any], rtol: float = 1e-9, atol: float = 1e-9, note: str = "", mask: Any = None
    ) -> None:
        a, b = ours(), theirs()
        if isinstance(a, tuple):
            a, b = a[1], b[1]
        a, b = np.asarray(a, float), np.asarray(b, float)
        # colour's dominant wavelength misses the locus for ~0.7 % of points (NaN; see
        # tests/test_colour_parity.py): compared where it has an answer.
        ok = np.isfinite(b) if mask is None else mask
        assert ok.mean() > 0.99, name
        np.testing.assert_allclose(a[ok], b[ok], rtol=rtol, atol=atol, err_msg=name)
        record(name, "colour", best_of(ours), best_of(theirs), note)

    pair("XYZ_to_Lab 10⁵", lambda: ch.XYZ_to_Lab(XYZ, white=white), lambda: colour.XYZ_to_Lab(XYZ, white))
    pair("XYZ_to_Luv 10⁵", lambda: ch.XYZ_to_Luv(XYZ, white=white), lambda: colour.XYZ_to_Luv(XYZ, white))
    pair("XYZ_to_Jzazbz 10⁵", lambda: ch.XYZ_to_Jzazbz(XYZ * 100), lambda: colour.XYZ_to_Jzazbz(XYZ * 100), atol=1e-12)
    pair("XYZ_to_Oklab 10⁵", lambda: ch.XYZ_to_Oklab(XYZ), lambda: colour.XYZ_to_Oklab(XYZ), atol=1e-13)
    sphere = np.random.default_rng(9).normal(size=(576, 3))
    sphere /= np.linalg.norm(sphere, axis=1)[:, None]
    pts = np.random.default_rng(10).uniform(-1.1, 1.1, (n, 3))
    pair("is_within_mesh_volume 576-point mesh, 10⁵", lambda: ch.is_within_mesh_volume(pts, sphere), lambda: colour.volume.is_within_mesh_volume(pts, sphere),
         note="the same decisions")
    Jab, Okl = colour.XYZ_to_Jzazbz(XYZ * 100), colour.XYZ_to_Oklab(XYZ)
    pair("Jzazbz_to_XYZ 10⁵", lambda: ch.Jzazbz_to_XYZ(Jab), lambda: colour.Jzazbz_to_XYZ(Jab), rtol=1e-6, atol=1e-6,
         note="the inverse is ill-conditioned near 0: tests/test_colour_parity.py")
    pair("Oklab_to_XYZ 10⁵", lambda: ch.Oklab_to_XYZ(Okl), lambda: colour.Oklab_to_XYZ(Okl), atol=1e-13)
    Luv = colour.XYZ_to_Luv(XYZ, white)
    pair("Luv_to_XYZ 10⁵", lambda: ch.Luv_to_XYZ(Luv, white=white), lambda: colour.Luv_to_XYZ(Luv, white))
    XYZ100 = XYZ * 100  # colour's scale, made before timing
    pair("XYZ_to_UVW 10⁵", lambda: ch.XYZ_to_UVW(XYZ, white=white), lambda: colour.XYZ_to_UVW(XYZ100, white))
    Lab = colour.XYZ_to_Lab(XYZ)
    pair("Lab_to_LCHab 10⁵", lambda: ch.Lab_to_LCHab(Lab), lambda: colour.Lab_to_LCHab(Lab))
    locus = colour.XYZ_to_xy(colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"].values)
    i = rng.integers(20, 330, n)
    t = rng.uniform(0.05, 0.95, n)[:, None]
    xy = t * locus[i] + (1 - t) * white
    pair("dominant_wavelength 10⁵", lambda: ch.dominant_wavelength(xy, white), lambda: colour.dominant_wavelength(xy, white), atol=2e-7,
         note="same locus points; colour rounds λ to the table")
    # (where colour misses the locus its purity is 0; compared where it found the point)
    found = np.isfinite(colour.dominant_wavelength(xy, white)[1]).all(-1)
    pair("excitation_purity 10⁵", lambda: ch.excitation_purity(xy, white), lambda: colour.excitation_purity(xy, white), atol=1e-7, mask=found)
    A = colour.adaptation
    w = np.array([1.09850, 1.0, 0.35585])
    pair("chromatic_adaptation_CIE1994 10⁵", lambda: ch.chromatic_adaptation_CIE1994(XYZ, ch.XYZ_to_xy(w), white, 0.2, 1000, 1000),
         lambda: A.chromatic_adaptation_CIE1994(XYZ100, colour.XYZ_to_xy(w), white, 20, 1000, 1000) / 100)
    pair("chromatic_adaptation_CMCCAT2000 10⁵", lambda: ch.chromatic_adaptation_CMCCAT2000(XYZ, w, wX, 200, 100),
         lambda: A.chromatic_adaptation_CMCCAT2000(XYZ100, w * 100, wX * 100, 200, 100) / 100)
    pair("chromatic_adaptation_vK20 10⁵", lambda: ch.chromatic_adaptation_vK20(XYZ, wX, wr), lambda: A.chromatic_adaptation_vK20(XYZ, wX, wr))
    pair("chromatic_adaptation_Zhai2018 10⁵", lambda: ch.chromatic_adaptation_Zhai2018(XYZ, w, wX),
         lambda: A.chromatic_adaptation_Zhai2018(XYZ100, w * 100, wX * 100) / 100)
    pair("chromatic_adaptation_Li2025 10⁵", lambda: ch.chromatic_adaptation_Li2025(XYZ, w, wX, 318.31, 1.0),
         lambda: A.chromatic_adaptation_Li2025(XYZ100, w * 100, wX * 100, 318.31, 1.0) / 100)
    x = rng.uniform(-0.05, 1.2, n)
    M = colour.models
    for name, ce in (("S-Log3", M.log_encoding_SLog3), ("S-Log2", M.log_encoding_SLog2), ("ARRI LogC3", M.log_encoding_ARRILogC3), ("ACEScc", M.log_encoding_ACEScc)):
        pair(f"log_encoding {name} 10⁵", lambda name=name: ch.log_encoding(x, name), lambda ce=ce: ce(x), atol=1e-12)
    E = np.abs(x)  # (made before timing: the rows time the functions alone)
    pair("ootf_BT2100_PQ 10⁵", lambda: ch.ootf_BT2100_PQ(E), lambda: M.ootf_BT2100_PQ(E), rtol=1e-12)
    rgb = np.abs(XYZ)
    pair("ootf_BT2100_HLG 10⁵ RGB", lambda: ch.ootf_BT2100_HLG(rgb), lambda: M.ootf_BT2100_HLG(rgb), rtol=1e-12)
    pair("gamma_function Preserve 10⁵", lambda: ch.gamma_function(x, 2.2, "Preserve"), lambda: M.gamma_function(x, 2.2, "Preserve"))
    # colour's EOTF / OETF dispatchers, every name both ways (2026-12-24): signals in [0, 1],
    # light over each curve's range (cd/m² for PQ, DCDM and HLG displays; E in [0, 12] for ARIB).
    high = {"ARIB STD-B67": 12.0, "ST 2084": 10000.0, "ITU-R BT.2100 PQ": 10000.0, "DCDM": 52.37, "ITU-R BT.2100 HLG": 1000.0}
    signal = rng.uniform(0.0, 1.0, n)
    for direction, names in (("eotf", ch.EOTFS), ("oetf", ch.OETFS)):
        for name in names:
            light = signal * high.get(name, 1.0)
            # (input of the forward function, of the inverse)
            fwd, inv = (signal, light) if direction == "eotf" else ((light if name == "ARIB STD-B67" else signal), signal)
            if name == "ITU-R BT.2100 HLG" and direction == "eotf":
                fwd, inv = (np.stack([v, 0.8 * v, 0.3 * v], -1)[: n // 3] for v in (fwd, inv))
            for suffix, values in (("", fwd), ("_inverse", inv)):
                ours, theirs = getattr(ch, direction + suffix), getattr(colour, direction + suffix)
                if name == "SMPTE 240M" and suffix:
                    # colour has no inverse entries for it: its EOTF is the OETF's inverse.
                    other = M.oetf_SMPTE240M if direction == "eotf" else M.eotf_SMPTE240M
                    theirs = lambda v, _name, other=other: other(v)
                size = "10⁵ / 3 RGB" if values.ndim == 2 else "10⁵"
                pair(f"{direction}{suffix} {name} {size}", lambda o=ours, v=values, nm=name: o(v, nm),
                     lambda t=theirs, v=values, nm=name: t(v, nm), rtol=1e-12, atol=1e-12)
    # colour-science's Planck's law and sRGB functions (2026-12-24, fourth session); colour's c1
    # passed so that the two agree to 1e-12.
    wl_m = rng.uniform(300e-9, 1000e-9, 1000)
    Tp = rng.uniform(1000.0, 25000.0, n // 1000)
    pair("planck_law 10³ λ × 10² T", lambda: ch.planck_law(wl_m, Tp, 3.741771e-16), lambda: colour.colorimetry.planck_law(wl_m, Tp), rtol=1e-12)
    # (colour's k_B is 7.2·10⁻⁷ above the SI's exact value, which chromata uses)
    pair("rayleigh_jeans_law 10³ λ × 10² T", lambda: ch.rayleigh_jeans_law(wl_m, Tp),
         lambda: colour.colorimetry.rayleigh_jeans_law(wl_m, Tp), rtol=1e-6)
    srgb = colour.RGB_COLOURSPACES["sRGB"].copy()
    srgb.use_derived_transformation_matrices(True)
    d50 = np.array([0.3457, 0.3585])
    rgb01 = rng.uniform(0.0, 1.0, (n, 3))
    XYZs = colour.RGB_to_XYZ(rgb01, srgb, d50, "CAT02")  # inside sRGB (no negatives: the curves' extensions differ)
    pair("XYZ_to_sRGB 10⁵ (D50 XYZ, CAT02)", lambda: ch.XYZ_to_sRGB(XYZs, d50), lambda: colour.XYZ_to_RGB(XYZs, srgb, d50, "CAT02", apply_cctf_encoding=True),
         note="colour with derived matrices (as chromata's); its XYZ_to_sRGB uses IEC's rounded ones")
    pair("sRGB_to_XYZ 10⁵ (to D50, CAT02)", lambda: ch.sRGB_to_XYZ(rgb01, d50), lambda: colour.RGB_to_XYZ(rgb01, srgb, d50, "CAT02", apply_cctf_decoding=True))
    pair("XYZ_to_UCS 10⁵", lambda: ch.XYZ_to_UCS(XYZ), lambda: colour.XYZ_to_UCS(XYZ))
    pair("XYZ_to_CIE1960UCS 10⁵", lambda: ch.XYZ_to_CIE1960UCS(XYZ), lambda: colour.XYZ_to_CIE1960UCS(XYZ))
    wl5 = np.arange(360.0, 781.0, 5.0)
    ssi_values = 1.2 + np.sin(wl5 / 40.0 + rng.uniform(0, 6, (1000, 1))) + 0.3 * rng.uniform(0, 1, (1000, wl5.size))
    ssi_test, ssi_ref = ch.Spectrum(wl5, ssi_values), ch.Spectrum(wl5, ssi_values[0])
    ssi_test_c, ssi_ref_c = ssi_test.to_colour(), ssi_ref.to_colour()
    pair("spectral_similarity_index 10³ spectra (5 nm)", lambda: ch.spectral_similarity_index(ssi_test, ssi_ref, round_result=False),
         lambda: colour.spectral_similarity_index(ssi_test_c, ssi_ref_c, round_result=False), rtol=1e-12)
    cmfs2 = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]
    lam = rng.uniform(360.0, 830.0, n)
    pair("wavelength_to_XYZ 10⁵", lambda: ch.wavelength_to_XYZ(lam), lambda: colour.wavelength_to_XYZ(lam, cmfs2), atol=1e-12)
    lam_c = rng.uniform(400, 720, n)
    pair("LMS_2_degree_cmfs_to_XYZ_2_degree_cmfs 10⁵", lambda: ch.LMS_2_degree_cmfs_to_XYZ_2_degree_cmfs(lam_c),
         lambda: colour.colorimetry.LMS_2_degree_cmfs_to_XYZ_2_degree_cmfs(lam_c), atol=1e-12)
    pair("RGB_10_degree_cmfs_to_XYZ_10_degree_cmfs 10⁵", lambda: ch.RGB_10_degree_cmfs_to_XYZ_10_degree_cmfs(lam_c),
         lambda: colour.colorimetry.RGB_10_degree_cmfs_to_XYZ_10_degree_cmfs(lam_c), atol=1e-12)
    T = rng.uniform(2000, 14000, n)
    pair("CCT_to_mired 10⁵", lambda: ch.CCT_to_mired(T), lambda: colour.temperature.CCT_to_mired(T))
    peaks, widths = rng.uniform(420, 680, (1000, 3)), rng.uniform(10, 40, (1000, 3))
    sds = ch.sd_multi_leds(peaks, widths, shape=(360, 780, 1))
    csd = [colour.sd_multi_leds(peaks[k], half_spectral_widths=widths[k]) for k in range(1000)]
    pair("sd_multi_leds 10³ × 3 LEDs", lambda: ch.sd_multi_leds(peaks, widths, shape=(360, 780, 1)).values,
         lambda: np.array([colour.sd_multi_leds(peaks[k], half_spectral_widths=widths[k]).values for k in range(1000)]), atol=1e-14)
    pair("luminous_efficacy 10³ spectra", lambda: ch.luminous_efficacy(sds), lambda: np.array([colour.luminous_efficacy(s) for s in csd]), rtol=1e-12)
    # The object colour solid's surface (7142 band-pass colours on colour's 5 nm grid) under D65;
    # colour's cache cleared before each of its calls (it keeps the last result).
    d65 = colour.SDS_ILLUMINANTS["D65"]
    d65_ch = ch.Spectrum.from_colour(d65)

    def colour_surface():
        colour.utilities.CACHE_REGISTRY.clear_all_caches()
        return colour.volume.XYZ_outer_surface(illuminant=d65.copy())

    pair("XYZ_outer_surface D65, 5 nm", lambda: ch.XYZ_outer_surface(illuminant=d65_ch), colour_surface, atol=1e-14,
         note="colour's cache cleared each call")
    # colour inverts Kang 2002 by Nelder–Mead per element: timed on 200, scaled to 10⁵.
    Tk = rng.uniform(1700, 24000, n)
    xyk = colour.temperature.CCT_to_xy_Kang2002(Tk) + rng.normal(0, 0.001, (n, 2))
    t_ours = best_of(lambda: ch.xy_to_CCT(xyk, "Kang 2002"))
    t_peer = best_of(lambda: colour.temperature.xy_to_CCT_Kang2002(xyk[:200]), repeat=2) * (n / 200)
    a = ch.xy_to_CCT(xyk[:200], "Kang 2002")[:, 0]
    b = colour.temperature.xy_to_CCT_Kang2002(xyk[:200])
    ok = np.isfinite(a)
    np.testing.assert_allclose(a[ok], b[ok], rtol=2e-6)
    record("xy_to_CCT Kang 2002 10⁵", "colour", t_ours, t_peer, "colour timed on 200 (Nelder–Mead per colour), scaled")
    # colour's D series from xy builds one SpectralDistribution per call: timed on 200, scaled.
    xyd = colour.temperature.CCT_to_xy_CIE_D(rng.uniform(4000, 25000, n))
    t_ours = best_of(lambda: ch.sd_CIE_illuminant_D_series(xyd))
    t_peer = best_of(lambda: [colour.sd_CIE_illuminant_D_series(p) for p in xyd[:200]], repeat=2) * (n / 200)
    np.testing.assert_allclose(ch.sd_CIE_illuminant_D_series(xyd[:200]).values, [colour.sd_CIE_illuminant_D_series(p).values for p in xyd[:200]], rtol=1e-12)
    record("sd_CIE_illuminant_D_series 10⁵ (300–830 nm, 5 nm)", "colour", t_ours, t_peer, "colour timed on 200 (one spectrum a call), scaled")
    # This session's names (2026-12-24, fifth session).
    Y100 = rng.uniform(0.5, 100.0, n)
    C = colour.colorimetry
    for method in ("CIE 1976", "Fairchild 2010", "Abebe 2017"):
        pair(f"lightness {method} 10⁵", lambda m=method: ch.lightness(Y100, m), lambda m=method: C.lightness(Y100, m), rtol=1e-12)
    V = rng.uniform(0.0, 10.0, n)
    pair("luminance_ASTMD1535 10⁵", lambda: ch.luminance_ASTMD1535(V), lambda: C.luminance_ASTMD1535(V), rtol=1e-12)
    cv = rng.uniform(0.0, 1.0, n)
    pair("legal_to_full 10⁵", lambda: ch.legal_to_full(cv), lambda: M.legal_to_full(cv), rtol=1e-12)
    p709 = np.array([0.64, 0.33, 0.30, 0.60, 0.15, 0.06])
    pair("RGB_luminance 10⁵", lambda: ch.RGB_luminance(rgb01, p709, white), lambda: M.RGB_luminance(rgb01, p709, white), rtol=1e-12)
    Wp, Wr = rng.uniform(0.6, 1.2, (2, n, 3))
    pair("chromatic_adaptation_VonKries 10⁵, a white pair per colour", lambda: ch.chromatic_adaptation_VonKries(XYZ, Wp, Wr),
         lambda: A.chromatic_adaptation_VonKries(XYZ, Wp, Wr), rtol=1e-12)
    lam_v = lam.clip(380, 780)
    pair("mesopic_weighting_function 10⁵ λ", lambda: ch.mesopic_weighting_function(lam_v, 0.2), lambda: C.mesopic_weighting_function(lam_v, 0.2), atol=1e-14)
    xyT = colour.temperature.CCT_to_xy_CIE_D(rng.uniform(4000, 25000, n))
    pair("xy_to_CCT_McCamy1992 10⁵", lambda: ch.xy_to_CCT_McCamy1992(xyT), lambda: colour.temperature.xy_to_CCT_McCamy1992(xyT), rtol=1e-12)
    pair("CCT_to_xy_Kang2002 10⁵", lambda: ch.CCT_to_xy_Kang2002(Tk), lambda: colour.temperature.CCT_to_xy_Kang2002(Tk), rtol=1e-12)
    uvT = colour.xy_to_UCS_uv(xyT)
    t_ours = best_of(lambda: ch.uv_to_CCT_Ohno2013(uvT))
    t_peer = best_of(lambda: colour.temperature.uv_to_CCT_Ohno2013(uvT[:2000]), repeat=2) * (n / 2000)
    np.testing.assert_allclose(ch.uv_to_CCT_Ohno2013(uvT[:2000])[:, 0], colour.temperature.uv_to_CCT_Ohno2013(uvT[:2000])[:, 0], rtol=1.2e-5)
    record("uv_to_CCT_Ohno2013 10⁵", "colour", t_ours, t_peer, "colour timed on 2000 (a table search per colour), scaled")
    # The seventh session's names: colour correction from a 24-patch chart (fit, then applied
    # to 10⁵ pixels), the same matrix for both in the apply rows.
    import colour.characterisation as CH

    M_T = rng.uniform(0.02, 0.9, (24, 3))
    M_R = M_T @ rng.uniform(-0.3, 1.2, (3, 3))
    for method, kw in (("Cheung 2004", {"terms": 10}), ("Finlayson 2015", {"degree": 3}), ("Vandermonde", {"degree": 2})):
        label = f"{method} {', '.join(f'{k}={v}' for k, v in kw.items())}"
        pair(f"matrix_colour_correction {label}, 24 patches", lambda m=method, k=kw: ch.matrix_colour_correction(M_T, M_R, m, **k),
             lambda m=method, k=kw: CH.matrix_colour_correction(M_T, M_R, m, **k), rtol=1e-7, atol=1e-7)
        CCM = CH.matrix_colour_correction(M_T, M_R, method, **kw)
        pair(f"apply_matrix_colour_correction {label} 10⁵", lambda m=method, k=kw, M=CCM: ch.apply_matrix_colour_correction(rgb01, M, m, **k),
             lambda m=method, k=kw, M=CCM: CH.apply_matrix_colour_correction(rgb01, M, m, **k), rtol=1e-10, atol=1e-10)
    # colour.volume's estimators from the same RandomState (so the same points): the counts
    # are equal (tests/test_colour_suite.py); colour's spaces with derived matrices as chromata's.
    import colour.volume as VOL
    from colour.volume.rgb import sample_RGB_colourspace_volume_MonteCarlo as sample_volume

    srgb = colour.RGB_COLOURSPACES["sRGB"].copy()
    srgb.use_derived_transformation_matrices(True)
    pair("sample_RGB_colourspace_volume_MonteCarlo sRGB 10⁶", lambda: ch.sample_RGB_colourspace_volume_MonteCarlo("sRGB", 10**6, random_state=np.random.RandomState(1)),
         lambda: sample_volume(srgb, 10**6, random_state=np.random.RandomState(1)), note="the same points; counts equal")
    pair("RGB_colourspace_pointer_gamut_coverage_MonteCarlo sRGB 10⁵", lambda: ch.RGB_colourspace_pointer_gamut_coverage_MonteCarlo("sRGB", 10**5, random_state=np.random.RandomState(1)),
         lambda: VOL.RGB_colourspace_pointer_gamut_coverage_MonteCarlo(srgb, 10**5, random_state=np.random.RandomState(1)), note="the same points")
    t_ours = best_of(lambda: ch.RGB_colourspace_visible_spectrum_coverage_MonteCarlo("sRGB", 10**5, random_state=np.random.RandomState(1)))
    t_peer = best_of(lambda: VOL.RGB_colourspace_visible_spectrum_coverage_MonteCarlo(srgb, 2000, random_state=np.random.RandomState(1)), repeat=2) * 50
    record("RGB_colourspace_visible_spectrum_coverage_MonteCarlo sRGB 10⁵", "colour", t_ours, t_peer, "colour timed on 2000 (a Delaunay test), scaled")
    # The IDT of rawtoaces' Canon EOS 5D Mark II file under D55 (190 training patches).
    canon = colour.colorimetry.sds_and_msds_to_msds(
        colour.io.read_sds_from_csv_file(os.path.join(os.path.dirname(__file__), "..", "tests", "data", "canon_eos_5d_mark_ii_rgb_sensitivities.csv")).values()
    )
    canon_ch, d55_ch = ch.Spectrum.from_colour(canon), ch.illuminant("D55")
    pair("matrix_idt (RAW to ACES v1), 190 patches", lambda: ch.matrix_idt(canon_ch, d55_ch)[0],
         lambda: colour.matrix_idt(canon, colour.SDS_ILLUMINANTS["D55"])[0], atol=1e-6, note="chromata converges; colour's BFGS stops 2e-7 away")
    from colour.characterisation import aces_it
    for factory, tol in (("optimisation_factory_Jzazbz", 1e-6), ("optimisation_factory_Oklab_15", 1e-5)):
        pair(f"matrix_idt {factory[21:]}, 190 patches", lambda f=factory: ch.matrix_idt(canon_ch, d55_ch, optimisation_factory=getattr(ch, f))[0],
             lambda f=factory: colour.matrix_idt(canon, colour.SDS_ILLUMINANTS["D55"], optimisation_factory=getattr(aces_it, f))[0], atol=tol,
             note="chromata's objective the lower")


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--markdown", action="store_true")
    args = parser.parse_args()
    parser_only = os.environ.get("CHROMATA_BENCH", "")
    if parser_only in ("", "xyz"):
        bench_sd_to_XYZ()
    if parser_only in ("", "cct"):
        bench_cct()
    if parser_only in ("", "rgb"):
        bench_rgb()
    if parser_only in ("", "images"):
        bench_images()
    if parser_only in ("", "upsampling"):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            bench_upsampling()
    if parser_only in ("", "raw"):
        bench_raw()
    if parser_only in ("", "kernels"):
        bench_kernels()
    if parser_only in ("", "models"):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            bench_models()
    if parser_only in ("", "quality"):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            bench_quality()
    header = f"chromata {ch.__version__}, colour-science {colour.__version__}, numpy {np.__version__}, " \
             f"{os.cpu_count()} cores, {platform.processor() or platform.machine()}"
    if args.markdown:
        print(header + "\n")
        print("| workload | peer | chromata | peer | peer / chromata | note |")
        print("|---|---|---:|---:|---:|---|")
        for w, p, a, b, note in ROWS:
            print(f"| {w} | {p} | {duration(a)} | {duration(b)} | {b / a:.1f}× | {note} |")
        if ACCURACY:
            print("\nAccuracy against the truth points (10⁵, 1500–25000 K, |Duv| ≤ 0.02):\n")
            print("| method | max abs(ΔT) K | max abs(ΔDuv) |")
            print("|---|---:|---:|")
            for name, dt, dd in ACCURACY:
                print(f"| {name} | {dt:.3g} | {dd:.3g} |")
        if UPSAMPLING:
            print("\nSpectrum from colour: round trip on the sRGB 33³ grid (ΔE2000), and evaluation cost:\n")
            print("| method | RMS ΔE2000 | max ΔE2000 | min value |")
            print("|---|---:|---:|---:|")
            for name, a, b, m in UPSAMPLING:
                print(f"| {name} | {a:.3g} | {b:.3g} | {m:.3g} |")
        if MEMORY:
            print("\nMemory (tracemalloc peak of numpy allocations during one call):\n")
            print("| what | MiB |")
            print("|---|---:|")
            for name, mib in MEMORY:
                print(f"| {name} | {mib:.0f} |")
    else:
        print(header)
        for w, p, a, b, note in ROWS:
            print(f"{w:<62} chromata {duration(a):>11}   {p}: {duration(b):>11}   ratio {b / a:7.1f}×  {note}")
        for name, dt, dd in ACCURACY:
            print(f"  accuracy {name:<50} max|ΔT| {dt:.3g}  max|ΔDuv| {dd:.3g}")
        for name, mib in MEMORY:
            print(f"  memory {name:<50} {mib:8.0f} MiB")
        for name, a, b, m in UPSAMPLING:
            print(f"  upsampling {name:<50} {a:.3g} {b:.3g} {m:.3g}")


if __name__ == "__main__":
    main()
