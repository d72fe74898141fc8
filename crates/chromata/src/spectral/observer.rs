//! The CIE standard observers' colour-matching functions x̄, ȳ, z̄, as 1 nm tables:
//! CIE 1931 2° and CIE 1964 10° (CIE 015:2018), and the CIE 2015 2° and 10° cone-fundamental-
//! based observers (CIE 170-2:2015).

use crate::error::Result;
use crate::spectral::csv::SpectralTable;
use crate::spectral::data;
use crate::spectral::spectrum::Spectrum;

/// A CIE standard colorimetric observer.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Observer {
    /// CIE 1931 2° (CIE 015:2018).
    Cie1931_2,
    /// CIE 1964 10° (CIE 015:2018).
    Cie1964_10,
    /// CIE 2015 2° cone-fundamental-based (CIE 170-2:2015).
    Cie2015_2,
    /// CIE 2015 10° cone-fundamental-based (CIE 170-2:2015).
    Cie2015_10,
}

impl Observer {
    /// The canonical names, in the order of the variants.
    pub const NAMES: [&'static str; 4] = ["CIE 1931 2", "CIE 1964 10", "CIE 2015 2", "CIE 2015 10"];

    /// The observer of a name (canonical or long form); unknown names are an error with suggestions.
    pub fn from_name(name: &str) -> Result<Self> {
        use Observer::*;
        crate::names::lookup(
            "observer",
            name,
            &[
                ("CIE 1931 2", Cie1931_2),
                ("CIE 1931 2 Degree Standard Observer", Cie1931_2),
                // colour-science's short aliases of its MSDS_CMFS / CCS_ILLUMINANTS keys.
                ("cie_2_1931", Cie1931_2),
                ("CIE 1964 10", Cie1964_10),
                ("CIE 1964 10 Degree Standard Observer", Cie1964_10),
                ("cie_10_1964", Cie1964_10),
                ("CIE 2015 2", Cie2015_2),
                ("CIE 2015 2 Degree Standard Observer", Cie2015_2),
                ("CIE 2015 10", Cie2015_10),
                ("CIE 2015 10 Degree Standard Observer", Cie2015_10),
            ],
            &Self::NAMES,
        )
    }

    /// The canonical name.
    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }

    /// True for the 10° observers (whose CIE white points differ).
    pub fn is_10_degree(self) -> bool {
        matches!(self, Observer::Cie1964_10 | Observer::Cie2015_10)
    }

    /// The colour-matching functions, 1 nm, columns x̄ ȳ z̄.
    pub fn table(self) -> &'static SpectralTable {
        match self {
            Observer::Cie1931_2 => data::cie1931_2(),
            Observer::Cie1964_10 => data::cie1964_10(),
            Observer::Cie2015_2 => data::cie2015_2(),
            Observer::Cie2015_10 => data::cie2015_10(),
        }
    }

    /// The colour-matching functions as a Spectrum of three rows (x̄, ȳ, z̄).
    pub fn cmfs(self) -> Spectrum {
        let t = self.table();
        Spectrum::new(t.wavelengths.clone(), t.values.clone(), vec![3]).expect("observer table is valid")
    }
}
