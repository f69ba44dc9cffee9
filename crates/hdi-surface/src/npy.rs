//! NumPy `.npy` files of the heights: little-endian f64, shape (ny, nx), C
//! order, the format SurfaceTopography and Tamaas read.

use std::fs;
use std::io::{Read, Seek, SeekFrom};
use std::path::Path;

use crate::{Provenance, Surface, SurfaceError};

const MAGIC: &[u8] = b"\x93NUMPY";

impl Surface {
    /// Writes the heights s \[m\] as a version 1.0 `.npy` file: dtype `<f8`,
    /// shape `(ny, nx)`, C order (row j is Y = j Δy). The spacing is not
    /// stored: the format has no place for it.
    ///
    /// # Errors
    /// [`SurfaceError::Io`] if the file cannot be written.
    pub fn write_npy(&self, path: &Path) -> Result<(), SurfaceError> {
        let mut header = format!(
            "{{'descr': '<f8', 'fortran_order': False, 'shape': ({}, {}), }}",
            self.ny(),
            self.nx()
        );
        // Pad with spaces and a newline so that the data starts on a 64-byte
        // boundary (NumPy's format spec, version 1.0).
        let unpadded = MAGIC.len() + 2 + 2 + header.len() + 1;
        header.extend(std::iter::repeat_n(' ', (64 - unpadded % 64) % 64));
        header.push('\n');
        let mut bytes = Vec::with_capacity(10 + header.len() + 8 * self.heights().len());
        bytes.extend_from_slice(MAGIC);
        bytes.extend_from_slice(&[1, 0]);
        // The header is < 200 bytes: it fits the version-1.0 u16 length.
        bytes.extend_from_slice(&(header.len() as u16).to_le_bytes());
        bytes.extend_from_slice(header.as_bytes());
        for h in self.heights() {
            bytes.extend_from_slice(&h.to_le_bytes());
        }
        fs::write(path, bytes).map_err(|source| SurfaceError::Io {
            path: path.to_owned(),
            source,
        })
    }

    /// The shape (n_x, n_y) of the `.npy` height grid at `path`, from its header
    /// alone (the data is not read): what [`read_npy`](Self::read_npy) would build,
    /// to be weighed before it is read.
    ///
    /// # Errors
    /// As [`read_npy`](Self::read_npy), for the header and the file's length.
    pub fn npy_shape(path: &Path) -> Result<(usize, usize), SurfaceError> {
        let header = NpyHeader::read(path)?;
        Ok((header.nx, header.ny))
    }

    /// Reads a `.npy` file of f64 heights s \[m\] with shape `(ny, nx)` (C or
    /// Fortran order, either byte order), with spacings Δx, Δy \[m\]. The grid has
    /// at least 4 nodes along each axis (the 4 × 4 stencil of the bicubic
    /// interpolant, which a smaller periodic grid would wrap onto itself). The header
    /// and the file's length are checked before the data is read, and the data's
    /// memory is reserved, not assumed.
    ///
    /// # Errors
    /// [`SurfaceError::Io`] if the file cannot be read, [`SurfaceError::Npy`]
    /// if it is not a 2-D f64 array of at least 4 × 4 nodes whose data fills the
    /// file (or its memory cannot be reserved), and the errors of
    /// [`from_heights`](Self::from_heights) (spacings, NaN heights).
    pub fn read_npy(path: &Path, dx: f64, dy: f64) -> Result<Surface, SurfaceError> {
        let header = NpyHeader::read(path)?;
        let (nx, ny) = (header.nx, header.ny);
        let n = nx * ny; // checked by NpyHeader::read
        let io = |source| SurfaceError::Io {
            path: path.to_owned(),
            source,
        };
        let mut file = fs::File::open(path).map_err(io)?;
        file.seek(SeekFrom::Start(header.data_start)).map_err(io)?;
        let mut bytes = Vec::new();
        bytes
            .try_reserve_exact(8 * n)
            .map_err(|e| header.bad(format!("cannot reserve {} bytes for its data: {e}", 8 * n)))?;
        file.take(8 * n as u64)
            .read_to_end(&mut bytes)
            .map_err(io)?;
        if bytes.len() != 8 * n {
            return Err(header.bad(format!(
                "{} data bytes for shape ({ny}, {nx}): expected {}",
                bytes.len(),
                8 * n
            )));
        }
        let mut heights = Vec::new();
        heights
            .try_reserve_exact(n)
            .map_err(|e| header.bad(format!("cannot reserve memory for {n} heights: {e}")))?;
        let big_endian = header.big_endian;
        heights.extend(bytes.chunks_exact(8).map(|c| {
            let c: [u8; 8] = [c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]];
            if big_endian {
                f64::from_be_bytes(c)
            } else {
                f64::from_le_bytes(c)
            }
        }));
        drop(bytes);
        if header.fortran {
            // Column-major: element (j, i) at i * ny + j.
            let columns = heights;
            heights = (0..n).map(|k| columns[(k % nx) * ny + k / nx]).collect();
        }
        Surface::with_provenance(
            nx,
            ny,
            dx,
            dy,
            heights,
            Provenance::Npy {
                path: path.to_owned(),
            },
        )
    }
}

/// The fewest nodes of a `.npy` grid along each axis.
pub const MIN_NPY_NODES: usize = 4;

/// What the header of a `.npy` height grid says, checked against the file's length.
struct NpyHeader<'p> {
    path: &'p Path,
    nx: usize,
    ny: usize,
    big_endian: bool,
    fortran: bool,
    /// Byte offset of the data.
    data_start: u64,
}

impl<'p> NpyHeader<'p> {
    fn bad(&self, reason: String) -> SurfaceError {
        SurfaceError::Npy {
            path: self.path.to_owned(),
            reason,
        }
    }

    /// Reads and checks the header of `path`: magic, version, dtype, order, a 2-D
    /// shape of at least 4 × 4 nodes, and a file exactly as long as header and data.
    fn read(path: &'p Path) -> Result<NpyHeader<'p>, SurfaceError> {
        let io = |source| SurfaceError::Io {
            path: path.to_owned(),
            source,
        };
        let bad = |reason: String| SurfaceError::Npy {
            path: path.to_owned(),
            reason,
        };
        let mut file = fs::File::open(path).map_err(io)?;
        let meta = file.metadata().map_err(io)?;
        if !meta.is_file() {
            return Err(bad("not a regular file".to_owned()));
        }
        let len = meta.len();
        let mut lead = [0u8; 12];
        let got = read_up_to(&mut file, &mut lead).map_err(io)?;
        if got < 10 || &lead[..6] != MAGIC {
            return Err(bad("no npy magic string".to_owned()));
        }
        let (header_len, start) = match lead[6] {
            1 => (u64::from(u16::from_le_bytes([lead[8], lead[9]])), 10u64),
            2 | 3 if got >= 12 => (
                u64::from(u32::from_le_bytes([lead[8], lead[9], lead[10], lead[11]])),
                12,
            ),
            v => return Err(bad(format!("format version {v} is not 1, 2 or 3"))),
        };
        if start + header_len > len {
            return Err(bad(format!(
                "a header of {header_len} bytes in a file of {len}: truncated"
            )));
        }
        // A header is a short dict; a longer one is not a height grid's.
        if header_len > 65_536 {
            return Err(bad(format!(
                "a header of {header_len} bytes: expected at most 65536"
            )));
        }
        let mut text = vec![0u8; header_len as usize];
        file.seek(SeekFrom::Start(start)).map_err(io)?;
        file.read_exact(&mut text).map_err(io)?;
        let header =
            std::str::from_utf8(&text).map_err(|_| bad("the header is not text".to_owned()))?;
        let descr = value_of(header, "descr").ok_or_else(|| bad("no 'descr'".to_owned()))?;
        let big_endian = match descr.trim_matches(|c| c == '\'' || c == '"') {
            "<f8" => false,
            ">f8" => true,
            other => {
                return Err(bad(format!("dtype {} is not '<f8' or '>f8'", short(other))));
            }
        };
        let fortran = match value_of(header, "fortran_order") {
            Some("False") => false,
            Some("True") => true,
            _ => return Err(bad("no 'fortran_order'".to_owned())),
        };
        let shape = value_of(header, "shape").ok_or_else(|| bad("no 'shape'".to_owned()))?;
        let dims: Vec<usize> = shape
            .trim_matches(|c| c == '(' || c == ')')
            .split(',')
            .map(str::trim)
            .filter(|s| !s.is_empty())
            .map(str::parse)
            .collect::<Result<_, _>>()
            .map_err(|_| bad(format!("shape {} is not a tuple of integers", short(shape))))?;
        let [ny, nx] = dims[..] else {
            return Err(bad(format!("shape {} is not 2-D (ny, nx)", short(shape))));
        };
        if nx < MIN_NPY_NODES || ny < MIN_NPY_NODES {
            return Err(bad(format!(
                "shape ({ny}, {nx}): a height grid needs at least 4 nodes along each axis \
                 (the 4 x 4 stencil of the bicubic interpolant)"
            )));
        }
        let data = len - start - header_len;
        let expected = (nx as u128) * (ny as u128) * 8;
        if u128::from(data) != expected {
            return Err(bad(format!(
                "{data} data bytes for shape ({ny}, {nx}): expected {expected}"
            )));
        }
        Ok(NpyHeader {
            path,
            nx,
            ny,
            big_endian,
            fortran,
            data_start: start + header_len,
        })
    }
}

/// Reads into `buf` until it is full or the file ends; the bytes read.
fn read_up_to(file: &mut fs::File, buf: &mut [u8]) -> std::io::Result<usize> {
    let mut got = 0;
    while got < buf.len() {
        match file.read(&mut buf[got..])? {
            0 => break,
            k => got += k,
        }
    }
    Ok(got)
}

/// A header value as an error message quotes it: at most 40 characters.
fn short(s: &str) -> String {
    if s.chars().count() <= 40 {
        s.escape_default().to_string()
    } else {
        let head: String = s.chars().take(30).collect();
        format!(
            "{}… ({} characters)",
            head.escape_default(),
            s.chars().count()
        )
    }
}

/// The text of `'key': value` in a NumPy header dict, value up to the next
/// top-level comma or closing brace.
fn value_of<'h>(header: &'h str, key: &str) -> Option<&'h str> {
    let quoted = [format!("'{key}'"), format!("\"{key}\"")];
    let at = quoted
        .iter()
        .find_map(|q| header.find(q.as_str()).map(|i| i + q.len()))?;
    let rest = header[at..].trim_start().strip_prefix(':')?.trim_start();
    let end = if rest.starts_with('(') {
        rest.find(')')? + 1
    } else {
        rest.find([',', '}'])?
    };
    Some(rest[..end].trim())
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    reason = "exact equalities are the point of these tests"
)]
mod tests {
    use super::value_of;

    #[test]
    fn header_values_are_found() {
        let h = "{'descr': '<f8', 'fortran_order': False, 'shape': (3, 4), }";
        assert_eq!(value_of(h, "descr"), Some("'<f8'"));
        assert_eq!(value_of(h, "fortran_order"), Some("False"));
        assert_eq!(value_of(h, "shape"), Some("(3, 4)"));
        assert_eq!(value_of(h, "missing"), None);
    }
}
