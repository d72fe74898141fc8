//! # Images
//!
//! Image files — PNG (ISO/IEC 15948), TIFF 6.0, JPEG (ITU-T T.81), OpenEXR — read to interleaved
//! H × W × C samples with what the file says besides them (`Metadata`: ICC profile, EXIF, XMP,
//! resolution, PNG cHRM/gAMA/sRGB, EXR chromaticities), and written atomically (`files`), never
//! over an existing file unless asked. One module per codec (the png, tiff, zune-jpeg and exr
//! crates; JPEG encoding by the image crate), `limits` for what a header may make them allocate,
//! `guard` for codec panics, `exif` for EXIF blocks, `icc` for ICC profiles (moxcms).
//!
//! ```
//! use chromata::image::{decode_bytes, Format};
//! // Hostile input is an error, never a panic or a huge allocation.
//! assert!(decode_bytes(b"\x89PNG\r\n\x1a\n not really", Format::Png).is_err());
//! ```

use crate::error::{Error, Result};
use crate::invalid;
use std::path::Path;

pub mod exif;
mod exr;
pub(crate) mod guard;
pub mod icc;
mod jpeg;
pub mod limits;
mod png;
mod tiff;

pub use limits::{max_decoded_bytes, set_max_decoded_bytes};

/// Interleaved samples, rows top to bottom.
#[derive(Clone, Debug, PartialEq)]
pub enum Pixels {
    /// 8-bit unsigned integers.
    U8(Vec<u8>),
    /// 16-bit unsigned integers.
    U16(Vec<u16>),
    /// IEEE half floats, as their bit patterns.
    F16(Vec<u16>),
    /// 32-bit floats.
    F32(Vec<f32>),
}

impl Pixels {
    /// The number of samples (pixels × channels).
    pub fn len(&self) -> usize {
        match self {
            Pixels::U8(v) => v.len(),
            Pixels::U16(v) | Pixels::F16(v) => v.len(),
            Pixels::F32(v) => v.len(),
        }
    }

    /// Whether there are no samples.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// An image file format chromata reads and writes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Format {
    /// PNG (ISO/IEC 15948), 8 and 16 bits.
    Png,
    /// TIFF 6.0, 8/16-bit integer and 16/32-bit float samples.
    Tiff,
    /// OpenEXR, half and float channels.
    Exr,
    /// JPEG (baseline and progressive), 8 bits.
    Jpeg,
}

impl Format {
    /// The format's usual name, for messages.
    pub fn name(&self) -> &'static str {
        match self {
            Format::Png => "PNG",
            Format::Tiff => "TIFF",
            Format::Exr => "OpenEXR",
            Format::Jpeg => "JPEG",
        }
    }

    /// The format a file name asks for, by extension.
    pub fn from_path(path: &Path) -> Result<Format> {
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
        match ext.as_str() {
            "png" => Ok(Format::Png),
            "tif" | "tiff" => Ok(Format::Tiff),
            "exr" => Ok(Format::Exr),
            "jpg" | "jpeg" => Ok(Format::Jpeg),
            _ => Err(invalid!(
                "{}: unsupported image format {ext:?}; supported: .png, .tif/.tiff, .exr, .jpg/.jpeg",
                path.display()
            )),
        }
    }
}

/// Borrowed samples, for writing without a copy.
#[derive(Clone, Copy, Debug)]
pub enum Samples<'a> {
    /// 8-bit unsigned integers.
    U8(&'a [u8]),
    /// 16-bit unsigned integers.
    U16(&'a [u16]),
    /// IEEE half floats, as their bit patterns.
    F16(&'a [u16]),
    /// 32-bit floats.
    F32(&'a [f32]),
}

impl Samples<'_> {
    /// The number of samples (pixels × channels).
    pub fn len(&self) -> usize {
        match self {
            Samples::U8(v) => v.len(),
            Samples::U16(v) | Samples::F16(v) => v.len(),
            Samples::F32(v) => v.len(),
        }
    }

    /// Whether there are no samples.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl Pixels {
    /// The samples, borrowed.
    pub fn samples(&self) -> Samples<'_> {
        match self {
            Pixels::U8(v) => Samples::U8(v),
            Pixels::U16(v) => Samples::U16(v),
            Pixels::F16(v) => Samples::F16(v),
            Pixels::F32(v) => Samples::F32(v),
        }
    }
}

/// What a file says about its pixels besides the samples: kept on reading, written back, so
/// that a processed photograph keeps its colour identity and its camera data.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Metadata {
    /// An embedded ICC profile (PNG iCCP, TIFF tag 34675, JPEG APP2).
    pub icc_profile: Option<Vec<u8>>,
    /// Primaries and white, xy of red, green, blue, white: OpenEXR `chromaticities` or PNG cHRM.
    pub chromaticities: Option<[[f64; 2]; 4]>,
    /// OpenEXR adoptedNeutral xy.
    pub adopted_neutral: Option<[f64; 2]>,
    /// EXIF as a TIFF-structured block (byte-order mark, IFD0, ...): PNG eXIf, the JPEG APP1
    /// "Exif" segment after its 6-byte header.
    pub exif: Option<Vec<u8>>,
    /// An XMP packet (UTF-8 XML): PNG iTXt "XML:com.adobe.xmp", JPEG APP1, TIFF tag 700.
    pub xmp: Option<Vec<u8>>,
    /// Resolution in pixels per inch, x and y (PNG pHYs in metres, JFIF density, TIFF
    /// X/YResolution in inches or centimetres).
    pub dpi: Option<[f64; 2]>,
    /// PNG gAMA: the file gamma (0.45455 for a 2.2 encoding).
    pub gamma: Option<f64>,
    /// PNG sRGB: the rendering intent (0 perceptual … 3 absolute colorimetric).
    pub srgb_intent: Option<u8>,
}

/// An image and what its file said.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    /// Columns.
    pub width: usize,
    /// Rows.
    pub height: usize,
    /// Samples per pixel: 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA.
    pub channels: usize,
    /// Interleaved samples, rows top to bottom.
    pub pixels: Pixels,
    /// The file's format.
    pub format: Format,
    /// What the file records besides the samples.
    pub meta: Metadata,
}

pub use crate::files::open_regular_file;

/// Reads an image file: format by extension, else by its first bytes.
pub fn read_image(path: &Path) -> Result<Image> {
    let file = open_regular_file(path)?;
    let len = file.metadata().map_err(|e| Error::io(path, &e))?.len();
    let mut reader = std::io::BufReader::with_capacity(1 << 16, file);
    let format = match Format::from_path(path) {
        Ok(f) => f,
        Err(_) => sniff(path, &mut reader)?,
    };
    decode(reader, format, path, len)
}

/// Decodes an image of `format` from a reader holding `len` bytes; `path` names it in errors.
pub fn decode<R: std::io::BufRead + std::io::Seek>(reader: R, format: Format, path: &Path, len: u64) -> Result<Image> {
    guard::guarded(path, format.name(), || match format {
        Format::Png => png::decode(reader, path, len),
        Format::Tiff => tiff::decode(reader, path, len),
        Format::Jpeg => jpeg::decode(reader, path, len),
        Format::Exr => exr::decode(reader, path, len),
    })
}

/// Decodes an image held in memory (the fuzz targets' entry point).
pub fn decode_bytes(bytes: &[u8], format: Format) -> Result<Image> {
    decode(std::io::Cursor::new(bytes), format, Path::new("<memory>"), bytes.len() as u64)
}

/// The format from the first bytes, for files with an unexpected extension.
fn sniff<R: std::io::BufRead + std::io::Seek>(path: &Path, reader: &mut R) -> Result<Format> {
    let head = reader.fill_buf().map_err(|e| Error::io(path, &e))?;
    let h = &head[..head.len().min(8)];
    if h.starts_with(&[0x89, b'P', b'N', b'G']) {
        Ok(Format::Png)
    } else if h.starts_with(b"II*\0") || h.starts_with(b"MM\0*") || h.starts_with(b"II+\0") || h.starts_with(b"MM\0+") {
        Ok(Format::Tiff)
    } else if h.starts_with(&[0x76, 0x2f, 0x31, 0x01]) {
        Ok(Format::Exr)
    } else if h.starts_with(&[0xFF, 0xD8]) {
        Ok(Format::Jpeg)
    } else {
        Err(Error::file(path, "not a PNG, TIFF, OpenEXR or JPEG file"))
    }
}

/// Plain-old-data samples as bytes (native endianness).
pub(crate) trait Pod: Copy {}
impl Pod for u8 {}
impl Pod for u16 {}
impl Pod for f32 {}

pub(crate) fn as_bytes_mut<T: Pod>(v: &mut [T]) -> &mut [u8] {
    // SAFETY: as above, and every byte pattern is a valid u8/u16/f32.
    unsafe { std::slice::from_raw_parts_mut(v.as_mut_ptr() as *mut u8, std::mem::size_of_val(v)) }
}

/// Writes `image` to `path` in the format its extension names, atomically. JPEG takes 8-bit
/// data, PNG 8/16-bit, TIFF 8/16-bit and float32, EXR half or float32.
pub fn write_image(path: &Path, image: &Image, overwrite: bool) -> Result<()> {
    write_samples(path, image.width, image.height, image.channels, image.pixels.samples(), &image.meta, overwrite)
}

/// `write_image` for borrowed samples: encoded straight into a unique temporary file beside the
/// target, then renamed into place (see `atomic`); never over an existing file unless
/// `overwrite`.
pub fn write_samples(
    path: &Path,
    width: usize,
    height: usize,
    channels: usize,
    samples: Samples<'_>,
    meta: &Metadata,
    overwrite: bool,
) -> Result<()> {
    let format = Format::from_path(path)?;
    if !(1..=4).contains(&channels) {
        return Err(invalid!("images have 1 to 4 channels (grey, grey+alpha, RGB, RGBA), got {channels}"));
    }
    if width.checked_mul(height).and_then(|n| n.checked_mul(channels)) != Some(samples.len()) {
        return Err(invalid!("{} samples do not fill {height}×{width}×{channels}", samples.len()));
    }
    if width == 0 || height == 0 || width > u32::MAX as usize || height > u32::MAX as usize {
        return Err(invalid!("an image of {width}×{height} pixels cannot be written"));
    }
    let image = View { width, height, channels, samples, meta };
    check_encodable(&image, &format)?;
    crate::files::write_with(path, overwrite, "pass overwrite=True", |w| match format {
        Format::Exr => exr::encode(&image, w, path),
        Format::Tiff => tiff::encode(&image, w, path),
        Format::Png => png::encode(&image, w, path),
        Format::Jpeg => jpeg::encode(&image, w, path),
    })
}

/// Samples and metadata on their way to a file.
pub(crate) struct View<'a> {
    pub width: usize,
    pub height: usize,
    pub channels: usize,
    pub samples: Samples<'a>,
    pub meta: &'a Metadata,
}

fn check_encodable(image: &View<'_>, format: &Format) -> Result<()> {
    let c = image.channels;
    match (format, &image.samples) {
        (Format::Exr, Samples::U8(_) | Samples::U16(_)) => {
            Err(invalid!("OpenEXR holds half or float samples; convert integers to float first"))
        }
        (Format::Png, Samples::F32(_)) => {
            Err(invalid!("PNG holds 8- or 16-bit samples; write float data to TIFF or EXR, or pass bit_depth=16"))
        }
        (Format::Jpeg, Samples::U16(_) | Samples::F32(_) | Samples::F16(_)) => {
            Err(invalid!("JPEG holds 8-bit samples only; pass bit_depth=8"))
        }
        (Format::Jpeg, _) if c == 2 || c == 4 => {
            Err(invalid!("JPEG has no alpha channel; drop it or write PNG/TIFF/EXR"))
        }
        (Format::Png, Samples::F16(_)) => Err(invalid!(
            "PNG holds 8- or 16-bit integer samples; write half floats to TIFF or EXR, or pass bit_depth=16"
        )),
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(pixels: Pixels, channels: usize) -> Image {
        Image { width: 5, height: 3, channels, pixels, format: Format::Png, meta: Metadata::default() }
    }

    #[test]
    fn round_trips_are_bit_exact() {
        // Removed when dropped, also when an assertion fails.
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path();
        let n = 5 * 3 * 3;
        let cases = [
            ("a.png", sample(Pixels::U16((0..n).map(|i| (i * 1453 % 65536) as u16).collect()), 3)),
            ("b.png", sample(Pixels::U8((0..5 * 3 * 4).map(|i| (i * 7 % 256) as u8).collect()), 4)),
            ("c.tif", sample(Pixels::U16((0..n).map(|i| (i * 997 % 65536) as u16).collect()), 3)),
            ("d.tif", sample(Pixels::F32((0..n).map(|i| i as f32 * 0.123 - 1.0).collect()), 3)),
            // Half floats, with a negative, a subnormal, the largest finite and ∞ among them.
            (
                "g.tif",
                sample(
                    Pixels::F16(
                        (0..n).map(|i| [0x3c00 + i * 3, 0xbc00, 0x0001, 0x7bff, 0x7c00][i % 5] as u16).collect(),
                    ),
                    3,
                ),
            ),
            ("h.tif", sample(Pixels::F16((0..5 * 3 * 2).map(|i| (0x3800 + i * 5) as u16).collect()), 2)),
            ("e.exr", sample(Pixels::F16((0..n).map(|i| (0x3c00 + i * 3) as u16).collect()), 3)),
            ("f.exr", sample(Pixels::F32((0..5 * 3 * 4).map(|i| i as f32 * 1e-3 + 0.5).collect()), 4)),
        ];
        for (name, img) in cases {
            let path = dir.join(name);
            let mut img = img;
            if name.ends_with(".exr") {
                img.meta.chromaticities = Some([[0.64, 0.33], [0.3, 0.6], [0.15, 0.06], [0.3127, 0.329]]);
                img.meta.adopted_neutral = Some([0.3127, 0.329]);
            }
            if name.ends_with(".png") {
                // cHRM and gAMA (PNG 3rd edition 11.3.2.1-2): ProPhoto's primaries, linear light.
                img.meta.chromaticities =
                    Some([[0.7347, 0.2653], [0.1596, 0.8404], [0.0366, 0.0001], [0.3457, 0.3585]]);
                img.meta.gamma = Some(1.0);
            }
            write_image(&path, &img, false).unwrap();
            assert!(write_image(&path, &img, false).is_err(), "refuses to overwrite");
            let back = read_image(&path).unwrap();
            assert_eq!(back.pixels, img.pixels, "{name}");
            assert_eq!((back.width, back.height, back.channels), (5, 3, img.channels));
            if name.ends_with(".exr") {
                let c = back.meta.chromaticities.unwrap();
                assert!((c[3][0] - 0.3127).abs() < 1e-6 && back.meta.adopted_neutral.is_some());
            }
            if name.ends_with(".png") {
                // Read back as written (the chunks store 1/100000 units).
                assert_eq!(back.meta.chromaticities, img.meta.chromaticities, "{name}");
                assert_eq!(back.meta.gamma, Some(1.0), "{name}");
            }
        }
        std::fs::write(dir.join("bad.png"), b"\x89PNG\r\n\x1a\n garbage").unwrap();
        assert!(read_image(&dir.join("bad.png")).is_err());
    }
}
