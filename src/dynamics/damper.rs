//! A suspension damper between body and wheel: its force–velocity law,
//! linear (F = c·v) or piecewise linear through the origin with separate
//! bump (compression) and rebound (extension) branches, so that digressive
//! curves can be given. Velocities are of the damper itself (the rate of the
//! suspension deflection, compression positive); force resists the motion.
//! Beyond the last point of a table the last segment's slope continues.

/// One branch of a damper table: damper speeds (> 0, increasing) and the
/// forces there (≥ 0); the origin (0, 0) is implied.
#[derive(Debug, Clone, PartialEq)]
pub struct DamperBranch {
    /// Damper speeds, m/s, strictly increasing, all > 0.
    pub velocity_m_s: Vec<f64>,
    /// Forces at those speeds, N, ≥ 0.
    pub force_n: Vec<f64>,
}

impl DamperBranch {
    /// The force at speed `v ≥ 0` and the slope dF/dv there (right slope at
    /// a breakpoint).
    pub fn force_and_slope(&self, v: f64) -> (f64, f64) {
        let (mut v0, mut f0) = (0.0, 0.0);
        let n = self.velocity_m_s.len();
        for i in 0..n {
            let (v1, f1) = (self.velocity_m_s[i], self.force_n[i]);
            let slope = (f1 - f0) / (v1 - v0);
            if v < v1 || i + 1 == n {
                return (f0 + slope * (v - v0), slope);
            }
            (v0, f0) = (v1, f1);
        }
        (0.0, 0.0)
    }

    /// The slope of the first segment, N·s/m.
    pub fn initial_slope(&self) -> f64 {
        self.force_n[0] / self.velocity_m_s[0]
    }
}

/// The damper's force–velocity law.
#[derive(Debug, Clone, PartialEq)]
pub enum DamperLaw {
    /// F = c·v, c in N·s/m.
    Linear(f64),
    /// Piecewise linear: `bump` for v > 0 (compression), `rebound` for v < 0.
    Table {
        /// Compression branch.
        bump: DamperBranch,
        /// Extension branch (speeds and forces as magnitudes).
        rebound: DamperBranch,
    },
}

impl DamperLaw {
    /// Damper force F(v), N (positive resists compression), and dF/dv.
    pub fn force_and_slope(&self, v: f64) -> (f64, f64) {
        match self {
            DamperLaw::Linear(c) => (c * v, *c),
            DamperLaw::Table { bump, rebound } => {
                if v >= 0.0 {
                    bump.force_and_slope(v)
                } else {
                    let (f, s) = rebound.force_and_slope(-v);
                    (-f, s)
                }
            }
        }
    }

    /// The coefficient the linear analyses use, N·s/m: `c` itself, or for a
    /// table the mean of the bump and rebound slopes at the origin.
    pub fn linear_coefficient(&self) -> f64 {
        match self {
            DamperLaw::Linear(c) => *c,
            DamperLaw::Table { bump, rebound } => {
                0.5 * (bump.initial_slope() + rebound.initial_slope())
            }
        }
    }

    /// Whether the force departs from `linear_coefficient() · v` anywhere.
    pub fn is_nonlinear(&self) -> bool {
        match self {
            DamperLaw::Linear(_) => false,
            DamperLaw::Table { bump, rebound } => {
                let c = self.linear_coefficient();
                [bump, rebound].iter().any(|b| {
                    b.velocity_m_s
                        .iter()
                        .zip(&b.force_n)
                        .any(|(v, f)| (f - c * v).abs() > 1e-12 * f.abs().max(1.0))
                })
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn digressive() -> DamperLaw {
        DamperLaw::Table {
            bump: DamperBranch {
                velocity_m_s: vec![0.1, 0.5],
                force_n: vec![400.0, 800.0],
            },
            rebound: DamperBranch {
                velocity_m_s: vec![0.1, 0.5],
                force_n: vec![1000.0, 2000.0],
            },
        }
    }

    #[test]
    fn table_interpolates_between_points_and_extrapolates_the_last_slope() {
        let d = digressive();
        // first segment 4000 N·s/m, second (800 − 400)/0.4 = 1000 N·s/m
        assert_eq!(d.force_and_slope(0.05), (200.0, 4000.0));
        assert!((d.force_and_slope(0.3).0 - 600.0).abs() < 1e-9);
        assert!((d.force_and_slope(1.5).0 - 1800.0).abs() < 1e-9);
        // rebound: 10 000 then 2500 N·s/m, force opposes extension
        assert!((d.force_and_slope(-0.05).0 + 500.0).abs() < 1e-9);
        assert!((d.force_and_slope(-0.3).0 + 1500.0).abs() < 1e-9);
        assert_eq!(d.linear_coefficient(), 7000.0);
        assert!(d.is_nonlinear());
    }

    #[test]
    fn a_table_on_one_line_is_linear() {
        let b = DamperBranch {
            velocity_m_s: vec![0.2, 1.0],
            force_n: vec![300.0, 1500.0],
        };
        let d = DamperLaw::Table {
            bump: b.clone(),
            rebound: b,
        };
        assert!(!d.is_nonlinear());
        assert_eq!(d.linear_coefficient(), 1500.0);
    }
}
