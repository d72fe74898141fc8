"""Every command's --help ends with examples; every example is a valid command line, and those
that need no input file run and succeed."""

import argparse
import shlex

import pytest

from chromata.cli import _EXAMPLES, build_parser, main


def _parsers(parser, name="chromata"):
    yield name, parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for child_name, child in action.choices.items():
                yield from _parsers(child, f"{name} {child_name}")


def test_every_help_has_examples():
    names = []
    for name, parser in _parsers(build_parser()):
        names.append(name)
        text = parser.format_help()
        assert "\nexamples:\n  chromata" in text, name
    assert len(names) >= 14 and set(_EXAMPLES) <= {n.removeprefix("chromata ") for n in names} | {"chromata"}


def _lines():
    return sorted({line.split("  #")[0].strip() for lines in _EXAMPLES.values() for line in lines if "<command>" not in line})


@pytest.mark.parametrize("line", _lines())
def test_every_example_is_a_valid_command_line(line):
    args = shlex.split(line)[1:]
    build_parser().parse_args(args)  # raises SystemExit(2) on an unknown option or a bad choice


FILE_FREE = ["whitepoint", "cct", "locus", "spectrum 0.8", "quality FL2", "quality LED-B3", "demo", "table build"]


@pytest.mark.parametrize("line", [l for l in _lines() if any(l.startswith(f"chromata {p}") for p in FILE_FREE) and ".csv" not in l.split("--csv")[0]])
def test_the_examples_that_need_no_file_run(line, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(shlex.split(line)[1:] + ["-q"]) == 0, line


@pytest.mark.parametrize(
    "args, expected",
    [
        # A mistyped command or subcommand: argparse's list of every choice gives way to the one meant.
        (["whitebalance", "x.tif"], "invalid choice: 'whitebalance'; did you mean \"white-balance\"? (see 'chromata --help')"),
        (["plot", "chromatisity"], "invalid choice: 'chromatisity'; did you mean \"chromaticity\"? (see 'chromata plot --help')"),
        # A mistyped option, reported by the command it was given to, with that command's option.
        (["cct", "0.3", "0.3", "--metod", "exact"], "unrecognized arguments: --metod exact; did you mean \"--method\"? (see 'chromata cct --help')"),
        (["cct", "0.3", "0.3", "--metod=exact"], "unrecognized arguments: --metod=exact; did you mean \"--method\"?"),
        (["white-balance", "a.tif", "-o", "b.tif", "--frm", "3200K"], "did you mean \"--from\"? (see 'chromata white-balance --help')"),
        # Named by what it takes: --from SOURCE.
        (["white-balance", "a.tif", "-o", "b.tif", "--source", "3200K"], "did you mean \"--from\"? (see 'chromata white-balance --help')"),
        # Nothing close (cct has no --force): no guess.
        (["cct", "0.3", "0.3", "--forse"], "unrecognized arguments: --forse (see 'chromata cct --help')"),
        # Half a name: the method and observer names it starts or ends.
        (["cct", "0.44", "0.40", "--method", "ohno"], 'unknown CCT method "ohno"; did you mean "Ohno 2013"?'),
        (["whitepoint", "D50", "--observer", "10"], 'did you mean "CIE 1964 10" or "CIE 2015 10"?'),
    ],
)
def test_typos_get_one_line_with_the_closest_name(args, expected, capsys):
    try:
        code = main(args)  # a name refused by the command itself: its exit code
    except SystemExit as stop:  # refused by the parser
        code = stop.code
    err = capsys.readouterr().err
    assert code == 2 and expected in err and err.count("\n") == 1, err


def test_a_warning_is_printed_once_per_run(tmp_path, capsys):
    # A spectrum on 400-700 nm warns about CIE 224's 380-780 nm from Rf and again from TM-30:
    # one line. Written the way a spreadsheet in a decimal-comma locale exports it.
    wl = range(400, 701, 5)
    rows = [f"{w};{str(round(0.2 + (w - 400) / 300, 4)).replace('.', ',')}" for w in wl]
    (tmp_path / "lamp.csv").write_text("nm;W\n" + "\n".join(rows) + "\n")
    assert main(["quality", str(tmp_path / "lamp.csv")]) == 0
    err = capsys.readouterr().err
    assert err.count("not CIE 224's 380–780 nm") == 1, err
