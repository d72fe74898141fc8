//! The CIE tables compiled into the library (from `data/cie/`, see `data/PROVENANCE.md`),
//! parsed once on first use.

use crate::spectral::csv::{parse, SpectralTable};
use std::sync::OnceLock;

macro_rules! table {
    ($fn_name:ident, $file:literal) => {
        table!($fn_name, "cie", $file);
    };
    ($fn_name:ident, $dir:literal, $file:literal) => {
        #[doc = concat!("The table `data/", $dir, "/", $file, "`, parsed on first use.")]
        pub fn $fn_name() -> &'static SpectralTable {
            static CELL: OnceLock<SpectralTable> = OnceLock::new();
            CELL.get_or_init(|| {
                let text = include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/data/", $dir, "/", $file));
                parse(text, concat!("data/", $dir, "/", $file)).expect("embedded table is well formed")
            })
        }
    };
}

// CIE 015:2018 / CIE S 014-1: the CIE 1931 2° and 1964 10° colour-matching functions, 1 nm.
table!(cie1931_2, "cie1931_2deg_xyz_cmf_1nm.csv");
table!(cie1964_10, "cie1964_10deg_xyz_cmf_1nm.csv");
// CIE 170-2:2015: cone-fundamental-based XYZ colour-matching functions, 390–830 nm, 1 nm.
table!(cie2015_2, "cie2015_2deg_xyz_cmf_1nm.csv");
table!(cie2015_10, "cie2015_10deg_xyz_cmf_1nm.csv");
// CIE 015:2018 / ISO 23539: the CIE 1951 scotopic luminous efficiency function V′(λ), 380–780 nm.
table!(cie1951_scotopic, "cie1951_scotopic_vprime_1nm.csv");
// CIE 015:2018 Table 6: the daylight basis S0, S1, S2, 300–830 nm, 5 nm.
table!(daylight_basis, "cie_daylight_S0_S1_S2_5nm.csv");
// CIE 015:2018 / CIE S 014-2 tabulated illuminants, 5 nm.
table!(illuminants_a_c_d, "cie_illuminants_A_B_C_D50_D55_D65_D75_5nm.csv");
table!(illuminant_b, "cie_illuminant_B_5nm.csv");
table!(illuminants_fl, "cie_illuminants_FL1_FL12_5nm.csv");
table!(illuminants_fl3, "cie_illuminants_FL3.1_FL3.15_5nm.csv");
table!(illuminants_hp, "cie_illuminants_HP1_HP5_5nm.csv");
table!(illuminants_led, "cie_illuminants_LED_5nm.csv");
// CIE 184:2009 indoor daylight illuminants ID65 and ID50, 300–780 nm, 5 nm (via colour-science
// 0.4.7, BSD-3, `colour/colorimetry/datasets/illuminants/sds.py`, from the CIE's spectral data).
table!(indoor_daylight, "cie_184_indoor_daylight_ID65_ID50_5nm.csv");
// CIE 13.3-1995 Table 3: the 14 test-colour samples' spectral radiance factors, 360–830 nm, 5 nm
// (transcribed via colour-science 0.4.7, BSD-3, `colour/quality/datasets/tcs.py`).
table!(test_colour_samples, "cie_13.3_test_colour_samples_5nm.csv");
// CIE 224:2017: the 99 colour evaluation samples, 380–780 nm, 1 nm (the CIE's 5 nm table is every
// fifth row of it; via colour-science 0.4.7, BSD-3, `tcs_cfi2017_1_nm.csv.gz`).
table!(colour_evaluation_samples, "cie_224_colour_evaluation_samples_1nm.csv");
// The NIST Color Quality Scale's 15 Munsell test samples VS1–VS15, 5 nm, as the NIST CQS
// simulation spreadsheets give them: version 9.0 (Ohno & Davis 2013; 360–830 nm) and 7.4
// (Ohno & Davis 2008; 380–830 nm). Via colour-science 0.4.7 (BSD-3, `colour/quality/datasets/vs.py`).
table!(cqs_samples_9_0, "quality", "nist_cqs_9.0_vs_5nm.csv");
table!(cqs_samples_7_4, "quality", "nist_cqs_7.4_vs_5nm.csv");

// Cone fundamentals and the RGB colour-matching functions of the colour-matching experiments
// (see `matching_functions`): CVRL's tables, via colour-science 0.4.7.
table!(stockman_sharpe_2, "cvrl", "stockman_sharpe_2deg_cone_fundamentals_1nm.csv");
table!(stockman_sharpe_10, "cvrl", "stockman_sharpe_10deg_cone_fundamentals_1nm.csv");
table!(smith_pokorny_1975, "cvrl", "smith_pokorny_1975_normal_trichromats_5nm.csv");
table!(wright_guild_1931, "cvrl", "wright_guild_1931_2deg_rgb_cmfs_5nm.csv");
table!(stiles_burch_1955, "cvrl", "stiles_burch_1955_2deg_rgb_cmfs_5nm.csv");
table!(stiles_burch_1959, "cvrl", "stiles_burch_1959_10deg_rgb_cmfs_5nm.csv");
// Photopic luminous efficiency functions besides V(λ) (see `colorimetry::photometry`): Judd's
// 1951 and Judd & Vos's 1978 modifications, and CIE 170-1:2006's physiologically relevant 2° and
// 10° functions ("CIE 2008"); CVRL's tables via colour-science 0.4.7.
table!(judd_1951_lef, "cvrl", "judd_1951_photopic_lef_10nm.csv");
table!(judd_vos_1978_lef, "cvrl", "judd_vos_1978_photopic_lef_1nm.csv");
table!(cie2008_2_lef, "cvrl", "cie2008_2deg_lef_1nm.csv");
table!(cie2008_10_lef, "cvrl", "cie2008_10deg_lef_1nm.csv");
// ISO 7589:2002's illuminants for photographic sensitometry (daylight, studio tungsten,
// photoflood, and each through the ISO standard lens; the printer through lens and diffuser),
// 350–690 nm (the printer 350–560 nm), 10 nm.
table!(iso_7589_illuminants, "iso_7589_illuminants_10nm.csv");
table!(iso_7589_sensitometric_printer, "iso_7589_sensitometric_printer_10nm.csv");
// Measured lamps (see `light_sources`): the NIST CQS 7.4 spreadsheet's, RIT's (Pointer's data),
// the Kinoton 75P projector lamp; via colour-science 0.4.7 (BSD-3).
table!(nist_cqs_lamps, "light_sources", "nist_cqs_7.4_lamps_5nm.csv");
table!(rit_lamps, "light_sources", "rit_pointer_lamps_5nm.csv");
table!(kinoton_lamp, "light_sources", "kinoton_75p_2nm.csv");
// RAW to ACES v1's 190 training reflectances, 380–780 nm, 5 nm (the Academy's rawtoaces, via
// colour-science 0.4.7; see `camera::idt`).
table!(rawtoaces_training, "camera", "rawtoaces_190_patches_5nm.csv");
// The ACES Reference Input Capture Device's sensitivities r̄ ḡ b̄, 360–830 nm, 1 nm (Academy
// TB-2014-004, via colour-science 0.4.7's `MSDS_ACES_RICD`).
table!(aces_ricd, "camera", "aces_ricd_1nm.csv");
// rawtoaces' ISO 7589 studio tungsten illuminant, 380–780 nm, 5 nm (the Academy's rawtoaces,
// via colour-science 0.4.7).
table!(rawtoaces_iso7589_tungsten, "camera", "ampas_iso_7589_tungsten_5nm.csv");
// Two cameras' measured spectral sensitivities (Darrodi, Finlayson, Goodman & Mackiewicz 2015,
// measured at the UK's National Physical Laboratory): the Nikon D5100, 380–780 nm at 5 nm, and
// the Sigma SD1 Merrill, 400–680 nm at 10 nm; via colour-science 0.4.7's
// `MSDS_CAMERA_SENSITIVITIES` ("Nikon 5100 (NPL)", "Sigma SDMerill (NPL)").
table!(npl_nikon_5100, "camera", "npl_nikon_5100_sensitivities_5nm.csv");
table!(npl_sigma_sd_merrill, "camera", "npl_sigma_sdmerill_sensitivities_10nm.csv");

/// The measured camera sensitivities compiled in (colour-science's names), each a table of
/// red, green, blue columns.
pub const CAMERA_SENSITIVITIES: [(&str, fn() -> &'static SpectralTable); 2] =
    [("Nikon 5100 (NPL)", npl_nikon_5100), ("Sigma SDMerill (NPL)", npl_sigma_sd_merrill)];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_have_their_documented_ranges() {
        let t = cie1931_2();
        assert_eq!((t.wavelengths[0], *t.wavelengths.last().unwrap(), t.wavelengths.len()), (360.0, 830.0, 471));
        // CIE 015:2018 Table: ȳ(555 nm) = 1 exactly for the 1931 observer.
        assert_eq!(t.column("y_bar").unwrap()[195], 1.0);
        assert_eq!(cie2015_2().wavelengths[0], 390.0);
        assert_eq!(daylight_basis().names, vec!["S0", "S1", "S2"]);
        assert_eq!(illuminants_led().names.len(), 9);
        assert_eq!(illuminants_fl3().names.len(), 15);
        for (t, start) in [(cqs_samples_9_0(), 360.0), (cqs_samples_7_4(), 380.0)] {
            assert_eq!((t.wavelengths[0], *t.wavelengths.last().unwrap(), t.names.len()), (start, 830.0, 15));
        }
    }
}
