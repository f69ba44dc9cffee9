//! Where a surface came from.

use std::path::PathBuf;

use crate::{MovingAverage, PatirFilter, Sinusoid};

/// The kind of a surface, with the parameters and seed that rebuild it.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Provenance {
    /// [`Surface::flat`](crate::Surface::flat).
    Flat,
    /// Heights supplied by the user ([`Surface::from_heights`](crate::Surface::from_heights)).
    User,
    /// Read from a NumPy file ([`Surface::read_npy`](crate::Surface::read_npy)).
    Npy {
        /// The file read.
        path: PathBuf,
    },
    /// A sinusoid sampled at the nodes ([`Surface::sinusoidal`](crate::Surface::sinusoidal)).
    Sinusoidal(Sinusoid),
    /// A random surface from the FFT moving-average filter.
    MovingAverage {
        /// The generator's parameters.
        params: MovingAverage,
        /// The seed of the ChaCha8 stream.
        seed: u64,
    },
    /// A random surface from Patir's one-sided filter.
    Patir {
        /// The generator's parameters.
        params: PatirFilter,
        /// The seed of the ChaCha8 stream.
        seed: u64,
    },
}
