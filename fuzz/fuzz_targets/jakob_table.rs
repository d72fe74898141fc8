//! The Jakob 2019 table reader on arbitrary bytes: a table or an error.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = chromata::upsampling::jakob::JakobTable::from_bytes(data, "fuzz.bin");
});
