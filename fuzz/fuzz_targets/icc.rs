//! ICC profile identification (moxcms's parser) on arbitrary bytes: a name, None or an error.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = chromata::image::icc::identify(data);
});
