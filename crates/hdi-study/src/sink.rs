//! Where a study's finished runs go: a [`Sink`]. [`StudyDir`] is a folder
//! (`study.json`, `runs.csv` appended run by run, a lock); [`MemorySink`] a vector.

use std::fs::{File, OpenOptions};
use std::io::{Read as _, Seek as _, Write as _};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::manifest::{Manifest, STUDY_JSON, read_manifest, write_manifest};
use crate::record::{RUNS_CSV, dedup, read_runs_tolerant, to_cells, to_csv_bytes};
use crate::{RunRecord, StudyError};

/// Where finished runs go.
///
/// The executor ([`Study::run`](crate::Study::run)) calls [`begin`](Sink::begin) once,
/// then [`push`](Sink::push) for every run as it finishes (from the worker threads, one
/// at a time), then [`finish`](Sink::finish) with every record of the shard.
pub trait Sink: Send {
    /// Starts the study described by `manifest`. Returns the records the sink already
    /// holds for it (a resumed study: they are not run again), each checked against the
    /// manifest; with `retry_failed`, failed records are dropped from the sink and not
    /// returned, so that they run again.
    ///
    /// # Errors
    /// [`StudyError::Mismatch`] when the sink holds another study (other parameters,
    /// another design, other responses), and the sink's own I/O errors.
    fn begin(
        &mut self,
        manifest: &Manifest,
        retry_failed: bool,
    ) -> Result<Vec<RunRecord>, StudyError>;

    /// One finished run.
    ///
    /// # Errors
    /// The sink's I/O errors (the study stops).
    fn push(&mut self, record: &RunRecord) -> Result<(), StudyError>;

    /// Every run of this call is done: `records` are all the sink's records of the
    /// shard, sorted by index.
    ///
    /// # Errors
    /// The sink's I/O errors.
    fn finish(&mut self, records: &[RunRecord]) -> Result<(), StudyError> {
        let _ = records;
        Ok(())
    }
}

/// Checks that every record is a run of `manifest`, with its seed and fingerprint.
fn check_records(
    path: &Path,
    records: &[RunRecord],
    manifest: &Manifest,
) -> Result<(), StudyError> {
    for r in records {
        let conflict = |message: String| StudyError::Conflict {
            path: path.to_path_buf(),
            index: r.index,
            message,
        };
        let Some(run) = manifest.run(r.index) else {
            return Err(conflict(format!(
                "the design has no run {} (it has {})",
                r.index,
                manifest.runs.len()
            )));
        };
        if run.seed != r.seed || run.fingerprint != r.fingerprint {
            return Err(conflict(format!(
                "seed {} and fingerprint {} in the file, {} and {} in the design: \
                 the row was made with other parameters",
                r.seed, r.fingerprint, run.seed, run.fingerprint
            )));
        }
    }
    Ok(())
}

/// Finished runs kept in memory: a study driven from code that needs no files.
#[derive(Debug, Default, Clone)]
pub struct MemorySink {
    /// The records, in the order they finished (sorted by index after
    /// [`Sink::finish`]).
    pub records: Vec<RunRecord>,
    manifest: Option<Manifest>,
}

impl Sink for MemorySink {
    fn begin(
        &mut self,
        manifest: &Manifest,
        retry_failed: bool,
    ) -> Result<Vec<RunRecord>, StudyError> {
        if let Some(held) = &self.manifest
            && let Some(d) = held.differences(manifest)
        {
            return Err(StudyError::Mismatch {
                path: PathBuf::from("(memory)"),
                differences: d,
            });
        }
        check_records(Path::new("(memory)"), &self.records, manifest)?;
        if retry_failed {
            self.records.retain(|r| r.result.is_ok());
        }
        self.manifest = Some(manifest.clone());
        Ok(self.records.clone())
    }

    fn push(&mut self, record: &RunRecord) -> Result<(), StudyError> {
        self.records.push(record.clone());
        Ok(())
    }

    fn finish(&mut self, _records: &[RunRecord]) -> Result<(), StudyError> {
        self.records.sort_by_key(|r| r.index);
        Ok(())
    }
}

/// The name of the lock file of a study folder.
pub const LOCK_FILE: &str = ".hdi-study.lock";

/// An exclusive lock on a study folder, held while the value lives: a second study
/// (or merge) into the same folder is refused with the holder's pid.
///
/// The lock is `flock`-style advisory locking (`File::try_lock`) of `.hdi-study.lock`,
/// which holds the holder's pid for the message; the operating system releases it when
/// the process ends, however it ends. A lock file rather than the directory itself,
/// because network file systems lock only files opened for writing. The holder removes
/// the file when it lets go (a folder with no study running has none), and a new holder
/// checks, once locked, that the file it locked is still the one at the path (the
/// usual protocol of lock files that are removed), so two processes never both hold it.
#[derive(Debug)]
pub struct FolderLock {
    file: File,
    path: PathBuf,
}

impl FolderLock {
    /// Locks `dir` (created if missing).
    ///
    /// # Errors
    /// [`StudyError::Locked`] naming the pid that holds it, [`StudyError::Io`] when the
    /// folder or the lock file cannot be made.
    pub fn acquire(dir: &Path) -> Result<FolderLock, StudyError> {
        std::fs::create_dir_all(dir).map_err(|e| StudyError::io(dir, e))?;
        let path = dir.join(LOCK_FILE);
        loop {
            let mut file = OpenOptions::new()
                .read(true)
                .write(true)
                .create(true)
                .truncate(false)
                .open(&path)
                .map_err(|e| StudyError::io(&path, e))?;
            match file.try_lock() {
                Ok(()) => {}
                Err(std::fs::TryLockError::WouldBlock) => {
                    let mut holder = String::new();
                    let _ = file.read_to_string(&mut holder);
                    return Err(StudyError::Locked {
                        path: dir.to_path_buf(),
                        holder: holder.trim().to_owned(),
                    });
                }
                Err(std::fs::TryLockError::Error(e)) => return Err(StudyError::io(&path, e)),
            }
            if !same_file(&file, &path) {
                // The holder we waited on removed it meanwhile: lock the new one.
                continue;
            }
            let write_pid = |f: &mut File| -> std::io::Result<()> {
                f.set_len(0)?;
                f.rewind()?;
                writeln!(f, "{}", std::process::id())?;
                f.sync_all()
            };
            write_pid(&mut file).map_err(|e| StudyError::io(&path, e))?;
            return Ok(FolderLock { file, path });
        }
    }
}

impl Drop for FolderLock {
    fn drop(&mut self) {
        // Removed while still locked; the lock goes with the file handle.
        let _ = std::fs::remove_file(&self.path);
        let _ = self.file.unlock();
    }
}

/// Whether the open `file` is the file now at `path`.
#[cfg(unix)]
fn same_file(file: &File, path: &Path) -> bool {
    use std::os::unix::fs::MetadataExt as _;
    match (file.metadata(), std::fs::metadata(path)) {
        (Ok(a), Ok(b)) => a.dev() == b.dev() && a.ino() == b.ino(),
        _ => false,
    }
}

/// Whether the open `file` is the file now at `path` (without inode numbers: that the
/// path still exists).
#[cfg(not(unix))]
fn same_file(_file: &File, path: &Path) -> bool {
    path.exists()
}

/// A study folder: `study.json` (the [`Manifest`]), `runs.csv` (one row a finished
/// run, appended the moment it finishes, so a killed study keeps every run it
/// finished), under an exclusive [`FolderLock`].
#[derive(Debug)]
pub struct StudyDir {
    dir: PathBuf,
    _lock: FolderLock,
    responses: Arc<[String]>,
    writer: Option<csv::Writer<File>>,
}

impl StudyDir {
    /// Opens (and creates) the study folder `dir`, and locks it.
    ///
    /// # Errors
    /// As [`FolderLock::acquire`].
    pub fn open(dir: &Path) -> Result<StudyDir, StudyError> {
        let lock = FolderLock::acquire(dir)?;
        Ok(StudyDir {
            dir: dir.to_path_buf(),
            _lock: lock,
            responses: Arc::from(Vec::new()),
            writer: None,
        })
    }

    /// The folder.
    #[must_use]
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// The `runs.csv` of the folder.
    #[must_use]
    pub fn runs_csv(&self) -> PathBuf {
        self.dir.join(RUNS_CSV)
    }
}

impl Sink for StudyDir {
    fn begin(
        &mut self,
        manifest: &Manifest,
        retry_failed: bool,
    ) -> Result<Vec<RunRecord>, StudyError> {
        let mpath = self.dir.join(STUDY_JSON);
        let path = self.runs_csv();
        let existing = read_runs_tolerant(&path)?;
        if mpath.exists() {
            let held = read_manifest(&mpath)?;
            if let Some(d) = held.differences(manifest) {
                return Err(StudyError::Mismatch {
                    path: self.dir.clone(),
                    differences: d,
                });
            }
        } else if !existing.records.is_empty() {
            // Rows without a manifest: a folder from before study.json, or a manifest
            // removed by hand. The rows' fingerprints still tell.
            check_records(&path, &existing.records, manifest)?;
        }
        if !existing.records.is_empty() && existing.responses != manifest.responses {
            return Err(StudyError::Mismatch {
                path: path.clone(),
                differences: format!(
                    "responses [{}] there, [{}] here",
                    existing.responses.join(", "),
                    manifest.responses.join(", ")
                ),
            });
        }
        check_records(&path, &existing.records, manifest)?;
        let mut done = dedup(existing.records.into_iter().map(|r| (path.clone(), r)))?;
        let before = done.len();
        if retry_failed {
            done.retain(|r| r.result.is_ok());
        }
        self.responses = Arc::from(manifest.responses.clone());
        write_manifest(&mpath, manifest)?;
        if existing.needs_rewrite || done.len() != before {
            // Drop a torn last line or the failed rows (or start the file) before
            // appending to it.
            crate::atomic::write_atomic(&path, &to_csv_bytes(&done, &self.responses, &path)?)?;
        }
        let file = OpenOptions::new()
            .append(true)
            .open(&path)
            .map_err(|e| StudyError::io(&path, e))?;
        self.writer = Some(csv::Writer::from_writer(file));
        Ok(done)
    }

    fn push(&mut self, record: &RunRecord) -> Result<(), StudyError> {
        let path = self.runs_csv();
        let w = self
            .writer
            .as_mut()
            .ok_or_else(|| StudyError::io(&path, std::io::Error::other("study not begun")))?;
        w.write_record(to_cells(record, &self.responses))
            .map_err(|e| StudyError::io(&path, std::io::Error::other(e)))?;
        w.flush().map_err(|e| StudyError::io(&path, e))
    }

    fn finish(&mut self, records: &[RunRecord]) -> Result<(), StudyError> {
        self.writer = None;
        let path = self.runs_csv();
        // Sorted by index, and every record of the folder (other shards' rows a merge
        // put there included).
        let (_, all) = crate::record::read_runs(&path)?;
        let mut merged = dedup(
            all.into_iter()
                .chain(records.iter().cloned())
                .map(|r| (path.clone(), r)),
        )?;
        merged.sort_by_key(|r| r.index);
        crate::atomic::write_atomic(&path, &to_csv_bytes(&merged, &self.responses, &path)?)
    }
}
