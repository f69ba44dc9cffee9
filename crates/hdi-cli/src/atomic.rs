//! Output files that appear whole or not at all: written to a temporary file in the
//! same directory, flushed and synced, then renamed over the target.

use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

use crate::error::CliError;

/// Creates `dir` (and its parents) if missing and checks that a file can be written in
/// it, before any long work starts.
///
/// # Errors
/// [`CliError::OutDir`] if the directory cannot be created or written.
pub fn prepare_dir(dir: &Path) -> Result<(), CliError> {
    let fail = |source| CliError::OutDir {
        path: dir.to_owned(),
        source,
    };
    std::fs::create_dir_all(dir).map_err(fail)?;
    // The probe is removed when dropped.
    tempfile::Builder::new()
        .prefix(".hdi-probe")
        .tempfile_in(dir)
        .map_err(fail)?;
    Ok(())
}

/// A temporary file in `dir` named `.hdi-*.part`, readable by all as an ordinary
/// output file is (tempfile's default is owner-only), removed when dropped.
///
/// # Errors
/// The I/O error of creating it.
pub fn temp_in(dir: &Path) -> io::Result<tempfile::NamedTempFile> {
    let mut b = tempfile::Builder::new();
    b.prefix(".hdi-").suffix(".part");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt as _;
        // rw-r--r--, less the process's umask (the OS applies it at creation).
        b.permissions(std::fs::Permissions::from_mode(0o644));
    }
    b.tempfile_in(dir)
}

/// Writes `path` through `write`: the bytes go to a temporary file next to `path`,
/// which is renamed to `path` only after `write` succeeded and the data is synced. If
/// `write` fails (or the process stops) midway, `path` is untouched and the temporary
/// file is removed (or, after a crash, left under a `.hdi-` name, never under `path`).
///
/// # Errors
/// [`CliError::Write`] naming `path`, with the first I/O error of `write`, of the
/// temporary file or of the rename.
pub fn write_atomic<F>(path: &Path, write: F) -> Result<(), CliError>
where
    F: FnOnce(&mut dyn Write) -> io::Result<()>,
{
    let fail = |source| CliError::Write {
        path: path.to_owned(),
        source,
    };
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_owned(),
        _ => PathBuf::from("."),
    };
    let tmp = temp_in(&dir).map_err(fail)?;
    let mut out = BufWriter::new(tmp);
    write(&mut out).map_err(fail)?;
    let tmp = out.into_inner().map_err(|e| fail(e.into_error()))?;
    tmp.as_file().sync_all().map_err(fail)?;
    tmp.persist(path).map_err(|e| fail(e.error))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_whole_write_lands_under_its_name() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.txt");
        write_atomic(&path, |w| w.write_all(b"hello")).unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"hello");
        // Nothing else is left in the directory.
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }

    #[test]
    fn an_interrupted_write_leaves_no_file() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("summary.json");
        let e = write_atomic(&target, |w| {
            w.write_all(&[b'x'; 100_000])?;
            Err(std::io::Error::other("disk full"))
        })
        .unwrap_err();
        assert!(
            e.to_string().contains("summary.json") && e.to_string().contains("disk full"),
            "{e}"
        );
        // Neither the target nor a temporary file is left.
        assert!(!target.exists());
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);

        // A file already there stays whole when its replacement fails.
        std::fs::write(&target, "old").unwrap();
        let _ = write_atomic(&target, |w| {
            w.write_all(b"new, but only half")?;
            Err(std::io::Error::other("stopped"))
        });
        assert_eq!(std::fs::read_to_string(&target).unwrap(), "old");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }
}
