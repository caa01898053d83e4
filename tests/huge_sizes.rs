//! Huge images and image maps end in a clear error, not an allocation abort: `--width/--height`,
//! POV-Ray's `+W/+H`, and an image_map whose PNG header claims 100000x100000 pixels.

use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

fn whitted(args: &[&str], dir: &Path) -> (i32, String, Duration) {
    let t0 = Instant::now();
    let out = Command::new(env!("CARGO_BIN_EXE_whitted"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("run whitted");
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    (out.status.code().unwrap_or(-1), stderr, t0.elapsed())
}

fn scratch(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("whitted-huge-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

const SCENE: &str = "camera { location -5*z look_at 0 } sphere { 0, 1 pigment { rgb 1 } }\n";

#[test]
fn huge_image_sizes_are_refused() {
    let d = scratch("size");
    std::fs::write(d.join("s.pov"), SCENE).unwrap();
    for args in [
        &["render", "s.pov", "--width", "100000", "--height", "100000"][..],
        &["+Is.pov", "+W100000", "+H100000"][..],
        &["+Is.pov", "+W4000000000", "+H2"][..],
    ] {
        let (code, err, took) = whitted(args, &d);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(
            err.contains("pixels") && !err.contains("memory allocation"),
            "{args:?}: {err}"
        );
        assert!(took < Duration::from_secs(20), "{args:?}: {took:?}");
    }
    let (code, err, _) = whitted(&["+Is.pov", "+W100000", "+H100000"], &d);
    assert!(
        err.contains("100000x100000") && err.contains("GiB"),
        "{code} {err}"
    );
    let _ = std::fs::remove_dir_all(&d);
}

/// CRC-32 (the PNG chunk checksum).
fn crc32(bytes: &[u8]) -> u32 {
    let mut c = 0xFFFF_FFFFu32;
    for &b in bytes {
        c ^= u32::from(b);
        for _ in 0..8 {
            c = if c & 1 != 0 {
                0xEDB8_8320 ^ (c >> 1)
            } else {
                c >> 1
            };
        }
    }
    !c
}

fn chunk(out: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
    out.extend_from_slice(&(data.len() as u32).to_be_bytes());
    let mut body = kind.to_vec();
    body.extend_from_slice(data);
    out.extend_from_slice(&body);
    out.extend_from_slice(&crc32(&body).to_be_bytes());
}

#[test]
fn huge_image_map_is_refused() {
    let d = scratch("map");
    // A PNG header claiming 100000x100000 RGB pixels, with a token IDAT: decoding it would need
    // 30 GB before any pixel data is read.
    let mut png = b"\x89PNG\r\n\x1a\n".to_vec();
    let mut ihdr = Vec::new();
    ihdr.extend_from_slice(&100_000u32.to_be_bytes());
    ihdr.extend_from_slice(&100_000u32.to_be_bytes());
    ihdr.extend_from_slice(&[8, 2, 0, 0, 0]);
    chunk(&mut png, b"IHDR", &ihdr);
    chunk(
        &mut png,
        b"IDAT",
        &[0x78, 0x9c, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01],
    );
    chunk(&mut png, b"IEND", &[]);
    std::fs::write(d.join("big.png"), png).unwrap();
    std::fs::write(
        d.join("s.pov"),
        "camera { location -5*z look_at 0 }\n\
         sphere { 0, 1 pigment { image_map { png \"big.png\" } } }\n",
    )
    .unwrap();
    let (code, err, took) = whitted(&["render", "s.pov", "--width", "8", "--height", "6"], &d);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("100000x100000") && err.contains("8192x8192"),
        "{err}"
    );
    assert!(took < Duration::from_secs(20), "{took:?}");
    let _ = std::fs::remove_dir_all(&d);
}
