//! NumPy `.npy` files of the heights: little-endian f64, shape (ny, nx), C
//! order, the format SurfaceTopography and Tamaas read.

use std::fs;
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

    /// Reads a `.npy` file of f64 heights s \[m\] with shape `(ny, nx)` (C or
    /// Fortran order, either byte order), with spacings Δx, Δy \[m\].
    ///
    /// # Errors
    /// [`SurfaceError::Io`] if the file cannot be read, [`SurfaceError::Npy`]
    /// if it is not a 2-D f64 array, and the errors of
    /// [`from_heights`](Self::from_heights) (spacings, NaN heights).
    pub fn read_npy(path: &Path, dx: f64, dy: f64) -> Result<Surface, SurfaceError> {
        let bytes = fs::read(path).map_err(|source| SurfaceError::Io {
            path: path.to_owned(),
            source,
        })?;
        let bad = |reason: String| SurfaceError::Npy {
            path: path.to_owned(),
            reason,
        };
        if bytes.len() < 10 || &bytes[..6] != MAGIC {
            return Err(bad("no npy magic string".to_owned()));
        }
        let (header_len, start) = match bytes[6] {
            1 => (usize::from(u16::from_le_bytes([bytes[8], bytes[9]])), 10),
            2 | 3 if bytes.len() >= 12 => (
                u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]) as usize,
                12,
            ),
            v => return Err(bad(format!("format version {v} is not 1, 2 or 3"))),
        };
        let header = bytes
            .get(start..start + header_len)
            .and_then(|h| std::str::from_utf8(h).ok())
            .ok_or_else(|| bad("truncated or non-text header".to_owned()))?;
        let descr = value_of(header, "descr").ok_or_else(|| bad("no 'descr'".to_owned()))?;
        let big_endian = match descr.trim_matches(|c| c == '\'' || c == '"') {
            "<f8" => false,
            ">f8" => true,
            other => return Err(bad(format!("dtype {other} is not '<f8' or '>f8'"))),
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
            .map_err(|_| bad(format!("shape {shape} is not a tuple of integers")))?;
        let [ny, nx] = dims[..] else {
            return Err(bad(format!("shape {shape} is not 2-D (ny, nx)")));
        };
        let data = &bytes[start + header_len..];
        if Some(data.len()) != nx.checked_mul(ny).and_then(|n| n.checked_mul(8)) {
            return Err(bad(format!(
                "{} data bytes for shape ({ny}, {nx}): expected {}",
                data.len(),
                nx.saturating_mul(ny).saturating_mul(8)
            )));
        }
        let values = data.chunks_exact(8).map(|c| {
            let c: [u8; 8] = [c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]];
            if big_endian {
                f64::from_be_bytes(c)
            } else {
                f64::from_le_bytes(c)
            }
        });
        let heights = if fortran {
            // Column-major: element (j, i) at i * ny + j.
            let columns: Vec<f64> = values.collect();
            (0..ny * nx)
                .map(|k| columns[(k % nx) * ny + k / nx])
                .collect()
        } else {
            values.collect()
        };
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
