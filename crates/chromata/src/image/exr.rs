//! OpenEXR through the `exr` crate: half, float and uint channels of the first part, as R, G,
//! B (+A) or Y (+A), or a layer's (`colour_channels`); the `chromaticities` and
//! `adoptedNeutral` attributes are kept. The header is read and checked first (data window,
//! channel sizes against the limits), because the exr crate zero-fills every channel's buffer
//! before it reads any pixel.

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
    let wanted = colour_channels(&names).map_err(|problem| CError::file(path, problem))?;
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
    for name in &wanted {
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

/// The channels that make the image, by name: R, G, B (+A), else Y (+A); else the R, G, B (+A)
/// of a layer, the part of a channel name before its last "." (OpenEXR's "Technical
/// Introduction", Layers: "diffuse.R"; Blender writes "ViewLayer.Combined.R"): the only layer
/// with all three, or among several the one named Combined or beauty (Blender's and the
/// production renderers' main pass). Otherwise an error naming what the file has.
fn colour_channels(names: &[String]) -> std::result::Result<Vec<String>, String> {
    let has = |n: &str| names.iter().any(|c| c == n);
    let with_alpha = |prefix: &str, colour: &[&str]| {
        let mut v: Vec<String> = colour.iter().map(|c| format!("{prefix}{c}")).collect();
        if has(&format!("{prefix}A")) {
            v.push(format!("{prefix}A"));
        }
        v
    };
    if has("R") && has("G") && has("B") {
        return Ok(with_alpha("", &["R", "G", "B"]));
    }
    if has("Y") {
        return Ok(with_alpha("", &["Y"]));
    }
    let mut layers: Vec<&str> = names
        .iter()
        .filter_map(|n| n.strip_suffix(".R"))
        .filter(|p| has(&format!("{p}.G")) && has(&format!("{p}.B")))
        .collect();
    layers.sort_unstable();
    layers.dedup();
    let main = |p: &str| {
        let last = p.rsplit('.').next().unwrap_or(p).to_ascii_lowercase();
        last == "combined" || last == "beauty"
    };
    let chosen = match layers.as_slice() {
        [one] => Some(*one),
        _ => match layers.iter().copied().filter(|p| main(p)).collect::<Vec<_>>().as_slice() {
            [one] => Some(*one),
            _ => None,
        },
    };
    match chosen {
        Some(layer) => Ok(with_alpha(&format!("{layer}."), &["R", "G", "B"])),
        None if layers.is_empty() => {
            let mut shown: Vec<&str> = names.iter().map(String::as_str).take(12).collect();
            if names.len() > 12 {
                shown.push("…");
            }
            Err(format!("no R, G, B or Y channels, nor a layer with R, G, B (the channels are {})", shown.join(", ")))
        }
        None => Err(format!(
            "several layers have R, G, B ({}) and none is named Combined or beauty; chromata reads one image",
            layers.join(", ")
        )),
    }
}

#[cfg(test)]
mod channel_tests {
    use super::colour_channels;

    fn pick(names: &[&str]) -> std::result::Result<Vec<String>, String> {
        colour_channels(&names.iter().map(|s| s.to_string()).collect::<Vec<_>>())
    }

    #[test]
    fn the_image_channels_are_found_by_name() {
        assert_eq!(pick(&["B", "G", "R", "Z"]).unwrap(), ["R", "G", "B"]);
        assert_eq!(pick(&["A", "B", "G", "R"]).unwrap(), ["R", "G", "B", "A"]);
        assert_eq!(pick(&["Y", "A"]).unwrap(), ["Y", "A"]);
        // A single layer, with or without alpha.
        assert_eq!(pick(&["diffuse.B", "diffuse.G", "diffuse.R"]).unwrap(), ["diffuse.R", "diffuse.G", "diffuse.B"]);
        // Blender's multilayer file: the Combined pass among others.
        let blender = [
            "ViewLayer.Combined.A",
            "ViewLayer.Combined.B",
            "ViewLayer.Combined.G",
            "ViewLayer.Combined.R",
            "ViewLayer.DiffCol.B",
            "ViewLayer.DiffCol.G",
            "ViewLayer.DiffCol.R",
            "ViewLayer.Depth.Z",
        ];
        assert_eq!(
            pick(&blender).unwrap(),
            ["ViewLayer.Combined.R", "ViewLayer.Combined.G", "ViewLayer.Combined.B", "ViewLayer.Combined.A"]
        );
        // Several layers, none the main pass: refused, naming them.
        let e = pick(&["a.R", "a.G", "a.B", "b.R", "b.G", "b.B"]).unwrap_err();
        assert!(e.contains("several layers have R, G, B (a, b)"), "{e}");
        // A layer missing a channel is no layer; nothing usable is refused, naming the channels.
        let e = pick(&["x.R", "x.G", "Z"]).unwrap_err();
        assert!(e.contains("the channels are x.R, x.G, Z"), "{e}");
    }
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
