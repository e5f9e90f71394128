//! The nonlinear time response: a unilateral tyre that lifts
//! off, progressive bump and rebound stops and a piecewise-linear damper
//! ([`elements`]) on top of the linear equation of motion of thesis eq 3.40.
//!
//! - [`event_dopri`]: Dormand–Prince with event location, for the rigid model;
//! - [`newmark_newton`]: Newmark average acceleration with Newton iterations,
//!   for the stiff FE models.
//!
//! Both keep an energy ledger: the work the road does on the tyre, the
//! energy the dampers dissipate, and the energy stored at the start and end
//! (kinetic, elastic, stops, tyre), so that W_in − D = ΔE can be checked.

pub mod elements;
pub mod event_dopri;
pub mod newmark_newton;

#[cfg(test)]
mod tests;

use super::road::{RoadInput, RoadProfile};
use super::simulate::SimulationError;
use super::system::LinearSystem;
use crate::model::Model;
use elements::{Mode, SuspensionElements};
use nalgebra::DVector;

/// Hands a sample to the observer (after the finite check); `true` to stop.
pub type Emit<'a> = dyn FnMut(
        &super::observer::Sample,
        &mut dyn super::observer::Observer,
        &mut super::simulate::RunStats,
    ) -> Result<bool, SimulationError>
    + 'a;

/// One switching instant.
#[derive(Debug, Clone, PartialEq)]
pub struct SwitchEvent {
    /// When, s.
    pub t_s: f64,
    /// Which element: `tyre`, `bump stop` or `rebound stop`.
    pub element: &'static str,
    /// `true` when it became active (tyre: lifted off; stop: engaged).
    pub engaged: bool,
}

/// The energy balance of a run, J.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EnergyLedger {
    /// Work done by the road on the tyre, ∫ F_tyre·ẏ_g dt.
    pub work_in_j: f64,
    /// Energy dissipated by damping, ∫ q̇ᵀCq̇ + (F_d − c·v)·v dt.
    pub dissipated_j: f64,
    /// Stored energy at the start.
    pub stored_start_j: f64,
    /// Stored energy at the end.
    pub stored_end_j: f64,
}

impl EnergyLedger {
    /// W_in − D − ΔE, J (zero for an exact solution).
    pub fn residual_j(&self) -> f64 {
        self.work_in_j - self.dissipated_j - (self.stored_end_j - self.stored_start_j)
    }
}

/// What a nonlinear run found besides its samples.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct NonlinearReport {
    /// Switching instants in time order.
    pub events: Vec<SwitchEvent>,
    /// The energy balance.
    pub energy: EnergyLedger,
}

/// The rate of the road input dy_g/dt, m/s: exact for the sine, bump and
/// step (zero off the step) profiles, a central difference for random roads.
pub fn road_rate(road: &RoadInput, t_s: f64) -> f64 {
    let v = road.speed_m_s;
    let x = v * t_s;
    match &road.profile {
        RoadProfile::Sine {
            wavelength_m,
            amplitude_m,
        } => {
            let k = std::f64::consts::TAU / wavelength_m;
            amplitude_m * k * (k * x).cos() * v
        }
        RoadProfile::Bump {
            length_m,
            height_m,
            start_m,
        } => {
            let s = (x - start_m) / length_m;
            if (0.0..=1.0).contains(&s) {
                let k = std::f64::consts::TAU / length_m;
                0.5 * height_m * k * (std::f64::consts::TAU * s).sin() * v
            } else {
                0.0
            }
        }
        RoadProfile::Step { .. } => 0.0,
        RoadProfile::Random(_) => {
            let dt = 1e-7;
            (road.height_at(t_s + dt) - road.height_at(t_s - dt)) / (2.0 * dt)
        }
    }
}

/// A model ready for the nonlinear integrators.
pub struct Plant<'a> {
    /// Model name, for messages.
    pub model_name: String,
    /// Coordinate labels, for messages.
    pub dof_labels: &'a [String],
    /// Number of coordinates.
    pub n: usize,
    /// The linear part.
    pub sys: &'a LinearSystem,
    /// The nonlinear elements.
    pub elements: &'a SuspensionElements,
    /// The wheel coordinate.
    pub wheel_dof: usize,
    /// Tyre rate k_t, N/m.
    pub tire_rate_n_per_m: f64,
    minv_wheel: DVector<f64>,
    minv_line: DVector<f64>,
}

impl<'a> Plant<'a> {
    /// The plant of `model` (which must have quarter-car outputs and elements).
    pub fn new(model: &'a Model, sys: &'a LinearSystem) -> Result<Plant<'a>, SimulationError> {
        let bad = |reason: &str| SimulationError::InvalidModel {
            model: model.name.clone(),
            reason: reason.into(),
        };
        let outputs = model
            .outputs
            .as_ref()
            .ok_or_else(|| bad("the nonlinear path needs a body and a wheel"))?;
        let elements = model
            .suspension
            .as_deref()
            .ok_or_else(|| bad("it has no suspension elements"))?;
        let n = model.dof_count();
        if elements.line.len() != n {
            return Err(bad("the suspension line does not match the coordinates"));
        }
        let mut e_w = DVector::zeros(n);
        e_w[outputs.wheel_dof] = 1.0;
        Ok(Plant {
            model_name: model.name.clone(),
            dof_labels: &model.dof_labels,
            n,
            sys,
            elements,
            wheel_dof: outputs.wheel_dof,
            tire_rate_n_per_m: outputs.tire_stiffness_n_per_m,
            minv_wheel: sys.mass_cholesky.solve(&e_w),
            minv_line: sys.mass_cholesky.solve(&elements.line),
        })
    }

    /// q̈ of the full equation in `mode`.
    pub fn acceleration(
        &self,
        q: &DVector<f64>,
        qd: &DVector<f64>,
        road_m: f64,
        mode: Mode,
        qdd: &mut DVector<f64>,
    ) {
        self.sys.acceleration(q, qd, road_m, qdd);
        let (a, b) = self.elements.correction(q, qd, road_m, mode);
        qdd.axpy(a, &self.minv_wheel, 1.0);
        qdd.axpy(b, &self.minv_line, 1.0);
    }

    /// The dynamic tyre force, N, compression positive, in `mode`.
    pub fn tyre_force(&self, q: &DVector<f64>, road_m: f64, mode: Mode) -> f64 {
        let s = road_m - q[self.wheel_dof];
        match (self.elements.contact, mode[0]) {
            (Some(c), true) => -c.static_load_n,
            _ => self.tire_rate_n_per_m * s,
        }
    }

    /// The damping power q̇ᵀCq̇ + (F_d − c·v)·v, W.
    pub fn dissipation(&self, qd: &DVector<f64>) -> f64 {
        qd.dot(&(&self.sys.damping * qd)) + self.elements.extra_dissipation(qd)
    }

    /// Stored energy, J: ½q̇ᵀMq̇ + ½qᵀ(K+S)q with the linear tyre's ½k_t q_w²
    /// replaced by the tyre's energy at s = y_g − q_w, plus the stops'.
    pub fn stored_energy(&self, q: &DVector<f64>, qd: &DVector<f64>, road_m: f64) -> f64 {
        let kinetic = 0.5 * qd.dot(&(&self.sys.mass * qd));
        let elastic = 0.5 * q.dot(&(&self.sys.stiffness * q));
        let kt = self.tire_rate_n_per_m;
        let (qw, s) = (q[self.wheel_dof], road_m - q[self.wheel_dof]);
        kinetic + elastic - 0.5 * kt * qw * qw
            + 0.5 * kt * s * s
            + self.elements.extra_energy(q, road_m)
    }

    /// ẏ for the state y = [q; q̇; W_in; D] in `mode`.
    pub fn rhs(
        &self,
        road: &RoadInput,
        mode: Mode,
        t: f64,
        y: &DVector<f64>,
        dy: &mut DVector<f64>,
    ) {
        let n = self.n;
        let q = DVector::from_iterator(n, y.rows(0, n).iter().copied());
        let qd = DVector::from_iterator(n, y.rows(n, n).iter().copied());
        let u = road.height_at(t);
        let mut qdd = DVector::zeros(n);
        self.acceleration(&q, &qd, u, mode, &mut qdd);
        dy.rows_mut(0, n).copy_from(&qd);
        dy.rows_mut(n, n).copy_from(&qdd);
        dy[2 * n] = self.tyre_force(&q, u, mode) * road_rate(road, t);
        dy[2 * n + 1] = self.dissipation(&qd);
    }
}
