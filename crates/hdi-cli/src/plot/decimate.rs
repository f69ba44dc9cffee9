//! Min/max decimation: a long series drawn in a few pixel columns without losing its
//! peaks.

use hdi::slider::Regime;

/// The points of `(t, y)` that a plot `columns` pixels wide needs: in each of
/// `columns` equal time bins over [t0, t1], the minimum and the maximum, in the order
/// they occur (one point when they coincide). Every peak of the series is kept; at most
/// 2 · `columns` points come out. Samples outside [t0, t1] are left out.
#[must_use]
pub fn min_max(t: &[f64], y: &[f64], t0: f64, t1: f64, columns: usize) -> Vec<(f64, f64)> {
    let columns = columns.max(1);
    let width = (t1 - t0) / columns as f64;
    let mut out = Vec::with_capacity(2 * columns);
    let mut k = 0;
    let n = t.len().min(y.len());
    while k < n && t[k] < t0 {
        k += 1;
    }
    for c in 0..columns {
        let end = if c + 1 == columns {
            t1
        } else {
            t0 + (c + 1) as f64 * width
        };
        let (mut lo, mut hi) = (usize::MAX, usize::MAX);
        while k < n && (t[k] < end || (c + 1 == columns && t[k] <= end)) {
            if lo == usize::MAX || y[k] < y[lo] {
                lo = k;
            }
            if hi == usize::MAX || y[k] > y[hi] {
                hi = k;
            }
            k += 1;
        }
        if lo == usize::MAX {
            continue;
        }
        let (a, b) = if lo <= hi { (lo, hi) } else { (hi, lo) };
        out.push((t[a], y[a]));
        if b != a {
            out.push((t[b], y[b]));
        }
    }
    out
}

/// Rank of a regime for the bands of a plot: in a column where a pad was in several
/// regimes, the one off the disk (flying, then jumping) shows, so that no lift-off
/// hides under contact.
#[must_use]
pub fn band_rank(r: Regime) -> u8 {
    match r {
        Regime::Flying => 3,
        Regime::Jumping => 2,
        Regime::Diving => 1,
        Regime::Contacting => 0,
    }
}

/// Bands `(start, end, regime)` over [t0, t1] in `columns` time bins: each bin takes
/// the highest-ranked ([`band_rank`]) regime among its samples, and neighbouring bins
/// of the same regime merge.
#[must_use]
pub fn regime_bands(
    t: &[f64],
    regimes: &[Regime],
    t0: f64,
    t1: f64,
    columns: usize,
) -> Vec<(f64, f64, Regime)> {
    let columns = columns.max(1);
    let width = (t1 - t0) / columns as f64;
    let mut bands: Vec<(f64, f64, Regime)> = Vec::new();
    let mut k = 0;
    let n = t.len().min(regimes.len());
    for c in 0..columns {
        let (start, end) = (t0 + c as f64 * width, t0 + (c + 1) as f64 * width);
        let mut best: Option<Regime> = None;
        while k < n && (t[k] < end || (c + 1 == columns && t[k] <= t1)) {
            if t[k] >= t0 && best.is_none_or(|b| band_rank(regimes[k]) > band_rank(b)) {
                best = Some(regimes[k]);
            }
            k += 1;
        }
        let Some(r) = best else { continue };
        match bands.last_mut() {
            Some(last) if last.2 == r && (last.1 - start).abs() <= 1e-9 * width => last.1 = end,
            _ => bands.push((start, end, r)),
        }
    }
    bands
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn peaks_survive_and_the_count_is_bounded() {
        let n = 100_000;
        let t: Vec<f64> = (0..n).map(|k| k as f64).collect();
        let mut y: Vec<f64> = t.iter().map(|x| (x * 1e-3).sin()).collect();
        y[12_345] = 50.0; // one-sample spike
        y[67_890] = -40.0;
        let pts = min_max(&t, &y, 0.0, (n - 1) as f64, 500);
        assert!(pts.len() <= 1000);
        assert!(pts.contains(&(12_345.0, 50.0)));
        assert!(pts.contains(&(67_890.0, -40.0)));
        // The points keep their order in time.
        assert!(pts.windows(2).all(|w| w[0].0 < w[1].0));
        // The last sample (t = t1) is in the last column.
        assert!(pts.iter().any(|p| p.0 >= (n - 200) as f64));
    }

    #[test]
    fn a_short_lift_off_shows_in_its_band() {
        let t: Vec<f64> = (0..1000).map(f64::from).collect();
        let mut r = vec![Regime::Contacting; 1000];
        r[500] = Regime::Flying;
        let bands = regime_bands(&t, &r, 0.0, 999.0, 10);
        assert_eq!(bands.len(), 3);
        assert_eq!(bands[1].2, Regime::Flying);
        assert!(bands[1].0 <= 500.0 && 500.0 < bands[1].1);
    }
}
