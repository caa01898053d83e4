//! POV-Ray renders cached on disk, keyed by the scene file (path, modification time, size) and every
//! option that changes the image, so a corpus re-run only renders what changed.

use std::path::{Path, PathBuf};

use crate::compare::image::{self, Image};
use crate::compare::protocol::{RenderRequest, SUPERSAMPLE, absolute};

/// A folder of cached POV-Ray renders: `<key>.png` (the box-filtered 16-bit image) and `<key>.txt`.
#[derive(Debug, Clone)]
pub struct PovrayCache {
    pub dir: PathBuf,
}

/// One cached POV-Ray result.
#[derive(Debug, Clone, PartialEq)]
pub struct CachedRender {
    /// The box-filtered image, `None` when POV-Ray failed on the scene.
    pub image: Option<Image>,
    /// POV-Ray's whole-process wall time.
    pub seconds: f64,
    /// "ok", or why POV-Ray produced no image.
    pub status: String,
}

/// The default cache folder: `$XDG_CACHE_HOME/whitted/povray`, else `~/.cache/whitted/povray`, else
/// `whitted-povray-cache` in the temporary directory.
pub fn default_cache_dir() -> PathBuf {
    if let Some(dir) = std::env::var_os("XDG_CACHE_HOME").filter(|d| !d.is_empty()) {
        return PathBuf::from(dir).join("whitted/povray");
    }
    if let Some(home) = std::env::var_os("HOME").filter(|d| !d.is_empty()) {
        return PathBuf::from(home).join(".cache/whitted/povray");
    }
    std::env::temp_dir().join("whitted-povray-cache")
}

/// The cache key: a hash of the scene's absolute path, modification time and size, the render size,
/// the supersampling factor, the POV-Ray program, its extra arguments and the include paths.
/// `None` when the scene cannot be read.
pub fn cache_key(request: &RenderRequest, povray: &Path) -> Option<String> {
    let scene = absolute(&request.scene);
    let meta = std::fs::metadata(&scene).ok()?;
    let mtime = meta
        .modified()
        .ok()
        .and_then(|t| t.duration_since(std::time::UNIX_EPOCH).ok())
        .map(|d| (d.as_secs(), d.subsec_nanos()))
        .unwrap_or((0, 0));
    let mut text = format!(
        "v1\n{}\n{}.{}\n{}\n{}x{}x{}\n{}\n",
        scene.display(),
        mtime.0,
        mtime.1,
        meta.len(),
        request.width,
        request.height,
        SUPERSAMPLE,
        povray.display()
    );
    for arg in &request.povray_args {
        text.push_str("arg ");
        text.push_str(arg);
        text.push('\n');
    }
    for dir in &request.include_paths {
        text.push_str(&format!("lib {}\n", dir.display()));
    }
    Some(format!("{:016x}", fnv1a64(text.as_bytes())))
}

/// 64-bit FNV-1a: stable across Rust versions and platforms, unlike `DefaultHasher`.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        hash ^= b as u64;
        hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
    }
    hash
}

impl PovrayCache {
    /// A cache in `dir` (created when something is stored).
    pub fn new(dir: impl Into<PathBuf>) -> PovrayCache {
        PovrayCache { dir: dir.into() }
    }

    /// The cached result for `key`, if complete and readable.
    pub fn load(&self, key: &str) -> Option<CachedRender> {
        let meta = std::fs::read_to_string(self.dir.join(format!("{key}.txt"))).ok()?;
        let mut seconds = None;
        let mut status = None;
        for line in meta.lines() {
            if let Some(v) = line.strip_prefix("seconds=") {
                seconds = v.trim().parse::<f64>().ok();
            } else if let Some(v) = line.strip_prefix("status=") {
                status = Some(v.trim().to_string());
            }
        }
        let (seconds, status) = (seconds?, status?);
        let image = if status == "ok" {
            Some(image::load(&self.dir.join(format!("{key}.png"))).ok()?)
        } else {
            None
        };
        Some(CachedRender {
            image,
            seconds,
            status,
        })
    }

    /// Stores a result; the metadata file is written last so a half-written entry is never loaded.
    pub fn store(&self, key: &str, scene: &Path, render: &CachedRender) -> std::io::Result<()> {
        std::fs::create_dir_all(&self.dir)?;
        if let Some(image) = &render.image {
            image
                .save_rgb16(&self.dir.join(format!("{key}.png")))
                .map_err(|e| std::io::Error::other(e.to_string()))?;
        }
        let status = if render.image.is_some() {
            "ok".to_string()
        } else {
            one_line(&render.status)
        };
        let meta = format!(
            "status={status}\nseconds={}\nscene={}\n",
            render.seconds,
            scene.display()
        );
        let temporary = self.dir.join(format!("{key}.txt.tmp"));
        std::fs::write(&temporary, meta)?;
        std::fs::rename(&temporary, self.dir.join(format!("{key}.txt")))
    }
}

fn one_line(text: &str) -> String {
    let line = text.replace(['\n', '\r'], " ");
    if line.trim().is_empty() || line.trim() == "ok" {
        "failed".to_string()
    } else {
        line
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn temp_dir(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("whitted-cache-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn key_changes_with_options_and_file() {
        let dir = temp_dir("key");
        let scene = dir.join("a.pov");
        std::fs::write(&scene, "sphere{0,1}").unwrap();
        let request = RenderRequest::new(&scene, 16, 12);
        let povray = Path::new("/usr/bin/povray");
        let key = cache_key(&request, povray).unwrap();
        assert_eq!(key.len(), 16);
        assert_eq!(cache_key(&request, povray), Some(key.clone()));
        let mut bigger = request.clone();
        bigger.width = 32;
        assert_ne!(cache_key(&bigger, povray).unwrap(), key);
        let mut declared = request.clone();
        declared.povray_args.push("Declare=X=1".into());
        assert_ne!(cache_key(&declared, povray).unwrap(), key);
        std::fs::write(&scene, "sphere{0,2} // longer").unwrap();
        assert_ne!(cache_key(&request, povray).unwrap(), key);
        assert!(cache_key(&RenderRequest::new(dir.join("missing.pov"), 1, 1), povray).is_none());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn stores_and_loads_images_and_failures() {
        let dir = temp_dir("store");
        let cache = PovrayCache::new(dir.join("cache"));
        assert!(cache.load("0123").is_none());
        let image = Image::from_fn(3, 2, |x, y| [x as f32 / 2.0, y as f32, 0.5]);
        let ok = CachedRender {
            image: Some(image.clone()),
            seconds: 1.25,
            status: "ok".into(),
        };
        cache.store("0123", Path::new("s.pov"), &ok).unwrap();
        let back = cache.load("0123").unwrap();
        assert_eq!(back.seconds, 1.25);
        let back_image = back.image.unwrap();
        for (a, b) in back_image.pixels.iter().zip(&image.pixels) {
            for c in 0..3 {
                assert!((a[c] - b[c]).abs() < 1e-4);
            }
        }
        let failed = CachedRender {
            image: None,
            seconds: 0.5,
            status: "exit status 1\nParse Error".into(),
        };
        cache.store("4567", Path::new("t.pov"), &failed).unwrap();
        let back = cache.load("4567").unwrap();
        assert_eq!(back.image, None);
        assert_eq!(back.status, "exit status 1 Parse Error");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn fnv_known_values() {
        assert_eq!(fnv1a64(b""), 0xcbf29ce484222325);
        assert_eq!(fnv1a64(b"a"), 0xaf63dc4c8601ec8c);
    }
}
