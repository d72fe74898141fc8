//! The spectral CSV parser on arbitrary bytes: a table whose columns fill its grid, or an error.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(t) = chromata::spectral::csv::parse_reader(data, "fuzz.csv") {
        assert_eq!(t.values.len(), t.names.len() * t.wavelengths.len());
    }
});
