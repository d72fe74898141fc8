//! PNG (ISO/IEC 15948) through the `png` crate: 1–16-bit grey, grey+alpha, RGB, RGBA and
//! palette images, expanded to 8 or 16 bits per sample; the iCCP profile is kept.

use super::limits::{check_claim, zeroed, Expansion};
use super::{Format, Image, Metadata, Pixels};
use crate::error::{Error, Result};
use std::path::Path;

pub(super) fn decode<R: std::io::BufRead + std::io::Seek>(reader: R, path: &Path, len: u64) -> Result<Image> {
    let bad = |e: ::png::DecodingError| match e {
        ::png::DecodingError::IoError(e) if e.kind() != std::io::ErrorKind::UnexpectedEof => Error::io(path, &e),
        e => Error::file(path, format!("cannot decode PNG ({e}); the file is truncated or corrupt")),
    };
    let limits = ::png::Limits { bytes: super::max_decoded_bytes().min(usize::MAX as u64) as usize };
    let mut decoder = ::png::Decoder::new_with_limits(reader, limits);
    decoder.set_transformations(::png::Transformations::EXPAND);
    let mut reader = decoder.read_info().map_err(bad)?;
    let (w, h) = (reader.info().width as u128, reader.info().height as u128);
    let bits_per_pixel = reader.info().bits_per_pixel() as u128;
    let size = reader.output_buffer_size();
    let (colour, depth) = reader.output_color_type();
    let channels = colour.samples();
    let wide = depth == ::png::BitDepth::Sixteen;
    let decoded = w * h * channels as u128 * if wide { 2 } else { 1 };
    let raw = h * ((w * bits_per_pixel).div_ceil(8) + 1);
    check_claim(path, &format!("{w}×{h} pixels"), decoded, raw, len, Expansion::Png)?;
    let total = size.ok_or_else(|| Error::file(path, "the image size overflows"))?;
    let meta = Metadata { icc_profile: reader.info().icc_profile.as_ref().map(|c| c.to_vec()), ..Default::default() };
    let pixels = if wide {
        let mut buf: Vec<u16> = zeroed(path, total / 2)?;
        reader.next_frame(super::as_bytes_mut(&mut buf)).map_err(bad)?;
        // PNG stores 16-bit samples big-endian.
        for v in buf.iter_mut() {
            *v = u16::from_be(*v);
        }
        Pixels::U16(buf)
    } else {
        let mut buf: Vec<u8> = zeroed(path, total)?;
        reader.next_frame(&mut buf).map_err(bad)?;
        Pixels::U8(buf)
    };
    Ok(Image { width: w as usize, height: h as usize, channels, pixels, format: Format::Png, meta })
}
