//! Atomic file writes: a temporary file in the same directory, then a rename.

use crate::StudyError;
use std::io::Write;
use std::path::Path;

/// Writes `bytes` to `path` so that a reader (or a kill) never sees half a
/// file: they go to a temporary file beside it, are synced, and the temporary
/// file is renamed over `path`.
pub(crate) fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), StudyError> {
    let name = path
        .file_name()
        .map_or_else(|| "out".into(), |n| n.to_string_lossy().into_owned());
    let tmp = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
    let write = || -> std::io::Result<()> {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    };
    write().map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        StudyError::io(path, e)
    })
}
