//! Reading scene files: the text goes straight into the shared buffer the source map keeps.

use std::io::Read;
use std::path::Path;
use std::sync::Arc;

/// The text of a scene or include file, read into one `Arc<str>` allocation without a second copy
/// (a `String` turned into an `Arc<str>` is copied, which doubles the peak memory of a large mesh
/// file). Bytes that are not UTF-8 (Latin-1 scene files) are replaced with U+FFFD, as before; only
/// those files pay for a copy. Files of 4 GiB or more are refused: spans are 32-bit offsets.
pub fn read_source(path: &Path) -> std::io::Result<Arc<str>> {
    let mut f = std::fs::File::open(path)?;
    let len = f.metadata()?.len();
    if len >= u64::from(u32::MAX) {
        return Err(std::io::Error::other(format!(
            "the file is {len} bytes; whitted reads files smaller than 4 GiB"
        )));
    }
    let bytes = Arc::<[u8]>::new_zeroed_slice(len as usize);
    // SAFETY: zeroed memory is a valid `[u8]`.
    let mut bytes = unsafe { bytes.assume_init() };
    let Some(buf) = Arc::get_mut(&mut bytes) else {
        return Err(std::io::Error::other("fresh buffer is shared"));
    };
    f.read_exact(buf)?;
    if f.read(&mut [0u8])? != 0 {
        return Err(std::io::Error::other("the file grew while it was read"));
    }
    if std::str::from_utf8(&bytes).is_err() {
        return Ok(String::from_utf8_lossy(&bytes).into());
    }
    // SAFETY: the bytes were just checked to be UTF-8, and `str` has the layout of `[u8]`.
    Ok(unsafe { Arc::from_raw(Arc::into_raw(bytes) as *const str) })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_utf8_and_replaces_invalid_bytes() {
        let dir = std::env::temp_dir().join(format!("whitted-source-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let good = dir.join("good.pov");
        std::fs::write(&good, "sphere { 0, 1 } // é\n").unwrap();
        assert_eq!(&*read_source(&good).unwrap(), "sphere { 0, 1 } // é\n");
        let latin1 = dir.join("latin1.pov");
        std::fs::write(&latin1, b"// \xe9t\xe9\n").unwrap();
        assert_eq!(&*read_source(&latin1).unwrap(), "// \u{fffd}t\u{fffd}\n");
        let empty = dir.join("empty.pov");
        std::fs::write(&empty, "").unwrap();
        assert_eq!(&*read_source(&empty).unwrap(), "");
        assert!(read_source(&dir.join("missing.pov")).is_err());
        let _ = std::fs::remove_dir_all(&dir);
    }
}
