"""Plots (headless, Agg) and Dask integration (a LocalCluster on 127.0.0.1)."""

import os

import numpy as np
import pytest

import chromata as c


def _visible_texts(fig):
    from matplotlib.text import Text

    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    out = []
    for t in fig.findobj(Text):
        if t.get_visible() and t.get_text().strip():
            out.append((t.get_text(), t.get_window_extent(renderer)))
    return out


def _assert_no_overlap(fig, what):
    texts = _visible_texts(fig)
    for i, (a, ba) in enumerate(texts):
        for b, bb in texts[i + 1 :]:
            overlap = min(ba.x1, bb.x1) - max(ba.x0, bb.x0), min(ba.y1, bb.y1) - max(ba.y0, bb.y0)
            assert not (overlap[0] > 0.5 and overlap[1] > 0.5), f"{what}: labels {a!r} and {b!r} overlap"
    return [t for t, _ in texts]


def _every_plot(plotting):
    """Each public plot function, alone and layered, in every diagram."""
    img = np.random.default_rng(0).integers(0, 256, (20, 20, 3)).astype(np.uint8)
    for diagram in plotting.DIAGRAMS:
        fig, axes = plotting.plot_chromaticity_diagram(diagram)
        assert plotting.plot_planckian_locus(diagram, axes=axes) == (fig, axes)
        assert plotting.plot_white_points(("A", "D50", "D55", "D65", "E"), diagram, axes=axes) == (fig, axes)
        assert plotting.plot_gamuts(("sRGB", "Rec.2020"), diagram, axes=axes) == (fig, axes)
        assert plotting.plot_image_chromaticities(img, diagram=diagram, axes=axes) == (fig, axes)
        fig.tight_layout()
        yield f"{diagram} layered", fig, axes
        for name, call in (
            ("planckian", lambda: plotting.plot_planckian_locus(diagram)),
            ("white points", lambda: plotting.plot_white_points(diagram=diagram)),
            ("gamuts", lambda: plotting.plot_gamuts(diagram=diagram)),
            ("image", lambda: plotting.plot_image_chromaticities(img, diagram=diagram)),
        ):
            fig, axes = call()
            yield f"{diagram} {name}", fig, axes
    yield "spectrum", *plotting.plot_spectrum(c.illuminant("D65"))
    yield "spectra", *plotting.plot_spectrum(c.Spectrum(np.arange(380.0, 781.0, 5.0), np.stack([c.illuminant(n).interpolate(np.arange(380.0, 781.0, 5.0)).values for n in ("A", "D65", "FL2")]), labels=["A", "D65", "FL2"]))
    yield "tm30", *plotting.plot_tm30(c.illuminant("FL2"))
    fig, axes = plotting.plot_tm30_report(c.illuminant("FL2"), "FL2")
    yield "tm30 report", fig, axes[0]


def test_plots_follow_colour_conventions_and_labels_never_overlap(tmp_path):
    """colour-science's conventions: `axes=`, a (Figure, Axes) return, pyplot figures (so that
    plt.show() and notebooks display them); and no two text labels' boxes overlap, headless."""
    pytest.importorskip("matplotlib")
    import matplotlib.pyplot as plt
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from chromata import plotting

    before = set(plt.get_fignums())
    for what, fig, axes in _every_plot(plotting):
        assert isinstance(fig, Figure) and isinstance(axes, Axes) and axes.figure is fig, what
        assert plt.fignum_exists(fig.number), f"{what}: not a pyplot figure"
        texts = _assert_no_overlap(fig, what)
        if what == "CIE 1931 layered":
            assert sum(t.isdigit() for t in texts) >= 10, texts  # wavelength labels placed
            assert sum(t.endswith(" K") for t in texts) >= 5, texts  # temperature labels placed
            assert {"A", "D50", "D65", "E"} <= set(texts), texts
        plotting.close(fig)
    assert set(plt.get_fignums()) == before  # every figure made here was closed


def test_plots_clip_isotherms_and_honour_the_observer():
    pytest.importorskip("matplotlib")
    from matplotlib.path import Path

    from chromata import plotting

    for observer in ("CIE 1931 2", "CIE 1964 10"):
        fig, axes = plotting.plot_chromaticity_diagram("CIE 1931", observer)
        plotting.plot_planckian_locus("CIE 1931", axes, temperatures=(1000, 1500, 2000, 4000))
        plotting.plot_white_points(("D65",), "CIE 1931", axes)
        locus = c.XYZ_to_xy(c.observer(observer).interpolate(np.arange(380.0, 701.0)).values.T)
        inside = Path(np.vstack([locus, locus[:1]]))
        lines = axes.get_lines()
        planck = next(line for line in lines if line.get_label() == "Planckian locus")
        xy = planck.get_xydata()
        ok = np.isfinite(xy).all(-1)
        # The locus drawn is that observer's (CIE 015 Planckian xy differ by ~0.006 between 2° and 10°).
        expected = c.CCT_to_xy(np.geomspace(1000, 100000, 400), observer=observer)
        np.testing.assert_allclose(xy[ok], expected[ok], atol=1e-12)
        for line in lines[2:]:  # every isotherm and Duv band lies within the spectral locus
            pts = line.get_xydata()
            pts = pts[np.isfinite(pts).all(-1)]
            assert inside.contains_points(pts, radius=1e-9).all() or len(pts) <= 2
        wp = [line.get_xydata()[0] for line in lines if line.get_marker() == "o"][0]
        np.testing.assert_allclose(wp, c.white_point("D65", observer), atol=1e-12)
        plotting.close(fig)
    # The 1500 K isotherm reaches past the 2° locus at +0.05 Duv; it is cut there.
    fig, axes = plotting.plot_planckian_locus("CIE 1931", temperatures=(1500,), duv_bands=())
    seg = axes.get_lines()[-1].get_xydata()
    full = c.CCT_to_xy(np.stack([np.full(41, 1500.0), np.linspace(-0.05, 0.05, 41)], -1))
    assert len(seg) < len(full)
    plotting.close(fig)


def test_plots_render_headless(tmp_path):
    pytest.importorskip("matplotlib")
    from chromata import plotting

    fig, axes = plotting.plot_chromaticity_diagram("CIE 1976 UCS")
    out = tmp_path / "d.png"
    plotting.save(fig, out)
    arr, info = c.read_image(out)
    assert info["format"] == "PNG" and arr.shape[0] > 100
    fig, axes = plotting.plot_spectrum(c.illuminant("D65"))
    assert axes.get_ylabel() and "nm" in axes.get_xlabel()
    # The curve is dark (visible on white), over a fill of the spectral colours.
    line = axes.get_lines()[0]
    assert sum(__import__("matplotlib").colors.to_rgb(line.get_color())) < 0.5
    assert axes.images and axes.images[0].get_clip_path() is not None
    plotting.save(fig, tmp_path / "s.svg")
    assert (tmp_path / "s.svg").read_text().lstrip().startswith("<?xml")
    with pytest.raises(FileExistsError):
        plotting.save(fig, tmp_path / "s.svg")
    with pytest.raises(ValueError, match='did you mean "CIE 1960 UCS"'):
        plotting.plot_chromaticity_diagram("CIE 1960 UC")
    # Jupyter niceties: the PNG repr leaves no pyplot figure open (it would be shown twice).
    import matplotlib.pyplot as plt

    plt.close("all")
    png = c.illuminant("A")._repr_png_()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and plt.get_fignums() == []
    assert "background:rgb(255,0,0)" in plotting.swatch([1.0, 0.0, 0.0])._repr_html_()


def test_plot_command(tmp_path):
    pytest.importorskip("matplotlib")
    from chromata.cli import main

    out = tmp_path / "d.png"
    assert main(["plot", "chromaticity", "--planckian", "--gamut", "sRGB", "--white", "D65", "-o", str(out)]) == 0
    assert out.exists()
    assert main(["plot", "spectrum", "FL2", "-o", str(tmp_path / "s.png")]) == 0
    assert main(["plot", "chromaticity", "-o", str(out)]) == 2  # exists


def test_thread_count_is_settable():
    before = c.get_num_threads()
    try:
        c.set_num_threads(1)
        assert c.get_num_threads() == 1
        img = np.random.default_rng(1).uniform(0, 1, (300, 400, 3)).astype(np.float32)
        one = c.RGB_to_RGB(img, "sRGB", "Rec.2020", decode=True, encode=True)
        c.set_num_threads(2)
        np.testing.assert_array_equal(c.RGB_to_RGB(img, "sRGB", "Rec.2020", decode=True, encode=True), one)
    finally:
        c.set_num_threads(before)


def test_dask_arrays_equal_in_process():
    da = pytest.importorskip("dask.array")
    from chromata import dask as cd

    img = np.random.default_rng(2).uniform(0, 1, (64, 48, 3)).astype(np.float32)
    arr = da.from_array(img, chunks=(16, 16, 1))
    t = c.Transform("sRGB", "Display P3", decode=True, encode=True)
    np.testing.assert_array_equal(cd.apply_transform(arr, t).compute(), t(img))
    img16 = (img * 65535).astype(np.uint16)
    out = cd.white_balance(da.from_array(img16, chunks=(16, 48, 3)), "A", dither=False).compute()
    np.testing.assert_array_equal(out, c.white_balance(img16, "A", dither=False))
    with pytest.raises(TypeError, match="whole image"):
        cd.white_balance(arr, "A", patch=(0, 0, 4, 4))


def test_dask_distributed_file_batch(tmp_path):
    distributed = pytest.importorskip("distributed")
    from chromata import dask as cd

    rng = np.random.default_rng(3)
    paths = []
    for k in range(4):
        p = tmp_path / f"img{k}.png"
        c.write_image(p, rng.integers(0, 65536, (24, 32, 3)).astype(np.uint16))
        paths.append(str(p))
    (tmp_path / "broken.png").write_bytes(b"nope")
    paths.append(str(tmp_path / "broken.png"))
    out = tmp_path / "new" / "out"  # created by white_balance_files
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, host="127.0.0.1", dashboard_address=None, processes=True) as cluster:
        with distributed.Client(cluster):
            reports = cd.white_balance_files(paths, out, "A", cat="Bradford").compute()
    by_name = {os.path.basename(r["input"]): r for r in reports}
    assert not by_name["broken.png"]["ok"] and all(by_name[f"img{k}.png"]["ok"] for k in range(4))
    for k in range(4):
        got, _ = c.read_image(out / f"img{k}.png")
        src, _ = c.read_image(tmp_path / f"img{k}.png")
        np.testing.assert_array_equal(got, c.white_balance(src, "A", cat="Bradford"))
    # A second run does not replace the outputs.
    again = cd.white_balance_files(paths[:1], out, "A").compute(scheduler="sync")
    assert not again[0]["ok"] and "exists" in again[0]["error"]
    # One record format with the CLI's JSON report: the same keys and values for the same file.
    import json

    from chromata.cli import main

    assert main(["white-balance", paths[0], "-o", str(tmp_path / "cli.png"), "--from", "A", "--cat", "Bradford", "--json", str(tmp_path / "r.json"), "-q"]) == 0
    cli = json.loads((tmp_path / "r.json").read_text())["files"][0]
    dask_record = dict(by_name["img0.png"])
    assert set(cli) == set(dask_record)
    for key in set(cli) - {"output"}:
        assert cli[key] == json.loads(json.dumps(dask_record[key])), key
    with pytest.raises(ValueError, match='did you mean "Bradford"'):
        cd.white_balance_files(paths, out, "A", cat="Bradfrod")
