//! The suspension's nonlinear elements, added to the linear equation of
//! motion M q̈ + C q̇ + (K + S) q = r·y_g (thesis eq 3.40) as a correction
//! force g(q, q̇, y_g):
//!
//! - a damper on the suspension line d = ℓ·q (compression positive) whose
//!   force–velocity law departs from the linear coefficient already in C;
//! - bump and rebound stops on the same line: progressive springs
//!   F = k·e + k₃·e³ once the travel e past the stop is positive;
//! - a unilateral tyre: the tyre force F₀ + k_t·(y_g − q_w) (F₀ the static
//!   wheel load) cannot pull, so the dynamic force k_t·s, s = y_g − q_w, is
//!   replaced by max(k_t·s, −F₀); while it is zero the wheel is airborne.
//!
//! Each element is active when its event value is > 0 (tyre: −total tyre
//! force; bump stop: d − travel; rebound stop: −d − travel); the event
//! integrator freezes which are active between located switching instants.

use super::super::damper::DamperLaw;
use nalgebra::{DMatrix, DVector};

/// One stop: a progressive spring that engages past its travel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stop {
    /// Suspension travel from the static ride position to contact, m (> 0).
    pub travel_m: f64,
    /// Initial rate k, N/m.
    pub rate_n_per_m: f64,
    /// Cubic term k₃, N/m³.
    pub cubic_n_per_m3: f64,
}

impl Stop {
    /// Force (≥ 0) and its slope at penetration `e` (zero when `e ≤ 0`).
    pub fn force_and_slope(&self, e: f64) -> (f64, f64) {
        if e <= 0.0 {
            return (0.0, 0.0);
        }
        (
            self.rate_n_per_m * e + self.cubic_n_per_m3 * e.powi(3),
            self.rate_n_per_m + 3.0 * self.cubic_n_per_m3 * e * e,
        )
    }

    /// Stored energy at penetration `e`, J: k·e²/2 + k₃·e⁴/4.
    pub fn energy(&self, e: f64) -> f64 {
        if e <= 0.0 {
            0.0
        } else {
            0.5 * self.rate_n_per_m * e * e + 0.25 * self.cubic_n_per_m3 * e.powi(4)
        }
    }
}

/// The bump (compression) and rebound (extension) stops.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stops {
    /// Bump stop.
    pub bump: Stop,
    /// Rebound stop.
    pub rebound: Stop,
}

/// A tyre that can lift off.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// The wheel coordinate.
    pub wheel_dof: usize,
    /// Tyre rate k_t, N/m.
    pub tire_rate_n_per_m: f64,
    /// Static wheel load F₀, N: the weight the tyre carries at rest.
    pub static_load_n: f64,
}

impl Contact {
    /// The dynamic tyre force max(k_t·s, −F₀), N, at compression increment `s`.
    pub fn force(&self, s: f64) -> f64 {
        (self.tire_rate_n_per_m * s).max(-self.static_load_n)
    }

    /// The tyre's stored energy at compression increment `s`, J:
    /// ∫₀ˢ max(k_t σ, −F₀) dσ.
    pub fn energy(&self, s: f64) -> f64 {
        let s0 = -self.static_load_n / self.tire_rate_n_per_m;
        let quad = 0.5 * self.tire_rate_n_per_m * s * s;
        if s >= s0 {
            quad
        } else {
            quad - 0.5 * self.tire_rate_n_per_m * (s - s0).powi(2)
        }
    }
}

/// The elements of one model.
#[derive(Debug, Clone, PartialEq)]
pub struct SuspensionElements {
    /// Suspension line ℓ: d = ℓ·q is the deflection the damper and stops
    /// see, compression positive (the model's suspension-deflection probe).
    pub line: DVector<f64>,
    /// The damper law, when a damper is fitted (its linear coefficient is in C).
    pub damper: Option<DamperLaw>,
    /// Bump and rebound stops, when given.
    pub stops: Option<Stops>,
    /// A unilateral tyre, when given; otherwise the tyre is linear (it can pull).
    pub contact: Option<Contact>,
}

/// Which elements are active: tyre lifted, bump stop, rebound stop.
pub type Mode = [bool; 3];

/// Names of the three switching elements, for events.
pub const ELEMENT_NAMES: [&str; 3] = ["tyre", "bump stop", "rebound stop"];

impl SuspensionElements {
    /// The linear damper coefficient added to C, N·s/m (0 without a damper).
    pub fn linear_damper_n_s_per_m(&self) -> f64 {
        self.damper
            .as_ref()
            .map(DamperLaw::linear_coefficient)
            .unwrap_or(0.0)
    }

    /// Whether anything departs from the linear model.
    pub fn is_nonlinear(&self) -> bool {
        self.stops.is_some()
            || self.contact.is_some()
            || self.damper.as_ref().is_some_and(DamperLaw::is_nonlinear)
    }

    /// The event values (active when > 0) at state `q` and road `y`.
    pub fn event_values(&self, q: &DVector<f64>, road_m: f64) -> [f64; 3] {
        let d = self.line.dot(q);
        let tyre = self
            .contact
            .map(|c| -(c.static_load_n + c.tire_rate_n_per_m * (road_m - q[c.wheel_dof])))
            .unwrap_or(-1.0);
        let (bump, rebound) = self
            .stops
            .map(|s| (d - s.bump.travel_m, -d - s.rebound.travel_m))
            .unwrap_or((-1.0, -1.0));
        [tyre, bump, rebound]
    }

    /// The mode the state is in.
    pub fn mode_of(&self, q: &DVector<f64>, road_m: f64) -> Mode {
        self.event_values(q, road_m).map(|v| v > 0.0)
    }

    /// The correction force, as a multiple `a` of the wheel unit vector and a
    /// multiple `b` of the line ℓ: g = a·e_w + b·ℓ. `mode` decides which
    /// elements act (the frozen mode of the event integrator).
    pub fn correction(
        &self,
        q: &DVector<f64>,
        qd: &DVector<f64>,
        road_m: f64,
        mode: Mode,
    ) -> (f64, f64) {
        let mut a = 0.0;
        if let (Some(c), true) = (self.contact, mode[0]) {
            // cancel the linear tyre's pull and apply −F₀ instead
            a = -c.static_load_n - c.tire_rate_n_per_m * (road_m - q[c.wheel_dof]);
        }
        let d = self.line.dot(q);
        let mut b = 0.0;
        if let Some(s) = self.stops {
            if mode[1] {
                b -= s.bump.rate_n_per_m * (d - s.bump.travel_m)
                    + s.bump.cubic_n_per_m3 * (d - s.bump.travel_m).powi(3);
            }
            if mode[2] {
                let e = -d - s.rebound.travel_m;
                b += s.rebound.rate_n_per_m * e + s.rebound.cubic_n_per_m3 * e.powi(3);
            }
        }
        if let Some(law) = self.damper.as_ref().filter(|l| l.is_nonlinear()) {
            let v = self.line.dot(qd);
            b -= law.force_and_slope(v).0 - law.linear_coefficient() * v;
        }
        (a, b)
    }

    /// The correction's Jacobians ∂g/∂q and ∂g/∂q̇ in the mode of the state
    /// (for Newton's method).
    pub fn jacobians(
        &self,
        q: &DVector<f64>,
        qd: &DVector<f64>,
        road_m: f64,
    ) -> (DMatrix<f64>, DMatrix<f64>) {
        let n = q.len();
        let mode = self.mode_of(q, road_m);
        let mut gq = DMatrix::zeros(n, n);
        let mut gv = DMatrix::zeros(n, n);
        if let (Some(c), true) = (self.contact, mode[0]) {
            gq[(c.wheel_dof, c.wheel_dof)] += c.tire_rate_n_per_m;
        }
        let ll = &self.line * self.line.transpose();
        let d = self.line.dot(q);
        if let Some(s) = self.stops {
            let mut slope = 0.0;
            if mode[1] {
                slope += s.bump.force_and_slope(d - s.bump.travel_m).1;
            }
            if mode[2] {
                slope += s.rebound.force_and_slope(-d - s.rebound.travel_m).1;
            }
            gq -= &ll * slope;
        }
        if let Some(law) = self.damper.as_ref().filter(|l| l.is_nonlinear()) {
            let v = self.line.dot(qd);
            gv -= &ll * (law.force_and_slope(v).1 - law.linear_coefficient());
        }
        (gq, gv)
    }

    /// Energy stored in the stops and the tyre beyond the linear model's
    /// ½qᵀKq, J: the stops' energy, and the unilateral tyre's energy minus
    /// the linear tyre's ½k_t s².
    pub fn extra_energy(&self, q: &DVector<f64>, road_m: f64) -> f64 {
        let d = self.line.dot(q);
        let stops = self
            .stops
            .map(|s| s.bump.energy(d - s.bump.travel_m) + s.rebound.energy(-d - s.rebound.travel_m))
            .unwrap_or(0.0);
        let tyre = self
            .contact
            .map(|c| {
                let s = road_m - q[c.wheel_dof];
                c.energy(s) - 0.5 * c.tire_rate_n_per_m * s * s
            })
            .unwrap_or(0.0);
        stops + tyre
    }

    /// Power dissipated by the damper beyond its linear part, W.
    pub fn extra_dissipation(&self, qd: &DVector<f64>) -> f64 {
        match &self.damper {
            Some(law) if law.is_nonlinear() => {
                let v = self.line.dot(qd);
                (law.force_and_slope(v).0 - law.linear_coefficient() * v) * v
            }
            _ => 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_stop_force_deflection_is_as_given() {
        let stop = Stop {
            travel_m: 0.05,
            rate_n_per_m: 2.0e5,
            cubic_n_per_m3: 4.0e8,
        };
        let el = SuspensionElements {
            line: DVector::from_vec(vec![-0.5, 0.5]),
            damper: None,
            stops: Some(Stops {
                bump: stop,
                rebound: Stop {
                    travel_m: 0.08,
                    rate_n_per_m: 1.0e5,
                    cubic_n_per_m3: 0.0,
                },
            }),
            contact: None,
        };
        let zero = DVector::zeros(2);
        for d in [-0.12, -0.09, -0.08, -0.02, 0.0, 0.04, 0.05, 0.06, 0.07, 0.1] {
            // wheel up by 2d, body still: deflection ℓ·q = d
            let q = DVector::from_vec(vec![0.0, 2.0 * d]);
            let mode = el.mode_of(&q, 0.0);
            let (a, b) = el.correction(&q, &zero, 0.0, mode);
            assert_eq!(a, 0.0);
            // the force the line carries, compression positive
            let expected = if d > 0.05 {
                2.0e5 * (d - 0.05) + 4.0e8 * (d - 0.05_f64).powi(3)
            } else if d < -0.08 {
                -1.0e5 * (-0.08 - d)
            } else {
                0.0
            };
            assert!(
                (-b - expected).abs() < 1e-9 * expected.abs().max(1.0),
                "d = {d}: {} vs {expected}",
                -b
            );
        }
    }

    #[test]
    fn unilateral_tyre_force_and_energy() {
        let c = Contact {
            wheel_dof: 1,
            tire_rate_n_per_m: 2.0e5,
            static_load_n: 4000.0,
        };
        assert_eq!(c.force(0.01), 2000.0);
        assert_eq!(c.force(-0.01), -2000.0);
        assert_eq!(c.force(-0.05), -4000.0);
        // below s₀ = −0.02 m the energy grows as F₀·|s| (gravity alone)
        let s0 = -0.02;
        assert!((c.energy(s0) - 0.5 * 2.0e5 * 4e-4).abs() < 1e-9);
        assert!((c.energy(-0.05) - (c.energy(s0) + 4000.0 * 0.03)).abs() < 1e-9);
    }
}
