//! The errors of the multibody model: bad parameters (each names the
//! parameter, as its scene key under `[multibody]` or `quarter_car`, and the
//! constraint it breaks), no static equilibrium within the linkage's reach
//! (with how far the search got), and a run that leaves the reach
//! (`super::simulate` keeps the samples so far in its own error).

/// What is wrong with a [`super::params::MultibodyParams`] or where the
/// static solve fails.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParamsError {
    /// A number outside its range (negative mass, non-positive rate, NaN).
    #[error("{field}: {problem} (got {value})")]
    OutOfRange {
        /// The parameter, e.g. `lower_arm.mass_kg`.
        field: String,
        /// The value given.
        value: f64,
        /// The constraint it breaks, e.g. "must be ≥ 0".
        problem: String,
    },
    /// An inertia tensor that no body can have: not positive definite, or
    /// principal moments that break the triangle inequality.
    #[error("{field}: not a physical inertia tensor: {problem}")]
    Inertia {
        /// The parameter, e.g. `upright.inertia_kg_m2`.
        field: String,
        /// Which condition fails, with the numbers.
        problem: String,
    },
    /// A spring table that is not a strictly increasing function.
    #[error("{field}: {problem}")]
    Table {
        /// `spring.deflection_m` or `spring.force_n`.
        field: String,
        /// Which entry breaks monotonicity or the shape.
        problem: String,
    },
    /// The hardpoints do not make a working linkage.
    #[error("{field}: {problem}")]
    Geometry {
        /// The hardpoint, e.g. `uca_outer_m`.
        field: String,
        /// What is wrong.
        problem: String,
    },
    /// No static equilibrium under gravity within the linkage's reach.
    #[error(
        "{field}: no static equilibrium within the linkage's reach: the search reached wheel travel {reached_travel_m:.6} m with {residual_n:.6e} N of generalized force left ({reason})"
    )]
    NoEquilibrium {
        /// The parameter to change, `spring.free_length_m` (or the spring law).
        field: String,
        /// The furthest wheel travel from the design pose reached, m (bump +).
        reached_travel_m: f64,
        /// The unbalanced generalized force there, N.
        residual_n: f64,
        /// Why it stopped there.
        reason: String,
    },
}

impl ParamsError {
    /// The parameter at fault.
    pub fn field(&self) -> &str {
        match self {
            ParamsError::OutOfRange { field, .. }
            | ParamsError::Inertia { field, .. }
            | ParamsError::Table { field, .. }
            | ParamsError::Geometry { field, .. }
            | ParamsError::NoEquilibrium { field, .. } => field,
        }
    }
}
