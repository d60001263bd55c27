//! Grey-level images (PGM `P2`/`P5`, PNG) for ROS `map_server` maps and image maps.

use crate::error::{Error, Result};

/// An 8-bit grey image, **top row first** (the layout of the file).
#[derive(Debug, Clone, PartialEq)]
pub struct GreyImage {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// `width × height` grey levels (0 black … 255 white), top row first.
    pub pixels: Vec<u8>,
}

/// Reads a PGM or PNG file by its content (magic bytes), not its name.
pub fn read(bytes: &[u8], source: &str) -> Result<GreyImage> {
    if bytes.starts_with(b"\x89PNG") {
        read_png(bytes, source)
    } else if bytes.starts_with(b"P5") || bytes.starts_with(b"P2") {
        read_pgm(bytes, source)
    } else {
        Err(Error::parse(source, None, "not a PGM (P2/P5) or PNG image"))
    }
}

fn read_pgm(bytes: &[u8], source: &str) -> Result<GreyImage> {
    let binary = bytes.starts_with(b"P5");
    // Header tokens: magic, width, height, maxval; `#` comments to end of line.
    let mut pos = 2usize;
    let mut tokens: Vec<usize> = Vec::with_capacity(3);
    while tokens.len() < 3 {
        while pos < bytes.len() && (bytes[pos].is_ascii_whitespace() || bytes[pos] == b'#') {
            if bytes[pos] == b'#' {
                while pos < bytes.len() && bytes[pos] != b'\n' {
                    pos += 1;
                }
            } else {
                pos += 1;
            }
        }
        let start = pos;
        while pos < bytes.len() && bytes[pos].is_ascii_digit() {
            pos += 1;
        }
        if start == pos {
            return Err(Error::parse(
                source,
                None,
                "malformed PGM header (expected width, height and maxval)",
            ));
        }
        let v: usize = std::str::from_utf8(&bytes[start..pos])
            .ok()
            .and_then(|s| s.parse().ok())
            .ok_or_else(|| Error::parse(source, None, "malformed PGM header number"))?;
        tokens.push(v);
    }
    let (w, h, maxval) = (tokens[0], tokens[1], tokens[2]);
    if w == 0 || h == 0 || maxval == 0 || maxval > 65535 {
        return Err(Error::parse(
            source,
            None,
            format!("unsupported PGM size {w}×{h} or maxval {maxval}"),
        ));
    }
    crate::limits::check_cells("PGM width × height", w, h)
        .map_err(|e| Error::parse(source, None, e.to_string()))?;
    let scale = |v: usize| -> u8 { ((v.min(maxval) * 255 + maxval / 2) / maxval) as u8 };
    let mut pixels = Vec::with_capacity(w * h);
    if binary {
        pos += 1; // the single whitespace after maxval
        let bpp = if maxval > 255 { 2 } else { 1 };
        let need = w * h * bpp;
        let data = bytes.get(pos..pos + need).ok_or_else(|| {
            Error::parse(
                source,
                None,
                format!(
                    "PGM data too short: expected {need} bytes, found {}",
                    bytes.len().saturating_sub(pos)
                ),
            )
        })?;
        for k in 0..w * h {
            let v = if bpp == 2 {
                (data[2 * k] as usize) << 8 | data[2 * k + 1] as usize
            } else {
                data[k] as usize
            };
            pixels.push(scale(v));
        }
    } else {
        let text = std::str::from_utf8(&bytes[pos..])
            .map_err(|_| Error::parse(source, None, "P2 PGM data is not text"))?;
        for tok in text.split_ascii_whitespace() {
            if pixels.len() == w * h {
                break;
            }
            let v: usize = tok
                .parse()
                .map_err(|_| Error::parse(source, None, format!("bad P2 PGM value {tok:?}")))?;
            pixels.push(scale(v));
        }
        if pixels.len() != w * h {
            return Err(Error::parse(
                source,
                None,
                format!("P2 PGM has {} values, expected {}", pixels.len(), w * h),
            ));
        }
    }
    Ok(GreyImage {
        width: w,
        height: h,
        pixels,
    })
}

fn read_png(bytes: &[u8], source: &str) -> Result<GreyImage> {
    let bad = |e: png::DecodingError| Error::parse(source, None, format!("unreadable PNG: {e}"));
    // Room for the largest image of [`crate::limits::max_cells`] pixels at 16-bit RGBA.
    let limits = png::Limits {
        bytes: crate::limits::max_cells().unwrap_or(crate::limits::MAX_CELLS) * 8,
    };
    let mut decoder = png::Decoder::new_with_limits(std::io::Cursor::new(bytes), limits);
    decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
    let mut reader = decoder.read_info().map_err(bad)?;
    let (w, h) = {
        let info = reader.info();
        (info.width as usize, info.height as usize)
    };
    if w == 0 || h == 0 {
        return Err(Error::parse(
            source,
            None,
            format!("unsupported PNG size {w}×{h}"),
        ));
    }
    crate::limits::check_cells("PNG width × height", w, h)
        .map_err(|e| Error::parse(source, None, e.to_string()))?;
    let mut buf = vec![
        0u8;
        reader.output_buffer_size().ok_or_else(|| Error::parse(
            source,
            None,
            "PNG too large"
        ))?
    ];
    let frame = reader.next_frame(&mut buf).map_err(bad)?;
    let data = &buf[..frame.buffer_size()];
    let channels = match frame.color_type {
        png::ColorType::Grayscale => 1,
        png::ColorType::GrayscaleAlpha => 2,
        png::ColorType::Rgb => 3,
        png::ColorType::Rgba => 4,
        png::ColorType::Indexed => {
            return Err(Error::parse(source, None, "indexed PNG was not expanded"));
        }
    };
    let stride = frame.line_size;
    let mut pixels = Vec::with_capacity(w * h);
    for y in 0..h {
        let row = &data[y * stride..y * stride + w * channels];
        for x in 0..w {
            let p = &row[x * channels..(x + 1) * channels];
            let g = if channels >= 3 {
                // ITU-R 601 luma, as map_server's averaging of colour channels is close to it.
                ((p[0] as u32 * 299 + p[1] as u32 * 587 + p[2] as u32 * 114 + 500) / 1000) as u8
            } else {
                p[0]
            };
            pixels.push(g);
        }
    }
    Ok(GreyImage {
        width: w,
        height: h,
        pixels,
    })
}

/// The image as a binary PGM (`P5`, maxval 255).
pub fn to_pgm(img: &GreyImage) -> Vec<u8> {
    let mut out = format!(
        "P5\n# written by manoa\n{} {}\n255\n",
        img.width, img.height
    )
    .into_bytes();
    out.extend_from_slice(&img.pixels);
    out
}

/// The image as an 8-bit greyscale PNG.
pub fn to_png(img: &GreyImage) -> Result<Vec<u8>> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, img.width as u32, img.height as u32);
        enc.set_color(png::ColorType::Grayscale);
        enc.set_depth(png::BitDepth::Eight);
        let fail =
            |e: png::EncodingError| Error::parse("<png>", None, format!("cannot encode PNG: {e}"));
        let mut w = enc.write_header().map_err(fail)?;
        w.write_image_data(&img.pixels).map_err(fail)?;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pgm_round_trip_and_p2() {
        let img = GreyImage {
            width: 3,
            height: 2,
            pixels: vec![0, 255, 10, 20, 30, 254],
        };
        assert_eq!(read(&to_pgm(&img), "a.pgm").unwrap(), img);
        let p2 = b"P2\n# c\n2 1\n15\n0 15\n";
        assert_eq!(read(p2, "b.pgm").unwrap().pixels, vec![0, 255]);
        assert_eq!(read(&to_png(&img).unwrap(), "c.png").unwrap(), img);
        assert!(
            read(b"P5\n3 2\n255\n\x00", "d.pgm")
                .unwrap_err()
                .to_string()
                .contains("too short")
        );
        assert!(
            read(b"hello", "e.pgm")
                .unwrap_err()
                .to_string()
                .contains("not a PGM")
        );
    }
}
