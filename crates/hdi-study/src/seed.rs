//! Per-run seeds: SplitMix64 over the run index.

/// SplitMix64's increment, the golden ratio `2^64/φ` (Steele, Lea & Flood 2014).
const GOLDEN_GAMMA: u64 = 0x9E37_79B9_7F4A_7C15;

/// SplitMix64's output function (Steele, Lea & Flood 2014; the constants of
/// Stafford's "Mix13" variant, as in `java.util.SplittableRandom`).
#[must_use]
pub fn splitmix64(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The surface seed of run `index` of a study seeded with `study_seed`: output
/// number `index` (from 0) of the SplitMix64 generator started at `study_seed`,
///
/// ```text
/// seed_i = mix(study_seed + (i + 1) · 0x9E3779B97F4A7C15)   (wrapping)
/// ```
///
/// A pure function of the two numbers: the seed of a run does not depend on
/// the thread count, the shard, or the order runs finish in.
#[must_use]
pub fn run_seed(study_seed: u64, index: usize) -> u64 {
    let i = index as u64;
    splitmix64(study_seed.wrapping_add(i.wrapping_add(1).wrapping_mul(GOLDEN_GAMMA)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn golden_values_of_splitmix64() {
        // The reference SplitMix64 stream from seed 0 (Vigna's splitmix64.c):
        // a change of constants or of the increment shows here.
        assert_eq!(run_seed(0, 0), 0xE220_A839_7B1D_CDAF);
        assert_eq!(run_seed(0, 1), 0x6E78_9E6A_A1B9_65F4);
        assert_eq!(run_seed(0, 2), 0x06C4_5D18_8009_454F);
    }

    #[test]
    fn seeds_differ_across_runs_and_studies() {
        let mut seen = std::collections::HashSet::new();
        for s in [0_u64, 1, 7, u64::MAX] {
            for i in 0..1000 {
                assert!(seen.insert(run_seed(s, i)), "collision at {s}, {i}");
            }
        }
    }
}
