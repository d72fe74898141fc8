//! JPEG (ITU-T T.81) through `zune-jpeg` in strict mode: a truncated or corrupt file is an
//! error (the lenient mode would fill the missing part with grey). Grey files decode to one
//! channel, YCbCr and RGB ones to RGB; CMYK and YCCK files are refused. The APP2 ICC profile,
//! the APP1 EXIF and XMP segments and the JFIF density are kept. Written by the `image` crate's encoder (quality 95), with the metadata
//! segments spliced in after its JFIF header.

use super::limits::{check_claim, zeroed, Expansion};
use super::{Format, Image, Metadata, Pixels};
use crate::error::{Error, Result};
use std::path::Path;
use zune_jpeg::zune_core::colorspace::ColorSpace;
use zune_jpeg::zune_core::options::DecoderOptions;

pub(super) fn decode<R: std::io::BufRead + std::io::Seek>(mut reader: R, path: &Path, len: u64) -> Result<Image> {
    let density = jfif_density(reader.fill_buf().map_err(|e| Error::io(path, &e))?);
    let bad = |e: zune_jpeg::errors::DecodeErrors| {
        Error::file(path, format!("cannot decode JPEG ({e}); the file is truncated or corrupt"))
    };
    let options = DecoderOptions::default().set_strict_mode(true).set_max_width(65535).set_max_height(65535);
    let mut decoder = zune_jpeg::JpegDecoder::new_with_options(reader, options);
    decoder.decode_headers().map_err(bad)?;
    let info = decoder.info().ok_or_else(|| Error::file(path, "no JPEG header"))?;
    let input = decoder.input_colorspace();
    if matches!(input, Some(ColorSpace::CMYK | ColorSpace::YCCK)) {
        // zune-jpeg would turn the inks into RGB by the naive formula, and the file's ICC
        // profile (a printer's CMYK profile) would then describe pixels it does not fit.
        return Err(Error::file(
            path,
            "CMYK JPEGs are not supported; grey and RGB (YCbCr) JPEGs are (convert it to RGB with its CMYK profile first)",
        ));
    }
    let grey = input == Some(ColorSpace::Luma);
    let out = if grey { ColorSpace::Luma } else { ColorSpace::RGB };
    decoder.set_options(options.jpeg_set_out_colorspace(out));
    let channels = if grey { 1 } else { 3 };
    let (w, h) = (info.width as u128, info.height as u128);
    let decoded = w * h * channels as u128;
    check_claim(path, &format!("{w}×{h} pixels"), decoded, decoded, len, Expansion::Jpeg)?;
    let dpi = density;
    let meta = Metadata {
        icc_profile: decoder.icc_profile(),
        exif: decoder.exif().cloned(),
        xmp: decoder.xmp().cloned(),
        dpi,
        ..Default::default()
    };
    let mut buf: Vec<u8> = zeroed(path, decoded as usize)?;
    decoder.decode_into(&mut buf).map_err(bad)?;
    Ok(Image { width: w as usize, height: h as usize, channels, pixels: Pixels::U8(buf), format: Format::Jpeg, meta })
}

/// The APP1 signature of an XMP packet (XMP Specification Part 3, 1.1.3).
const XMP_SIGNATURE: &[u8] = b"http://ns.adobe.com/xap/1.0/\0";
/// Longest body of one marker segment: the 16-bit length counts itself.
const MAX_SEGMENT: usize = 65533;

pub(super) fn encode<W: std::io::Write>(image: &super::View<'_>, mut out: W, path: &Path) -> Result<()> {
    use image::ImageEncoder;
    let super::Samples::U8(bytes) = image.samples else {
        return Err(crate::invalid!("JPEG holds 8-bit samples only; pass bit_depth=8"));
    };
    let color = if image.channels == 1 { image::ExtendedColorType::L8 } else { image::ExtendedColorType::Rgb8 };
    let mut encoded = Vec::new();
    let mut enc = image::codecs::jpeg::JpegEncoder::new_with_quality(&mut encoded, 95);
    if let Some(icc) = &image.meta.icc_profile {
        let _ = enc.set_icc_profile(icc.clone());
    }
    enc.write_image(bytes, image.width as u32, image.height as u32, color)
        .map_err(|e| Error::file(path, format!("cannot encode JPEG ({e})")))?;
    let meta = image.meta;
    // After SOI and the JFIF APP0 segment (which must come first).
    let mut at = 2;
    if encoded.len() > 18 && encoded[2..4] == [0xFF, 0xE0] && &encoded[6..11] == b"JFIF\0" {
        if let Some([x, y]) = meta.dpi {
            let d = |v: f64| (v.round().clamp(1.0, 65535.0) as u16).to_be_bytes();
            encoded[13] = 1; // dots per inch
            encoded[14..16].copy_from_slice(&d(x));
            encoded[16..18].copy_from_slice(&d(y));
        }
        at = 4 + u16::from_be_bytes([encoded[4], encoded[5]]) as usize;
    }
    let mut segments = Vec::new();
    let mut app1 = |signature: &[u8], body: &[u8], what: &str| -> Result<()> {
        if signature.len() + body.len() > MAX_SEGMENT {
            return Err(Error::file(
                path,
                format!("the {what} block ({} bytes) does not fit one JPEG segment", body.len()),
            ));
        }
        segments.extend_from_slice(&[0xFF, 0xE1]);
        segments.extend_from_slice(&((signature.len() + body.len() + 2) as u16).to_be_bytes());
        segments.extend_from_slice(signature);
        segments.extend_from_slice(body);
        Ok(())
    };
    if let Some(exif) = &meta.exif {
        app1(b"Exif\0\0", exif, "EXIF")?;
    }
    if let Some(xmp) = &meta.xmp {
        app1(XMP_SIGNATURE, xmp, "XMP")?;
    }
    let io = |e| crate::files::encode_error(path, "JPEG", e);
    out.write_all(&encoded[..at]).map_err(io)?;
    out.write_all(&segments).map_err(io)?;
    out.write_all(&encoded[at..]).map_err(io)
}

/// The JFIF APP0 density as pixels per inch (JFIF 1.02: unit 1 dots per inch, 2 per centimetre,
/// 0 only an aspect ratio), from the file's first bytes.
fn jfif_density(head: &[u8]) -> Option<[f64; 2]> {
    if head.len() < 18 || head[..4] != [0xFF, 0xD8, 0xFF, 0xE0] || &head[6..11] != b"JFIF\0" {
        return None;
    }
    let per_inch = match head[13] {
        1 => 1.0,
        2 => 2.54,
        _ => return None,
    };
    let (x, y) = (u16::from_be_bytes([head[14], head[15]]), u16::from_be_bytes([head[16], head[17]]));
    (x > 0 && y > 0).then(|| [x as f64 * per_inch, y as f64 * per_inch])
}
