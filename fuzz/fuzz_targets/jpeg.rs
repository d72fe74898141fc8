//! The Jpeg reader on arbitrary bytes: it must return an image or an error, never panic, abort,
//! hang or allocate beyond the decoded-size limit (set to 256 MiB here, under libFuzzer's
//! default 2 GiB malloc limit).
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    chromata::image::set_max_decoded_bytes(256 << 20);
    if let Ok(image) = chromata::image::decode_bytes(data, chromata::image::Format::Jpeg) {
        assert_eq!(image.pixels.len(), image.width * image.height * image.channels);
    }
});
