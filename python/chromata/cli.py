"""The `chromata` command line.

    chromata whitepoint D65                 # a CIE illuminant by name
    chromata whitepoint lamp.csv            # a spectrum from a CSV file
    chromata whitepoint --blackbody 3200    # Planck's law at 3200 K
    chromata whitepoint --daylight 5000     # CIE daylight at 5000 K
    chromata whitepoint D65 --observer "CIE 1964 10" --json
    chromata cct 0.3127 0.3290              # xy → CCT, Duv, DNG temperature/tint
    chromata cct --uv 0.1978 0.3122         # from CIE 1960 uv
    chromata cct --XYZ 95.047 100 108.883   # from XYZ
    chromata cct FL2                        # an illuminant name or a spectrum CSV file
    chromata cct 0.3127 0.3290 --method "Robertson 1968" --json
    chromata locus 2856 [--duv 0.003]       # the Planckian locus point (and offset) at 2856 K
    chromata spectrum 0.8 0.2 0.1 --space sRGB [--method ...] [--kind emission] [--csv out.csv]
    chromata table build --space Rec.2020 -o table.bin [--resolution 64]
    chromata quality FL2 [--plot report.png] [--json]   # CRI, CIE 2017 Rf, TM-30 Rg and hue bins
    chromata raw-info photo.dng [--json]    # the DNG camera profile and the as-shot white
    chromata develop IN... -o OUT [--white as-shot|auto|5200K/+10|x,y] [--patch X,Y,W,H] [--space S]
    chromata demo [-o chromata-demo.png]    # ColorChecker under A adapted to D65 by every CAT
    chromata white-balance IN... -o OUT_OR_DIR --from A [--to D65] [--cat CAT16] [--auto gray-world]
                           [--patch X,Y,W,H] [--space sRGB] [-j N] [--force] [--json report.json]

Errors print one line on stderr and exit with status 2; no traceback.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import pathlib
import re
import sys
import threading
import warnings
from typing import Any, NoReturn, Sequence

import numpy as np

from . import _core
from . import colorimetry as cm
from . import temperature as tm
from ._util import ChromataWarning, suggestion, write_atomic
from .rgb import color_space
from .spectral import Spectrum

__all__ = ["main"]


class CliError(Exception):
    """A problem with the user's input, reported as one line."""


class _Parser(argparse.ArgumentParser):
    """argparse with usage errors on one line (exit 2), the closest name for a mistyped command,
    choice or option, and a pointer to --help."""

    def error(self, message: str) -> NoReturn:
        choice = re.match(r"(.*invalid choice: '(.*?)') \(choose from (.*)\)$", message)
        if choice:
            # argparse lists every choice; keep the line short when one of them was meant.
            hint = suggestion(choice[2], re.findall(r"'([^']*)'", choice[3]))
            message = choice[1] + hint if hint else message
        print(f"chromata: error: {message} (see '{self.prog} --help')", file=sys.stderr)
        raise SystemExit(2)

    def parse_args(self, args: Sequence[str] | None = None, namespace: Any = None) -> Any:  # type: ignore[override]
        parsed, extras = self.parse_known_args(args, namespace)
        if extras:
            # Reported by the (sub)command that was chosen, with the closest of its options.
            command = self._chosen(parsed)
            options = [o for a in command._actions for o in a.option_strings if o.startswith("--")]
            # An option named by what it takes (`--source` for `--from SOURCE`) points to it.
            by_meaning = {
                f"--{str(word).lower().replace('_', '-')}": next(o for o in a.option_strings if o.startswith("--"))
                for a in command._actions
                if any(o.startswith("--") for o in a.option_strings)
                for word in (a.dest, a.metavar)
                if isinstance(word, str)
            }

            def hint(x: str) -> str:
                name = x.split("=", 1)[0]
                meant = by_meaning.get(name.lower())
                return f'; did you mean "{meant}"?' if meant and meant != name else suggestion(name, options)

            hints = [hint(x) for x in extras if x.startswith("-")]
            command.error(f"unrecognized arguments: {' '.join(extras)}" + next((h for h in hints if h), ""))
        return parsed

    def _chosen(self, parsed: argparse.Namespace) -> argparse.ArgumentParser:
        """The deepest parser of the subcommands named in `parsed`."""
        parser: argparse.ArgumentParser = self
        while True:
            subs = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
            name = getattr(parsed, subs[0].dest, None) if subs else None
            if name is None or name not in subs[0].choices:
                return parser
            parser = subs[0].choices[name]


class _Warnings(threading.local):
    """Where a ChromataWarning goes: the file being processed on this thread (a batch reports
    them per file), else stderr."""

    records: list[str] | None = None


_WARNINGS = _Warnings()
_OPTIONS = {"quiet": False, "strict": False}
_PRINTED: set[str] = set()


def _show_warning(message: Any, category: type[Warning], filename: str, lineno: int, file: Any = None, line: Any = None) -> None:
    if not issubclass(category, ChromataWarning):
        return
    text = str(message)
    if _OPTIONS["strict"]:
        raise CliError(f"{text} (a warning; --strict makes warnings errors)")
    if _WARNINGS.records is not None:
        if text not in _WARNINGS.records:
            _WARNINGS.records.append(text)
    elif not _OPTIONS["quiet"] and text not in _PRINTED:
        # Once per run: one cause can warn from several steps (a spectrum's span, for CIE 224
        # and for TM-30).
        _PRINTED.add(text)
        print(f"chromata: warning: {text}", file=sys.stderr)


def _progress_bar(total: int, desc: str, unit: str) -> Any:
    """A tqdm progress bar on stderr, redrawn on a terminal; None with --quiet, and drawing
    nothing when stderr is not a terminal (tqdm's disable=None)."""
    if _OPTIONS["quiet"]:
        return None
    from tqdm import tqdm  # type: ignore[import-untyped]  # tqdm ships no type information

    return tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, disable=None, leave=False, dynamic_ncols=True)


class _ChainProgress:
    """`progress(done, total)` for a table build (called from several threads) onto a bar."""

    def __init__(self, desc: str) -> None:
        self.desc, self.bar, self.lock = desc, None, threading.Lock()

    def __call__(self, done: int, total: int) -> None:
        with self.lock:
            if self.bar is None:
                self.bar = _progress_bar(total, self.desc, "chain")
            if self.bar is not None and done > self.bar.n:
                self.bar.update(done - self.bar.n)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def _first_build_progress(space: str, resolution: int, path: Any) -> Any:
    if _OPTIONS["quiet"]:
        return None
    print(f"chromata: building the {resolution}³ Jakob 2019 table for {space} (first use; cached in {path})", file=sys.stderr)
    return _ChainProgress(f"Jakob 2019 table ({space})")


def _without_path(message: str, path: Any) -> str:
    """The core's messages start with the path; the CLI shows it once."""
    prefix = f"{path}: "
    return message[len(prefix):] if message.startswith(prefix) else message




def _write_report(destination: str, report: Any, force: bool) -> None:
    """A JSON report to stdout ("-") or a file, written atomically (a unique temporary in the
    same folder, fsynced, renamed; never over an existing file without --force)."""
    text = json.dumps(report, indent=2) + "\n"
    if destination == "-":
        sys.stdout.write(text)
        return
    try:
        write_atomic(destination, lambda f: f.write(text.encode()), force)
    except FileExistsError:
        raise CliError(f"{destination}: exists; pass --force to replace it") from None


def _check_report_path(destination: str | None, force: bool) -> None:
    """Refuses an unusable --json PATH before any work is done."""
    if destination is None or destination == "-":
        return
    if os.path.isdir(destination):
        raise CliError(f"--json {destination}: is a folder; give a file name (or - for standard output)")
    folder = os.path.dirname(os.path.abspath(destination))
    if not os.path.isdir(folder):
        raise CliError(f"--json {destination}: the folder {folder} does not exist")
    if not os.access(folder, os.W_OK):
        raise CliError(f"--json {destination}: the folder {folder} is not writable")
    if os.path.lexists(destination) and not force:
        raise CliError(f"--json {destination}: exists; pass --force to replace it")


def _is_spectrum_file(source: str) -> bool:
    """Whether a light's name is a spectrum file rather than an illuminant's name."""
    return os.path.exists(source) or source.lower().endswith((".csv", ".txt", ".tsv"))


def _light(args: argparse.Namespace) -> tuple[str, Spectrum]:
    chosen = [a for a in (args.source, args.blackbody, args.daylight) if a is not None]
    if len(chosen) != 1:
        raise CliError("give exactly one light: an illuminant name, a CSV file, --blackbody T or --daylight T")
    if args.blackbody is not None:
        if not args.blackbody > 0:
            raise CliError(f"--blackbody needs a temperature > 0 K, got {args.blackbody}")
        return f"blackbody {args.blackbody:g} K", cm.blackbody(args.blackbody)
    if args.daylight is not None:
        if not 4000 <= args.daylight <= 25000:
            raise CliError(f"--daylight is defined for 4000–25000 K, got {args.daylight:g}")
        return f"CIE daylight {args.daylight:g} K", cm.daylight(args.daylight)
    source = args.source
    if _is_spectrum_file(source):
        sd = Spectrum.read_csv(source)
        if sd.shape != ():
            raise CliError(f"{source}: has {sd.shape[0]} value columns; a white point needs one spectrum")
        return source, sd
    try:
        return source, cm.illuminant(source)
    except ValueError as not_illuminant:
        # A measured lamp (NIST, RIT) by its name; otherwise the illuminant's error, or the
        # closest lamps when no illuminant is close.
        try:
            return source, cm.light_source(source)
        except ValueError:
            lamps = _core.suggest_names(source, list(cm.LIGHT_SOURCES))
            if lamps and not _core.suggest_names(source, list(cm.ILLUMINANTS)):
                raise CliError(
                    f'unknown light "{source}": did you mean the measured lamp '
                    + " or ".join(f'"{n}"' for n in lamps)
                    + "? (illuminants: chromata.ILLUMINANTS; lamps: chromata.LIGHT_SOURCES)"
                ) from None
            raise CliError(str(not_illuminant)) from None


def _whitepoint(args: argparse.Namespace) -> dict[str, Any]:
    absolute = args.blackbody is not None or (args.source is not None and _is_spectrum_file(args.source))
    if args.luminance and not absolute:
        raise CliError(
            "--luminance needs absolute values: a spectrum CSV in W·sr⁻¹·m⁻²·nm⁻¹ or --blackbody T "
            "(tabulated illuminants and --daylight are relative)"
        )
    label, sd = _light(args)
    XYZ = cm.sd_to_XYZ(sd, args.observer)
    if not np.all(np.isfinite(XYZ)) or XYZ[1] <= 0:
        raise CliError(f"{label}: the spectrum has no finite positive luminance")
    XYZ = XYZ / XYZ[1]
    result: dict[str, Any] = {
        "light": label,
        "observer": args.observer,
        "XYZ": XYZ.tolist(),
        "xy": cm.XYZ_to_xy(XYZ).tolist(),
        "uv": cm.XYZ_to_uv(XYZ).tolist(),
        "u'v'": cm.XYZ_to_upvp(XYZ).tolist(),
    }
    if args.luminance:
        # CIE 015:2018 §7.1 with k = K_m and the CIE 1931 ȳ, which is the photopic V(λ),
        # whatever observer the chromaticities use.
        value = float(cm.sd_to_XYZ(sd, "CIE 1931 2", scale="absolute")[1])
        result["luminance"] = {
            "value": value,
            "unit": "cd/m² (lx when the spectrum is an irradiance in W·m⁻²·nm⁻¹)",
            "K_m": cm.K_M,
            "V": "CIE 1931 2° ȳ, summed 1 nm over 360–830 nm",
        }
    return result


def _print_table(result: dict[str, Any]) -> None:
    print(f"{result['light']}  ({result['observer']}, summed 1 nm over 360–830 nm)")
    for key in ("XYZ", "xy", "uv", "u'v'"):
        print(f"  {key:<4} " + "  ".join(f"{v:.6f}" for v in result[key]))
    if "luminance" in result:
        print(f"  L    {result['luminance']['value']:.6g} {result['luminance']['unit']}")


def _floats(values: Sequence[str], count: int, what: str) -> list[float]:
    if len(values) != count:
        raise CliError(f"{what} needs {count} numbers, got {len(values)}: {' '.join(values)}")
    try:
        return [float(v) for v in values]
    except ValueError:
        raise CliError(f"{what} needs numbers, got: {' '.join(values)}") from None


def _cct(args: argparse.Namespace) -> dict[str, Any]:
    values: list[str] = args.values
    if args.uv:
        uv = np.array(_floats(values, 2, "--uv"))
        label = f"uv {uv[0]:g} {uv[1]:g}"
    elif args.XYZ:
        XYZ = np.array(_floats(values, 3, "--XYZ"))
        uv = cm.XYZ_to_uv(XYZ)
        label = f"XYZ {' '.join(f'{v:g}' for v in XYZ)}"
    elif len(values) == 1:
        args.source, args.blackbody, args.daylight = values[0], None, None
        label, sd = _light(args)
        uv = cm.XYZ_to_uv(cm.sd_to_XYZ(sd, args.observer))
    else:
        xy = np.array(_floats(values, 2, "an xy chromaticity"))
        uv = cm.xy_to_uv(xy)
        label = f"xy {xy[0]:g} {xy[1]:g}"
    if not np.all(np.isfinite(uv)) or not bool(cm._inside_spectral_locus(cm.uv_to_xy(uv))):
        raise CliError(f"{label}: not a valid chromaticity (a light's lies inside the spectral locus)")
    T, duv = tm.uv_to_CCT(uv, args.method, args.observer)
    if not np.isfinite(T):
        raise CliError(f"{label}: no CCT (the nearest point of the locus is out of the method's range)")
    xy = cm.uv_to_xy(uv)
    temp, tint = tm.xy_to_temperature_tint(xy)
    return {
        "input": label,
        "method": args.method,
        "observer": args.observer,
        "xy": xy.tolist(),
        "uv": uv.tolist(),
        "CCT": float(T),
        "Duv": float(duv),
        "dng_temperature": float(temp),
        "dng_tint": float(tint),
    }


def _print_cct(r: dict[str, Any]) -> None:
    print(f"{r['input']}  ({r['method']}, {r['observer']})")
    print(f"  xy   {r['xy'][0]:.6f}  {r['xy'][1]:.6f}")
    print(f"  uv   {r['uv'][0]:.6f}  {r['uv'][1]:.6f}")
    print(f"  CCT  {r['CCT']:.2f} K")
    print(f"  Duv  {r['Duv']:+.6f}")
    print(f"  DNG  temperature {r['dng_temperature']:.0f} K, tint {r['dng_tint']:+.1f}")


def _locus(args: argparse.Namespace) -> dict[str, Any]:
    if not 1000 <= args.T <= 1e6:
        raise CliError(f"the temperature must be a positive number of kelvin in 1000–1000000 (the exact locus's range), got {args.T:g}")
    if not abs(args.duv) <= 0.05:
        raise CliError(f"--duv must be within ±0.05 (CIE 015: no CCT beyond), got {args.duv:g}")
    uv, normal = tm.planckian_locus(args.T, args.observer, normal=True)
    point = tm.CCT_to_uv([args.T, args.duv], observer=args.observer) if args.duv else uv
    return {
        "T": args.T,
        "Duv": args.duv,
        "observer": args.observer,
        "uv": point.tolist(),
        "xy": cm.uv_to_xy(point).tolist(),
        "u'v'": cm.xy_to_upvp(cm.uv_to_xy(point)).tolist(),
        "locus_uv": uv.tolist(),
        "normal": normal.tolist(),
    }


def _print_locus(r: dict[str, Any]) -> None:
    print(f"Planckian locus at {r['T']:g} K, Duv {r['Duv']:+g}  ({r['observer']}, 1 nm over 360–830 nm)")
    for key in ("uv", "xy", "u'v'", "normal"):
        print(f"  {key:<6} {r[key][0]:.6f}  {r[key][1]:.6f}")


def _spectrum(args: argparse.Namespace) -> dict[str, Any]:
    from . import upsampling as up

    rgb = np.array(_floats(args.rgb, 3, "an RGB colour"))
    if not np.all(np.isfinite(rgb)):
        raise CliError(f"an RGB colour needs finite numbers, got {' '.join(args.rgb)}")
    cs = color_space(args.space)
    if args.encoded:
        rgb = cs.decode(rgb)
    sd, err = up.RGB_to_sd(rgb, cs, args.method, args.kind, exact=args.exact, return_error=True)
    back = up.sd_to_RGB(sd, cs, args.kind)
    reachable = bool(up.is_reflectance_reachable(rgb, cs)) if args.kind.lower() == "reflectance" else None
    if args.csv:
        if os.path.lexists(args.csv) and not args.force:
            raise CliError(f"{args.csv}: exists; pass --force to replace it")
        sd.write_csv(args.csv, overwrite=args.force)
    return {
        "rgb_linear": rgb.tolist(),
        "space": cs.name,
        "method": args.method,
        "kind": args.kind,
        "wavelengths": sd.wavelengths.tolist(),
        "values": sd.values.tolist(),
        "round_trip_rgb": back.tolist(),
        "delta_E_2000": float(err),
        "reflectance_reachable": reachable,
        "csv": args.csv,
    }


def _print_spectrum(r: dict[str, Any]) -> None:
    print(f"{r['kind']} for linear RGB {r['rgb_linear']} in {r['space']} ({r['method']})")
    for w, v in zip(r["wavelengths"], r["values"]):
        if int(w) % 20 == 0:
            print(f"  {w:6.1f} nm  {v:.6f}")
    print(f"  round trip RGB {', '.join(f'{v:.6f}' for v in r['round_trip_rgb'])}   ΔE2000 {r['delta_E_2000']:.2e}")
    if r["reflectance_reachable"] is False:
        print(
            f"  not reachable as a reflectance: outside the object-colour solid of {r['space']}'s illuminant; "
            "shown is what the method reaches (ΔE2000 above)"
        )
    if r["csv"]:
        print(f"  written to {r['csv']}")


def _table(args: argparse.Namespace) -> dict[str, Any]:
    from . import upsampling as up

    if os.path.exists(args.output) and not args.force:
        raise CliError(f"{args.output}: exists; pass --force to replace it")
    if not 3 <= args.resolution <= 256:
        raise CliError(f"--resolution must be 3–256 nodes per axis (64 is the default), got {args.resolution}")
    color_space(args.space)
    import time

    t0 = time.perf_counter()
    progress = _ChainProgress(f"Jakob 2019 table ({args.space})")
    try:
        table = up.Jakob2019Table.build(args.space, args.resolution, progress)
    finally:
        progress.close()
    seconds = time.perf_counter() - t0
    table.save(args.output, overwrite=args.force)
    return {"space": table.color_space.name, "resolution": table.resolution, "output": args.output, "seconds": seconds}


def _print_table_build(r: dict[str, Any]) -> None:
    print(f"built a {r['resolution']}³ Jakob 2019 table for {r['space']} in {r['seconds']:.1f} s → {r['output']}")


def _demo(args: argparse.Namespace) -> dict[str, Any]:
    from .demo import run_demo

    _check_report_path(args.json, args.force)
    import importlib.util

    has_matplotlib = importlib.util.find_spec("matplotlib") is not None
    if args.output is None:
        args.output = "chromata-demo.png" if has_matplotlib else "chromata-demo.svg"
    if args.photo and args.output.lower().endswith(".svg"):
        raise CliError(f"{args.output}: the --photo figure is PNG or PDF; give -o photo.png")
    if not args.output.lower().endswith(".svg"):
        if not has_matplotlib:
            hint = "" if args.photo else "; or write SVG: -o chromata-demo.svg"
            raise CliError(f'{args.output}: PNG and PDF figures need matplotlib (pip install "chromata[plot]"){hint}')
    if os.path.lexists(args.output) and not args.force:
        raise CliError(f"{args.output}: exists; pass --force to replace it")
    return run_demo(args.output, overwrite=args.force, photo=args.photo)


def _print_demo(r: dict[str, Any]) -> None:
    print("ColorChecker (N. Ohta) under illuminant A, adapted to D65, against the chart under D65:")
    print(f"  {'transform':<22} {'mean ΔE2000':>12} {'max ΔE2000':>11}")
    for name, mean, mx in r["rows"]:
        print(f"  {name:<22} {mean:12.3f} {mx:11.3f}{'   ← lowest mean' if name == r['best'] else ''}")
    print(f"figure written to {r['output']}")


def _patch_option(text: str | None) -> list[int] | None:
    """--patch X,Y,W,H as four integers (W, H > 0), refused up front otherwise."""
    if not text:
        return None
    try:
        patch = [int(v) for v in text.split(",")]
    except ValueError:
        patch = []
    if len(patch) != 4 or patch[2] <= 0 or patch[3] <= 0 or patch[0] < 0 or patch[1] < 0:
        raise CliError(f"--patch needs X,Y,W,H (four integers, W and H > 0), got {text!r}")
    return patch


def _white_balance_files(args: argparse.Namespace) -> dict[str, Any]:
    from . import adaptation
    from . import image as images

    # Every option is checked once, before any file is touched (exit 2).
    if sum(x is not None for x in (args.source, args.auto, args.patch)) != 1:
        raise CliError("give exactly one of --from SPEC, --auto METHOD or --patch X,Y,W,H")
    if args.jobs < 1:
        raise CliError(f"-j/--jobs must be at least 1, got {args.jobs}")
    adaptation.matrix_chromatic_adaptation([0.3127, 0.329], [0.3127, 0.329], args.cat)
    if args.space is not None:
        color_space(args.space)
    if args.auto is not None:
        images._estimation_method(args.auto)  # refused up front, with a suggestion
    patch = _patch_option(args.patch)
    if args.source is not None:
        images.light_xy(args.source)
    target_xy = None if args.target is None else images.light_xy(args.target)
    if args.to_space is not None:
        color_space(args.to_space)
    _check_report_path(args.json, args.force)

    inputs = [pathlib.Path(p) for p in args.inputs]
    out, to_dir = _output_target(args.output, inputs)
    _check_output_extension(out, to_dir)
    settings = {
        "source": args.source, "auto": args.auto, "patch": patch, "target_xy": target_xy, "cat": args.cat, "space": args.space,
        "encoded": args.encoded, "highlights": args.highlights, "to_space": args.to_space, "force": args.force, "bit_depth": args.bit_depth,
    }
    work = _white_balance_work(settings)
    options = {
        "cat": args.cat,
        "target": args.target,
        "options": {"highlights": args.highlights, "space": args.space, "to_space": args.to_space, "encoded": args.encoded, "bit_depth": args.bit_depth},
    }
    return _run_batch(args, inputs, lambda p: out / p.name if to_dir else out, work, options)


def _check_output_extension(out: pathlib.Path, to_dir: bool) -> None:
    """Refuses, up front, an output file whose extension names no format chromata writes."""
    if not to_dir and out.suffix.lower() not in _DEVELOP_FORMATS:
        raise CliError(f"{out}: the output's extension decides its format: .tif, .png, .exr or .jpg")


def _output_target(output: str, inputs: list[pathlib.Path]) -> tuple[pathlib.Path, bool]:
    """Where a batch writes: (the output path, whether it is a folder), the folder made if
    needed; refused up front when it cannot be used."""
    out = pathlib.Path(output)
    to_dir = len(inputs) > 1 or out.is_dir() or output.endswith(os.sep)
    if to_dir:
        if out.exists() and not out.is_dir():
            raise CliError(f"{out}: several inputs need an output folder, and this is a file")
        if not out.exists() and out.suffix.lower() in _DEVELOP_FORMATS:
            # A folder called "result.tif" is a typo for one output file, not a wish.
            raise CliError(f"{out}: several inputs need an output folder, and this names an image file; give a folder (e.g. -o {out.with_suffix('')}{os.sep}) or one input")
        if not out.exists():
            try:
                out.mkdir(parents=True)
            except OSError as e:
                raise CliError(f"{out}: cannot create the output folder ({e.strerror})") from None
        if not os.access(out, os.W_OK):
            raise CliError(f"{out}: the output folder is not writable")
    else:
        folder = out.parent
        if not folder.is_dir():
            raise CliError(f"{out}: the output's folder {str(folder)!r} does not exist; make it first (mkdir -p {str(folder)!r})")
        if not os.access(folder, os.W_OK):
            raise CliError(f"{out}: the output's folder {str(folder)!r} is not writable")
    return out, to_dir


def _check_output_samples(dest: pathlib.Path, dtype: np.dtype[Any], bit_depth: int | None) -> None:
    """Refuses, before the work, an output format that cannot hold the samples the output would
    have (the input's, or `bit_depth`), naming the option or format that can."""
    ext = dest.suffix.lower()
    has = {"uint8": "8-bit integer", "uint16": "16-bit integer", "float16": "half-float", "float32": "32-bit float"}.get(dtype.name, dtype.name)
    integer = dtype.kind == "u"
    if ext in (".jpg", ".jpeg") and bit_depth != 8 and not (bit_depth is None and dtype == np.uint8):
        raise CliError(f"JPEG holds 8-bit samples and the output would have {has if bit_depth is None else f'{bit_depth}-bit'} samples; pass --bit-depth 8 (or write .png or .tif)")
    if ext == ".png" and (bit_depth == 32 or (bit_depth is None and not integer)):
        raise CliError(f"PNG holds 8- or 16-bit integer samples and the output would have {has if bit_depth is None else '32-bit float'} samples; pass --bit-depth 16 or 8 (or write .tif or .exr)")
    if ext == ".exr" and (bit_depth == 8 or integer):
        raise CliError(f"OpenEXR holds float samples and the output would have {has if bit_depth != 8 else '8-bit integer'} samples; write .tif or .png")


def _white_balance_work(settings: dict[str, Any]) -> Any:
    """The white balance of one file, filling its report record: shared by `chromata
    white-balance` and `chromata.dask.white_balance_files`, so both report alike. `settings`:
    source, auto, patch, target_xy, cat, space, encoded, highlights, to_space, force."""
    from . import image as images

    def work(path: pathlib.Path, dest: pathlib.Path, record: dict[str, Any]) -> None:
        image, info = images.read_image(path)
        _check_output_samples(dest, image.dtype, settings.get("bit_depth"))
        # Float data (EXR, float TIFF) is scene-linear unless told otherwise; integer data is
        # encoded. The space is the one the file identifies unless --space says otherwise.
        # A PNG's gAMA counts where no ICC profile or sRGB chunk overrides it (PNG 3rd edition
        # 11.3.2): gamma 1.0 is linear light; 1/2.2 (0.45455) is what the sRGB transfer
        # approximates; another value is a power law the space does not have, so it is told.
        file_gamma = info.get("gamma") if info.get("icc_profile") is None and info.get("srgb_intent") is None else None
        linear_png = file_gamma is not None and abs(file_gamma - 1.0) < 0.01
        encoded = settings["encoded"] if settings["encoded"] is not None else info["sample"] != "float" and not linear_png
        if file_gamma is not None and settings["encoded"] is None and not linear_png and abs(file_gamma - 1 / 2.2) > 0.005:
            warnings.warn(
                f"the file's gAMA says gamma {1 / file_gamma:.2f}; processed with its space's transfer function instead (give --linear if the samples are linear)",
                ChromataWarning,
            )
        detected = info["color_space"]
        space = settings["space"] or detected or ("sRGB" if info["sample"] != "float" else "Rec.709")
        record.update(detected_space=detected, space=color_space(space).name, encoded=encoded, file_gamma=file_gamma)
        if detected is None and settings["space"] is None and (info["icc_profile"] is not None or info["chromaticities"] is not None):
            warnings.warn(f"the file's colour space is not a built-in one; processed as {space} (give --space to say which)", ChromataWarning)
        if settings["auto"]:
            est = images.estimate_illuminant(image, settings["auto"], space, encoded)
            src: Any = est["xy"]
        elif settings["patch"] is not None:
            src = None
        else:
            src = settings["source"]
        # In place: the decoded image is this function's own, so no second image is made
        # (nor its page faults); the results are those of a fresh output.
        into = image if image.flags.writeable and image.flags.c_contiguous else None
        balanced, details = images._white_balance(
            image, src, settings["target_xy"], settings["cat"], space, 1.0, settings["patch"], None, encoded, True, settings["highlights"], settings["to_space"], into
        )
        # Float data written as integers (--bit-depth 8 or 16 into PNG, TIFF or JPEG) is clipped
        # to [0, 1] there; float outputs keep what lies outside.
        quantised = info["sample"] == "float" and settings.get("bit_depth") in (8, 16) and dest.suffix.lower() != ".exr"
        if info["sample"] == "float" and details["clipped_pixels"] is None:
            rgb = balanced[..., :3]
            outside = int(np.count_nonzero(((rgb < 0) | (rgb > 1)).any(-1)))
            details["clipped_pixels" if quantised else "out_of_range_pixels"] = outside
        if quantised and not encoded:
            warnings.warn(
                f"linear light written as {settings['bit_depth']}-bit integers: viewers take integer files as encoded and will show it dark",
                ChromataWarning,
            )
        images.write_image(dest, balanced, settings.get("bit_depth"), overwrite=settings["force"], metadata=info, color_space=settings["to_space"])
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            cct = tm.xy_to_CCT([details["source_xy"], details["target_xy"]])
        record.update(
            ok=True,
            **details,
            CCT=float(cct[0, 0]),
            Duv=float(cct[0, 1]),
            target_CCT=float(cct[1, 0]),
            target_Duv=float(cct[1, 1]),
            temperature_tint=[float(v) for v in tm.xy_to_temperature_tint(details["source_xy"])],
            input_metadata=[k for k in images.METADATA_KEYS if info.get(k) is not None],
            # The sample types in and out (a float image written as 16-bit integers, say) and
            # the channels (alpha is carried through unchanged).
            input_samples=str(image.dtype),
            output_samples=_written_samples(balanced.dtype, settings.get("bit_depth"), dest),
            channels=int(image.shape[-1]) if image.ndim == 3 else 1,
        )


    return work


def _written_samples(dtype: np.dtype[Any], bit_depth: int | None, dest: pathlib.Path) -> str:
    """The sample type `write_image` writes for `dtype` and `--bit-depth` into `dest`'s format
    (OpenEXR's 16 is half float)."""
    if bit_depth is None:
        return str(dtype)
    if bit_depth == 16 and dest.suffix.lower() == ".exr":
        return "float16"
    return {8: "uint8", 16: "uint16", 32: "float32"}[bit_depth]


def _batch_record(path: pathlib.Path, dest: pathlib.Path, work: Any, options: dict[str, Any], force: bool) -> dict[str, Any]:
    """One file of a batch: its record (input, output, the options, what `work` adds, ok or
    error, warnings), never over an existing output or the input without `force`; a failure,
    a native panic included, is recorded, not raised."""
    record: dict[str, Any] = {"input": str(path), "output": str(dest), **options}
    _WARNINGS.records = []
    try:
        if dest.resolve() == path.resolve() and not force:
            raise CliError(f"{dest}: would overwrite the input; pass --force to allow it")
        if os.path.lexists(dest) and not force:
            raise CliError(f"{dest}: exists; pass --force to replace it")
        work(path, dest, record)
        record["ok"] = True
    except (KeyboardInterrupt, SystemExit):
        raise
    except BaseException as e:  # noqa: BLE001 — a native panic is a BaseException; one file fails, not the batch
        message = str(e) or type(e).__name__
        # The record names the input; an error about the input drops its repeated path, one
        # about the output keeps the output's.
        record.update(ok=False, error=_without_path(message, path))
    record["warnings"] = _WARNINGS.records
    _WARNINGS.records = None
    return record


def _run_batch(
    args: argparse.Namespace,
    inputs: list[pathlib.Path],
    dest_for: Any,
    work: Any,
    options: dict[str, Any],
) -> dict[str, Any]:
    """Runs `work(input, output, record)` on every input (`-j` at once): never over an existing
    output or the input without --force, one file's failure (a native panic included) recorded
    in its record, warnings per file; the report of every record, written with --json."""
    import concurrent.futures

    def one(path: pathlib.Path) -> dict[str, Any]:
        return _batch_record(path, dest_for(path), work, options, args.force)

    results: list[dict[str, Any]] = []
    bar = _progress_bar(len(inputs), "files", "file") if len(inputs) > 1 else None

    def say(text: str) -> None:  # above the bar, which is redrawn below it
        if bar is not None:
            bar.write(text, file=sys.stderr)
        else:
            print(text, file=sys.stderr)

    try:
        with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
            for record in pool.map(one, inputs):
                results.append(record)
                if not _OPTIONS["quiet"]:
                    for text in record["warnings"]:
                        say(f"chromata: warning: {record['input']}: {text}")
                if bar is not None:
                    bar.update(1)
    finally:
        if bar is not None:
            bar.close()
    from . import __version__

    report = {"chromata_version": __version__, "files": results, "failed": sum(not r["ok"] for r in results)}
    if args.json is not None:
        _write_report(args.json, report, args.force)
    return report


_DEVELOP_FORMATS = {".tif": "16-bit", ".tiff": "16-bit", ".png": "16-bit", ".exr": "float", ".jpg": "8-bit", ".jpeg": "8-bit"}


def _develop_files(args: argparse.Namespace) -> dict[str, Any]:
    from . import image as images
    from . import raw as raws

    # Every option is checked once, before any file is touched (exit 2).
    if args.jobs < 1:
        raise CliError(f"-j/--jobs must be at least 1, got {args.jobs}")
    try:
        import rawpy  # noqa: F401
    except ImportError:
        raise CliError("developing raw files needs rawpy (LibRaw): pip install 'chromata[raw]'") from None
    cs = color_space(args.space)
    if args.patch is not None and args.white is not None:
        raise CliError("give --white or --patch, not both")
    patch = _patch_option(args.patch)
    white = args.white or "as-shot"
    if white.lower().replace("_", "-") not in ("as-shot", "auto", "gray-world", "grey-world"):
        images.light_xy(white)
    if not math.isfinite(args.exposure) or abs(args.exposure) > 20:
        raise CliError(f"--exposure is in EV, within ±20, got {args.exposure}")
    fmt = "." + args.format.lower().lstrip(".")
    if fmt not in _DEVELOP_FORMATS:
        raise CliError(f"--format {args.format!r}: one of tif, png, exr, jpg")
    _check_report_path(args.json, args.force)
    inputs = [pathlib.Path(p) for p in args.inputs]
    out, to_dir = _output_target(args.output, inputs)
    _check_output_extension(out, to_dir)

    def work(path: pathlib.Path, dest: pathlib.Path, record: dict[str, Any]) -> None:
        kind = _DEVELOP_FORMATS[dest.suffix.lower()]
        # EXR holds scene-linear light; the integer formats carry the space's encoding.
        encoded = kind != "float" and not args.linear
        raw = raws.read_raw(path, demosaic=args.demosaic, half_size=args.half_size)
        if raw.source != "DNG tags":
            warnings.warn(f"not a DNG: {raw.source}", ChromataWarning)
        pixels, details = raws.develop_raw(
            raw, white if patch is None else None, patch=patch, space=cs.name, exposure=args.exposure,
            encoded=encoded, highlights=args.highlights, dtype="float32" if kind == "float" else "uint16", consume=True,
        )
        images.write_image(dest, pixels, 8 if kind == "8-bit" else None, cs.name, overwrite=args.force)
        record.update(details, format=f"{dest.suffix.lower().lstrip('.')} {kind}", pixels=int(pixels.shape[0] * pixels.shape[1]))
        record.pop("file", None)

    options = {"options": {"white": white if patch is None else None, "patch": patch, "space": cs.name, "exposure": args.exposure, "highlights": args.highlights, "demosaic": args.demosaic, "half_size": args.half_size}}
    return _run_batch(args, inputs, lambda p: out / (p.stem + fmt) if to_dir else out, work, options)


def _print_failures(r: dict[str, Any]) -> None:
    """A batch's failed files, one line each on stderr."""
    for rec in r["files"]:
        if not rec["ok"]:
            print(f"chromata: error: {rec['input']}: {rec['error']}", file=sys.stderr)


def _print_develop(r: dict[str, Any]) -> None:
    for rec in r["files"]:
        if rec["ok"]:
            w = rec["white"]
            print(
                f"{rec['input']} → {rec['output']}  ({rec['format']}, {rec['space']}{'' if rec['encoded'] else ' linear'}; white {w['how']}: "
                f"{w['CCT']:.0f} K, Duv {w['Duv']:+.4f}, DNG {w['dng_temperature']:.0f} K / {w['dng_tint']:+.1f}; "
                f"exposure {rec['exposure_EV']['total']:+.2f} EV; {rec['profile_source']})"
            )
    _print_failures(r)


def _print_white_balance(r: dict[str, Any]) -> None:
    for rec in r["files"]:
        if rec["ok"]:
            t, tint = rec["temperature_tint"]
            clipped = rec.get("clipped_pixels")
            if clipped is None:
                clipped = rec.get("out_of_range_pixels", 0)
                range_note = f"{100 * clipped / rec['pixels']:.2g} % outside [0, 1], kept"
            else:
                range_note = f"{100 * clipped / rec['pixels']:.2g} % clipped"
            print(
                f"{rec['input']} → {rec['output']}  (source {rec['CCT']:.0f} K, Duv {rec['Duv']:+.4f}; DNG {t:.0f} K / {tint:+.1f}; "
                f"{rec['space']}{', linear' if not rec['encoded'] else ''}; highlights {rec['highlights']}, {range_note})"
            )
    _print_failures(r)


def _plot(args: argparse.Namespace) -> dict[str, Any]:
    from . import plotting

    if os.path.exists(args.output) and not args.force:
        raise CliError(f"{args.output}: exists; pass --force to replace it")
    if args.plot_command == "chromaticity":
        fig, axes = plotting.plot_chromaticity_diagram(args.diagram, args.observer)
        if args.planckian:
            plotting.plot_planckian_locus(args.diagram, axes)
        if args.gamut:
            plotting.plot_gamuts(args.gamut, args.diagram, axes)
        if args.white:
            plotting.plot_white_points(args.white, args.diagram, axes)
        if args.image:
            from .image import read_image

            image, _ = read_image(args.image)
            plotting.plot_image_chromaticities(image, args.space, True, args.diagram, axes)
    else:
        args.blackbody = args.daylight = None
        label, sd = _light(args)
        fig, axes = plotting.plot_spectrum(sd)
        axes.set_title(label)
    fig.tight_layout()
    try:
        plotting.save(fig, args.output, overwrite=args.force)
    finally:
        plotting.close(fig)
    return {"output": args.output}


def _quality(args: argparse.Namespace) -> dict[str, Any]:
    from . import quality

    _check_report_path(args.json, args.force)
    if args.plot is not None:
        try:
            import matplotlib  # noqa: F401
        except ImportError:
            raise CliError("--plot needs matplotlib: pip install 'chromata[plot]'") from None
        if os.path.lexists(args.plot) and not args.force:
            raise CliError(f"--plot {args.plot}: exists; pass --force to replace it")
    args.blackbody = args.daylight = None
    label, sd = _light(args)
    cri = quality.colour_rendering_index(sd, additional_data=True, cct_method=args.cct_method)
    tm30 = quality.colour_fidelity_index(sd, "ANSI/IES TM-30-20", additional_data=True, cct_method=args.cct_method)
    rf_cie = quality.colour_fidelity_index(sd, "CIE 2017", cct_method=args.cct_method)
    cqs = quality.colour_quality_scale(sd, additional_data=True, cct_method=args.cct_method)
    if not np.isfinite(cri.Q_a) and not np.isfinite(tm30.R_f):
        raise CliError(f"{label}: no reference illuminant (CCT {float(cri.CCT):.0f} K; the D series ends at 25000 K)")

    def num(v: Any) -> float | None:
        v = float(v)
        return v if math.isfinite(v) else None

    result: dict[str, Any] = {
        "light": label,
        "cct_method": args.cct_method,
        "CIE 13.3": {
            "grid_nm": [360, 830, 5],
            "CCT": num(cri.CCT),
            "Duv": num(cri.D_uv),
            "DC": num(cri.DC),
            "reference": cri.reference,
            "Ra": num(cri.Q_a),
            "Ri": [num(v) for v in cri.Q_as],
        },
        "CIE 2017": {"Rf": num(rf_cie)},
        "NIST CQS 9.0": {
            "grid_nm": [360, 780, 1],
            "reference": cqs.reference,
            "Qa": num(cqs.Q_a),
            "Qf": num(cqs.Q_f),
            "Qg": num(cqs.Q_g),
            "Qa_i": [num(v) for v in cqs.Q_as],
        },
        "ANSI/IES TM-30-20": {
            "grid_nm": [380, 780, 1],
            "interpolation": "linear",
            "CCT": num(tm30.CCT),
            "Duv": num(tm30.D_uv),
            "reference": tm30.reference,
            "Rf": num(tm30.R_f),
            "Rg": num(tm30.R_g),
            "Rf_h": [num(v) for v in tm30.R_fs],
            "Rcs_h_percent": [num(v) for v in tm30.R_cs],
            "Rhs_h": [num(v) for v in tm30.R_hs],
        },
    }
    if args.plot is not None:
        from . import plotting

        fig, _ = plotting.plot_tm30_report(sd, label)
        try:
            plotting.save(fig, args.plot, overwrite=args.force)
        except FileExistsError:
            raise CliError(f"--plot {args.plot}: exists; pass --force to replace it") from None
        finally:
            plotting.close(fig)
        result["plot"] = args.plot
    return result


def _print_quality(r: dict[str, Any]) -> None:
    def f(v: Any, fmt: str) -> str:
        return "—" if v is None else format(v, fmt)

    c, t = r["CIE 13.3"], r["ANSI/IES TM-30-20"]
    print(f"{r['light']}")
    print(f"  CCT {f(t['CCT'], '.0f')} K   Duv {f(t['Duv'], '+.4f')}   ({r['cct_method']}, CIE 1931 2°, 1 nm over 380–780 nm)")
    print(f"  CIE 13.3-1995   Ra {f(c['Ra'], '.1f')}   reference {c['reference']}   DC {f(c['DC'], '.4f')}")
    print("    " + "  ".join(f"R{i + 1} {f(v, '.0f')}" for i, v in enumerate(c["Ri"][:7])))
    print("    " + "  ".join(f"R{i + 8} {f(v, '.0f')}" for i, v in enumerate(c["Ri"][7:])))
    print(f"  CIE 224:2017    Rf {f(r['CIE 2017']['Rf'], '.1f')}")
    q = r["NIST CQS 9.0"]
    print(f"  NIST CQS 9.0    Qa {f(q['Qa'], '.1f')}   Qf {f(q['Qf'], '.1f')}   Qg {f(q['Qg'], '.1f')}")
    print(f"  ANSI/IES TM-30-20  Rf {f(t['Rf'], '.1f')}   Rg {f(t['Rg'], '.1f')}   reference {t['reference']}")
    print("    hue bin   " + " ".join(f"{j + 1:>5d}" for j in range(16)))
    print("    Rf,h      " + " ".join(f"{f(v, '5.0f')}" for v in t["Rf_h"]))
    print("    Rcs,h %   " + " ".join(f"{f(v, '+5.0f')}" for v in t["Rcs_h_percent"]))
    print("    Rhs,h     " + " ".join(f"{f(v, '+5.2f')}" for v in t["Rhs_h"]))
    if "plot" in r:
        print(f"  report written to {r['plot']}")


def _raw_info(args: argparse.Namespace) -> dict[str, Any]:
    from . import camera

    _check_report_path(args.json, False)
    info = camera.read_dng_info(args.input)
    profile: camera.CameraProfile = info["profile"]
    xy = info["as_shot_xy"]
    report: dict[str, Any] = {
        "file": args.input,
        "dng_version": ".".join(str(v) for v in info["dng_version"]),
        "unique_camera_model": info["unique_camera_model"],
        "profile_name": info["profile_name"],
        "profile": {
            "model": profile.model,
            "calibrations": [
                {
                    "illuminant": name,
                    "code_or_white": light,
                    "temperature_K": t,
                    "color_matrix": cm.tolist(),
                    "camera_calibration": cc.tolist(),
                    "forward_matrix": None if fm is None else fm.tolist(),
                }
                for name, light, t, cm, cc, fm in zip(
                    profile.illuminant_names(), profile.illuminants, profile.temperatures,
                    profile.color_matrices, profile.camera_calibrations, profile.forward_matrices,
                )
            ],
            "analog_balance": profile.analog_balance.tolist(),
            "camera_calibration_applied": info["camera_calibration_applied"],
        },
        "as_shot": None,
        "baseline_exposure_EV": info["baseline_exposure"],
        "raw": info["raw"],
        "chromata_version": __import__("chromata").__version__,
    }
    if xy is not None and np.all(np.isfinite(xy)):
        neutral = camera.xy_to_camera_neutral(xy, profile)
        cct, duv = tm.uv_to_CCT(cm.xy_to_uv(xy))
        temp, tint = tm.xy_to_temperature_tint(xy)
        report["as_shot"] = {
            "from": "AsShotWhiteXY" if info["as_shot_white_xy"] is not None else "AsShotNeutral",
            "neutral": neutral.tolist(),
            "xy": np.asarray(xy).tolist(),
            "CCT": float(cct),
            "Duv": float(duv),
            "dng_temperature": float(temp),
            "dng_tint": float(tint),
            "xyz_to_camera": camera.matrix_XYZ_to_camera(xy, profile).tolist(),
            "camera_to_xyz_d50": camera.matrix_camera_to_XYZ(xy, profile).tolist(),
        }
    elif xy is not None:
        warnings.warn("the as-shot neutral has no white (a non-positive or non-finite entry)", ChromataWarning)
    return report


def _print_raw_info(r: dict[str, Any]) -> None:
    p = r["profile"]
    print(f"{r['file']}  (DNG {r['dng_version']}, {r['unique_camera_model'] or 'unknown camera'}"
          + (f", profile {r['profile_name']!r}" if r["profile_name"] else "") + ")")
    print(f"  profile: {p['model']}-illuminant" + ("" if p["camera_calibration_applied"] else " (CameraCalibration ignored: signature mismatch)"))
    for k, cal in enumerate(p["calibrations"], 1):
        fm = "ForwardMatrix" if cal["forward_matrix"] is not None else "no ForwardMatrix"
        print(f"    {k}: {cal['illuminant']} ({cal['temperature_K']:.0f} K), {fm}")
    print(f"  analog balance {' '.join(f'{v:.4f}' for v in p['analog_balance'])}   baseline exposure {r['baseline_exposure_EV']:+.2f} EV")
    a = r["as_shot"]
    if a is None:
        print("  as shot: no AsShotNeutral or AsShotWhiteXY")
    else:
        print(f"  as shot ({a['from']}): neutral {' '.join(f'{v:.4f}' for v in a['neutral'])}")
        print(f"    xy {a['xy'][0]:.5f} {a['xy'][1]:.5f}   CCT {a['CCT']:.0f} K  Duv {a['Duv']:+.4f}   DNG temperature {a['dng_temperature']:.0f} K, tint {a['dng_tint']:+.1f}")
        print("    camera → XYZ (D50) at this white:")
        for row in a["camera_to_xyz_d50"]:
            print("      " + "  ".join(f"{v:+.6f}" for v in row))
    raw = r["raw"]
    if raw:
        cfa = "".join("RGBCMYW"[raw["cfa_plane_color"][i]] if raw["cfa_plane_color"][i] < 7 else "?" for i in raw["cfa_pattern"]) if raw["cfa_pattern"] else "none"
        print(f"  raw: {raw['size'][0]}×{raw['size'][1]}, {raw['bits_per_sample']} bits, CFA {cfa}, black {raw['black_level'][:4]}, white {raw['white_level']}")


def _print_plot(r: dict[str, Any]) -> None:
    print(f"plot written to {r['output']}")


_JSON_HELP = "print the result as JSON (to stdout, or to PATH)"

# Shown at the end of each command's --help.
_EXAMPLES = {
    "chromata": [
        "chromata demo                                   # the ColorChecker under A, adapted by every CAT",
        "chromata whitepoint D65",
        "chromata cct 0.3127 0.3290",
        "chromata white-balance photo.tif -o out.tif --from 3200K",
        "chromata quality FL2 --plot tm30.png",
        "chromata <command> --help                       # each command's options and choices",
    ],
    "whitepoint": ["chromata whitepoint D65", "chromata whitepoint --blackbody 3200", "chromata whitepoint --daylight 5000", "chromata whitepoint lamp.csv --json", "chromata whitepoint lamp.csv --luminance"],
    "cct": ["chromata cct 0.3127 0.3290", 'chromata cct 0.4476 0.4074 --method "Robertson 1968"', "chromata cct 0.31 0.33 --json"],
    "locus": ["chromata locus 2856", "chromata locus 6500 --duv 0.003"],
    "spectrum": ["chromata spectrum 0.8 0.2 0.1", 'chromata spectrum 0.8 0.2 0.1 --space "Display P3" --encoded', "chromata spectrum 0.2 0.5 0.3 --csv green.csv --force"],
    "table": ["chromata table build --space Rec.2020 -o rec2020.bin"],
    "table build": ["chromata table build --space Rec.2020 -o rec2020.bin", "chromata table build --resolution 32 -o small.bin"],
    "quality": ["chromata quality FL2", "chromata quality LED-B3 --plot tm30.png", "chromata quality lamp.csv --json report.json"],
    "develop": ["chromata develop photo.dng -o photo.tif --space sRGB", "chromata develop *.dng -o out/ --white 5200K/+10 -j 2", "chromata develop photo.dng -o photo.exr --white auto --json -"],
    "raw-info": ["chromata raw-info photo.dng", "chromata raw-info photo.dng --json"],
    "demo": ["chromata demo", "chromata demo -o demo.svg --force", "chromata demo --photo -o photo.png"],
    "white-balance": [
        "chromata white-balance photo.tif -o out.tif --from 3200K",
        "chromata white-balance photo.jpg -o out.jpg --auto grey-world",
        "chromata white-balance *.png -o out/ --patch 10,10,40,40 -j 2 --json report.json",
        'chromata white-balance scan.tif -o scan-p3.tif --from A --to D65 --to-space "Display P3"',
    ],
    "plot": ["chromata plot chromaticity --planckian --white D65 -o diagram.png", "chromata plot spectrum FL2 -o fl2.svg"],
    "plot spectrum": ["chromata plot spectrum FL2 -o fl2.svg", "chromata plot spectrum lamp.csv -o lamp.png --force"],
    "plot chromaticity": ['chromata plot chromaticity --diagram "CIE 1960 UCS" --planckian -o uv.png', "chromata plot chromaticity --gamut sRGB --gamut Rec.2020 --image photo.jpg -o gamut.png"],
}


def _add_examples(parser: argparse.ArgumentParser) -> None:
    """Appends each (sub)command's examples to its --help, recursively."""
    name = parser.prog.removeprefix("chromata ").strip() or "chromata"
    lines = _EXAMPLES.get(name)
    if lines:
        parser.epilog = "examples:\n" + "\n".join(f"  {line}" for line in lines)
        parser.formatter_class = argparse.RawDescriptionHelpFormatter
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for child in action.choices.values():
                _add_examples(child)


def build_parser() -> argparse.ArgumentParser:
    from . import __version__
    from .adaptation import CHROMATIC_ADAPTATION_TRANSFORMS
    from .rgb import COLOR_SPACES

    spaces = ", ".join(COLOR_SPACES)
    cats = ", ".join(CHROMATIC_ADAPTATION_TRANSFORMS)
    parser = _Parser(prog="chromata", description="Colour science for light sources.")
    parser.add_argument("--version", action="version", version=f"chromata {__version__}")
    common = _Parser(add_help=False)
    common.add_argument("-q", "--quiet", action="store_true", help="no warnings or progress on stderr")
    common.add_argument("--strict", action="store_true", help="treat warnings as errors")
    commands = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    class _Sub:
        """Every subcommand takes the common options too."""

        @staticmethod
        def add_parser(name: str, **kw: Any) -> argparse.ArgumentParser:
            return commands.add_parser(name, parents=[common], **kw)

    sub = _Sub()
    wp = sub.add_parser("whitepoint", help="XYZ (Y = 1), xy, uv and u'v' of a light")
    wp.add_argument("source", nargs="?", help="an illuminant name (D65, A, FL2, LED-B3, …) or a spectrum CSV file")
    wp.add_argument("--blackbody", type=float, metavar="T", help="a black body at T kelvin")
    wp.add_argument("--daylight", type=float, metavar="T", help="CIE daylight at T kelvin (4000–25000)")
    wp.add_argument("--observer", default="CIE 1931 2", help=f"one of: {', '.join(cm.OBSERVERS)}")
    wp.add_argument(
        "--luminance",
        action="store_true",
        help="also the luminance in cd/m² of a spectral radiance in W·sr⁻¹·m⁻²·nm⁻¹ (a CSV or --blackbody; "
        "an irradiance in W·m⁻²·nm⁻¹ gives lx): 683 lm/W · Σ L(λ) V(λ) Δλ",
    )
    wp.add_argument("--json", nargs="?", const="-", metavar="PATH", help=_JSON_HELP)

    cct = sub.add_parser("cct", help="correlated colour temperature, Duv and DNG temperature/tint")
    cct.add_argument("values", nargs="+", help="x y; or u v with --uv; X Y Z with --XYZ; or an illuminant name / CSV file")
    group = cct.add_mutually_exclusive_group()
    group.add_argument("--uv", action="store_true", help="the numbers are CIE 1960 u v")
    group.add_argument("--XYZ", action="store_true", help="the numbers are X Y Z")
    cct.add_argument("--method", default="exact", help=f"one of: {', '.join(tm.CCT_METHODS)}")
    cct.add_argument("--observer", default="CIE 1931 2", help=f"one of: {', '.join(cm.OBSERVERS)}")
    cct.add_argument("--json", nargs="?", const="-", metavar="PATH", help=_JSON_HELP)

    lo = sub.add_parser("locus", help="the Planckian locus point at a temperature")
    lo.add_argument("T", type=float, help="temperature in kelvin")
    lo.add_argument("--duv", type=float, default=0.0, help="offset along the locus normal")
    lo.add_argument("--observer", default="CIE 1931 2", help=f"one of: {', '.join(cm.OBSERVERS)}")
    lo.add_argument("--json", nargs="?", const="-", metavar="PATH", help=_JSON_HELP)

    sp = sub.add_parser("spectrum", help="a spectrum that reproduces an RGB colour")
    sp.add_argument("rgb", nargs=3, metavar="C", help="red green blue (linear unless --encoded)")
    sp.add_argument("--space", default="sRGB", help=f"the RGB colour space (default sRGB; one of: {spaces})")
    sp.add_argument("--encoded", action="store_true", help="the RGB is encoded with the space's transfer function")
    sp.add_argument("--method", default="Jakob 2019", help="Jakob 2019, Glassner 1989, Smits 1999, Mallett 2019, Meng 2015")
    sp.add_argument("--kind", default="reflectance", choices=["reflectance", "emission"])
    sp.add_argument("--exact", action="store_true", help="refine the table's guess by a per-colour solve")
    sp.add_argument("--csv", help="also write the spectrum to this CSV file")
    sp.add_argument("--force", action="store_true", help="replace an existing --csv file")
    sp.add_argument("--json", nargs="?", const="-", metavar="PATH", help=_JSON_HELP)

    tb = sub.add_parser("table", help="Jakob 2019 coefficient tables")
    tsub = tb.add_subparsers(dest="table_command", required=True, parser_class=_Parser)
    tbb = tsub.add_parser("build", parents=[common], help="build a table and save it")
    tbb.add_argument("--space", default="sRGB", help=f"the RGB colour space (default sRGB; one of: {spaces})")
    tbb.add_argument("-o", "--output", required=True, help="the table file to write")
    tbb.add_argument("--resolution", type=int, default=64)
    tbb.add_argument("--force", action="store_true", help="replace an existing file")
    tbb.add_argument("--json", nargs="?", const="-", metavar="PATH", help=_JSON_HELP)

    qu = sub.add_parser(
        "quality",
        help="colour rendering of a light: CIE 13.3 Ra and R1–R14, CIE 224:2017 Rf, NIST CQS 9.0 Qa/Qf/Qg, ANSI/IES TM-30-20 Rg and hue bins",
        epilog="examples:\n  chromata quality FL2\n  chromata quality lamp.csv --plot lamp-tm30.png\n  chromata quality LED-B3 --json report.json",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    qu.add_argument("source", nargs="?", help="an illuminant name (FL2, LED-B3, HP1, …), a measured lamp (F32T8/TL841 (Triphosphor), …) or a spectrum CSV file")
    qu.add_argument("--cct-method", default="exact", help=f"how the CCT that picks the reference is computed (default exact; one of: {', '.join(tm.CCT_METHODS)})")
    qu.add_argument("--plot", metavar="PNG", help="also write a one-page TM-30 report figure (PNG, SVG or PDF; needs matplotlib)")
    qu.add_argument("--force", action="store_true", help="replace an existing --plot or --json file")
    qu.add_argument("--json", nargs="?", const="-", metavar="PATH", help=_JSON_HELP)

    dv = sub.add_parser(
        "develop",
        help="develop raw files (DNG and the raws LibRaw reads) with chromata's DNG colour model",
        epilog="examples:\n  chromata develop photo.dng -o photo.tif\n  chromata develop *.dng -o out/ --white 5200K/+10 --space sRGB -j 2\n"
        "  chromata develop photo.dng -o photo.exr --white auto --json report.json",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    dv.add_argument("inputs", nargs="+", help="raw files (DNG; CR2/CR3, NEF, ARW, RAF, … through LibRaw's own camera matrix)")
    dv.add_argument("-o", "--output", required=True, help="output file (.tif/.png 16-bit, .exr float, .jpg 8-bit), or folder for several inputs")
    dv.add_argument("--white", help='as-shot (default), auto, or a light: "D55", "5200K", "5200K/+10" (DNG temperature/tint), "x,y"')
    dv.add_argument("--patch", help="X,Y,W,H of a region that should be neutral (instead of --white)")
    dv.add_argument("--space", default="ProPhoto RGB", help=f"output RGB space (default ProPhoto RGB; one of: {spaces})")
    dv.add_argument("--exposure", type=float, default=0.0, help="EV added to the file's BaselineExposure (default 0)")
    dv.add_argument("--linear", action="store_true", help="write linear values into TIFF/PNG/JPEG (EXR is always linear)")
    dv.add_argument("--highlights", choices=["preserve", "clip", "compress"], default="clip", help="near-clip colours (as white-balance; default clip)")
    dv.add_argument("--demosaic", default="AHD", help="LibRaw's demosaic algorithm (AHD, DCB, VNG, PPG, linear, …)")
    dv.add_argument("--half-size", action="store_true", help="2×2 binning instead of demosaicing (fast previews)")
    dv.add_argument("--format", default="tif", help="the format of outputs written into a folder (tif, png, exr, jpg; default tif)")
    dv.add_argument("-j", "--jobs", type=int, default=1, help="files processed at once")
    dv.add_argument("--force", action="store_true", help="replace existing outputs")
    dv.add_argument("--json", nargs="?", const="-", metavar="PATH", help="a JSON report of what was applied to each file (to stdout, or to PATH)")

    ri = sub.add_parser(
        "raw-info",
        help="a DNG file's camera profile, matrices and as-shot white (xy, CCT/Duv, DNG temperature/tint)",
        epilog="example:\n  chromata raw-info photo.dng --json info.json",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    ri.add_argument("input", help="a DNG file")
    ri.add_argument("--json", nargs="?", const="-", metavar="PATH", help=_JSON_HELP)

    de = sub.add_parser("demo", help="ColorChecker under A adapted to D65 by every CAT; writes a figure")
    de.add_argument(
        "-o",
        "--output",
        help="the figure to write: PNG or PDF (needs matplotlib, the plot extra) or SVG (default chromata-demo.png, or chromata-demo.svg without matplotlib)",
    )
    de.add_argument("--force", action="store_true", help="replace an existing figure")
    de.add_argument(
        "--photo",
        action="store_true",
        help="instead of the charts, draw a photograph (shipped, public domain) under D65, A, 3200 K, D50, E and F2 by CAT02 (PNG/PDF; needs matplotlib)",
    )
    de.add_argument("--json", nargs="?", const="-", metavar="PATH", help=_JSON_HELP)

    wb = sub.add_parser("white-balance", help="adapt image files from the light they were shot under to another")
    wb.add_argument("inputs", nargs="+", help="image files (PNG, TIFF, EXR, JPEG)")
    wb.add_argument("-o", "--output", required=True, help="output file, or folder for several inputs")
    wb.add_argument("--from", dest="source", help='source light: "A", "3200K", "3200K,-0.003", "5500K/+10", "x,y"')
    wb.add_argument("--to", dest="target", help="target light (default: the working space's own white, e.g. sRGB's 0.3127,0.3290; \"D65\" is the CIE illuminant)")
    wb.add_argument("--to-space", help="write the result in this RGB space (converted, and tagged with its ICC profile or EXR chromaticities)")
    wb.add_argument(
        "--highlights",
        choices=["preserve", "clip", "compress"],
        help="near-clip colours: preserve (default for 8/16-bit images: whites stay white), clip (the plain adaptation; default for float data), compress (gamut compression)",
    )
    wb.add_argument("--cat", default="CAT16", help=f"chromatic adaptation transform (default CAT16; one of: {cats})")
    wb.add_argument("--auto", help="estimate the source light: gray-world, white-patch, shades-of-gray, gray-edge (or grey-…)")
    wb.add_argument("--patch", help="X,Y,W,H of a region that should be neutral")
    wb.add_argument(
        "--space",
        help="the images' colour space (default: the one the file identifies by its ICC profile or EXR "
        f"chromaticities; else sRGB for integer images, Rec.709 primaries for float images; one of: {spaces})",
    )
    enc = wb.add_mutually_exclusive_group()
    enc.add_argument("--linear", dest="encoded", action="store_false", default=None, help="the samples are linear light (default for EXR, float TIFF and a PNG whose gAMA is 1.0)")
    enc.add_argument("--encoded", dest="encoded", action="store_true", help="the samples carry the space's transfer function (default for 8/16-bit images)")
    wb.add_argument(
        "--bit-depth",
        type=int,
        choices=[8, 16, 32],
        help="output samples: 8 or 16-bit integers (float data in [0, 1] scaled and rounded), or 32-bit float "
        "(default: the input's, as the output format holds it; 16 for OpenEXR is half float)",
    )
    wb.add_argument("-j", "--jobs", type=int, default=1, help="files processed at once")
    wb.add_argument("--force", action="store_true", help="replace existing outputs (and an input, if it is the output)")
    wb.add_argument("--json", nargs="?", const="-", metavar="PATH", help="a JSON report of what was applied to each file (to stdout, or to PATH)")

    pl = sub.add_parser("plot", help="chromaticity diagrams and spectra (needs matplotlib: the plot extra)")
    psub = pl.add_subparsers(dest="plot_command", required=True, parser_class=_Parser)
    pc = psub.add_parser("chromaticity", parents=[common], help="a chromaticity diagram")
    pc.add_argument("--diagram", default="CIE 1931", help="CIE 1931, CIE 1960 UCS or CIE 1976 UCS")
    pc.add_argument("--observer", default="CIE 1931 2", help=f"one of: {', '.join(cm.OBSERVERS)}")
    pc.add_argument("--planckian", action="store_true", help="the Planckian locus, isotemperature lines and Duv bands")
    pc.add_argument("--gamut", action="append", help="an RGB space's gamut triangle (repeatable)")
    pc.add_argument("--white", action="append", help="an illuminant's white point (repeatable)")
    pc.add_argument("--image", help="an image file's pixel chromaticities")
    pc.add_argument("--space", default="sRGB", help=f"the image's colour space (one of: {spaces})")
    pc.add_argument("-o", "--output", required=True, help="PNG, SVG or PDF file")
    pc.add_argument("--force", action="store_true")
    pc.add_argument("--json", nargs="?", const="-", metavar="PATH", help=_JSON_HELP)
    ps = psub.add_parser("spectrum", parents=[common], help="a spectrum in its colour")
    ps.add_argument("source", help="an illuminant name or a spectrum CSV file")
    ps.add_argument("-o", "--output", required=True, help="PNG, SVG or PDF file")
    ps.add_argument("--force", action="store_true")
    ps.add_argument("--json", nargs="?", const="-", metavar="PATH", help=_JSON_HELP)
    _add_examples(parser)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    _PRINTED.clear()
    _OPTIONS["quiet"] = bool(getattr(args, "quiet", False))
    _OPTIONS["strict"] = bool(getattr(args, "strict", False))
    commands = {
        "whitepoint": (_whitepoint, _print_table),
        "cct": (_cct, _print_cct),
        "locus": (_locus, _print_locus),
        "spectrum": (_spectrum, _print_spectrum),
        "table": (_table, _print_table_build),
        "demo": (_demo, _print_demo),
        "quality": (_quality, _print_quality),
        "raw-info": (_raw_info, _print_raw_info),
        "develop": (_develop_files, _print_develop),
        "white-balance": (_white_balance_files, _print_white_balance),
        "plot": (_plot, _print_plot),
    }
    compute, show = commands[args.command]
    from . import upsampling

    upsampling.FIRST_BUILD_PROGRESS = _first_build_progress
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("always", ChromataWarning)
            warnings.showwarning = _show_warning
            result = compute(args)
        if args.command in ("white-balance", "develop"):
            if args.json != "-":
                show(result)
        elif args.json is not None:
            _write_report(args.json, result, bool(getattr(args, "force", False)))
        else:
            show(result)
        if isinstance(result, dict) and result.get("failed"):
            print(f"chromata: {result['failed']} of {len(result['files'])} files failed", file=sys.stderr)
            return 1
    except KeyboardInterrupt:
        print("chromata: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # The reader went away (`chromata … | head`): nothing more to say to it.
        try:
            sys.stdout = open(os.devnull, "w")  # noqa: SIM115 — so the interpreter's flush at exit is quiet
        except OSError:
            pass
        return 141
    except (CliError, ValueError, TypeError, ImportError) as e:
        print(f"chromata: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"chromata: error: {e}", file=sys.stderr)
        return 1
    except BaseException as e:  # noqa: BLE001 — a native panic must still be one line
        if isinstance(e, SystemExit):
            raise
        print(f"chromata: error: internal error ({type(e).__name__}: {e}); please report it", file=sys.stderr)
        return 1
    finally:
        upsampling.FIRST_BUILD_PROGRESS = None
    return 0


if __name__ == "__main__":
    sys.exit(main())
