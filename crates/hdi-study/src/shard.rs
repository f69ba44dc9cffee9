//! `K/N` shards of a study, for a cluster's job array.

use crate::StudyError;
use std::fmt;
use std::str::FromStr;

/// Shard `K/N` of a study: the runs whose `index % N == K`.
///
/// `Shard::from_str("3/8")` for a job array's task 3 of 8; [`Shard::ALL`]
/// (`0/1`) is every run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Shard {
    k: usize,
    n: usize,
}

impl Shard {
    /// The whole study, `0/1`.
    pub const ALL: Shard = Shard { k: 0, n: 1 };

    /// Shard `k` of `n`.
    ///
    /// # Errors
    ///
    /// [`StudyError::Shard`] unless `n >= 1` and `k < n`.
    pub fn new(k: usize, n: usize) -> Result<Shard, StudyError> {
        if n == 0 || k >= n {
            Err(StudyError::Shard {
                shard: format!("{k}/{n}"),
            })
        } else {
            Ok(Shard { k, n })
        }
    }

    /// `K`.
    #[must_use]
    pub fn k(&self) -> usize {
        self.k
    }

    /// `N`.
    #[must_use]
    pub fn n(&self) -> usize {
        self.n
    }

    /// Whether run `index` belongs to this shard.
    #[must_use]
    pub fn contains(&self, index: usize) -> bool {
        index % self.n == self.k
    }
}

impl Default for Shard {
    fn default() -> Self {
        Shard::ALL
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.k, self.n)
    }
}

impl FromStr for Shard {
    type Err = StudyError;

    /// Parses `K/N`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let bad = || StudyError::Shard {
            shard: s.to_string(),
        };
        let (k, n) = s.split_once('/').ok_or_else(bad)?;
        let k = k.trim().parse().map_err(|_| bad())?;
        let n = n.trim().parse().map_err(|_| bad())?;
        Shard::new(k, n).map_err(|_| bad())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_rejects() {
        let s: Shard = "2/5".parse().unwrap();
        assert_eq!((s.k(), s.n()), (2, 5));
        assert!(s.contains(7) && !s.contains(8));
        for bad in ["5/5", "1/0", "x/2", "3", "-1/2"] {
            assert!(
                matches!(bad.parse::<Shard>(), Err(StudyError::Shard { .. })),
                "{bad}"
            );
        }
        assert_eq!(
            "3/0".parse::<Shard>().unwrap_err().to_string(),
            "invalid shard `3/0`: need K/N with N >= 1 and 0 <= K < N"
        );
    }
}
