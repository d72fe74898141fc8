//! OpenEXR through the `exr` crate: half, float and uint channels of the first layer, as R, G,
//! B (+A) or Y (+A); the `chromaticities` and `adoptedNeutral` attributes are kept. The header
//! is read and checked first (data window, channel sizes against the limits), because the exr
//! crate zero-fills every channel's buffer before it reads any pixel.

use super::limits::{check_claim, zeroed, Expansion};
use super::{Format, Image as CImage, Metadata, Pixels, Samples, View};
use crate::error::{Error as CError, Result as CResult};
use crate::invalid;
use std::path::Path;

pub(super) fn decode<R: std::io::BufRead + std::io::Seek>(mut reader: R, path: &Path, len: u64) -> CResult<CImage> {
    use ::exr::prelude::*;
    let bad = |e: ::exr::error::Error| match e {
        ::exr::error::Error::Io(e) if e.kind() != std::io::ErrorKind::UnexpectedEof => CError::io(path, &e),
        e => CError::file(path, format!("cannot decode OpenEXR ({e}); the file is truncated or corrupt")),
    };
    let meta = ::exr::meta::MetaData::read_from_buffered(&mut reader, false).map_err(bad)?;
    let header =
        meta.headers.iter().find(|h| !h.deep).ok_or_else(|| CError::file(path, "no flat (non-deep) image layer"))?;
    let (w, h) = (header.layer_size.0, header.layer_size.1);
    if w == 0 || h == 0 {
        return Err(CError::file(path, format!("the data window is {w}×{h} pixels (empty or inverted)")));
    }
    let names: Vec<String> = header.channels.list.iter().map(|c| c.name.to_string()).collect();
    let has = |n: &str| names.iter().any(|c| c == n);
    let wanted: &[&str] = if has("R") && has("G") && has("B") {
        if has("A") {
            &["R", "G", "B", "A"]
        } else {
            &["R", "G", "B"]
        }
    } else if has("Y") {
        if has("A") {
            &["Y", "A"]
        } else {
            &["Y"]
        }
    } else {
        return Err(CError::file(path, format!("no R, G, B or Y channels (the first layer has {})", names.join(", "))));
    };
    let bytes_per_pixel: usize = header.channels.list.iter().map(|c| c.sample_type.bytes_per_sample()).sum();
    let (wu, hu) = (w as u128, h as u128);
    let decoded = wu * hu * bytes_per_pixel as u128;
    let ours = wu * hu * wanted.len() as u128 * 4;
    // The crate also allocates one block (a tile, or a group of up to 256 scan lines) at a time;
    // a tile far larger than the image is a lie too.
    let block_pixels = match &header.blocks {
        ::exr::meta::BlockDescription::Tiles(t) => t.tile_size.0 as u128 * t.tile_size.1 as u128,
        ::exr::meta::BlockDescription::ScanLines => wu * header.compression.scan_lines_per_block() as u128,
    };
    let block = block_pixels * bytes_per_pixel as u128;
    let what = format!("{w}×{h} pixels of {} channels in blocks of {block_pixels} pixels", names.len());
    check_claim(path, &what, decoded + ours + block, decoded.max(block), len, Expansion::Exr)?;
    reader.seek(std::io::SeekFrom::Start(0)).map_err(|e| CError::io(path, &e))?;
    let image = read()
        .no_deep_data()
        .largest_resolution_level()
        .all_channels()
        .first_valid_layer()
        .all_attributes()
        .from_buffered(reader)
        .map_err(bad)?;
    let layer = &image.layer_data;
    let (w, h) = (layer.size.0, layer.size.1);
    let n = w * h;
    let mut order = Vec::new();
    for name in wanted {
        let c = layer.channel_data.list.iter().find(|c| c.name.to_string() == *name);
        order.push(c.ok_or_else(|| CError::file(path, format!("channel {name} is missing from the pixel data")))?);
    }
    let channels = order.len();
    let all_half = order.iter().all(|c| matches!(c.sample_data, FlatSamples::F16(_)));
    let pixels = if all_half {
        let mut out: Vec<u16> = zeroed(path, n * channels)?;
        for (k, c) in order.iter().enumerate() {
            if let FlatSamples::F16(v) = &c.sample_data {
                for (i, s) in v.iter().take(n).enumerate() {
                    out[i * channels + k] = s.to_bits();
                }
            }
        }
        Pixels::F16(out)
    } else {
        let mut out: Vec<f32> = zeroed(path, n * channels)?;
        for (k, c) in order.iter().enumerate() {
            for i in 0..n.min(c.sample_data.len()) {
                out[i * channels + k] = c.sample_data.value_by_flat_index(i).to_f32();
            }
        }
        Pixels::F32(out)
    };
    let chromaticities = image.attributes.chromaticities.map(|c| {
        let v = |p: Vec2<f32>| [p.0 as f64, p.1 as f64];
        [v(c.red), v(c.green), v(c.blue), v(c.white)]
    });
    let adopted_neutral = layer.attributes.adopted_neutral.map(|p| [p.0 as f64, p.1 as f64]);
    let meta = Metadata { chromaticities, adopted_neutral, ..Default::default() };
    Ok(CImage { width: w, height: h, channels, pixels, format: Format::Exr, meta })
}

pub(super) fn encode<W: std::io::Write + std::io::Seek>(image: &View<'_>, out: W, path: &Path) -> CResult<()> {
    use ::exr::prelude::*;
    let (w, h, c) = (image.width, image.height, image.channels);
    let names: &[&str] = match c {
        1 => &["Y"],
        2 => &["Y", "A"],
        3 => &["R", "G", "B"],
        _ => &["R", "G", "B", "A"],
    };
    let n = w * h;
    let channel = |k: usize| -> CResult<AnyChannel<FlatSamples>> {
        let data = match image.samples {
            Samples::F16(v) => FlatSamples::F16((0..n).map(|i| f16::from_bits(v[i * c + k])).collect()),
            Samples::F32(v) => FlatSamples::F32((0..n).map(|i| v[i * c + k]).collect()),
            _ => return Err(invalid!("OpenEXR holds half or float samples; convert integers to float first")),
        };
        Ok(AnyChannel::new(names[k], data))
    };
    let list: CResult<Vec<_>> = (0..c).map(channel).collect();
    let channels = AnyChannels::sort(list?.into_iter().collect());
    let mut attributes = LayerAttributes::default();
    attributes.adopted_neutral = image.meta.adopted_neutral.map(|p| Vec2(p[0] as f32, p[1] as f32));
    let layer = Layer::new((w, h), attributes, Encoding::FAST_LOSSLESS, channels);
    let mut img = ::exr::image::Image::from_layer(layer);
    img.attributes.chromaticities = image.meta.chromaticities.map(|c| {
        let v = |p: [f64; 2]| Vec2(p[0] as f32, p[1] as f32);
        ::exr::meta::attribute::Chromaticities { red: v(c[0]), green: v(c[1]), blue: v(c[2]), white: v(c[3]) }
    });
    img.write().to_buffered(out).map_err(|e| match e {
        ::exr::error::Error::Io(e) => crate::files::encode_error(path, "OpenEXR", e),
        e => CError::file(path, format!("cannot encode OpenEXR ({e})")),
    })
}
