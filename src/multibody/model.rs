//! The equations of motion in minimal coordinates q = (z_b, s)
//! (docs/multibody.md §3–4): the mass matrix from the velocity Jacobians,
//! M(s) = Σ Jᵀ diag(m, I) J (eq 10), the quadratic velocity terms from their
//! derivatives along s (eq 11), the generalized forces of gravity, the
//! spring, the damper and its stops along their 3-D lines and the tyre
//! (eqs 12–14), the total energy (eq 15) the conservative model keeps, and
//! the switching elements' event values (eq 30).

use super::error::ParamsError;
use super::motion::{Geometry, Motion};
use super::params::{MultibodyParams, TireContact};
use crate::dynamics::nonlinear::elements::Stop;
use crate::kinematics::follow::Follower;
use nalgebra::{Matrix2, Vector2};

/// The model ready to evaluate: validated parameters, the prepared linkage,
/// the resolved free length.
#[derive(Debug, Clone)]
pub struct Multibody {
    /// The parameters (validated).
    pub params: MultibodyParams,
    /// The linkage and the pivot axes.
    pub geometry: Geometry,
    /// The spring's free length L₀, m.
    pub free_length_m: f64,
    /// Whether L₀ was not given and comes from the design-pose equilibrium (eq 16).
    pub free_length_from_equilibrium: bool,
    /// The damper's length at the static equilibrium, m: where the stops'
    /// travels start.
    pub damper_reference_m: f64,
}

/// Which switching elements are engaged, frozen between events:
/// [tyre in contact, bump stop, rebound stop] ([`ELEMENT_NAMES`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Mode(pub [bool; 3]);

/// The switching elements' names.
pub const ELEMENT_NAMES: [&str; 3] = ["tyre", "bump_stop", "rebound_stop"];

/// The element forces of one state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElementForces {
    /// Spring force along its line, compression + (pushes the ends apart), N.
    pub spring_n: f64,
    /// Spring deflection L₀ − L, m.
    pub spring_deflection_m: f64,
    /// Damper force along its line, compression + , N.
    pub damper_n: f64,
    /// Bump less rebound stop force along the damper's line, compression + , N.
    pub stop_n: f64,
    /// Tyre vertical force, compression + , N.
    pub tire_n: f64,
    /// Tyre deflection u − z_b − s, m.
    pub tire_deflection_m: f64,
    /// The generalized forces Q = (Q_z, Q_s), N (eqs 12–14 with gravity).
    pub generalized_n: Vector2<f64>,
}

/// The road under the tyre at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RoadPoint {
    /// Height above the design road plane, m.
    pub height_m: f64,
    /// Its rate, m/s.
    pub rate_m_per_s: f64,
}

/// Where the exact linkage cannot follow.
#[derive(Debug, Clone, PartialEq)]
pub struct OutOfReach {
    /// The travel asked for, m.
    pub target_m: f64,
    /// The furthest travel reached toward it, m.
    pub reached_m: f64,
    /// The linkage's configuration there.
    pub reached_state: crate::kinematics::solver::State,
    /// Why (the kinematics' diagnosis).
    pub reason: String,
}

/// Solves the linkage at one travel after another, each from the last pose
/// (continuation, docs/kinematics.md §2.3).
#[derive(Debug, Clone)]
pub struct Tracker {
    follower: Follower,
}

impl Tracker {
    /// A tracker at the design pose.
    pub fn new(model: &Multibody) -> Tracker {
        Tracker {
            follower: Follower::new(model.geometry.linkage),
        }
    }

    /// The motion at travel `s`, or why the linkage cannot get there.
    pub fn motion(&mut self, model: &Multibody, s: f64) -> Result<Motion, OutOfReach> {
        let f = self.follower.follow(s);
        if let Some(c) = f.clamp {
            return Err(OutOfReach {
                target_m: c.target_m,
                reached_m: c.reached_m,
                reached_state: f.state,
                reason: c.reason,
            });
        }
        model
            .geometry
            .motion(s, &f.state)
            .ok_or_else(|| OutOfReach {
                target_m: s,
                reached_m: s,
                reached_state: f.state,
                reason: "the constraint Jacobian is singular".into(),
            })
    }
}

impl Multibody {
    /// Validates `params` and resolves the free length (eq 16 where absent).
    pub fn new(params: &MultibodyParams) -> Result<Multibody, ParamsError> {
        params.validate()?;
        let geometry = Geometry::new(params);
        let mut model = Multibody {
            params: params.clone(),
            geometry,
            free_length_m: 0.0,
            free_length_from_equilibrium: params.spring.free_length_m.is_none(),
            damper_reference_m: (params.corner.damper_upper - params.corner.damper_lower).norm(),
        };
        model.free_length_m = match params.spring.free_length_m {
            Some(l0) => l0,
            None => {
                let m = model
                    .geometry
                    .motion(0.0, &crate::kinematics::solver::State::design())
                    .ok_or_else(|| ParamsError::Geometry {
                        field: "corner".into(),
                        problem: "the constraint Jacobian is singular at design".into(),
                    })?;
                let force = model.design_spring_force_n(&m);
                m.spring.length_m + params.spring.law.deflection_for_m(force)
            }
        };
        if params.stops.is_some() {
            // the stops' travels start at the equilibrium (they are clear of it)
            let eq = super::statics::static_equilibrium(&model)?;
            model.damper_reference_m = eq.motion.damper.length_m;
        }
        Ok(model)
    }

    /// The spring force that holds the design pose in equilibrium under
    /// gravity with the tyre carrying the whole weight (eq 16).
    fn design_spring_force_n(&self, m: &Motion) -> f64 {
        let g = self.params.gravity_m_s2;
        let lifted: f64 = m.parts.iter().map(|p| p.mass_kg * p.com.v.z).sum();
        g * (lifted - self.total_mass_kg()) / m.spring.rate
    }

    /// Body + arms + upright, kg.
    pub fn total_mass_kg(&self) -> f64 {
        let p = &self.params;
        p.body_mass_kg + p.lower_arm.mass_kg + p.upper_arm.mass_kg + p.upright.mass_kg
    }

    /// A tracker of the linkage at the design pose.
    pub fn tracker(&self) -> Tracker {
        Tracker::new(self)
    }

    /// The motion at travel `s` solved from the design pose.
    pub fn motion_at(&self, s: f64) -> Result<Motion, OutOfReach> {
        self.tracker().motion(self, s)
    }

    /// The mass matrix M(s) = Σ m J_vᵀJ_v + J_ωᵀ I J_ω (eq 10), with
    /// J_v = [ẑ, p′] and J_ω = [0, w] for each part and J_v = [ẑ, 0] for the body.
    pub fn mass_matrix(&self, m: &Motion) -> Matrix2<f64> {
        let mut mm = Matrix2::zeros();
        mm[(0, 0)] = self.total_mass_kg();
        for p in &m.parts {
            let v = p.com.v;
            mm[(0, 1)] += p.mass_kg * v.z;
            mm[(1, 1)] += p.mass_kg * v.norm_squared() + p.w.dot(&(p.inertia * p.w));
        }
        mm[(1, 0)] = mm[(0, 1)];
        mm
    }

    /// The quadratic velocity terms h = ṡ²·(Σ m a_z, Σ m p′·p″ + wᵀ I w′)
    /// (eq 11; the gyroscopic ω×Iω projects to zero on a single axis w).
    pub fn velocity_terms(&self, m: &Motion, sd: f64) -> Vector2<f64> {
        let mut h = Vector2::zeros();
        for p in &m.parts {
            h[0] += p.mass_kg * p.com.a.z;
            h[1] += p.mass_kg * p.com.v.dot(&p.com.a) + p.w.dot(&(p.inertia * p.wd));
        }
        h * (sd * sd)
    }

    /// The element forces and generalized forces at q, q̇ (eqs 12–14), the
    /// switching elements (tyre contact, stops) decided by the state.
    pub fn forces(
        &self,
        m: &Motion,
        q: &Vector2<f64>,
        qd: &Vector2<f64>,
        road: &RoadPoint,
    ) -> ElementForces {
        self.forces_in_mode(m, q, qd, road, None)
    }

    /// The tyre's compression and its force as a linear spring-damper.
    fn tire_linear(&self, q: &Vector2<f64>, qd: &Vector2<f64>, road: &RoadPoint) -> (f64, f64) {
        let p = &self.params;
        let delta = road.height_m - q[0] - q[1];
        let rate = road.rate_m_per_s - qd[0] - qd[1];
        (
            delta,
            p.tire_rate_n_per_m * delta + p.tire_damping_n_s_per_m * rate,
        )
    }

    /// The event value of the unilateral contact (eq 30),
    /// P = min(k_t δ_t, k_t δ_t + c_t δ̇_t), N: the tyre presses on the road
    /// where P > 0 (compressed and pushing), it lifts off where the linear
    /// force would pull, and lands where it is compressed and pushes again.
    pub fn contact_value(&self, q: &Vector2<f64>, qd: &Vector2<f64>, road: &RoadPoint) -> f64 {
        let (delta, force) = self.tire_linear(q, qd, road);
        (self.params.tire_rate_n_per_m * delta).min(force)
    }

    /// The event values of the switching elements (eq 30), each engaged
    /// where its value is positive: the tyre's P (always 1 for the linear contact), the bump stop's
    /// penetration e_b = (L_d* − L_d) − travel, the rebound stop's
    /// e_r = (L_d − L_d*) − travel (L_d* the damper's length at rest; −1
    /// without stops).
    pub fn event_values(
        &self,
        m: &Motion,
        q: &Vector2<f64>,
        qd: &Vector2<f64>,
        road: &RoadPoint,
    ) -> [f64; 3] {
        let tire = match self.params.tire_contact {
            TireContact::Linear => 1.0,
            TireContact::Unilateral => self.contact_value(q, qd, road),
        };
        let compression = self.damper_reference_m - m.damper.length_m;
        match &self.params.stops {
            Some(st) => [
                tire,
                compression - st.bump.travel_m,
                -compression - st.rebound.travel_m,
            ],
            None => [tire, -1.0, -1.0],
        }
    }

    /// The elements engaged at a state.
    pub fn mode_at(
        &self,
        m: &Motion,
        q: &Vector2<f64>,
        qd: &Vector2<f64>,
        road: &RoadPoint,
    ) -> Mode {
        let v = self.event_values(m, q, qd, road);
        Mode([v[0] > 0.0, v[1] > 0.0, v[2] > 0.0])
    }

    /// As [`Multibody::forces`] with the switching elements frozen
    /// (`Some(mode)`: an engaged element's force law holds even a little past
    /// its switching point, a disengaged one gives nothing), so that each
    /// stretch between events is smooth.
    pub fn forces_in_mode(
        &self,
        m: &Motion,
        q: &Vector2<f64>,
        qd: &Vector2<f64>,
        road: &RoadPoint,
        mode: Option<Mode>,
    ) -> ElementForces {
        let p = &self.params;
        let g = p.gravity_m_s2;
        let spring_deflection_m = self.free_length_m - m.spring.length_m;
        let spring_n = p.spring.law.force_n(spring_deflection_m);
        // the damper's compression speed −L̇ = −L′ṡ
        let damper_n = p.damper.force_and_slope(-m.damper.rate * qd[1]).0;
        let (tire_deflection_m, linear) = self.tire_linear(q, qd, road);
        let tire_n = match p.tire_contact {
            TireContact::Linear => linear,
            TireContact::Unilateral => match mode {
                Some(Mode([true, ..])) => linear,
                Some(_) => 0.0,
                None if tire_deflection_m > 0.0 => linear.max(0.0),
                None => 0.0,
            },
        };
        let stop_n = match &p.stops {
            None => 0.0,
            Some(st) => {
                let v = self.event_values(m, q, qd, road);
                let law = |stop: &Stop, e: f64, on: Option<bool>| match on {
                    Some(true) => stop.rate_n_per_m * e + stop.cubic_n_per_m3 * e.powi(3),
                    Some(false) => 0.0,
                    None => stop.force_and_slope(e).0,
                };
                // bump pushes the ends apart, rebound pulls them together
                law(&st.bump, v[1], mode.map(|md| md.0[1]))
                    - law(&st.rebound, v[2], mode.map(|md| md.0[2]))
            }
        };
        let lifted: f64 = m.parts.iter().map(|p| p.mass_kg * p.com.v.z).sum();
        let generalized_n = Vector2::new(
            -g * self.total_mass_kg() + tire_n,
            -g * lifted + tire_n + spring_n * m.spring.rate + (damper_n + stop_n) * m.damper.rate,
        );
        ElementForces {
            spring_n,
            spring_deflection_m,
            damper_n,
            stop_n,
            tire_n,
            tire_deflection_m,
            generalized_n,
        }
    }

    /// q̈ = M⁻¹(Q − h) (eq 17); `None` where M is singular.
    pub fn acceleration(&self, m: &Motion, f: &ElementForces, sd: f64) -> Option<Vector2<f64>> {
        self.mass_matrix(m)
            .lu()
            .solve(&(f.generalized_n - self.velocity_terms(m, sd)))
    }

    /// The total energy E = ½q̇ᵀMq̇ + V_g + V_spring + V_tyre (eq 15), J:
    /// gravity from the design pose at z_b = 0, the tyre's energy only while
    /// it is compressed when the contact is unilateral.
    pub fn energy_j(&self, m: &Motion, q: &Vector2<f64>, qd: &Vector2<f64>, road_m: f64) -> f64 {
        let p = &self.params;
        let kinetic = 0.5 * qd.dot(&(self.mass_matrix(m) * qd));
        let design_z = [p.lower_arm.com_m.z, p.upper_arm.com_m.z, p.upright.com_m.z];
        let gravity = p.gravity_m_s2
            * (self.total_mass_kg() * q[0]
                + m.parts
                    .iter()
                    .zip(design_z)
                    .map(|(pm, z0)| pm.mass_kg * (pm.com.p.z - z0))
                    .sum::<f64>());
        let spring = p
            .spring
            .law
            .energy_j(self.free_length_m - m.spring.length_m);
        let stops = match &p.stops {
            Some(st) => {
                let v = self.event_values(m, q, qd, &RoadPoint::default());
                st.bump.energy(v[1]) + st.rebound.energy(v[2])
            }
            None => 0.0,
        };
        let dt = road_m - q[0] - q[1];
        let tire = match p.tire_contact {
            TireContact::Unilateral if dt <= 0.0 => 0.0,
            _ => 0.5 * p.tire_rate_n_per_m * dt * dt,
        };
        kinetic + gravity + spring + stops + tire
    }
}
