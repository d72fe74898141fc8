"""The documentation: the site (guides and an API reference generated from the docstrings)
builds without a warning, every public function and class of the package has an example, and
every example in the package runs as a doctest."""

import doctest
import importlib
import inspect
import pathlib
import shutil
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
MODULES = ["spectral", "colorimetry", "temperature", "rgb", "adaptation", "upsampling", "image", "camera", "raw", "quality", "plotting", "dask", "demo"]


def test_the_site_builds_without_warnings(tmp_path):
    pytest.importorskip("mkdocstrings")
    r = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "-d", str(tmp_path / "site")], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "WARNING" not in r.stderr, r.stderr
    reference = (tmp_path / "site" / "api" / "colorimetry" / "index.html").read_text()
    assert 'id="chromata.colorimetry.sd_to_XYZ"' in reference and "CIE 015:2018" in reference
    # Every page of the API reference is in the site, one per domain module.
    for module in MODULES:
        assert (tmp_path / "site" / "api" / module / "index.html").exists(), module


def _public(module):
    mod = importlib.import_module(f"chromata.{module}")
    for name in getattr(mod, "__all__", []):
        obj = getattr(mod, name)
        if callable(obj) and getattr(obj, "__module__", "").startswith("chromata"):
            yield f"chromata.{module}.{name}", obj


def test_every_public_function_and_class_has_an_example():
    def has_examples(obj):
        doc = inspect.getdoc(obj) or ""
        return "\nExamples\n--------\n" in doc and ">>>" in doc.split("\nExamples\n--------\n", 1)[1]

    missing = [name for module in MODULES for name, obj in _public(module) if not has_examples(obj)]
    assert missing == []


def test_every_example_runs(monkeypatch, tmp_path, capsys):
    pytest.importorskip("matplotlib")
    import matplotlib

    matplotlib.use("Agg")
    monkeypatch.chdir(tmp_path)
    finder = doctest.DocTestFinder()
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    import matplotlib.pyplot as plt

    examples = 0
    try:
        for module in MODULES:
            mod = importlib.import_module(f"chromata.{module}")
            for test in finder.find(mod, globs={}):
                examples += len(test.examples)
                runner.run(test)
    finally:
        plt.close("all")  # the examples' figures
        shutil.rmtree(tmp_path, ignore_errors=True)
    result = runner.summarize(verbose=False)
    out = capsys.readouterr().out
    assert result.failed == 0, out
    assert examples >= 330, examples  # 350 when written; a drop means examples were lost
