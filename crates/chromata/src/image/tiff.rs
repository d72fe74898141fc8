//! TIFF (TIFF 6.0, Adobe 1992) through the `tiff` crate: 8/16-bit unsigned and 16/32/64-bit
//! float samples, grey, grey+alpha, RGB, RGBA, chunky or planar, strips or tiles. The
//! SampleFormat tag decides how samples are read (no tag means unsigned, as the specification
//! says); 32-bit unsigned and signed samples are refused rather than misread. The ICC profile tag
//! (34675) is kept. Written: uncompressed strips, alpha declared by ExtraSamples.

use super::limits::{check_claim, Expansion};
use super::{Format, Image, Metadata, Pixels, Samples, View};
use crate::error::{Error, Result};
use ::tiff::decoder::{ifd::Value, Decoder, DecodingResult, Limits};
use ::tiff::tags::Tag;
use ::tiff::ColorType;
use std::path::Path;

fn tiff_error(path: &Path, e: ::tiff::TiffError) -> Error {
    match e {
        ::tiff::TiffError::IoError(e) if e.kind() != std::io::ErrorKind::UnexpectedEof => Error::io(path, &e),
        ::tiff::TiffError::LimitsExceeded => Error::file(
            path,
            "the image is larger than the decoded-size limit (chromata.set_max_decoded_bytes raises it)",
        ),
        e => Error::file(path, format!("cannot decode TIFF ({e}); the file is truncated or corrupt")),
    }
}

pub(super) fn decode<R: std::io::BufRead + std::io::Seek>(reader: R, path: &Path, len: u64) -> Result<Image> {
    let err = |e| tiff_error(path, e);
    let limit = super::max_decoded_bytes().min(usize::MAX as u64 / 2) as usize;
    let mut limits = Limits::default();
    limits.decoding_buffer_size = limit;
    // ICC profiles and XMP packets can be a few MB; larger tag values are refused.
    limits.ifd_value_size = 64 << 20;
    limits.intermediate_buffer_size = limit.min(256 << 20);
    let mut d = Decoder::new(reader).map_err(err)?.with_limits(limits);
    let (w, h) = d.dimensions().map_err(err)?;
    let (channels, bits) = match d.colortype().map_err(err)? {
        ColorType::Gray(b) => (1, b),
        ColorType::GrayA(b) => (2, b),
        ColorType::RGB(b) => (3, b),
        ColorType::RGBA(b) => (4, b),
        // Grey with one extra sample (ExtraSamples: alpha), which the crate leaves unnamed.
        ColorType::Multiband { bit_depth, num_samples: 2 } => (2, bit_depth),
        other => {
            return Err(Error::file(
                path,
                format!("{other:?} TIFFs are not supported; grey, grey+alpha, RGB and RGBA are"),
            ))
        }
    };
    // One value per sample; chromata reads images whose samples share one format.
    let formats = d.find_tag_unsigned_vec::<u16>(Tag::SampleFormat).map_err(err)?.unwrap_or_default();
    let format = formats.first().copied().unwrap_or(1);
    if formats.iter().any(|&f| f != format) {
        return Err(Error::file(path, format!("mixed sample formats {formats:?} are not supported")));
    }
    let supported = matches!((format, bits), (1, 8) | (1, 16) | (3, 16) | (3, 32) | (3, 64));
    if !supported {
        let kind = match format {
            1 => "unsigned integer",
            2 => "signed integer",
            3 => "floating-point",
            _ => "undefined",
        };
        return Err(Error::file(
            path,
            format!(
                "{bits}-bit {kind} samples are not supported; TIFFs with 8/16-bit unsigned or \
                 16/32/64-bit float samples are"
            ),
        ));
    }
    let (wu, hu, c) = (w as u128, h as u128, channels as u128);
    let raw = wu * hu * c * (bits as u128 / 8);
    // The decoder's buffer, plus our interleaved copy for planar files.
    check_claim(path, &format!("{w}×{h}×{channels} samples of {bits} bits"), raw, raw, len, Expansion::Tiff)?;
    let planar = d.find_tag_unsigned::<u16>(Tag::PlanarConfiguration).map_err(err)?.unwrap_or(1) == 2;
    let icc_profile = bytes_tag(&mut d, Tag::IccProfile);
    let xmp = bytes_tag(&mut d, Tag::Unknown(XMP_TAG));
    let dpi = resolution(&mut d);
    let has_exif = d.find_tag(Tag::ExifDirectory).ok().flatten().is_some();
    let ifd0 = d.ifd_pointer();
    let n = w as usize * h as usize * channels;
    // Chunky 8/16-bit and float32 images are decoded straight into the image's own buffer (no
    // intermediate copy, huge pages on Linux); the rest through the crate's buffer.
    let direct = !planar && matches!((format, bits), (1, 8) | (1, 16) | (3, 32));
    let pixels = if direct {
        fn bytes<T>(v: &mut [T]) -> &mut [u8] {
            // SAFETY: u8/u16/f32 have no padding or invalid bit patterns; the length is the
            // slice's size in bytes.
            unsafe { std::slice::from_raw_parts_mut(v.as_mut_ptr() as *mut u8, std::mem::size_of_val(v)) }
        }
        match (format, bits) {
            (1, 8) => {
                let mut v: Vec<u8> = super::limits::zeroed(path, n)?;
                d.read_image_bytes(bytes(&mut v)).map_err(err)?;
                Pixels::U8(v)
            }
            (1, 16) => {
                let mut v: Vec<u16> = super::limits::zeroed(path, n)?;
                d.read_image_bytes(bytes(&mut v)).map_err(err)?;
                Pixels::U16(v)
            }
            _ => {
                let mut v: Vec<f32> = super::limits::zeroed(path, n)?;
                d.read_image_bytes(bytes(&mut v)).map_err(err)?;
                Pixels::F32(v)
            }
        }
    } else {
        let tiled = d.get_chunk_type() == ::tiff::decoder::ChunkType::Tile;
        let (result, planes) = if planar && tiled {
            (planar_tiles(&mut d, w as usize, h as usize, channels, path)?, channels)
        } else {
            let mut result = DecodingResult::U8(Vec::new());
            let layout = d.read_image_to_buffer(&mut result).map_err(err)?;
            (result, layout.planes)
        };
        let got = match &result {
            DecodingResult::U8(v) => v.len(),
            DecodingResult::U16(v) => v.len(),
            DecodingResult::F16(v) => v.len(),
            DecodingResult::F32(v) => v.len(),
            DecodingResult::F64(v) => v.len(),
            _ => 0,
        };
        if got < n || planes != if planar { channels } else { 1 } {
            return Err(Error::file(
                path,
                "the decoder returned fewer samples than the image has; the file is corrupt",
            ));
        }
        match result {
            DecodingResult::U8(v) => Pixels::U8(interleave(v, n, channels, planar)),
            DecodingResult::U16(v) => Pixels::U16(interleave(v, n, channels, planar)),
            DecodingResult::F16(v) => {
                Pixels::F16(interleave(v.into_iter().map(|x| x.to_bits()).collect(), n, channels, planar))
            }
            DecodingResult::F32(v) => Pixels::F32(interleave(v, n, channels, planar)),
            DecodingResult::F64(v) => {
                Pixels::F32(interleave(v.into_iter().map(|x| x as f32).collect(), n, channels, planar))
            }
            _ => return Err(Error::file(path, "unsupported sample type")),
        }
    };
    // The EXIF sub-IFD, read raw once the pixels are decoded.
    let exif = match (has_exif, ifd0) {
        (true, Some(p)) => super::exif::from_tiff(d.inner(), p.0),
        _ => None,
    };
    let meta = Metadata { icc_profile, xmp, dpi, exif, ..Default::default() };
    Ok(Image { width: w as usize, height: h as usize, channels, pixels, format: Format::Tiff, meta })
}

/// A tiled image with separate planes, tile by tile, as planes (all of channel 0, then all of
/// channel 1, …). The crate's whole-image read panics on such files when the height is not a
/// multiple of the tile length (image-rs/image-tiff#403: it takes the bottom tiles of the planes
/// after the first for full tiles). A tile is stored full size, padding included (TIFF 6.0,
/// section 15), so a tile decoded at full height holds the image's rows and then padding: each
/// tile's rows are taken from what it decoded, whichever height the crate gave it.
fn planar_tiles<R: std::io::Read + std::io::Seek>(
    d: &mut Decoder<R>,
    w: usize,
    h: usize,
    channels: usize,
    path: &Path,
) -> Result<DecodingResult> {
    let (tw, tl) = d.chunk_dimensions();
    let (tw, tl) = (tw as usize, tl as usize);
    if tw == 0 || tl == 0 {
        return Err(Error::file(path, "a tile size of zero; the file is corrupt"));
    }
    let across = w.div_ceil(tw);
    let per_plane = across * h.div_ceil(tl);
    let plane_len = w * h;
    // The crate decodes the later planes' bottom tiles at full size: a tile far larger than the
    // image (a few kB of deflate can claim a TileLength of 2²⁵ rows) would cost that memory.
    // Real tiles are at most a few times the image (a 256×256 tile on a 100×100 image).
    let tile_samples = tw as u128 * tl as u128;
    if tile_samples > (4 * plane_len as u128).max(1 << 22) {
        return Err(Error::file(
            path,
            format!("tiles of {tw}×{tl} for an image of {w}×{h} pixels; the file is corrupt"),
        ));
    }
    let mut out: Option<DecodingResult> = None;
    for plane in 0..channels {
        for t in 0..per_plane {
            let chunk = d.read_chunk((plane * per_plane + t) as u32).map_err(|e| tiff_error(path, e))?;
            let (x0, y0) = ((t % across) * tw, (t / across) * tl);
            let (cols, rows) = ((w - x0).min(tw), (h - y0).min(tl));
            macro_rules! place {
                ($variant:ident, $v:expr) => {{
                    let v = $v;
                    // The tile as decoded: `cols` samples a row (the crate crops the right edge
                    // correctly), at least `rows` rows.
                    if v.len() % cols != 0 || v.len() / cols < rows {
                        return Err(Error::file(path, "a tile decoded to an unexpected size; the file is corrupt"));
                    }
                    if out.is_none() {
                        out = Some(DecodingResult::$variant(super::limits::zeroed(path, plane_len * channels)?));
                    }
                    let Some(DecodingResult::$variant(dst)) = out.as_mut() else {
                        return Err(Error::file(path, "tiles of different sample types; the file is corrupt"));
                    };
                    for (y, row) in v.chunks_exact(cols).take(rows).enumerate() {
                        let at = plane * plane_len + (y0 + y) * w + x0;
                        dst[at..at + cols].copy_from_slice(row);
                    }
                }};
            }
            match chunk {
                DecodingResult::U8(v) => place!(U8, v),
                DecodingResult::U16(v) => place!(U16, v),
                DecodingResult::F16(v) => place!(F16, v),
                DecodingResult::F32(v) => place!(F32, v),
                DecodingResult::F64(v) => place!(F64, v),
                _ => return Err(Error::file(path, "unsupported sample type")),
            }
        }
    }
    out.ok_or_else(|| Error::file(path, "an image with no tiles; the file is corrupt"))
}

/// Planes (all of channel 0, then all of channel 1, …) to interleaved pixels; a chunky buffer is
/// only trimmed to `n`.
fn interleave<T: Copy + Default>(mut v: Vec<T>, n: usize, channels: usize, planar: bool) -> Vec<T> {
    if !planar || channels == 1 {
        v.truncate(n);
        return v;
    }
    let pixels = n / channels;
    let mut out = vec![T::default(); n];
    for (k, plane) in v.chunks_exact(pixels).take(channels).enumerate() {
        for (i, &s) in plane.iter().enumerate() {
            out[i * channels + k] = s;
        }
    }
    out
}

/// The XMP packet's tag (XMP Specification Part 3, 1.1.4).
const XMP_TAG: u16 = 700;

/// X and Y resolution in pixels per inch (ResolutionUnit 2 inch, the default; 3 centimetre).
fn resolution<R: std::io::Read + std::io::Seek>(d: &mut Decoder<R>) -> Option<[f64; 2]> {
    let per_inch = match d.find_tag_unsigned::<u16>(Tag::ResolutionUnit).ok()?.unwrap_or(2) {
        2 => 1.0,
        3 => 2.54,
        _ => return None,
    };
    let mut value = |tag| match d.find_tag(tag).ok()?? {
        Value::Rational(n, m) if m != 0 && n != 0 => Some(n as f64 / m as f64 * per_inch),
        _ => None,
    };
    Some([value(Tag::XResolution)?, value(Tag::YResolution)?])
}

/// A byte-string tag, whatever type it was stored with (BYTE or UNDEFINED).
fn bytes_tag<R: std::io::Read + std::io::Seek>(d: &mut Decoder<R>, tag: Tag) -> Option<Vec<u8>> {
    match d.find_tag(tag).ok()?? {
        Value::List(items) => items
            .into_iter()
            .map(|v| match v {
                Value::Byte(b) => Some(b),
                Value::SignedByte(b) => Some(b as u8),
                _ => None,
            })
            .collect(),
        Value::Byte(b) => Some(vec![b]),
        _ => None,
    }
}

pub(super) fn encode<W: std::io::Write + std::io::Seek>(image: &View<'_>, out: W, path: &Path) -> Result<()> {
    use ::tiff::encoder::{colortype, TiffEncoder};
    use ::tiff::tags::ExtraSamples;
    let err = |e: ::tiff::TiffError| match e {
        ::tiff::TiffError::IoError(e) => crate::files::encode_error(path, "TIFF", e),
        e => Error::file(path, format!("cannot encode TIFF ({e})")),
    };
    let (w, h, c) = (image.width as u32, image.height as u32, image.channels);
    let mut enc = TiffEncoder::new(out).map_err(err)?;
    // EXIF and GPS sub-IFDs first (unlinked directories), then the image's IFD points at them.
    let (descriptive, subs) = image.meta.exif.as_deref().and_then(super::exif::parse).unwrap_or_default();
    let mut pointers = Vec::new();
    for (tag, entries) in &subs {
        let mut dir = enc.extra_directory().map_err(err)?;
        for e in entries {
            write_raw(&mut dir, e).map_err(err)?;
        }
        pointers.push((*tag, dir.finish_with_offsets().map_err(err)?.offset));
    }
    let extra = Extra { descriptive: &descriptive, pointers: &pointers };
    // Grey and RGB colour types, with the remaining channel declared as unassociated alpha.
    macro_rules! write {
        ($grey:ty, $rgb:ty, $data:expr) => {{
            if c <= 2 {
                let mut img = enc.new_image::<$grey>(w, h).map_err(err)?;
                tags(&mut img, image, c == 2, &extra).map_err(err)?;
                img.write_data($data).map_err(err)
            } else {
                let mut img = enc.new_image::<$rgb>(w, h).map_err(err)?;
                tags(&mut img, image, c == 4, &extra).map_err(err)?;
                img.write_data($data).map_err(err)
            }
        }};
    }
    fn tags<W: std::io::Write + std::io::Seek, C: colortype::ColorType, K: ::tiff::encoder::TiffKind>(
        img: &mut ::tiff::encoder::ImageEncoder<'_, W, C, K>,
        image: &View<'_>,
        alpha: bool,
        extra: &Extra<'_>,
    ) -> ::tiff::TiffResult<()> {
        if alpha {
            img.extra_samples(&[ExtraSamples::UnassociatedAlpha])?;
        }
        for e in extra.descriptive {
            write_raw(img.encoder(), e)?;
        }
        for &(tag, offset) in extra.pointers {
            img.encoder().write_tag(Tag::from_u16_exhaustive(tag), offset)?;
        }
        if let Some(icc) = &image.meta.icc_profile {
            img.encoder().write_tag(Tag::IccProfile, icc.as_slice())?;
        }
        if let Some(xmp) = &image.meta.xmp {
            img.encoder().write_tag(Tag::Unknown(XMP_TAG), xmp.as_slice())?;
        }
        if let Some([x, y]) = image.meta.dpi {
            // Four decimals of a dot per inch, as a fraction.
            let rational = |v: f64| {
                let n = (v * 10_000.0).round().clamp(1.0, u32::MAX as f64) as u32;
                let g = gcd(n, 10_000);
                ::tiff::encoder::Rational { n: n / g, d: 10_000 / g }
            };
            img.resolution_unit(::tiff::tags::ResolutionUnit::Inch);
            img.x_resolution(rational(x));
            img.y_resolution(rational(y));
        }
        Ok(())
    }
    match image.samples {
        Samples::U8(v) => write!(colortype::Gray8, colortype::RGB8, v),
        Samples::U16(v) => write!(colortype::Gray16, colortype::RGB16, v),
        Samples::F32(v) => write!(colortype::Gray32Float, colortype::RGB32Float, v),
        Samples::F16(v) => write!(Gray16Float, Rgb16Float, v),
    }
}

/// Half-float samples (IEEE 754 binary16 bits), which the `tiff` crate's colour types lack:
/// SampleFormat 3 (IEEE floating point) with BitsPerSample 16, as the TIFF Technical Note 3
/// (Adobe, 2005) extends baseline TIFF 6.0's SampleFormat; Photoshop, libtiff and tifffile
/// read and write such files. No predictor is written for them, so none is ever applied.
macro_rules! half_float_type {
    ($name:ident, $photometric:ident, $n:literal) => {
        struct $name;
        impl ::tiff::encoder::colortype::ColorType for $name {
            type Inner = u16;
            const TIFF_VALUE: ::tiff::tags::PhotometricInterpretation =
                ::tiff::tags::PhotometricInterpretation::$photometric;
            const BITS_PER_SAMPLE: &'static [u16] = &[16; $n];
            const SAMPLE_FORMAT: &'static [::tiff::tags::SampleFormat] = &[::tiff::tags::SampleFormat::IEEEFP; $n];
            fn horizontal_predict(row: &[u16], result: &mut Vec<u16>) {
                // Never called: the encoder is not given a predictor. Unpredicted rows if it were.
                result.extend_from_slice(row);
            }
        }
    };
}
half_float_type!(Gray16Float, BlackIsZero, 1);
half_float_type!(Rgb16Float, RGB, 3);

fn gcd(a: u32, b: u32) -> u32 {
    if b == 0 {
        a.max(1)
    } else {
        gcd(b, a % b)
    }
}

/// What the image's IFD gets besides its own tags: EXIF's descriptive IFD0 entries and the
/// pointers to the sub-IFDs written before it.
struct Extra<'a> {
    descriptive: &'a [super::exif::Entry],
    pointers: &'a [(u16, u32)],
}

/// Raw values of one TIFF field type, in the machine's byte order (the writer's).
macro_rules! raw_types {
    ($($name:ident = $ty:ident, $len:literal;)*) => {
        $(
            struct $name<'a>(&'a [u8], usize);
            impl ::tiff::encoder::TiffValue for $name<'_> {
                const BYTE_LEN: u8 = $len;
                const FIELD_TYPE: ::tiff::tags::Type = ::tiff::tags::Type::$ty;
                fn count(&self) -> usize {
                    self.1
                }
                fn data(&self) -> std::borrow::Cow<'_, [u8]> {
                    std::borrow::Cow::Borrowed(self.0)
                }
            }
        )*
    };
}

raw_types! {
    RawByte = BYTE, 1; RawAscii = ASCII, 1; RawShort = SHORT, 2; RawLong = LONG, 4;
    RawRational = RATIONAL, 8; RawSByte = SBYTE, 1; RawUndefined = UNDEFINED, 1; RawSShort = SSHORT, 2;
    RawSLong = SLONG, 4; RawSRational = SRATIONAL, 8; RawFloat = FLOAT, 4; RawDouble = DOUBLE, 8;
}

/// Writes one EXIF entry as it was (type and bytes), converted to the machine's byte order.
fn write_raw<W: std::io::Write + std::io::Seek, K: ::tiff::encoder::TiffKind>(
    dir: &mut ::tiff::encoder::DirectoryEncoder<'_, W, K>,
    e: &super::exif::Entry,
) -> ::tiff::TiffResult<()> {
    let mut data = e.data.clone();
    if cfg!(target_endian = "big") {
        let unit = match e.typ {
            3 | 8 => 2,
            4 | 5 | 9 | 10 | 11 => 4,
            12 => 8,
            _ => 1,
        };
        if unit > 1 {
            data.chunks_exact_mut(unit).for_each(|c| c.reverse());
        }
    }
    let (d, n, tag) = (&data[..], e.count as usize, Tag::from_u16_exhaustive(e.tag));
    match e.typ {
        1 => dir.write_tag(tag, RawByte(d, n)),
        2 => dir.write_tag(tag, RawAscii(d, n)),
        3 => dir.write_tag(tag, RawShort(d, n)),
        4 | 13 => dir.write_tag(tag, RawLong(d, n)),
        5 => dir.write_tag(tag, RawRational(d, n)),
        6 => dir.write_tag(tag, RawSByte(d, n)),
        7 => dir.write_tag(tag, RawUndefined(d, n)),
        8 => dir.write_tag(tag, RawSShort(d, n)),
        9 => dir.write_tag(tag, RawSLong(d, n)),
        10 => dir.write_tag(tag, RawSRational(d, n)),
        11 => dir.write_tag(tag, RawFloat(d, n)),
        12 => dir.write_tag(tag, RawDouble(d, n)),
        _ => Ok(()), // 64-bit BigTIFF types have no place in a classic TIFF
    }
}
