//! Two-dimensional FFT of a real field on the periodic grid, in place, planned
//! once per shape, with `rustfft`'s scalar planner along both axes, on one
//! thread or several.
//!
//! The scalar planner is chosen on purpose: rustfft's default planner picks
//! AVX, SSE or scalar kernels by the CPU it runs on, and they round
//! differently in the last bits; the scalar kernels give the same surface, bit
//! for bit, on every x86-64 machine, whatever its vector units.
//!
//! # How a real field is transformed
//!
//! - **Rows, two at a time.** Two real rows a, b of length nx go into one
//!   complex FFT as z = a + i b; their spectra are separated exactly as
//!   A_k = (Z_k + conj Z_{nx−k})/2 and B_k = (Z_k − conj Z_{nx−k})/(2i).
//!   Half the row transforms of a complex field, and no copy of the grid.
//! - **Packed half spectrum, in place.** A real row's spectrum is Hermitian,
//!   so its bins 0 ..= nx/2 hold it all, and they fit in the row's own nx
//!   reals: the real DC bin first, for even nx the real Nyquist bin second,
//!   then the complex bins k = 1 ..= (nx − 1)/2 as (re, im) pairs (see
//!   [`Plans::offset`]).
//! - **Columns in blocks.** Along Y each half-spectrum column kx ∈ \[0, nx/2\]
//!   is a complex sequence over the ny rows. A block of columns is gathered
//!   from the rows into a contiguous buffer, transformed, handed to the
//!   caller's operation (a filter, say), transformed back and scattered
//!   into the rows: the spectrum of the whole grid is never stored, so a
//!   filter costs no transpose and no second grid. The DC and Nyquist
//!   columns are real sequences; they are transformed as complex ones and
//!   the imaginary parts that rounding leaves after the inverse are dropped.
//! - **Rows back, two at a time**, by the conjugate of the first step: the
//!   Hermitian half spectra A, B of two rows are extended to all bins and
//!   z = IFFT(A + i B) gives a = Re z, b = Im z.
//!
//! Transforms are unnormalised, X(k) = Σ_n x_n e^{−2πi k·n/N}, and the
//! inverse is Σ_k X(k) e^{+2πi k·n/N}: forward then inverse multiplies a
//! field by nx · ny.
//!
//! # Threads, and why they change no bit
//!
//! [`Fft2::filter_threaded`] shares each pass among the threads by whole
//! units of the one-thread pass: row pairs (chunks of an even number of
//! rows, so that rows are paired as on one thread) and blocks of columns
//! (the same blocks, handed out whole). Every unit is computed by the same
//! code on the same numbers whichever thread takes it, and no sum runs
//! across units, so the field is the same, bit for bit, on any number of
//! threads. Only the row filler stays on the calling thread, in row order
//! (a random stream has one order); the other threads transform the rows it
//! has filled while it fills the next ones. Every pass is a queue of its
//! units that the started threads drain, the calling one among them, so a
//! thread that the system refuses to start is simply left out.

use std::ops::Range;
use std::sync::{Arc, Mutex, PoisonError, mpsc};

use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlannerScalar};

/// Half-spectrum columns gathered into one block of the column pass: 16
/// complex values are 256 bytes of each row, whole cache lines but for the
/// two ends, and the block (16 ny values) stays in L2.
const BLOCK: usize = 16;

/// Chunks of rows the row filler hands out, per thread. The other threads
/// wait for the filler only at the start, for its first chunk, and the
/// filler's own share starts after its last: 1/32 of the rows each on two
/// threads. At 4096 × 512 on two threads a chunk is 16 rows, eight
/// transforms of 4096 points for one message on the channel.
const CHUNKS_PER_THREAD: usize = 16;

/// The transforms of one grid shape, shared by every thread.
struct Plans {
    nx: usize,
    ny: usize,
    forward_x: Arc<dyn Fft<f64>>,
    inverse_x: Arc<dyn Fft<f64>>,
    forward_y: Arc<dyn Fft<f64>>,
    inverse_y: Arc<dyn Fft<f64>>,
}

impl Plans {
    /// Complex bins of a packed row, k = 1 ..= (nx − 1)/2 (the DC bin and,
    /// for even nx, the Nyquist bin are real and stored apart).
    fn complex_bins(&self) -> usize {
        (self.nx - 1) / 2
    }

    /// Index in a packed row of its first complex bin: 1 for odd nx, 2 for
    /// even (after the DC bin, and the Nyquist bin too).
    fn first(&self) -> usize {
        self.nx - 2 * self.complex_bins()
    }

    /// Index in a packed row of the real part of complex bin k ≥ 1 (its
    /// imaginary part follows).
    fn offset(&self, k: usize) -> usize {
        self.first() + 2 * (k - 1)
    }

    /// Blocks of the column pass: block `b` holds complex bins
    /// `1 + b * BLOCK ..` up to `bins`.
    fn blocks(&self) -> usize {
        self.complex_bins().div_ceil(BLOCK)
    }
}

/// The work arrays of one thread.
struct Buffers {
    /// One complex row (two real rows packed), nx, and its transform: the
    /// transforms run out of place (in place, rustfft would copy the
    /// buffer to scratch and back).
    row: Vec<Complex<f64>>,
    row_out: Vec<Complex<f64>>,
    /// A block of columns, `BLOCK * ny`, column c at `c * ny`, and its
    /// transform.
    columns: Vec<Complex<f64>>,
    columns_out: Vec<Complex<f64>>,
    scratch: Vec<Complex<f64>>,
}

impl Buffers {
    fn new(plans: &Plans) -> Buffers {
        let scratch_len = [
            &plans.forward_x,
            &plans.inverse_x,
            &plans.forward_y,
            &plans.inverse_y,
        ]
        .iter()
        .map(|f| f.get_outofplace_scratch_len())
        .max()
        .unwrap_or(0);
        Buffers {
            row: vec![Complex::default(); plans.nx],
            row_out: vec![Complex::default(); plans.nx],
            columns: vec![Complex::default(); BLOCK * plans.ny],
            columns_out: vec![Complex::default(); BLOCK * plans.ny],
            scratch: vec![Complex::default(); scratch_len],
        }
    }
}

/// A planned in-place 2-D transform of an `ny` × `nx` row-major real grid,
/// with the work arrays of each of its threads.
pub(crate) struct Fft2 {
    plans: Plans,
    /// The calling thread's work arrays.
    own: Buffers,
    /// Those of the other threads of [`filter_threaded`](Self::filter_threaded),
    /// made on first use.
    helpers: Vec<Buffers>,
}

impl Fft2 {
    /// Plans the transforms of an `ny` × `nx` grid (both ≥ 1).
    pub(crate) fn new(nx: usize, ny: usize) -> Fft2 {
        let mut planner = FftPlannerScalar::<f64>::new();
        let plans = Plans {
            nx,
            ny,
            forward_x: planner.plan_fft_forward(nx),
            inverse_x: planner.plan_fft_inverse(nx),
            forward_y: planner.plan_fft_forward(ny),
            inverse_y: planner.plan_fft_inverse(ny),
        };
        Fft2 {
            own: Buffers::new(&plans),
            plans,
            helpers: Vec::new(),
        }
    }

    /// The grid's shape (nx, ny).
    pub(crate) fn shape(&self) -> (usize, usize) {
        (self.plans.nx, self.plans.ny)
    }

    /// Replaces each row of `field` by its packed half spectrum, two rows a
    /// transform. `fill` is called on every row, in order, just before its
    /// transform: it may write the row's values (a generator filling the
    /// grid as it goes) or leave the row as it is.
    pub(crate) fn rows_forward(&mut self, field: &mut [f64], fill: impl FnMut(&mut [f64])) {
        debug_assert_eq!(field.len(), self.plans.nx * self.plans.ny);
        rows_forward(&self.plans, &mut self.own, field, fill);
    }

    /// The inverse of [`rows_forward`](Self::rows_forward): each packed half
    /// spectrum row of `field` becomes the real row it is the spectrum of
    /// (times nx), two rows a transform.
    pub(crate) fn rows_inverse(&mut self, field: &mut [f64]) {
        debug_assert_eq!(field.len(), self.plans.nx * self.plans.ny);
        rows_inverse(&self.plans, &mut self.own, field);
    }

    /// Transforms every half-spectrum column of the packed rows along Y,
    /// calls `op(kx, column)` on each in the order kx = 0, 1, …, nx/2 (the
    /// column's bins ky ∈ [0, ny), unnormalised), and, if `write_back`,
    /// transforms the column back and stores it (times ny) in the rows.
    fn columns(
        &mut self,
        field: &mut [f64],
        write_back: bool,
        mut op: impl FnMut(usize, &mut [Complex<f64>]),
    ) {
        let mut rows: Vec<&mut [f64]> = field.chunks_exact_mut(self.plans.nx).collect();
        let blocks = 0..self.plans.blocks();
        column_segment(
            &self.plans,
            &mut self.own,
            &mut rows,
            0,
            blocks,
            write_back,
            &mut op,
        );
    }

    /// Filters a real field in its own storage: forward transform (rows
    /// made by `fill`, as in [`rows_forward`](Self::rows_forward)), then
    /// `op(kx, column)` on each half-spectrum column kx ∈ \[0, nx/2\] (bins
    /// ky ∈ [0, ny)), then the inverse transform: the field becomes
    /// nx · ny times the real field of the modified spectrum.
    ///
    /// The spectrum must stay that of a real field (`op` keeps columns 0
    /// and nx/2 Hermitian along Y): the imaginary parts that rounding leaves
    /// there are dropped.
    pub(crate) fn filter(
        &mut self,
        field: &mut [f64],
        fill: impl FnMut(&mut [f64]),
        op: impl FnMut(usize, &mut [Complex<f64>]),
    ) {
        self.rows_forward(field, fill);
        self.columns(field, true, op);
        self.rows_inverse(field);
    }

    /// [`filter`](Self::filter) on `threads` threads (the calling one and
    /// `threads − 1` scoped others), with the same result bit for bit (see
    /// the module's notes). `fill` runs on the calling thread, row by row
    /// in order; `op` on any thread, each column once, in no set order.
    pub(crate) fn filter_threaded(
        &mut self,
        field: &mut [f64],
        threads: usize,
        fill: impl FnMut(&mut [f64]),
        op: impl Fn(usize, &mut [Complex<f64>]) + Sync,
    ) {
        let (nx, ny) = (self.plans.nx, self.plans.ny);
        debug_assert_eq!(field.len(), nx * ny);
        // Each thread needs a row pair and a block of columns to take.
        let threads = threads
            .clamp(1, (ny / 2).max(1))
            .min(self.plans.blocks().max(1));
        if threads == 1 {
            self.filter(field, fill, op);
            return;
        }
        while self.helpers.len() < threads - 1 {
            self.helpers.push(Buffers::new(&self.plans));
        }
        let plans = &self.plans;
        let (own, helpers) = (&mut self.own, &mut self.helpers[..threads - 1]);
        rows_forward_threaded(plans, own, helpers, field, fill);
        columns_threaded(plans, own, helpers, field, &op);
        rows_inverse_threaded(plans, own, helpers, field);
    }

    /// Calls `visit(kx, column)` on the spectrum of `field`, column by
    /// column, kx = 0 ..= nx/2 in order (bins ky ∈ [0, ny), unnormalised);
    /// the field is left holding its row spectra.
    pub(crate) fn visit_spectrum(
        &mut self,
        field: &mut [f64],
        mut visit: impl FnMut(usize, &[Complex<f64>]),
    ) {
        self.rows_forward(field, |_| {});
        self.columns(field, false, |kx, column| visit(kx, column));
    }

    /// Forward transforms along X of the complex rows of `input` (each nx
    /// long) into `output`; `input` is left garbage.
    pub(crate) fn forward_x(&mut self, input: &mut [Complex<f64>], output: &mut [Complex<f64>]) {
        self.plans
            .forward_x
            .process_outofplace_with_scratch(input, output, &mut self.own.scratch);
    }

    /// Forward transforms along Y of the complex columns of `input` (each
    /// ny long, contiguous) into `output`; `input` is left garbage.
    pub(crate) fn forward_y(&mut self, input: &mut [Complex<f64>], output: &mut [Complex<f64>]) {
        self.plans
            .forward_y
            .process_outofplace_with_scratch(input, output, &mut self.own.scratch);
    }
}

/// Starts `f` on a new thread of `scope`; false when the system refuses one (a
/// process or cgroup thread limit), and then `f` is dropped unrun.
pub(crate) fn spawn_helper<'scope, F>(scope: &'scope std::thread::Scope<'scope, '_>, f: F) -> bool
where
    F: FnOnce() + Send + 'scope,
{
    #[cfg(test)]
    if REFUSE_THREADS.with(std::cell::Cell::get) {
        return false;
    }
    std::thread::Builder::new().spawn_scoped(scope, f).is_ok()
}

#[cfg(test)]
thread_local! {
    /// Set by a test on its thread: every [`spawn_helper`] it calls is refused, as
    /// a system at its thread limit would.
    pub(crate) static REFUSE_THREADS: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Runs `work` on the calling thread with `own` and on one scoped thread for each
/// of `helpers`, and returns when all have. Each `work` drains a shared queue, so a
/// thread that the system refuses to start (a process or cgroup thread limit) is left
/// out and the others do its share: no panic, and the same result, since every unit
/// is the same computation whichever thread takes it.
fn on_threads(own: &mut Buffers, helpers: &mut [Buffers], work: &(impl Fn(&mut Buffers) + Sync)) {
    std::thread::scope(|scope| {
        for buffers in helpers.iter_mut() {
            // Refused: the queue's other takers do this thread's share.
            spawn_helper(scope, move || work(buffers));
        }
        work(own);
    });
}

/// The next item of a shared queue, if any (a panic elsewhere that poisoned the
/// lock leaves the queue as it was).
fn next<T>(queue: &Mutex<Vec<T>>) -> Option<T> {
    queue.lock().unwrap_or_else(PoisonError::into_inner).pop()
}

/// The row pass forward of [`Fft2::filter_threaded`], on the calling thread and
/// one more for each of `helpers`: the filler fills chunks of an even number of
/// rows in order and sends each to whichever thread is free; once it has filled
/// the last, the calling thread transforms chunks too.
fn rows_forward_threaded(
    plans: &Plans,
    own: &mut Buffers,
    helpers: &mut [Buffers],
    field: &mut [f64],
    mut fill: impl FnMut(&mut [f64]),
) {
    let (nx, ny) = (plans.nx, plans.ny);
    let threads = helpers.len() + 1;
    let chunk_rows = (ny / (CHUNKS_PER_THREAD * threads))
        .max(1)
        .next_multiple_of(2);
    let (send, receive) = mpsc::channel::<&mut [f64]>();
    let receive = Mutex::new(receive);
    let take = || {
        receive
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .recv()
            .ok()
    };
    std::thread::scope(|scope| {
        for buffers in helpers.iter_mut() {
            let take = &take;
            // Refused: the calling thread transforms this thread's chunks too.
            spawn_helper(scope, move || {
                while let Some(chunk) = take() {
                    rows_forward(plans, buffers, chunk, |_| {});
                }
            });
        }
        for chunk in field.chunks_mut(chunk_rows * nx) {
            chunk.chunks_exact_mut(nx).for_each(&mut fill);
            // The receiver lives until this function returns: the send cannot fail.
            send.send(chunk).ok();
        }
        drop(send);
        while let Some(chunk) = take() {
            rows_forward(plans, own, chunk, |_| {});
        }
    });
}

/// The column pass of [`Fft2::filter_threaded`]: contiguous runs of whole
/// blocks, as many runs as threads, each with its part of every row (the first
/// takes the real columns too: packed indices 0 and, for even nx, 1), taken from
/// a queue by whichever thread is free.
fn columns_threaded(
    plans: &Plans,
    own: &mut Buffers,
    helpers: &mut [Buffers],
    field: &mut [f64],
    op: &(impl Fn(usize, &mut [Complex<f64>]) + Sync),
) {
    let (nx, ny) = (plans.nx, plans.ny);
    let threads = helpers.len() + 1;
    let blocks = plans.blocks();
    let runs: Vec<Range<usize>> = (0..threads)
        .map(|t| t * blocks / threads..(t + 1) * blocks / threads)
        .collect();
    let starts: Vec<usize> = runs
        .iter()
        .enumerate()
        .map(|(t, run)| {
            if t == 0 {
                0
            } else {
                plans.offset(1 + run.start * BLOCK)
            }
        })
        .collect();
    let mut parts: Vec<Vec<&mut [f64]>> = (0..threads).map(|_| Vec::with_capacity(ny)).collect();
    for row in field.chunks_exact_mut(nx) {
        let mut rest = row;
        for t in 0..threads - 1 {
            let (part, tail) = rest.split_at_mut(starts[t + 1] - starts[t]);
            parts[t].push(part);
            rest = tail;
        }
        parts[threads - 1].push(rest);
    }
    let queue = Mutex::new(parts.into_iter().zip(runs).zip(starts).collect::<Vec<_>>());
    on_threads(own, helpers, &|buffers: &mut Buffers| {
        while let Some(((mut rows, run), start)) = next(&queue) {
            column_segment(plans, buffers, &mut rows, start, run, true, &mut |kx, c| {
                op(kx, c);
            });
        }
    });
}

/// The row pass back of [`Fft2::filter_threaded`]: contiguous runs of row
/// pairs, as many as threads, taken from a queue by whichever thread is free.
fn rows_inverse_threaded(
    plans: &Plans,
    own: &mut Buffers,
    helpers: &mut [Buffers],
    field: &mut [f64],
) {
    let (nx, ny) = (plans.nx, plans.ny);
    let threads = helpers.len() + 1;
    let pairs = ny.div_ceil(2);
    let mut parts = Vec::with_capacity(threads);
    let mut rest = field;
    let mut taken = 0;
    for t in 0..threads {
        let end = (t + 1) * pairs / threads;
        let rows = (2 * end).min(ny) - 2 * taken;
        let (part, tail) = rest.split_at_mut(rows * nx);
        parts.push(part);
        rest = tail;
        taken = end;
    }
    let queue = Mutex::new(parts);
    on_threads(own, helpers, &|buffers: &mut Buffers| {
        while let Some(part) = next(&queue) {
            rows_inverse(plans, buffers, part);
        }
    });
}

/// [`Fft2::rows_forward`] on the whole rows of `field` (any number of them;
/// an even number but at the grid's end, so that rows pair as on one thread).
fn rows_forward(
    plans: &Plans,
    buf: &mut Buffers,
    field: &mut [f64],
    mut fill: impl FnMut(&mut [f64]),
) {
    let nx = plans.nx;
    let first = plans.first();
    let mut pairs = field.chunks_exact_mut(2 * nx);
    for pair in &mut pairs {
        let (a, b) = pair.split_at_mut(nx);
        fill(a);
        fill(b);
        for ((z, &x), &y) in buf.row.iter_mut().zip(a.iter()).zip(b.iter()) {
            *z = Complex::new(x, y);
        }
        plans.forward_x.process_outofplace_with_scratch(
            &mut buf.row,
            &mut buf.row_out,
            &mut buf.scratch,
        );
        pack_pair(&buf.row_out, a, Some(b), first);
    }
    let last = pairs.into_remainder();
    if !last.is_empty() {
        fill(last);
        for (z, &x) in buf.row.iter_mut().zip(last.iter()) {
            *z = Complex::new(x, 0.0);
        }
        plans.forward_x.process_outofplace_with_scratch(
            &mut buf.row,
            &mut buf.row_out,
            &mut buf.scratch,
        );
        pack_pair(&buf.row_out, last, None, first);
    }
}

/// [`Fft2::rows_inverse`] on the whole rows of `field`, paired as
/// [`rows_forward`] pairs them.
fn rows_inverse(plans: &Plans, buf: &mut Buffers, field: &mut [f64]) {
    let nx = plans.nx;
    let first = plans.first();
    let mut pairs = field.chunks_exact_mut(2 * nx);
    for pair in &mut pairs {
        let (a, b) = pair.split_at_mut(nx);
        unpack_pair(&mut buf.row, a, Some(b), first);
        plans.inverse_x.process_outofplace_with_scratch(
            &mut buf.row,
            &mut buf.row_out,
            &mut buf.scratch,
        );
        for ((z, x), y) in buf.row_out.iter().zip(a.iter_mut()).zip(b.iter_mut()) {
            *x = z.re;
            *y = z.im;
        }
    }
    let last = pairs.into_remainder();
    if !last.is_empty() {
        unpack_pair(&mut buf.row, last, None, first);
        plans.inverse_x.process_outofplace_with_scratch(
            &mut buf.row,
            &mut buf.row_out,
            &mut buf.scratch,
        );
        for (z, x) in buf.row_out.iter().zip(last.iter_mut()) {
            *x = z.re;
        }
    }
}

/// The column pass ([`Fft2::columns`]) of the column blocks `blocks` over
/// `rows`, the part of each packed row that starts at packed index `start`
/// (0: the part holds the real columns too, which it then does first and
/// last, DC and Nyquist, so that kx runs in increasing order).
fn column_segment(
    plans: &Plans,
    buf: &mut Buffers,
    rows: &mut [&mut [f64]],
    start: usize,
    blocks: Range<usize>,
    write_back: bool,
    op: &mut impl FnMut(usize, &mut [Complex<f64>]),
) {
    let (nx, ny) = (plans.nx, plans.ny);
    let bins = plans.complex_bins();
    if start == 0 {
        real_column(plans, buf, rows, 0, 0, write_back, op);
    }
    for b in blocks {
        let k0 = 1 + b * BLOCK;
        let width = BLOCK.min(bins + 1 - k0);
        let at = plans.offset(k0) - start;
        let block = &mut buf.columns[..width * ny];
        let spectrum = &mut buf.columns_out[..width * ny];
        for (j, row) in rows.iter().enumerate() {
            let src = &row[at..at + 2 * width];
            for (c, pair) in src.chunks_exact(2).enumerate() {
                block[c * ny + j] = Complex::new(pair[0], pair[1]);
            }
        }
        plans
            .forward_y
            .process_outofplace_with_scratch(block, spectrum, &mut buf.scratch);
        for (c, column) in spectrum.chunks_exact_mut(ny).enumerate() {
            op(k0 + c, column);
        }
        if write_back {
            plans
                .inverse_y
                .process_outofplace_with_scratch(spectrum, block, &mut buf.scratch);
            for (j, row) in rows.iter_mut().enumerate() {
                let dst = &mut row[at..at + 2 * width];
                for (c, pair) in dst.chunks_exact_mut(2).enumerate() {
                    let z = block[c * ny + j];
                    pair[0] = z.re;
                    pair[1] = z.im;
                }
            }
        }
    }
    if start == 0 && nx.is_multiple_of(2) && nx > 1 {
        real_column(plans, buf, rows, 1, nx / 2, write_back, op);
    }
}

/// The column pass of the real column stored at index `at` of each packed
/// row, bin `kx` (0 or nx/2).
fn real_column(
    plans: &Plans,
    buf: &mut Buffers,
    rows: &mut [&mut [f64]],
    at: usize,
    kx: usize,
    write_back: bool,
    op: &mut impl FnMut(usize, &mut [Complex<f64>]),
) {
    let ny = plans.ny;
    let column = &mut buf.columns[..ny];
    let spectrum = &mut buf.columns_out[..ny];
    for (z, row) in column.iter_mut().zip(rows.iter()) {
        *z = Complex::new(row[at], 0.0);
    }
    plans
        .forward_y
        .process_outofplace_with_scratch(column, spectrum, &mut buf.scratch);
    op(kx, spectrum);
    if write_back {
        plans
            .inverse_y
            .process_outofplace_with_scratch(spectrum, column, &mut buf.scratch);
        // The column is real after the inverse, up to rounding.
        for (z, row) in column.iter().zip(rows.iter_mut()) {
            row[at] = z.re;
        }
    }
}

/// Separates the transform `z` of a + i b into the packed half spectra of
/// rows a and b (`b` absent: z is the transform of a alone). `first` is the
/// index of the first complex bin in a packed row (1 for odd nx, 2 for even).
fn pack_pair(z: &[Complex<f64>], a: &mut [f64], b: Option<&mut [f64]>, first: usize) {
    let n = z.len();
    let bins = (n - first) / 2;
    match b {
        Some(b) => {
            // A_k = (Z_k + conj Z_{n−k})/2, B_k = (Z_k − conj Z_{n−k})/(2i).
            a[0] = z[0].re;
            b[0] = z[0].im;
            if first == 2 {
                a[1] = z[n / 2].re;
                b[1] = z[n / 2].im;
            }
            for k in 1..=bins {
                let (p, m) = (z[k], z[n - k]);
                let at = first + 2 * (k - 1);
                a[at] = 0.5 * (p.re + m.re);
                a[at + 1] = 0.5 * (p.im - m.im);
                b[at] = 0.5 * (p.im + m.im);
                b[at + 1] = 0.5 * (m.re - p.re);
            }
        }
        None => {
            a[0] = z[0].re;
            if first == 2 {
                a[1] = z[n / 2].re;
            }
            for k in 1..=bins {
                let at = first + 2 * (k - 1);
                a[at] = z[k].re;
                a[at + 1] = z[k].im;
            }
        }
    }
}

/// Builds Z = A + i B over all bins from the packed half spectra of rows a
/// and b (`b` absent: B = 0), extending each by X_{n−k} = conj X_k.
fn unpack_pair(z: &mut [Complex<f64>], a: &[f64], b: Option<&[f64]>, first: usize) {
    let n = z.len();
    let bins = (n - first) / 2;
    match b {
        Some(b) => {
            z[0] = Complex::new(a[0], b[0]);
            if first == 2 {
                z[n / 2] = Complex::new(a[1], b[1]);
            }
            for k in 1..=bins {
                let at = first + 2 * (k - 1);
                let (ar, ai, br, bi) = (a[at], a[at + 1], b[at], b[at + 1]);
                // A + iB at k; conj A + i conj B at n − k.
                z[k] = Complex::new(ar - bi, ai + br);
                z[n - k] = Complex::new(ar + bi, br - ai);
            }
        }
        None => {
            z[0] = Complex::new(a[0], 0.0);
            if first == 2 {
                z[n / 2] = Complex::new(a[1], 0.0);
            }
            for k in 1..=bins {
                let at = first + 2 * (k - 1);
                z[k] = Complex::new(a[at], a[at + 1]);
                z[n - k] = Complex::new(a[at], -a[at + 1]);
            }
        }
    }
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    reason = "exact equalities are the point of these tests"
)]
mod tests {
    use super::*;

    /// Direct O(N²) DFT of one bin, for comparison.
    fn dft_bin(field: &[f64], nx: usize, ny: usize, kx: usize, ky: usize) -> Complex<f64> {
        let mut sum = Complex::default();
        for j in 0..ny {
            for i in 0..nx {
                let phase = -std::f64::consts::TAU
                    * ((kx * i) as f64 / nx as f64 + (ky * j) as f64 / ny as f64);
                sum += Complex::from_polar(field[j * nx + i], phase);
            }
        }
        sum
    }

    const SHAPES: [(usize, usize); 10] = [
        (8, 6),
        (7, 5),
        (1, 4),
        (6, 1),
        (1, 1),
        (2, 3),
        (3, 2),
        (40, 7),
        (37, 36),
        (5, 9),
    ];

    fn field(nx: usize, ny: usize) -> Vec<f64> {
        (0..nx * ny).map(|k| ((k * 37 % 11) as f64) - 5.0).collect()
    }

    #[test]
    fn spectrum_matches_direct_dft() {
        for (nx, ny) in SHAPES {
            let f = field(nx, ny);
            let mut fft = Fft2::new(nx, ny);
            let mut work = f.clone();
            let mut seen = Vec::new();
            fft.visit_spectrum(&mut work, |kx, column| {
                seen.push(kx);
                for (ky, x) in column.iter().enumerate() {
                    let want = dft_bin(&f, nx, ny, kx, ky);
                    // Sums of ≤ 1332 terms of size ≤ 6: rounding ≲ 1e-12.
                    assert!((x - want).norm() < 1e-10, "{nx}x{ny} bin ({kx},{ky})");
                }
            });
            assert_eq!(seen, (0..=nx / 2).collect::<Vec<_>>(), "{nx}x{ny}");
        }
    }

    #[test]
    fn rows_round_trip_and_identity_filter_round_trips() {
        for (nx, ny) in SHAPES {
            let f = field(nx, ny);
            let mut fft = Fft2::new(nx, ny);
            let mut work = f.clone();
            fft.rows_forward(&mut work, |_| {});
            fft.rows_inverse(&mut work);
            for (b, x) in work.iter().zip(&f) {
                assert!((b / nx as f64 - x).abs() < 1e-12, "{nx}x{ny}");
            }
            let mut work = f.clone();
            fft.filter(&mut work, |_| {}, |_, _| {});
            let n = (nx * ny) as f64;
            for (b, x) in work.iter().zip(&f) {
                assert!((b / n - x).abs() < 1e-12, "{nx}x{ny}");
            }
        }
    }

    #[test]
    fn fill_writes_each_row_in_order() {
        let (nx, ny) = (6, 5);
        let mut fft = Fft2::new(nx, ny);
        let mut work = vec![0.0; nx * ny];
        let mut next = 0.0;
        fft.filter(
            &mut work,
            |row| {
                for x in row {
                    *x = next;
                    next += 1.0;
                }
            },
            |_, _| {},
        );
        let n = (nx * ny) as f64;
        for (k, v) in work.iter().enumerate() {
            assert!((v / n - k as f64).abs() < 1e-12);
        }
    }

    #[test]
    fn threads_change_no_bit() {
        // Shapes with one column block and with several (bins > 16 from
        // nx = 35), odd and even row counts, a grid of one row pair.
        let shapes = SHAPES
            .into_iter()
            .chain([(129, 50), (200, 31), (64, 2), (35, 3), (301, 17)]);
        for (nx, ny) in shapes {
            let shift = |kx: usize, column: &mut [Complex<f64>]| {
                for (ky, x) in column.iter_mut().enumerate() {
                    let phase = -std::f64::consts::TAU
                        * (kx as f64 / nx as f64 + (2 * ky) as f64 / ny as f64);
                    *x *= Complex::from_polar(1.0 + kx as f64, phase);
                }
            };
            // A filler that depends on the order of its calls.
            let counter = || {
                let mut next = 0.0_f64;
                move |row: &mut [f64]| {
                    for x in row {
                        *x = (next * 0.37).sin();
                        next += 1.0;
                    }
                }
            };
            let mut one = vec![0.0; nx * ny];
            Fft2::new(nx, ny).filter(&mut one, counter(), shift);
            for threads in [2, 3, 4, 7] {
                let mut fft = Fft2::new(nx, ny);
                // Twice in one workspace (the helpers' buffers are reused), then with
                // every helper thread refused, as at a system's thread limit.
                for refuse in [false, false, true] {
                    REFUSE_THREADS.with(|r| r.set(refuse));
                    let mut many = vec![f64::NAN; nx * ny];
                    fft.filter_threaded(&mut many, threads, counter(), shift);
                    REFUSE_THREADS.with(|r| r.set(false));
                    let same = one
                        .iter()
                        .zip(&many)
                        .all(|(a, b)| a.to_bits() == b.to_bits());
                    assert!(same, "{nx}x{ny} on {threads} threads, refused {refuse}");
                }
            }
        }
    }

    #[test]
    fn a_shift_filter_shifts_the_field() {
        // Multiplying bin (kx, ky) by e^{−2πi (kx/nx + 2 ky/ny)} shifts the
        // field by one node along X and two along Y; it keeps the spectrum
        // Hermitian for every column, the DC and Nyquist ones included.
        for (nx, ny) in SHAPES {
            let f = field(nx, ny);
            let mut fft = Fft2::new(nx, ny);
            let mut work = f.clone();
            fft.filter(
                &mut work,
                |_| {},
                |kx, column| {
                    for (ky, x) in column.iter_mut().enumerate() {
                        let phase = -std::f64::consts::TAU
                            * (kx as f64 / nx as f64 + (2 * ky) as f64 / ny as f64);
                        *x *= Complex::from_polar(1.0, phase);
                    }
                },
            );
            let n = (nx * ny) as f64;
            for j in 0..ny {
                for i in 0..nx {
                    let want = f[((j + 2 * ny - 2) % ny) * nx + (i + nx - 1) % nx];
                    assert!(
                        (work[j * nx + i] / n - want).abs() < 1e-11,
                        "{nx}x{ny} ({i},{j})"
                    );
                }
            }
        }
    }
}
