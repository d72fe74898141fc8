"""colour-science 0.4.7's own unit tests, run against chromata (issue 17).

The test modules ship inside colour's wheel (`colour/**/tests/test_*.py`). Each listed test
method is run as colour wrote it, with the names it imports replaced by adapters onto
chromata's functions. An adapter only translates conventions the guide's table documents
(colour's `illuminant=` xy is chromata's `white=`; its 0–100 XYZ for U*V*W*; its 360–780 nm default
shape; its nearest-sample dominant wavelength, where chromata interpolates; results as colour's
SpectralDistribution so its `sd[λ]` indexing works). Tests of colour's own machinery
(`domain_range_scale`, its optimiser's exact stopping point) are not run; the reasons are
listed in SKIPPED and in docs/accuracy.md. Random-input parity with colour is in
tests/test_colour_parity.py.
"""

from __future__ import annotations

import importlib
import pathlib
import warnings

import numpy as np
import pytest

import chromata as c

DATA = pathlib.Path(__file__).parent / "data"

colour = pytest.importorskip("colour")

D65 = np.array([0.3127, 0.3290])  # colour's CCS_ILLUMINANTS["CIE 1931 2 Degree Standard Observer"]["D65"]
COLOUR_DEFAULT_SHAPE = (360.0, 780.0, 1.0)  # colour's SPECTRAL_SHAPE_DEFAULT


def _shape(shape):
    if shape is None:
        return COLOUR_DEFAULT_SHAPE
    return (shape.start, shape.end, shape.interval)


def _observer(cmfs):
    if cmfs is None:
        return "CIE 1931 2"
    name = cmfs.name
    return {
        "CIE 1931 2 Degree Standard Observer": "CIE 1931 2",
        "CIE 1964 10 Degree Standard Observer": "CIE 1964 10",
        "CIE 2015 2 Degree Standard Observer": "CIE 2015 2",
        "CIE 2015 10 Degree Standard Observer": "CIE 2015 10",
    }[name]


def _per_white(f):
    """colour's `illuminant` (xy or xyY, one or one per colour) → chromata's `white` (one xy per
    call): per-colour whites are applied colour by colour."""

    def adapted(a, illuminant=D65, *rest):
        ill = np.asarray(illuminant, dtype=float)[..., :2]
        if ill.ndim == 1:
            return f(a, ill, *rest)
        a = np.asarray(a, dtype=float)
        lead = np.broadcast_shapes(a.shape[:-1], ill.shape[:-1])
        a_b = np.broadcast_to(a, lead + a.shape[-1:]).reshape(-1, a.shape[-1])
        w_b = np.broadcast_to(ill, lead + (2,)).reshape(-1, 2)
        rows = [_or_nan(f, x, w, *rest) for x, w in zip(a_b, w_b)]
        return np.array(rows).reshape(lead + np.shape(rows[0]))

    return adapted


def _or_nan(f, x, w, *rest):
    # chromata refuses a non-finite white (one white per call: a parameter error); colour's
    # per-colour whites make it a per-element problem, which gives NaN for that element.
    try:
        return f(x, w, *rest)
    except ValueError:
        return np.full(np.shape(x), np.nan)


def _dominant(xy, xy_n, cmfs=None, inverse=False):
    wl, xy_wl, xy_cw = c.dominant_wavelength(xy, xy_n, _observer(cmfs), inverse)
    # colour reports the nearest tabulated wavelength; chromata interpolates (CIE 015 §9.1).
    return np.round(wl), np.squeeze(xy_wl), np.squeeze(xy_cw)


def _h(a):  # colour's 0–100 domain → chromata's 0–1
    return np.asarray(a, dtype=float) / 100.0


def _squeeze1(a):
    a = np.asarray(a, dtype=float)
    return a[..., 0] if a.ndim and a.shape[-1] == 1 else a


def _cmccat(XYZ, XYZ_w, XYZ_wr, L_A1, L_A2, surround=None, direction="Forward"):
    s = "Average" if surround is None else surround
    return c.chromatic_adaptation_CMCCAT2000(_h(XYZ), _h(XYZ_w), _h(XYZ_wr), L_A1, L_A2, s, direction) * 100


def _xyz(astm=True):
    """colour's sd_to_XYZ family → chromata's: results on its 0–100 scale without k; with k,
    colour divides the sum by 100 (its illuminants are tabulated to 100, its default E too), so
    with an illuminant colour's value is chromata's ÷ 100 and without one the two agree (the
    guide's table)."""

    def adapted(sd, cmfs=None, illuminant=None, k=None, method="ASTM E308", shape=None, **options):
        # colour's raise tests pass a plain dict: handed on as is, so that chromata's own check
        # raises (a TypeError, as colour's).
        ours = c.Spectrum.from_colour(sd) if not isinstance(sd, dict) else sd
        ill = None if illuminant is None else c.Spectrum.from_colour(illuminant)
        if astm and method == "ASTM E308":
            xyz = c.sd_to_XYZ_ASTME308(ours, _observer(cmfs), ill, k=k, **options)
        else:
            xyz = c.sd_to_XYZ(ours, _observer(cmfs), ill, None if shape is None else _shape(shape), k=k)
        if k is None:
            return xyz * 100
        return xyz if illuminant is None else xyz / 100

    return adapted


# colour's radiation constant c1 (CODATA 2000) and Boltzmann constant, where chromata uses CIE
# 015:2018's c1 and the exact SI k_B (docs/accuracy.md): colour's tables are made with its own.
COLOUR_C1 = 3.741771e-16
COLOUR_K_B_RATIO = 1.38065e-23 / 1.380649e-23


def _rayleigh_jeans_sd(temperature, shape=None):
    sd = c.sd_rayleigh_jeans(temperature, _shape(shape))
    return c.Spectrum(sd.wavelengths, sd.values * COLOUR_K_B_RATIO).to_colour()


def _adapted_primaries(primaries, whitepoint_t, whitepoint_r, transform="CAT02"):
    try:
        return c.chromatically_adapted_primaries(primaries, whitepoint_t, whitepoint_r, transform)
    except ValueError:  # a non-finite white: refused (a parameter), where colour gives NaN
        return np.full((3, 2), np.nan)


ADAPTERS = {
    "planck_law": lambda wavelength, temperature, c1=COLOUR_C1, c2=1.4388e-2, n=1: c.planck_law(wavelength, temperature, c1, c2, n),
    "sd_blackbody": lambda temperature, shape=None, c1=COLOUR_C1, c2=1.4388e-2, n=1: c.sd_blackbody(temperature, _shape(shape), c1, c2, n).to_colour(),
    "rayleigh_jeans_law": lambda wavelength, temperature: np.asarray(c.rayleigh_jeans_law(wavelength, temperature)) * COLOUR_K_B_RATIO,
    "sd_rayleigh_jeans": _rayleigh_jeans_sd,
    "sd_CIE_standard_illuminant_A": lambda shape=None: c.sd_CIE_standard_illuminant_A(_shape(shape)).to_colour(),
    "chromatically_adapted_primaries": _adapted_primaries,
    "wavelength_to_XYZ": lambda wavelength, cmfs=None: c.wavelength_to_XYZ(wavelength, _observer(cmfs)),
    "XYZ_to_UCS": c.XYZ_to_UCS,
    "spectral_similarity_index": c.spectral_similarity_index,
    "UCS_to_XYZ": c.UCS_to_XYZ,
    "UCS_to_uv": c.UCS_to_uv,
    "uv_to_UCS": c.uv_to_UCS,
    "UCS_uv_to_xy": c.UCS_uv_to_xy,
    "xy_to_UCS_uv": c.xy_to_UCS_uv,
    "XYZ_to_CIE1960UCS": c.XYZ_to_CIE1960UCS,
    "CIE1960UCS_to_XYZ": c.CIE1960UCS_to_XYZ,
    "generate_pulse_waves": c.generate_pulse_waves,
    "XYZ_outer_surface": lambda cmfs=None, illuminant=None, point_order="Bins", filter_jagged_points=False, **kw: c.XYZ_outer_surface(
        _observer(cmfs),
        None if illuminant is None else c.Spectrum.from_colour(illuminant),
        point_order,
        filter_jagged_points,
        (360, 780, 5) if cmfs is None else (cmfs.shape.start, cmfs.shape.end, cmfs.shape.interval),
    ),
    "sd_to_XYZ_ASTME308": lambda sd, cmfs=None, illuminant=None, use_practice_range=True, mi_5nm_omission_method=True, mi_20nm_interpolation_method=True, k=None: _xyz()(
        sd, cmfs, illuminant, k, use_practice_range=use_practice_range, mi_5nm_omission_method=mi_5nm_omission_method,
        mi_20nm_interpolation_method=mi_20nm_interpolation_method,
    ),
    "msds_to_XYZ_ASTME308": lambda msds, cmfs=None, illuminant=None, use_practice_range=True, mi_5nm_omission_method=True, mi_20nm_interpolation_method=True, k=None: _xyz()(
        msds, cmfs, illuminant, k, use_practice_range=use_practice_range, mi_5nm_omission_method=mi_5nm_omission_method,
        mi_20nm_interpolation_method=mi_20nm_interpolation_method,
    ),
    "sd_to_XYZ": lambda sd, cmfs=None, illuminant=None, k=None, method="ASTM E308", **kw: _xyz()(sd, cmfs, illuminant, k, method, **kw),
    "msds_to_XYZ": lambda msds, cmfs=None, illuminant=None, k=None, method="ASTM E308", **kw: _xyz()(msds, cmfs, illuminant, k, method, **kw),
    "sd_to_XYZ_integration": lambda sd, cmfs=None, illuminant=None, k=None, shape=None: _xyz(False)(sd, cmfs, illuminant, k, shape=shape),
    "msds_to_XYZ_integration": lambda msds, cmfs=None, illuminant=None, k=None, shape=None: _xyz(False)(msds, cmfs, illuminant, k, shape=shape),
    "XYZ_to_sd_Meng2015": lambda XYZ, cmfs=None, illuminant=None, optimisation_kwargs=None: c.XYZ_to_sd_Meng2015(
        XYZ,
        "CIE 1931 2" if cmfs is None else c.Spectrum.from_colour(cmfs),
        "D65" if illuminant is None else c.Spectrum.from_colour(illuminant),
        (360, 780, 5) if cmfs is None else (cmfs.shape.start, cmfs.shape.end, cmfs.shape.interval),
    ).to_colour(),
    "XYZ_to_sd_Jakob2019": lambda XYZ, cmfs=None, illuminant=None, optimisation_kwargs=None, additional_data=False: (
        lambda r: (r[0].to_colour(), r[1]) if additional_data else r.to_colour()
    )(
        c.XYZ_to_sd_Jakob2019(
            XYZ,
            None if cmfs is None else c.Spectrum.from_colour(cmfs),
            None if illuminant is None else c.Spectrum.from_colour(illuminant),
            optimisation_kwargs,
            additional_data,
        )
    ),
    "RGB_2_degree_cmfs_to_XYZ_2_degree_cmfs": c.RGB_2_degree_cmfs_to_XYZ_2_degree_cmfs,
    "RGB_10_degree_cmfs_to_XYZ_10_degree_cmfs": c.RGB_10_degree_cmfs_to_XYZ_10_degree_cmfs,
    "RGB_10_degree_cmfs_to_LMS_10_degree_cmfs": c.RGB_10_degree_cmfs_to_LMS_10_degree_cmfs,
    "LMS_2_degree_cmfs_to_XYZ_2_degree_cmfs": c.LMS_2_degree_cmfs_to_XYZ_2_degree_cmfs,
    "LMS_10_degree_cmfs_to_XYZ_10_degree_cmfs": c.LMS_10_degree_cmfs_to_XYZ_10_degree_cmfs,
    "lagrange_coefficients_ASTME2022": c.lagrange_coefficients_ASTME2022,
    "whiteness_Berger1959": c.whiteness_Berger1959,
    "whiteness_Taube1960": c.whiteness_Taube1960,
    "whiteness_Stensby1968": c.whiteness_Stensby1968,
    "whiteness_ASTME313": c.whiteness_ASTME313,
    "whiteness_Ganz1979": c.whiteness_Ganz1979,
    "yellowness_ASTMD1925": c.yellowness_ASTMD1925,
    "yellowness_ASTME313_alternative": c.yellowness_ASTME313_alternative,
    "yellowness_ASTME313": c.yellowness_ASTME313,
    "whiteness_CIE2004": lambda xy, Y, xy_n, observer="CIE 1931 2 Degree Standard Observer": c.whiteness_CIE2004(xy, Y, xy_n, observer),
    "RGB_to_sd_Smits1999": c.RGB_to_sd_Smits1999,
    "XYZ_to_RGB_Smits1999": c.XYZ_to_RGB_Smits1999,
    "tristimulus_weighting_factors_ASTME2022": lambda cmfs, illuminant, shape, k=None: c.tristimulus_weighting_factors_ASTME2022(
        _observer(cmfs), c.Spectrum.from_colour(illuminant), (shape.start, shape.end, shape.interval), k
    ),
    "is_within_visible_spectrum": lambda XYZ, cmfs=None, illuminant=None, tolerance=None, **kw: (
        c.is_within_visible_spectrum(XYZ, _observer(cmfs), None if illuminant is None else c.Spectrum.from_colour(illuminant), tolerance)
    ),
    "is_within_mesh_volume": lambda points, mesh, tolerance=None: c.is_within_mesh_volume(points, mesh, tolerance),
    "is_within_macadam_limits": lambda xyY, illuminant="D65", tolerance=None: c.is_within_macadam_limits(xyY, illuminant, tolerance),
    "is_within_pointer_gamut": lambda XYZ, tolerance=None: c.is_within_pointer_gamut(XYZ, tolerance),
    "log_encoding_ACEScc": c.log_encoding_ACEScc,
    "log_decoding_ACEScc": c.log_decoding_ACEScc,
    "log_encoding_ACESproxy": c.log_encoding_ACESproxy,
    "log_decoding_ACESproxy": c.log_decoding_ACESproxy,
    "log_encoding_ARRILogC3": c.log_encoding_ARRILogC3,
    "log_decoding_ARRILogC3": c.log_decoding_ARRILogC3,
    "log_encoding_SLog": c.log_encoding_SLog,
    "log_decoding_SLog": c.log_decoding_SLog,
    "log_encoding_SLog2": c.log_encoding_SLog2,
    "log_decoding_SLog2": c.log_decoding_SLog2,
    "log_encoding_SLog3": c.log_encoding_SLog3,
    "log_decoding_SLog3": c.log_decoding_SLog3,
    "log_encoding_VLog": c.log_encoding_VLog,
    "log_decoding_VLog": c.log_decoding_VLog,
    "gamma_function": c.gamma_function,
    "ootf_BT2100_PQ": c.ootf_BT2100_PQ,
    "ootf_inverse_BT2100_PQ": c.ootf_inverse_BT2100_PQ,
    "ootf_BT2100_HLG_2": lambda E, L_W=1000, gamma=None: c.ootf_BT2100_HLG(E, 0.0, L_W, gamma),
    "ootf_inverse_BT2100_HLG_2": lambda F_D, L_W=1000, gamma=None: c.ootf_inverse_BT2100_HLG(F_D, 0.0, L_W, gamma),
    "ootf_BT2100_HLG_1": lambda E, L_B=0, L_W=1000, gamma=None: c.ootf_BT2100_HLG(E, L_B, L_W, gamma, "ITU-R BT.2100-1"),
    "ootf_inverse_BT2100_HLG_1": lambda F_D, L_B=0, L_W=1000, gamma=None: c.ootf_inverse_BT2100_HLG(F_D, L_B, L_W, gamma, "ITU-R BT.2100-1"),
    "primaries_whitepoint": c.primaries_whitepoint,
    "chromatic_adaptation_CIE1994": lambda XYZ_1, xy_o1, xy_o2, Y_o, E_o1, E_o2, n=1: (
        c.chromatic_adaptation_CIE1994(_h(XYZ_1), xy_o1, xy_o2, _h(Y_o), E_o1, E_o2, n) * 100
    ),
    "chromatic_adaptation_CMCCAT2000": _cmccat,
    "chromatic_adaptation_forward_CMCCAT2000": lambda *a, **k: _cmccat(*a, **k, direction="Forward"),
    "chromatic_adaptation_inverse_CMCCAT2000": lambda *a, **k: _cmccat(*a, **k, direction="Inverse"),
    "chromatic_adaptation_vK20": lambda XYZ, XYZ_p, XYZ_n, XYZ_r=None, transform="CAT02", coefficients="Fairchild": (
        c.chromatic_adaptation_vK20(XYZ, XYZ_p, XYZ_n, XYZ_r, transform, coefficients)
    ),
    "matrix_chromatic_adaptation_vk20": lambda XYZ_p, XYZ_n, XYZ_r=None, transform="CAT02", coefficients="Fairchild": (
        c.matrix_chromatic_adaptation_vk20(XYZ_p, XYZ_n, XYZ_r, transform, coefficients)
    ),
    "chromatic_adaptation_Zhai2018": lambda XYZ_b, XYZ_wb, XYZ_wd, D_b=1, D_d=1, XYZ_wo=None, transform="CAT02": (
        # colour passes per-colour degrees as (..., 1); chromata's per-colour scalars are (...).
        c.chromatic_adaptation_Zhai2018(
            _h(XYZ_b), _h(XYZ_wb), _h(XYZ_wd), _squeeze1(D_b), _squeeze1(D_d), None if XYZ_wo is None else _h(XYZ_wo), transform
        )
        * 100
    ),
    "chromatic_adaptation_Li2025": lambda XYZ_s, XYZ_ws, XYZ_wd, L_A, F_surround, discount_illuminant=False: (
        c.chromatic_adaptation_Li2025(_h(XYZ_s), _h(XYZ_ws), _h(XYZ_wd), L_A, F_surround, discount_illuminant) * 100
    ),
    "XYZ_to_Luv": _per_white(lambda XYZ, w: c.XYZ_to_Luv(XYZ, white=w)),
    "Luv_to_XYZ": _per_white(lambda Luv, w: c.Luv_to_XYZ(Luv, white=w)),
    "Luv_to_uv": _per_white(lambda Luv, w: c.Luv_to_uv(Luv, white=w)),
    "uv_to_Luv": lambda uv, illuminant=D65, L=None: _per_white(lambda u, w: c.uv_to_Luv(u, white=w, L=100.0 if L is None else L))(uv, illuminant),
    "Luv_uv_to_xy": c.Luv_uv_to_xy,
    "xy_to_Luv_uv": c.xy_to_Luv_uv,
    "XYZ_to_UVW": _per_white(lambda XYZ, w: c.XYZ_to_UVW(np.asarray(XYZ) / 100.0, white=w)),
    "UVW_to_XYZ": _per_white(lambda UVW, w: c.UVW_to_XYZ(UVW, white=w) * 100.0),
    "Jab_to_JCh": c.Lab_to_LCHab,
    "JCh_to_Jab": c.LCHab_to_Lab,
    "LCHab_to_Lab": c.LCHab_to_Lab,
    "Luv_to_LCHuv": c.Luv_to_LCHuv,
    "LCHuv_to_Luv": c.LCHuv_to_Luv,
    "xyY_to_xy": c.xyY_to_xy,
    "xy_to_xyY": lambda xy, Y=1: c.xy_to_xyY(xy, Y) if np.shape(Y) == () else np.concatenate([np.asarray(xy), np.asarray(Y)[..., None]], -1),
    "dominant_wavelength": _dominant,
    "complementary_wavelength": lambda xy, xy_n, cmfs=None: _dominant(xy, xy_n, cmfs, True),
    "excitation_purity": lambda xy, xy_n, cmfs=None: c.excitation_purity(xy, xy_n, _observer(cmfs)),
    "colorimetric_purity": lambda xy, xy_n, cmfs=None: c.colorimetric_purity(xy, xy_n, _observer(cmfs)),
    "luminous_flux": lambda sd, lef=None, K_m=683: c.luminous_flux(sd, lef, K_m),
    "luminous_efficiency": lambda sd, lef=None: c.luminous_efficiency(sd, lef),
    "luminous_efficacy": lambda sd, lef=None: c.luminous_efficacy(sd, lef),
    "sd_constant": lambda k, shape=None, **kw: c.sd_constant(k, _shape(shape)).to_colour(),
    "sd_zeros": lambda shape=None, **kw: c.sd_zeros(_shape(shape)).to_colour(),
    "sd_ones": lambda shape=None, **kw: c.sd_ones(_shape(shape)).to_colour(),
    "sd_gaussian_normal": lambda mu, sigma, shape=None, **kw: c.sd_gaussian_normal(mu, sigma, _shape(shape)).to_colour(),
    "sd_gaussian_fwhm": lambda p, fwhm, shape=None, **kw: c.sd_gaussian_fwhm(p, fwhm, _shape(shape)).to_colour(),
    "msds_constant": lambda k, labels, shape=None, **kw: c.msds_constant(k, labels, _shape(shape)).to_colour(),
    "msds_zeros": lambda labels, shape=None, **kw: c.msds_zeros(labels, _shape(shape)).to_colour(),
    "msds_ones": lambda labels, shape=None, **kw: c.msds_ones(labels, _shape(shape)).to_colour(),
    "mesopic_weighting_function": c.mesopic_weighting_function,
    "sd_gaussian": lambda m, s, shape=None, method="Normal", **kw: c.sd_gaussian(m, s, _shape(shape), method).to_colour(),
    "sd_single_led_Ohno2005": lambda p, w, shape=None, **kw: c.sd_single_led_Ohno2005(p, w, _shape(shape)).to_colour(),
    "sd_single_led": lambda p, shape=None, method="Ohno 2005", half_spectral_width=None, **kw: c.sd_single_led(
        p, half_spectral_width, _shape(shape), method
    ).to_colour(),
    "sd_multi_leds_Ohno2005": lambda p, w, r=None, shape=None, **kw: c.sd_multi_leds_Ohno2005(p, w, r, _shape(shape)).to_colour(),
    "sd_multi_leds": lambda p, shape=None, method="Ohno 2005", half_spectral_widths=None, peak_power_ratios=None, **kw: c.sd_multi_leds(
        p, half_spectral_widths, peak_power_ratios, _shape(shape), method
    ).to_colour(),
    "sd_mesopic_luminous_efficiency_function": lambda L_p, source="Blue Heavy", method="MOVE", **kw: (
        c.sd_mesopic_luminous_efficiency_function(L_p, source, method).to_colour()
    ),
    "daylight_locus_function": c.daylight_locus_function,
    "CCT_to_mired": c.CCT_to_mired,
    "mired_to_CCT": c.mired_to_CCT,
    # colour.temperature's per-method names are chromata's own functions of those names.
    "xy_to_CCT_McCamy1992": c.xy_to_CCT_McCamy1992,
    "CCT_to_xy_McCamy1992": c.CCT_to_xy_McCamy1992,
    "xy_to_CCT_Hernandez1999": c.xy_to_CCT_Hernandez1999,
    "CCT_to_xy_Hernandez1999": c.CCT_to_xy_Hernandez1999,
    "CCT_to_xy_Kang2002": c.CCT_to_xy_Kang2002,
    "xy_to_CCT_Kang2002": c.xy_to_CCT_Kang2002,
    "CCT_to_uv_Krystek1985": c.CCT_to_uv_Krystek1985,
    "uv_to_CCT_Krystek1985": c.uv_to_CCT_Krystek1985,
    "CCT_to_xy_CIE_D": c.CCT_to_xy_CIE_D,
    "xy_to_CCT_CIE_D": c.xy_to_CCT_CIE_D,
    "uv_to_CCT_Ohno2013": c.uv_to_CCT_Ohno2013,
    "XYZ_to_CCT_Ohno2013": c.XYZ_to_CCT_Ohno2013,
    "CCT_to_uv_Ohno2013": c.CCT_to_uv_Ohno2013,
    "CCT_to_XYZ_Ohno2013": c.CCT_to_XYZ_Ohno2013,
    "uv_to_CCT_Robertson1968": c.uv_to_CCT_Robertson1968,
    "CCT_to_uv_Robertson1968": c.CCT_to_uv_Robertson1968,
    "uv_to_CCT_Planck1900": c.uv_to_CCT_Planck1900,
    "CCT_to_uv_Planck1900": c.CCT_to_uv_Planck1900,
    # colour's per-curve functions: chromata's functions of those names.
    "oetf_SMPTE240M": c.oetf_SMPTE240M,
    "eotf_SMPTE240M": c.eotf_SMPTE240M,
    "oetf_ARIBSTDB67": c.oetf_ARIBSTDB67,
    "oetf_inverse_ARIBSTDB67": c.oetf_inverse_ARIBSTDB67,
    "oetf_BlackmagicFilmGeneration5": c.oetf_BlackmagicFilmGeneration5,
    "oetf_inverse_BlackmagicFilmGeneration5": c.oetf_inverse_BlackmagicFilmGeneration5,
    "eotf_DCDM": c.eotf_DCDM,
    "eotf_DICOMGSDF": c.eotf_DICOMGSDF,
    "eotf_inverse_DICOMGSDF": c.eotf_inverse_DICOMGSDF,
    "eotf_inverse_DCDM": c.eotf_inverse_DCDM,
    "oetf_H273_Log": c.oetf_H273_Log,
    "oetf_inverse_H273_Log": c.oetf_inverse_H273_Log,
    "oetf_H273_LogSqrt": c.oetf_H273_LogSqrt,
    "oetf_inverse_H273_LogSqrt": c.oetf_inverse_H273_LogSqrt,
    "oetf_H273_IEC61966_2": c.oetf_H273_IEC61966_2,
    "oetf_inverse_H273_IEC61966_2": c.oetf_inverse_H273_IEC61966_2,
    "eotf_H273_ST428_1": c.eotf_H273_ST428_1,
    "eotf_inverse_H273_ST428_1": c.eotf_inverse_H273_ST428_1,
    "eotf_BT1886": c.eotf_BT1886,
    "eotf_inverse_BT1886": c.eotf_inverse_BT1886,
    "eotf_ST2084": c.eotf_ST2084,
    "eotf_inverse_ST2084": c.eotf_inverse_ST2084,
    "oetf_BT2100_PQ": c.oetf_BT2100_PQ,
    "oetf_inverse_BT2100_PQ": c.oetf_inverse_BT2100_PQ,
    "eotf_BT2100_PQ": c.eotf_BT2100_PQ,
    "eotf_inverse_BT2100_PQ": c.eotf_inverse_BT2100_PQ,
    "oetf_BT2100_HLG": c.oetf_BT2100_HLG,
    "oetf_inverse_BT2100_HLG": c.oetf_inverse_BT2100_HLG,
    "eotf_BT2100_HLG_1": lambda E_p, L_B=0, L_W=1000, gamma=None, constants=None: c.eotf(
        E_p, "ITU-R BT.2100 HLG", L_B=L_B, L_W=L_W, gamma=gamma, method="ITU-R BT.2100-1"
    ),
    "eotf_BT2100_HLG_2": lambda E_p, L_B=0, L_W=1000, gamma=None, constants=None: c.eotf(
        E_p, "ITU-R BT.2100 HLG", L_B=L_B, L_W=L_W, gamma=gamma, method="ITU-R BT.2100-2"
    ),
    "eotf_inverse_BT2100_HLG_1": lambda F_D, L_B=0, L_W=1000, gamma=None, constants=None: c.eotf_inverse(
        F_D, "ITU-R BT.2100 HLG", L_B=L_B, L_W=L_W, gamma=gamma, method="ITU-R BT.2100-1"
    ),
    "eotf_inverse_BT2100_HLG_2": lambda F_D, L_B=0, L_W=1000, gamma=None, constants=None: c.eotf_inverse(
        F_D, "ITU-R BT.2100 HLG", L_B=L_B, L_W=L_W, gamma=gamma, method="ITU-R BT.2100-2"
    ),
    "oetf_BT601": c.oetf_BT601,
    "oetf_inverse_BT601": c.oetf_inverse_BT601,
    "oetf_BT709": c.oetf_BT709,
    "oetf_inverse_BT709": c.oetf_inverse_BT709,
    "oetf_BT2020": c.oetf_BT2020,
    "oetf_inverse_BT2020": c.oetf_inverse_BT2020,
    "eotf_sRGB": c.eotf_sRGB,
    "eotf_inverse_sRGB": c.eotf_inverse_sRGB,
    "oetf_DaVinciIntermediate": c.oetf_DaVinciIntermediate,
    "oetf_inverse_DaVinciIntermediate": c.oetf_inverse_DaVinciIntermediate,
}
ADAPTERS.update({n: getattr(c, n) for n in ("lightness_Glasser1958", "lightness_Wyszecki1963", "intermediate_lightness_function_CIE1976", "lightness_CIE1976", "lightness_Fairchild2010", "lightness_Fairchild2011", "lightness_Abebe2017", "luminance_Newhall1943", "luminance_ASTMD1535", "intermediate_luminance_function_CIE1976", "luminance_CIE1976", "luminance_Fairchild2010", "luminance_Fairchild2011", "luminance_Abebe2017", "matrix_chromatic_adaptation_VonKries", "chromatic_adaptation_VonKries", "CV_range", "legal_to_full", "full_to_legal", "RGB_luminance_equation", "RGB_luminance", "log_encoding_ACEScct", "log_decoding_ACEScct", "log_encoding_ARRILogC4", "log_decoding_ARRILogC4")})

# colour's per-curve test classes run through the dispatchers: (module, class, function); each
# class's value, n-dimensional and NaN tests.
ADAPTERS.update({n: getattr(c, n) for n in ("matrix_augmented_Cheung2004", "polynomial_expansion_Finlayson2015", "polynomial_expansion_Vandermonde", "matrix_colour_correction_Cheung2004", "matrix_colour_correction_Finlayson2015", "matrix_colour_correction_Vandermonde", "apply_matrix_colour_correction_Cheung2004", "apply_matrix_colour_correction_Finlayson2015", "apply_matrix_colour_correction_Vandermonde", "colour_correction_Cheung2004", "colour_correction_Finlayson2015", "colour_correction_Vandermonde")})
_S = c.Spectrum.from_colour


def _best_illuminant(RGB_w, sensitivities, illuminants):
    candidates = list(illuminants.values())
    ours = [_S(x) for x in candidates]
    chosen = c.best_illuminant(RGB_w, _S(sensitivities), ours)
    return candidates[next(i for i, x in enumerate(ours) if x is chosen)]


ADAPTERS.update({
    "white_balance_multipliers": lambda sensitivities, illuminant: c.white_balance_multipliers(_S(sensitivities), _S(illuminant)),
    "normalise_illuminant": lambda illuminant, sensitivities: c.normalise_illuminant(_S(illuminant), _S(sensitivities)).to_colour(),
    "best_illuminant": _best_illuminant,
    "training_data_sds_to_RGB": lambda t, sensitivities, illuminant: c.training_data_sds_to_RGB(_S(t), _S(sensitivities), _S(illuminant)),
    "training_data_sds_to_XYZ": lambda t, cmfs, illuminant, chromatic_adaptation_transform="CAT02": c.training_data_sds_to_XYZ(
        _S(t), _S(cmfs), _S(illuminant), chromatic_adaptation_transform
    ),
    "whitepoint_preserving_matrix": c.whitepoint_preserving_matrix,
    # colour's factories are passed on (chromata takes them by name); its optimisation_kwargs are
    # options for scipy's minimiser, which chromata does not use (it converges with its own), so
    # the adapter drops them and colour's expected values are asserted as colour wrote them.
    "matrix_idt": lambda sensitivities, illuminant, training_data=None, cmfs=None, optimisation_factory=None, optimisation_kwargs=None,
    chromatic_adaptation_transform="CAT02", additional_data=False: c.matrix_idt(
        _S(sensitivities), _S(illuminant), None if training_data is None else _S(training_data), None if cmfs is None else _S(cmfs),
        optimisation_factory, None, chromatic_adaptation_transform, additional_data,
    ),
    "optimisation_factory_rawtoaces_v1": c.optimisation_factory_rawtoaces_v1,
    "optimisation_factory_Jzazbz": c.optimisation_factory_Jzazbz,
    "optimisation_factory_Oklab_15": c.optimisation_factory_Oklab_15,
    "XYZ_to_Jzazbz": c.XYZ_to_Jzazbz,
    "Jzazbz_to_XYZ": c.Jzazbz_to_XYZ,
    "XYZ_to_Oklab": c.XYZ_to_Oklab,
    "Oklab_to_XYZ": c.Oklab_to_XYZ,
    "camera_RGB_to_ACES2065_1": c.camera_RGB_to_ACES2065_1,
    "read_training_data_rawtoaces_v1": lambda: c.read_training_data_rawtoaces_v1().to_colour(),
    "generate_illuminants_rawtoaces_v1": c.generate_illuminants_rawtoaces_v1,
    "sd_to_aces_relative_exposure_values": lambda sd, illuminant=None, chromatic_adaptation_transform="CAT02": (
        c.sd_to_aces_relative_exposure_values(_S(sd), None if illuminant is None else _S(illuminant), chromatic_adaptation_transform)
    ),
})
_TF = "colour.models.rgb.transfer_functions.tests."
DISPATCHED = [
    ("test_smpte_240m", "TestOetf_SMPTE240M", "oetf_SMPTE240M"),
    ("test_smpte_240m", "TestEotf_SMPTE240M", "eotf_SMPTE240M"),
    ("test_arib_std_b67", "TestOetf_ARIBSTDB67", "oetf_ARIBSTDB67"),
    ("test_arib_std_b67", "TestOetf_inverse_ARIBSTDB67", "oetf_inverse_ARIBSTDB67"),
    ("test_blackmagic_design", "TestOetf_BlackmagicFilmGeneration5", "oetf_BlackmagicFilmGeneration5"),
    ("test_blackmagic_design", "TestOetf_inverse_BlackmagicFilmGeneration5", "oetf_inverse_BlackmagicFilmGeneration5"),
    ("test_dcdm", "TestEotf_DCDM", "eotf_DCDM"),
    ("test_dcdm", "TestEotf_inverse_DCDM", "eotf_inverse_DCDM"),
    ("test_dicom_gsdf", "TestEotf_DICOMGSDF", "eotf_DICOMGSDF"),
    ("test_dicom_gsdf", "TestEotf_inverse_DICOMGSDF", "eotf_inverse_DICOMGSDF"),
    ("test_itut_h_273", "TestOetf_H273_Log", "oetf_H273_Log"),
    ("test_itut_h_273", "TestOetf_inverse_H273_Log", "oetf_inverse_H273_Log"),
    ("test_itut_h_273", "TestOetf_H273_LogSqrt", "oetf_H273_LogSqrt"),
    ("test_itut_h_273", "TestOetf_inverse_H273_LogSqrt", "oetf_inverse_H273_LogSqrt"),
    ("test_itut_h_273", "TestOetf_H273_IEC61966_2", "oetf_H273_IEC61966_2"),
    ("test_itut_h_273", "TestOetf_inverse_H273_IEC61966_2", "oetf_inverse_H273_IEC61966_2"),
    ("test_itut_h_273", "TestEotf_H273_ST428_1", "eotf_H273_ST428_1"),
    ("test_itut_h_273", "TestEotf_inverse_H273_ST428_1", "eotf_inverse_H273_ST428_1"),
    ("test_itur_bt_1886", "TestEotf_BT1886", "eotf_BT1886"),
    ("test_itur_bt_1886", "TestEotf_inverse_BT1886", "eotf_inverse_BT1886"),
    ("test_st_2084", "TestEotf_ST2084", "eotf_ST2084"),
    ("test_st_2084", "TestEotf_inverse_ST2084", "eotf_inverse_ST2084"),
    ("test_itur_bt_2100", "TestOetf_BT2100_PQ", "oetf_BT2100_PQ"),
    ("test_itur_bt_2100", "TestOetf_inverse_BT2100_PQ", "oetf_inverse_BT2100_PQ"),
    ("test_itur_bt_2100", "TestEotf_BT2100_PQ", "eotf_BT2100_PQ"),
    ("test_itur_bt_2100", "TestEotf_inverse_BT2100_PQ", "eotf_inverse_BT2100_PQ"),
    ("test_itur_bt_2100", "TestOetf_BT2100_HLG", "oetf_BT2100_HLG"),
    ("test_itur_bt_2100", "TestOetf_inverse_BT2100_HLG", "oetf_inverse_BT2100_HLG"),
    ("test_itur_bt_2100", "TestEotf_BT2100_HLG_1", "eotf_BT2100_HLG_1"),
    ("test_itur_bt_2100", "TestEotf_BT2100_HLG_2", "eotf_BT2100_HLG_2"),
    ("test_itur_bt_2100", "TestEotf_inverse_BT2100_HLG_1", "eotf_inverse_BT2100_HLG_1"),
    ("test_itur_bt_2100", "TestEotf_inverse_BT2100_HLG_2", "eotf_inverse_BT2100_HLG_2"),
    ("test_itur_bt_601", "TestOetf_BT601", "oetf_BT601"),
    ("test_itur_bt_601", "TestOetf_inverse_BT601", "oetf_inverse_BT601"),
    ("test_itur_bt_709", "TestOetf_BT709", "oetf_BT709"),
    ("test_itur_bt_709", "TestOetf_inverse_BT709", "oetf_inverse_BT709"),
    ("test_itur_bt_2020", "TestOetf_BT2020", "oetf_BT2020"),
    ("test_itur_bt_2020", "TestOetf_inverse_BT2020", "oetf_inverse_BT2020"),
    ("test_srgb", "TestEotf_sRGB", "eotf_sRGB"),
    ("test_arri", "TestLogEncoding_ARRILogC4", "log_encoding_ARRILogC4"),
    ("test_arri", "TestLogDecoding_ARRILogC4", "log_decoding_ARRILogC4"),
    ("test_srgb", "TestEotf_inverse_sRGB", "eotf_inverse_sRGB"),
    ("test_davinci_intermediate", "TestOetf_DaVinciIntermediate", "oetf_DaVinciIntermediate"),
    ("test_davinci_intermediate", "TestOetf_inverse_DaVinciIntermediate", "oetf_inverse_DaVinciIntermediate"),
]

# (module, class, test method, the names it uses that are replaced).
CASES = [
    ("colour.characterisation.tests.test_aces_it", "TestReadTrainingDataRawtoacesV1", ['test_read_training_data_rawtoaces_v1'], ['read_training_data_rawtoaces_v1']),
    ("colour.characterisation.tests.test_aces_it", "TestSdToAcesRelativeExposureValues", ['test_sd_to_aces_relative_exposure_values'], ['sd_to_aces_relative_exposure_values']),
    ("colour.characterisation.tests.test_aces_it", "TestGenerateIlluminantsRawtoacesV1", ['test_generate_illuminants_rawtoaces_v1'], ['generate_illuminants_rawtoaces_v1']),
    ("colour.characterisation.tests.test_aces_it", "TestWhiteBalanceMultipliers", ['test_white_balance_multipliers'], ['white_balance_multipliers']),
    ("colour.characterisation.tests.test_aces_it", "TestBestIlluminant", ['test_best_illuminant'], ['best_illuminant', 'white_balance_multipliers']),
    ("colour.characterisation.tests.test_aces_it", "TestNormaliseIlluminant", ['test_normalise_illuminant'], ['normalise_illuminant']),
    ("colour.characterisation.tests.test_aces_it", "TestTrainingDataSdsToRGB", ['test_training_data_sds_to_RGB'], ['training_data_sds_to_RGB']),
    ("colour.characterisation.tests.test_aces_it", "TestTrainingDataSdsToXYZ", ['test_training_data_sds_to_XYZ'], ['training_data_sds_to_XYZ']),
    ("colour.characterisation.tests.test_aces_it", "TestWhitepointPreservingMatrix", ['test_whitepoint_preserving_matrix'], ['whitepoint_preserving_matrix']),
    ("colour.characterisation.tests.test_aces_it", "TestOptimizationFactoryRawtoacesV1", ['test_optimisation_factory_rawtoaces_v1'], ['optimisation_factory_rawtoaces_v1']),
    ("colour.characterisation.tests.test_aces_it", "TestOptimizationFactoryJzazbz", ['test_optimisation_factory_Jzazbz'], ['optimisation_factory_Jzazbz']),
    ("colour.characterisation.tests.test_aces_it", "TestOptimizationFactoryOklab18", ['test_optimisation_factory_Oklab_18'], ['optimisation_factory_Oklab_15']),
    ("colour.models.tests.test_jzazbz", "TestXYZ_to_Jzazbz", ["test_XYZ_to_Jzazbz", "test_n_dimensional_XYZ_to_Jzazbz", "test_nan_XYZ_to_Jzazbz"], ["XYZ_to_Jzazbz"]),
    ("colour.models.tests.test_jzazbz", "TestJzazbz_to_XYZ", ["test_Jzazbz_to_XYZ", "test_n_dimensional_Jzazbz_to_XYZ", "test_nan_Jzazbz_to_XYZ"], ["Jzazbz_to_XYZ"]),
    ("colour.models.tests.test_oklab", "TestXYZ_to_Oklab", ["test_XYZ_to_Oklab", "test_n_dimensional_XYZ_to_Oklab", "test_nan_XYZ_to_Oklab"], ["XYZ_to_Oklab"]),
    ("colour.models.tests.test_oklab", "TestOklab_to_XYZ", ["test_Oklab_to_XYZ", "test_n_dimensional_Oklab_to_XYZ", "test_nan_Oklab_to_XYZ"], ["Oklab_to_XYZ"]),
    ("colour.characterisation.tests.test_correction", "TestMatrixAugmentedCheung2004", ['test_matrix_augmented_Cheung2004', 'test_raise_exception_matrix_augmented_Cheung2004', 'test_nan_matrix_augmented_Cheung2004'], ['matrix_augmented_Cheung2004']),
    ("colour.characterisation.tests.test_correction", "TestPolynomialExpansionFinlayson2015", ['test_polynomial_expansion_Finlayson2015', 'test_raise_exception_polynomial_expansion_Finlayson2015', 'test_nan_polynomial_expansion_Finlayson2015'], ['polynomial_expansion_Finlayson2015']),
    ("colour.characterisation.tests.test_correction", "TestPolynomialExpansionVandermonde", ['test_polynomial_expansion_Vandermonde', 'test_nan_polynomial_expansion_Vandermonde'], ['polynomial_expansion_Vandermonde']),
    ("colour.characterisation.tests.test_correction", "TestMatrixColourCorrectionCheung2004", ['test_matrix_colour_correction_Cheung2004'], ['matrix_colour_correction_Cheung2004']),
    ("colour.characterisation.tests.test_correction", "TestMatrixColourCorrectionFinlayson2015", ['test_matrix_colour_correction_Finlayson2015'], ['matrix_colour_correction_Finlayson2015']),
    ("colour.characterisation.tests.test_correction", "TestMatrixColourCorrectionVandermonde", ['test_matrix_colour_correction_Vandermonde'], ['matrix_colour_correction_Vandermonde']),
    ("colour.characterisation.tests.test_correction", "TestApplyMatrixColourCorrectionCheung2004", ['test_apply_matrix_colour_correction_Cheung2004', 'test_n_dimensional_apply_matrix_colour_correction_Cheung2004', 'test_nan_apply_matrix_colour_correction_Cheung2004'], ['apply_matrix_colour_correction_Cheung2004']),
    ("colour.characterisation.tests.test_correction", "TestApplyMatrixColourCorrectionFinlayson2015", ['test_apply_matrix_colour_correction_Finlayson2015', 'test_n_dimensional_apply_matrix_colour_correction_Finlayson2015', 'test_nan_apply_matrix_colour_correction_Finlayson2015'], ['apply_matrix_colour_correction_Finlayson2015']),
    ("colour.characterisation.tests.test_correction", "TestApplyMatrixColourCorrectionVandermonde", ['test_apply_matrix_colour_correction_Vandermonde', 'test_n_dimensional_apply_matrix_colour_correction_Vandermonde'], ['apply_matrix_colour_correction_Vandermonde']),
    ("colour.characterisation.tests.test_correction", "TestColourCorrectionCheung2004", ['test_colour_correction_Cheung2004', 'test_n_dimensional_colour_correction_Cheung2004'], ['colour_correction_Cheung2004']),
    ("colour.characterisation.tests.test_correction", "TestColourCorrectionFinlayson2015", ['test_colour_correction_Finlayson2015', 'test_n_dimensional_colour_correction_Finlayson2015'], ['colour_correction_Finlayson2015']),
    ("colour.characterisation.tests.test_correction", "TestColourCorrectionVandermonde", ['test_colour_correction_Vandermonde', 'test_n_dimensional_colour_correction_Vandermonde'], ['colour_correction_Vandermonde']),
    ("colour.colorimetry.tests.test_lightness", "TestLightnessGlasser1958", ["test_lightness_Glasser1958", "test_n_dimensional_lightness_Glasser1958", "test_nan_lightness_Glasser1958"], ["lightness_Glasser1958"]),
    ("colour.colorimetry.tests.test_lightness", "TestLightnessWyszecki1963", ["test_lightness_Wyszecki1963", "test_n_dimensional_lightness_Wyszecki1963", "test_nan_lightness_Wyszecki1963"], ["lightness_Wyszecki1963"]),
    ("colour.colorimetry.tests.test_lightness", "TestIntermediateLightnessFunctionCIE1976", ["test_intermediate_lightness_function_CIE1976", "test_n_dimensional_intermediate_lightness_function_CIE1976", "test_nan_intermediate_lightness_function_CIE1976"], ["intermediate_lightness_function_CIE1976"]),
    ("colour.colorimetry.tests.test_lightness", "TestLightnessCIE1976", ["test_lightness_CIE1976", "test_n_dimensional_lightness_CIE1976", "test_nan_lightness_CIE1976"], ["lightness_CIE1976"]),
    ("colour.colorimetry.tests.test_lightness", "TestLightnessFairchild2010", ["test_lightness_Fairchild2010", "test_n_dimensional_lightness_Fairchild2010", "test_nan_lightness_Fairchild2010"], ["lightness_Fairchild2010"]),
    ("colour.colorimetry.tests.test_lightness", "TestLightnessFairchild2011", ["test_lightness_Fairchild2011", "test_n_dimensional_lightness_Fairchild2011", "test_nan_lightness_Fairchild2011"], ["lightness_Fairchild2011"]),
    ("colour.colorimetry.tests.test_lightness", "TestLightnessAbebe2017", ["test_lightness_Abebe2017", "test_n_dimensional_lightness_Abebe2017", "test_nan_lightness_Abebe2017"], ["lightness_Abebe2017"]),
    ("colour.colorimetry.tests.test_luminance", "TestLuminanceNewhall1943", ["test_luminance_Newhall1943", "test_n_dimensional_luminance_Newhall1943", "test_nan_luminance_Newhall1943"], ["luminance_Newhall1943"]),
    ("colour.colorimetry.tests.test_luminance", "TestLuminanceASTMD1535", ["test_luminance_ASTMD1535", "test_n_dimensional_luminance_ASTMD1535", "test_nan_luminance_ASTMD1535"], ["luminance_ASTMD1535"]),
    ("colour.colorimetry.tests.test_luminance", "TestIntermediateLuminanceFunctionCIE1976", ["test_intermediate_luminance_function_CIE1976", "test_n_dimensional_intermediate_luminance_function_CIE1976", "test_nan_intermediate_luminance_function_CIE1976"], ["intermediate_luminance_function_CIE1976"]),
    ("colour.colorimetry.tests.test_luminance", "TestLuminanceCIE1976", ["test_luminance_CIE1976", "test_n_dimensional_luminance_CIE1976", "test_nan_luminance_CIE1976"], ["luminance_CIE1976"]),
    ("colour.colorimetry.tests.test_luminance", "TestLuminanceFairchild2010", ["test_luminance_Fairchild2010", "test_n_dimensional_luminance_Fairchild2010", "test_nan_luminance_Fairchild2010"], ["luminance_Fairchild2010"]),
    ("colour.colorimetry.tests.test_luminance", "TestLuminanceFairchild2011", ["test_luminance_Fairchild2011", "test_n_dimensional_luminance_Fairchild2011", "test_nan_luminance_Fairchild2011"], ["luminance_Fairchild2011"]),
    ("colour.colorimetry.tests.test_luminance", "TestLuminanceAbebe2017", ["test_luminance_Abebe2017", "test_n_dimensional_luminance_Abebe2017", "test_nan_luminance_Abebe2017"], ["luminance_Abebe2017"]),
    ("colour.adaptation.tests.test_vonkries", "TestMatrixChromaticAdaptationVonKries", ["test_n_dimensional_matrix_chromatic_adaptation_VonKries", "test_nan_matrix_chromatic_adaptation_VonKries"], ["matrix_chromatic_adaptation_VonKries"]),
    ("colour.adaptation.tests.test_vonkries", "TestChromaticAdaptationVonKries", ["test_n_dimensional_chromatic_adaptation_VonKries", "test_nan_chromatic_adaptation_VonKries"], ["chromatic_adaptation_VonKries"]),
    ("colour.models.rgb.transfer_functions.tests.test_common", "TestCV_range", ["test_CV_range"], ["CV_range"]),
    ("colour.models.rgb.transfer_functions.tests.test_common", "TestLegalToFull", ["test_legal_to_full", "test_n_dimensional_legal_to_full", "test_nan_legal_to_full"], ["legal_to_full"]),
    ("colour.models.rgb.transfer_functions.tests.test_common", "TestFullToLegal", ["test_full_to_legal", "test_n_dimensional_full_to_legal", "test_nan_full_to_legal"], ["full_to_legal"]),
    ("colour.models.rgb.tests.test_derivation", "TestRGBLuminanceEquation", ["test_RGB_luminance_equation"], ["RGB_luminance_equation"]),
    ("colour.models.rgb.tests.test_derivation", "TestRGBLuminance", ["test_RGB_luminance", "test_n_dimensional_RGB_luminance"], ["RGB_luminance"]),
    ("colour.models.rgb.transfer_functions.tests.test_aces", "TestLogEncoding_ACEScct", ["test_log_encoding_ACEScct", "test_n_dimensional_log_encoding_ACEScct", "test_ACEScc_equivalency_log_encoding_ACEScct", "test_nan_log_encoding_ACEScct"], ["log_encoding_ACEScct", "log_encoding_ACEScc"]),
    ("colour.models.rgb.transfer_functions.tests.test_aces", "TestLogDecoding_ACEScct", ["test_log_decoding_ACEScct", "test_n_dimensional_log_decoding_ACEScct", "test_ACEScc_equivalency_log_decoding_ACEScct", "test_nan_log_decoding_ACEScct"], ["log_decoding_ACEScct", "log_decoding_ACEScc"]),
    ("colour.volume.tests.test_spectrum", "TestGeneratePulseWaves", ["test_generate_pulse_waves"], ["generate_pulse_waves"]),
    ("colour.volume.tests.test_spectrum", "TestXYZOuterSurface", ["test_XYZ_outer_surface"], ["XYZ_outer_surface"]),
    ("colour.colorimetry.tests.test_tristimulus_values", "TestSd_to_XYZ_ASTME308", ["test_sd_to_XYZ_ASTME308_mi_1nm", "test_sd_to_XYZ_ASTME308_mi_5nm", "test_raise_exception_sd_to_XYZ_ASTME308"], ["sd_to_XYZ_ASTME308"]),
    ("colour.colorimetry.tests.test_tristimulus_values", "TestMsds_to_XYZ_ASTME308", ["test_msds_to_XYZ_ASTME308", "test_raise_exception_msds_to_XYZ_ASTME308"], ["msds_to_XYZ_ASTME308"]),
    ("colour.colorimetry.tests.test_tristimulus_values", "TestAbsoluteIntegrationToXYZ", ["test_absolute_integration_to_TVS_1nm", "test_absolute_integration_to_TVS_5nm"], ["sd_to_XYZ", "sd_to_XYZ_ASTME308", "sd_to_XYZ_integration", "msds_to_XYZ", "msds_to_XYZ_ASTME308", "msds_to_XYZ_integration"]),
    ("colour.models.rgb.transfer_functions.tests.test_itur_bt_2100", "TestOotf_BT2100_HLG_1", ["test_ootf_BT2100_HLG_1", "test_n_dimensional_ootf_BT2100_HLG_1"], ["ootf_BT2100_HLG_1"]),
    ("colour.models.rgb.transfer_functions.tests.test_itur_bt_2100", "TestOotf_inverse_BT2100_HLG_1", ["test_ootf_inverse_BT2100_HLG_1", "test_n_dimensional_ootf_inverse_BT2100_HLG_1", "test_nan_ootf_inverse_BT2100_HLG_1"], ["ootf_inverse_BT2100_HLG_1"]),
    ("colour.recovery.tests.test_meng2015", "TestXYZ_to_sd_Meng2015", ["test_XYZ_to_sd_Meng2015"], ["XYZ_to_sd_Meng2015"]),
    ("colour.recovery.tests.test_jakob2019", "TestXYZ_to_sd_Jakob2019", ["test_XYZ_to_sd_Jakob2019"], ["XYZ_to_sd_Jakob2019"]),
    ("colour.colorimetry.tests.test_transformations", "TestRGB_2_degree_cmfs_to_XYZ_2_degree_cmfs", ["test_RGB_2_degree_cmfs_to_XYZ_2_degree_cmfs", "test_n_dimensional_RGB_2_degree_cmfs_to_XYZ_2_degree_cmfs", "test_nan_RGB_2_degree_cmfs_to_XYZ_2_degree_cmfs"], ["RGB_2_degree_cmfs_to_XYZ_2_degree_cmfs"]),
    ("colour.colorimetry.tests.test_transformations", "TestRGB_10_degree_cmfs_to_XYZ_10_degree_cmfs", ["test_RGB_10_degree_cmfs_to_XYZ_10_degree_cmfs", "test_n_dimensional_RGB_10_degree_cmfs_to_XYZ_10_degree_cmfs", "test_nan_RGB_10_degree_cmfs_to_XYZ_10_degree_cmfs"], ["RGB_10_degree_cmfs_to_XYZ_10_degree_cmfs"]),
    ("colour.colorimetry.tests.test_transformations", "TestRGB_10_degree_cmfs_to_LMS_10_degree_cmfs", ["test_RGB_10_degree_cmfs_to_LMS_10_degree_cmfs", "test_n_dimensional_RGB_10_degree_cmfs_to_LMS_10_degree_cmfs", "test_nan_RGB_10_degree_cmfs_to_LMS_10_degree_cmfs"], ["RGB_10_degree_cmfs_to_LMS_10_degree_cmfs"]),
    ("colour.colorimetry.tests.test_transformations", "TestLMS_2_degree_cmfs_to_XYZ_2_degree_cmfs", ["test_LMS_2_degree_cmfs_to_XYZ_2_degree_cmfs", "test_n_dimensional_LMS_2_degree_cmfs_to_XYZ_2_degree_cmfs", "test_nan_LMS_2_degree_cmfs_to_XYZ_2_degree_cmfs"], ["LMS_2_degree_cmfs_to_XYZ_2_degree_cmfs"]),
    ("colour.colorimetry.tests.test_transformations", "TestLMS_10_degree_cmfs_to_XYZ_10_degree_cmfs", ["test_LMS_10_degree_cmfs_to_XYZ_10_degree_cmfs", "test_n_dimensional_LMS_10_degree_cmfs_to_XYZ_10_degree_cmfs", "test_nan_LMS_10_degree_cmfs_to_XYZ_10_degree_cmfs"], ["LMS_10_degree_cmfs_to_XYZ_10_degree_cmfs"]),
    ("colour.colorimetry.tests.test_whiteness", "TestWhitenessBerger1959", ['test_whiteness_Berger1959', 'test_n_dimensional_whiteness_Berger1959', 'test_nan_whiteness_Berger1959'], ["whiteness_Berger1959"]),
    ("colour.colorimetry.tests.test_whiteness", "TestWhitenessTaube1960", ['test_whiteness_Taube1960', 'test_n_dimensional_whiteness_Taube1960', 'test_nan_whiteness_Berger1959'], ["whiteness_Taube1960"]),
    ("colour.colorimetry.tests.test_whiteness", "TestWhitenessStensby1968", ['test_whiteness_Stensby1968', 'test_n_dimensional_whiteness_Stensby1968', 'test_nan_whiteness_Stensby1968'], ["whiteness_Stensby1968"]),
    ("colour.colorimetry.tests.test_whiteness", "TestWhitenessASTM313", ['test_whiteness_ASTME313', 'test_n_dimensional_whiteness_ASTME313', 'test_nan_whiteness_ASTME313'], ["whiteness_ASTME313"]),
    ("colour.colorimetry.tests.test_whiteness", "TestWhitenessGanz1979", ['test_whiteness_Ganz1979', 'test_n_dimensional_whiteness_Ganz1979', 'test_nan_whiteness_Ganz1979'], ["whiteness_Ganz1979"]),
    ("colour.colorimetry.tests.test_whiteness", "TestWhitenessCIE2004", ['test_whiteness_CIE2004', 'test_n_dimensional_whiteness_CIE2004', 'test_nan_whiteness_CIE2004'], ["whiteness_CIE2004"]),
    ("colour.colorimetry.tests.test_yellowness", "TestYellownessASTMD1925", ['test_yellowness_ASTMD1925', 'test_n_dimensional_yellowness_ASTMD1925', 'test_nan_yellowness_ASTMD1925'], ["yellowness_ASTMD1925"]),
    ("colour.colorimetry.tests.test_yellowness", "TestYellownessASTM313Alternative", ['test_yellowness_ASTME313_alternative', 'test_n_dimensional_yellowness_ASTME313_alternative', 'test_nan_yellowness_ASTME313_alternative'], ["yellowness_ASTME313_alternative"]),
    ("colour.colorimetry.tests.test_yellowness", "TestYellownessASTM313", ['test_yellowness_ASTME313', 'test_n_dimensional_yellowness_ASTME313', 'test_nan_yellowness_ASTME313'], ["yellowness_ASTME313"]),
    ("colour.recovery.tests.test_smits1999", "TestRGB_to_sd_Smits1999", ["test_RGB_to_sd_Smits1999"], ["RGB_to_sd_Smits1999", "XYZ_to_RGB_Smits1999"]),
    ("colour.colorimetry.tests.test_tristimulus_values", "TestLagrangeCoefficientsASTME2022", ["test_lagrange_coefficients_ASTME2022"], ["lagrange_coefficients_ASTME2022"]),
    ("colour.colorimetry.tests.test_tristimulus_values", "TestTristimulusWeightingFactorsASTME2022", ["test_tristimulus_weighting_factors_ASTME2022"], ["tristimulus_weighting_factors_ASTME2022"]),
    ("colour.volume.tests.test_spectrum", "TestIsWithinVisibleSpectrum", ["test_is_within_visible_spectrum", "test_n_dimensional_is_within_visible_spectrum", "test_nan_is_within_visible_spectrum"], ["is_within_visible_spectrum"]),
    ("colour.volume.tests.test_macadam_limits", "TestIsWithinMacadamLimits", ["test_is_within_macadam_limits", "test_n_dimensional_is_within_macadam_limits", "test_nan_is_within_macadam_limits"], ["is_within_macadam_limits"]),
    ("colour.volume.tests.test_mesh", "TestIsWithinMeshVolume", ["test_is_within_mesh_volume", "test_n_dimensional_is_within_mesh_volume", "test_nan_is_within_mesh_volume"], ["is_within_mesh_volume"]),
    ("colour.volume.tests.test_pointer_gamut", "TestIsWithinPointerGamut", ["test_is_within_pointer_gamut", "test_n_dimensional_is_within_pointer_gamut", "test_nan_is_within_pointer_gamut"], ["is_within_pointer_gamut"]),
    ("colour.models.rgb.transfer_functions.tests.test_aces", "TestLogEncoding_ACESproxy", ['test_log_encoding_ACESproxy', 'test_n_dimensional_log_encoding_ACESproxy', 'test_nan_log_encoding_ACESproxy'], ["log_encoding_ACESproxy"]),
    ("colour.models.rgb.transfer_functions.tests.test_aces", "TestLogDecoding_ACESproxy", ['test_log_decoding_ACESproxy', 'test_n_dimensional_log_decoding_ACESproxy', 'test_nan_log_decoding_ACESproxy'], ["log_decoding_ACESproxy"]),
    ("colour.models.rgb.transfer_functions.tests.test_aces", "TestLogEncoding_ACEScc", ['test_log_encoding_ACEScc', 'test_n_dimensional_log_encoding_ACEScc', 'test_nan_log_encoding_ACEScc'], ["log_encoding_ACEScc"]),
    ("colour.models.rgb.transfer_functions.tests.test_aces", "TestLogDecoding_ACEScc", ['test_log_decoding_ACEScc', 'test_n_dimensional_log_decoding_ACEScc', 'test_nan_log_decoding_ACEScc'], ["log_decoding_ACEScc"]),
    ("colour.models.rgb.transfer_functions.tests.test_arri", "TestLogEncoding_ARRILogC3", ['test_log_encoding_ARRILogC3', 'test_n_dimensional_log_encoding_ARRILogC3', 'test_nan_log_encoding_ARRILogC3'], ["log_encoding_ARRILogC3"]),
    ("colour.models.rgb.transfer_functions.tests.test_arri", "TestLogDecoding_ARRILogC3", ['test_log_decoding_ARRILogC3', 'test_n_dimensional_log_decoding_ARRILogC3', 'test_nan_log_decoding_ARRILogC3'], ["log_decoding_ARRILogC3"]),
    ("colour.models.rgb.transfer_functions.tests.test_sony", "TestLogEncoding_SLog", ['test_log_encoding_SLog', 'test_n_dimensional_log_encoding_SLog', 'test_nan_log_encoding_SLog'], ["log_encoding_SLog"]),
    ("colour.models.rgb.transfer_functions.tests.test_sony", "TestLogDecoding_SLog", ['test_log_decoding_SLog', 'test_n_dimensional_log_decoding_SLog', 'test_nan_log_decoding_SLog'], ["log_decoding_SLog"]),
    ("colour.models.rgb.transfer_functions.tests.test_sony", "TestLogEncoding_SLog2", ['test_log_encoding_SLog2', 'test_n_dimensional_log_encoding_SLog2', 'test_nan_log_encoding_SLog2'], ["log_encoding_SLog2"]),
    ("colour.models.rgb.transfer_functions.tests.test_sony", "TestLogDecoding_SLog2", ['test_log_decoding_SLog2', 'test_n_dimensional_log_decoding_SLog2', 'test_nan_log_decoding_SLog2'], ["log_decoding_SLog2"]),
    ("colour.models.rgb.transfer_functions.tests.test_sony", "TestLogEncoding_SLog3", ['test_log_encoding_SLog3', 'test_n_dimensional_log_encoding_SLog3', 'test_nan_log_encoding_SLog3'], ["log_encoding_SLog3"]),
    ("colour.models.rgb.transfer_functions.tests.test_sony", "TestLogDecoding_SLog3", ['test_log_decoding_SLog3', 'test_n_dimensional_log_decoding_SLog3', 'test_nan_log_decoding_SLog3'], ["log_decoding_SLog3"]),
    ("colour.models.rgb.transfer_functions.tests.test_panasonic_vlog", "TestLogEncoding_VLog", ['test_log_encoding_VLog', 'test_n_dimensional_log_encoding_VLog', 'test_nan_log_encoding_VLog'], ["log_encoding_VLog"]),
    ("colour.models.rgb.transfer_functions.tests.test_panasonic_vlog", "TestLogDecoding_VLog", ['test_log_decoding_VLog', 'test_n_dimensional_log_decoding_VLog', 'test_nan_log_decoding_VLog'], ["log_decoding_VLog"]),
    ("colour.models.rgb.transfer_functions.tests.test_gamma", "TestGammaFunction", ['test_gamma_function', 'test_n_dimensional_gamma_function', 'test_nan_gamma_function'], ["gamma_function"]),
    ("colour.models.rgb.transfer_functions.tests.test_itur_bt_2100", "TestOotf_BT2100_PQ", ['test_ootf_BT2100_PQ', 'test_n_dimensional_ootf_BT2100_PQ', 'test_nan_ootf_BT2100_PQ'], ["ootf_BT2100_PQ"]),
    ("colour.models.rgb.transfer_functions.tests.test_itur_bt_2100", "TestOotf_inverse_BT2100_PQ", ['test_ootf_inverse_BT2100_PQ', 'test_n_dimensional_ootf_inverse_BT2100_PQ', 'test_nan_ootf_inverse_BT2100_PQ'], ["ootf_inverse_BT2100_PQ"]),
    ("colour.models.rgb.transfer_functions.tests.test_itur_bt_2100", "TestOotf_BT2100_HLG_2", ['test_ootf_BT2100_HLG_2', 'test_n_dimensional_ootf_BT2100_HLG_2'], ["ootf_BT2100_HLG_2"]),
    ("colour.models.rgb.transfer_functions.tests.test_itur_bt_2100", "TestOotf_inverse_BT2100_HLG_2", ['test_ootf_inverse_BT2100_HLG_2', 'test_n_dimensional_ootf_inverse_BT2100_HLG_2', 'test_nan_ootf_inverse_BT2100_HLG_2'], ["ootf_inverse_BT2100_HLG_2"]),
    ("colour.models.rgb.tests.test_derivation", "TestPrimariesWhitepoint", ["test_primaries_whitepoint", "test_nan_primaries_whitepoint"], ["primaries_whitepoint"]),
    ("colour.adaptation.tests.test_cie1994", "TestChromaticAdaptationCIE1994", ["test_chromatic_adaptation_CIE1994", "test_n_dimensional_chromatic_adaptation_CIE1994", "test_nan_chromatic_adaptation_CIE1994"], ["chromatic_adaptation_CIE1994"]),
    ("colour.adaptation.tests.test_cmccat2000", "TestChromaticAdaptationForwardCMCCAT2000", ["test_chromatic_adaptation_forward_CMCCAT2000", "test_n_dimensional_chromatic_adaptation_forward_CMCCAT2000", "test_nan_chromatic_adaptation_forward_CMCCAT2000"], ["chromatic_adaptation_forward_CMCCAT2000"]),
    ("colour.adaptation.tests.test_cmccat2000", "TestChromaticAdaptationInverseCMCCAT2000", ["test_chromatic_adaptation_inverse_CMCCAT2000", "test_n_dimensional_chromatic_adaptation_inverse_CMCCAT2000", "test_nan_chromatic_adaptation_inverse_CMCCAT2000"], ["chromatic_adaptation_inverse_CMCCAT2000"]),
    ("colour.adaptation.tests.test_cmccat2000", "TestChromaticAdaptationCMCCAT2000", ["test_chromatic_adaptation_CMCCAT2000"], ["chromatic_adaptation_forward_CMCCAT2000", "chromatic_adaptation_inverse_CMCCAT2000", "chromatic_adaptation_CMCCAT2000"]),
    ("colour.adaptation.tests.test_fairchild2020", "TestMatrixChromaticAdaptationVonKries", ["test_matrix_chromatic_adaptation_vk20", "test_n_dimensional_matrix_chromatic_adaptation_vk20", "test_nan_matrix_chromatic_adaptation_vk20"], ["matrix_chromatic_adaptation_vk20"]),
    ("colour.adaptation.tests.test_fairchild2020", "TestChromaticAdaptationVonKries", ["test_chromatic_adaptation_vK20", "test_n_dimensional_chromatic_adaptation_vK20", "test_nan_chromatic_adaptation_vK20"], ["chromatic_adaptation_vK20"]),
    ("colour.adaptation.tests.test_zhai2018", "TestChromaticAdaptationZhai2018", ["test_chromatic_adaptation_Zhai2018", "test_n_dimensional_chromatic_adaptation_Zhai2018", "test_nan_chromatic_adaptation_Zhai2018"], ["chromatic_adaptation_Zhai2018"]),
    ("colour.adaptation.tests.test_li2025", "TestChromaticAdaptationLi2025", ["test_chromatic_adaptation_Li2025", "test_n_dimensional_chromatic_adaptation_Li2025", "test_nan_chromatic_adaptation_Li2025"], ["chromatic_adaptation_Li2025"]),
    ("colour.models.tests.test_cie_luv", "TestXYZ_to_Luv", ["test_XYZ_to_Luv", "test_n_dimensional_XYZ_to_Luv", "test_nan_XYZ_to_Luv"], ["XYZ_to_Luv"]),
    ("colour.models.tests.test_cie_luv", "TestLuv_to_XYZ", ["test_Luv_to_XYZ", "test_n_dimensional_Luv_to_XYZ", "test_nan_Luv_to_XYZ"], ["Luv_to_XYZ"]),
    ("colour.models.tests.test_cie_luv", "TestLuv_to_uv", ["test_Luv_to_uv", "test_n_dimensional_Luv_to_uv", "test_nan_Luv_to_uv"], ["Luv_to_uv"]),
    ("colour.models.tests.test_cie_luv", "Testuv_to_Luv", ["test_uv_to_Luv", "test_n_dimensional_uv_to_Luv", "test_nan_uv_to_Luv"], ["uv_to_Luv"]),
    ("colour.models.tests.test_cie_luv", "TestLuv_uv_to_xy", ["test_Luv_uv_to_xy", "test_n_dimensional_Luv_uv_to_xy", "test_nan_Luv_uv_to_xy"], ["Luv_uv_to_xy"]),
    ("colour.models.tests.test_cie_luv", "TestXy_to_Luv_uv", ["test_xy_to_Luv_uv", "test_n_dimensional_xy_to_Luv_uv", "test_nan_xy_to_Luv_uv"], ["xy_to_Luv_uv"]),
    ("colour.models.tests.test_cie_uvw", "TestXYZ_to_UVW", ["test_XYZ_to_UVW", "test_n_dimensional_XYZ_to_UVW", "test_nan_XYZ_to_UVW"], ["XYZ_to_UVW"]),
    ("colour.models.tests.test_cie_uvw", "TestUVW_to_XYZ", ["test_UVW_to_XYZ", "test_n_dimensional_UVW_to_XYZ", "test_nan_UVW_to_XYZ"], ["UVW_to_XYZ"]),
    # colour's LCHab/LCHuv are its Jab_to_JCh / JCh_to_Jab (colour/models/tests/test_common.py).
    ("colour.models.tests.test_common", "TestJab_to_JCh", ["test_Jab_to_JCh", "test_n_dimensional_Jab_to_JCh", "test_nan_Jab_to_JCh"], ["Jab_to_JCh"]),
    ("colour.models.tests.test_common", "TestJCh_to_Jab", ["test_JCh_to_Jab", "test_n_dimensional_JCh_to_Jab", "test_nan_JCh_to_Jab"], ["JCh_to_Jab"]),
    ("colour.models.tests.test_cie_xyy", "TestxyY_to_xy", ["test_xyY_to_xy", "test_n_dimensional_xyY_to_xy", "test_nan_xyY_to_xy"], ["xyY_to_xy"]),
    ("colour.models.tests.test_cie_xyy", "Testxy_to_xyY", ["test_xy_to_xyY", "test_n_dimensional_xy_to_xyY", "test_nan_xy_to_xyY"], ["xy_to_xyY"]),
    ("colour.colorimetry.tests.test_dominant", "TestDominantWavelength", ["test_dominant_wavelength", "test_n_dimensional_dominant_wavelength", "test_nan_dominant_wavelength"], ["dominant_wavelength"]),
    ("colour.colorimetry.tests.test_dominant", "TestComplementaryWavelength", ["test_complementary_wavelength", "test_n_dimensional_complementary_wavelength", "test_nan_complementary_wavelength"], ["complementary_wavelength"]),
    ("colour.colorimetry.tests.test_dominant", "TestExcitationPurity", ["test_excitation_purity", "test_n_dimensional_excitation_purity", "test_nan_excitation_purity"], ["excitation_purity"]),
    ("colour.colorimetry.tests.test_dominant", "TestColorimetricPurity", ["test_colorimetric_purity", "test_n_dimensional_colorimetric_purity", "test_nan_colorimetric_purity"], ["colorimetric_purity"]),
    ("colour.colorimetry.tests.test_photometry", "TestLuminousFlux", ["test_luminous_flux"], ["luminous_flux"]),
    ("colour.colorimetry.tests.test_photometry", "TestLuminousEfficiency", ["test_luminous_efficiency"], ["luminous_efficiency"]),
    ("colour.colorimetry.tests.test_photometry", "TestLuminousEfficacy", ["test_luminous_efficacy"], ["luminous_efficacy"]),
    ("colour.colorimetry.tests.test_generation", "TestSdConstant", ["test_sd_constant"], ["sd_constant"]),
    ("colour.colorimetry.tests.test_generation", "TestSdZeros", ["test_sd_zeros"], ["sd_zeros"]),
    ("colour.colorimetry.tests.test_generation", "TestSdOnes", ["test_sd_ones"], ["sd_ones"]),
    ("colour.colorimetry.tests.test_generation", "TestMsdsConstant", ["test_msds_constant"], ["msds_constant"]),
    ("colour.colorimetry.tests.test_generation", "TestMsdsZeros", ["test_msds_zeros"], ["msds_zeros"]),
    ("colour.colorimetry.tests.test_generation", "TestMsdsOnes", ["test_msds_ones"], ["msds_ones"]),
    ("colour.colorimetry.tests.test_lefs", "TestMesopicWeightingFunction", ["test_mesopic_weighting_function", "test_n_dimensional_mesopic_weighting_function", "test_nan_mesopic_weighting_function"], ["mesopic_weighting_function"]),
    ("colour.colorimetry.tests.test_generation", "TestSdGaussianNormal", ["test_sd_gaussian_normal"], ["sd_gaussian_normal"]),
    ("colour.colorimetry.tests.test_generation", "TestSdGaussianFwhm", ["test_sd_gaussian_fwhm"], ["sd_gaussian_fwhm"]),
    ("colour.colorimetry.tests.test_generation", "TestSdGaussian", ["test_sd_gaussian"], ["sd_gaussian"]),
    ("colour.colorimetry.tests.test_generation", "TestSdSingleLedOhno2005", ["test_sd_single_led_Ohno2005"], ["sd_single_led_Ohno2005"]),
    ("colour.colorimetry.tests.test_generation", "TestSdSingleLed", ["test_sd_single_led"], ["sd_single_led"]),
    ("colour.colorimetry.tests.test_generation", "TestSdMultiLedsOhno2005", ["test_sd_multi_leds_Ohno2005"], ["sd_multi_leds_Ohno2005"]),
    ("colour.colorimetry.tests.test_generation", "TestSdMultiLeds", ["test_sd_multi_leds"], ["sd_multi_leds"]),
    ("colour.colorimetry.tests.test_lefs", "TestSdMesopicLuminousEfficiencyFunction", ["test_sd_mesopic_luminous_efficiency_function"], ["sd_mesopic_luminous_efficiency_function"]),
    ("colour.colorimetry.tests.test_illuminants", "TestDaylightLocusFunction", ["test_daylight_locus_function", "test_n_dimensional_daylight_locus_function", "test_nan_daylight_locus_function"], ["daylight_locus_function"]),
    ("colour.colorimetry.tests.test_blackbody", "TestPlanckLaw", ["test_planck_law", "test_n_dimensional_planck_law", "test_nan_planck_law"], ["planck_law"]),
    ("colour.colorimetry.tests.test_blackbody", "TestSdBlackbody", ["test_sd_blackbody"], ["sd_blackbody"]),
    ("colour.colorimetry.tests.test_blackbody", "TestRayleighJeansLaw", ["test_rayleigh_jeans_law", "test_n_dimensional_rayleigh_jeans_law", "test_nan_rayleigh_jeans_law"], ["rayleigh_jeans_law"]),
    ("colour.colorimetry.tests.test_blackbody", "TestSdRayleighJeans", ["test_sd_rayleigh_jeans"], ["sd_rayleigh_jeans"]),
    ("colour.colorimetry.tests.test_illuminants", "TestSdCIEStandardIlluminantA", ["test_sd_CIE_standard_illuminant_A"], ["sd_CIE_standard_illuminant_A"]),
    ("colour.models.rgb.tests.test_derivation", "TestChromaticallyAdaptedPrimaries", ["test_chromatically_adapted_primaries", "test_nan_chromatically_adapted_primaries"], ["chromatically_adapted_primaries"]),
    ("colour.colorimetry.tests.test_tristimulus_values", "TestWavelength_to_XYZ", ["test_wavelength_to_XYZ", "test_n_dimensional_wavelength_to_XYZ"], ["wavelength_to_XYZ"]),
    ("colour.models.tests.test_cie_ucs", "TestXYZ_to_UCS", ["test_XYZ_to_UCS", "test_n_dimensional_XYZ_to_UCS", "test_nan_XYZ_to_UCS"], ["XYZ_to_UCS"]),
    ("colour.models.tests.test_cie_ucs", "TestUCS_to_XYZ", ["test_UCS_to_XYZ", "test_n_dimensional_UCS_to_XYZ", "test_nan_UCS_to_XYZ"], ["UCS_to_XYZ"]),
    ("colour.models.tests.test_cie_ucs", "TestUCS_to_uv", ["test_UCS_to_uv", "test_n_dimensional_UCS_to_uv", "test_nan_UCS_to_uv"], ["UCS_to_uv"]),
    ("colour.models.tests.test_cie_ucs", "Testuv_to_UCS", ["test_uv_to_UCS", "test_n_dimensional_uv_to_UCS", "test_nan_uv_to_UCS"], ["uv_to_UCS"]),
    ("colour.models.tests.test_cie_ucs", "TestUCS_uv_to_xy", ["test_UCS_uv_to_xy", "test_n_dimensional_UCS_uv_to_xy", "test_nan_UCS_uv_to_xy"], ["UCS_uv_to_xy"]),
    ("colour.models.tests.test_cie_ucs", "TestXy_to_UCS_uv", ["test_xy_to_UCS_uv", "test_n_dimensional_xy_to_UCS_uv", "test_nan_xy_to_UCS_uv"], ["xy_to_UCS_uv"]),
    ("colour.models.tests.test_cie_ucs", "TestXYZ_to_CIE1960UCS", ["test_XYZ_to_CIE1960UCS", "test_n_dimensional_XYZ_to_CIE1960UCS", "test_nan_XYZ_to_CIE1960UCS"], ["XYZ_to_CIE1960UCS"]),
    ("colour.models.tests.test_cie_ucs", "TestCIE1960UCS_to_XYZ", ["test_CIE1960UCS_to_XYZ", "test_n_dimensional_CIE1960UCS_to_XYZ", "test_nan_CIE1960UCS_to_XYZ"], ["CIE1960UCS_to_XYZ"]),
    ("colour.quality.tests.test_ssi", "TestSpectralSimilarityIndex", ["test_spectral_similarity_index"], ["spectral_similarity_index"]),
    ("colour.temperature.tests.test_kang2002", "TestXy_to_CCT_Kang2002", ["test_xy_to_CCT_Kang2002", "test_n_dimensional_xy_to_CCT_Kang2002", "test_nan_xy_to_CCT_Kang2002"], ["xy_to_CCT_Kang2002"]),
    ("colour.temperature.tests.test_krystek1985", "TestUv_to_CCT_Krystek1985", ["test_uv_to_CCT_Krystek1985", "test_n_dimensional_uv_to_CCT_Krystek1985", "test_nan_uv_to_CCT_Krystek1985"], ["uv_to_CCT_Krystek1985"]),
    # colour.temperature's per-method functions (chromata's functions of those names).
    ("colour.temperature.tests.test_kang2002", "TestCCT_to_xy_Kang2002", ["test_CCT_to_xy_Kang2002", "test_n_dimensional_CCT_to_xy_Kang2002", "test_nan_CCT_to_xy_Kang2002"], ["CCT_to_xy_Kang2002"]),
    ("colour.temperature.tests.test_krystek1985", "TestCCT_to_uv_Krystek1985", ["test_CCT_to_uv_Krystek1985", "test_n_dimensional_CCT_to_uv_Krystek1985", "test_nan_CCT_to_uv_Krystek1985"], ["CCT_to_uv_Krystek1985"]),
    ("colour.temperature.tests.test_mccamy1992", "Testxy_to_CCT_McCamy1992", ["test_xy_to_CCT_McCamy1992", "test_n_dimensional_xy_to_CCT_McCamy1992", "test_nan_xy_to_CCT_McCamy1992"], ["xy_to_CCT_McCamy1992"]),
    ("colour.temperature.tests.test_mccamy1992", "TestCCT_to_xy_McCamy1992", ["test_n_dimensional_CCT_to_xy_McCamy1992", "test_nan_CCT_to_xy_McCamy1992"], ["CCT_to_xy_McCamy1992"]),
    ("colour.temperature.tests.test_hernandez1999", "Testxy_to_CCT_Hernandez1999", ["test_xy_to_CCT_Hernandez1999", "test_n_dimensional_xy_to_CCT_Hernandez1999", "test_nan_xy_to_CCT_Hernandez1999"], ["xy_to_CCT_Hernandez1999"]),
    ("colour.temperature.tests.test_hernandez1999", "TestCCT_to_xy_Hernandez1999", ["test_n_dimensional_CCT_to_xy_Hernandez1999", "test_nan_CCT_to_xy_Hernandez1999"], ["CCT_to_xy_Hernandez1999"]),
    ("colour.temperature.tests.test_cie_d", "TestXy_to_CCT_CIE_D", ["test_xy_to_CCT_CIE_D", "test_n_dimensional_xy_to_CCT_CIE_D", "test_nan_xy_to_CCT_CIE_D"], ["xy_to_CCT_CIE_D"]),
    ("colour.temperature.tests.test_cie_d", "TestCCT_to_xy_CIE_D", ["test_CCT_to_xy_CIE_D", "test_n_dimensional_CCT_to_xy_CIE_D", "test_nan_CCT_to_xy_CIE_D"], ["CCT_to_xy_CIE_D"]),
    ("colour.temperature.tests.test_ohno2013", "TestUv_to_CCT_Ohno2013", ["test_n_dimensional_uv_to_CCT_Ohno2013", "test_nan_uv_to_CCT_Ohno2013"], ["uv_to_CCT_Ohno2013"]),
    ("colour.temperature.tests.test_ohno2013", "TestCCT_to_uv_Ohno2013", ["test_CCT_to_uv_Ohno2013", "test_n_dimensional_CCT_to_uv_Ohno2013", "test_nan_CCT_to_uv_Ohno2013"], ["CCT_to_uv_Ohno2013"]),
    ("colour.temperature.tests.test_ohno2013", "Test_XYZ_to_CCT_Ohno2013", ["test_n_dimensional_XYZ_to_CCT_Ohno2013", "test_nan_XYZ_to_CCT_Ohno2013"], ["XYZ_to_CCT_Ohno2013"]),
    ("colour.temperature.tests.test_ohno2013", "Test_CCT_to_XYZ_Ohno2013", ["test_CCT_to_XYZ_Ohno2013", "test_n_dimensional_CCT_to_XYZ_Ohno2013", "test_nan_CCT_to_uv_Ohno2013"], ["CCT_to_XYZ_Ohno2013"]),
    ("colour.temperature.tests.test_robertson1968", "TestUv_to_CCT_Robertson1968", ["test_uv_to_CCT_Robertson1968", "test_n_dimensional_uv_to_CCT_Robertson1968", "test_nan_uv_to_CCT_Robertson1968"], ["uv_to_CCT_Robertson1968"]),
    ("colour.temperature.tests.test_robertson1968", "TestCCT_to_uv_Robertson1968", ["test_CCT_to_uv_Robertson1968", "test_n_dimensional_CCT_to_uv_Robertson1968", "test_nan_CCT_to_uv_Robertson1968"], ["CCT_to_uv_Robertson1968"]),
    ("colour.temperature.tests.test_planck1900", "TestUv_to_CCT_Planck1900", ["test_uv_to_CCT_Planck1900", "test_n_dimensional_uv_to_CCT_Planck1900", "test_nan_uv_to_CCT_Planck1900"], ["uv_to_CCT_Planck1900"]),
    ("colour.temperature.tests.test_planck1900", "TestCCT_to_uv_Planck1900", ["test_CCT_to_uv_Planck1900", "test_n_dimensional_CCT_to_uv_Planck1900", "test_nan_CCT_to_uv_Planck1900"], ["CCT_to_uv_Planck1900"]),
]

SKIPPED = {
    "TestCamera_RGB_to_ACES2065_1": "its expected values (at 1e-7) come from colour's BFGS, which stops 2e-7 from "
    "the least-squares optimum that chromata's Levenberg–Marquardt reaches (a lower objective: 28.028860492676 against "
    "28.028860492725); its assertions are in test_matrix_idt_against_rawtoaces_and_colour at 1e-6, beside the "
    "published RAW to ACES v1 (Ceres) matrix",
    "TestMatrixIdt": "one of its cases expects where scipy's Nelder-Mead stops (optimisation_kwargs={'method': "
    "'Nelder-Mead'}: 0.05 from the optimum that BFGS and chromata reach); its other cases, each objective included, "
    "are asserted at its 1e-4 in test_matrix_idt_colour_expectations",
    "TestApplyMatrixColourCorrectionVandermonde::test_nan_apply_matrix_colour_correction_Vandermonde": "colour skips it "
    "on Linux and macOS (\"hangs\"); it passes a (1, 3, 4) matrix (np.dstack), which chromata refuses as not (3, terms); "
    "NaN input gives NaN colours (test_colour_correction_against_colour)",
    "TestMatrixChromaticAdaptationVonKries / TestChromaticAdaptationVonKries (value tests)": "their \"Von Kries\" case "
    "uses colour's D65-normalised HPE matrix; chromata's is the equal-energy normalised one rounded to 4 decimals (the "
    "same transform up to that rounding: 8e-6); every other transform is checked in test_von_kries_names_against_colour",
    "TestRGBLuminance::test_nan_RGB_luminance": "it passes NaN and infinite primaries and whites; chromata refuses a space "
    "that cannot exist (a ValueError naming the white or primaries), as for every space it builds; NaN RGB gives NaN Y",
    "TestWavelength_to_XYZ::test_raise_exception_wavelength_to_XYZ": "colour raises for a wavelength outside the CMFs; "
    "chromata gives NaN there (tests/test_colorimetry.py)",
    "TestPlanckLaw::test_raise_exception_planck_law": "colour raises for a wavelength ≤ 0 or NaN; chromata gives NaN for "
    "that element (a per-element problem), tested in tests/test_colorimetry.py",
    "TestSd_to_XYZ_ASTME308::test_sd_to_XYZ_ASTME308_mi_10nm / _mi_20nm": "each mixes in 401–701 nm data at 10 and 20 nm, "
    "which E308 does not define (colour warns and resamples it; chromata refuses it); their other values are checked in "
    "test_astm_e308_colour_vectors below",
    "test_fairchild1990.*": "colour computes Fairchild's degrees of adaptation from the sample, the paper from the "
    "adapting white (docs/accuracy.md); chromata follows the paper",
    "test_domain_range_scale_*": "colour's domain-range scale machinery (chromata has one scale)",
    "uv_to_CCT_Ohno2013 / XYZ_to_CCT_Ohno2013 (the value checks)": "colour's Planckian table narrows its spacing towards "
    "100000 K, chromata's keeps 1.001: within 1.1e-5 relative of colour's (test_ohno2013_names_against_colour below)",
    "CCT_to_xy_McCamy1992 / CCT_to_xy_Hernandez1999": "colour's values are where its Nelder–Mead stops on the iso-CCT line; "
    "chromata returns the point at the requested Duv (test_inverse_formulas_give_back_their_cct)",
}


def _params():
    cases = CASES + [
        (_TF + module, cls, [f"test_{f}", f"test_n_dimensional_{f}", f"test_nan_{f}"], [f]) for module, cls, f in DISPATCHED
    ]
    for module, cls, methods, names in cases:
        for m in methods:
            yield pytest.param(module, cls, m, names, id=f"{module.rsplit('.', 1)[1]}::{cls}::{m}")


@pytest.mark.parametrize("module, cls, method, names", list(_params()))
def test_colour_science_own_test(module, cls, method, names, monkeypatch):
    mod = importlib.import_module(module)
    for name in names:
        assert hasattr(mod, name), f"{module} no longer imports {name}"
        monkeypatch.setattr(mod, name, ADAPTERS[name])
    instance = getattr(mod, cls)()
    if hasattr(instance, "setup_method"):
        instance.setup_method()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        getattr(instance, method)()


def test_inverse_formulas_give_back_their_cct():
    # McCamy 1992 and Hernández-Andrés 1999 CCT → xy: the formula of the result is the CCT asked
    # for, and the result lies at the Duv asked for (distance from the exact locus). (Hernández's
    # formula jumps at 50000 K, where it switches constants, so the test stays below.)
    for method, temps in (("McCamy 1992", np.geomspace(2000, 12000, 40)), ("Hernandez 1999", np.geomspace(3000, 45000, 40))):
        for duv in (-0.01, 0.0, 0.004):
            cd = np.stack([temps, np.full_like(temps, duv)], -1)
            xy = c.CCT_to_xy(cd, method)
            back = c.xy_to_CCT(xy, method)
            np.testing.assert_allclose(back[..., 0], temps, rtol=1e-11)
            exact_duv = c.xy_to_CCT(xy)[..., 1]
            np.testing.assert_allclose(exact_duv, duv, atol=2e-4)
    # colour's own expectations satisfy the same formula (its test values, test_mccamy1992.py):
    for cct, xy in ((6505.08059131, [0.31269945, 0.32900411]), (2857.28961266, [0.42350314, 0.36129253])):
        assert abs(c.xy_to_CCT(xy, "McCamy 1992")[0] - cct) < 1e-3


def test_astm_e308_colour_vectors():
    # The values of colour-science 0.4.7's TestSd_to_XYZ_ASTME308.test_sd_to_XYZ_ASTME308_mi_10nm
    # and _mi_20nm (colour/colorimetry/tests/test_tristimulus_values.py) other than its 401–701 nm
    # data (skipped above), through the same adapter: its SD_SAMPLE reshaped as there, under its
    # illuminant A on the CIE 1931 observer's shape.
    from colour.colorimetry.tests.test_tristimulus_values import SD_SAMPLE

    cmfs = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]
    A = colour.sd_CIE_standard_illuminant_A(cmfs.shape)
    f = ADAPTERS["sd_to_XYZ_ASTME308"]
    cases = [
        ((360, 830, 10), {}, [14.47779980, 10.86358645, 2.04751388]),
        ((360, 830, 10), dict(use_practice_range=False), [14.47773312, 10.86353641, 2.04750445]),
        ((400, 700, 10), {}, [14.54137532, 10.88641727, 2.04931318]),
        ((400, 700, 10), dict(use_practice_range=False), [14.54167211, 10.88649849, 2.04930374]),
        ((400, 700, 10), dict(k=1), [15.6894283333, 11.7459084705, 2.2111080639]),
        ((360, 820, 20), {}, [14.50187464, 10.87217124, 2.04918305]),
        ((360, 820, 20), dict(use_practice_range=False), [14.50180785, 10.87212116, 2.04917361]),
        ((360, 820, 20), dict(mi_20nm_interpolation_method=False), [14.50216194, 10.87236873, 2.04977256]),
        ((400, 700, 20), {}, [14.54114025, 10.88634755, 2.04916445]),
        ((400, 700, 20), dict(use_practice_range=False), [14.54143704, 10.88642877, 2.04915501]),
        ((400, 700, 20), dict(mi_20nm_interpolation_method=False), [14.54242562, 10.88694088, 2.04919645]),
        ((360, 820, 20), dict(use_practice_range=False, mi_20nm_interpolation_method=False), [14.50209515, 10.87231865, 2.04976312]),
        ((400, 700, 20), dict(use_practice_range=False, mi_20nm_interpolation_method=False), [14.54272240, 10.88702210, 2.04918701]),
        ((400, 700, 20), dict(k=1), [15.6891747040, 11.7458332427, 2.2109475945]),
    ]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for shape, kw, expected in cases:
            sd = colour.colorimetry.reshape_sd(SD_SAMPLE, colour.SpectralShape(*shape))
            np.testing.assert_allclose(f(sd, cmfs, A, **kw), expected, atol=1e-7, err_msg=f"{shape} {kw}")


def test_ohno2013_names_against_colour():
    # colour's uv_to_CCT_Ohno2013 on 2000 random points 1100–90000 K, |Duv| ≤ 0.03: chromata's
    # function of that name (colour's 0.1 % spacing, a uniform table) within 1.1e-5 relative, and
    # both within 1e-5 of the exact CCT (the truth points' CCT).
    rng = np.random.default_rng(3)
    T = np.exp(rng.uniform(np.log(1100), np.log(90000), 2000))
    D = rng.uniform(-0.03, 0.03, 2000)
    uv = c.CCT_to_uv(np.stack([T, D], -1), shape=(360, 780, 1))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ours = c.uv_to_CCT_Ohno2013(uv)
        theirs = colour.temperature.uv_to_CCT_Ohno2013(uv)
    assert np.max(np.abs(ours[:, 0] - theirs[:, 0]) / T) < 1.2e-5
    assert np.max(np.abs(ours[:, 1] - theirs[:, 1])) < 1e-7
    assert np.max(np.abs(ours[:, 0] - T) / T) < 1e-5 and np.max(np.abs(theirs[:, 0] - T) / T) < 1e-5
    np.testing.assert_allclose(c.XYZ_to_CCT_Ohno2013(c.xy_to_XYZ(c.uv_to_xy(uv[:50]))), ours[:50], rtol=1e-10)


def test_per_method_names_refuse_what_they_cannot_do():
    with pytest.warns(c.ChromataWarning, match="optimisation_kwargs ignored"):
        c.CCT_to_xy_McCamy1992(6500, {"method": "Nelder-Mead"})
    with pytest.raises(ValueError, match="standard observers"):
        c.uv_to_CCT_Ohno2013([0.2, 0.31], cmfs=type("CMFS", (), {"name": "my camera", "shape": colour.SpectralShape(400, 700, 10)})())
    with pytest.raises(TypeError, match="cmfs must be"):
        c.uv_to_CCT_Ohno2013([0.2, 0.31], cmfs=3)
    # colour's standard observer tables give their observer and grid.
    cmfs = colour.MSDS_CMFS["CIE 1964 10 Degree Standard Observer"]
    np.testing.assert_allclose(
        c.CCT_to_uv_Planck1900(5000, cmfs), c.CCT_to_uv([5000, 0], observer="CIE 1964 10", shape=(360, 830, 1)), rtol=1e-14
    )


CURVE_NAMES = [n for n in c.rgb.__all__ if n.startswith(("eotf_", "oetf_", "log_encoding_", "log_decoding_"))]


def _curve_pairs():
    names = set(CURVE_NAMES)
    for n in sorted(names):
        if n.startswith(("eotf_inverse_", "oetf_inverse_", "log_decoding_")):
            continue
        inverse = n.replace("eotf_", "eotf_inverse_", 1).replace("oetf_", "oetf_inverse_", 1).replace("log_encoding_", "log_decoding_", 1)
        yield n, inverse if inverse in names else None


@pytest.mark.parametrize("forward, inverse", list(_curve_pairs()))
def test_per_curve_names_equal_colour_on_random_inputs(forward, inverse):
    # 10⁴ random values in [0, 1] through the forward curve, and colour's forward values back
    # through the inverse: chromata's function of each name against colour's.
    import colour.models.rgb.transfer_functions as tf

    x = np.random.default_rng(sum(map(ord, forward))).uniform(0.0, 1.0, 10_000)
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore")
        y = np.asarray(getattr(tf, forward)(x), float)
        np.testing.assert_allclose(getattr(c, forward)(x), y, rtol=1e-12, atol=1e-15, err_msg=forward)
        if inverse is not None:
            np.testing.assert_allclose(getattr(c, inverse)(y), getattr(tf, inverse)(y), rtol=1e-11, atol=1e-14, err_msg=inverse)


def test_per_curve_names_refuse_constants():
    with pytest.raises(TypeError, match="constants= is not supported"):
        c.eotf_ST2084(0.5, 10000, {"m_1": 0.1})
    assert c.eotf_ST2084(0.5, 10000, None) == c.eotf(0.5, "ST 2084")


def test_von_kries_names_against_colour():
    from colour.adaptation import chromatic_adaptation_VonKries, matrix_chromatic_adaptation_VonKries

    w, wr = np.array([0.95045593, 1.0, 1.08905775]), np.array([0.96429568, 1.0, 0.82510460])
    rng = np.random.default_rng(9)
    W, WR, X = rng.uniform(0.5, 1.2, (3, 500, 3))
    for t in ("CAT02", "Bradford", "XYZ Scaling", "Sharp", "Fairchild", "CMCCAT2000", "CAT16", "Bianco 2010", "Bianco PC 2010", "CAT02 Brill 2008"):
        np.testing.assert_allclose(c.matrix_chromatic_adaptation_VonKries(w, wr, t), matrix_chromatic_adaptation_VonKries(w, wr, t), atol=1e-14, err_msg=t)
        np.testing.assert_allclose(c.chromatic_adaptation_VonKries(X, W, WR, t), chromatic_adaptation_VonKries(X, W, WR, t), atol=1e-13, err_msg=t)
        name = "CAT_" + {"CAT02": "CAT02", "Bradford": "BRADFORD", "XYZ Scaling": "XYZ_SCALING", "Sharp": "SHARP", "Fairchild": "FAIRCHILD",
                         "CMCCAT2000": "CMCCAT2000", "CAT16": "CAT16", "Bianco 2010": "BIANCO2010", "Bianco PC 2010": "PC_BIANCO2010",
                         "CAT02 Brill 2008": "CAT02_BRILL2008"}[t]
        np.testing.assert_array_equal(getattr(c, name), getattr(colour.adaptation, name), err_msg=name)
    # The "Von Kries" transform: the same up to the rounding of the two normalisations.
    np.testing.assert_allclose(c.matrix_chromatic_adaptation_VonKries(w, wr, "Von Kries"), matrix_chromatic_adaptation_VonKries(w, wr, "Von Kries"), atol=1e-5)
    # A white pair that cannot be adapted gives NaN for that colour only.
    W[3] = 0.0
    out = c.chromatic_adaptation_VonKries(X, W, WR)
    assert np.isnan(out[3]).all() and np.isfinite(np.delete(out, 3, axis=0)).all()


def test_cmf_transformations_equal_colour_and_their_tables_are_colours():
    """The cone fundamentals and RGB colour-matching functions are colour-science's tables
    (the same values at every sample), and the five transformations equal colour's on its 5 nm
    grids to 1e-12 and, for all but the 1931 one, at 10⁴ random wavelengths (colour interpolates
    V(λ) from its 5 nm samples there; chromata from the CIE's 1 nm table: within 6e-4)."""
    import colour

    for name in list(c.MSDS_CMFS_LMS) + list(c.MSDS_CMFS_RGB):
        ours = c.matching_functions(name)
        theirs = colour.colorimetry.MSDS_CMFS[name]
        np.testing.assert_array_equal(ours.wavelengths, theirs.wavelengths)
        np.testing.assert_allclose(ours.values.T, theirs.values, rtol=0, atol=0)
    assert "stockman sharpe 10 degree cone fundamentals" in c.MSDS_CMFS_LMS
    rng = np.random.default_rng(4)
    for f in ["RGB_2_degree_cmfs_to_XYZ_2_degree_cmfs", "RGB_10_degree_cmfs_to_XYZ_10_degree_cmfs", "RGB_10_degree_cmfs_to_LMS_10_degree_cmfs",
              "LMS_2_degree_cmfs_to_XYZ_2_degree_cmfs", "LMS_10_degree_cmfs_to_XYZ_10_degree_cmfs"]:
        grid = np.arange(400.0, 725.0, 5.0)
        np.testing.assert_allclose(getattr(c, f)(grid), getattr(colour.colorimetry, f)(grid), rtol=0, atol=1e-12)
        wl = rng.uniform(400, 720, 10_000)
        tol = 6e-4 if f.startswith("RGB_2") else 1e-12
        np.testing.assert_allclose(getattr(c, f)(wl), getattr(colour.colorimetry, f)(wl), rtol=0, atol=tol, err_msg=f)
    out = c.LMS_2_degree_cmfs_to_XYZ_2_degree_cmfs([300.0, np.nan, 555.0])
    assert np.isnan(out[:2]).all() and np.isfinite(out[2]).all()


def test_smits_and_jakob_spectra_equal_colour():
    """RGB_to_sd_Smits1999, XYZ_to_RGB_Smits1999 and sd_Jakob2019 equal colour-science's on random
    inputs (2000 colours, out of range included; 200 coefficient triples), and are vectorised."""
    import colour
    from colour.recovery.smits1999 import XYZ_to_RGB_Smits1999

    rng = np.random.default_rng(11)
    X = rng.uniform(-0.1, 1.2, (2000, 3))
    ours = c.RGB_to_sd_Smits1999(X)
    assert ours.values.shape == (2000, 10)
    theirs = np.array([colour.recovery.RGB_to_sd_Smits1999(x).values for x in X])
    np.testing.assert_allclose(ours.values, theirs, rtol=0, atol=1e-15)
    np.testing.assert_array_equal(ours.wavelengths, colour.recovery.RGB_to_sd_Smits1999(X[0]).wavelengths)
    np.testing.assert_allclose(c.XYZ_to_RGB_Smits1999(X), XYZ_to_RGB_Smits1999(X), rtol=0, atol=1e-14)
    coefficients = rng.normal(0, 1, (200, 3)) * [1e-4, 0.1, 10]
    sd = c.sd_Jakob2019(coefficients)
    theirs = np.array([colour.recovery.sd_Jakob2019(x).values for x in coefficients])
    np.testing.assert_allclose(sd.values, theirs, rtol=0, atol=1e-14)
    np.testing.assert_array_equal(sd.wavelengths, colour.recovery.sd_Jakob2019(coefficients[0]).wavelengths)
    assert np.isnan(c.RGB_to_sd_Smits1999([np.nan, 0.2, 0.3]).values).all()


def test_find_coefficients_Jakob2019_against_colour():
    """colour-science's `find_coefficients_Jakob2019` on 20 smooth random reflectances' colours
    under D65 (360–780 nm, 5 nm): at the default max_error both fits are within ΔE*ab 0.023 and
    their spectra agree to 5e-3; converged (chromata max_error=None, colour 1e-9, where colour's
    L-BFGS-B does converge) the spectra agree to 1e-8 — the solution is one spectrum. The
    dimensionless coefficients are colour's `dimensionalise_coefficients` inverse."""
    import colour
    from colour.colorimetry import handle_spectral_arguments
    from colour.recovery.jakob2019 import SPECTRAL_SHAPE_JAKOB2019, dimensionalise_coefficients

    cmfs, d65 = handle_spectral_arguments(shape_default=SPECTRAL_SHAPE_JAKOB2019)
    rng = np.random.default_rng(3)
    w = np.arange(360, 781, 5.0)
    XYZ = []
    for _ in range(20):
        bump = rng.uniform(0, 1) * np.exp(-(((w - rng.uniform(400, 700)) / rng.uniform(30, 120)) ** 2))
        R = 0.05 + 0.9 * np.clip(bump + rng.uniform(0, 0.3), 0, 1)
        XYZ.append(colour.sd_to_XYZ(colour.SpectralDistribution(R, w), cmfs, d65) / 100)
    XYZ = np.array(XYZ)
    S = lambda k: c.sigmoid_polynomial(np.asarray(k), w)  # noqa: E731
    ours, error = c.find_coefficients_Jakob2019(XYZ, c.Spectrum.from_colour(cmfs), c.Spectrum.from_colour(d65))
    assert error.shape == (20,) and (error <= c.JND_CIE1976 / 100).all()
    theirs = [colour.recovery.find_coefficients_Jakob2019(x, cmfs, d65) for x in XYZ]
    assert max(t[1] for t in theirs) <= c.JND_CIE1976 / 100
    assert np.abs(S(ours) - S([t[0] for t in theirs])).max() < 5e-3
    exact, error = c.find_coefficients_Jakob2019(XYZ, max_error=None)
    assert error.max() < 1e-9
    converged = [(i, t) for i, t in ((i, colour.recovery.find_coefficients_Jakob2019(x, cmfs, d65, max_error=1e-9)) for i, x in enumerate(XYZ)) if t[1] < 1e-6]
    assert len(converged) >= 15
    idx = [i for i, _ in converged]
    assert np.abs(S(exact[idx]) - S([t[0] for _, t in converged])).max() < 1e-8
    u, _ = c.find_coefficients_Jakob2019(XYZ, max_error=None, dimensionalise=False)
    np.testing.assert_allclose(np.array([dimensionalise_coefficients(x, SPECTRAL_SHAPE_JAKOB2019) for x in u]), exact, rtol=1e-12)


def test_mallett2019_published_basis_equals_colour():
    """`RGB_to_sd_Mallett2019` and `MSDS_BASIS_FUNCTIONS_sRGB_MALLETT2019` equal colour-science's
    (the published basis, its grid; 200 of 2000 random colours checked against colour, out of range included, and a caller's
    basis). Independent of colour: the paper's basis sums to 1 at every wavelength (to its
    published rounding, 1e-5), lies in [0, 1], and each row's colour under chromata's forward
    model is its sRGB primary to 1.4e-4 (the paper used its own CMF and D65 sampling)."""
    import colour

    theirs = colour.recovery.MSDS_BASIS_FUNCTIONS_sRGB_MALLETT2019
    ours = c.MSDS_BASIS_FUNCTIONS_sRGB_MALLETT2019
    np.testing.assert_array_equal(ours.wavelengths, theirs.wavelengths)
    np.testing.assert_array_equal(ours.values, theirs.values.T)
    assert c.SPECTRAL_SHAPE_sRGB_MALLETT2019 == tuple(float(v) for v in (theirs.shape.start, theirs.shape.end, theirs.shape.interval))
    rng = np.random.default_rng(12)
    X = rng.uniform(-0.1, 1.2, (2000, 3))
    sd = c.RGB_to_sd_Mallett2019(X)
    assert sd.values.shape == (2000, 81)
    np.testing.assert_allclose(sd.values[:200], np.array([colour.recovery.RGB_to_sd_Mallett2019(x).values for x in X[:200]]), rtol=0, atol=1e-15)
    other = c.Spectrum(np.arange(400.0, 701.0, 10.0), rng.uniform(0, 1, (3, 31)))
    np.testing.assert_allclose(c.RGB_to_sd_Mallett2019(X[:5], other).values, X[:5] @ other.values, rtol=0, atol=0)
    assert abs(ours.values.sum(0) - 1).max() < 1e-5 and ours.values.min() >= 0 and ours.values.max() <= 1
    np.testing.assert_allclose(c.sd_to_RGB(ours, "sRGB"), np.eye(3), atol=1.4e-4)
    assert np.isnan(c.RGB_to_sd_Mallett2019([np.nan, 0.2, 0.3]).values).all()
    with pytest.raises(ValueError, match="3 rows"):
        c.RGB_to_sd_Mallett2019(X, c.Spectrum(np.arange(400.0, 701.0, 10.0), np.ones((2, 31))))
    with pytest.raises(ValueError, match="end in 3"):
        c.RGB_to_sd_Mallett2019([0.1, 0.2])
    with pytest.raises(ValueError, match="read-only"):
        ours.values[0, 0] = 2.0


def test_colour_science_own_mallett2019_check(monkeypatch):
    """colour-science's own `TestRGB_to_sd_Mallett2019` check (a flat white, the primaries in
    range, the ColorChecker within ΔE*ab 4·JND/100) run on chromata's `RGB_to_sd_Mallett2019`:
    its set-up is a pytest fixture, so its attributes are set here as the fixture sets them."""
    import colour
    from colour.recovery.tests import test_mallett2019 as t

    monkeypatch.setattr(
        t,
        "RGB_to_sd_Mallett2019",
        lambda RGB, basis: c.RGB_to_sd_Mallett2019(RGB, c.Spectrum.from_colour(basis)).to_colour(),
    )
    case = t.TestRGB_to_sd_Mallett2019()
    case._cmfs = colour.colorimetry.reshape_msds(colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"], colour.SpectralShape(360, 780, 10))
    case._sd_D65 = colour.colorimetry.reshape_sd(colour.SDS_ILLUMINANTS["D65"], case._cmfs.shape)
    case._xy_D65 = colour.CCS_ILLUMINANTS["CIE 1931 2 Degree Standard Observer"]["D65"]
    case.setup_method()
    case.test_RGB_to_sd_Mallett2019()


def test_published_lamp_chromaticities_and_illuminant_tristimulus_equal_colour():
    """`CCS_LIGHT_SOURCES` and `TVS_ILLUMINANTS` hold colour-science's values (its published
    tables: the RIT / NIST CQS 7.4 spreadsheets, CIE 015:2018 Table 4) under its keys and
    chromata's spellings; the core rebuilds both from the spectra (crates' tests). Observers and
    names the tables do not have are KeyErrors naming what they do have."""
    import colour

    for long, short in (("CIE 1931 2 Degree Standard Observer", "CIE 1931 2"), ("CIE 1964 10 Degree Standard Observer", "cie_10_1964")):
        theirs = colour.CCS_LIGHT_SOURCES[long]
        assert set(c.CCS_LIGHT_SOURCES[short]) == set(theirs)
        for name, xy in theirs.items():
            np.testing.assert_array_equal(c.CCS_LIGHT_SOURCES[long][name], xy)
        theirs = colour.colorimetry.TVS_ILLUMINANTS[long]
        assert set(c.TVS_ILLUMINANTS[short]) == set(theirs)
        for name, XYZ in theirs.items():
            np.testing.assert_array_equal(c.TVS_ILLUMINANTS[long][name.lower()], XYZ)
    assert list(c.TVS_ILLUMINANTS) == list(c.CCS_LIGHT_SOURCES) == ["CIE 1931 2", "CIE 1964 10"]
    np.testing.assert_array_equal(c.CCS_LIGHT_SOURCES["CIE 1931 2"]["f32t8/tl841 (triphosphor)"], [0.385376686681605, 0.390370762102806])  # NIST CQS 7.4
    with pytest.raises(KeyError, match="CIE 1931 2 and CIE 1964 10 observers only"):
        c.TVS_ILLUMINANTS["CIE 2015 10"]
    with pytest.raises(KeyError, match="D75 only, not 'FL2'"):
        c.TVS_ILLUMINANTS["CIE 1931 2"]["FL2"]
    with pytest.raises(KeyError, match='did you mean "HPS"'):
        c.CCS_LIGHT_SOURCES["CIE 1931 2"]["HPX"]
    assert "CIE 2015 2" not in c.CCS_LIGHT_SOURCES and "FL2" not in c.TVS_ILLUMINANTS["CIE 1931 2"]


def test_iso_7589_illuminants_equal_colour_and_their_definition():
    """ISO 7589:2002's seven sensitometric illuminants: the spectra equal colour-science's
    `SDS_ILLUMINANTS` entries (both transcribe the standard's 10 nm tables) and resample
    linearly as colour's do; their white points equal colour's `CCS_ILLUMINANTS` (ASTM E308 on
    the 10 nm grid) to 1e-15 for both observers. Independently of the tables' source, the
    standard defines each "Sensitometric" light as the light through the ISO standard lens (the
    printer also through the ISO 7589 diffuser): rebuilt from colour's lens and diffuser data,
    the first three equal the table to 1e-15 relative, the printer to its 2-decimal rounding."""
    import colour

    names = [k for k in colour.SDS_ILLUMINANTS if k.startswith("ISO 7589")]
    assert len(names) == 7 and set(names) <= set(c.ILLUMINANTS)
    for name in names:
        ours, theirs = c.SDS_ILLUMINANTS[name], colour.SDS_ILLUMINANTS[name]
        np.testing.assert_array_equal(ours.wavelengths, theirs.wavelengths)
        np.testing.assert_array_equal(ours.values, theirs.values)
        assert ours.interpolation == "Linear"
        np.testing.assert_allclose(ours.interpolate([355.0, 684.0]).values, theirs.copy().interpolate(colour.SpectralShape(355, 685, 1))[[355.0, 684.0]], rtol=1e-14)
        for observer in ("CIE 1931 2 Degree Standard Observer", "CIE 1964 10 Degree Standard Observer"):
            np.testing.assert_allclose(c.CCS_ILLUMINANTS[observer][name], colour.CCS_ILLUMINANTS[observer][name], atol=1e-15)
    lens = colour.SDS_LENSES["ISO Standard Lens"]
    for base, lensed in (("Photographic Daylight", "daylight"), ("Studio Tungsten", "studio tungsten"), ("Photoflood", "photoflood")):
        light = c.SDS_ILLUMINANTS["ISO 7589 " + base]
        sensitometric = c.SDS_ILLUMINANTS["iso 7589 sensitometric " + lensed]
        np.testing.assert_allclose(light.values * lens[light.wavelengths], sensitometric.values, rtol=1e-15, atol=1e-13)
    printer = c.SDS_ILLUMINANTS["ISO 7589 Sensitometric Printer"]
    diffuser = colour.characterisation.SDS_FILTERS["ISO 7589 Diffuser"]
    tungsten = c.SDS_ILLUMINANTS["ISO 7589 Studio Tungsten"].interpolate(printer.wavelengths)
    np.testing.assert_allclose(tungsten.values * lens[printer.wavelengths] * diffuser[printer.wavelengths], printer.values, atol=0.005 + 1e-12)


def test_colour_method_lists_and_data_names():
    """colour-science's method lists: every name in colour's lists is taken by chromata's
    function of that list (its aliases too: "Integration" is the CIE 015 summation, "astm2015"
    ASTM E308, "Planck 1900" the exact method); the daylight basis equals colour's; the shapes
    and observer mapping are colour's."""
    import colour
    import colour.colorimetry as C
    import colour.temperature as T

    for colour_list, ours, call in (
        (T.UV_TO_CCT_METHODS, c.UV_TO_CCT_METHODS, lambda m: c.uv_to_CCT([0.2, 0.31], method=m)),
        (T.CCT_TO_UV_METHODS, c.CCT_TO_UV_METHODS, lambda m: c.CCT_to_uv([5000, 0.0], method=m)),
        (T.XY_TO_CCT_METHODS, c.XY_TO_CCT_METHODS, lambda m: c.xy_to_CCT([0.34, 0.35], method=m)),
        (T.CCT_TO_XY_METHODS, c.CCT_TO_XY_METHODS, lambda m: c.CCT_to_xy([5000, 0.0], method=m)),
        (C.SD_GAUSSIAN_METHODS, c.SD_GAUSSIAN_METHODS, lambda m: c.sd_gaussian(550, 20, method=m)),
        (C.SD_SINGLE_LED_METHODS, c.SD_SINGLE_LED_METHODS, lambda m: c.sd_single_led(550, 20, method=m)),
        (C.SD_MULTI_LEDS_METHODS, c.SD_MULTI_LEDS_METHODS, lambda m: c.sd_multi_leds([450, 550], [20, 30], method=m)),
        (C.SD_TO_XYZ_METHODS, c.SD_TO_XYZ_METHODS, lambda m: c.sd_to_XYZ(c.illuminant("A"), method=m)),
        (C.MSDS_TO_XYZ_METHODS, c.MSDS_TO_XYZ_METHODS, lambda m: c.msds_to_XYZ(c.illuminant("A"), method=m)),
    ):
        for m in list(colour_list) + list(ours):
            assert np.isfinite(call(m)).all(), m
    sd = c.illuminant("A")
    np.testing.assert_array_equal(c.sd_to_XYZ(sd, method="Integration"), c.sd_to_XYZ(sd, method="CIE 015"))
    np.testing.assert_array_equal(c.msds_to_XYZ(sd, method="astm2015"), c.msds_to_XYZ(sd, method="ASTM E308"))
    with pytest.raises(ValueError, match="unknown integration method"):
        c.sd_to_XYZ(sd, method="Integrate 2")
    for name, theirs in C.SDS_BASIS_FUNCTIONS_CIE_ILLUMINANT_D_SERIES.items():
        ours = c.SDS_BASIS_FUNCTIONS_CIE_ILLUMINANT_D_SERIES[name]
        np.testing.assert_array_equal(ours.wavelengths, theirs.wavelengths)
        np.testing.assert_array_equal(ours.values, theirs.values)
    # CIE 015:2018 Table 6: S0 at 560 nm is 100, S1 and S2 are 0 there.
    assert [c.SDS_BASIS_FUNCTIONS_CIE_ILLUMINANT_D_SERIES[n].values[52] for n in ("S0", "S1", "S2")] == [100.0, 0.0, 0.0]
    s = C.SPECTRAL_SHAPE_ASTME308
    assert c.SPECTRAL_SHAPE_ASTME308 == (s.start, s.end, s.interval)
    assert set(c.MSDS_CMFS_STANDARD_OBSERVER) == set(c.OBSERVERS)
    for key in colour.colorimetry.MSDS_CMFS_STANDARD_OBSERVER:
        assert key in c.MSDS_CMFS_STANDARD_OBSERVER, key


def _correction_methods():
    yield from (("Cheung 2004", {"terms": t}) for t in (3, 4, 5, 7, 8, 10, 11, 14, 16, 17, 19, 20, 22, 35))
    yield from (("Finlayson 2015", {"degree": d, "root_polynomial_expansion": r}) for d in (1, 2, 3, 4) for r in (True, False))
    yield from (("Vandermonde", {"degree": d}) for d in (1, 2, 3, 4))


def test_colour_correction_against_colour():
    """Every expansion and fit against colour-science on random 24-patch charts (and 40-patch
    ones): the expansions equal to 1e-15; the fitted matrices equal to 1e-10 relative where the
    expansion's condition number is below 1e6, and everywhere their predictions on the chart
    agree to 1e-7 (the least-squares residual is unique; a matrix of an ill-conditioned
    expansion is not, to rounding: chromata's residual is as small as numpy's); applied to 10⁴
    random colours, equal to colour's with the same matrix to 1e-13 of the sum of its coefficients'
    magnitudes (times the terms' bound, 2⁴: the summation order differs). A NaN pixel is NaN, its
    neighbours not; Vandermonde of degree 0 (a constant) works where colour's raises."""
    import colour.characterisation as C

    rng = np.random.default_rng(21)
    rgb = rng.uniform(-0.05, 1.1, (10_000, 3))
    for n in (24, 40):
        M_T = rng.uniform(0.02, 0.9, (n, 3))
        M_R = M_T @ rng.uniform(-0.3, 1.2, (3, 3)) + 0.05 * rng.normal(size=(n, 3))
        for method, kw in _correction_methods():
            E = c.polynomial_expansion(M_T, method, **kw)
            np.testing.assert_allclose(E, C.polynomial_expansion(M_T, method, **kw), rtol=1e-15, atol=1e-15, err_msg=f"{method} {kw}")
            ours = c.matrix_colour_correction(M_T, M_R, method, **kw)
            theirs = C.matrix_colour_correction(M_T, M_R, method, **kw)
            assert ours.shape == theirs.shape == (3, E.shape[-1])
            sv = np.linalg.svd(E, compute_uv=False)
            if sv[0] / sv[-1] < 1e6 and E.shape[-1] <= n:
                np.testing.assert_allclose(ours, theirs, rtol=0, atol=1e-10 * np.abs(theirs).max(), err_msg=f"{method} {kw}")
            np.testing.assert_allclose(E @ ours.T, E @ theirs.T, rtol=0, atol=1e-7, err_msg=f"{method} {kw}")
            np.testing.assert_allclose(
                c.apply_matrix_colour_correction(rgb, theirs, method, **kw),
                C.apply_matrix_colour_correction(rgb, theirs, method, **kw),
                rtol=0, atol=1e-13 * max(1.0, np.abs(theirs).sum(1).max()) * 2.0**4, err_msg=f"{method} {kw}",
            )
    CCM = c.matrix_colour_correction(M_T, M_R, "Finlayson 2015", degree=2)
    out = c.apply_matrix_colour_correction(np.array([[0.2, np.nan, 0.3], [0.2, 0.4, 0.3]]), CCM, "Finlayson 2015", degree=2)
    assert np.isnan(out[0]).all() and np.isfinite(out[1]).all()
    np.testing.assert_allclose(c.matrix_colour_correction(M_T, M_R, "Vandermonde", degree=0), M_R.mean(0)[:, None], rtol=1e-12)  # the mean is the best constant
    with pytest.raises(ValueError, match="patch 3"):
        c.matrix_colour_correction(np.where(np.arange(n)[:, None] == 3, np.inf, M_T), M_R)
    with pytest.raises(ValueError, match="same number of patches"):
        c.matrix_colour_correction(M_T[:5], M_R)
    with pytest.raises(ValueError, match="the nearest is 5"):
        c.matrix_augmented_Cheung2004(M_T, 6)
    with pytest.raises(ValueError, match="degree 1, 2, 3 or 4"):
        c.polynomial_expansion_Finlayson2015(M_T, 5)
    with pytest.raises(ValueError, match=r"\(3, terms\)"):
        c.apply_matrix_colour_correction(rgb, np.eye(4))
    with pytest.raises(ValueError, match="3 × 4"):
        c.apply_matrix_colour_correction(rgb, np.eye(3), terms=4)
    with pytest.raises(TypeError, match="unexpected keyword"):
        c.colour_correction(rgb, M_T, M_R, degre=2)
    with pytest.raises(ValueError, match='did you mean "Vandermonde"'):
        c.colour_correction(rgb, M_T, M_R, "Vandermond")
    with pytest.raises(ValueError, match="non-negative whole number"):
        c.polynomial_expansion_Vandermonde(M_T, 1.5)


def _derived(name):
    """colour-science's space with matrices derived from its primaries and white, as chromata's."""
    import colour

    cs = colour.RGB_COLOURSPACES[name].copy()
    cs.use_derived_transformation_matrices(True)
    return cs


def _lab_volume_by_quadrature(space, n=160):
    """An independent construction of an RGB space's CIELAB volume (white D65 as sRGB rounds
    it, CAT02 to the space's white, as colour samples it): ∫ over the RGB cube of |det ∂Lab/∂RGB|,
    by the midpoint rule on n³ cells. L*a*b* of (f_x, f_y, f_z) has determinant 116·500·200;
    each f(t) has derivative t^(−2/3)/3 above (6/29)³, 841/108 below."""
    cs = c.color_space(space)
    A = c.matrix_chromatic_adaptation([0.3127, 0.3290], cs.white, "CAT02")
    to_xyz = np.linalg.inv(A) @ cs.matrix_RGB_to_XYZ  # RGB → XYZ relative to the Lab white
    white = c.xy_to_XYZ([0.3127, 0.3290])
    t = (np.arange(n) + 0.5) / n
    total = 0.0
    for r in t:
        G, B = np.meshgrid(t, t, indexing="ij")
        rgb = np.stack([np.full_like(G, r), G, B], -1).reshape(-1, 3)
        q = (rgb @ to_xyz.T) / white
        d = np.where(q > (6 / 29) ** 3, np.cbrt(q) ** -2 / 3, 841 / 108) / white
        total += np.sum(np.prod(d, axis=-1))
    return 116 * 500 * 200 * abs(np.linalg.det(to_xyz)) * total / n**3


def test_rgb_colourspace_volume_and_coverage_against_colour():
    """The `colour.volume` Monte-Carlo functions: from the same `random_state` chromata draws
    colour's points and counts what colour counts (its spaces taken with derived matrices, as
    chromata's are); the volume estimate agrees with an independent quadrature of the Jacobian
    within 4 standard errors; the corner limits and the optimal colour stimuli equal colour's."""
    import colour
    import colour.volume as V
    from colour.volume.rgb import sample_RGB_colourspace_volume_MonteCarlo as sample

    for name in ("sRGB", "Display P3", "ITU-R BT.2020"):
        theirs = _derived(name)
        for seed in (1, 2):
            assert c.sample_RGB_colourspace_volume_MonteCarlo(name, 50_000, random_state=np.random.RandomState(seed)) == sample(
                theirs, 50_000, random_state=np.random.RandomState(seed)
            )
        assert c.RGB_colourspace_pointer_gamut_coverage_MonteCarlo(name, 50_000, random_state=np.random.RandomState(3)) == (
            V.RGB_colourspace_pointer_gamut_coverage_MonteCarlo(theirs, 50_000, random_state=np.random.RandomState(3))
        )
        np.testing.assert_allclose(c.RGB_colourspace_limits(name), V.RGB_colourspace_limits(theirs), rtol=0, atol=1e-10)
    assert c.RGB_colourspace_visible_spectrum_coverage_MonteCarlo("sRGB", 2000, random_state=np.random.RandomState(4)) == (
        V.RGB_colourspace_visible_spectrum_coverage_MonteCarlo(_derived("sRGB"), 2000, random_state=np.random.RandomState(4))
    )
    for name in ("sRGB", "Display P3"):
        exact = _lab_volume_by_quadrature(name)
        N = 10**6
        estimate = c.RGB_colourspace_volume_MonteCarlo(name, N, random_state=np.random.RandomState(5))
        p = exact / (100 * 300 * 300)
        sigma = exact * np.sqrt((1 - p) / (p * N))
        assert abs(estimate - exact) < 4 * sigma, (name, estimate, exact, sigma)
    for k in ("A", "C", "D65"):
        np.testing.assert_array_equal(c.OPTIMAL_COLOUR_STIMULI_ILLUMINANTS[k], V.OPTIMAL_COLOUR_STIMULI_ILLUMINANTS[k])
    # A caller's sampler and generator; refusals.
    hits = c.RGB_colourspace_volume_coverage_MonteCarlo("sRGB", lambda XYZ: XYZ[:, 1] < 0.5, 10_000, random_state=np.random.RandomState(6))
    assert 0 < hits < 100
    assert np.isnan(c.RGB_colourspace_volume_coverage_MonteCarlo("sRGB", lambda XYZ: np.zeros(len(XYZ), bool), 100))
    with pytest.raises(ValueError, match="positive whole number"):
        c.RGB_colourspace_volume_MonteCarlo("sRGB", 0)
    with pytest.raises(ValueError, match="three"):
        c.sample_RGB_colourspace_volume_MonteCarlo("sRGB", 10, limits=[[0, 1]])
    # A caller's generator (its rows, not the default's planes) counts what colour counts with it.
    from colour.algebra import random_triplet_generator

    assert c.sample_RGB_colourspace_volume_MonteCarlo(
        "sRGB", 20_000, random_generator=random_triplet_generator, random_state=np.random.RandomState(7)
    ) == sample(_derived("sRGB"), 20_000, random_generator=random_triplet_generator, random_state=np.random.RandomState(7))
    # The core count refuses what it cannot read as samples (an error, not a crash).
    from chromata import _core

    m = c.color_space("sRGB").matrix_XYZ_to_RGB.tolist()
    with pytest.raises(ValueError, match="same length"):
        _core.count_in_rgb_cube([np.zeros(3), np.zeros(3), np.zeros(2)], m)
    with pytest.raises(ValueError, match="one array of rows or three planes"):
        _core.count_in_rgb_cube([np.zeros(3), np.zeros(3)], m)
    with pytest.raises(ValueError, match=r"\(\.\.\., 3\)"):
        _core.count_in_rgb_cube([np.zeros((4, 2))], m)
    assert _core.count_in_rgb_cube([np.array([[0.5, 0.5, 0.5], [np.nan, 0.5, 0.5], [2.0, 0.5, 0.5]])], np.eye(3).tolist()) == 1


def test_matrix_idt_colour_expectations():
    """colour-science's own `TestMatrixIdt` expectations (colour/characterisation/tests/
    test_aces_it.py, at its atol 1e-4) but its Nelder-Mead case (SKIPPED): the Canon 5D Mark II
    under D55 with each of the three objectives (the Oklab one 3×6), under rawtoaces' ISO 7589
    tungsten (the Ceres matrix of RAW to ACES v1 in colour's comment, 0.888492 −0.077505 …, is
    within 1e-5 of it), with Bradford; the Nikon D5100 (reshaped to 400–700 nm at 10 nm) trained on the
    BabelColor average ColorChecker. With colour's factories themselves as well as chromata's;
    any other factory and any optimisation_kwargs are refused."""
    import colour
    from colour.characterisation import aces_it as A
    from colour.characterisation.tests.test_aces_it import MSDS_CANON_EOS_5DMARK_II, SD_AMPAS_ISO7589_STUDIO_TUNGSTEN

    canon, d55 = _S(MSDS_CANON_EOS_5DMARK_II), c.illuminant("D55")
    tungsten = _S(SD_AMPAS_ISO7589_STUDIO_TUNGSTEN)
    expected = {
        "rawtoaces": [[0.86498930, -0.02627499, 0.16128570], [0.05654629, 1.12305999, -0.17960629], [0.02369089, -0.20253026, 1.17883937]],
        "Jzazbz": [[0.85154529, -0.00930079, 0.15775549], [0.05413281, 1.12208831, -0.17622112], [0.02327675, -0.22372411, 1.20044737]],
        "Oklab": [[0.64535942, -0.61130888, 0.10668827, 0.73619966, 0.39808135, -0.27501982],
                  [-0.15942100, 0.72812052, -0.09069782, 0.65082426, 0.01006055, -0.13888651],
                  [-0.17183392, -0.40291315, 1.39402532, 0.51025076, -0.29541153, -0.03411748]],
    }
    wb = [2.34141541, 1.00000000, 1.51633759]
    for factories in ((None, c.optimisation_factory_Jzazbz, c.optimisation_factory_Oklab_15), (A.optimisation_factory_rawtoaces_v1, A.optimisation_factory_Jzazbz, A.optimisation_factory_Oklab_15)):
        for factory, key in zip(factories, ("rawtoaces", "Jzazbz", "Oklab")):
            M, RGB_w = c.matrix_idt(canon, d55, optimisation_factory=factory)
            np.testing.assert_allclose(M, expected[key], atol=1e-4, err_msg=key)
            np.testing.assert_allclose(RGB_w, wb, atol=1e-4)
            np.testing.assert_allclose(M.sum(axis=1), 1.0, atol=1e-14)
    np.testing.assert_allclose(
        c.matrix_idt(canon, tungsten)[0],
        [[0.88849143, -0.07750529, 0.18901385], [0.02180460, 1.06661379, -0.08841839], [-0.01971799, -0.20666347, 1.22638146]],
        atol=1e-4,
    )
    babel = colour.colorimetry.sds_and_msds_to_msds(colour.SDS_COLOURCHECKERS["BabelColor Average"].values())
    nikon = colour.colorimetry.reshape_msds(colour.MSDS_CAMERA_SENSITIVITIES["Nikon 5100 (NPL)"], colour.SpectralShape(400, 700, 10))
    np.testing.assert_allclose(
        c.matrix_idt(_S(nikon), tungsten, training_data=_S(babel))[0],
        [[0.75804117, 0.10318202, 0.13877681], [-0.00117867, 1.09993170, -0.09875304], [0.06964389, -0.31098445, 1.24134056]],
        atol=1e-4,
    )
    np.testing.assert_allclose(
        c.matrix_idt(canon, d55, chromatic_adaptation_transform="Bradford")[0],
        [[0.86507763, -0.02407809, 0.15900045], [0.05633306, 1.12612394, -0.18245700], [0.02450723, -0.20931423, 1.18480700]],
        atol=1e-4,
    )
    with pytest.raises(ValueError, match="three objectives only"):
        c.matrix_idt(canon, d55, optimisation_factory=lambda: None)
    with pytest.raises(ValueError, match="optimisation_kwargs"):
        c.matrix_idt(canon, d55, optimisation_kwargs={"method": "Nelder-Mead"})


def test_camera_sensitivities_equal_colour_and_give_its_idts():
    """`MSDS_CAMERA_SENSITIVITIES`: the two NPL-measured cameras (Darrodi et al. 2015) equal
    colour-science's data on the same grids and resample as colour's (Sprague); their IDTs under
    D55 equal colour's `matrix_idt` (B to 1e-6, the multipliers to 1e-14) with no higher
    objective. Unknown names are KeyErrors naming the closest."""
    import colour
    from colour.characterisation.aces_it import optimisation_factory_rawtoaces_v1

    assert list(c.MSDS_CAMERA_SENSITIVITIES) == list(colour.MSDS_CAMERA_SENSITIVITIES) == ["Nikon 5100 (NPL)", "Sigma SDMerill (NPL)"]
    _, objective, to_lab, _ = optimisation_factory_rawtoaces_v1()
    for name in c.MSDS_CAMERA_SENSITIVITIES:
        ours, theirs = c.MSDS_CAMERA_SENSITIVITIES[name.lower()], colour.MSDS_CAMERA_SENSITIVITIES[name]
        np.testing.assert_array_equal(ours.wavelengths, theirs.wavelengths)
        np.testing.assert_array_equal(ours.values, theirs.values.T)
        np.testing.assert_allclose(
            ours.interpolate(np.arange(400.0, 681.0, 1.0)).values, theirs.copy().align(colour.SpectralShape(400, 680, 1)).values.T, atol=1e-15
        )
        B, b = c.matrix_idt(ours, c.illuminant("D55"))
        Bc, bc, XYZc, RGBc = colour.matrix_idt(theirs, colour.SDS_ILLUMINANTS["D55"], additional_data=True)
        np.testing.assert_allclose(B, Bc, atol=1e-6)
        np.testing.assert_allclose(b, bc, atol=1e-14)
        assert objective(B[:, :2].ravel(), RGBc, to_lab(XYZc)) <= objective(Bc[:, :2].ravel(), RGBc, to_lab(XYZc))
    with pytest.raises(KeyError, match='did you mean "Nikon 5100 \\(NPL\\)"'):
        c.MSDS_CAMERA_SENSITIVITIES["Nikon 510"]


def test_matrix_idt_against_rawtoaces_and_colour():
    """The IDT of the Canon EOS 5D Mark II under D55 (rawtoaces' sensitivity file, as colour
    ships it): within 1e-4 of the RAW to ACES v1 matrix the Academy's rawtoaces fits with Ceres
    (published in colour's tests: 0.864994 −0.026302 0.161308 / 0.056527 1.122997 −0.179524 /
    0.023683 −0.202547 1.178864; measured 8.2e-5, the same as colour's own); equal to
    colour-science's `matrix_idt` to 1e-6 with a lower objective (chromata converges, colour's
    BFGS stops near); its `camera_RGB_to_ACES2065_1` values to 1e-6; the training RGB and XYZ
    equal colour's to 1e-14."""
    import colour
    from colour.characterisation.aces_it import optimisation_factory_rawtoaces_v1

    sens_c = colour.colorimetry.sds_and_msds_to_msds(
        colour.io.read_sds_from_csv_file(str(DATA / "canon_eos_5d_mark_ii_rgb_sensitivities.csv")).values()
    )
    sens = c.Spectrum.from_colour(sens_c)
    B, b, XYZ, RGB = c.matrix_idt(sens, c.illuminant("D55"), additional_data=True)
    Bc, bc, XYZc, RGBc = colour.matrix_idt(sens_c, colour.SDS_ILLUMINANTS["D55"], additional_data=True)
    ceres = np.array([[0.864994, -0.026302, 0.161308], [0.056527, 1.122997, -0.179524], [0.023683, -0.202547, 1.178864]])
    np.testing.assert_allclose(B, ceres, atol=1e-4)
    np.testing.assert_allclose(B, Bc, atol=1e-6)
    np.testing.assert_allclose(b, [2.34141541, 1.0, 1.51633759], atol=1e-8)  # colour's test values
    np.testing.assert_allclose(XYZ, XYZc, atol=1e-14)
    np.testing.assert_allclose(RGB, RGBc, atol=1e-14)
    np.testing.assert_allclose(B.sum(axis=1), 1.0, atol=1e-14)
    _, objective, to_lab, _ = optimisation_factory_rawtoaces_v1()
    six = lambda m: m[:, :2].ravel()  # noqa: E731
    assert objective(six(B), RGBc, to_lab(XYZc)) <= objective(six(Bc), RGBc, to_lab(XYZc))
    for rgb, clip, expected in (([0.1, 0.2, 0.3], False, [0.27064400, 0.15614871, 0.50129650]),
                                ([1.5, 1.5, 1.5], False, [3.36538176, 1.47467189, 2.46068761]),
                                ([1.0, 1.0, 1.0], False, [2.24358784, 0.98311459, 1.64045840])):  # colour passes k=True there
        np.testing.assert_allclose(c.camera_RGB_to_ACES2065_1(rgb, B, b, 1, clip), expected, atol=1e-6)
    # Clipped, a saturated sensor stays neutral: the white-balanced (1, 1, 1) → B·(1, 1, 1) = (1, 1, 1).
    np.testing.assert_allclose(c.camera_RGB_to_ACES2065_1([1.0, 1.0, 1.0], B, b, 1, True), [1.0, 1.0, 1.0], atol=1e-14)
    big = np.random.default_rng(3).uniform(0, 1.2, (1000, 3))
    np.testing.assert_allclose(c.camera_RGB_to_ACES2065_1(big, B, b, 0.8, True), colour.camera_RGB_to_ACES2065_1(big, B, b, 0.8, True), atol=1e-14)
    # colour's default factory is its objective: the same matrix.
    np.testing.assert_array_equal(c.matrix_idt(sens, "D55", optimisation_factory=optimisation_factory_rawtoaces_v1)[0], B)
    with pytest.raises(ValueError, match="3 rows"):
        c.matrix_idt(c.Spectrum(sens.wavelengths, sens.values[:2]), "D55")
    with pytest.raises(ValueError, match="positive white-balance multipliers"):
        c.camera_RGB_to_ACES2065_1(big, B, [1.0, 0.0, 1.0])
    # RAW to ACES' candidate illuminants: colour's names; its D series (but D250) and ISO 7589
    # tungsten equal, its blackbodies 2.3e-7 apart (colour's c1 rounded to 3.741771e-16, chromata's CIE
    # 015:2018 3.74177185e-16); the best of them for FL2 and A as colour's test has it.
    ours, theirs = c.generate_illuminants_rawtoaces_v1(), colour.characterisation.generate_illuminants_rawtoaces_v1()
    assert sorted(ours) == sorted(theirs.keys())
    for name, sd in theirs.items():
        np.testing.assert_array_equal(ours[name].wavelengths, sd.wavelengths)
        # D250 (25013.9 K, beyond the CIE formula's 25000 K) is the D series at 25000 K here, colour's extrapolated: 2e-4.
        rtol, atol = (3e-7, 0.0) if "Blackbody" in name else (0.0, 2.5e-4 * np.abs(sd.values).max()) if name == "D250" else (1e-12, 0.0)
        np.testing.assert_allclose(ours[name].values, sd.values, rtol=rtol, atol=atol)
    for light, best in (("FL2", "D40"), ("A", "3000K Blackbody")):
        chosen = c.best_illuminant(c.white_balance_multipliers(sens, light), sens, ours)
        assert chosen is ours[best], light
    # The RICD's exposure values of the ColorChecker under D65 and A (colour's A as its own
    # table: chromata's A comes from the formula beyond 780 nm, where colour extends its last value).
    patches = colour.SDS_COLOURCHECKERS["ColorChecker N Ohta"]
    batch = c.Spectrum.from_colour(colour.colorimetry.sds_and_msds_to_msds(list(patches.values())))
    for light, cat in ((None, "CAT02"), (colour.SDS_ILLUMINANTS["A"], "CAT02"), (None, "Bradford"), (None, None)):
        ours = c.sd_to_aces_relative_exposure_values(batch, None if light is None else c.Spectrum.from_colour(light), cat)
        kw = {} if light is None else {"illuminant": light}
        theirs = np.array([colour.sd_to_aces_relative_exposure_values(sd, chromatic_adaptation_transform=cat, **kw) for sd in patches.values()])
        np.testing.assert_allclose(ours, theirs, rtol=0, atol=1e-10)
    np.testing.assert_array_equal(c.MSDS_ACES_RICD.values, colour.characterisation.MSDS_ACES_RICD.values.T)
    with pytest.raises(ValueError, match="at least 3"):  # fewer patches leave B undetermined
        c.matrix_idt(sens, "D55", training_data=c.read_training_data_rawtoaces_v1()[:2])
    with pytest.raises(ValueError, match="not every value is finite"):
        c.matrix_idt(c.Spectrum(sens.wavelengths, np.where(sens.wavelengths > 500, np.nan, sens.values)), "D55")
    with pytest.raises(ValueError, match='did you mean "CAT02"'):
        c.matrix_idt(sens, "D55", chromatic_adaptation_transform="CAT03")
    np.testing.assert_allclose(c.white_balance_multipliers(sens, "D55"), b, rtol=1e-14)  # an illuminant by name


def test_whiteness_and_yellowness_equal_colour_and_the_dispatcher_follows_cie_015():
    """Every whiteness and yellowness index equals colour-science's on 10³ random colours; the
    dispatcher too, except Ganz 1979 and CIE 2004, where colour-science 0.4.7's `whiteness`
    passes the white's Y for the sample's: chromata follows CIE 015:2004 §9.1 (W = Y + 800(x_n −
    x) + 1700(y_n − y), Y the sample's luminance factor), which is colour's own per-method
    function given the sample's Y."""
    import colour
    import colour.colorimetry as cc

    rng = np.random.default_rng(12)
    XYZ = rng.uniform(60, 110, (1000, 3))
    W = np.array([94.80966767, 100.0, 107.30513595])
    for m in c.WHITENESS_METHODS:
        ours = c.whiteness(XYZ, W, m)
        if m in ("Ganz 1979", "CIE 2004"):
            f = cc.whiteness_Ganz1979 if m == "Ganz 1979" else (lambda xy, Y: cc.whiteness_CIE2004(xy, Y, colour.XYZ_to_xy(W)))
            np.testing.assert_allclose(ours, f(colour.XYZ_to_xy(XYZ), XYZ[:, 1]), rtol=0, atol=1e-10, err_msg=m)
            assert np.abs(ours - colour.whiteness(XYZ, W, m)).max() > 1  # colour's Y_0
        else:
            np.testing.assert_allclose(ours, colour.whiteness(XYZ, W, m), rtol=0, atol=1e-10, err_msg=m)
    for m in c.YELLOWNESS_METHODS:
        np.testing.assert_allclose(c.yellowness(XYZ, m), colour.yellowness(XYZ, m), rtol=0, atol=1e-10, err_msg=m)
    C10 = c.YELLOWNESS_COEFFICIENTS_ASTME313["CIE 1964 10"]["C"]
    np.testing.assert_allclose(C10, cc.YELLOWNESS_COEFFICIENTS_ASTME313["CIE 1964 10 Degree Standard Observer"]["C"], rtol=0, atol=0)
    np.testing.assert_allclose(c.yellowness(XYZ, C_XZ=C10), colour.yellowness(XYZ, C_XZ=np.array(C10)), rtol=0, atol=1e-10)
    with pytest.raises(ValueError, match="CIE 2004"):
        c.whiteness(XYZ, W, "CIE 2040")
    with pytest.raises(ValueError, match="observer"):
        c.whiteness_CIE2004([0.31, 0.33], 90, [0.3139, 0.3311], "CIE 2015 2")
    assert np.isnan(c.yellowness_ASTMD1925([np.nan, 1.0, 1.0]))
