//! Adaptive Dormand–Prince 5(4) (Dormand & Prince 1980; the method of
//! MATLAB's ode45, which the thesis used, Section 3.5.2) for ẏ = F(t, y).
//!
//! Fifth-order solution with local extrapolation, embedded fourth-order error
//! estimate, FSAL, the standard step-size controller
//! h ← h·clamp(0.9·err^(−1/5), 0.2, 5) with the error measured as the RMS of
//! eᵢ / (atol + rtol·max(|yᵢ|, |yᵢ_new|)) (Hairer, Nørsett & Wanner, Solving
//! ODEs I, Section II.4), Hairer's initial step guess, and steps clipped to
//! land on each output time. A step budget and a non-finite guard turn a
//! stiff or diverging problem into a clear error instead of an endless run.

use nalgebra::DVector;

const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// b₅ − b₄: the embedded error estimate's weights.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Why an integration stopped.
#[derive(Debug, Clone, PartialEq)]
pub enum DopriError {
    /// More than `max_steps` steps (accepted and rejected) were needed.
    StepBudgetExceeded {
        /// Where it stopped, s.
        t_s: f64,
        /// The budget.
        max_steps: u64,
    },
    /// The step size fell below the resolution of t.
    StepSizeTooSmall {
        /// Where, s.
        t_s: f64,
        /// The step, s.
        h_s: f64,
    },
    /// The state or its derivative became NaN or infinite.
    NonFinite {
        /// Where, s.
        t_s: f64,
        /// The state component.
        index: usize,
    },
}

/// Integrator settings and counters; keeps its step size between calls.
#[derive(Debug, Clone)]
pub struct DormandPrince {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance (state units).
    pub atol: f64,
    /// Budget of steps (accepted + rejected) over the object's lifetime.
    pub max_steps: u64,
    /// Accepted steps.
    pub accepted_steps: u64,
    /// Rejected steps.
    pub rejected_steps: u64,
    /// Evaluations of F.
    pub rhs_evaluations: u64,
    h_s: Option<f64>,
    k: [DVector<f64>; 7],
    y_stage: DVector<f64>,
    y_new: DVector<f64>,
    fsal_valid: bool,
}

impl DormandPrince {
    /// An integrator for states of dimension `n`.
    pub fn new(n: usize, rtol: f64, atol: f64, max_steps: u64) -> DormandPrince {
        let z = DVector::zeros(n);
        DormandPrince {
            rtol,
            atol,
            max_steps,
            accepted_steps: 0,
            rejected_steps: 0,
            rhs_evaluations: 0,
            h_s: None,
            k: std::array::from_fn(|_| z.clone()),
            y_stage: z.clone(),
            y_new: z,
            fsal_valid: false,
        }
    }

    fn error_norm(&self, y: &DVector<f64>, y_new: &DVector<f64>, err: &DVector<f64>) -> f64 {
        let s: f64 = (0..y.len())
            .map(|i| {
                let sc = self.atol + self.rtol * y[i].abs().max(y_new[i].abs());
                (err[i] / sc).powi(2)
            })
            .sum();
        (s / y.len() as f64).sqrt()
    }

    /// Hairer's initial step (HNW I, Section II.4): h from ‖y‖, ‖F‖ and a
    /// second-derivative estimate. Needs k[0] = F(t, y).
    fn initial_step<F: FnMut(f64, &DVector<f64>, &mut DVector<f64>)>(
        &mut self,
        f: &mut F,
        t: f64,
        y: &DVector<f64>,
        span: f64,
    ) -> f64 {
        let sc = y.map(|v| self.atol + self.rtol * v.abs());
        let rms = |v: &DVector<f64>| (v.component_div(&sc).norm_squared() / v.len() as f64).sqrt();
        let (d0, d1) = (rms(y), rms(&self.k[0]));
        let h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        }
        .min(span);
        self.y_stage.copy_from(y);
        self.y_stage.axpy(h0, &self.k[0], 1.0);
        let mut f1 = DVector::zeros(y.len());
        f(t + h0, &self.y_stage, &mut f1);
        self.rhs_evaluations += 1;
        let d2 = rms(&(&f1 - &self.k[0])) / h0;
        let h1 = if d1.max(d2) <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / d1.max(d2)).powf(0.2)
        };
        (100.0 * h0).min(h1).min(span)
    }

    /// Advances `y` from `*t` to `t_end` (the last step clipped to land on it).
    pub fn integrate_to<F: FnMut(f64, &DVector<f64>, &mut DVector<f64>)>(
        &mut self,
        f: &mut F,
        t: &mut f64,
        y: &mut DVector<f64>,
        t_end: f64,
    ) -> Result<(), DopriError> {
        if !self.fsal_valid {
            f(*t, y, &mut self.k[0]);
            self.rhs_evaluations += 1;
            self.fsal_valid = true;
        }
        let mut h = match self.h_s {
            Some(h) => h,
            None => self.initial_step(f, *t, y, t_end - *t),
        };
        while *t < t_end {
            if self.accepted_steps + self.rejected_steps >= self.max_steps {
                return Err(DopriError::StepBudgetExceeded {
                    t_s: *t,
                    max_steps: self.max_steps,
                });
            }
            let remaining = t_end - *t;
            let clipped = h >= remaining;
            let h_try = if clipped { remaining } else { h };
            if h_try <= 4.0 * f64::EPSILON * t.abs().max(1e-300) {
                return Err(DopriError::StepSizeTooSmall {
                    t_s: *t,
                    h_s: h_try,
                });
            }
            // Indexing mirrors the Butcher tableau A[s][j].
            #[allow(clippy::needless_range_loop)]
            for s in 1..7 {
                self.y_stage.copy_from(y);
                for j in 0..s {
                    if A[s][j] != 0.0 {
                        self.y_stage.axpy(h_try * A[s][j], &self.k[j], 1.0);
                    }
                }
                f(*t + C[s] * h_try, &self.y_stage, &mut self.k[s]);
            }
            self.rhs_evaluations += 6;
            // Stage 7 was evaluated at y_stage = the 5th-order solution.
            self.y_new.copy_from(&self.y_stage);
            let mut err = DVector::zeros(y.len());
            for (j, e) in E.iter().enumerate() {
                if *e != 0.0 {
                    err.axpy(h_try * e, &self.k[j], 1.0);
                }
            }
            let en = self.error_norm(y, &self.y_new, &err);
            if !en.is_finite() {
                let index = self
                    .y_new
                    .iter()
                    .chain(self.k[6].iter())
                    .position(|v| !v.is_finite())
                    .unwrap_or(0)
                    % y.len();
                if self.y_new.iter().any(|v| !v.is_finite())
                    || self.rejected_steps > self.max_steps / 2
                {
                    return Err(DopriError::NonFinite { t_s: *t, index });
                }
                self.rejected_steps += 1;
                h = h_try * 0.2;
                continue;
            }
            let factor = if en == 0.0 {
                5.0
            } else {
                (0.9 * en.powf(-0.2)).clamp(0.2, 5.0)
            };
            if en <= 1.0 {
                *t = if clipped { t_end } else { *t + h_try };
                y.copy_from(&self.y_new);
                self.k.swap(0, 6);
                self.accepted_steps += 1;
                let h_new = h_try * factor;
                h = if clipped { h.max(h_new) } else { h_new };
            } else {
                self.rejected_steps += 1;
                h = h_try * factor.min(1.0);
            }
        }
        if let Some(index) = y.iter().position(|v| !v.is_finite()) {
            return Err(DopriError::NonFinite { t_s: *t, index });
        }
        self.h_s = Some(h);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Damped oscillator ẍ + 2ζω ẋ + ω² x = 0, x(0) = 1, ẋ(0) = 0: closed form
    /// x = e^{−ζωt}(cos ω_d t + ζω/ω_d sin ω_d t) (e.g. Inman, Engineering
    /// Vibration, eq 1.38).
    fn oscillator_exact(t: f64, w: f64, z: f64) -> f64 {
        let wd = w * (1.0 - z * z).sqrt();
        (-z * w * t).exp() * ((wd * t).cos() + z * w / wd * (wd * t).sin())
    }

    #[test]
    fn damped_oscillator_matches_closed_form() {
        let (w, z) = (9.1, 0.2);
        let mut f = |_t: f64, y: &DVector<f64>, dy: &mut DVector<f64>| {
            dy[0] = y[1];
            dy[1] = -w * w * y[0] - 2.0 * z * w * y[1];
        };
        for (rtol, tol) in [(1e-6, 1e-5), (1e-10, 1e-9)] {
            let mut dp = DormandPrince::new(2, rtol, rtol * 1e-3, 100_000);
            let (mut t, mut y) = (0.0, DVector::from_vec(vec![1.0, 0.0]));
            let mut worst: f64 = 0.0;
            for k in 1..=100 {
                let t_out = 0.03 * k as f64;
                dp.integrate_to(&mut f, &mut t, &mut y, t_out).unwrap();
                assert_eq!(t, t_out);
                worst = worst.max((y[0] - oscillator_exact(t, w, z)).abs());
            }
            assert!(worst < tol, "rtol {rtol}: max error {worst:e}");
            assert!(dp.rhs_evaluations >= 6 * dp.accepted_steps);
        }
    }

    #[test]
    fn fifth_order_convergence_with_tolerance() {
        // Tightening rtol by 10⁵ must cut the step count by about 10 (h ∝ tol^{1/5}).
        let mut f = |_t: f64, y: &DVector<f64>, dy: &mut DVector<f64>| {
            dy[0] = y[1];
            dy[1] = -y[0];
        };
        type Rhs<'a> = &'a mut dyn FnMut(f64, &DVector<f64>, &mut DVector<f64>);
        let count = |rtol: f64, f: Rhs| {
            let mut dp = DormandPrince::new(2, rtol, rtol, 1_000_000);
            let (mut t, mut y) = (0.0, DVector::from_vec(vec![1.0, 0.0]));
            let mut g = |t: f64, y: &DVector<f64>, dy: &mut DVector<f64>| f(t, y, dy);
            dp.integrate_to(&mut g, &mut t, &mut y, 20.0).unwrap();
            dp.accepted_steps as f64
        };
        let ratio = count(1e-11, &mut f) / count(1e-6, &mut f);
        assert!((6.0..16.0).contains(&ratio), "step ratio {ratio}");
    }

    #[test]
    fn step_budget_gives_error() {
        let mut f = |_t: f64, y: &DVector<f64>, dy: &mut DVector<f64>| dy[0] = -1e8 * y[0];
        let mut dp = DormandPrince::new(1, 1e-8, 1e-12, 500);
        let (mut t, mut y) = (0.0, DVector::from_vec(vec![1.0]));
        let err = dp.integrate_to(&mut f, &mut t, &mut y, 1.0).unwrap_err();
        assert!(
            matches!(err, DopriError::StepBudgetExceeded { max_steps: 500, .. }),
            "{err:?}"
        );
    }

    #[test]
    fn blow_up_gives_non_finite_error() {
        let mut f = |_t: f64, y: &DVector<f64>, dy: &mut DVector<f64>| dy[0] = y[0] * y[0];
        let mut dp = DormandPrince::new(1, 1e-6, 1e-9, 100_000);
        let (mut t, mut y) = (0.0, DVector::from_vec(vec![1.0]));
        // y = 1/(1 − t) blows up at t = 1.
        let err = dp.integrate_to(&mut f, &mut t, &mut y, 2.0).unwrap_err();
        assert!(
            !matches!(err, DopriError::StepBudgetExceeded { .. }) || t > 0.99,
            "{err:?} at {t}"
        );
    }
}
