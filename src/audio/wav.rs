//! The WAV (RIFF) writer: mono, 48 kHz, 16-bit PCM (format tag 1) or 32-bit IEEE float (format
//! tag 3, with the `fact` chunk that non-PCM formats carry), little-endian, the header written
//! field by field (docs/formats.md, "`audio`").

use crate::doc::audio::{Format, SAMPLE_RATE};

/// Full scale of a 16-bit sample: ±1.0 maps to ±32767.
pub const PCM16_FULL_SCALE: f64 = 32767.0;

/// A sample as 16-bit PCM: `round(x · 32767)`, clipped to −32768 … 32767 (NaN gives 0).
pub fn pcm16(x: f64) -> i16 {
    let v = (x * PCM16_FULL_SCALE).round();
    if v.is_nan() {
        0
    } else {
        v.clamp(-32768.0, 32767.0) as i16
    }
}

/// Bytes of one sample in `format`.
pub fn bytes_per_sample(format: Format) -> usize {
    match format {
        Format::Pcm16 => 2,
        Format::Float32 => 4,
    }
}

/// Length of the header (everything before the sample data), bytes: 44 for PCM16, 58 for
/// float32 (an 18-byte `fmt ` chunk and a `fact` chunk).
pub fn header_len(format: Format) -> usize {
    match format {
        Format::Pcm16 => 44,
        Format::Float32 => 58,
    }
}

/// The WAV file of mono `samples` (full scale ±1) at [`SAMPLE_RATE`] in `format`.
pub fn wav_bytes(samples: &[f64], format: Format) -> Vec<u8> {
    let width = bytes_per_sample(format);
    let data = (samples.len() * width) as u32;
    let mut out = Vec::with_capacity(header_len(format) + data as usize);
    let u16le = |out: &mut Vec<u8>, v: u16| out.extend_from_slice(&v.to_le_bytes());
    let u32le = |out: &mut Vec<u8>, v: u32| out.extend_from_slice(&v.to_le_bytes());
    let (tag, fmt_len) = match format {
        Format::Pcm16 => (1u16, 16u32),
        Format::Float32 => (3u16, 18u32),
    };
    out.extend_from_slice(b"RIFF");
    u32le(&mut out, (header_len(format) - 8) as u32 + data);
    out.extend_from_slice(b"WAVE");
    out.extend_from_slice(b"fmt ");
    u32le(&mut out, fmt_len);
    u16le(&mut out, tag);
    u16le(&mut out, 1); // channels
    u32le(&mut out, SAMPLE_RATE);
    u32le(&mut out, SAMPLE_RATE * width as u32); // bytes per second
    u16le(&mut out, width as u16); // block align
    u16le(&mut out, 8 * width as u16); // bits per sample
    if format == Format::Float32 {
        u16le(&mut out, 0); // cbSize: no extension
        out.extend_from_slice(b"fact");
        u32le(&mut out, 4);
        u32le(&mut out, samples.len() as u32);
    }
    out.extend_from_slice(b"data");
    u32le(&mut out, data);
    for &x in samples {
        match format {
            Format::Pcm16 => out.extend_from_slice(&pcm16(x).to_le_bytes()),
            Format::Float32 => out.extend_from_slice(&(x as f32).to_le_bytes()),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_header_length_is_where_the_data_starts() {
        for format in [Format::Pcm16, Format::Float32] {
            let w = wav_bytes(&[0.5, -0.5], format);
            let n = header_len(format);
            assert_eq!(&w[n - 8..n - 4], b"data");
            assert_eq!(w.len(), n + 2 * bytes_per_sample(format));
        }
    }

    #[test]
    fn pcm16_rounds_and_clips() {
        assert_eq!(pcm16(1.0), 32767);
        assert_eq!(pcm16(-1.0), -32767);
        assert_eq!(pcm16(2.0), 32767);
        assert_eq!(pcm16(-2.0), -32768);
        assert_eq!(pcm16(0.5 / PCM16_FULL_SCALE), 1);
        assert_eq!(pcm16(f64::NAN), 0);
    }
}
