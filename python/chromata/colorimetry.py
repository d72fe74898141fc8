"""Observers, illuminants, light sources and the integration of spectra to colour.

References: CIE 015:2018 *Colorimetry*, 4th ed. (summation, illuminants, daylight model,
radiation constants); CIE 167:2005 (interpolation); CIE 170-2:2015 (the 2015 observers);
CIE 015:2004 Table T.3 (tabulated white points).
"""

from __future__ import annotations

import functools
import warnings
from typing import Any, Iterator, Mapping, Sequence, ValuesView

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _core
from ._util import MAX_WAVELENGTHS, ChromataWarning, as_float64, as_wavelengths, broadcast_pair, resolve_name, warn_if_percent_scale
from .spectral import Spectrum, as_spectrum

__all__ = [
    "OBSERVERS",
    "ILLUMINANTS",
    "DEFAULT_SHAPE",
    "observer",
    "illuminant",
    "daylight",
    "sd_CIE_illuminant_D_series",
    "blackbody",
    "SDS_ILLUMINANTS",
    "wavelength_to_XYZ",
    "MSDS_CMFS",
    "whiteness_Berger1959",
    "whiteness_Taube1960",
    "whiteness_Stensby1968",
    "whiteness_ASTME313",
    "whiteness_Ganz1979",
    "whiteness_CIE2004",
    "WHITENESS_METHODS",
    "whiteness",
    "yellowness_ASTMD1925",
    "yellowness_ASTME313_alternative",
    "YELLOWNESS_COEFFICIENTS_ASTME313",
    "yellowness_ASTME313",
    "YELLOWNESS_METHODS",
    "yellowness",
    "MSDS_CMFS_LMS",
    "MSDS_CMFS_RGB",
    "matching_functions",
    "RGB_2_degree_cmfs_to_XYZ_2_degree_cmfs",
    "RGB_10_degree_cmfs_to_XYZ_10_degree_cmfs",
    "RGB_10_degree_cmfs_to_LMS_10_degree_cmfs",
    "LMS_2_degree_cmfs_to_XYZ_2_degree_cmfs",
    "LMS_10_degree_cmfs_to_XYZ_10_degree_cmfs",
    "CCS_ILLUMINANTS",
    "CCS_LIGHT_SOURCES",
    "OPTIMAL_COLOUR_STIMULI_ILLUMINANTS",
    "SDS_BASIS_FUNCTIONS_CIE_ILLUMINANT_D_SERIES",
    "SPECTRAL_SHAPE_ASTME308",
    "SD_GAUSSIAN_METHODS",
    "SD_SINGLE_LED_METHODS",
    "SD_MULTI_LEDS_METHODS",
    "MSDS_CMFS_STANDARD_OBSERVER",
    "TVS_ILLUMINANTS",
    "planck_law",
    "blackbody_spectral_radiance",
    "rayleigh_jeans_law",
    "sd_blackbody",
    "sd_CIE_standard_illuminant_A",
    "sd_rayleigh_jeans",
    "CONSTANT_C1",
    "CONSTANT_C2",
    "CONSTANT_N",
    "sd_to_XYZ",
    "SD_TO_XYZ_METHODS",
    "MSDS_TO_XYZ_METHODS",
    "sd_white_point",
    "white_point",
    "XYZ_to_xy",
    "xy_to_XYZ",
    "XYZ_to_xyY",
    "xyY_to_XYZ",
    "xy_to_uv",
    "uv_to_xy",
    "XYZ_to_uv",
    "xy_to_upvp",
    "upvp_to_xy",
    "XYZ_to_upvp",
    "xy_to_Luv_uv",
    "Luv_uv_to_xy",
    "XYZ_to_Lab",
    "Lab_to_XYZ",
    "delta_E",
    "JND_CIE1976",
    "DELTA_E_METHODS",
    "xy_to_z",
    "XYZ_to_UCS",
    "UCS_to_XYZ",
    "UCS_to_uv",
    "uv_to_UCS",
    "XYZ_to_CIE1960UCS",
    "CIE1960UCS_to_XYZ",
    "UCS_uv_to_xy",
    "xy_to_UCS_uv",
    "xyY_to_xy",
    "xy_to_xyY",
    "Lab_to_LCHab",
    "LCHab_to_Lab",
    "XYZ_to_Luv",
    "XYZ_to_Jzazbz",
    "Jzazbz_to_XYZ",
    "XYZ_to_Oklab",
    "Oklab_to_XYZ",
    "Luv_to_XYZ",
    "Luv_to_uv",
    "uv_to_Luv",
    "Luv_to_LCHuv",
    "LCHuv_to_Luv",
    "XYZ_to_UVW",
    "UVW_to_XYZ",
    "dominant_wavelength",
    "complementary_wavelength",
    "excitation_purity",
    "colorimetric_purity",
    "K_M",
    "luminous_flux",
    "SDS_LEFS",
    "SDS_LEFS_PHOTOPIC",
    "SDS_LEFS_SCOTOPIC",
    "luminous_efficiency",
    "luminous_efficacy",
    "luminous_efficiency_function",
    "sd_mesopic_luminous_efficiency_function",
    "sd_constant",
    "sd_zeros",
    "sd_ones",
    "sd_gaussian",
    "sd_single_led",
    "sd_multi_leds",
    "SDS_LIGHT_SOURCES",
    "light_source",
    "LIGHT_SOURCES",
    "LIGHTNESS_METHODS",
    "LUMINANCE_METHODS",
    "lightness_Glasser1958",
    "lightness_Wyszecki1963",
    "intermediate_lightness_function_CIE1976",
    "lightness_CIE1976",
    "lightness_Fairchild2010",
    "lightness_Fairchild2011",
    "lightness_Abebe2017",
    "lightness",
    "luminance_Newhall1943",
    "luminance_ASTMD1535",
    "intermediate_luminance_function_CIE1976",
    "luminance_CIE1976",
    "luminance_Fairchild2010",
    "luminance_Fairchild2011",
    "luminance_Abebe2017",
    "luminance",
    "BANDPASS_CORRECTION_METHODS",
    "bandpass_correction_Stearns1988",
    "bandpass_correction",
    "spectral_uniformity",
    "mesopic_weighting_function",
    "sd_gaussian_normal",
    "sd_gaussian_fwhm",
    "sd_single_led_Ohno2005",
    "sd_multi_leds_Ohno2005",
    "msds_constant",
    "msds_zeros",
    "msds_ones",
    "sd_to_XYZ_ASTME308",
    "sd_to_XYZ_integration",
    "msds_to_XYZ",
    "msds_to_XYZ_integration",
    "msds_to_XYZ_ASTME308",
    "tristimulus_weighting_factors_ASTME2022",
    "lagrange_coefficients_ASTME2022",
    "is_within_visible_spectrum",
    "XYZ_outer_surface",
    "solid_RoschMacAdam",
    "generate_pulse_waves",
    "is_within_macadam_limits",
    "is_within_mesh_volume",
    "is_within_pointer_gamut",
]

OBSERVERS: tuple[str, ...] = tuple(_core.observer_names())
"""The observer names `observer` accepts."""

ILLUMINANTS: tuple[str, ...] = tuple(_core.illuminant_names())
"""The illuminant names `illuminant` accepts."""

DEFAULT_SHAPE: tuple[float, float, float] = (360.0, 830.0, 1.0)
"""CIE 015:2018 §7.1's summation grid: 1 nm over 360–830 nm."""

DELTA_E_METHODS: tuple[str, ...] = ("CIE 2000", "CIE 1976", "CIE 1994")


def observer(name: str = "CIE 1931 2") -> Spectrum:
    """The colour-matching functions x̄, ȳ, z̄ of a CIE standard observer, shape `(3, n)`, 1 nm.

    "CIE 1931 2" and "CIE 1964 10" (CIE 015:2018, 360–830 nm), "CIE 2015 2" and "CIE 2015 10"
    (CIE 170-2:2015, 390–830 nm). Names match case- and punctuation-insensitively.

    Examples
    --------
    >>> import chromata
    >>> cmf = chromata.observer('CIE 1931 2')
    >>> cmf.shape, cmf.labels
    ((3,), None)
    >>> cmf.interpolate([555]).values.ravel().round(6).tolist()  # ȳ(555 nm) = 1.0 (CIE 015 Table 1)
    [0.51205, 1.0, 0.00575]
    """
    _, wl, values = _core.observer(name)
    return Spectrum(wl, values, "sprague")


@functools.lru_cache(maxsize=8)
def _spectral_locus_xy(observer_name: str) -> NDArray[np.float64]:
    values = np.asarray(observer(observer_name).values, dtype=np.float64).T
    total = values.sum(-1)
    keep = total > 1e-9 * total.max()  # the far ends of the tables carry no chromaticity
    return np.asarray(values[keep, :2] / total[keep, None])


def _inside_spectral_locus(xy: ArrayLike, observer_name: str = "CIE 1931 2") -> NDArray[np.bool_]:
    """True where xy lies strictly inside the spectral locus closed by the purple line (the
    chromaticities a physical light can have); NaN gives False. Ray casting over the polygon of
    the observer's 1 nm locus."""
    p = np.asarray(xy, dtype=np.float64)
    poly = _spectral_locus_xy(observer_name)
    x, y = p[..., 0, None], p[..., 1, None]
    x0, y0 = poly[:, 0], poly[:, 1]
    x1, y1 = np.roll(x0, -1), np.roll(y0, -1)
    with np.errstate(divide="ignore", invalid="ignore"):
        crosses = ((y0 > y) != (y1 > y)) & (x < (x1 - x0) * (y - y0) / (y1 - y0) + x0)
    return np.asarray(np.count_nonzero(crosses, axis=-1) % 2 == 1)


def illuminant(name: str, wavelengths: ArrayLike | None = None) -> Spectrum:
    """A CIE illuminant's relative spectral distribution.

    Names: A, B, C, D50, D55, D60, D65, D75, ID65, ID50, E, FL1–FL12, FL3.1–FL3.15, HP1–HP5,
    LED-B1…B5, LED-BH1, LED-RGB1, LED-V1, LED-V2 (`ILLUMINANTS`); case- and
    punctuation-insensitive. Tabulated at 5 nm (CIE 015:2018 / CIE S 014-2; ID65 and ID50 CIE
    184:2009); D60 is the daylight model at 6000 × 1.4388/1.4380 K; E is 1.0 on 300–830 nm.
    Measured lamps (NIST, RIT) are `light_source`.

    Interpolation: the daylight-like D50, D55, D60, D65, D75, ID65, ID50 resample **linearly**
    (how the CIE's 1 nm D65 was made); all the others by Sprague (CIE 167:2005). With `wavelengths`, the result is on that grid:
    A evaluated from its defining formula (CIE 015:2018 eq. 3.1), the others resampled with
    constant extension at the ends.

    Examples
    --------
    >>> import chromata
    >>> d65 = chromata.illuminant('D65')
    >>> d65.interpolate([560]).values.tolist()  # 100 at 560 nm by definition (CIE 015)
    [100.0]
    """
    if wavelengths is None and isinstance(name, str):
        return _tabulated_illuminant(name)  # immutable, so shared
    wl_arg = None if wavelengths is None else as_wavelengths(wavelengths).tolist()
    _, wl, values, method = _core.illuminant(name, wl_arg)
    return Spectrum(wl, values, method)


@functools.lru_cache(maxsize=128)
def _tabulated_illuminant(name: str) -> Spectrum:
    _, wl, values, method = _core.illuminant(name, None)
    return Spectrum(wl, values, method)


def daylight(cct: ArrayLike, wavelengths: ArrayLike | None = None) -> Spectrum:
    """CIE daylight (the D series) at correlated colour temperature(s) `cct` in kelvin.

    Built from S0, S1, S2 with M1, M2 rounded to three decimals (CIE 015:2018 §3.1.3). CCTs are
    on the current (ITS-90) scale: D65 is `daylight(6500 * 1.4388 / 1.4380)`. `cct` may be an
    array: values have shape `cct.shape + (n,)`. On the basis' 5 nm grid (300–830 nm) unless
    `wavelengths` is given (S0, S1, S2 interpolated linearly). Interpolates linearly.

    Valid for 4000–25000 K: outside, that spectrum is NaN and a `ChromataWarning` is issued.

    Examples
    --------
    >>> import chromata
    >>> chromata.XYZ_to_xy(chromata.sd_to_XYZ(chromata.daylight(6504))).round(4).tolist()  # D65's xy, CIE 015 Table T.3: (0.3127, 0.3290)
    [0.3127, 0.329]
    """
    c = as_float64(cct, "cct")
    bad = ~((c >= 4000.0) & (c <= 25000.0))
    if np.any(bad):
        warnings.warn(
            "CIE daylight is defined for 4000–25000 K; spectra outside that range are NaN", ChromataWarning, stacklevel=2
        )
    wl_arg = None if wavelengths is None else as_wavelengths(wavelengths).tolist()
    wl, values = _core.daylight(c, wl_arg)
    return Spectrum(wl, values, "linear")


def sd_CIE_illuminant_D_series(xy: ArrayLike, M1_M2_rounding: bool = True, wavelengths: ArrayLike | None = None) -> Spectrum:
    """CIE daylight (the D series) of chromaticity `xy` (xD, yD): S0 + M1·S1 + M2·S2 with M1, M2
    from the chromaticity (CIE 015:2018 eq. 3.5), rounded to three decimals unless
    `M1_M2_rounding=False` (§3.1.3), as colour-science's function of the same name. `xy` may be
    `(..., 2)`: values have shape `xy.shape[:-1] + (n,)`. On the basis' 5 nm grid (300–830 nm)
    unless `wavelengths` is given. Any chromaticity is taken (the model is defined for daylight
    xy of 4000–25000 K); a degenerate one gives NaN for that spectrum.

    Examples
    --------
    >>> import chromata
    >>> xy = chromata.CCT_to_xy(6500 * 1.4388 / 1.4380, method="CIE D series")  # D65's xy
    >>> float(chromata.sd_CIE_illuminant_D_series(xy).values[50].round(3))  # 550 nm; CIE 015 Table T.1: 104.046
    104.046
    """
    c = as_float64(xy, "xy")
    wl_arg = None if wavelengths is None else as_wavelengths(wavelengths).tolist()
    wl, values = _core.daylight_from_xy(np.ascontiguousarray(c), bool(M1_M2_rounding), wl_arg)
    return Spectrum(wl, values, "linear")


def blackbody(T: ArrayLike, wavelengths: ArrayLike | None = None) -> Spectrum:
    """Planck's law: black-body spectral radiance in W·sr⁻¹·m⁻²·nm⁻¹ at temperature(s) `T` (K).

    c1 = 3.74177185e-16 W·m², c2 = 1.4388e-2 m·K (CIE 015:2018), refractive index 1. Default
    wavelengths: 360–830 nm at 1 nm. `T` may be an array (values `T.shape + (n,)`); T <= 0 or
    non-finite gives NaN for that spectrum.

    Examples
    --------
    >>> import chromata
    >>> bb = chromata.blackbody([2856, 5000], [560.0])
    >>> bb.shape
    (2,)
    >>> chromata.sd_white_point(chromata.blackbody(2856)).round(4).tolist()  # A (0.4476, 0.4074) uses the older c2 = 1.435e-2
    [0.4475, 0.4074]
    """
    wl = np.arange(360.0, 831.0, 1.0) if wavelengths is None else as_wavelengths(wavelengths)
    values = _core.blackbody(as_float64(T, "T"), wl.tolist())
    return Spectrum(wl, values)


#: CIE 015:2018's radiation constants (W·m² and m·K) and refractive index (vacuum).
CONSTANT_C1 = 3.74177185e-16
CONSTANT_C2 = 1.4388e-2
CONSTANT_N = 1.0


def _ravel(values: ArrayLike, what: str) -> NDArray[np.float64]:
    return np.ascontiguousarray(as_float64(values, what).ravel())


def planck_law(
    wavelength: ArrayLike, temperature: ArrayLike, c1: float = CONSTANT_C1, c2: float = CONSTANT_C2, n: float = CONSTANT_N
) -> NDArray[np.float64] | float:
    """Planck's law as colour-science's `planck_law`: the spectral radiance in W·sr⁻¹·m⁻³ (per
    metre of wavelength) of a black body at `wavelength` in **metres** and `temperature` in K,
    in a medium of refractive index `n`: c1/(n²π) · λ⁻⁵ / (exp(c2/(nλT)) − 1).

    As colour's, both inputs are raveled and the result is the table `(wavelengths, temperatures)`
    with length-1 axes squeezed (a float for one of each). Defaults: CIE 015:2018's
    c1 = 3.74177185e-16 W·m² and c2 = 1.4388e-2 m·K, n = 1 (colour's c1 is 3.741771e-16, its
    2000 CODATA value, 2.3·10⁻⁷ lower). A wavelength or temperature that is not finite and positive
    gives NaN there (colour raises for a wavelength ≤ 0 or NaN, and gives ∞ for T = ∞).

    Examples
    --------
    >>> import chromata
    >>> round(float(chromata.planck_law(500e-9, 5500)) / 1e13, 6)  # W·sr⁻¹·m⁻³
    2.047271
    """
    values = _core.planck_law(_ravel(wavelength, "wavelength"), _ravel(temperature, "temperature"), float(c1), float(c2), float(n))
    return _squeeze(values)


#: colour-science's other name for `planck_law`.
blackbody_spectral_radiance = planck_law


def _squeeze(values: NDArray[np.float64]) -> NDArray[np.float64] | float:
    out = np.squeeze(values)
    return float(out) if out.ndim == 0 else out


def rayleigh_jeans_law(wavelength: ArrayLike, temperature: ArrayLike) -> NDArray[np.float64] | float:
    """The Rayleigh–Jeans law, Planck's law in the limit of long wavelengths: 2ck_BT/λ⁴ in
    W·sr⁻¹·m⁻³ at `wavelength` in metres and `temperature` in K, laid out as `planck_law`.

    c = 299 792 458 m/s and k_B = 1.380649e-23 J/K, both exact in the SI (colour-science uses
    k_B = 1.38065e-23, 7.3·10⁻⁷ higher). NaN where an input is not finite and positive.

    Examples
    --------
    >>> import chromata
    >>> round(float(chromata.rayleigh_jeans_law(500e-9, 5500)) / 1e14, 5)
    7.28478
    """
    return _squeeze(_core.rayleigh_jeans_law(_ravel(wavelength, "wavelength"), _ravel(temperature, "temperature")))


def sd_blackbody(
    temperature: ArrayLike,
    shape: Sequence[float] | None = None,
    c1: float = CONSTANT_C1,
    c2: float = CONSTANT_C2,
    n: float = CONSTANT_N,
) -> Spectrum:
    """colour-science's `sd_blackbody`: the black body's spectral radiance in W·sr⁻¹·m⁻²·nm⁻¹ at
    `temperature` (K; an array gives a batch) on `shape` (start, end, step) in nm, default
    360–830 nm at 1 nm (colour's 360–780 nm), with `planck_law`'s constants. With the default
    constants it is `blackbody(T, wavelengths)`, value for value.

    Examples
    --------
    >>> import chromata
    >>> sd = chromata.sd_blackbody(5000, (500, 600, 50))
    >>> (sd.values / 1e4).round(3).tolist()
    [1.211, 1.271, 1.276]
    """
    w = _grid(shape)
    values = _core.blackbody(as_float64(temperature, "temperature"), w.tolist(), float(c1), float(c2), float(n))
    return Spectrum(w, values)


def sd_rayleigh_jeans(temperature: ArrayLike, shape: Sequence[float] | None = None) -> Spectrum:
    """colour-science's `sd_rayleigh_jeans`: `rayleigh_jeans_law` per nm (W·sr⁻¹·m⁻²·nm⁻¹) at
    `temperature` (K; an array gives a batch) on `shape`, default 360–830 nm at 1 nm.

    Examples
    --------
    >>> import chromata
    >>> (chromata.sd_rayleigh_jeans(5500, (500, 500, 1)).values / 1e5).round(5).tolist()
    [7.28478]
    """
    w = _grid(shape)
    t = as_float64(temperature, "temperature")
    table = _core.rayleigh_jeans_law(np.ascontiguousarray(w * 1e-9), np.ascontiguousarray(t.ravel()))
    return Spectrum(w, np.ascontiguousarray(table.T * 1e-9).reshape(t.shape + w.shape))


def sd_CIE_standard_illuminant_A(shape: Sequence[float] | None = None) -> Spectrum:
    """colour-science's `sd_CIE_standard_illuminant_A`: CIE standard illuminant A from its
    defining formula (CIE 015:2018 eq. 3.1), 100 at 560 nm, on `shape` (start, end, step) in nm,
    default 360–830 nm at 1 nm (colour's 360–780 nm). The same values as `illuminant("A", w)`.

    Examples
    --------
    >>> import chromata
    >>> chromata.sd_CIE_standard_illuminant_A((560, 560, 1)).values.tolist()
    [100.0]
    """
    return illuminant("A", _grid(shape))


def _shape(shape: Sequence[float] | None) -> tuple[float, float, float]:
    if shape is None:
        return DEFAULT_SHAPE
    try:
        start, end, step = (float(v) for v in shape)
    except (TypeError, ValueError):
        raise ValueError(f"shape must be (start, end, step) in nm, got {shape!r}") from None
    return start, end, step


def _as_illuminant(ill: Spectrum | str) -> Spectrum:
    if isinstance(ill, str):
        return illuminant(ill)
    ill = as_spectrum(ill, "illuminant")
    if ill.shape != ():
        raise ValueError(f"illuminant must be a single spectrum, got batch shape {ill.shape}")
    return ill


SD_TO_XYZ_METHODS: tuple[str, ...] = ("CIE 015", "ASTM E308")
"""The `method=` names of `sd_to_XYZ` (colour-science's `SD_TO_XYZ_METHODS`); colour's spellings
"Integration" (its name for the CIE 015 summation, `sd_to_XYZ_integration`) and "astm2015" are
taken too."""

MSDS_TO_XYZ_METHODS: tuple[str, ...] = SD_TO_XYZ_METHODS
"""The `method=` names of `msds_to_XYZ` (colour-science's `MSDS_TO_XYZ_METHODS`), as
`SD_TO_XYZ_METHODS`."""

_INTEGRATION_ALIASES = {"Integration": "CIE 015", "astm2015": "ASTM E308"}


def _integration_method(method: str) -> str:
    """The canonical integration method of a name, colour-science's spellings included."""
    key = resolve_name(method, SD_TO_XYZ_METHODS + tuple(_INTEGRATION_ALIASES), "integration method")
    return _INTEGRATION_ALIASES.get(key, key)


def sd_to_XYZ(
    sd: Spectrum,
    observer: str = "CIE 1931 2",
    illuminant: Spectrum | str | None = None,
    shape: Sequence[float] | None = None,
    *,
    scale: str = "relative",
    method: str = "CIE 015",
    k: float | None = None,
) -> NDArray[np.float64]:
    """CIE XYZ of spectra by summation (CIE 015:2018 §7), shape `sd.shape + (3,)`.

    `method="ASTM E308"` integrates measured spectra (1, 5, 10 or 20 nm) as colour labs report
    them (see `sd_to_XYZ_ASTME308`, whose defaults it uses; `shape` and `scale` do not apply).

    `k` sets the constant of X = k·Σ S(λ)·x̄(λ)·R(λ)·Δλ (CIE 015:2018 eq. 7.1) with or without
    an illuminant, in place of the normalisation (k = 683 lm/W: absolute values), the sum as the
    standard writes it; colour-science divides its k sums by 100 (its illuminants are tabulated
    to 100), so its values under an illuminant are these ÷ 100 (docs/guide.md).

    With `illuminant` (a Spectrum or a name), `sd` is a reflectance or transmittance factor and
    XYZ is scaled so the perfect reflecting diffuser has Y = 1. Without, `sd` is a light:
    `scale="relative"` (default) gives k = 1/Σȳ(λ)Δλ, so an equal-energy light of spectral value
    1 has Y = 1 (a light's white point is then `XYZ / XYZ[..., 1:2]`); `scale="absolute"` gives
    k = K_m = 683 lm/W, so radiance in W·sr⁻¹·m⁻²·nm⁻¹ yields luminance in cd/m².

    `shape=(start, end, step)` is the summation grid; default 1 nm over 360–830 nm
    (CIE 015:2018). Each spectrum is resampled onto it by its own interpolation (see
    `Spectrum.interpolation`), extended by its end values; the observer by Sprague, zero outside
    its table. NaN in a spectrum gives NaN for that spectrum.

    Examples
    --------
    >>> import chromata
    >>> chromata.sd_to_XYZ(chromata.illuminant('E')).round(6).tolist()  # Y = 1; X, Z within 4e-4 (the CMFs' areas differ)
    [1.00008, 1.0, 1.000331]
    >>> patch = chromata.Spectrum([380, 780], [0.5, 0.5], interpolation='linear')
    >>> float(chromata.sd_to_XYZ(patch, illuminant='D65')[1].round(6))  # a 50 % grey under D65
    0.5
    """
    key = _integration_method(method)
    if k is not None and scale != "relative":
        raise ValueError(f"k= replaces scale=; give one of them (scale={scale!r}, k={k!r})")
    if key == "ASTM E308":
        if shape is not None or scale != "relative":
            raise ValueError('method="ASTM E308" sums on its own grids and scales the perfect reflector to Y = 1 (or by k=); drop shape= and scale=')
        return sd_to_XYZ_ASTME308(sd, observer, illuminant, k=k)
    sd = as_spectrum(sd)
    return _core.sd_to_xyz(
        sd.wavelengths.tolist(), sd.values, sd.interpolation, observer, _illuminant_parts(illuminant), _shape(shape), scale,
        _constant(k),
    )


def _constant(k: float | None) -> float | None:
    """A normalisation constant k: None or a finite real number."""
    if k is None:
        return None
    try:
        value = float(k)
    except (TypeError, ValueError):
        raise ValueError(f"k must be a real number, got {k!r}") from None
    if not np.isfinite(value):
        raise ValueError(f"k must be finite, got {k!r}")
    return value


def _illuminant_parts(illuminant: Spectrum | str | None) -> tuple[list[float], list[float], str] | None:
    if illuminant is None:
        return None
    i = _as_illuminant(illuminant)
    return i.wavelengths.tolist(), i.values.tolist(), i.interpolation


def sd_to_XYZ_ASTME308(
    sd: Spectrum,
    observer: str = "CIE 1931 2",
    illuminant: Spectrum | str | None = None,
    use_practice_range: bool = True,
    mi_5nm_omission_method: bool = True,
    mi_20nm_interpolation_method: bool = True,
    k: float | None = None,
) -> NDArray[np.float64]:
    """XYZ (perfect reflector Y = 1) of spectra measured at 1, 5, 10 or 20 nm by ASTM E308-15,
    under `illuminant` (default equal energy), shape `sd.shape + (3,)`.

    With `k`, X = k·Σ S(λ)·x̄(λ)·R(λ)·Δλ as E308 §7.1 writes it (k = 683 lm/W and `sd` a
    spectral radiance: absolute values; the weighting-factor intervals give the same sums as
    1 nm data). colour-science's `k=` results under an illuminant are these ÷ 100, without one
    the same (docs/guide.md).

    1 nm, and 5 nm with `mi_5nm_omission_method`: summation over the practice range 360–780 nm
    (`use_practice_range=False`: the observer's whole table). 10 and 20 nm (5 nm without
    omission): ASTM E2022 weighting factors built from the 1 nm observer and illuminant, the
    factors beyond the measured range added into its ends; 20 nm with
    `mi_20nm_interpolation_method` is first interpolated to 10 nm by E308's Lagrange formulas.
    10 and 20 nm data must start and end on a multiple of 10 nm. colour-science's function has
    the same name and options (its `cmfs=` is `observer=`; it returns Y = 100).

    Examples
    --------
    >>> import numpy as np, chromata
    >>> w = np.arange(360, 790, 10)
    >>> grey = chromata.Spectrum(w, np.full(w.size, 0.5))
    >>> chromata.sd_to_XYZ_ASTME308(grey, illuminant='D65').round(6).tolist()  # a 50 % grey: Y = 0.5
    [0.475234, 0.5, 0.544415]
    >>> flat = chromata.Spectrum(w, np.full(w.size, 0.01))  # 0.01 W·sr⁻¹·m⁻²·nm⁻¹
    >>> float(chromata.sd_to_XYZ_ASTME308(flat, k=683)[1].round(3))  # luminance, cd/m²
    729.831
    """
    sd = as_spectrum(sd)
    return _core.sd_to_xyz_astm_e308(
        sd.wavelengths.tolist(), sd.values, sd.interpolation, observer, _illuminant_parts(illuminant),
        bool(use_practice_range), bool(mi_5nm_omission_method), bool(mi_20nm_interpolation_method), _constant(k),
    )


def sd_to_XYZ_integration(
    sd: Spectrum,
    observer: str = "CIE 1931 2",
    illuminant: Spectrum | str | None = None,
    k: float | None = None,
    shape: Sequence[float] | None = None,
) -> NDArray[np.float64]:
    """colour-science's name for `sd_to_XYZ(..., method="CIE 015")`: summation on `shape`
    (default 1 nm, 360–830 nm) by CIE 015:2018 §7. Values on chromata's scale (the perfect
    reflector, or an equal-energy light, at Y = 1; colour's at 100 under an illuminant).

    Examples
    --------
    >>> import chromata
    >>> patch = chromata.Spectrum([380, 780], [0.5, 0.5], interpolation='linear')
    >>> float(chromata.sd_to_XYZ_integration(patch, illuminant='D65')[1].round(6))
    0.5
    """
    return sd_to_XYZ(sd, observer, illuminant, shape, method="CIE 015", k=k)


def msds_to_XYZ(
    msds: Spectrum,
    observer: str = "CIE 1931 2",
    illuminant: Spectrum | str | None = None,
    k: float | None = None,
    method: str = "CIE 015",
    **kwargs: Any,
) -> NDArray[np.float64]:
    """colour-science's `msds_to_XYZ`: XYZ `msds.shape + (3,)` of many spectra at once, by
    `method` "CIE 015" (`sd_to_XYZ_integration`, which takes `shape=`) or "ASTM E308"
    (`msds_to_XYZ_ASTME308`, which takes its options) — `sd_to_XYZ` already takes any number of
    spectra; this is the same call under colour's name.

    Examples
    --------
    >>> import chromata
    >>> lamps = chromata.Spectrum([380, 780], [[1.0, 1.0], [0.5, 0.5]], interpolation='linear')
    >>> chromata.msds_to_XYZ(lamps, illuminant='D65')[:, 1].round(6).tolist()
    [1.0, 0.5]
    """
    key = _integration_method(method)
    if key == "ASTM E308":
        return msds_to_XYZ_ASTME308(msds, observer, illuminant, k=k, **kwargs)
    unknown = set(kwargs) - {"shape"}
    if unknown:
        raise TypeError(f'method="CIE 015" takes shape= only, not {", ".join(sorted(unknown))}')
    return sd_to_XYZ_integration(msds, observer, illuminant, k, kwargs.get("shape"))


msds_to_XYZ_integration = sd_to_XYZ_integration
"""colour-science's `msds_to_XYZ_integration`: `sd_to_XYZ_integration`, which takes any number
of spectra."""


def msds_to_XYZ_ASTME308(
    msds: Spectrum,
    observer: str = "CIE 1931 2",
    illuminant: Spectrum | str | None = None,
    use_practice_range: bool = True,
    mi_5nm_omission_method: bool = True,
    mi_20nm_interpolation_method: bool = True,
    k: float | None = None,
) -> NDArray[np.float64]:
    """`sd_to_XYZ_ASTME308` of a batch of spectra (any chromata Spectrum is one; colour's
    MultiSpectralDistributions is accepted), shape `msds.shape + (3,)`.

    Examples
    --------
    >>> import numpy as np, chromata
    >>> w = np.arange(380, 790, 20)
    >>> batch = chromata.Spectrum(w, np.stack([np.full(w.size, 0.2), np.full(w.size, 0.8)]))
    >>> chromata.msds_to_XYZ_ASTME308(batch, illuminant='D50')[:, 1].round(6).tolist()
    [0.2, 0.8]
    """
    return sd_to_XYZ_ASTME308(msds, observer, illuminant, use_practice_range, mi_5nm_omission_method, mi_20nm_interpolation_method, k)


def tristimulus_weighting_factors_ASTME2022(
    observer: str = "CIE 1931 2",
    illuminant: Spectrum | str | None = None,
    shape: Sequence[float] = (360, 780, 10),
    k: float | None = None,
) -> NDArray[np.float64]:
    """ASTM E2022-16 tristimulus weighting factors `(n, 3)` for the interval and range of
    `shape` (whole nm), from the 1 nm observer and `illuminant` (default equal energy; resampled
    to 1 nm by its own interpolation), scaled so that ΣW_y = 100 (or by `k`) as the standard's
    tables print them.

    Examples
    --------
    >>> import chromata
    >>> W = chromata.tristimulus_weighting_factors_ASTME2022('CIE 1931 2', 'A', (360, 780, 10))
    >>> W.shape, float(W[:, 1].sum().round(10))
    ((43, 3), 100.0)
    """
    start, end, step = _shape(shape)
    if step != int(step) or step < 2:
        raise ValueError(f"the interval must be a whole number of nm ≥ 2, got {step}")
    return _core.weighting_factors_astm_e2022(observer, _illuminant_parts(illuminant), start, end, int(step), _constant(k))


def lagrange_coefficients_ASTME2022(interval: int = 10, interval_type: str = "Inner") -> NDArray[np.float64]:
    """ASTM E2022-16's Lagrange interpolating coefficients for the `interval − 1` wavelengths
    inside an interval (its Table 5 at 10 nm), one row per wavelength: `"Inner"` intervals (4
    nodes, the two measured values either side and one beyond each) or `"Boundary"` ones (3
    nodes, the first and last intervals of a range).

    Examples
    --------
    >>> import chromata
    >>> chromata.lagrange_coefficients_ASTME2022(10, "Inner")[0].round(12).tolist()  # ASTM E2022-16 Table 5, r = 0.1
    [-0.0285, 0.9405, 0.1045, -0.0165]
    """
    kind = str(interval_type).lower()
    if kind not in ("inner", "boundary"):
        raise ValueError(f"interval_type must be 'Inner' or 'Boundary', got {interval_type!r}")
    if isinstance(interval, bool) or int(interval) != interval or interval < 2:
        raise ValueError(f"the interval must be a whole number of nm ≥ 2, got {interval!r}")
    return _core.lagrange_coefficients_astm_e2022(int(interval), kind == "inner")


def sd_white_point(
    sd: Spectrum, observer: str = "CIE 1931 2", shape: Sequence[float] | None = None
) -> NDArray[np.float64]:
    """The chromaticity (x, y) of a light from its spectrum, shape `sd.shape + (2,)`.

    Examples
    --------
    >>> import chromata
    >>> chromata.sd_white_point(chromata.illuminant('A')).round(4).tolist()  # CIE 015 Table T.3: (0.44758, 0.40745)
    [0.4476, 0.4074]
    """
    return XYZ_to_xy(sd_to_XYZ(sd, observer, None, shape))


def white_point(name: str, observer: str = "CIE 1931 2") -> NDArray[np.float64]:
    """The white point (x, y) of a named CIE illuminant.

    The CIE-tabulated value where there is one: A, B, C, D50, D55, D65, D75 for the 1931 2° and
    1964 10° observers from CIE 015:2004 Table T.3 (e.g. D65 2° = (0.31272, 0.32903)); FL1–FL12,
    FL3.x, HP and LED for the 2° observer from CIE 015:2004/2018 (4 decimals). Where the CIE
    tabulates none (those lamps for 10°, and the CIE 2015 observers) it is computed from the
    tabulated spectrum as the CIE computed its own: 5 nm summation over 380–780 nm. ISO 7589's
    sensitometric illuminants (tabulated at 10 nm over 350–690 nm, the printer to 560 nm) are
    integrated on their own grid by ASTM E308's weights, as colour-science's `CCS_ILLUMINANTS`.

    Examples
    --------
    >>> import chromata
    >>> chromata.white_point('D65').tolist()  # CIE 015:2004 Table T.3
    [0.31272, 0.32903]
    >>> chromata.white_point('D65', 'CIE 1964 10').tolist()
    [0.31382, 0.331]
    >>> chromata.white_point('ISO 7589 Studio Tungsten').round(6).tolist()  # colour's: 0.430944089…, 0.403585442…
    [0.430944, 0.403585]
    """
    xy = _core.tabulated_white_point(name, observer)
    if xy is not None:
        return np.array(xy)
    if _core.canonical_illuminant(name).startswith("ISO 7589"):
        return XYZ_to_xy(sd_to_XYZ(illuminant(name), observer, method="ASTM E308"))
    return sd_white_point(illuminant(name), observer, (380.0, 780.0, 5.0))


def wavelength_to_XYZ(wavelength: ArrayLike, cmfs: str | Spectrum | Any = "CIE 1931 2") -> NDArray[np.float64]:
    """colour-science's `wavelength_to_XYZ`: the tristimulus values `(..., 3)` of monochromatic
    stimuli, the colour-matching functions at `wavelength` (nm, any shape), interpolated as the
    observer's own (Sprague, CIE 167:2005, for the 1 nm CIE tables). `cmfs`: an observer name,
    or x̄ȳz̄ as a Spectrum `(3, n)` or colour's MultiSpectralDistributions. A wavelength outside
    the CMFs' range (or NaN) gives NaN there (colour raises).

    Examples
    --------
    >>> import chromata
    >>> chromata.wavelength_to_XYZ(480).round(6).tolist()  # CIE 015:2018 Table 1 at 480 nm
    [0.09564, 0.13902, 0.81295]
    """
    obs = observer(cmfs) if isinstance(cmfs, str) else as_spectrum(cmfs, "cmfs")
    if obs.shape != (3,):
        raise ValueError(f"cmfs must hold three functions (x̄, ȳ, z̄), got a batch of shape {obs.shape}")
    w = as_float64(wavelength, "wavelength")
    flat = w.ravel()
    inside = (flat >= obs.wavelengths[0]) & (flat <= obs.wavelengths[-1])  # NaN: outside
    out = np.full(flat.shape + (3,), np.nan)
    if inside.any():
        # Every wavelength evaluated where it is, by the observer's own interpolation.
        out[inside] = _core.resample_points(
            obs.wavelengths.tolist(), np.ascontiguousarray(obs.values), np.ascontiguousarray(flat[inside]), obs.interpolation, "zero"
        )
    return out.reshape(w.shape + (3,))


# -- colour-science's named collections -----------------------------------------------------


class _Named(Mapping[str, Any]):
    """A read-only mapping over chromata's canonical `names` whose items are made on first use by
    `make(name)`: a key is any spelling chromata's lookup takes (case, punctuation, colour's
    long observer names), an unknown one a KeyError naming the closest."""

    def __init__(self, names: Sequence[str], make: Any, canonical: Any, what: str) -> None:
        self._names, self._make, self._canonical, self._what = tuple(names), make, canonical, what

    def __getitem__(self, key: str) -> Any:
        if not isinstance(key, str):
            raise KeyError(key)
        try:
            name = self._canonical(key)
        except ValueError as e:
            raise KeyError(str(e)) from None
        return self._make(name)

    def __iter__(self) -> Iterator[str]:
        return iter(self._names)

    def __len__(self) -> int:
        return len(self._names)

    def __contains__(self, key: object) -> bool:
        # The name resolved, nothing made.
        if not isinstance(key, str):
            return False
        try:
            self._canonical(key)
        except ValueError:
            return False
        return True

    def __repr__(self) -> str:
        return f"<{self._what}: {', '.join(self._names)}>"


SDS_ILLUMINANTS: Mapping[str, Spectrum] = _Named(ILLUMINANTS, _tabulated_illuminant, _core.canonical_illuminant, "CIE illuminant spectra")
"""colour-science's `SDS_ILLUMINANTS`: each CIE illuminant's spectrum (`illuminant(name)`) by name,
and ISO 7589:2002's seven sensitometric illuminants ("ISO 7589 Photographic Daylight" …
"ISO 7589 Sensitometric Printer", 10 nm, resampled linearly)."""

LIGHT_SOURCES: tuple[str, ...] = tuple(_core.light_source_names())
"""The measured lamps `light_source` knows (colour-science's `SDS_LIGHT_SOURCES` keys)."""


def light_source(name: str, wavelengths: ArrayLike | None = None) -> Spectrum:
    """A measured lamp's relative spectral distribution (colour-science's `SDS_LIGHT_SOURCES`):
    the NIST CQS 7.4 spreadsheet's lamps (incandescent, fluorescent, HID, LED; Ohno & Davis
    2008), RIT's (Pointer 1980's data) and the Kinoton 75P projector lamp (`LIGHT_SOURCES`),
    380–780 nm; resampled linearly; with `wavelengths`, on that grid with its end values beyond
    the data.

    Examples
    --------
    >>> import chromata
    >>> lamp = chromata.light_source("F32T8/TL841 (Triphosphor)")
    >>> round(float(chromata.colour_quality_scale(lamp)), 1)  # NIST CQS 9.0 Qa
    84.9
    """
    wl_arg = None if wavelengths is None else as_wavelengths(wavelengths).tolist()
    _, wl, values, method = _core.light_source(name, wl_arg)
    return Spectrum(wl, values, method)


SDS_LIGHT_SOURCES: Mapping[str, Spectrum] = _Named(LIGHT_SOURCES, light_source, _core.canonical_light_source, "measured lamp spectra")
"""colour-science's `SDS_LIGHT_SOURCES`: each measured lamp's spectrum (`light_source(name)`) by name."""

MSDS_CMFS: Mapping[str, Spectrum] = _Named(OBSERVERS, observer, _core.canonical_observer, "CIE standard observers")
"""colour-science's `MSDS_CMFS` for the CIE standard observers: x̄ȳz̄ `(3, n)` by name (chromata's,
colour's "CIE 1931 2 Degree Standard Observer", or its aliases "cie_2_1931", "cie_10_1964").
The cone fundamentals and RGB CMFs colour also files there are not included."""

MSDS_CMFS_STANDARD_OBSERVER: Mapping[str, Spectrum] = MSDS_CMFS
"""colour-science's `MSDS_CMFS_STANDARD_OBSERVER`: the CIE standard observers, as `MSDS_CMFS`."""


def matching_functions(name: str) -> Spectrum:
    """A set of cone fundamentals or of RGB colour-matching functions, values `(3, n)` (l̄m̄s̄ or
    r̄ḡb̄), Sprague-interpolated as colour-science's: Stockman & Sharpe's 2° and 10° cone
    fundamentals (390–830 nm, 1 nm; CIE 170-1's), Smith & Pokorny 1975 (380–780 nm, 5 nm),
    Wright & Guild's 1931 2°, Stiles & Burch's 1955 2° and 1959 10° RGB colour-matching functions
    (5 nm) — CVRL's tables, by colour-science's names (`MSDS_CMFS_LMS`, `MSDS_CMFS_RGB`).

    Examples
    --------
    >>> import chromata
    >>> lms = chromata.matching_functions("Stockman & Sharpe 2 Degree Cone Fundamentals")
    >>> lms.shape, float(lms.values.max().round(3))  # CVRL's fundamentals peak at 1
    ((3,), 1.0)
    """
    _, _, wl, values = _core.matching_functions(name)
    return Spectrum(wl, values, "sprague")


MSDS_CMFS_LMS: Mapping[str, Spectrum] = _Named(
    tuple(_core.matching_function_names("LMS")), matching_functions, _core.canonical_matching_functions, "cone fundamentals"
)
"""colour-science's `MSDS_CMFS_LMS`: the cone fundamentals (`matching_functions`) by name."""

MSDS_CMFS_RGB: Mapping[str, Spectrum] = _Named(
    tuple(_core.matching_function_names("RGB")), matching_functions, _core.canonical_matching_functions, "RGB colour-matching functions"
)
"""colour-science's `MSDS_CMFS_RGB`: the RGB colour-matching functions (`matching_functions`) by name."""


def _cmf_transformation(wavelength: ArrayLike, which: str) -> NDArray[np.float64]:
    w = as_float64(wavelength, "wavelength")
    return np.asarray(_core.cmf_transformation(np.ascontiguousarray(w.reshape(-1)), which)).reshape(w.shape + (3,))


def RGB_2_degree_cmfs_to_XYZ_2_degree_cmfs(wavelength: ArrayLike) -> NDArray[np.float64]:
    """The CIE 1931 2° x̄ȳz̄ `(..., 3)` at `wavelength` from Wright & Guild's 1931 r̄ḡb̄ and the
    CIE 1924 V(λ), by CIE 1931's transformation (380–780 nm; NaN outside).

    Examples
    --------
    >>> import chromata
    >>> chromata.RGB_2_degree_cmfs_to_XYZ_2_degree_cmfs(700).round(4).tolist()  # CIE 1931: 0.011359, 0.004102, 0
    [0.0114, 0.0041, 0.0]
    """
    return _cmf_transformation(wavelength, "RGB 2 to XYZ 2")


def RGB_10_degree_cmfs_to_XYZ_10_degree_cmfs(wavelength: ArrayLike) -> NDArray[np.float64]:
    """The CIE 1964 10° x̄ȳz̄ `(..., 3)` at `wavelength` from Stiles & Burch's 1959 10° r̄ḡb̄ by CIE
    015's matrix (390–830 nm; NaN outside).

    Examples
    --------
    >>> import chromata
    >>> chromata.RGB_10_degree_cmfs_to_XYZ_10_degree_cmfs(700)[:2].round(4).tolist()  # CIE 1964: 0.009577, 0.003718
    [0.0096, 0.0038]
    """
    return _cmf_transformation(wavelength, "RGB 10 to XYZ 10")


def RGB_10_degree_cmfs_to_LMS_10_degree_cmfs(wavelength: ArrayLike) -> NDArray[np.float64]:
    """Stockman & Sharpe's 10° l̄m̄s̄ `(..., 3)` at `wavelength` from Stiles & Burch's 1959 10°
    r̄ḡb̄ (Stockman & Sharpe 2000's matrix; s̄ = 0 above 505 nm; 390–830 nm, NaN outside).

    Examples
    --------
    >>> import chromata
    >>> chromata.RGB_10_degree_cmfs_to_LMS_10_degree_cmfs(700).round(4).tolist()
    [0.0053, 0.0003, 0.0]
    """
    return _cmf_transformation(wavelength, "RGB 10 to LMS 10")


def LMS_2_degree_cmfs_to_XYZ_2_degree_cmfs(wavelength: ArrayLike) -> NDArray[np.float64]:
    """The CIE 2015 2° x̄ȳz̄ `(..., 3)` at `wavelength` from Stockman & Sharpe's 2° cone
    fundamentals by CIE 170-2:2015's matrix (390–830 nm; NaN outside).

    Examples
    --------
    >>> import chromata
    >>> chromata.LMS_2_degree_cmfs_to_XYZ_2_degree_cmfs(700).round(4).tolist()  # the CIE 2015 2° observer's values
    [0.011, 0.0042, 0.0]
    """
    return _cmf_transformation(wavelength, "LMS 2 to XYZ 2")


def LMS_10_degree_cmfs_to_XYZ_10_degree_cmfs(wavelength: ArrayLike) -> NDArray[np.float64]:
    """The CIE 2015 10° x̄ȳz̄ `(..., 3)` at `wavelength` from Stockman & Sharpe's 10° cone
    fundamentals by CIE 170-2:2015's matrix (390–830 nm; NaN outside).

    Examples
    --------
    >>> import chromata
    >>> chromata.LMS_10_degree_cmfs_to_XYZ_10_degree_cmfs(700).round(4).tolist()  # the CIE 2015 10° observer's values
    [0.0098, 0.0038, 0.0]
    """
    return _cmf_transformation(wavelength, "LMS 10 to XYZ 10")


def _white_points(observer_name: str) -> Mapping[str, NDArray[np.float64]]:
    return _Named(ILLUMINANTS, lambda name: white_point(name, observer_name), _core.canonical_illuminant, f"white points, {observer_name}")


CCS_ILLUMINANTS: Mapping[str, Mapping[str, NDArray[np.float64]]] = _Named(
    OBSERVERS, _white_points, _core.canonical_observer, "illuminant chromaticities by observer"
)
"""colour-science's `CCS_ILLUMINANTS`: `white_point(name, observer)` as
`CCS_ILLUMINANTS[observer][name]`. The values are the CIE's tabulated ones (CIE 015:2004 Table
T.3: D65 2° = (0.31272, 0.32903)), where colour files sRGB's rounded (0.3127, 0.3290) for D65."""


_PUBLISHED_OBSERVERS = ("CIE 1931 2", "CIE 1964 10")


def _published_observer(key: str) -> str:
    """The canonical name of the CIE 1931 2° or 1964 10° observer, the two the published
    tables have; ValueError for any other."""
    name: str = _core.canonical_observer(key)
    if name not in _PUBLISHED_OBSERVERS:
        raise ValueError(f"published for the CIE 1931 2 and CIE 1964 10 observers only, not {name!r}")
    return name


def _light_source_chromaticities(observer_name: str) -> Mapping[str, NDArray[np.float64]]:
    def make(name: str) -> NDArray[np.float64]:
        xy = _core.light_source_chromaticity(name, observer_name)
        assert xy is not None  # every lamp is published for both observers (tested in the core)
        return np.array(xy)

    return _Named(LIGHT_SOURCES, make, _core.canonical_light_source, f"lamp chromaticities, {observer_name}")


CCS_LIGHT_SOURCES: Mapping[str, Mapping[str, NDArray[np.float64]]] = _Named(
    _PUBLISHED_OBSERVERS, _light_source_chromaticities, _published_observer, "lamp chromaticities by observer"
)
"""colour-science's `CCS_LIGHT_SOURCES`: each measured lamp's (x, y) as its source publishes it
(the RIT and NIST CQS 7.4 spreadsheets), `CCS_LIGHT_SOURCES[observer][lamp]`, for the CIE 1931
2° and 1964 10° observers. The sources summed the spectra (`SDS_LIGHT_SOURCES`) over 380–780 nm
at 5 nm: the same sums here give these values to 4e-5, where chromata's CIE 015 integration
(the spectra extended to 360–830 nm) differs by up to 3e-4."""


def _daylight_basis_function(name: str) -> Spectrum:
    wl, values = _core.daylight_basis()
    return Spectrum(wl, values[("S0", "S1", "S2").index(name)], "linear", _owned=True)


SDS_BASIS_FUNCTIONS_CIE_ILLUMINANT_D_SERIES: Mapping[str, Spectrum] = _Named(
    ("S0", "S1", "S2"),
    _daylight_basis_function,
    lambda key: resolve_name(key, ("S0", "S1", "S2"), "daylight basis function"),
    "the CIE daylight basis",
)
"""colour-science's `SDS_BASIS_FUNCTIONS_CIE_ILLUMINANT_D_SERIES`: the CIE daylight basis S0,
S1, S2 (CIE 015:2018 Table 6, 300–830 nm at 5 nm), the spectra `daylight` combines; linearly
interpolated, as chromata resamples the D series."""

SPECTRAL_SHAPE_ASTME308: tuple[float, float, float] = (360.0, 780.0, 1.0)
"""ASTM E308's practice range and the 1 nm interval (colour-science's `SPECTRAL_SHAPE_ASTME308`)."""


def _tabulated_tristimulus(observer_name: str) -> Mapping[str, NDArray[np.float64]]:
    def canonical(key: str) -> str:
        name: str = _core.canonical_illuminant(key)
        if name not in names:
            raise ValueError(f"CIE 015:2018 tabulates the tristimulus values of {', '.join(names)} only, not {name!r}")
        return name

    names = tuple(_core.tabulated_tristimulus_names())
    return _Named(names, lambda name: np.array(_core.tabulated_tristimulus(name, observer_name)), canonical, f"illuminant XYZ, {observer_name}")


TVS_ILLUMINANTS: Mapping[str, Mapping[str, NDArray[np.float64]]] = _Named(
    _PUBLISHED_OBSERVERS, _tabulated_tristimulus, _published_observer, "illuminant tristimulus values by observer"
)
"""colour-science's `TVS_ILLUMINANTS`: CIE 015:2018 Table 4's XYZ (Y = 100, two decimals) of A,
C, D50, D55, D65 and D75 for the CIE 1931 2° and 1964 10° observers,
`TVS_ILLUMINANTS[observer][name]` — the CIE's sums of its 5 nm tables over 380–780 nm (e.g. D65
2° = (95.04, 100, 108.88), where the 1 nm integration gives 95.047, 108.883)."""


# -- chromaticity ----------------------------------------------------------------------------


def XYZ_to_xy(XYZ: ArrayLike) -> NDArray[np.float64]:
    """CIE XYZ `(..., 3)` → chromaticity xy `(..., 2)`. Black (X+Y+Z = 0) gives NaN.

    Examples
    --------
    >>> import chromata
    >>> chromata.XYZ_to_xy([0.95047, 1.0, 1.08883]).round(4).tolist()
    [0.3127, 0.329]
    >>> chromata.XYZ_to_xy([0.0, 0.0, 0.0]).tolist()  # black has no chromaticity
    [nan, nan]
    """
    return _core.xyz_to_xy(as_float64(XYZ, "XYZ"))


def xy_to_XYZ(xy: ArrayLike) -> NDArray[np.float64]:
    """Chromaticity xy `(..., 2)` → XYZ `(..., 3)` with Y = 1. y = 0 gives NaN.

    Examples
    --------
    >>> import chromata
    >>> chromata.xy_to_XYZ([0.3127, 0.3290]).round(5).tolist()  # Y = 1
    [0.95046, 1.0, 1.08906]
    """
    return _core.xy_to_xyz(as_float64(xy, "xy"))


def XYZ_to_xyY(XYZ: ArrayLike) -> NDArray[np.float64]:
    """CIE XYZ → xyY. Black gives NaN chromaticity (and Y = 0).

    Examples
    --------
    >>> import chromata
    >>> chromata.XYZ_to_xyY([0.2, 0.4, 0.4]).round(4).tolist()
    [0.2, 0.4, 0.4]
    """
    return _core.xyz_to_xyy(as_float64(XYZ, "XYZ"))


def xyY_to_XYZ(xyY: ArrayLike) -> NDArray[np.float64]:
    """xyY → CIE XYZ. y = 0 gives NaN.

    Examples
    --------
    >>> import chromata
    >>> chromata.xyY_to_XYZ([0.25, 0.5, 0.4]).round(4).tolist()
    [0.2, 0.4, 0.2]
    """
    return _core.xyy_to_xyz(as_float64(xyY, "xyY"))


def xy_to_uv(xy: ArrayLike) -> NDArray[np.float64]:
    """xy → CIE 1960 UCS uv: u = 4x/(−2x+12y+3), v = 6y/(−2x+12y+3).

    Examples
    --------
    >>> import chromata
    >>> chromata.xy_to_uv([0.3127, 0.3290]).round(5).tolist()  # CIE 1960 UCS
    [0.19783, 0.31221]
    """
    return _core.xy_to_uv(as_float64(xy, "xy"))


def uv_to_xy(uv: ArrayLike) -> NDArray[np.float64]:
    """CIE 1960 UCS uv → xy: x = 3u/(2u−8v+4), y = 2v/(2u−8v+4).

    Examples
    --------
    >>> import chromata
    >>> chromata.uv_to_xy([0.19783, 0.31221]).round(4).tolist()
    [0.3127, 0.329]
    """
    return _core.uv_to_xy(as_float64(uv, "uv"))


def XYZ_to_uv(XYZ: ArrayLike) -> NDArray[np.float64]:
    """XYZ → CIE 1960 UCS uv: u = 4X/(X+15Y+3Z), v = 6Y/(X+15Y+3Z).

    Examples
    --------
    >>> import chromata
    >>> chromata.XYZ_to_uv([0.95047, 1.0, 1.08883]).round(5).tolist()
    [0.19784, 0.31222]
    """
    return _core.xyz_to_uv(as_float64(XYZ, "XYZ"))


def xy_to_upvp(xy: ArrayLike) -> NDArray[np.float64]:
    """xy → CIE 1976 UCS u′v′: u′ = 4x/(−2x+12y+3), v′ = 9y/(−2x+12y+3).

    Examples
    --------
    >>> import chromata
    >>> chromata.xy_to_upvp([0.3127, 0.3290]).round(5).tolist()  # CIE 1976 UCS: v′ = 1.5 v
    [0.19783, 0.46832]
    """
    return _core.xy_to_upvp(as_float64(xy, "xy"))


def upvp_to_xy(upvp: ArrayLike) -> NDArray[np.float64]:
    """CIE 1976 UCS u′v′ → xy: x = 9u′/(6u′−16v′+12), y = 4v′/(6u′−16v′+12).

    Examples
    --------
    >>> import chromata
    >>> chromata.upvp_to_xy([0.19783, 0.46832]).round(4).tolist()
    [0.3127, 0.329]
    """
    return _core.upvp_to_xy(as_float64(upvp, "u'v'"))


def XYZ_to_upvp(XYZ: ArrayLike) -> NDArray[np.float64]:
    """XYZ → CIE 1976 UCS u′v′.

    Examples
    --------
    >>> import chromata
    >>> chromata.XYZ_to_upvp([0.95047, 1.0, 1.08883]).round(5).tolist()
    [0.19784, 0.46834]
    """
    return _core.xyz_to_upvp(as_float64(XYZ, "XYZ"))


xy_to_Luv_uv = xy_to_upvp
"""colour-science's name for `xy_to_upvp`."""
Luv_uv_to_xy = upvp_to_xy
"""colour-science's name for `upvp_to_xy`."""


# -- CIELAB ----------------------------------------------------------------------------------


def _white_XYZ(white: Any) -> list[float]:
    if white is None:
        white = "D65"
    if isinstance(white, str):
        return list(_named_white_XYZ(white))
    return _white_XYZ_of(white)


@functools.lru_cache(maxsize=64)
def _named_white_XYZ(name: str) -> tuple[float, ...]:
    # The tables do not change: a name's white is looked up once (2.5 µs a call before).
    return tuple(_white_XYZ_of(white_point(name)))


def _white_XYZ_of(white: Any) -> list[float]:
    w = as_float64(white, "white").ravel()
    if w.shape == (2,):
        w = xy_to_XYZ(w)
    if w.shape != (3,):
        raise ValueError(f"white must be an illuminant name, xy (2,) or XYZ (3,), got shape {np.shape(white)}")
    return [float(v) for v in w]


def XYZ_to_Lab(XYZ: ArrayLike, white: ArrayLike | str | None = None) -> NDArray[np.float64]:
    """CIE XYZ → CIE 1976 L*a*b* (CIE 015:2018 §8.2.1) relative to `white`.

    `white`: an illuminant name, xy `(2,)` (taken with Y = 1) or XYZ `(3,)` on the same scale as
    `XYZ`; default the CIE D65 2° white point (0.31272, 0.32903), Y = 1. XYZ that looks
    0–100-scaled against a Y = 1 white (colour-science's scale) is warned about.

    Examples
    --------
    >>> import chromata
    >>> chromata.XYZ_to_Lab(chromata.xy_to_XYZ(chromata.white_point('D65'))).round(6).tolist()  # the white: L* = 100
    [100.0, 0.0, 0.0]
    >>> round(float(chromata.XYZ_to_Lab([0.18, 0.18, 0.18], white=[1.0, 1.0, 1.0])[0]), 2)  # 18 % grey: L* = 116·0.18^(1/3) − 16
    49.5
    """
    a, w = as_float64(XYZ, "XYZ"), _white_XYZ(white)
    warn_if_percent_scale(a, w[1], "XYZ_to_Lab")
    return _core.xyz_to_lab(a, w)


def Lab_to_XYZ(Lab: ArrayLike, white: ArrayLike | str | None = None) -> NDArray[np.float64]:
    """CIE 1976 L*a*b* → CIE XYZ relative to `white` (see `XYZ_to_Lab`).

    Examples
    --------
    >>> import chromata
    >>> chromata.Lab_to_XYZ([100.0, 0.0, 0.0], 'D50').round(5).tolist()  # the D50 white, Y = 1
    [0.96419, 1.0, 0.82514]
    """
    return _core.lab_to_xyz(as_float64(Lab, "Lab"), _white_XYZ(white))


JND_CIE1976: float = 2.3
"""The just-noticeable colour difference in ΔE*ab (CIE 1976), 2.3 (Mahy, Van Eycken &
Oosterlinck 1994, "Evaluation of uniform color spaces developed after the adoption of CIELAB
and CIELUV", Color Res. Appl. 19(2)), as colour-science's `JND_CIE1976`."""


def delta_E(
    Lab1: ArrayLike, Lab2: ArrayLike, method: str = "CIE 2000", *, textiles: bool = False
) -> NDArray[np.float64]:
    """Colour difference between L*a*b* colours (broadcast against each other).

    `method`: "CIE 2000" (CIEDE2000, CIE 142-2001, as in Sharma, Wu & Dalal 2005), "CIE 1976"
    (Euclidean ΔE*ab) or "CIE 1994" (CIE 116-1995; graphic-arts weights, or textile weights with
    `textiles=True`; Lab1 is the reference). Returns shape `(...)`.

    Examples
    --------
    >>> import chromata
    >>> # Sharma, Wu & Dalal (2005), Table 1, pair 1: ΔE00 = 2.0425
    >>> float(chromata.delta_E([50.0, 2.6772, -79.7751], [50.0, 0.0, -82.7485], 'CIE 2000').round(4))
    2.0425
    >>> float(chromata.delta_E([50.0, 0.0, 0.0], [50.0, 3.0, 4.0], 'CIE 1976'))
    5.0
    """
    a = as_float64(Lab1, "Lab1")
    b = as_float64(Lab2, "Lab2")
    if a.shape[-1:] != (3,) or b.shape[-1:] != (3,):
        raise ValueError(f"Lab1 and Lab2 must have shape (..., 3), got {a.shape} and {b.shape}")
    a, b = broadcast_pair(a, b, "Lab1 and Lab2")
    result = _core.delta_e(np.ascontiguousarray(a), np.ascontiguousarray(b), method, textiles)
    return result


# -- more chromaticity, CIELUV, CIE 1964 U*V*W*, LCh -----------------------------------------


# -- CIE 1960 UCS (colour-science's names) ---------------------------------------------------


def XYZ_to_UCS(XYZ: ArrayLike) -> NDArray[np.float64]:
    """CIE XYZ → CIE 1960 UCS UVW (MacAdam 1937; CIE 015:2018 §8.1): U = ⅔X, V = Y,
    W = (−X + 3Y + Z)/2.

    Examples
    --------
    >>> import chromata
    >>> chromata.XYZ_to_UCS([0.3, 0.6, 0.9]).round(6).tolist()
    [0.2, 0.6, 1.2]
    """
    return _core.xyz_to_ucs(as_float64(XYZ, "XYZ"))


def UCS_to_XYZ(UVW: ArrayLike) -> NDArray[np.float64]:
    """CIE 1960 UCS UVW → CIE XYZ: X = 3U/2, Y = V, Z = 3U/2 − 3V + 2W.

    Examples
    --------
    >>> import chromata
    >>> chromata.UCS_to_XYZ([0.2, 0.6, 1.2]).round(6).tolist()
    [0.3, 0.6, 0.9]
    """
    return _core.ucs_to_xyz(as_float64(UVW, "UVW"))


def UCS_to_uv(UVW: ArrayLike) -> NDArray[np.float64]:
    """CIE 1960 UCS UVW → uv: u = U/(U + V + W), v = V/(U + V + W); a zero sum gives NaN.

    Examples
    --------
    >>> import chromata
    >>> chromata.UCS_to_uv([0.2, 0.6, 1.2]).round(6).tolist()
    [0.1, 0.3]
    """
    return _core.ucs_to_uv(as_float64(UVW, "UVW"))


def uv_to_UCS(uv: ArrayLike, V: float = 1.0) -> NDArray[np.float64]:
    """CIE 1960 uv → UCS UVW at luminance `V`: U = V·u/v, W = −V·(u + v − 1)/v; v = 0 gives NaN.

    Examples
    --------
    >>> import chromata
    >>> chromata.uv_to_UCS([0.1, 0.3], V=0.6).round(6).tolist()
    [0.2, 0.6, 1.2]
    """
    return _core.uv_to_ucs(as_float64(uv, "uv"), float(V))


def XYZ_to_CIE1960UCS(XYZ: ArrayLike) -> NDArray[np.float64]:
    """CIE XYZ → CIE 1960 uvV: the chromaticity uv and V = Y (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> chromata.XYZ_to_CIE1960UCS([0.3, 0.6, 0.9]).round(6).tolist()
    [0.1, 0.3, 0.6]
    """
    return _core.xyz_to_uvv(as_float64(XYZ, "XYZ"))


def CIE1960UCS_to_XYZ(uvV: ArrayLike) -> NDArray[np.float64]:
    """CIE 1960 uvV → CIE XYZ, the inverse of `XYZ_to_CIE1960UCS`.

    Examples
    --------
    >>> import chromata
    >>> chromata.CIE1960UCS_to_XYZ([0.1, 0.3, 0.6]).round(6).tolist()
    [0.3, 0.6, 0.9]
    """
    return _core.uvv_to_xyz(as_float64(uvV, "uvV"))


#: colour-science's names of `uv_to_xy` and `xy_to_uv` (CIE 1960 uv).
UCS_uv_to_xy = uv_to_xy
xy_to_UCS_uv = xy_to_uv


def xy_to_z(xy: ArrayLike) -> NDArray[np.float64]:
    """The third chromaticity coordinate z = 1 − x − y (CIE 015:2018 eq. 7.3), shape `(...)`.

    Examples
    --------
    >>> import chromata
    >>> float(chromata.xy_to_z([0.3127, 0.3290]).round(4))
    0.3583
    """
    return _core.xy_to_z(as_float64(xy, "xy"))


def xyY_to_xy(xyY: ArrayLike) -> NDArray[np.float64]:
    """xyY `(..., 3)` → xy `(..., 2)`; xy given is returned as it is (as colour-science).

    Examples
    --------
    >>> import chromata
    >>> chromata.xyY_to_xy([0.3127, 0.3290, 0.5]).tolist()
    [0.3127, 0.329]
    """
    a = as_float64(xyY, "xyY")
    if a.shape[-1:] == (2,):
        return np.array(a, dtype=np.float64)
    return _core.xyy_to_xy(a)


def xy_to_xyY(xy: ArrayLike, Y: float = 1.0) -> NDArray[np.float64]:
    """xy `(..., 2)` → xyY `(..., 3)` with luminance `Y`; xyY given is returned as it is.

    Examples
    --------
    >>> import chromata
    >>> chromata.xy_to_xyY([0.3127, 0.3290], Y=0.18).tolist()
    [0.3127, 0.329, 0.18]
    """
    a = as_float64(xy, "xy")
    if a.shape[-1:] == (3,):
        return np.array(a, dtype=np.float64)
    return _core.xy_to_xyy(a, float(Y))


def Lab_to_LCHab(Lab: ArrayLike) -> NDArray[np.float64]:
    """CIE L*a*b* → L*C*ab h_ab (CIE 015:2018 §8.2.1): chroma and hue angle in degrees, [0, 360).

    Examples
    --------
    >>> import chromata
    >>> chromata.Lab_to_LCHab([50.0, 3.0, 4.0]).round(6).tolist()
    [50.0, 5.0, 53.130102]
    """
    return _core.lab_to_lch(as_float64(Lab, "Lab"))


def LCHab_to_Lab(LCHab: ArrayLike) -> NDArray[np.float64]:
    """L*C*ab h_ab (hue in degrees) → CIE L*a*b*.

    Examples
    --------
    >>> import chromata
    >>> chromata.LCHab_to_Lab([50.0, 5.0, 53.130102354]).round(6).tolist()
    [50.0, 3.0, 4.0]
    """
    return _core.lch_to_lab(as_float64(LCHab, "LCHab"))


def XYZ_to_Luv(XYZ: ArrayLike, white: ArrayLike | str | None = None) -> NDArray[np.float64]:
    """CIE XYZ → CIE 1976 L*u*v* (CIE 015:2018 §8.2.2) relative to `white` (as `XYZ_to_Lab`).

    Black gives (0, 0, 0): u* and v* are 13 L* × a chromaticity difference, and L* = 0.

    Examples
    --------
    >>> import chromata
    >>> # colour-science's test vector (its D65 white 0.3127, 0.3290): 41.5279, 96.8363, 17.7521
    >>> chromata.XYZ_to_Luv([0.20654008, 0.12197225, 0.05136952], white=[0.3127, 0.3290]).round(4).tolist()
    [41.5279, 96.8363, 17.7521]
    """
    a, w = as_float64(XYZ, "XYZ"), _white_XYZ(white)
    warn_if_percent_scale(a, w[1], "XYZ_to_Luv")
    return _core.xyz_to_luv(a, w)


def Luv_to_XYZ(Luv: ArrayLike, white: ArrayLike | str | None = None) -> NDArray[np.float64]:
    """CIE 1976 L*u*v* → CIE XYZ relative to `white` (see `XYZ_to_Luv`).

    Examples
    --------
    >>> import chromata
    >>> chromata.Luv_to_XYZ([41.52787529, 96.83626054, 17.75210149], white=[0.3127, 0.3290]).round(6).tolist()
    [0.20654, 0.121972, 0.05137]
    """
    return _core.luv_to_xyz(as_float64(Luv, "Luv"), _white_XYZ(white))


def XYZ_to_Jzazbz(XYZ_D65: ArrayLike) -> NDArray[np.float64]:
    """CIE XYZ (D65, absolute: cd/m²) → Jzazbz (Safdar, Cui, Kim & Luo 2017), colour-science's
    `XYZ_to_Jzazbz`: the cone signals by the SMPTE ST 2084 inverse EOTF with the paper's
    m₂ = 1.7·2523/32, then the opponent matrix and J's compression. Negative values continue
    by sign-preserving powers. The model is made for luminances up to PQ's 10 000 cd/m²: far
    beyond (~10⁶ cd/m²) its lightness compression passes its pole and J turns negative, as in
    colour's; NaN and infinite values give NaN.

    Examples
    --------
    >>> import chromata
    >>> chromata.XYZ_to_Jzazbz([0.20654008, 0.12197225, 0.05136952]).round(8).tolist()  # colour's: 0.0053504…, 0.0092430…, 0.0052600…
    [0.00535048, 0.00924302, 0.00526007]
    """
    return _core.uniform_space(as_float64(XYZ_D65, "XYZ"), "XYZ to Jzazbz")


def Jzazbz_to_XYZ(Jzazbz: ArrayLike) -> NDArray[np.float64]:
    """Jzazbz → CIE XYZ (D65, absolute), the inverse of `XYZ_to_Jzazbz` (a negative cone signal
    is clamped to 0, as the ST 2084 EOTF does).

    Examples
    --------
    >>> import chromata
    >>> xyz = chromata.Jzazbz_to_XYZ(chromata.XYZ_to_Jzazbz([0.20654008, 0.12197225, 0.05136952]))
    >>> xyz.round(8).tolist()
    [0.20654008, 0.12197225, 0.05136952]
    """
    return _core.uniform_space(as_float64(Jzazbz, "Jzazbz"), "Jzazbz to XYZ")


def XYZ_to_Oklab(XYZ: ArrayLike) -> NDArray[np.float64]:
    """CIE XYZ (D65, white Y = 1) → Oklab (Ottosson 2020), colour-science's `XYZ_to_Oklab`:
    M₁, the (sign-preserving) cube root, M₂.

    Examples
    --------
    >>> import chromata
    >>> chromata.XYZ_to_Oklab([0.20654008, 0.12197225, 0.05136952]).round(7).tolist()  # colour's: 0.5163401…, 0.154695…, 0.0628957…
    [0.5163402, 0.154695, 0.0628958]
    """
    return _core.uniform_space(as_float64(XYZ, "XYZ"), "XYZ to Oklab")


def Oklab_to_XYZ(Lab: ArrayLike) -> NDArray[np.float64]:
    """Oklab → CIE XYZ (D65, white Y = 1), the inverse of `XYZ_to_Oklab`.

    Examples
    --------
    >>> import chromata
    >>> chromata.Oklab_to_XYZ([0.51634019, 0.154695, 0.06289579]).round(7).tolist()  # colour's: 0.20654008, 0.12197225, 0.05136952 (rounded input)
    [0.2065401, 0.1219722, 0.0513695]
    """
    return _core.uniform_space(as_float64(Lab, "Lab"), "Oklab to XYZ")


def Luv_to_uv(Luv: ArrayLike, white: ArrayLike | str | None = None) -> NDArray[np.float64]:
    """CIE 1976 L*u*v* → the colour's CIE 1976 UCS chromaticity u′v′ `(..., 2)`; NaN for black.

    Examples
    --------
    >>> import chromata
    >>> chromata.Luv_to_uv([41.52787529, 96.83626054, 17.75210149], white=[0.3127, 0.3290]).round(6).tolist()
    [0.377202, 0.501203]
    """
    return _core.luv_to_upvp(as_float64(Luv, "Luv"), _white_XYZ(white))


def uv_to_Luv(uv: ArrayLike, white: ArrayLike | str | None = None, L: ArrayLike = 100.0) -> NDArray[np.float64]:
    """A CIE 1976 UCS u′v′ `(..., 2)` at lightness `L` (default 100) → L*u*v* relative to `white`.

    Examples
    --------
    >>> import chromata
    >>> chromata.uv_to_Luv([0.37720213, 0.50120264], white=[0.3127, 0.3290], L=41.52787529).round(4).tolist()
    [41.5279, 96.8363, 17.7521]
    """
    a = as_float64(uv, "u'v'")
    if a.shape[-1:] != (2,):
        raise ValueError(f"uv must have shape (..., 2), got {a.shape}")
    lightness = as_float64(L, "L")
    try:
        a, lightness = np.broadcast_arrays(a, lightness[..., None])
    except ValueError:
        raise ValueError(f"uv {a.shape} and L {lightness.shape} do not broadcast") from None
    stacked = np.concatenate([a, lightness[..., :1]], axis=-1)
    return _core.upvp_l_to_luv(stacked, _white_XYZ(white))


def Luv_to_LCHuv(Luv: ArrayLike) -> NDArray[np.float64]:
    """CIE L*u*v* → L*C*uv h_uv (CIE 015:2018 §8.2.2): chroma and hue angle in degrees, [0, 360).

    Examples
    --------
    >>> import chromata
    >>> chromata.Luv_to_LCHuv([50.0, 0.0, -2.0]).round(6).tolist()
    [50.0, 2.0, 270.0]
    """
    return _core.lab_to_lch(as_float64(Luv, "Luv"))


def LCHuv_to_Luv(LCHuv: ArrayLike) -> NDArray[np.float64]:
    """L*C*uv h_uv (hue in degrees) → CIE L*u*v*.

    Examples
    --------
    >>> import chromata
    >>> chromata.LCHuv_to_Luv([50.0, 2.0, 270.0]).round(6).tolist()
    [50.0, -0.0, -2.0]
    """
    return _core.lch_to_lab(as_float64(LCHuv, "LCHuv"))


def XYZ_to_UVW(XYZ: ArrayLike, white: ArrayLike | str | None = None) -> NDArray[np.float64]:
    """CIE XYZ → CIE 1964 U*V*W* relative to `white` (the space of CIE 13.3's colour rendering).

    W* = 25 Y^(1/3) − 17 with Y on the white's 0–100 scale: here Y is taken relative to the
    white's Y, so XYZ and `white` share a scale (0–1 with the default Y = 1 white). colour-science
    takes 0–100 XYZ with an xy white instead; see the guide's table.

    Examples
    --------
    >>> import chromata
    >>> # colour-science's test vector: XYZ/100 against D65 (0.3127, 0.3290) → 94.5504, 11.5554, 40.5476
    >>> chromata.XYZ_to_UVW([0.20654008, 0.12197225, 0.05136952], white=[0.3127, 0.3290]).round(4).tolist()
    [94.5504, 11.5554, 40.5476]
    """
    a, w = as_float64(XYZ, "XYZ"), _white_XYZ(white)
    warn_if_percent_scale(a, w[1], "XYZ_to_UVW")
    return _core.xyz_to_uvw(a, w)


def UVW_to_XYZ(UVW: ArrayLike, white: ArrayLike | str | None = None) -> NDArray[np.float64]:
    """CIE 1964 U*V*W* → CIE XYZ on the scale of `white` (see `XYZ_to_UVW`).

    Examples
    --------
    >>> import chromata
    >>> chromata.UVW_to_XYZ([94.55035725, 11.55536523, 40.54757405], white=[0.3127, 0.3290]).round(6).tolist()
    [0.20654, 0.121972, 0.05137]
    """
    return _core.uvw_to_xyz(as_float64(UVW, "UVW"), _white_XYZ(white))


# -- dominant wavelength and purity (CIE 015:2018 §9) -----------------------------------------


def _xy_pair(xy: ArrayLike, xy_n: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    a, b = as_float64(xy, "xy"), as_float64(xy_n, "xy_n")
    if a.shape[-1:] != (2,) or b.shape[-1:] != (2,):
        raise ValueError(f"xy and xy_n must have shape (..., 2), got {a.shape} and {b.shape}")
    a, b = broadcast_pair(a, b, "xy and xy_n")
    return np.ascontiguousarray(a), np.ascontiguousarray(b)


def dominant_wavelength(
    xy: ArrayLike, xy_n: ArrayLike, observer: str = "CIE 1931 2", inverse: bool = False
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Dominant wavelength of chromaticities `xy` seen from the white `xy_n` (CIE 015:2018 §9.1).

    Returns `(wavelength, xy_wl, xy_cw)`: the wavelength in nm where the ray from the white
    through `xy` meets the spectral locus (interpolated between the tabulated wavelengths), that
    point `xy_wl`, and `xy_cw`, equal to `xy_wl` except for purples. A purple (the ray meets the
    purple line) has no dominant wavelength: its complementary wavelength is returned negated,
    `xy_wl` is the point on the purple line and `xy_cw` the opposite locus point.
    `inverse=True` gives the complementary wavelength (`complementary_wavelength`).

    colour-science rounds the wavelength to the nearest tabulated one (its `cmfs=` argument is
    here `observer=`); the points agree with it.

    Examples
    --------
    >>> import chromata
    >>> wl, xy_wl, xy_cw = chromata.dominant_wavelength([0.54369557, 0.32107944], [0.3127, 0.3290])
    >>> float(wl.round(2)), xy_wl.round(4).tolist()  # colour-science: 616 nm (the nearest sample), (0.6835, 0.3163)
    (616.4, [0.6835, 0.3163])
    """
    a, b = _xy_pair(xy, xy_n)
    r = _core.dominant_wavelength(a, b, observer, bool(inverse))
    return r[..., 0], r[..., 1:3], r[..., 3:5]


def complementary_wavelength(
    xy: ArrayLike, xy_n: ArrayLike, observer: str = "CIE 1931 2"
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Complementary wavelength: `dominant_wavelength(..., inverse=True)`.

    Examples
    --------
    >>> import chromata
    >>> wl, _, _ = chromata.complementary_wavelength([0.54369557, 0.32107944], [0.3127, 0.3290])
    >>> float(wl.round(2))  # colour-science: 492 nm (the nearest sample)
    491.94
    """
    return dominant_wavelength(xy, xy_n, observer, inverse=True)


def excitation_purity(xy: ArrayLike, xy_n: ArrayLike, observer: str = "CIE 1931 2") -> NDArray[np.float64]:
    """Excitation purity p_e = |xy − xy_n| / |xy_wl − xy_n| (CIE 015:2018 §9.2), shape `(...)`.

    Examples
    --------
    >>> import chromata
    >>> float(chromata.excitation_purity([0.54369557, 0.32107944], [0.3127, 0.3290]).round(6))  # colour-science: 0.622885671
    0.622886
    """
    a, b = _xy_pair(xy, xy_n)
    return _core.purity(a, b, observer, False)


def colorimetric_purity(xy: ArrayLike, xy_n: ArrayLike, observer: str = "CIE 1931 2") -> NDArray[np.float64]:
    """Colorimetric purity p_c = p_e · y_wl / y (CIE 015:2018 §9.3), shape `(...)`.

    Examples
    --------
    >>> import chromata
    >>> float(chromata.colorimetric_purity([0.54369557, 0.32107944], [0.3127, 0.3290]).round(6))  # colour-science: 0.6135828
    0.613583
    """
    a, b = _xy_pair(xy, xy_n)
    return _core.purity(a, b, observer, True)


# -- photometry ---------------------------------------------------------------------------------

K_M: float = 683.0
"""Maximum photopic luminous efficacy, lm/W (CIE 015:2018 §7.1)."""


def _lef(lef: Spectrum | None) -> tuple[list[float], list[float], str] | None:
    if lef is None:
        return None
    lef = as_spectrum(lef, "lef")
    if lef.shape != ():
        raise ValueError(f"lef must be a single spectrum, got batch shape {lef.shape}")
    return lef.wavelengths.tolist(), lef.values.tolist(), lef.interpolation


def _photometry(sd: Spectrum, quantity: str, lef: Spectrum | None, K_m: float) -> NDArray[np.float64]:
    sd = as_spectrum(sd)
    return _core.photometry(sd.wavelengths.tolist(), sd.values, sd.interpolation, quantity, _lef(lef), float(K_m))


_LEF_NAMES: tuple[str, ...] = tuple(_core.lef_names())
SDS_LEFS_PHOTOPIC: Mapping[str, Spectrum] = _Named(
    _LEF_NAMES[:-1], lambda name: luminous_efficiency_function(name), _core.canonical_lef, "photopic luminous efficiency functions"
)
"""colour-science's `SDS_LEFS_PHOTOPIC` (`luminous_efficiency_function`)."""
SDS_LEFS_SCOTOPIC: Mapping[str, Spectrum] = _Named(
    _LEF_NAMES[-1:], lambda name: luminous_efficiency_function(name), _core.canonical_lef, "scotopic luminous efficiency functions"
)
"""colour-science's `SDS_LEFS_SCOTOPIC`: the CIE 1951 scotopic V′(λ)."""
SDS_LEFS: Mapping[str, Spectrum] = _Named(_LEF_NAMES, lambda name: luminous_efficiency_function(name), _core.canonical_lef, "luminous efficiency functions")
"""colour-science's `SDS_LEFS`: photopic and scotopic."""


def luminous_flux(sd: Spectrum, lef: Spectrum | None = None, K_m: float = K_M) -> NDArray[np.float64]:
    """Luminous flux K_m ∫ Φe(λ) V(λ) dλ of spectra, shape `sd.shape` (lm for W/nm).

    `lef`: the luminous efficiency function, default CIE 1924 photopic V(λ) (the CIE 1931 ȳ);
    resampled onto the spectrum's wavelengths, zero outside its range; trapezoidal integration
    over the spectrum's wavelengths (colour-science's construction).

    Examples
    --------
    >>> import chromata
    >>> sd = chromata.Spectrum(range(360, 831), [1.0] * 471)  # 1 W/nm, 360–830 nm
    >>> float(chromata.luminous_flux(sd).round(2))  # 683 lm/W × ∫V dλ (106.857 nm); colour-science: 72983.27
    72983.27
    """
    return _photometry(sd, "flux", lef, K_m)


def luminous_efficiency(sd: Spectrum, lef: Spectrum | None = None) -> NDArray[np.float64]:
    """Luminous efficiency ∫ Φe V dλ / ∫ Φe dλ of spectra, shape `sd.shape` (NaN for zero power).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.luminous_efficiency(chromata.illuminant('FL2')).round(6))  # colour-science: 0.493176
    0.493176
    """
    return _photometry(sd, "efficiency", lef, 1.0)


def luminous_efficacy(sd: Spectrum, lef: Spectrum | None = None) -> NDArray[np.float64]:
    """Luminous efficacy of radiation K_m × the luminous efficiency, lm/W, shape `sd.shape`.

    Examples
    --------
    >>> import chromata
    >>> float(chromata.luminous_efficacy(chromata.illuminant('FL2')).round(2))  # lm/W
    336.84
    """
    return _photometry(sd, "efficacy", lef, 1.0)


def luminous_efficiency_function(name: str = "photopic") -> Spectrum:
    """A luminous efficiency function, on its own table, for `luminous_flux` /
    `luminous_efficiency` / `luminous_efficacy`'s `lef=`: "photopic" (CIE 1924 V(λ), the CIE
    1931 ȳ, 360–830 nm) or "scotopic" (CIE 1951 V′(λ), 380–780 nm), or any of colour-science's
    `SDS_LEFS` by name — Judd's 1951 and Judd & Vos's 1978 modified V(λ), the CIE 1964 10° ȳ₁₀,
    CIE 170-1:2006's 2° and 10° functions ("CIE 2008 2 Degree Physiologically Relevant LEF").

    Examples
    --------
    >>> import chromata
    >>> v = chromata.luminous_efficiency_function('scotopic')
    >>> int(v.wavelengths[v.values.argmax()])  # the 1 nm table's maximum, 1.0
    506
    >>> vm = chromata.luminous_efficiency_function("Judd-Vos Modified CIE 1978 Photopic Standard Observer")
    >>> vm.wavelengths[[0, -1]].tolist()
    [380.0, 780.0]
    """
    key = {"photopic": _LEF_NAMES[0], "scotopic": _LEF_NAMES[-1]}.get(str(name).strip().lower(), name)
    _, w, v = _core.named_lef(key)
    return Spectrum(w, np.asarray(v), _owned=True)


def sd_mesopic_luminous_efficiency_function(
    L_p: float, source: str = "Blue Heavy", method: str = "MOVE"
) -> Spectrum:
    """The mesopic luminous efficiency function V_mes = x V + (1 − x) V′ of CIE 191:2010 at
    photopic luminance `L_p` (cd/m²; x from the nearest of 0.01, 0.1, 1, 10), normalised to 1.

    `source`: "Blue Heavy" or "Red Heavy"; `method`: "MOVE" or "LRC". 380–780 nm, 1 nm.

    Examples
    --------
    >>> import chromata
    >>> v = chromata.sd_mesopic_luminous_efficiency_function(0.2)
    >>> float(v.values.max()), int(v.wavelengths[v.values.argmax()])
    (1.0, 523)
    """
    w, v = _core.luminous_efficiency_function("mesopic", float(L_p), source, method)
    return Spectrum(w, np.asarray(v), _owned=True)


def mesopic_weighting_function(
    wavelength: ArrayLike,
    L_p: float,
    source: str = "Blue Heavy",
    method: str = "MOVE",
    photopic_lef: Any = None,
    scotopic_lef: Any = None,
) -> NDArray[np.float64]:
    """CIE 191:2010's mesopic weighting V_m(λ) = (1 − x)·V′(λ) + x·V(λ) at each wavelength (nm,
    any shape), not normalised, with x from the table row nearest `L_p` (cd/m²), for `source`
    ("Blue Heavy", "Red Heavy") and `method` ("MOVE", "LRC"). colour-science's name and
    arguments; V and V′ are CIE 1924 and CIE 1951 (other `photopic_lef`/`scotopic_lef` are not
    supported: a ValueError), Sprague-interpolated between whole nanometres, zero outside their
    tables; NaN for a wavelength that is not finite.

    Examples
    --------
    >>> import chromata
    >>> float(chromata.mesopic_weighting_function(500, 0.2).round(8))  # colour-science's test: 0.70522000
    0.70522
    """
    if photopic_lef is not None or scotopic_lef is not None:
        raise ValueError("mesopic_weighting_function uses CIE 1924 V and CIE 1951 V′; other functions are not supported")
    return _core.mesopic_weighting(as_float64(wavelength, "wavelength"), float(L_p), source, method)[()]


# -- lightness and luminance -----------------------------------------------------------------------

LIGHTNESS_METHODS = ("Glasser 1958", "Wyszecki 1963", "CIE 1976", "Fairchild 2010", "Fairchild 2011", "Abebe 2017")
LUMINANCE_METHODS = ("Newhall 1943", "ASTM D1535", "CIE 1976", "Fairchild 2010", "Fairchild 2011", "Abebe 2017")
_LIGHTNESS_ALIASES = {"Lstar1976": "CIE 1976"}
_LUMINANCE_ALIASES = {"astm2008": "ASTM D1535", "cie1976": "CIE 1976"}


def _lightness_model(model: str, value: ArrayLike, a: ArrayLike = 0.0, b: float = 0.0, flag: bool = False) -> Any:
    v = as_float64(value, "value")
    p = as_float64(a, "parameter")
    if p.ndim == 0:
        return _core.lightness_model(v, model, float(p), float(b), bool(flag))[()]
    try:
        v, p = np.broadcast_arrays(v, p)
    except ValueError:
        raise ValueError(f"the values {v.shape} and the parameter {p.shape} do not broadcast") from None
    rows = np.ascontiguousarray(np.stack([v, p], axis=-1))
    return _core.lightness_model_rows(rows, model, float(b), bool(flag))[()]


def _hdr_maximum(method: str) -> float:
    return 247.0 if resolve_name(method, ("hdr-CIELAB", "hdr-IPT"), "Fairchild 2011 method") == "hdr-CIELAB" else 246.0


def _abebe_stevens(method: str) -> bool:
    return resolve_name(method, ("Michaelis-Menten", "Stevens"), "Abebe 2017 method") == "Stevens"


def lightness_Glasser1958(Y: ArrayLike) -> Any:
    """Glasser et al. (1958) lightness L = 25.29·Y^⅓ − 18.38 of Y in percent (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.lightness_Glasser1958(12.19722535))  # colour-science's docstring: 39.8351264...
    39.83512...
    """
    return _lightness_model("Glasser 1958", Y)


def lightness_Wyszecki1963(Y: ArrayLike) -> Any:
    """Wyszecki (1963) lightness W* = 25·Y^⅓ − 17 of Y in percent; a `ChromataWarning` outside
    1 % < Y < 98 %, where Wyszecki meant it to apply (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.lightness_Wyszecki1963(12.19722535))  # colour-science's docstring: 40.5475745...
    40.54757...
    """
    y = as_float64(Y, "Y")
    with np.errstate(invalid="ignore"):
        if np.any((y < 1) | (y > 98)):
            warnings.warn("W* lightness is meant for 1 % < Y < 98 % (Wyszecki 1963)", ChromataWarning, stacklevel=2)
    return _lightness_model("Wyszecki 1963", y)


def intermediate_lightness_function_CIE1976(Y: ArrayLike, Y_n: ArrayLike = 100) -> Any:
    """CIE 1976's f(Y/Y_n): the cube root above (24/116)³, (841/108)·t + 16/116 below (CIE
    015:2018 eq. 8.2; colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.intermediate_lightness_function_CIE1976(12.19722535))  # colour-science: 0.4959299...
    0.49592...
    """
    return _lightness_model("CIE 1976 f", Y, Y_n)


def lightness_CIE1976(Y: ArrayLike, Y_n: ArrayLike = 100) -> Any:
    """CIE 1976 lightness L* = 116·f(Y/Y_n) − 16 (CIE 015:2018 eq. 8.1), Y on Y_n's scale (default
    percent; colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.lightness_CIE1976(12.19722535))  # colour-science's docstring: 41.5278758...
    41.52787...
    """
    return _lightness_model("CIE 1976", Y, Y_n)


def lightness_Fairchild2010(Y: ArrayLike, epsilon: ArrayLike = 1.836) -> Any:
    """Fairchild & Wyble (2010) hdr-CIELAB lightness of relative Y (1 for the diffuse white):
    100·Y^ε/(Y^ε + 0.184^ε) + 0.02 (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.lightness_Fairchild2010(12.19722535 / 100))  # colour-science's docstring: 31.9963902...
    31.99639...
    """
    return _lightness_model("Fairchild 2010", Y, epsilon)


def lightness_Fairchild2011(Y: ArrayLike, epsilon: ArrayLike = 0.474, method: str = "hdr-CIELAB") -> Any:
    """Fairchild & Chen (2011) lightness of relative Y: M·Y^ε/(Y^ε + 2^ε) + 0.02, M = 247
    ("hdr-CIELAB") or 246 ("hdr-IPT") (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.lightness_Fairchild2011(12.19722535 / 100))  # colour-science's docstring: 51.8529584...
    51.85295...
    """
    return _lightness_model("Fairchild 2011", Y, epsilon, _hdr_maximum(method))


def lightness_Abebe2017(Y: ArrayLike, Y_n: ArrayLike = 100, method: str = "Michaelis-Menten") -> Any:
    """Abebe et al. (2017) relative lightness (0–1) of Y with adapting luminance Y_n (cd/m²):
    "Michaelis-Menten" or "Stevens" (colour-science's name; its constants).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.lightness_Abebe2017(12.19722535))  # colour-science's docstring: 0.4869555...
    0.48695...
    """
    return _lightness_model("Abebe 2017", Y, Y_n, flag=_abebe_stevens(method))


def lightness(Y: ArrayLike, method: str = "CIE 1976", **kwargs: Any) -> Any:
    """Lightness (0–100) of Y in percent by `method` of `LIGHTNESS_METHODS`, as colour-science's
    dispatcher (its reference scale: the Fairchild models get Y/100, Abebe's result is ×100);
    `kwargs` are the method's own.

    Examples
    --------
    >>> import chromata
    >>> float(chromata.lightness(12.19722535))  # colour-science: 41.5278758...
    41.52787...
    """
    name = resolve_name(_LIGHTNESS_ALIASES.get(method, method), LIGHTNESS_METHODS, "lightness method")
    functions = {
        "Glasser 1958": lightness_Glasser1958, "Wyszecki 1963": lightness_Wyszecki1963, "CIE 1976": lightness_CIE1976,
        "Fairchild 2010": lightness_Fairchild2010, "Fairchild 2011": lightness_Fairchild2011, "Abebe 2017": lightness_Abebe2017,
    }
    y = as_float64(Y, "Y")
    if name in ("Fairchild 2010", "Fairchild 2011"):
        y = y / 100
    out = functions[name](y, **kwargs)
    return out * 100 if name == "Abebe 2017" else out


def luminance_Newhall1943(V: ArrayLike) -> Any:
    """Luminance factor Y (percent, MgO-relative) of Munsell value V by Newhall, Nickerson & Judd
    (1943) (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.luminance_Newhall1943(4.08244375))  # colour-science's docstring: 12.5500788...
    12.55007...
    """
    return _lightness_model("Newhall 1943", V)


def luminance_ASTMD1535(V: ArrayLike) -> Any:
    """Luminance factor Y (percent) of Munsell value V by ASTM D1535-08 (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.luminance_ASTMD1535(4.08244375))  # colour-science's docstring: 12.2363426...
    12.23634...
    """
    return _lightness_model("ASTM D1535", V)


def intermediate_luminance_function_CIE1976(f_Y_Y_n: ArrayLike, Y_n: ArrayLike = 100) -> Any:
    """Y of CIE 1976's f(Y/Y_n): the inverse of `intermediate_lightness_function_CIE1976`.

    Examples
    --------
    >>> import chromata
    >>> float(chromata.intermediate_luminance_function_CIE1976(0.495929964178047))  # colour-science: 12.1972253...
    12.19722...
    """
    return _lightness_model("CIE 1976 f inverse", f_Y_Y_n, Y_n)


def luminance_CIE1976(L_star: ArrayLike, Y_n: ArrayLike = 100) -> Any:
    """Y (on Y_n's scale, default percent) of CIE 1976 lightness L* (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.luminance_CIE1976(41.527875844653451))  # colour-science's docstring: 12.1972253...
    12.19722...
    """
    return _lightness_model("CIE 1976 inverse", L_star, Y_n)


def luminance_Fairchild2010(L_hdr: ArrayLike, epsilon: ArrayLike = 1.836) -> Any:
    """Relative Y of a Fairchild & Wyble (2010) lightness (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.luminance_Fairchild2010(31.996390226262736))  # colour-science's docstring: 0.1219722...
    0.12197...
    """
    return _lightness_model("Fairchild 2010 inverse", L_hdr, epsilon)


def luminance_Fairchild2011(L_hdr: ArrayLike, epsilon: ArrayLike = 0.474, method: str = "hdr-CIELAB") -> Any:
    """Relative Y of a Fairchild & Chen (2011) lightness (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.luminance_Fairchild2011(51.852958445912506))  # colour-science's docstring: 0.1219722...
    0.12197...
    """
    return _lightness_model("Fairchild 2011 inverse", L_hdr, epsilon, _hdr_maximum(method))


def luminance_Abebe2017(L: ArrayLike, Y_n: ArrayLike = 100, method: str = "Michaelis-Menten") -> Any:
    """Y (on Y_n's scale) of an Abebe et al. (2017) relative lightness (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.luminance_Abebe2017(0.486955571109229))  # colour-science's docstring: 12.1972253...
    12.19722...
    """
    return _lightness_model("Abebe 2017 inverse", L, Y_n, flag=_abebe_stevens(method))


def luminance(LV: ArrayLike, method: str = "CIE 1976", **kwargs: Any) -> Any:
    """Luminance factor Y (percent) of a lightness or Munsell value on 0–100 by `method` of
    `LUMINANCE_METHODS`, as colour-science's dispatcher (its reference scale: Munsell values get
    LV/10, Abebe's LV/100, the Fairchild models' result is ×100).

    Examples
    --------
    >>> import chromata
    >>> float(chromata.luminance(41.527875844653451))  # colour-science: 12.1972253...
    12.19722...
    """
    name = resolve_name(_LUMINANCE_ALIASES.get(method, method), LUMINANCE_METHODS, "luminance method")
    functions = {
        "Newhall 1943": luminance_Newhall1943, "ASTM D1535": luminance_ASTMD1535, "CIE 1976": luminance_CIE1976,
        "Fairchild 2010": luminance_Fairchild2010, "Fairchild 2011": luminance_Fairchild2011, "Abebe 2017": luminance_Abebe2017,
    }
    v = as_float64(LV, "LV")
    if name in ("Newhall 1943", "ASTM D1535"):
        v = v / 10
    elif name == "Abebe 2017":
        v = v / 100
    out = functions[name](v, **kwargs)  # type: ignore[operator]
    return out * 100 if name in ("Fairchild 2010", "Fairchild 2011") else out


# -- measured spectra -----------------------------------------------------------------------------

BANDPASS_CORRECTION_METHODS = ("Stearns 1988",)


def bandpass_correction_Stearns1988(sd: Spectrum) -> Spectrum:
    """`sd` corrected for a spectrophotometer's triangular bandpass (Stearns & Stearns 1988):
    P_i = −α P′_{i−1} + (1 + 2α) P′_i − α P′_{i+1}, α = 0.083, and (1 + α) P′_i − α P′ of the one
    neighbour at the ends, every P′ a measured value. colour-science's name; it updates the values
    in place, so its interior values use the already corrected neighbour (docs/accuracy.md).
    Any batch; a new Spectrum (the input is not changed).

    Examples
    --------
    >>> import chromata
    >>> sd = chromata.Spectrum([500, 520, 540, 560, 580, 600], [0.0651, 0.0705, 0.0772, 0.0870, 0.1128, 0.1360])
    >>> chromata.bandpass_correction_Stearns1988(sd).values.round(7).tolist()  # by hand: 1.083·0.0651 − 0.083·0.0705 = 0.0646518
    [0.0646518, 0.0703921, 0.0769427, 0.085672, 0.1130158, 0.1379256]
    """
    sd = as_spectrum(sd)
    values = _core.bandpass_correction_stearns(sd.wavelengths.tolist(), np.ascontiguousarray(sd.values, dtype=np.float64))
    return Spectrum(sd.wavelengths, values, sd.interpolation, labels=sd.labels, _owned=True)


def bandpass_correction(sd: Spectrum, method: str = "Stearns 1988") -> Spectrum:
    """Bandpass correction by `method` (`BANDPASS_CORRECTION_METHODS`: "Stearns 1988");
    colour-science's dispatcher.

    Examples
    --------
    >>> import chromata
    >>> sd = chromata.Spectrum([500, 520, 540], [0.0651, 0.0705, 0.0772])
    >>> chromata.bandpass_correction(sd).values.round(7).tolist()
    [0.0646518, 0.0703921, 0.0777561]
    """
    resolve_name(method, BANDPASS_CORRECTION_METHODS, "bandpass correction method")
    return bandpass_correction_Stearns1988(sd)


def spectral_uniformity(sds: Any, use_second_order_derivatives: bool = False) -> NDArray[np.float64]:
    """The spectral uniformity (flatness) (r′)² at each wavelength of a set of spectra: the mean
    over them of the squared derivative dr/dλ (central differences inside, one-sided at the ends;
    the second derivative with `use_second_order_derivatives`), as David et al. (2015) used it to
    choose TM-30's samples. `sds`: a Spectrum (any batch) or a list of them on one uniform grid,
    or colour-science objects. colour-science's name and arguments.

    Examples
    --------
    >>> import chromata, numpy as np
    >>> w = np.arange(400.0, 501.0, 10.0)
    >>> chromata.spectral_uniformity(chromata.Spectrum(w, w / 100)).round(12).tolist()[:3]  # r′ = 0.01
    [0.0001, 0.0001, 0.0001]
    """
    if isinstance(sds, (list, tuple, ValuesView)):
        parts = [as_spectrum(s) for s in sds]
        if not parts:
            raise ValueError("spectral_uniformity needs at least one spectrum")
        w = parts[0].wavelengths
        if any(p.wavelengths.shape != w.shape or not np.array_equal(p.wavelengths, w) for p in parts):
            raise ValueError("spectral_uniformity needs spectra on one wavelength grid")
        values = np.concatenate([p.values.reshape(-1, w.size) for p in parts])
    else:
        sd = as_spectrum(sds)
        w, values = sd.wavelengths, sd.values.reshape(-1, sd.wavelengths.size)
    return _core.spectral_uniformity(w.tolist(), np.ascontiguousarray(values, dtype=np.float64), bool(use_second_order_derivatives))


# -- model spectra ------------------------------------------------------------------------------


def _grid(shape: Sequence[float] | None) -> NDArray[np.float64]:
    start, end, step = _shape(shape)
    return _core.grid(start, end, step)


def sd_constant(k: ArrayLike, shape: Sequence[float] | None = None) -> Spectrum:
    """A constant spectrum of value `k` (an array of k gives a batch) on `shape`, default 1 nm over
    360–830 nm (colour-science's default is 360–780 nm).

    Examples
    --------
    >>> import chromata
    >>> chromata.sd_constant(0.5, (400, 700, 100)).values.tolist()
    [0.5, 0.5, 0.5, 0.5]
    """
    w = _grid(shape)
    k = as_float64(k, "k")
    return Spectrum(w, np.ascontiguousarray(np.broadcast_to(k[..., None], k.shape + w.shape)), "linear")


def sd_zeros(shape: Sequence[float] | None = None) -> Spectrum:
    """A spectrum of zeros on `shape` (see `sd_constant`).

    Examples
    --------
    >>> import chromata
    >>> chromata.sd_zeros((400, 700, 150)).values.tolist()
    [0.0, 0.0, 0.0]
    """
    return sd_constant(0.0, shape)


def sd_ones(shape: Sequence[float] | None = None) -> Spectrum:
    """A spectrum of ones on `shape` (see `sd_constant`).

    Examples
    --------
    >>> import chromata
    >>> chromata.sd_ones((400, 700, 150)).values.tolist()
    [1.0, 1.0, 1.0]
    """
    return sd_constant(1.0, shape)


SD_GAUSSIAN_METHODS: tuple[str, ...] = ("Normal", "FWHM")
"""The `method=` names of `sd_gaussian` (colour-science's `SD_GAUSSIAN_METHODS`)."""

SD_SINGLE_LED_METHODS: tuple[str, ...] = ("Ohno 2005",)
"""The `method=` names of `sd_single_led` (colour-science's `SD_SINGLE_LED_METHODS`)."""

SD_MULTI_LEDS_METHODS: tuple[str, ...] = ("Ohno 2005",)
"""The `method=` names of `sd_multi_leds` (colour-science's `SD_MULTI_LEDS_METHODS`)."""


def sd_gaussian(
    mu_peak_wavelength: ArrayLike, sigma_fwhm: ArrayLike, shape: Sequence[float] | None = None, method: str = "Normal"
) -> Spectrum:
    """A Gaussian spectrum exp(−(λ − μ)²/2σ²) of peak 1: `method="Normal"` takes (μ, σ),
    `"FWHM"` (peak wavelength, full width at half maximum). Arrays give a batch.

    Examples
    --------
    >>> import chromata
    >>> g = chromata.sd_gaussian(555, 50, method='FWHM')
    >>> [float(g.values[g.wavelengths == w][0].round(6)) for w in (530, 555, 580)]  # half maximum 25 nm either side
    [0.5, 1.0, 0.5]
    """
    key = resolve_name(method, SD_GAUSSIAN_METHODS, "Gaussian method")
    mu, width = np.broadcast_arrays(as_float64(mu_peak_wavelength, "mu"), as_float64(sigma_fwhm, "sigma"))
    sigma = width / (2.0 * np.sqrt(2.0 * np.log(2.0))) if key == "FWHM" else width
    w = _grid(shape)
    values = _core.gaussians(w.tolist(), np.ascontiguousarray(np.stack([mu, sigma], axis=-1)))
    return Spectrum(w, values, _owned=True)


def sd_single_led(
    peak_wavelength: ArrayLike, half_spectral_width: ArrayLike, shape: Sequence[float] | None = None, method: str = "Ohno 2005"
) -> Spectrum:
    """Ohno 2005's model of one LED: (g + 2g⁵)/3, g = exp(−((λ − λ0)/Δλ0.5)²), with
    `half_spectral_width` Δλ0.5 in nm (colour-science passes it as a keyword). Arrays give a batch.

    Examples
    --------
    >>> import chromata
    >>> led = chromata.sd_single_led(555, 25)
    >>> float(led.values.max()), int(led.wavelengths[led.values.argmax()])
    (1.0, 555)
    """
    resolve_name(method, SD_SINGLE_LED_METHODS, "LED model")
    peak, width = np.broadcast_arrays(as_float64(peak_wavelength, "peak_wavelength"), as_float64(half_spectral_width, "half_spectral_width"))
    params = np.stack([peak, width, np.ones_like(peak)], axis=-1)[..., None, :]
    w = _grid(shape)
    return Spectrum(w, _core.multi_leds(w.tolist(), np.ascontiguousarray(params)), _owned=True)


def sd_gaussian_normal(mu: ArrayLike, sigma: ArrayLike, shape: Sequence[float] | None = None) -> Spectrum:
    """`sd_gaussian(mu, sigma, shape, "Normal")` (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> g = chromata.sd_gaussian_normal(555, 25)
    >>> float(g.values[g.wavelengths == 555][0]), float(g.values[g.wavelengths == 530][0].round(6))  # e^(−1/2)
    (1.0, 0.606531)
    """
    return sd_gaussian(mu, sigma, shape, "Normal")


def sd_gaussian_fwhm(peak_wavelength: ArrayLike, fwhm: ArrayLike, shape: Sequence[float] | None = None) -> Spectrum:
    """`sd_gaussian(peak_wavelength, fwhm, shape, "FWHM")` (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> g = chromata.sd_gaussian_fwhm(555, 50)
    >>> float(g.values[g.wavelengths == 530][0].round(6))  # half maximum at ±25 nm
    0.5
    """
    return sd_gaussian(peak_wavelength, fwhm, shape, "FWHM")


def sd_single_led_Ohno2005(peak_wavelength: ArrayLike, half_spectral_width: ArrayLike, shape: Sequence[float] | None = None) -> Spectrum:
    """`sd_single_led(peak_wavelength, half_spectral_width, shape)` (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> led = chromata.sd_single_led_Ohno2005(555, 25)
    >>> int(led.wavelengths[led.values.argmax()]), float(led.values.max())
    (555, 1.0)
    """
    return sd_single_led(peak_wavelength, half_spectral_width, shape)


def sd_multi_leds_Ohno2005(
    peak_wavelengths: ArrayLike,
    half_spectral_widths: ArrayLike,
    peak_power_ratios: ArrayLike | None = None,
    shape: Sequence[float] | None = None,
) -> Spectrum:
    """`sd_multi_leds(peak_wavelengths, half_spectral_widths, peak_power_ratios, shape)`
    (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> lamp = chromata.sd_multi_leds_Ohno2005([457, 530, 615], [20, 30, 20], [0.731, 1.0, 1.281])
    >>> chromata.sd_to_CCT(lamp).round(0).tolist()[0]
    4939.0
    """
    return sd_multi_leds(peak_wavelengths, half_spectral_widths, peak_power_ratios, shape)


def msds_constant(k: float, labels: Sequence[str], shape: Sequence[float] | None = None) -> Spectrum:
    """A batch of ``len(labels)`` constant spectra of value `k`, labelled (colour-science's
    `msds_constant`; its MultiSpectralDistributions is `Spectrum.to_colour()` of this). Default
    grid as `sd_constant`.

    Examples
    --------
    >>> import chromata
    >>> m = chromata.msds_constant(0.5, ["a", "b"], (400, 700, 100))
    >>> m.shape, m.labels, m.values.tolist()
    ((2,), ('a', 'b'), [[0.5, 0.5, 0.5, 0.5], [0.5, 0.5, 0.5, 0.5]])
    """
    labels = [str(v) for v in labels]
    if not labels:
        raise ValueError("msds_constant needs at least one label")
    w = _grid(shape)
    return Spectrum(w, np.full((len(labels), len(w)), float(k)), "linear", labels=labels)


def msds_zeros(labels: Sequence[str], shape: Sequence[float] | None = None) -> Spectrum:
    """`msds_constant(0, labels, shape)` (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> chromata.msds_zeros(["x"], (400, 700, 150)).values.tolist()
    [[0.0, 0.0, 0.0]]
    """
    return msds_constant(0.0, labels, shape)


def msds_ones(labels: Sequence[str], shape: Sequence[float] | None = None) -> Spectrum:
    """`msds_constant(1, labels, shape)` (colour-science's name).

    Examples
    --------
    >>> import chromata
    >>> chromata.msds_ones(["x"], (400, 700, 150)).values.tolist()
    [[1.0, 1.0, 1.0]]
    """
    return msds_constant(1.0, labels, shape)


def sd_multi_leds(
    peak_wavelengths: ArrayLike,
    half_spectral_widths: ArrayLike,
    peak_power_ratios: ArrayLike | None = None,
    shape: Sequence[float] | None = None,
    method: str = "Ohno 2005",
) -> Spectrum:
    """The sum of Ohno 2005 LEDs: `peak_wavelengths` `(..., k)` with their half spectral widths
    and peak power ratios (default 1) broadcast against them; `(..., k)` gives a batch `(...)`.

    Examples
    --------
    >>> import chromata
    >>> lamp = chromata.sd_multi_leds([457, 530, 615], [20, 30, 20], [0.731, 1.0, 1.281])
    >>> float(chromata.luminous_efficacy(lamp).round(1)), chromata.sd_to_CCT(lamp).round(0).tolist()[0]  # lm/W, K
    (352.3, 4939.0)
    """
    resolve_name(method, SD_MULTI_LEDS_METHODS, "LED model")
    peaks = as_float64(peak_wavelengths, "peak_wavelengths")
    ratios = np.ones_like(peaks) if peak_power_ratios is None else as_float64(peak_power_ratios, "peak_power_ratios")
    try:
        peaks, widths, ratios = np.broadcast_arrays(peaks, as_float64(half_spectral_widths, "half_spectral_widths"), ratios)
    except ValueError:
        raise ValueError("peak_wavelengths, half_spectral_widths and peak_power_ratios do not broadcast") from None
    if peaks.ndim == 0:
        peaks, widths, ratios = peaks[None], widths[None], ratios[None]
    w = _grid(shape)
    params = np.ascontiguousarray(np.stack([peaks, widths, ratios], axis=-1))
    return Spectrum(w, _core.multi_leds(w.tolist(), params), _owned=True)


# -- which colours can exist --------------------------------------------------------------------

_EPS100 = 100 * float(np.finfo(np.float64).eps)


def is_within_visible_spectrum(
    XYZ: ArrayLike, observer: str = "CIE 1931 2", illuminant: Spectrum | str | None = None, tolerance: float | None = None
) -> NDArray[np.bool_]:
    """Whether XYZ `(..., 3)` (perfect reflector Y = 1) is an object colour: shown by some
    reflectance between 0 and 1 under `illuminant` (default equal energy, as colour-science).

    The Rösch–MacAdam object colour solid is tested exactly as the zonotope it is (the slabs
    through every pair of its generators), on colour-science's grid (5 nm, 360–780 nm);
    `tolerance` (XYZ units, default 100 ε) is allowed outside. colour-science's `cmfs=` is
    `observer=` here.

    Examples
    --------
    >>> import chromata
    >>> chromata.is_within_visible_spectrum([[0.3, 0.3, 0.3], [0.6, 0.1, 0.0], [1.2, 1.2, 1.2]]).tolist()
    [True, False, False]
    """
    tol = _EPS100 if tolerance is None else float(tolerance)
    return _core.within(as_float64(XYZ, "XYZ"), "visible", observer, _illuminant_parts(illuminant), tol)


def XYZ_outer_surface(
    observer: str = "CIE 1931 2",
    illuminant: Spectrum | str | None = None,
    point_order: str = "Bins",
    filter_jagged_points: bool = False,
    shape: Sequence[float] = (360, 780, 5),
) -> NDArray[np.float64]:
    """XYZ `(m, 3)` of the Rösch–MacAdam object colour solid's surface: the colours (perfect
    reflector Y = 1) of every band-pass reflectance on the `shape` grid, cyclic, under
    `illuminant` (default equal energy), in the order of `generate_pulse_waves` (black first,
    the perfect reflector last; m = n² − n + 2 for n wavelengths).

    A band is the sum of its wavelengths' XYZ, so each point costs one difference of prefix
    sums; the observer is taken on the grid by Sprague from its table. Bands are optimal
    colours only where the sampled spectral locus is convex: a few (6 of 464 on a 20 nm grid)
    lie just inside the solid, as in colour-science, whose function this is (`cmfs=` is
    `observer=` plus `shape=`, its grid; colour's default is the same 360–780 nm at 5 nm). For
    membership, `is_within_visible_spectrum` tests the solid exactly.

    Examples
    --------
    >>> import chromata
    >>> XYZ = chromata.XYZ_outer_surface(shape=(360, 780, 84))
    >>> XYZ.shape, XYZ[0].tolist(), XYZ[-1].round(6).tolist()
    ((32, 3), [0.0, 0.0, 0.0], [1.102294, 1.0, 1.35683])
    """
    start, end, step = _shape(shape)
    ill = _illuminant_parts(illuminant)
    return _core.outer_surface(observer, ill, (start, end, step), str(point_order), bool(filter_jagged_points))


solid_RoschMacAdam = XYZ_outer_surface


def generate_pulse_waves(bins: int, pulse_order: str = "Bins", filter_jagged_pulses: bool = False) -> NDArray[np.float64]:
    """The band-pass reflectances `(m, bins)` of zeros and ones whose colours are the object
    colour solid's surface (Mansencal 2018 after Lindbloom 2015; colour-science's function and
    orders): black, every cyclic band of width 1 … bins − 1 at every start, white.
    `pulse_order="Bins"` lists all starts of each width in turn; `"Pulse Wave Width"` the growing
    bands around each start, `filter_jagged_pulses` keeping every other one. At most 2²⁶ values
    (406 bins); `XYZ_outer_surface` needs none of them.

    Examples
    --------
    >>> import chromata
    >>> chromata.generate_pulse_waves(3).tolist()
    [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 1.0, 0.0], [0.0, 1.0, 1.0], [1.0, 0.0, 1.0], [1.0, 1.0, 1.0]]
    """
    if isinstance(bins, bool) or not isinstance(bins, (int, np.integer)) or bins < 1:
        raise ValueError(f"bins must be a positive whole number, got {bins!r}")
    return _core.pulse_waves(int(bins), str(pulse_order), bool(filter_jagged_pulses))


OPTIMAL_COLOUR_STIMULI_ILLUMINANTS: Mapping[str, NDArray[np.float64]] = _Named(
    ("A", "C", "D65"),
    lambda name: _core.optimal_colour_stimuli(name),
    lambda key: resolve_name(key, ("A", "C", "D65"), "optimal colour stimuli illuminant"),
    "optimal colour stimuli",
)
"""colour-science's `OPTIMAL_COLOUR_STIMULI_ILLUMINANTS`: the tabulated optimal colour stimuli
(MacAdam 1935 and later tabulations) under A (220), C (197) and D65 (240), xyY `(n, 3)` with Y
in percent; `is_within_macadam_limits` tests their convex hull."""


def is_within_mesh_volume(points: ArrayLike, mesh: ArrayLike, tolerance: float | None = None) -> NDArray[np.bool_]:
    """Whether `points` `(..., 3)` lie within the volume of `mesh` `(m, 3)`: the convex hull of
    its points (colour-science's `is_within_mesh_volume`, whose Delaunay triangulation covers
    that hull), built by quickhull in the core, `tolerance` (default 100·ε) allowed outside a
    facet relative to the mesh's largest extent (colour's is barycentric: relative to its
    simplices' size). A mesh that spans no volume (fewer than 4 points, or flat) or has
    non-finite points is a ValueError; a NaN point is outside.

    Examples
    --------
    >>> import numpy as np, chromata
    >>> mesh = np.array([[-1.0, -1.0, 1.0], [1.0, -1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, -1.0, -1.0], [0.0, 1.0, 0.0]])
    >>> chromata.is_within_mesh_volume([[0.0005, 0.0031, 0.0010], [0.3205, 0.4131, 0.5100]], mesh).tolist()  # colour's example
    [True, False]
    """
    m = np.asarray(as_float64(mesh, "mesh"))
    if m.ndim != 2 or m.shape[1] != 3:
        raise ValueError(f"mesh must be an (m, 3) array of points, got shape {m.shape}")
    tol = _EPS100 if tolerance is None else float(tolerance)
    return _core.within_mesh(as_float64(points, "points"), m, tol)


def is_within_macadam_limits(xyY: ArrayLike, illuminant: str = "D65", tolerance: float | None = None) -> NDArray[np.bool_]:
    """Whether xyY `(..., 3)` (Y 0–1) lies within the MacAdam (1935) limits of optimal colours
    under illuminant "A", "C" or "D65": the convex hull of the tabulated optimal colour stimuli,
    as colour-science tests it.

    Examples
    --------
    >>> import chromata
    >>> chromata.is_within_macadam_limits([[0.3127, 0.3290, 0.5], [0.7, 0.29, 0.5]], 'C').tolist()
    [True, False]
    """
    a = as_float64(xyY, "xyY")
    if a.shape[-1:] != (3,):
        raise ValueError(f"xyY must have shape (..., 3), got {a.shape}")
    tol = _EPS100 if tolerance is None else float(tolerance)
    from ._util import resolve_name

    name = resolve_name(illuminant, ("A", "C", "D65"), "MacAdam limits illuminant")
    return _core.within(xyY_to_XYZ(a), f"macadam {name}", "CIE 1931 2", None, tol)


def is_within_pointer_gamut(XYZ: ArrayLike, tolerance: float | None = None) -> NDArray[np.bool_]:
    """Whether XYZ `(..., 3)` (Y 0–1, illuminant C) lies within Pointer's (1980) gamut of real
    surface colours: the convex hull of its 576 tabulated colours, as colour-science tests it.

    Examples
    --------
    >>> import chromata
    >>> chromata.is_within_pointer_gamut([[0.3, 0.3, 0.35], [0.0, 1.0, 0.0]]).tolist()
    [True, False]
    """
    tol = _EPS100 if tolerance is None else float(tolerance)
    return _core.within(as_float64(XYZ, "XYZ"), "pointer", "CIE 1931 2", None, tol)


# Whiteness and yellowness of surface colours (core colorimetry::whiteness), on colour-science's
# reference scale: XYZ, Y and L*a*b* in 0–100.


def _index(method: str, *arrays: tuple[ArrayLike, int, str]) -> NDArray[np.float64]:
    """`_core.surface_index` of arrays whose last axes have the given sizes (0: a scalar per
    colour), broadcast over their leading axes and put side by side, one row per colour."""
    parts = [as_float64(a, name) for a, _, name in arrays]
    for p, (_, k, name) in zip(parts, arrays):
        if k and p.shape[-1:] != (k,):
            raise ValueError(f"{name} must have shape (..., {k}), got {p.shape}")
    columns = [p if k else p[..., None] for p, (_, k, _) in zip(parts, arrays)]
    leads = [c.shape[:-1] for c in columns]
    # (Broadcast only where the leading axes differ: numpy's broadcasting was most of a single
    # colour's call.)
    lead = leads[0] if all(s == leads[0] for s in leads) else np.broadcast_shapes(*leads)
    rows = np.concatenate([c if c.shape[:-1] == lead else np.broadcast_to(c, lead + c.shape[-1:]) for c in columns], -1)
    out = np.asarray(_core.surface_index(method, np.ascontiguousarray(rows.reshape(-1, rows.shape[-1]))))
    return out.reshape(lead + out.shape[1:])


def whiteness_Berger1959(XYZ: ArrayLike, XYZ_0: ArrayLike) -> NDArray[np.float64]:
    """Berger (1959) whiteness WI = 0.333·Y + 125·Z/Z₀ − 125·X/X₀ of XYZ against the white XYZ₀
    (both 0–100), colour-science's `whiteness_Berger1959`.

    Examples
    --------
    >>> import chromata
    >>> float(chromata.whiteness_Berger1959([95.0, 100.0, 105.0], [94.80966767, 100.0, 107.30513595]).round(6))  # colour's: 30.3638017…
    30.363802
    """
    return _index("Berger 1959", (XYZ, 3, "XYZ"), (XYZ_0, 3, "XYZ_0"))


def whiteness_Taube1960(XYZ: ArrayLike, XYZ_0: ArrayLike) -> NDArray[np.float64]:
    """Taube (1960) whiteness WI = 400·Z/Z₀ − 3·Y (XYZ 0–100), colour-science's
    `whiteness_Taube1960`.

    Examples
    --------
    >>> import chromata
    >>> float(chromata.whiteness_Taube1960([95.0, 100.0, 105.0], [94.80966767, 100.0, 107.30513595]).round(7))  # colour's docstring: 91.4071738…
    91.4071738
    """
    return _index("Taube 1960", (XYZ, 3, "XYZ"), (XYZ_0, 3, "XYZ_0"))


def whiteness_Stensby1968(Lab: ArrayLike) -> NDArray[np.float64]:
    """Stensby (1968) whiteness WI = L* − 3·b* + 3·a* of CIELAB (0–100), colour-science's
    `whiteness_Stensby1968`.

    Examples
    --------
    >>> import chromata
    >>> float(chromata.whiteness_Stensby1968([100.0, -2.46875131, -16.72486654]).round(6))  # colour's: 142.7683456…
    142.768346
    """
    return _index("Stensby 1968", (Lab, 3, "Lab"))


def whiteness_ASTME313(XYZ: ArrayLike) -> NDArray[np.float64]:
    """ASTM E313 whiteness WI = 3.388·Z − 3·Y (XYZ 0–100), colour-science's
    `whiteness_ASTME313`.

    Examples
    --------
    >>> import chromata
    >>> float(chromata.whiteness_ASTME313([95.0, 100.0, 105.0]).round(1))  # colour's docstring: 55.74
    55.7
    """
    return _index("ASTM E313", (XYZ, 3, "XYZ"))


def whiteness_Ganz1979(xy: ArrayLike, Y: ArrayLike) -> NDArray[np.float64]:
    """Ganz (1979) whiteness W and tint T `(..., 2)` of chromaticity xy and luminance factor Y
    (0–100), colour-science's `whiteness_Ganz1979`.

    Examples
    --------
    >>> import chromata
    >>> chromata.whiteness_Ganz1979([0.3167, 0.3334], 100).round(7).tolist()  # colour's docstring: 85.6003766…, 0.6789003…
    [85.6003766, 0.6789003]
    """
    return _index("Ganz 1979", (xy, 2, "xy"), (Y, 0, "Y"))


def whiteness_CIE2004(xy: ArrayLike, Y: ArrayLike, xy_n: ArrayLike, observer: str = "CIE 1931 2 Degree Standard Observer") -> NDArray[np.float64]:
    """CIE 015:2004 whiteness W and tint T `(..., 2)` of chromaticity xy and luminance factor Y
    (0–100) against the white's xy_n, for the 2° or 10° observer (T's x coefficient 1000 or
    900), colour-science's `whiteness_CIE2004`.

    Examples
    --------
    >>> import chromata
    >>> chromata.whiteness_CIE2004([0.3167, 0.3334], 100, [0.3139, 0.3311]).round(7).tolist()  # colour's docstring: 93.85, -1.305
    [93.85, -1.305]
    """
    o = _core.canonical_observer(observer)
    if o not in ("CIE 1931 2", "CIE 1964 10"):
        raise ValueError(f"CIE 2004 whiteness is defined for the CIE 1931 2° and 1964 10° observers, not {observer!r}")
    return _index("CIE 2004 10" if o == "CIE 1964 10" else "CIE 2004 2", (xy, 2, "xy"), (Y, 0, "Y"), (xy_n, 2, "xy_n"))


WHITENESS_METHODS: tuple[str, ...] = ("Berger 1959", "Taube 1960", "Stensby 1968", "ASTM E313", "Ganz 1979", "CIE 2004")
"""The methods `whiteness` takes (colour-science's `WHITENESS_METHODS` keys)."""


def whiteness(XYZ: ArrayLike, XYZ_0: ArrayLike, method: str = "CIE 2004", **kwargs: Any) -> NDArray[np.float64]:
    """Whiteness of XYZ (0–100) against the white XYZ₀ by `method` (`WHITENESS_METHODS`),
    colour-science's `whiteness`: Stensby's from CIELAB against XYZ₀'s chromaticity, Ganz's and
    CIE 2004's from the sample's xy and **its own** Y (CIE 015:2004 §9.1; colour-science 0.4.7
    passes the white's Y there, docs/accuracy.md), CIE 2004's `observer=` as a keyword.

    Examples
    --------
    >>> import chromata
    >>> chromata.whiteness([95.0, 100.0, 105.0], [94.80966767, 100.0, 107.30513595]).round(3).tolist()  # colour's: 93.756, -1.33 (Y = Y₀ here)
    [93.756, -1.33]
    """
    key = resolve_name(method, WHITENESS_METHODS + ("cie2004",), "whiteness method")
    key = "CIE 2004" if key == "cie2004" else key
    XYZ, XYZ_0 = as_float64(XYZ, "XYZ"), as_float64(XYZ_0, "XYZ_0")
    if key == "Berger 1959":
        return whiteness_Berger1959(XYZ, XYZ_0)
    if key == "Taube 1960":
        return whiteness_Taube1960(XYZ, XYZ_0)
    if key == "ASTM E313":
        return whiteness_ASTME313(XYZ)
    if key == "Stensby 1968":
        return whiteness_Stensby1968(XYZ_to_Lab(XYZ / 100, XYZ_to_xy(XYZ_0 / 100)))
    if key == "Ganz 1979":
        return whiteness_Ganz1979(XYZ_to_xy(XYZ), XYZ[..., 1])
    return whiteness_CIE2004(XYZ_to_xy(XYZ), XYZ[..., 1], XYZ_to_xy(XYZ_0), **kwargs)


def yellowness_ASTMD1925(XYZ: ArrayLike) -> NDArray[np.float64]:
    """ASTM D1925 yellowness YI = 100·(1.28·X − 1.06·Z)/Y (XYZ 0–100; Y = 0 gives ±∞ or NaN),
    colour-science's `yellowness_ASTMD1925`.

    Examples
    --------
    >>> import chromata
    >>> float(chromata.yellowness_ASTMD1925([95.0, 100.0, 105.0]).round(1))  # colour's docstring: 10.2999999…
    10.3
    """
    return _index("ASTM D1925", (XYZ, 3, "XYZ"))


def yellowness_ASTME313_alternative(XYZ: ArrayLike) -> NDArray[np.float64]:
    """ASTM E313's alternative yellowness YI = 100·(1 − 0.847·Z/Y) (XYZ 0–100),
    colour-science's `yellowness_ASTME313_alternative`.

    Examples
    --------
    >>> import chromata
    >>> float(chromata.yellowness_ASTME313_alternative([95.0, 100.0, 105.0]).round(4))  # colour's docstring: 11.065
    11.065
    """
    return _index("ASTM E313 Alternative", (XYZ, 3, "XYZ"))


YELLOWNESS_COEFFICIENTS_ASTME313: dict[str, dict[str, tuple[float, float]]] = {
    observer: {illuminant: _core.astm_e313_coefficients(observer, illuminant) for illuminant in ("C", "D65")}
    for observer in ("CIE 1931 2", "CIE 1964 10")
}
"""ASTM E313-15's yellowness coefficients (C_X, C_Z) by observer and illuminant
(colour-science's `YELLOWNESS_COEFFICIENTS_ASTME313`, keyed by chromata's observer names)."""


def yellowness_ASTME313(XYZ: ArrayLike, C_XZ: ArrayLike = YELLOWNESS_COEFFICIENTS_ASTME313["CIE 1931 2"]["D65"]) -> NDArray[np.float64]:
    """ASTM E313 yellowness YI = 100·(C_X·X − C_Z·Z)/Y (XYZ 0–100) with its coefficients
    (default: 2° observer, D65), colour-science's `yellowness_ASTME313`.

    Examples
    --------
    >>> import chromata
    >>> float(chromata.yellowness_ASTME313([95.0, 100.0, 105.0]).round(6))  # colour's: 4.34
    4.34
    """
    return _index("ASTM E313 yellowness", (XYZ, 3, "XYZ"), (C_XZ, 2, "C_XZ"))


YELLOWNESS_METHODS: tuple[str, ...] = ("ASTM D1925", "ASTM E313 Alternative", "ASTM E313")
"""The methods `yellowness` takes (colour-science's `YELLOWNESS_METHODS` keys)."""


def yellowness(XYZ: ArrayLike, method: str = "ASTM E313", **kwargs: Any) -> NDArray[np.float64]:
    """Yellowness of XYZ (0–100) by `method` (`YELLOWNESS_METHODS`; `C_XZ=` for ASTM E313),
    colour-science's `yellowness`.

    Examples
    --------
    >>> import chromata
    >>> float(chromata.yellowness([95.0, 100.0, 105.0], "ASTM D1925").round(1))
    10.3
    """
    key = resolve_name(method, YELLOWNESS_METHODS, "yellowness method")
    if key == "ASTM D1925":
        return yellowness_ASTMD1925(XYZ)
    if key == "ASTM E313 Alternative":
        return yellowness_ASTME313_alternative(XYZ)
    return yellowness_ASTME313(XYZ, **kwargs)
