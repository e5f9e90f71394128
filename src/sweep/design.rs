//! Which parameter values each variant gets: a full grid (the Cartesian
//! product of the axes, the first axis varying slowest, each axis N points
//! evenly spaced with both ends) or a Latin hypercube (McKay, Beckman &
//! Conover 1979): N variants, each axis cut into N equal strata, each stratum
//! of each axis used by exactly one variant, the point placed uniformly at
//! random inside its stratum. Both are a pure function of the variant id, so
//! any shard computes its own variants alone.

use super::spec::Axis;
use rand::SeedableRng;
use rand::seq::SliceRandom;

/// A design over a list of axes.
#[derive(Debug, Clone, PartialEq)]
pub enum Design {
    /// The full grid.
    Grid {
        /// The axes, each with its point count.
        axes: Vec<Axis>,
    },
    /// A Latin hypercube of `samples` variants.
    Lhs {
        /// The axes (no point counts).
        axes: Vec<Axis>,
        /// Number of variants = strata per axis.
        samples: usize,
        /// The random seed.
        seed: u64,
        /// Per axis, variant id → stratum (a permutation of 0..samples).
        strata: Vec<Vec<u32>>,
    },
}

/// The most variants one sweep may have.
pub const MAX_VARIANTS: u64 = 1 << 40;

/// The most samples of a Latin hypercube (its strata are kept in memory).
pub const MAX_LHS_SAMPLES: usize = 100_000_000;

impl Design {
    /// A grid over `axes` (each with a point count); errors if it is too large.
    pub fn grid(axes: Vec<Axis>) -> Result<Design, String> {
        let mut total: u64 = 1;
        for a in &axes {
            let n = a.points.expect("grid axes have counts") as u64;
            total = total
                .checked_mul(n)
                .filter(|&t| t <= MAX_VARIANTS)
                .ok_or_else(|| format!("--vary: the grid has more than {MAX_VARIANTS} variants"))?;
        }
        Ok(Design::Grid { axes })
    }

    /// A Latin hypercube of `samples` variants over `axes`, drawn from `seed`.
    pub fn lhs(axes: Vec<Axis>, samples: usize, seed: u64) -> Result<Design, String> {
        if samples == 0 || samples > MAX_LHS_SAMPLES {
            return Err(format!(
                "--lhs: must be a whole number in [1, {MAX_LHS_SAMPLES}], got {samples}"
            ));
        }
        let strata = (0..axes.len())
            .map(|i| {
                let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(mix(seed, i as u64, 0));
                let mut p: Vec<u32> = (0..samples as u32).collect();
                p.shuffle(&mut rng);
                p
            })
            .collect();
        Ok(Design::Lhs {
            axes,
            samples,
            seed,
            strata,
        })
    }

    /// The axes.
    pub fn axes(&self) -> &[Axis] {
        match self {
            Design::Grid { axes } | Design::Lhs { axes, .. } => axes,
        }
    }

    /// Number of variants.
    pub fn variants(&self) -> u64 {
        match self {
            Design::Grid { axes } => axes.iter().map(|a| a.points.unwrap_or(1) as u64).product(),
            Design::Lhs { samples, .. } => *samples as u64,
        }
    }

    /// The parameter values of variant `id` (< [`Design::variants`]), one per axis.
    pub fn values(&self, id: u64) -> Vec<f64> {
        match self {
            Design::Grid { axes } => {
                let mut rest = id;
                let mut out = vec![0.0; axes.len()];
                for (i, a) in axes.iter().enumerate().rev() {
                    let n = a.points.unwrap_or(1) as u64;
                    let k = rest % n;
                    rest /= n;
                    let v = if n == 1 {
                        a.start
                    } else {
                        a.start + (a.stop - a.start) * k as f64 / (n - 1) as f64
                    };
                    out[i] = a.stored(v);
                }
                out
            }
            Design::Lhs {
                axes,
                samples,
                seed,
                strata,
            } => axes
                .iter()
                .enumerate()
                .map(|(i, a)| {
                    let u = unit(mix(*seed, i as u64, id + 1));
                    let s = strata[i][id as usize] as f64;
                    a.stored(a.start + (a.stop - a.start) * (s + u) / *samples as f64)
                })
                .collect(),
        }
    }

    /// The design's description for the sweep hash.
    pub fn canonical(&self) -> String {
        let axes: Vec<String> = self.axes().iter().map(Axis::canonical).collect();
        match self {
            Design::Grid { .. } => format!("grid {}", axes.join(" ")),
            Design::Lhs { samples, seed, .. } => {
                format!("lhs {samples} seed {seed} {}", axes.join(" "))
            }
        }
    }
}

/// SplitMix64 of three words: a well-mixed 64-bit value.
fn mix(a: u64, b: u64, c: u64) -> u64 {
    let mut z = a
        .wrapping_mul(0x9E37_79B9_7F4A_7C15)
        .wrapping_add(b.wrapping_mul(0xBF58_476D_1CE4_E5B9))
        .wrapping_add(c.wrapping_mul(0x94D0_49BB_1331_11EB))
        .wrapping_add(0x2545_F491_4F6C_DD1D);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A value in [0, 1) from 53 bits of `x`.
fn unit(x: u64) -> f64 {
    (x >> 11) as f64 / (1u64 << 53) as f64
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::spec::parse_axis;

    #[test]
    fn grid_is_the_cartesian_product_first_axis_slowest() {
        let d = Design::grid(vec![
            parse_axis("a=0:1:3", false).unwrap(),
            parse_axis("b=10:20:2", false).unwrap(),
        ])
        .unwrap();
        assert_eq!(d.variants(), 6);
        let all: Vec<Vec<f64>> = (0..6).map(|i| d.values(i)).collect();
        assert_eq!(
            all,
            vec![
                vec![0.0, 10.0],
                vec![0.0, 20.0],
                vec![0.5, 10.0],
                vec![0.5, 20.0],
                vec![1.0, 10.0],
                vec![1.0, 20.0]
            ]
        );
    }

    /// Each stratum [start + k·Δ/N, start + (k+1)·Δ/N) of each axis holds
    /// exactly one variant.
    #[test]
    fn latin_hypercube_hits_each_stratum_of_each_axis_once() {
        let n = 257;
        let d = Design::lhs(
            vec![
                parse_axis("a=0:1", true).unwrap(),
                parse_axis("b=-5:3", true).unwrap(),
                parse_axis("c=100:101", true).unwrap(),
            ],
            n,
            42,
        )
        .unwrap();
        for (i, a) in d.axes().iter().enumerate() {
            let mut hits = vec![0; n];
            for id in 0..n as u64 {
                let v = d.values(id)[i];
                let k = ((v - a.start) / (a.stop - a.start) * n as f64).floor() as usize;
                hits[k] += 1;
            }
            assert!(hits.iter().all(|&h| h == 1), "axis {}", a.key);
        }
        // Another seed gives another design; the same seed the same one.
        let again = Design::lhs(d.axes().to_vec(), n, 42).unwrap();
        let other = Design::lhs(d.axes().to_vec(), n, 43).unwrap();
        assert_eq!(d.values(7), again.values(7));
        assert_ne!(d.values(7), other.values(7));
    }
}
