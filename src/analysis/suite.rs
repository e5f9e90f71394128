//! The whole set of analyses of one wishbone scene at the defaults of the
//! analysis commands (`frf`, `speed-map`, `load-sweep`, `comfort`): what
//! `wishbone run` shows beside the time response. Plain results, no viewer
//! types; the constants here are the commands' defaults too.
//!
//! | part | grid |
//! |---|---|
//! | frequency response, resonances, Rayleigh ξ(ω) | [`FRF_POINTS`] log-spaced, [`FRF_F_MIN_HZ`]–[`FRF_F_MAX_HZ`] |
//! | speed map (sine roads only), mode-exciting speeds | [`SPEED_POINTS`] evenly, [`SPEED_MIN_KMH`]–[`SPEED_MAX_KMH`] |
//! | load sweep of every load case, buckling mode of `fe_loaded` | [`SWEEP`]; the lowest [`SWEEP_MODES`] frequencies of a large model |
//! | ride comfort at the scene's first speed | [`COMFORT_POINTS`] log-spaced, [`COMFORT_F_MIN_HZ`]–[`COMFORT_F_MAX_HZ`] |

use std::f64::consts::TAU;

use nalgebra::DVector;

use super::AnalysisError;
use super::frequency_response::{FrequencyResponse, QuarterCarResponse, log_grid};
use super::link_load_cases::{LinkLoadError, wishbone_load_cases, wishbone_unit_load_model};
use super::load_sweep::{CaseSweep, SweepSettings};
use super::load_sweep_lowest::sweep_case_shown;
use super::modal_frf::ResponseSolver;
use super::rayleigh_curve::{RayleighCurve, rayleigh_curve};
use super::ride_comfort::{RideComfort, RoadClass, ride_comfort_with};
use super::speed_map::{SinusoidalRoad, SpeedMap, speed_grid_km_h, speed_map_with};
use crate::dynamics::road::RoadProfile;
use crate::model_id::ModelId;
use crate::scene::WishboneScene;
use crate::scene::build::SolvedModel;

/// Lowest frequency of the frequency response, Hz.
pub const FRF_F_MIN_HZ: f64 = 0.1;
/// Highest frequency of the frequency response, Hz.
pub const FRF_F_MAX_HZ: f64 = 30.0;
/// Points of the frequency response grid.
pub const FRF_POINTS: usize = 400;
/// Lowest speed of the speed map, km/h.
pub const SPEED_MIN_KMH: f64 = 5.0;
/// Highest speed of the speed map, km/h.
pub const SPEED_MAX_KMH: f64 = 200.0;
/// Speeds of the speed map (every 1 km/h from 5 to 200).
pub const SPEED_POINTS: usize = 196;
/// The load sweep of each case.
pub const SWEEP: SweepSettings = SweepSettings {
    points: 50,
    stable_max_load_factor: 10.0,
};
/// Natural frequencies per load factor kept by the load sweep of a model of
/// more than [`crate::linalg::DENSE_MAX_DOFS`] coordinates (smaller models
/// keep all): at least what `run` and `figures` show (3 and 2).
pub const SWEEP_MODES: usize = 3;
/// Lowest frequency of the comfort integral, Hz (ISO 2631-1).
pub const COMFORT_F_MIN_HZ: f64 = 0.5;
/// Highest frequency of the comfort integral, Hz (ISO 2631-1).
pub const COMFORT_F_MAX_HZ: f64 = 80.0;
/// Points of the comfort integral.
pub const COMFORT_POINTS: usize = 800;
/// The load case whose buckling mode is shown (the link loads `fe_loaded`
/// carries, named after it).
pub const BUCKLING_CASE: &str = ModelId::FeLoaded.name();
/// The model the buckling mode is drawn on (same coordinates as the sweep's).
pub const BUCKLING_MODEL: ModelId = ModelId::FeLoaded;

/// A natural frequency inside the frequency response grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Resonance {
    /// Mode number, from 1.
    pub mode_number: usize,
    /// Natural frequency ω_n, rad/s.
    pub omega_rad_s: f64,
    /// The response there, per unit road amplitude.
    pub response: QuarterCarResponse,
}

/// The speed map of one model and its values at the mode-exciting speeds.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelSpeedMap {
    /// The map on the speed grid.
    pub map: SpeedMap,
    /// The map evaluated exactly at the speeds (in the grid's range) that
    /// excite a natural frequency, ascending.
    pub at_mode_speeds: SpeedMap,
}

/// Every analysis of one model.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelAnalyses {
    /// The model's name.
    pub name: String,
    /// Frequency response on the FRF grid.
    pub frf: FrequencyResponse,
    /// The natural frequencies inside the FRF grid.
    pub resonances: Vec<Resonance>,
    /// ξ(ω) on the FRF grid (ω = 2πf), every mode marked.
    pub rayleigh: RayleighCurve,
    /// The speed map, when the scene's road is a sine.
    pub speed_map: Option<ModelSpeedMap>,
    /// Ride comfort on the comfort road at the comfort speed.
    pub comfort: RideComfort,
}

/// A buckling mode in the coordinates of a solved model.
#[derive(Debug, Clone, PartialEq)]
pub struct BucklingShape {
    /// The load case.
    pub case: String,
    /// The solved model whose coordinates `shape` is in.
    pub model: String,
    /// The critical load factor λ_cr.
    pub load_factor: f64,
    /// The mode shape, largest |value| = 1.
    pub shape: DVector<f64>,
}

/// The analyses of a scene.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneAnalyses {
    /// Per model, in the scene's order.
    pub models: Vec<ModelAnalyses>,
    /// The sine road of the speed map, if the scene's road is one.
    pub road: Option<SinusoidalRoad>,
    /// Every load case swept on the FE model.
    pub sweeps: Vec<CaseSweep>,
    /// The buckling mode of [`BUCKLING_CASE`] on [`BUCKLING_MODEL`], if both exist and it buckles.
    pub buckling: Option<BucklingShape>,
    /// The comfort road class: the scene's ISO 8608 road, else C.
    pub comfort_class: RoadClass,
    /// The comfort speed: the scene's first speed, km/h.
    pub comfort_speed_kmh: f64,
}

/// Why the analyses of a scene could not be run; each names where.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SuiteError {
    /// The scene has no speed (comfort is computed at the first one).
    #[error("the scene has no speeds")]
    NoSpeeds,
    /// One of the grids above is invalid (a constant of this module).
    #[error("grid: {0}")]
    Grid(AnalysisError),
    /// An analysis of one model failed.
    #[error("model `{model}`: {error}")]
    Model {
        /// The model's name.
        model: String,
        /// What failed.
        error: AnalysisError,
    },
    /// The unit-load model of the load sweep cannot be built.
    #[error("load sweep: {0}")]
    LoadSweep(LinkLoadError),
    /// The sweep of one load case failed.
    #[error("load case `{case}`: {error}")]
    LoadCase {
        /// The load case's name.
        case: String,
        /// What failed.
        error: AnalysisError,
    },
    /// A coordinate of the buckling model is missing from the sweep's model.
    #[error(
        "buckling mode: coordinate `{label}` of `{BUCKLING_MODEL}` is not in the load sweep's model"
    )]
    BucklingCoordinate {
        /// The coordinate's label.
        label: String,
    },
}

/// Runs every analysis of `s` on its solved `models`.
pub fn scene_analyses(
    s: &WishboneScene,
    models: &[SolvedModel],
) -> Result<SceneAnalyses, SuiteError> {
    let road = match s.road {
        RoadProfile::Sine {
            wavelength_m,
            amplitude_m,
        } => Some(SinusoidalRoad {
            wavelength_m,
            amplitude_m,
        }),
        _ => None,
    };
    let comfort_class = match &s.road {
        RoadProfile::Random(r) => r.class,
        _ => RoadClass::C,
    };
    let comfort_speed_kmh = *s.speeds_kmh.first().ok_or(SuiteError::NoSpeeds)?;
    let frf_grid = log_grid(FRF_F_MIN_HZ, FRF_F_MAX_HZ, FRF_POINTS).map_err(SuiteError::Grid)?;
    let comfort_grid =
        log_grid(COMFORT_F_MIN_HZ, COMFORT_F_MAX_HZ, COMFORT_POINTS).map_err(SuiteError::Grid)?;
    let speeds =
        speed_grid_km_h(SPEED_MIN_KMH, SPEED_MAX_KMH, SPEED_POINTS).map_err(SuiteError::Grid)?;
    let per_model = |m: &SolvedModel| -> Result<ModelAnalyses, AnalysisError> {
        let omegas = &m.modes.omega_rad_s;
        // One decomposition for every analysis of a large model.
        let solver = ResponseSolver::with_modes(&m.model, &m.modes);
        let mut resonances = Vec::new();
        for (i, &w) in omegas.iter().enumerate() {
            if (FRF_F_MIN_HZ..=FRF_F_MAX_HZ).contains(&(w / TAU)) {
                resonances.push(Resonance {
                    mode_number: i + 1,
                    omega_rad_s: w,
                    response: solver.quarter_car_response(w)?,
                });
            }
        }
        let omega_grid: Vec<f64> = frf_grid.iter().map(|f| TAU * f).collect();
        let speed_map = match road {
            Some(r) => {
                let map = speed_map_with(&solver, r, &speeds, omegas)?;
                let exciting: Vec<f64> = map
                    .mode_speeds
                    .iter()
                    .map(|v| v.speed_km_h)
                    .filter(|v| (SPEED_MIN_KMH..=SPEED_MAX_KMH).contains(v))
                    .collect();
                Some(ModelSpeedMap {
                    at_mode_speeds: speed_map_with(&solver, r, &exciting, omegas)?,
                    map,
                })
            }
            None => None,
        };
        Ok(ModelAnalyses {
            name: m.model.name.clone(),
            frf: solver.frequency_response(&frf_grid)?,
            resonances,
            rayleigh: rayleigh_curve(m.model.damping, &omega_grid, omegas),
            speed_map,
            comfort: ride_comfort_with(
                &solver,
                comfort_class,
                comfort_speed_kmh / 3.6,
                &comfort_grid,
            )?,
        })
    };
    let models_out = models
        .iter()
        .map(|m| {
            per_model(m).map_err(|error| SuiteError::Model {
                model: m.model.name.clone(),
                error,
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let unit = wishbone_unit_load_model(s).map_err(SuiteError::LoadSweep)?;
    let sweeps = wishbone_load_cases(s)
        .iter()
        .map(|c| {
            sweep_case_shown(&unit, c, SWEEP, SWEEP_MODES).map_err(|error| SuiteError::LoadCase {
                case: c.name.clone(),
                error,
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let buckling = match (
        sweeps
            .iter()
            .find(|c| c.case.name == BUCKLING_CASE)
            .and_then(|c| c.buckling.as_ref()),
        crate::scene::build::find(models, BUCKLING_MODEL),
    ) {
        (Some(b), Some(m)) => {
            let shape = m.model.dof_labels.iter().map(|l| {
                unit.dof_labels
                    .iter()
                    .position(|u| u == l)
                    .map(|k| b.mode_shape[k])
                    .ok_or_else(|| SuiteError::BucklingCoordinate { label: l.clone() })
            });
            Some(BucklingShape {
                case: BUCKLING_CASE.into(),
                model: BUCKLING_MODEL.name().into(),
                load_factor: b.load_factor,
                shape: DVector::from_vec(shape.collect::<Result<_, _>>()?),
            })
        }
        _ => None,
    };
    Ok(SceneAnalyses {
        models: models_out,
        road,
        sweeps,
        buckling,
        comfort_class,
        comfort_speed_kmh,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::build::solve_scene;
    use crate::scene::{SceneKind, load_embedded_thesis};

    #[test]
    fn the_thesis_scene_has_every_analysis_and_the_loaded_buckling_mode() {
        let scene = load_embedded_thesis(&[]).unwrap();
        let SceneKind::DoubleWishbone(s) = &scene.kind else {
            panic!("wishbone scene")
        };
        let models = solve_scene(&scene).unwrap();
        let a = scene_analyses(s, &models).unwrap();
        assert_eq!(a.models.len(), models.len());
        for m in &a.models {
            assert_eq!(m.frf.frequencies_hz.len(), FRF_POINTS);
            assert_eq!(
                m.resonances.len(),
                2,
                "{}: the two vehicle modes lie in 0.1–100 Hz",
                m.name
            );
            let map = m.speed_map.as_ref().expect("the thesis road is a sine");
            assert_eq!(map.map.speeds_km_h.len(), SPEED_POINTS);
            assert_eq!(
                map.at_mode_speeds.speeds_km_h.len(),
                1,
                "{}: only the body mode is excited below 200 km/h",
                m.name
            );
        }
        let b = a.buckling.expect("fe_loaded buckles");
        let sweep = a
            .sweeps
            .iter()
            .find(|c| c.case.name == BUCKLING_CASE)
            .unwrap();
        assert_eq!(b.load_factor, sweep.buckling.as_ref().unwrap().load_factor);
        assert_eq!(
            b.shape.len(),
            crate::scene::build::find(&models, ModelId::FeLoaded)
                .unwrap()
                .model
                .dof_count()
        );
    }
}
