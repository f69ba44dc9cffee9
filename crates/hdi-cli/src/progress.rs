//! Progress bars on stderr: of a run, by simulated time; of a study, by runs finished.

use std::io::IsTerminal;
use std::ops::ControlFlow;

use hdi::slider::{Observer, Regime, State};
use hdi::study::{RunRecord, StudyObserver};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// An [`Observer`] that moves a progress bar as simulated time advances. It draws
/// nothing when stderr is not a terminal or when asked to be quiet.
#[derive(Debug)]
pub struct Progress {
    bar: ProgressBar,
    duration: f64,
    /// Simulated time [s] of the last update.
    shown: f64,
}

/// Ticks of the bar over a run: one per nanosecond of a 1 ms run is too fine to
/// matter; a thousandth of the duration moves the bar by a pixel or so.
const TICKS: u64 = 1000;

impl Progress {
    /// A bar for a run of `duration` simulated seconds; hidden if `quiet` or if stderr
    /// is not a terminal.
    #[must_use]
    pub fn new(duration: f64, quiet: bool) -> Progress {
        let bar = if quiet || !std::io::stderr().is_terminal() {
            ProgressBar::hidden()
        } else {
            let bar = ProgressBar::with_draw_target(Some(TICKS), ProgressDrawTarget::stderr());
            let style =
                ProgressStyle::with_template("{prefix} [{bar:40}] {percent:>3}% {msg} (eta {eta})")
                    .unwrap_or_else(|_| ProgressStyle::default_bar())
                    .progress_chars("=> ");
            bar.set_style(style);
            bar.set_prefix("simulating");
            bar
        };
        Progress {
            bar,
            duration,
            shown: 0.0,
        }
    }

    /// Ends the bar and clears it from the terminal.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

impl Observer for Progress {
    fn on_step(
        &mut self,
        _t0: f64,
        t1: f64,
        _y: &State,
        _regimes: &[Regime; 3],
    ) -> ControlFlow<()> {
        if t1 - self.shown >= self.duration / TICKS as f64 {
            self.shown = t1;
            self.bar
                .set_position(((t1 / self.duration) * TICKS as f64) as u64);
            self.bar.set_message(format!(
                "t = {:.1} of {:.1} µs",
                t1 * 1e6,
                self.duration * 1e6
            ));
        }
        ControlFlow::Continue(())
    }
}

/// A [`StudyObserver`] that moves a bar by runs finished and counts the failed ones.
/// It draws nothing when stderr is not a terminal or when asked to be quiet.
#[derive(Debug)]
pub struct StudyProgress {
    bar: ProgressBar,
    failed: std::sync::atomic::AtomicUsize,
}

impl StudyProgress {
    /// A bar for a study; hidden if `quiet` or if stderr is not a terminal.
    #[must_use]
    pub fn new(quiet: bool) -> StudyProgress {
        let bar = if quiet || !std::io::stderr().is_terminal() {
            ProgressBar::hidden()
        } else {
            let bar = ProgressBar::new(0);
            bar.set_style(
                ProgressStyle::with_template(
                    "{elapsed_precise} [{wide_bar}] {pos}/{len} runs, eta {eta} {msg}",
                )
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
            );
            bar
        };
        StudyProgress {
            bar,
            failed: std::sync::atomic::AtomicUsize::new(0),
        }
    }
}

impl StudyObserver for StudyProgress {
    fn on_start(&self, total: usize, done: usize) {
        self.bar.set_length(total as u64);
        self.bar.set_position(done as u64);
        self.bar.reset_eta();
    }

    fn on_run(&self, record: &RunRecord) {
        if record.result.is_err() {
            let n = self
                .failed
                .fetch_add(1, std::sync::atomic::Ordering::Relaxed)
                + 1;
            self.bar.set_message(format!("{n} failed"));
        }
        self.bar.inc(1);
    }

    fn on_finish(&self) {
        self.bar.finish();
    }
}
