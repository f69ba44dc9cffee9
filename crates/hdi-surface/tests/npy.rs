//! `.npy` output and input round-trip, and the header numpy expects.

use hdi_surface::{MovingAverage, Provenance, Surface, SurfaceError};

#[test]
fn npy_round_trips_bit_for_bit() {
    let s = MovingAverage {
        nx: 96,
        ny: 80,
        ..MovingAverage::default()
    }
    .generate(4)
    .unwrap();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("disk.npy");
    s.write_npy(&path).unwrap();
    let bytes = std::fs::read(&path).unwrap();
    // Magic, version 1.0, header padded so the data start on 64 bytes.
    assert_eq!(&bytes[..8], b"\x93NUMPY\x01\x00");
    let header_len = usize::from(u16::from_le_bytes([bytes[8], bytes[9]]));
    assert_eq!((10 + header_len) % 64, 0);
    let header = std::str::from_utf8(&bytes[10..10 + header_len]).unwrap();
    assert!(header.contains("'shape': (80, 96)"), "{header}");
    assert!(header.contains("'descr': '<f8'") && header.ends_with('\n'));
    assert_eq!(bytes.len(), 10 + header_len + 8 * 96 * 80);

    let back = Surface::read_npy(&path, s.dx(), s.dy()).unwrap();
    assert_eq!((back.nx(), back.ny()), (96, 80));
    assert!(
        back.heights()
            .iter()
            .zip(s.heights())
            .all(|(a, b)| a.to_bits() == b.to_bits())
    );
    assert_eq!(back.provenance(), &Provenance::Npy { path: path.clone() });
}

/// The bytes of a version-1.0 `.npy` file with `header` (a dict) and `data`.
fn npy(header: &str, data: &[u8]) -> Vec<u8> {
    let padded = format!("{header:<117}\n");
    let mut bytes = b"\x93NUMPY\x01\x00".to_vec();
    bytes.extend_from_slice(&(padded.len() as u16).to_le_bytes());
    bytes.extend_from_slice(padded.as_bytes());
    bytes.extend_from_slice(data);
    bytes
}

#[test]
fn fortran_order_and_big_endian_are_read() {
    // A 4 × 5 array (ny = 4, nx = 5), value 10 j + i at row j, column i, written by hand
    // in Fortran order (column after column), big-endian.
    let header = "{'descr': '>f8', 'fortran_order': True, 'shape': (4, 5), }";
    let mut data = Vec::new();
    for i in 0..5 {
        for j in 0..4 {
            data.extend_from_slice(&f64::from(10 * j + i).to_be_bytes());
        }
    }
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("f.npy");
    std::fs::write(&path, npy(header, &data)).unwrap();
    assert_eq!(Surface::npy_shape(&path).unwrap(), (5, 4));
    let s = Surface::read_npy(&path, 1e-6, 1e-6).unwrap();
    let want: Vec<f64> = (0..4)
        .flat_map(|j| (0..5).map(move |i| f64::from(10 * j + i)))
        .collect();
    assert_eq!(s.heights(), want.as_slice());
}

#[test]
fn grids_under_4_by_4_are_refused_as_the_stencil_needs() {
    // The bicubic interpolant reads 4 × 4 nodes; a periodic grid with fewer along an
    // axis would wrap the stencil onto itself.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("small.npy");
    for (ny, nx, ok) in [
        (1, 1, false),
        (2, 2, false),
        (3, 4, false),
        (4, 3, false),
        (4, 4, true),
    ] {
        let header = format!("{{'descr': '<f8', 'fortran_order': False, 'shape': ({ny}, {nx}), }}");
        std::fs::write(&path, npy(&header, &vec![0u8; 8 * nx * ny])).unwrap();
        match Surface::read_npy(&path, 1e-6, 1e-6) {
            Ok(s) => assert!(ok && (s.nx(), s.ny()) == (nx, ny)),
            Err(SurfaceError::Npy { reason, .. }) => {
                assert!(!ok && reason.contains("at least 4 nodes"), "{reason}");
            }
            Err(e) => panic!("{e}"),
        }
    }
}

#[test]
fn a_header_that_promises_more_data_than_the_file_holds_is_refused_before_reading() {
    // (1e9, 1e9) nodes would be 8e18 bytes: refused from the file's length, with no
    // attempt to reserve them.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("huge.npy");
    let header = "{'descr': '<f8', 'fortran_order': False, 'shape': (1000000000, 1000000000), }";
    std::fs::write(&path, npy(header, &[0u8; 64])).unwrap();
    match Surface::npy_shape(&path) {
        Err(SurfaceError::Npy { reason, .. }) => {
            assert!(reason.contains("64 data bytes"), "{reason}");
        }
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        Surface::read_npy(&path, 1e-6, 1e-6),
        Err(SurfaceError::Npy { .. })
    ));
}

#[test]
fn other_files_are_refused_with_a_reason() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.npy");
    std::fs::write(&path, b"not numpy").unwrap();
    assert!(matches!(
        Surface::read_npy(&path, 1e-6, 1e-6),
        Err(SurfaceError::Npy { .. })
    ));
    let missing = dir.path().join("missing.npy");
    assert!(matches!(
        Surface::read_npy(&missing, 1e-6, 1e-6),
        Err(SurfaceError::Io { .. })
    ));
    // A 1-D array is not a height grid.
    let header = format!(
        "{:<117}\n",
        "{'descr': '<f8', 'fortran_order': False, 'shape': (3,), }"
    );
    let mut bytes = b"\x93NUMPY\x01\x00".to_vec();
    bytes.extend_from_slice(&(header.len() as u16).to_le_bytes());
    bytes.extend_from_slice(header.as_bytes());
    bytes.extend_from_slice(&[0u8; 24]);
    std::fs::write(&path, bytes).unwrap();
    match Surface::read_npy(&path, 1e-6, 1e-6) {
        Err(SurfaceError::Npy { reason, .. }) => assert!(reason.contains("2-D"), "{reason}"),
        other => panic!("{other:?}"),
    }
}
