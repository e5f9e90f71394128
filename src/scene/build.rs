//! From a validated scene to solved models: the rigid model (eqs 3.31–3.33),
//! the unloaded FE model and the FE model under the link axial loads
//! (Section 3.3.3, eq 3.8), each with its modes (eq 3.41) and its Rayleigh
//! damping (eqs 3.36–3.39). A frame scene gives one model.

use super::error::SceneError;
use super::{DampingSpec, LinkLoadSource, Scene, SceneKind, WishboneScene};
use crate::damping::rayleigh_equal_ratio;
use crate::dynamics::road::{RoadInput, RoadProfile};
use crate::fe::layout::FrameLayout;
use crate::fe::wishbone::{self, LinkForces, WishboneSpec};
use crate::modal::{self, ModalError, Modes};
use crate::model::{Model, Rayleigh};
use crate::model_id::ModelId;
use crate::rigid::rigid_model;
use crate::vehicle::report::loads_at;

/// A model with its modes and, for FE models, its geometry.
#[derive(Debug, Clone)]
pub struct SolvedModel {
    /// Which model of the double wishbone template it is (`None` for a
    /// frame scene's model).
    pub id: Option<ModelId>,
    /// The model, damping set.
    pub model: Model,
    /// Its modes.
    pub modes: Modes,
    /// Where its elements are (FE models).
    pub layout: Option<FrameLayout>,
    /// Rayleigh coefficients from the scene's damping ratio and this model's
    /// first two modes (eq 3.39), whether or not they are the ones used.
    pub rayleigh_from_ratio: Option<Rayleigh>,
    /// The link axial forces the model carries, N (FE models).
    pub link_forces: Option<LinkForces>,
}

/// The road of a scene at `speed_kmh`, for the integrators.
pub fn road_input(road: &RoadProfile, speed_kmh: f64) -> RoadInput {
    RoadInput::from_kmh(road.clone(), speed_kmh)
}

/// The model `id` among `models`, if it is there.
pub fn find(models: &[SolvedModel], id: ModelId) -> Option<&SolvedModel> {
    models.iter().find(|m| m.id == Some(id))
}

/// The FE spec of a wishbone scene. The FE spring acts vertically at the
/// front-view seat, which moves by the fraction s of the wheel travel in the
/// rigid-link limit; its rate k·(MR/s)² gives the kinematic wheel rate k·MR²
/// (docs/kinematics.md §4; the thesis: MR = s = 0.5, the rate is k).
pub fn wishbone_spec(s: &WishboneScene) -> WishboneSpec {
    let q = &s.quarter_car;
    let scale = q.spring_motion_ratio / q.spring_seat_fraction;
    WishboneSpec {
        quarter_car: crate::rigid::QuarterCar {
            spring_rate_n_per_m: q.spring_rate_n_per_m * scale * scale,
            ..*q
        },
        section: s.section,
        elements_per_arm: s.elements_per_arm,
        hardpoints: s.hardpoints,
    }
}

/// Turns the FE model's suspension probe (the spring seat's vertical travel
/// relative to the body) into the spring's compression, as the rigid model's
/// is: in the rigid-link limit the seat moves by s·(wheel − body) and the
/// spring compresses by MR·(wheel − body), so the probe is scaled by MR/s
/// ([`spring_probe_scale`]). The damper and stops act on this line scaled by
/// their own motion ratio ([`super::build_suspension::attach`]).
pub fn spring_compression_probe(model: &mut Model, s: &WishboneScene) {
    let scale = spring_probe_scale(s);
    if scale != 1.0
        && let Some(o) = model.outputs.as_mut()
    {
        o.suspension_deflection.weights *= scale;
    }
}

/// The scale MR/s of the FE models' suspension probe: 1 where it is within
/// 1e-9 of 1 (the thesis, where MR = s = 0.5 up to rounding, keeps its
/// printed digits).
pub fn spring_probe_scale(s: &WishboneScene) -> f64 {
    let q = &s.quarter_car;
    let scale = q.spring_motion_ratio / q.spring_seat_fraction;
    if (scale - 1.0).abs() <= 1e-9 {
        1.0
    } else {
        scale
    }
}

/// The link forces `fe_loaded` carries.
pub fn loaded_link_forces(s: &WishboneScene) -> LinkForces {
    match s.link_loads {
        LinkLoadSource::Explicit(f) => f,
        LinkLoadSource::Vehicle { speed_kmh } => {
            let j = loads_at(&s.vehicle, &s.joints, speed_kmh).joints;
            LinkForces {
                upper_n: j.upper_link_n(),
                lower_n: j.lower_link_n(),
            }
        }
    }
}

/// [`solve_scene`]'s models and, when the scene has a `[multibody]` table,
/// the multibody corner, whose linearisation is appended to the list as the
/// model `multibody` (after `rigid`, `fe`, `fe_loaded`).
pub fn solve_scene_and_multibody(
    scene: &Scene,
) -> Result<(Vec<SolvedModel>, Option<SolvedMultibody>), SceneError> {
    let mut models = solve_scene(scene)?;
    let multibody = solve_multibody(scene).transpose()?;
    if let Some(m) = &multibody {
        models.push(m.linear_model.clone()?);
    }
    Ok((models, multibody))
}

/// Builds and solves every model of `scene`; the first model that fails is the error.
pub fn solve_scene(scene: &Scene) -> Result<Vec<SolvedModel>, SceneError> {
    solve_each(scene)?
        .into_iter()
        .map(|m| m.map_err(|f| f.error))
        .collect()
}

/// A model of a scene that could not be built or solved.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelFailure {
    /// The model.
    pub model: ModelId,
    /// Why, naming the key to change.
    pub error: SceneError,
}

/// Builds and solves each model of `scene` on its own: one model's failure
/// (a buckled `fe_loaded`, say) leaves the others solved. An error common to
/// all (a frame scene that fails) is the outer error.
pub fn solve_each(scene: &Scene) -> Result<Vec<Result<SolvedModel, ModelFailure>>, SceneError> {
    let error = |key: &str, e: &dyn std::fmt::Display| SceneError {
        file: scene.file.clone(),
        key: key.into(),
        problem: e.to_string(),
    };
    match &scene.kind {
        SceneKind::DoubleWishbone(s) => {
            let spec = wishbone_spec(s);
            let fail = |model: ModelId, error: SceneError| ModelFailure { model, error };
            let rigid = (|| {
                let mut rigid = rigid_model(&s.quarter_car, Rayleigh::NONE);
                super::build_suspension::attach(&mut rigid, s).map_err(|e| error("damping", &e))?;
                finish(ModelId::Rigid, rigid, None, None, Some(s.damping))
                    .map_err(|e| error("quarter_car", &e))
            })()
            .map_err(|e| fail(ModelId::Rigid, e));
            let mut out = vec![rigid];
            for (id, forces, key) in [
                (ModelId::Fe, LinkForces::default(), "links"),
                (ModelId::FeLoaded, loaded_link_forces(s), "link_loads"),
            ] {
                let name = id.name();
                let solved = (|| {
                    let mut built = wishbone::wishbone_model(name, &spec, forces, Rayleigh::NONE)
                        .map_err(|e| error("hardpoints", &e))?;
                    spring_compression_probe(&mut built.model, s);
                    super::build_suspension::attach(&mut built.model, s)
                        .map_err(|e| error("damping", &e))?;
                    // kept for the buckling advice, computed only if it is needed
                    let stiffnesses = (
                        built.model.elastic_stiffness.clone(),
                        built.model.geometric_stiffness.clone(),
                    );
                    let critical = || modal::buckling_load_factor(&stiffnesses.0, &stiffnesses.1);
                    finish(
                        id,
                        built.model,
                        Some(built.layout),
                        Some(forces),
                        Some(s.damping),
                    )
                    .map_err(|e| match e {
                        ModalError::Buckled { .. } => error(
                            key,
                            &format!(
                                "{} ({e}; model `{name}`, upper {} N, lower {} N)",
                                super::plain_words::buckling_advice(name, s, forces, critical()),
                                newtons(forces.upper_n),
                                newtons(forces.lower_n)
                            ),
                        ),
                        _ => error(key, &format!("{e} (model `{name}`)")),
                    })
                })()
                .map_err(|e| fail(id, e));
                out.push(solved);
            }
            Ok(out)
        }
        SceneKind::Frame(s) => {
            let (built, _) = wishbone::frame_model(&s.model_name, &s.frame, Rayleigh::NONE)
                .map_err(|e| error("supports", &e))?;
            let solved = finish_model(None, built.model, Some(built.layout), None, s.damping);
            let solved = solved.map_err(|e| {
                let key = match e {
                    ModalError::MassNotPositiveDefinite | ModalError::NoMass => "masses",
                    ModalError::NonFinite { .. } => "sections",
                    ModalError::Mechanism { .. } => "supports",
                    ModalError::IllConditioned { .. } => "elements",
                    ModalError::Buckled { .. } => {
                        // no single element buckles: name the compressed ones
                        let mut compressed: Vec<String> = Vec::new();
                        for m in s.frame.members.iter().filter(|m| m.axial_force_n < 0.0) {
                            let entry = format!("`{}` ({} N)", m.name, newtons(m.axial_force_n));
                            if !compressed.contains(&entry) {
                                compressed.push(entry);
                            }
                        }
                        return error(
                            "elements",
                            &format!(
                                "{e}; the compressed elements' axial_force_n: {}",
                                compressed.join(", ")
                            ),
                        );
                    }
                };
                error(key, &e)
            })?;
            Ok(vec![Ok(solved)])
        }
    }
}

/// A force for a message: plain up to 1e9 N, in exponent form beyond.
fn newtons(v: f64) -> String {
    if v.abs() < 1e9 {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// Solves the modes and sets the damping of template model `id`.
fn finish(
    id: ModelId,
    model: Model,
    layout: Option<FrameLayout>,
    link_forces: Option<LinkForces>,
    damping: Option<DampingSpec>,
) -> Result<SolvedModel, ModalError> {
    finish_model(Some(id), model, layout, link_forces, damping)
}

/// Solves the modes and sets the damping.
fn finish_model(
    id: Option<ModelId>,
    mut model: Model,
    layout: Option<FrameLayout>,
    link_forces: Option<LinkForces>,
    damping: Option<DampingSpec>,
) -> Result<SolvedModel, ModalError> {
    let modes = modal::solve(&model)?;
    let w = &modes.omega_rad_s;
    let from_ratio = damping.and_then(|d| d.ratio).map(|ratio| match w.len() {
        1 => Rayleigh {
            a1_per_s: 2.0 * ratio * w[0],
            a2_s: 0.0,
        },
        _ => rayleigh_equal_ratio(w[0], w[1], ratio),
    });
    model.damping = damping
        .and_then(|d| d.explicit)
        .or(from_ratio)
        .unwrap_or(Rayleigh::NONE);
    Ok(SolvedModel {
        id,
        model,
        modes,
        layout,
        rayleigh_from_ratio: from_ratio,
        link_forces,
    })
}

/// The multibody corner of a scene (`[multibody]`, issue 18) solved at
/// rest: the model, its static equilibrium under gravity and its
/// linearisation there (docs/multibody.md §§6–7).
#[derive(Debug, Clone)]
pub struct SolvedMultibody {
    /// The model, free length resolved.
    pub model: crate::multibody::Multibody,
    /// The static equilibrium under gravity.
    pub equilibrium: crate::multibody::StaticEquilibrium,
    /// M, C, K at that equilibrium.
    pub linear: crate::multibody::linear::Linearised,
    /// Its modes, ascending.
    pub modes: Vec<crate::multibody::linear::Mode>,
    /// The linearisation as a linear model in (z_b, z_w), named
    /// `multibody`, with its undamped modes: what `frf`, `speed-map`,
    /// `comfort` and the sweep take ([`crate::multibody::linear_model`]);
    /// an error where its stiffness is not positive definite (an unstable
    /// rest), which `modes` still shows from the complex eigenvalues.
    pub linear_model: Result<SolvedModel, SceneError>,
}

/// The model name of the multibody corner.
pub const MULTIBODY: &str = "multibody";

/// The multibody corner of `scene`, when it has a `[multibody]` table
/// (`None` otherwise, and for frame scenes); an error names the scene key.
pub fn solve_multibody(scene: &Scene) -> Option<Result<SolvedMultibody, SceneError>> {
    let SceneKind::DoubleWishbone(s) = &scene.kind else {
        return None;
    };
    let params = s.multibody.as_ref()?;
    let c = super::error::Checker {
        file: scene.file.clone(),
    };
    let error = |e: crate::multibody::ParamsError| super::validate_multibody::scene_error(&c, &e);
    Some((|| {
        let model = crate::multibody::Multibody::new(params).map_err(error)?;
        let equilibrium = crate::multibody::static_equilibrium(&model).map_err(error)?;
        let linear = crate::multibody::linear::linearise(&model, &equilibrium);
        let modes = linear.modes();
        let as_model =
            crate::multibody::linear_model::quarter_car_model(&model, &equilibrium, &linear);
        let linear_model = modal::solve(&as_model)
            .map(|model_modes| SolvedModel {
                id: None,
                model: as_model,
                modes: model_modes,
                layout: None,
                rayleigh_from_ratio: None,
                link_forces: None,
            })
            .map_err(|e| SceneError {
                file: scene.file.clone(),
                key: "multibody".into(),
                problem: format!(
                    "the model linearised at rest has no undamped modes for the frequency-domain analyses: {e}"
                ),
            });
        Ok(SolvedMultibody {
            model,
            equilibrium,
            linear,
            modes,
            linear_model,
        })
    })())
}
