//! The spring's force law along its line (docs/multibody.md §4, eq 12):
//! a linear coil rate, or a piecewise-linear force–deflection table
//! (deflection = free length − length, compression positive; force > 0
//! pushes the ends apart; beyond the table the end slopes continue), with its
//! rate, its stored energy (for the energy balance) and its inverse (the
//! deflection that carries a given force, for the free length that puts the
//! design pose in equilibrium).

use super::error::ParamsError;

/// How the spring's force depends on its deflection δ = L₀ − L.
#[derive(Debug, Clone, PartialEq)]
pub enum SpringLaw {
    /// F = k·δ.
    Linear {
        /// Coil rate k, N/m (> 0).
        rate_n_per_m: f64,
    },
    /// Piecewise linear through the points; the first and last slopes
    /// continue beyond the ends.
    Table {
        /// Deflections, m, strictly increasing (at least two).
        deflection_m: Vec<f64>,
        /// Forces, N, strictly increasing.
        force_n: Vec<f64>,
    },
}

impl SpringLaw {
    /// Checks the law: a positive rate, or a table of at least two finite
    /// points, both columns strictly increasing.
    pub fn validate(&self) -> Result<(), ParamsError> {
        match self {
            SpringLaw::Linear { rate_n_per_m } => {
                if !(rate_n_per_m.is_finite() && *rate_n_per_m > 0.0) {
                    return Err(ParamsError::OutOfRange {
                        field: "spring.rate_n_per_m".into(),
                        value: *rate_n_per_m,
                        problem: "the coil rate must be a finite number > 0".into(),
                    });
                }
            }
            SpringLaw::Table {
                deflection_m,
                force_n,
            } => {
                if deflection_m.len() != force_n.len() {
                    return Err(ParamsError::Table {
                        field: "spring.force_n".into(),
                        problem: format!(
                            "the table has {} deflections but {} forces: they must pair up",
                            deflection_m.len(),
                            force_n.len()
                        ),
                    });
                }
                if deflection_m.len() < 2 {
                    return Err(ParamsError::Table {
                        field: "spring.deflection_m".into(),
                        problem: format!(
                            "the table needs at least two points, got {}",
                            deflection_m.len()
                        ),
                    });
                }
                for (name, col) in [
                    ("spring.deflection_m", deflection_m),
                    ("spring.force_n", force_n),
                ] {
                    if let Some(i) = col.iter().position(|v| !v.is_finite()) {
                        return Err(ParamsError::Table {
                            field: name.into(),
                            problem: format!("entry {i} is not a finite number ({})", col[i]),
                        });
                    }
                    if let Some(i) = (1..col.len()).find(|&i| col[i] <= col[i - 1]) {
                        return Err(ParamsError::Table {
                            field: name.into(),
                            problem: format!(
                                "not monotonic: entry {i} ({}) must be greater than entry {} ({}); the force must rise strictly with the deflection",
                                col[i],
                                i - 1,
                                col[i - 1]
                            ),
                        });
                    }
                }
            }
        }
        Ok(())
    }

    /// The segment of the table holding δ (the end ones beyond the table).
    fn segment(d: &[f64], delta: f64) -> usize {
        let n = d.len();
        let mut i = 0;
        while i + 2 < n && delta > d[i + 1] {
            i += 1;
        }
        i
    }

    /// The force at deflection δ, N.
    pub fn force_n(&self, delta_m: f64) -> f64 {
        match self {
            SpringLaw::Linear { rate_n_per_m } => rate_n_per_m * delta_m,
            SpringLaw::Table {
                deflection_m: d,
                force_n: f,
            } => {
                let i = Self::segment(d, delta_m);
                let slope = (f[i + 1] - f[i]) / (d[i + 1] - d[i]);
                f[i] + slope * (delta_m - d[i])
            }
        }
    }

    /// The rate dF/dδ at δ, N/m (the slope of the segment holding δ; at a
    /// table point, the segment below it).
    pub fn rate_n_per_m(&self, delta_m: f64) -> f64 {
        match self {
            SpringLaw::Linear { rate_n_per_m } => *rate_n_per_m,
            SpringLaw::Table {
                deflection_m: d,
                force_n: f,
            } => {
                let i = Self::segment(d, delta_m);
                (f[i + 1] - f[i]) / (d[i + 1] - d[i])
            }
        }
    }

    /// The energy stored from δ = 0 to δ, ∫₀^δ F dδ, J (the exact integral
    /// of the piecewise-linear force).
    pub fn energy_j(&self, delta_m: f64) -> f64 {
        match self {
            SpringLaw::Linear { rate_n_per_m } => 0.5 * rate_n_per_m * delta_m * delta_m,
            SpringLaw::Table {
                deflection_m: d, ..
            } => {
                // ∫ over [a, b] of the piecewise-linear F, split at the table points
                let (a, b, sign) = if delta_m >= 0.0 {
                    (0.0, delta_m, 1.0)
                } else {
                    (delta_m, 0.0, -1.0)
                };
                let mut cuts: Vec<f64> = vec![a];
                cuts.extend(d.iter().copied().filter(|x| *x > a && *x < b));
                cuts.push(b);
                let trapezoids: f64 = cuts
                    .windows(2)
                    .map(|w| 0.5 * (self.force_n(w[0]) + self.force_n(w[1])) * (w[1] - w[0]))
                    .sum();
                sign * trapezoids
            }
        }
    }

    /// The deflection that carries `force_n` (the law is strictly increasing).
    pub fn deflection_for_m(&self, force_n: f64) -> f64 {
        match self {
            SpringLaw::Linear { rate_n_per_m } => force_n / rate_n_per_m,
            SpringLaw::Table {
                deflection_m: d,
                force_n: f,
            } => {
                let n = f.len();
                let mut i = 0;
                while i + 2 < n && force_n > f[i + 1] {
                    i += 1;
                }
                let slope = (f[i + 1] - f[i]) / (d[i + 1] - d[i]);
                d[i] + (force_n - f[i]) / slope
            }
        }
    }
}
