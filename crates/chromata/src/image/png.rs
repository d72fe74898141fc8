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
    decoder.set_ignore_text_chunk(false);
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
    let meta = metadata(reader.info());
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

/// The XMP packet's keyword in an iTXt chunk (XMP Specification Part 3, 1.1.5).
const XMP_KEYWORD: &str = "XML:com.adobe.xmp";

/// What the PNG header chunks say, as `Metadata`.
fn metadata(info: &::png::Info<'_>) -> Metadata {
    let scaled = |v: ::png::ScaledFloat| v.into_scaled() as f64 / 100_000.0;
    let pair = |p: (::png::ScaledFloat, ::png::ScaledFloat)| [scaled(p.0), scaled(p.1)];
    let xmp = info
        .utf8_text
        .iter()
        .find(|t| t.keyword == XMP_KEYWORD)
        .and_then(|t| {
            let mut t = t.clone();
            t.decompress_text_with_limit(16 << 20).ok()?;
            t.get_text().ok()
        })
        .map(String::into_bytes);
    Metadata {
        icc_profile: info.icc_profile.as_ref().map(|c| c.to_vec()),
        // The chunks as the file has them (png 0.18's decoder fills `gama_chunk`/`chrm_chunk`;
        // its `source_*` fields are the encoder's, and stay None on reading).
        chromaticities: info.chrm_chunk.map(|c| [pair(c.red), pair(c.green), pair(c.blue), pair(c.white)]),
        exif: info.exif_metadata.as_ref().map(|c| c.to_vec()),
        xmp,
        dpi: info
            .pixel_dims
            .filter(|d| d.unit == ::png::Unit::Meter)
            .map(|d| [d.xppu as f64 * 0.0254, d.yppu as f64 * 0.0254]),
        gamma: info.gama_chunk.map(scaled),
        srgb_intent: info.srgb.map(|i| i as u8),
        adopted_neutral: None,
    }
}

pub(super) fn encode<W: std::io::Write>(image: &super::View<'_>, out: W, path: &Path) -> Result<()> {
    use ::png::{BitDepth, ColorType, ScaledFloat, SourceChromaticities, SrgbRenderingIntent};
    let err = |e: ::png::EncodingError| match e {
        ::png::EncodingError::IoError(e) => crate::files::encode_error(path, "PNG", e),
        e => Error::file(path, format!("cannot encode PNG ({e})")),
    };
    let meta = image.meta;
    let mut info = ::png::Info::with_size(image.width as u32, image.height as u32);
    info.color_type =
        [ColorType::Grayscale, ColorType::GrayscaleAlpha, ColorType::Rgb, ColorType::Rgba][image.channels - 1];
    let bytes: std::borrow::Cow<'_, [u8]> = match image.samples {
        super::Samples::U8(v) => {
            info.bit_depth = BitDepth::Eight;
            v.into()
        }
        // PNG stores 16-bit samples big-endian.
        super::Samples::U16(v) => {
            info.bit_depth = BitDepth::Sixteen;
            v.iter().flat_map(|s| s.to_be_bytes()).collect::<Vec<u8>>().into()
        }
        _ => return Err(crate::invalid!("PNG holds 8- or 16-bit samples")),
    };
    let f = |v: f64| ScaledFloat::from_scaled((v * 100_000.0).round().clamp(0.0, u32::MAX as f64) as u32);
    info.srgb = meta.srgb_intent.map(|intent| match intent {
        1 => SrgbRenderingIntent::RelativeColorimetric,
        2 => SrgbRenderingIntent::Saturation,
        3 => SrgbRenderingIntent::AbsoluteColorimetric,
        _ => SrgbRenderingIntent::Perceptual,
    });
    info.source_gamma = meta.gamma.map(f);
    info.source_chromaticities = meta.chromaticities.map(|c| {
        let p = |xy: [f64; 2]| (f(xy[0]), f(xy[1]));
        SourceChromaticities { red: p(c[0]), green: p(c[1]), blue: p(c[2]), white: p(c[3]) }
    });
    info.pixel_dims = meta.dpi.map(|[x, y]| {
        let ppm = |d: f64| (d / 0.0254).round().clamp(1.0, u32::MAX as f64) as u32;
        ::png::PixelDimensions { xppu: ppm(x), yppu: ppm(y), unit: ::png::Unit::Meter }
    });
    info.icc_profile = meta.icc_profile.as_deref().map(std::borrow::Cow::Borrowed);
    info.exif_metadata = meta.exif.as_deref().map(std::borrow::Cow::Borrowed);
    if let Some(xmp) = &meta.xmp {
        let mut chunk = ::png::text_metadata::ITXtChunk::new(XMP_KEYWORD, String::from_utf8_lossy(xmp));
        chunk.compressed = false;
        info.utf8_text.push(chunk);
    }
    let mut writer = ::png::Encoder::with_info(out, info).map_err(err)?.write_header().map_err(err)?;
    writer.write_image_data(&bytes).map_err(err)?;
    writer.finish().map_err(err)
}
