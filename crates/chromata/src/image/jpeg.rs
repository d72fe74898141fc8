//! JPEG (ITU-T T.81) through `zune-jpeg` in strict mode: a truncated or corrupt file is an
//! error (the lenient mode would fill the missing part with grey). Grey files decode to one
//! channel, all others to RGB; the APP2 ICC profile is kept.

use super::limits::{check_claim, zeroed, Expansion};
use super::{Format, Image, Metadata, Pixels};
use crate::error::{Error, Result};
use std::path::Path;
use zune_jpeg::zune_core::colorspace::ColorSpace;
use zune_jpeg::zune_core::options::DecoderOptions;

pub(super) fn decode<R: std::io::BufRead + std::io::Seek>(reader: R, path: &Path, len: u64) -> Result<Image> {
    let bad = |e: zune_jpeg::errors::DecodeErrors| {
        Error::file(path, format!("cannot decode JPEG ({e}); the file is truncated or corrupt"))
    };
    let options = DecoderOptions::default().set_strict_mode(true).set_max_width(65535).set_max_height(65535);
    let mut decoder = zune_jpeg::JpegDecoder::new_with_options(reader, options);
    decoder.decode_headers().map_err(bad)?;
    let info = decoder.info().ok_or_else(|| Error::file(path, "no JPEG header"))?;
    let grey = decoder.input_colorspace() == Some(ColorSpace::Luma);
    let out = if grey { ColorSpace::Luma } else { ColorSpace::RGB };
    decoder.set_options(options.jpeg_set_out_colorspace(out));
    let channels = if grey { 1 } else { 3 };
    let (w, h) = (info.width as u128, info.height as u128);
    let decoded = w * h * channels as u128;
    check_claim(path, &format!("{w}×{h} pixels"), decoded, decoded, len, Expansion::Jpeg)?;
    let meta = Metadata { icc_profile: decoder.icc_profile(), ..Default::default() };
    let mut buf: Vec<u8> = zeroed(path, decoded as usize)?;
    decoder.decode_into(&mut buf).map_err(bad)?;
    Ok(Image { width: w as usize, height: h as usize, channels, pixels: Pixels::U8(buf), format: Format::Jpeg, meta })
}
