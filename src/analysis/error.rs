//! Errors of the analyses: each names the violated constraint and where.

use std::fmt;

/// Why an analysis could not be carried out.
#[derive(Debug, Clone, PartialEq)]
pub enum AnalysisError {
    /// The model has no quarter-car outputs (body, wheel, tire), which this
    /// analysis needs.
    NoQuarterCarOutputs {
        /// The model's name.
        model: String,
    },
    /// The dynamic stiffness K + S − ω²M + iωC is singular at this frequency
    /// (an undamped resonance hit exactly, or a mechanism).
    SingularDynamicStiffness {
        /// The frequency, Hz.
        frequency_hz: f64,
    },
    /// A matrix that must be symmetric positive definite is not.
    NotPositiveDefinite {
        /// Which matrix, e.g. `"mass M"`.
        matrix: &'static str,
    },
    /// Matrices whose sizes must agree do not.
    DimensionMismatch {
        /// What was compared.
        what: &'static str,
        /// The size expected.
        expected: usize,
        /// The size found.
        found: usize,
    },
    /// A scalar parameter is out of its allowed range.
    InvalidParameter {
        /// The parameter's name.
        name: &'static str,
        /// The constraint it must satisfy, e.g. `"0 < f_min_hz < f_max_hz"`.
        constraint: &'static str,
        /// The value given.
        value: f64,
    },
}

impl fmt::Display for AnalysisError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AnalysisError::NoQuarterCarOutputs { model } => {
                write!(
                    f,
                    "model `{model}` has no quarter-car outputs (body, wheel, tire)"
                )
            }
            AnalysisError::SingularDynamicStiffness { frequency_hz } => {
                write!(
                    f,
                    "dynamic stiffness K + S − ω²M + iωC is singular at {frequency_hz} Hz"
                )
            }
            AnalysisError::NotPositiveDefinite { matrix } => {
                write!(f, "{matrix} must be symmetric positive definite")
            }
            AnalysisError::DimensionMismatch {
                what,
                expected,
                found,
            } => {
                write!(f, "{what}: expected size {expected}, found {found}")
            }
            AnalysisError::InvalidParameter {
                name,
                constraint,
                value,
            } => {
                write!(f, "parameter {name} = {value} must satisfy: {constraint}")
            }
        }
    }
}

impl std::error::Error for AnalysisError {}

/// Checks a grid's range and size: `0 < min < max` (the lower end named
/// `min_name`) and `points ≥ 2`.
pub fn check_grid(
    min_name: &'static str,
    constraint: &'static str,
    min: f64,
    max: f64,
    points: usize,
) -> Result<(), AnalysisError> {
    if !(min > 0.0 && max > min) {
        return Err(AnalysisError::InvalidParameter {
            name: min_name,
            constraint,
            value: min,
        });
    }
    if points < 2 {
        return Err(AnalysisError::InvalidParameter {
            name: "points",
            constraint: "points ≥ 2",
            value: points as f64,
        });
    }
    Ok(())
}
