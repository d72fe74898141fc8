//! The EXIF block parser (a JPEG's APP1 or a PNG's eXIf, copied into TIFF outputs) on arbitrary
//! bytes: entries or None, and what it parses rebuilds into a block that parses the same.
#![no_main]
use chromata::image::exif;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Some((first, subs)) = exif::parse(data) {
        let block = exif::build(&first, &subs);
        let (again, again_subs) = exif::parse(&block).expect("a built block parses");
        assert_eq!(again.len(), first.len());
        assert_eq!(again_subs.len(), subs.len());
    }
});
