//! A linear structural model ready for modal and time analysis.
//!
//! Every model — the rigid 2-DOF quarter car (thesis eqs 3.21–3.33), the
//! finite-element double wishbone (Section 3.3.3) and a general plane frame —
//! ends up as the matrices of the equation of motion, thesis eq 3.40:
//!
//! ```text
//! M q̈ + C q̇ + (K + S) q = Q(t),   Q(t) = r · y_g(t)
//! ```
//!
//! with `r` the road-input vector (eq 3.33: `k_t` on the wheel coordinate) and
//! `C = a₁ M + a₂ (K + S)` Rayleigh damping (eq 3.36, with the stiffness the
//! loaded structure actually has, so that each mode keeps the damping ratio of
//! eq 3.37). Units are SI: translations in m, rotations in rad, so the entries
//! of `M` are kg, kg·m or kg·m², those of `K` N/m, N or N·m/rad.

use nalgebra::{DMatrix, DVector};

/// Which formulation produced a model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModelKind {
    /// Rigid links, analytic matrices (thesis Section 3.3.2).
    Rigid,
    /// Plane frame finite elements (thesis Sections 3.2, 3.3.3).
    Frame,
    /// The 3-D multibody corner linearised at its static equilibrium
    /// (issue 18, docs/multibody.md §7, [`crate::multibody::linear_model`]).
    Multibody,
}

impl ModelKind {
    /// The name used in JSON output.
    pub fn as_str(self) -> &'static str {
        match self {
            ModelKind::Rigid => "rigid",
            ModelKind::Frame => "frame",
            ModelKind::Multibody => "multibody",
        }
    }
}

/// Rayleigh (proportional) damping coefficients, thesis eq 3.36.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rayleigh {
    /// Mass-proportional coefficient a₁, 1/s.
    pub a1_per_s: f64,
    /// Stiffness-proportional coefficient a₂, s.
    pub a2_s: f64,
}

impl Rayleigh {
    /// No damping at all.
    pub const NONE: Rayleigh = Rayleigh {
        a1_per_s: 0.0,
        a2_s: 0.0,
    };

    /// Damping ratio of a mode of natural frequency `omega_rad_s`, eq 3.37.
    pub fn ratio_at(&self, omega_rad_s: f64) -> f64 {
        self.a1_per_s / (2.0 * omega_rad_s) + self.a2_s * omega_rad_s / 2.0
    }
}

/// A linear combination of the generalized coordinates, `value = weights · q`.
#[derive(Debug, Clone, PartialEq)]
pub struct Probe {
    /// What the value is, e.g. `"upper"` for the upper link's axial force.
    pub name: String,
    /// One weight per generalized coordinate.
    pub weights: DVector<f64>,
}

impl Probe {
    /// The probe's value for the coordinates `q`.
    pub fn value(&self, q: &DVector<f64>) -> f64 {
        self.weights.dot(q)
    }
}

/// Where the quarter-car quantities live in a model's coordinates.
#[derive(Debug, Clone, PartialEq)]
pub struct QuarterCarOutputs {
    /// Index of the body (sprung mass) vertical displacement, m, up positive.
    pub body_dof: usize,
    /// Index of the wheel (unsprung mass) vertical displacement, m, up positive.
    pub wheel_dof: usize,
    /// Suspension deflection, m: spring-seat displacement minus body
    /// displacement at the spring, positive when the spring is compressed.
    pub suspension_deflection: Probe,
    /// Tire vertical stiffness k_t, N/m; dynamic tire force, N, compression
    /// positive, is `k_t · (y_g − q[wheel_dof])`.
    pub tire_stiffness_n_per_m: f64,
    /// The static wheel load F₀, N, when the tyre is unilateral (it lifts
    /// off instead of pulling): the dynamic tire force is then
    /// max(k_t·s, −F₀). `None`: the linear tyre of the thesis.
    pub tire_static_load_n: Option<f64>,
    /// Tyre damping c_t, N·s/m, between the wheel and the road (0 but for
    /// the multibody's linearisation, `quarter_car.tire_damping_n_s_per_m`):
    /// C gains c_t on the wheel coordinate, the road input c_t·ẏ_g, the
    /// dynamic tire force c_t·(ẏ_g − q̇_w). The linear time integrators do
    /// not take a road velocity and refuse it ([`crate::dynamics::system`]);
    /// the frequency-domain analyses carry it.
    pub tire_damping_n_s_per_m: f64,
    /// Axial force increment of each link, N, tension positive (empty for the
    /// rigid model, whose links carry no elastic axial strain).
    pub link_axial_force_n: Vec<Probe>,
}

/// A model's matrices and what is needed to read results off them.
#[derive(Debug, Clone)]
pub struct Model {
    /// `rigid`, `fe`, `fe_loaded`, or the frame scene's model name.
    pub name: String,
    /// The formulation.
    pub kind: ModelKind,
    /// A readable label for each generalized coordinate.
    pub dof_labels: Vec<String>,
    /// Mass matrix M (eq 3.10 assembled, or eq 3.31).
    pub mass: DMatrix<f64>,
    /// Elastic stiffness matrix K (eq 3.6 assembled, or eq 3.32).
    pub elastic_stiffness: DMatrix<f64>,
    /// Geometric stiffness matrix S from the link axial loads (eq 3.8
    /// assembled); all zeros for an unloaded model.
    pub geometric_stiffness: DMatrix<f64>,
    /// Road-input vector r, N/m: Q(t) = r · y_g(t) (eq 3.33).
    pub road_input_n_per_m: DVector<f64>,
    /// Rayleigh damping of this model.
    pub damping: Rayleigh,
    /// Quarter-car outputs; `None` for a frame with no body or wheel.
    pub outputs: Option<QuarterCarOutputs>,
    /// A damper between body and wheel, stops and a unilateral tyre
    /// ([`crate::dynamics::nonlinear::elements`]); `None` for the thesis'
    /// Rayleigh-damped linear model.
    pub suspension: Option<Box<crate::dynamics::nonlinear::elements::SuspensionElements>>,
}

impl Model {
    /// Number of generalized coordinates.
    pub fn dof_count(&self) -> usize {
        self.mass.nrows()
    }

    /// The stiffness in the equation of motion, K + S (eq 3.41).
    pub fn total_stiffness(&self) -> DMatrix<f64> {
        &self.elastic_stiffness + &self.geometric_stiffness
    }

    /// The damping matrix C = a₁ M + a₂ (K + S) (eq 3.36), plus c·ℓℓᵀ for
    /// a damper of (linear) coefficient c on the suspension line ℓ, plus
    /// the tyre's damping c_t on the wheel coordinate.
    pub fn damping_matrix(&self) -> DMatrix<f64> {
        let mut c = &self.mass * self.damping.a1_per_s + self.total_stiffness() * self.damping.a2_s;
        if let Some(s) = &self.suspension {
            c += &s.line * s.line.transpose() * s.linear_damper_n_s_per_m();
        }
        if let Some(o) = self
            .outputs
            .as_ref()
            .filter(|o| o.tire_damping_n_s_per_m != 0.0)
        {
            c[(o.wheel_dof, o.wheel_dof)] += o.tire_damping_n_s_per_m;
        }
        c
    }

    /// The tyre damping c_t on the wheel coordinate, N·s/m (0 for every
    /// model but the multibody's linearisation).
    pub fn tire_damping_n_s_per_m(&self) -> f64 {
        self.outputs
            .as_ref()
            .map_or(0.0, |o| o.tire_damping_n_s_per_m)
    }

    /// Whether the damping is Rayleigh alone (what the exact integrator and
    /// the Rayleigh ratio curve assume).
    pub fn is_rayleigh_only(&self) -> bool {
        self.suspension
            .as_ref()
            .is_none_or(|s| s.linear_damper_n_s_per_m() == 0.0 && !s.is_nonlinear())
            && self.tire_damping_n_s_per_m() == 0.0
    }

    /// Whether a stop, a unilateral tyre or a damper curve makes the model nonlinear.
    pub fn is_nonlinear(&self) -> bool {
        self.suspension.as_ref().is_some_and(|s| s.is_nonlinear())
    }

    /// The damping ratio of mode `phi` (mass-normalised) of frequency
    /// `omega_rad_s`: eq 3.37 for Rayleigh damping, plus the damper's
    /// diagonal modal term c·(ℓ·φ)²/(2ω) (exact for Rayleigh damping, the
    /// usual proportional-damping estimate with a damper).
    pub fn damping_ratio(&self, omega_rad_s: f64, phi: &DVector<f64>) -> f64 {
        let mut xi = self.damping.ratio_at(omega_rad_s);
        if let Some(s) = &self.suspension {
            let c = s.linear_damper_n_s_per_m();
            if c != 0.0 {
                xi += c * s.line.dot(phi).powi(2) / (2.0 * omega_rad_s);
            }
        }
        if let Some(o) = self
            .outputs
            .as_ref()
            .filter(|o| o.tire_damping_n_s_per_m != 0.0)
        {
            xi += o.tire_damping_n_s_per_m * phi[o.wheel_dof].powi(2) / (2.0 * omega_rad_s);
        }
        xi
    }
}
