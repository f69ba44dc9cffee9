//! Output files as a set: they appear in the output directory together or not at all.
//! The command line writes every output through it (a run's files, a surface, a
//! study's regression and plots), and so does a library user who wants the same
//! guarantee.
//!
//! An [`OutputSet`] stages its files in a fresh hidden folder, `.hdi-<pid>-<n>.stage`:
//! inside the output directory if it exists, else in its nearest existing ancestor, so
//! that nothing, not even an empty folder, appears under the output's name before the
//! set is complete. [`OutputSet::commit`] then moves the set in: the staging folder
//! becomes the output directory when that did not exist (one rename), or each file is
//! renamed over its name in it, in the order staged, after all are written and synced.
//! An error, or a set dropped without a commit, removes the staging folder; a process
//! killed midway leaves only the staging folder, which the next command writing there
//! removes, with any other stale temporary of an earlier crash (`.hdi-*` entries whose
//! process is gone, and the `.hdi-*.part` files of earlier versions).

use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU32, Ordering};

use hdi_slider::cut;

/// An output directory that cannot be written, or a file of a set that cannot be.
/// These two are all an output set can fail with (the enum is exhaustive on purpose:
/// a caller maps each to its own errors).
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// The output directory cannot be created or written.
    #[error("cannot write to output directory {}: {source}", cut(&path.display().to_string()))]
    OutDir {
        /// The directory.
        path: PathBuf,
        /// Why.
        #[source]
        source: io::Error,
    },
    /// An output file cannot be written.
    #[error("cannot write {}: {source}", cut(&path.display().to_string()))]
    Write {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: io::Error,
    },
}

/// Files staged for one output directory, moved in together by [`OutputSet::commit`].
///
/// ```
/// use std::io::Write;
/// use hdi_study::{OutputError, OutputSet};
/// let root = tempfile::tempdir().unwrap();
/// let out = root.path().join("run");
/// let mut set = OutputSet::new(&out)?;                   // nothing at `out` yet
/// set.write("data.csv", |w| w.write_all(b"t_s\n0\n"))?;  // staged, synced
/// set.write_path("notes.txt", |p| {
///     std::fs::write(p, "a library that writes its own file")
///         .map_err(|source| OutputError::Write { path: p.to_owned(), source })
/// })?;
/// assert!(!out.exists());
/// let written = set.commit()?;                           // both appear now
/// assert_eq!(written, [out.join("data.csv"), out.join("notes.txt")]);
/// # Ok::<(), OutputError>(())
/// ```
#[derive(Debug)]
pub struct OutputSet {
    /// The output directory.
    dir: PathBuf,
    /// The staging folder.
    stage: PathBuf,
    /// True when `dir` did not exist: the staging folder becomes it.
    fresh: bool,
    /// The staged file names, in order.
    files: Vec<String>,
    /// Set once committed: the staging folder is gone or is `dir`.
    done: bool,
}

/// Prefix of every temporary entry hdi makes in an output directory or beside it.
const PREFIX: &str = ".hdi-";

/// Suffix of a staging folder.
const STAGE: &str = ".stage";

impl OutputSet {
    /// A set of outputs for the directory `dir` (created at the commit with its
    /// parents if missing). Removes the stale temporaries of earlier crashes there, and
    /// creates the staging folder, which is the check that `dir` can be written, made
    /// before any long work; nothing appears at `dir` until [`OutputSet::commit`].
    ///
    /// # Errors
    /// [`OutputError::OutDir`] if `dir` or its nearest existing ancestor is not a directory
    /// or cannot be written.
    pub fn new(dir: &Path) -> Result<OutputSet, OutputError> {
        let fail = |source| OutputError::OutDir {
            path: dir.to_owned(),
            source,
        };
        let dir = if dir.as_os_str().is_empty() {
            PathBuf::from(".")
        } else {
            dir.to_owned()
        };
        let (base, fresh) = match std::fs::metadata(&dir) {
            Ok(m) if m.is_dir() => (dir.clone(), false),
            Ok(_) => return Err(fail(io::Error::other("it exists and is not a directory"))),
            Err(e) if e.kind() == io::ErrorKind::NotFound => (existing_ancestor(&dir)?, true),
            Err(e) => return Err(fail(e)),
        };
        clean_stale(&base);
        let stage = create_stage(&base).map_err(fail)?;
        Ok(OutputSet {
            dir,
            stage,
            fresh,
            files: Vec::new(),
            done: false,
        })
    }

    /// Stages `name` (a file name, no directory) and returns where to write it now.
    fn stage_path(&mut self, name: &str) -> PathBuf {
        debug_assert!(!name.contains(['/', '\\']), "{name} is not a file name");
        self.files.retain(|f| f != name);
        self.files.push(name.to_owned());
        self.stage.join(name)
    }

    /// An error of writing `name`, naming its final path.
    fn write_error(&self, name: &str, source: io::Error) -> OutputError {
        OutputError::Write {
            path: self.dir.join(name),
            source,
        }
    }

    /// Writes the file `name` of the set through `write` (buffered, then synced), in
    /// the staging folder. Returns the path it will have after the commit.
    ///
    /// # Errors
    /// [`OutputError::Write`] naming the file's final path, with the first I/O error of
    /// `write`, of the file or of the sync.
    pub fn write<F>(&mut self, name: &str, write: F) -> Result<PathBuf, OutputError>
    where
        F: FnOnce(&mut dyn Write) -> io::Result<()>,
    {
        let path = self.stage_path(name);
        let result = (|| {
            let mut out = BufWriter::new(std::fs::File::create(&path)?);
            write(&mut out)?;
            let file = out.into_inner().map_err(io::IntoInnerError::into_error)?;
            file.sync_all()
        })();
        result.map_err(|e| self.write_error(name, e))?;
        Ok(self.dir.join(name))
    }

    /// Stages the file `name` written by `write` itself at the path it is given (for a
    /// library that writes its own files), then syncs it. Returns the path it will have
    /// after the commit.
    ///
    /// # Errors
    /// The error of `write`, or [`OutputError::Write`] (as an `E`) if the file cannot be
    /// synced.
    pub fn write_path<F, E>(&mut self, name: &str, write: F) -> Result<PathBuf, E>
    where
        F: FnOnce(&Path) -> Result<(), E>,
        E: From<OutputError>,
    {
        let path = self.stage_path(name);
        write(&path)?;
        std::fs::File::open(&path)
            .and_then(|f| f.sync_all())
            .map_err(|e| E::from(self.write_error(name, e)))?;
        Ok(self.dir.join(name))
    }

    /// Moves every staged file into the output directory, in the order staged (a file
    /// staged again keeps its last place), and returns their paths there.
    ///
    /// # Errors
    /// [`OutputError::OutDir`] if the directory cannot be made, [`OutputError::Write`] if a
    /// file cannot be moved in (the files not yet moved are removed with the staging
    /// folder).
    pub fn commit(mut self) -> Result<Vec<PathBuf>, OutputError> {
        let paths: Vec<PathBuf> = self.files.iter().map(|f| self.dir.join(f)).collect();
        // The staging folder's entries reach the disk before they are moved.
        sync_dir(&self.stage);
        if self.fresh {
            if let Some(parent) = self.dir.parent().filter(|p| !p.as_os_str().is_empty()) {
                std::fs::create_dir_all(parent).map_err(|source| OutputError::OutDir {
                    path: self.dir.clone(),
                    source,
                })?;
            }
            match std::fs::rename(&self.stage, &self.dir) {
                Ok(()) => {
                    self.done = true;
                    if let Some(parent) = self.dir.parent() {
                        sync_dir(parent);
                    }
                    return Ok(paths);
                }
                // Someone made the directory meanwhile: move the files into it.
                Err(_) if self.dir.is_dir() => {}
                Err(source) => {
                    return Err(OutputError::OutDir {
                        path: self.dir.clone(),
                        source,
                    });
                }
            }
        }
        for name in &self.files {
            std::fs::rename(self.stage.join(name), self.dir.join(name))
                .map_err(|e| self.write_error(name, e))?;
        }
        let _ = std::fs::remove_dir(&self.stage);
        self.done = true;
        sync_dir(&self.dir);
        Ok(paths)
    }
}

impl Drop for OutputSet {
    fn drop(&mut self) {
        if !self.done {
            let _ = std::fs::remove_dir_all(&self.stage);
        }
    }
}

/// The nearest ancestor of `dir` that exists, which must be a directory.
fn existing_ancestor(dir: &Path) -> Result<PathBuf, OutputError> {
    let mut at = dir.parent();
    while let Some(p) = at {
        let p = if p.as_os_str().is_empty() {
            Path::new(".")
        } else {
            p
        };
        match std::fs::metadata(p) {
            Ok(m) if m.is_dir() => return Ok(p.to_owned()),
            Ok(_) => {
                return Err(OutputError::OutDir {
                    path: dir.to_owned(),
                    source: io::Error::other(format!(
                        "{} is not a directory",
                        cut(&p.display().to_string())
                    )),
                });
            }
            Err(e) if e.kind() == io::ErrorKind::NotFound => at = p.parent(),
            Err(source) => {
                return Err(OutputError::OutDir {
                    path: dir.to_owned(),
                    source,
                });
            }
        }
    }
    Ok(PathBuf::from("."))
}

/// Creates a fresh staging folder `.hdi-<pid>-<n>.stage` in `base` (ordinary
/// permissions: it may become the output directory).
fn create_stage(base: &Path) -> io::Result<PathBuf> {
    static COUNTER: AtomicU32 = AtomicU32::new(0);
    let pid = std::process::id();
    loop {
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        let stage = base.join(format!("{PREFIX}{pid}-{n}{STAGE}"));
        match std::fs::create_dir(&stage) {
            Ok(()) => return Ok(stage),
            Err(e) if e.kind() == io::ErrorKind::AlreadyExists => {}
            Err(e) => return Err(e),
        }
    }
}

/// The process id in a temporary's name `.hdi-<pid>-…`, if it has one.
fn owner(name: &str) -> Option<u32> {
    let rest = name.strip_prefix(PREFIX)?;
    let digits: &str = rest.split('-').next()?;
    if rest.len() > digits.len() && !digits.is_empty() {
        digits.parse().ok()
    } else {
        None
    }
}

/// Whether the process `pid` still runs: on Linux by `/proc/<pid>`; elsewhere a
/// temporary is taken as live for a day after it was last modified.
fn alive(pid: u32, modified: Option<std::time::SystemTime>) -> bool {
    if pid == std::process::id() {
        return true;
    }
    if cfg!(target_os = "linux") {
        Path::new("/proc").join(pid.to_string()).exists()
    } else {
        modified
            .and_then(|m| m.elapsed().ok())
            .is_none_or(|age| age.as_secs() < 24 * 3600)
    }
}

/// Removes the temporaries of crashed runs from `dir`: `.hdi-*` entries whose process
/// is gone, and those without a process id (the `.hdi-*.part` files and `.hdi-probe*`
/// of earlier versions). Best effort: what cannot be removed stays.
pub(crate) fn clean_stale(dir: &Path) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(name) = name.to_str() else {
            continue;
        };
        if !name.starts_with(PREFIX) {
            continue;
        }
        let meta = entry.metadata().ok();
        let stale = match owner(name) {
            Some(pid) => !alive(pid, meta.as_ref().and_then(|m| m.modified().ok())),
            None => name.ends_with(".part") || name.starts_with(".hdi-probe"),
        };
        if !stale {
            continue;
        }
        let path = entry.path();
        let _ = if meta.is_some_and(|m| m.is_dir()) {
            std::fs::remove_dir_all(&path)
        } else {
            std::fs::remove_file(&path)
        };
    }
}

/// Syncs a directory's entries to disk (best effort; not every platform can).
fn sync_dir(dir: &Path) {
    if let Ok(d) = std::fs::File::open(dir) {
        let _ = d.sync_all();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn a_new_directory_appears_whole_at_the_commit() {
        let root = tempfile::tempdir().unwrap();
        let out = root.path().join("a/b/out");
        let mut set = OutputSet::new(&out).unwrap();
        set.write("one.txt", |w| w.write_all(b"1")).unwrap();
        set.write("two.txt", |w| w.write_all(b"2")).unwrap();
        // Nothing under the output's name yet, not even its parents.
        assert!(!root.path().join("a").exists());
        let paths = set.commit().unwrap();
        assert_eq!(paths, [out.join("one.txt"), out.join("two.txt")]);
        assert_eq!(names(&out), ["one.txt", "two.txt"]);
        assert_eq!(names(root.path()), ["a"]);
        assert_eq!(std::fs::read(out.join("two.txt")).unwrap(), b"2");
    }

    #[test]
    fn an_error_leaves_nothing_and_keeps_the_old_files_whole() {
        let root = tempfile::tempdir().unwrap();
        // A new directory: nothing at all is left.
        let out = root.path().join("out");
        let mut set = OutputSet::new(&out).unwrap();
        set.write("one.txt", |w| w.write_all(b"1")).unwrap();
        let e = set
            .write("two.txt", |w| {
                w.write_all(&[b'x'; 100_000])?;
                Err(io::Error::other("disk full"))
            })
            .unwrap_err();
        assert!(e.to_string().contains("two.txt") && e.to_string().contains("disk full"));
        drop(set);
        assert!(names(root.path()).is_empty());

        // An existing directory with the previous set: it stays as it was.
        std::fs::create_dir(&out).unwrap();
        std::fs::write(out.join("one.txt"), "old 1").unwrap();
        std::fs::write(out.join("two.txt"), "old 2").unwrap();
        let mut set = OutputSet::new(&out).unwrap();
        set.write("one.txt", |w| w.write_all(b"new 1")).unwrap();
        let _ = set.write("two.txt", |_| Err(io::Error::other("stopped")));
        drop(set);
        assert_eq!(names(&out), ["one.txt", "two.txt"]);
        assert_eq!(
            std::fs::read_to_string(out.join("one.txt")).unwrap(),
            "old 1"
        );

        // And a commit replaces both, leaving no temporary.
        let mut set = OutputSet::new(&out).unwrap();
        set.write("one.txt", |w| w.write_all(b"new 1")).unwrap();
        set.write_path("two.txt", |p| {
            std::fs::write(p, "new 2").map_err(|source| OutputError::Write {
                path: p.to_owned(),
                source,
            })
        })
        .unwrap();
        set.commit().unwrap();
        assert_eq!(names(&out), ["one.txt", "two.txt"]);
        assert_eq!(
            std::fs::read_to_string(out.join("two.txt")).unwrap(),
            "new 2"
        );
    }

    #[test]
    #[cfg(target_os = "linux")]
    fn stale_temporaries_are_removed_and_live_ones_kept() {
        let root = tempfile::tempdir().unwrap();
        let out = root.path();
        // A crashed run of an earlier version, and a staging folder of a process that
        // is gone (pid 0 is never a user process), and our own live one.
        std::fs::write(out.join(".hdi-AbC123.part"), "half").unwrap();
        std::fs::create_dir(out.join(".hdi-0-0.stage")).unwrap();
        std::fs::write(out.join(".hdi-0-0.stage/summary.json"), "{").unwrap();
        let live = format!(".hdi-{}-999.stage", std::process::id());
        std::fs::create_dir(out.join(&live)).unwrap();
        std::fs::write(out.join("keep.txt"), "user file").unwrap();
        clean_stale(out);
        let left = names(out);
        assert_eq!(left, [live.clone(), "keep.txt".to_owned()]);
        assert_eq!(owner(&live), Some(std::process::id()));
        assert_eq!(owner(".hdi-AbC123.part"), None);
    }

    #[test]
    fn a_file_in_the_way_is_an_output_directory_error() {
        let root = tempfile::tempdir().unwrap();
        let file = root.path().join("a-file");
        std::fs::write(&file, "x").unwrap();
        for out in [file.clone(), file.join("out")] {
            let e = OutputSet::new(&out).unwrap_err();
            assert!(matches!(e, OutputError::OutDir { .. }), "{e}");
        }
    }
}
