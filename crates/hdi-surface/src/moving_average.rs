//! Random Gaussian surfaces by the FFT moving-average filter (Patir 1978 as
//! the paper's ref. \[20\], built exact at every lag after Hu & Tonder 1992).

use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::SeedableRng;
use rand_distr::{Distribution, StandardNormal};

use std::fmt;
use std::num::NonZeroUsize;
use std::sync::{Mutex, PoisonError};

use rustfft::num_complex::Complex;

use crate::error::{count, positive};
use crate::fft2::Fft2;
use crate::surface::{heights_in, storage_len};
use crate::{Acf, Provenance, Surface, SurfaceError};

/// Smallest period in correlation lengths along each axis (model.md §4).
pub const MIN_PERIODS_IN_LAMBDA: f64 = 8.0;

/// A homogeneous Gaussian random surface of rms σ and autocorrelation
/// C(r) = σ² ρ(r/λ), λ = λ* Δx, as a moving average of independent N(0, 1)
/// numbers computed by FFT.
///
/// The filter is exact at every lag of the periodic grid: C is sampled on the
/// full symmetric lag grid (lags taken to the nearest image), its DFT S is
/// clipped at zero and square-rooted, and the surface is the inverse DFT of
/// DFT(η)·√S (model.md §4; Hu & Tonder, Int. J. Mach. Tools Manufact. 32
/// (1992) 83–90). The mean is then removed and the heights rescaled so that
/// their rms is exactly σ.
///
/// The defaults are the paper's baseline on a 4096 × 512 grid: σ = 1 nm,
/// λ* = 10, exponential ACF, Δx = Δy = 2 µm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MovingAverage {
    /// Rms of the heights σ \[m\]; finite, > 0. Default 1e-9.
    pub rms: f64,
    /// Correlation length in grid spacings λ* = λ/Δx \[-\]; finite, > 0. Default 10.
    pub lambda_star: f64,
    /// Shape of the autocorrelation. Default exponential.
    pub acf: Acf,
    /// Nodes along X; nx Δx ≥ 8 λ. Default 4096.
    pub nx: usize,
    /// Nodes along Y; ny Δy ≥ 8 λ. Default 512.
    pub ny: usize,
    /// Grid spacing along X Δx \[m\]; finite, > 0. Default 2e-6.
    pub dx: f64,
    /// Grid spacing along Y Δy \[m\]; finite, > 0. Default 2e-6.
    pub dy: f64,
}

impl Default for MovingAverage {
    fn default() -> Self {
        MovingAverage {
            rms: 1e-9,         // model.md §10
            lambda_star: 10.0, // model.md §10
            acf: Acf::Exponential,
            nx: 4096,
            ny: 512,
            dx: 2e-6, // model.md §10
            dy: 2e-6, // model.md §10
        }
    }
}

impl MovingAverage {
    /// Correlation length λ = λ* Δx \[m\].
    #[must_use]
    pub fn lambda(&self) -> f64 {
        self.lambda_star * self.dx
    }

    /// Checks every field's range and the grid's size (≥ 8 λ each way).
    ///
    /// # Errors
    /// [`SurfaceError::InvalidParameter`], [`SurfaceError::InvalidCount`] or
    /// [`SurfaceError::GridTooSmall`], naming the first bad field.
    pub fn validate(&self) -> Result<(), SurfaceError> {
        validate_random(
            self.rms,
            self.lambda_star,
            self.nx,
            self.ny,
            self.dx,
            self.dy,
        )
    }

    /// The normalised target correlation ρ at node lag (di, dj), taken to the
    /// nearest periodic image.
    fn target(&self, di: usize, dj: usize) -> f64 {
        let di = di.min(self.nx - di) as f64;
        let dj = dj.min(self.ny - dj) as f64;
        let r = (di * self.dx).hypot(dj * self.dy);
        self.acf.correlation(r, self.lambda())
    }

    /// Generates the surface of stream `seed` (ChaCha8, N(0, 1) by
    /// `rand_distr::StandardNormal`, drawn row by row): the same seed gives
    /// the same heights bit for bit on any machine.
    ///
    /// Each call plans the transforms and builds the filter afresh; to make
    /// many surfaces, keep a [`MovingAverageWorkspace`] and call
    /// [`generate_with`](Self::generate_with), which gives the same heights.
    ///
    /// # Errors
    /// As [`validate`](Self::validate).
    pub fn generate(&self, seed: u64) -> Result<Surface, SurfaceError> {
        self.generate_with(seed, &mut MovingAverageWorkspace::new())
    }

    /// Generates the surface of stream `seed` as [`generate`](Self::generate)
    /// does, bit for bit, reusing what `workspace` holds from its last use:
    /// the FFT plans and work arrays if the grid's shape is the same, and the
    /// filter too if every parameter but `rms` is the same. A study thread
    /// making many surfaces keeps one workspace and passes it each time.
    ///
    /// # Errors
    /// As [`validate`](Self::validate).
    pub fn generate_with(
        &self,
        seed: u64,
        workspace: &mut MovingAverageWorkspace,
    ) -> Result<Surface, SurfaceError> {
        self.validate()?;
        let (nx, ny) = (self.nx, self.ny);
        // The surface's own node storage, heights in the middle: generated
        // there, it is never copied.
        let mut storage = vec![0.0; storage_len(nx, ny)?];
        let heights = heights_in(&mut storage, nx, ny);
        let half_y = ny / 2 + 1;

        // η row by row into the grid as the row transforms reach it, then
        // each half-spectrum column times √S, then back (model.md §4). On
        // several threads, a filter that must be built is built beside the
        // noise, which is then drawn whole before the transforms.
        let threads = workspace.threads.get();
        let mut fill = noise(seed);
        let mut draw = || heights.chunks_exact_mut(nx).for_each(&mut fill);
        let beside: Option<&mut dyn FnMut()> = (threads > 1).then_some(&mut draw);
        let (fft, amplitude, drawn) = workspace.prepare(self, beside);
        let filter = |kx: usize, column: &mut [Complex<f64>]| {
            // √S is even in ky: bin ky and bin ny − ky share a value.
            let a = &amplitude[kx * half_y..(kx + 1) * half_y];
            let (low, high) = column.split_at_mut(half_y);
            for (x, &a) in low.iter_mut().zip(a) {
                *x *= a;
            }
            // ky ∈ [ny/2 + 1, ny) takes the value of ny − ky ∈ [1, (ny − 1)/2].
            let mirrored = &a[1..=high.len()];
            for (x, &a) in high.iter_mut().zip(mirrored.iter().rev()) {
                *x *= a;
            }
        };
        if drawn {
            fft.filter_threaded(heights, threads, |_| {}, filter);
        } else {
            fft.filter_threaded(heights, threads, fill, filter);
        }
        normalise(heights, self.rms);
        Surface::from_nodes(
            nx,
            ny,
            self.dx,
            self.dy,
            storage,
            Provenance::MovingAverage {
                params: *self,
                seed,
            },
        )
    }

    /// Whether `other` has the same filter √S: every field but `rms` equal.
    fn same_filter(&self, other: &MovingAverage) -> bool {
        let bits = |m: &MovingAverage| {
            (
                m.lambda_star.to_bits(),
                m.acf,
                m.nx,
                m.ny,
                m.dx.to_bits(),
                m.dy.to_bits(),
            )
        };
        bits(self) == bits(other)
    }

    /// The filter amplitude √S on the quadrant kx ∈ \[0, nx/2\],
    /// ky ∈ \[0, ny/2\], kx-major (`kx * (ny/2 + 1) + ky`); the rest of the
    /// spectrum follows by symmetry, √S(kx, ky) = √S(±kx, ±ky).
    ///
    /// S is the DFT of the target C on the full symmetric lag grid (model.md
    /// §4). C is even in both lags, so S is real and even: C is evaluated on
    /// one quadrant of lags only, each row's DFT is real (two rows go into one
    /// complex transform as its real and imaginary parts), and so is each
    /// column's (two columns a transform likewise). Negative S, from
    /// truncation only, is clipped to 0.
    fn amplitude(&self, fft: &mut Fft2) -> Vec<f64> {
        let (nx, ny) = (self.nx, self.ny);
        let (half_x, half_y) = (nx / 2 + 1, ny / 2 + 1);

        // Row transforms R(kx, j) = Σ_i C(i, j) e^{−2πi kx i/nx} of the lag
        // rows j ≤ ny/2, for kx ≤ nx/2: quadrant, row-major.
        let mut rows = vec![0.0; half_y * half_x];
        let mut z = vec![Complex::default(); nx];
        let mut spectrum = vec![Complex::default(); nx];
        let mut lags = [vec![0.0; half_x], vec![0.0; half_x]];
        let mut j = 0;
        while j < half_y {
            let pair = (half_y - j).min(2);
            for (p, lag) in lags.iter_mut().enumerate() {
                lag.iter_mut().enumerate().for_each(|(i, c)| {
                    *c = if p < pair { self.target(i, j + p) } else { 0.0 };
                });
            }
            for (i, z) in z.iter_mut().enumerate() {
                let mirror = i.min(nx - i);
                *z = Complex::new(lags[0][mirror], lags[1][mirror]);
            }
            fft.forward_x(&mut z, &mut spectrum);
            for (p, out) in rows[j * half_x..(j + pair) * half_x]
                .chunks_exact_mut(half_x)
                .enumerate()
            {
                for (o, z) in out.iter_mut().zip(&spectrum) {
                    *o = if p == 0 { z.re } else { z.im };
                }
            }
            j += pair;
        }

        // Column transforms of R along Y, two columns a transform, over the
        // full even column R(kx, j) = R(kx, min(j, ny − j)).
        const PAIRS: usize = 8;
        let mut amplitude = vec![0.0; half_x * half_y];
        let mut columns = vec![Complex::default(); PAIRS * ny];
        let mut transformed = vec![Complex::default(); PAIRS * ny];
        let mut k0 = 0;
        while k0 < half_x {
            let width = (half_x - k0).min(2 * PAIRS);
            let pairs = width.div_ceil(2);
            let block = &mut columns[..pairs * ny];
            for jq in 0..half_y {
                let src = &rows[jq * half_x + k0..jq * half_x + k0 + width];
                for p in 0..pairs {
                    let value =
                        Complex::new(src[2 * p], src.get(2 * p + 1).copied().unwrap_or(0.0));
                    block[p * ny + jq] = value;
                    if jq > 0 {
                        block[p * ny + ny - jq] = value;
                    }
                }
            }
            let out = &mut transformed[..pairs * ny];
            fft.forward_y(block, out);
            for (p, column) in out.chunks_exact(ny).enumerate() {
                for q in 0..2.min(width - 2 * p) {
                    let kx = k0 + 2 * p + q;
                    let out = &mut amplitude[kx * half_y..(kx + 1) * half_y];
                    for (a, s) in out.iter_mut().zip(column) {
                        let s = if q == 0 { s.re } else { s.im };
                        *a = s.max(0.0).sqrt();
                    }
                }
            }
            k0 += width;
        }
        amplitude
    }
}

/// Plans, filter and work arrays of [`MovingAverage::generate_with`], kept
/// from one surface to the next.
///
/// A fresh workspace holds nothing; each call fills it for the generator it
/// is given and keeps that: the FFT plans and buffers while the grid's shape
/// stays the same, the filter √S while every parameter but `rms` does. What
/// it holds never changes a result: a surface is the same, bit for bit,
/// whatever the workspace held before. It is `Send`, so each thread of a
/// study can own one. It holds √S on a quadrant, (nx/2 + 1)(ny/2 + 1)
/// values (4.2 MB at 4096 × 512), and a few rows and columns of work space.
///
/// It generates on one thread unless told otherwise
/// ([`with_threads`](Self::with_threads)): the transforms of a surface can be
/// shared among threads with the same result, bit for bit, on any number of
/// them.
pub struct MovingAverageWorkspace {
    fft: Option<Fft2>,
    /// The generator the filter was built for, and its √S (see
    /// `MovingAverage::amplitude`).
    filter: Option<(MovingAverage, Vec<f64>)>,
    /// Threads of each generation, the calling one included.
    threads: NonZeroUsize,
}

impl Default for MovingAverageWorkspace {
    fn default() -> Self {
        MovingAverageWorkspace {
            fft: None,
            filter: None,
            threads: NonZeroUsize::MIN,
        }
    }
}

impl MovingAverageWorkspace {
    /// An empty workspace that generates on one thread.
    #[must_use]
    pub fn new() -> MovingAverageWorkspace {
        MovingAverageWorkspace::default()
    }

    /// This workspace, generating on `threads` threads: the calling one and
    /// `threads − 1` others, started for each surface and joined before it is
    /// returned. The surface is the same, bit for bit, on any number: the row
    /// and column transforms are shared out whole, and the random stream is
    /// drawn on the calling thread in its one order while the others transform
    /// the rows already drawn. Fewer threads are used on a grid too small to
    /// share (fewer than two rows or one block of 16 columns a thread).
    ///
    /// What two threads save is measured in `docs/performance.md`. A study,
    /// whose runs already fill the cores, generates each surface on one.
    #[must_use]
    pub fn with_threads(mut self, threads: NonZeroUsize) -> MovingAverageWorkspace {
        self.threads = threads;
        self
    }

    /// The threads of each generation.
    #[must_use]
    pub fn threads(&self) -> NonZeroUsize {
        self.threads
    }

    /// The plans for `generator`'s grid and its filter, reused or rebuilt, and
    /// whether `beside` ran. When the filter must be built and `beside` is
    /// given, the filter is built on a second thread while `beside` runs on
    /// this one (a generation on several threads draws its noise so).
    fn prepare(
        &mut self,
        generator: &MovingAverage,
        beside: Option<&mut dyn FnMut()>,
    ) -> (&mut Fft2, &[f64], bool) {
        let shape = (generator.nx, generator.ny);
        if self.fft.as_ref().map(Fft2::shape) != Some(shape) {
            self.fft = None;
        }
        let fft = self.fft.get_or_insert_with(|| Fft2::new(shape.0, shape.1));
        if !self
            .filter
            .as_ref()
            .is_some_and(|(params, _)| params.same_filter(generator))
        {
            self.filter = None;
        }
        let mut ran = false;
        let mut fft = fft;
        if self.filter.is_none() {
            let amplitude = match beside {
                Some(beside) => {
                    // Whichever thread comes first builds the filter: the second if it
                    // starts, else this one after `beside` (a system that refuses the
                    // thread gets the same filter, later, and no panic).
                    let plans = Mutex::new(Some(fft));
                    let built = Mutex::new(None);
                    let build = || {
                        let taken = plans.lock().unwrap_or_else(PoisonError::into_inner).take();
                        if let Some(f) = taken {
                            let amplitude = generator.amplitude(f);
                            *built.lock().unwrap_or_else(PoisonError::into_inner) =
                                Some((amplitude, f));
                        }
                    };
                    std::thread::scope(|scope| {
                        crate::fft2::spawn_helper(scope, build);
                        beside();
                        build();
                    });
                    ran = true;
                    let (amplitude, f) = built
                        .into_inner()
                        .unwrap_or_else(PoisonError::into_inner)
                        .expect("one of the two threads built the filter");
                    fft = f;
                    amplitude
                }
                None => generator.amplitude(fft),
            };
            self.filter = Some((*generator, amplitude));
        }
        let (_, amplitude) = self.filter.as_ref().expect("the filter was just set");
        (fft, amplitude, ran)
    }
}

impl fmt::Debug for MovingAverageWorkspace {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("MovingAverageWorkspace")
            .field("shape", &self.fft.as_ref().map(Fft2::shape))
            .field("filter_for", &self.filter.as_ref().map(|(p, _)| p))
            .field("threads", &self.threads)
            .finish()
    }
}

/// nx · ny, or the error of a grid whose node count does not fit in usize.
pub(crate) fn node_count(nx: usize, ny: usize) -> Result<usize, SurfaceError> {
    nx.checked_mul(ny).ok_or(SurfaceError::InvalidCount {
        field: "nx * ny",
        value: usize::MAX,
        expected: "a grid whose node count fits in usize".to_owned(),
    })
}

/// The shared checks of the random generators.
pub(crate) fn validate_random(
    rms: f64,
    lambda_star: f64,
    nx: usize,
    ny: usize,
    dx: f64,
    dy: f64,
) -> Result<(), SurfaceError> {
    positive("rms", rms)?;
    positive("lambda_star", lambda_star)?;
    count("nx", nx)?;
    count("ny", ny)?;
    positive("dx", dx)?;
    positive("dy", dy)?;
    let required = MIN_PERIODS_IN_LAMBDA * lambda_star * dx;
    for (axis, cells, d) in [("x", nx, dx), ("y", ny, dy)] {
        let length = cells as f64 * d;
        if length < required {
            return Err(SurfaceError::GridTooSmall {
                axis,
                cells,
                length,
                required,
                required_cells: (required / d).ceil() as usize,
            });
        }
    }
    Ok(())
}

/// The ChaCha8 stream `seed` of independent N(0, 1) numbers, as a row
/// filler: each call writes the next numbers of the stream over a row.
pub(crate) fn noise(seed: u64) -> impl FnMut(&mut [f64]) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    move |row: &mut [f64]| {
        for x in row {
            *x = StandardNormal.sample(&mut rng);
        }
    }
}

/// Lanes of the sums in [`normalise`]: eight interleaved partial sums, a
/// fixed order (the same bits on every machine) whose lanes are
/// independent, so that the compiler keeps four SSE2 registers busy instead
/// of one chain of dependent adds (2 M adds a baseline surface, 4 cycles each).
const LANES: usize = 8;

/// The lanes' sum, pairwise.
fn total(lanes: [f64; LANES]) -> f64 {
    ((lanes[0] + lanes[1]) + (lanes[2] + lanes[3]))
        + ((lanes[4] + lanes[5]) + (lanes[6] + lanes[7]))
}

/// Removes the mean and rescales the heights to rms exactly `rms`.
pub(crate) fn normalise(heights: &mut [f64], rms: f64) {
    let n = heights.len() as f64;
    let mut sum = [0.0; LANES];
    let mut chunks = heights.chunks_exact(LANES);
    for c in &mut chunks {
        for (s, h) in sum.iter_mut().zip(c) {
            *s += h;
        }
    }
    for (s, h) in sum.iter_mut().zip(chunks.remainder()) {
        *s += h;
    }
    let mean = total(sum) / n;
    let mut sum_sq = [0.0; LANES];
    let mut chunks = heights.chunks_exact_mut(LANES);
    for c in &mut chunks {
        for (s, h) in sum_sq.iter_mut().zip(c) {
            *h -= mean;
            *s += *h * *h;
        }
    }
    for (s, h) in sum_sq.iter_mut().zip(chunks.into_remainder()) {
        *h -= mean;
        *s += *h * *h;
    }
    let measured = (total(sum_sq) / n).sqrt();
    // A field of white noise filtered by a non-zero filter is non-zero with
    // probability one; a zero field (1 × 1 grid) stays zero rather than NaN.
    if measured > 0.0 {
        let scale = rms / measured;
        heights.iter_mut().for_each(|h| *h *= scale);
    }
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    reason = "exact equalities are the point of these tests"
)]
mod tests {
    use super::*;

    #[test]
    fn target_uses_the_nearest_image() {
        let m = MovingAverage {
            nx: 64,
            ny: 32,
            lambda_star: 4.0,
            ..MovingAverage::default()
        };
        assert!((m.target(0, 0) - 1.0).abs() < 1e-15);
        // Lag 63 along X is lag −1, lag 31 along Y is −1.
        assert_eq!(m.target(63, 0), m.target(1, 0));
        assert_eq!(m.target(0, 31), m.target(0, 1));
        assert_eq!(m.target(1, 0), m.target(0, 1));
        assert!((m.target(4, 0) - (-2.3f64).exp()).abs() < 1e-15);
    }

    /// Golden values of the noise stream, bit for bit: ChaCha8 seeded by
    /// `seed_from_u64(2024)`, N(0, 1) by `rand_distr::StandardNormal`. If a
    /// dependency update (rand_chacha, rand_core, rand_distr) changes them,
    /// every seeded surface changes: that must be noticed, said in the
    /// changelog, and these values updated on purpose, never silently.
    /// `n` numbers of the stream `seed`, in rows of 3 (a row boundary must
    /// not move the stream).
    fn white_noise(n: usize, seed: u64) -> Vec<f64> {
        let mut v = vec![0.0; n];
        let mut fill = noise(seed);
        v.chunks_mut(3).for_each(&mut fill);
        v
    }

    #[test]
    fn white_noise_stream_is_pinned() {
        let got = white_noise(4, 2024);
        let bits: Vec<u64> = got.iter().map(|v| v.to_bits()).collect();
        // -0.6944943615633552, 1.3842309356194527, 0.4394312270914235, 1.5123619710948333
        assert_eq!(
            bits,
            [
                0xbfe6394c3d4578ea,
                0x3ff625cf56698d70,
                0x3fdc1fa4274cb95b,
                0x3ff832a277591000
            ]
        );
    }

    /// The textbook construction, for comparison: the full lag grid, full
    /// complex 2-D transforms (rustfft's scalar planner, row by row then
    /// column by column), no symmetry used.
    fn reference(g: &MovingAverage, seed: u64) -> Vec<f64> {
        use rustfft::FftPlannerScalar;
        let (nx, ny) = (g.nx, g.ny);
        let mut planner = FftPlannerScalar::<f64>::new();
        let fft2 = |grid: &mut Vec<Complex<f64>>, inverse: bool| {
            let (fx, fy) = if inverse {
                (planner.plan_fft_inverse(nx), planner.plan_fft_inverse(ny))
            } else {
                (planner.plan_fft_forward(nx), planner.plan_fft_forward(ny))
            };
            fx.process(grid);
            let mut t: Vec<Complex<f64>> =
                (0..nx * ny).map(|k| grid[(k % ny) * nx + k / ny]).collect();
            fy.process(&mut t);
            for (k, v) in t.iter().enumerate() {
                grid[(k % ny) * nx + k / ny] = *v;
            }
        };
        let mut fft2 = fft2;
        let mut lags: Vec<Complex<f64>> = (0..nx * ny)
            .map(|k| g.target(k % nx, k / nx).into())
            .collect();
        fft2(&mut lags, false);
        let mut h: Vec<Complex<f64>> = white_noise(nx * ny, seed)
            .into_iter()
            .map(Into::into)
            .collect();
        fft2(&mut h, false);
        for (x, s) in h.iter_mut().zip(&lags) {
            *x *= s.re.max(0.0).sqrt();
        }
        fft2(&mut h, true);
        let mut h: Vec<f64> = h.iter().map(|z| z.re).collect();
        normalise(&mut h, g.rms);
        h
    }

    #[test]
    fn generate_matches_the_textbook_construction() {
        for (nx, ny, lambda_star, acf) in [
            (64, 64, 4.0, Acf::Exponential),
            (33, 35, 2.0, Acf::Exponential),
            (16, 32, 2.0, Acf::Exponential),
            (7, 9, 0.5, Acf::Exponential),
            (1, 8, 0.1, Acf::Exponential),
            (8, 1, 0.1, Acf::Exponential),
            (48, 40, 3.0, Acf::Gaussian),
            (40, 17, 2.0, Acf::Gaussian),
        ] {
            let g = MovingAverage {
                nx,
                ny,
                lambda_star,
                acf,
                ..MovingAverage::default()
            };
            let got = g.generate(5).unwrap();
            let want = reference(&g, 5);
            let worst = got
                .heights()
                .iter()
                .zip(&want)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            // Exponential: S ≥ 0 well above rounding at every bin, so the two
            // constructions differ by the rounding of their transforms,
            // O(ε log N) relative: 1e-13 σ. Gaussian: S falls to rounding level
            // at high wavenumbers, where the clipped √S of a value of order
            // ε S(0) is itself of order √ε ≈ 1e-8 of the peak, and differs
            // between any two roundings by as much; over the few such bins the
            // heights differ by ≲ 1e-11 σ (observed 3e-13 σ).
            let tolerance = match acf {
                Acf::Exponential => 1e-13,
                _ => 1e-11,
            };
            assert!(
                worst < tolerance * g.rms,
                "{nx}x{ny} {acf:?}: {:e} σ",
                worst / g.rms
            );
        }
    }

    #[test]
    fn a_surface_has_the_same_bits_on_any_number_of_threads() {
        // 300 × 40: 9 column blocks and 20 row pairs to share out (λ* = 2, so
        // that the grid spans the window).
        let g = MovingAverage {
            nx: 300,
            ny: 40,
            lambda_star: 2.0,
            ..MovingAverage::default()
        };
        let one = g.generate(7).unwrap();
        let bits = |s: &Surface| s.heights().iter().map(|h| h.to_bits()).collect::<Vec<_>>();
        for threads in [2, 3, 8] {
            let threads = NonZeroUsize::new(threads).unwrap();
            let mut workspace = MovingAverageWorkspace::new().with_threads(threads);
            let many = g.generate_with(7, &mut workspace).unwrap();
            assert_eq!(workspace.threads(), threads);
            assert_eq!(bits(&one), bits(&many), "{threads} threads");
            // The filter kept: the noise is drawn ahead of the helpers.
            let again = g.generate_with(7, &mut workspace).unwrap();
            assert_eq!(bits(&one), bits(&again), "{threads} threads, filter kept");
        }
        // A system that refuses every helper thread: the calling thread does it all.
        crate::fft2::REFUSE_THREADS.with(|r| r.set(true));
        let two = NonZeroUsize::new(2).unwrap();
        let refused = g.generate_with(7, &mut MovingAverageWorkspace::new().with_threads(two));
        crate::fft2::REFUSE_THREADS.with(|r| r.set(false));
        assert_eq!(bits(&one), bits(&refused.unwrap()), "every thread refused");
    }

    #[test]
    fn normalise_gives_zero_mean_and_exact_rms() {
        let mut h: Vec<f64> = (0..1000).map(|k| f64::from(k).sin() + 3.0).collect();
        normalise(&mut h, 2e-9);
        let mean = h.iter().sum::<f64>() / 1000.0;
        let rms = (h.iter().map(|x| x * x).sum::<f64>() / 1000.0).sqrt();
        // Sums of 1000 terms: relative rounding ≈ 1000 ε ≈ 2e-13.
        assert!(mean.abs() < 1e-21);
        assert!((rms / 2e-9 - 1.0).abs() < 1e-13);
    }
}
