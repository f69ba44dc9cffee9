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

#[test]
fn fortran_order_and_big_endian_are_read() {
    // A 2 × 3 array (ny = 2, nx = 3) written by hand in Fortran order, big-endian.
    let values = [[1.0f64, 2.0, 3.0], [4.0, 5.0, 6.0]];
    let header = "{'descr': '>f8', 'fortran_order': True, 'shape': (2, 3), }";
    let mut bytes = b"\x93NUMPY\x01\x00".to_vec();
    let padded = format!("{header:<117}\n");
    bytes.extend_from_slice(&(padded.len() as u16).to_le_bytes());
    bytes.extend_from_slice(padded.as_bytes());
    for i in 0..3 {
        for row in &values {
            bytes.extend_from_slice(&row[i].to_be_bytes());
        }
    }
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("f.npy");
    std::fs::write(&path, bytes).unwrap();
    let s = Surface::read_npy(&path, 1e-6, 1e-6).unwrap();
    assert_eq!(s.heights(), &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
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
