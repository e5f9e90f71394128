//! The load cases of the FE double wishbone as link axial forces: the glue
//! between the vehicle loads (thesis Ch. 2, [`crate::vehicle::load_cases`])
//! and the FE model (Section 3.3.3), in the form the load sweep
//! ([`super::load_sweep`]) takes: the model with one geometric stiffness per
//! link for a unit axial force.
//!
//! Each load case is a wheel load on the outer front wheel, vertical G and
//! lateral S, turned into the ball-joint forces of eqs 2.24 (corrected)–2.26
//! and from them into the link axial forces, upper = +A_x, lower = −B_x
//! (tension positive, as the thesis loads its FE model in Section 4.4):
//!
//! | case | G | S | source |
//! |---|---|---|---|
//! | `braking_level` | G_FA/2 | 0 | Case 1, eq 2.5; the braking force is fore–aft, outside the y–z plane of the model |
//! | `cornering` (per speed) | G_RS · L_R/L | f_s·G | Case 2, eqs 2.9–2.10; the outer side load split between the axles by the static share of eq 2.2 |
//! | `downhill` | G_FA/2 | 0 | Case 3, eq 2.13 |
//! | `downhill_braking` (per speed) | G_FAdyn/2 | 0 | Case 4, eqs 2.16–2.23 |
//! | `combined` (per speed) | G_dyn | S_dyn | Table 4.2 / 4.3, the thesis' Case 2 + Case 4 ([`crate::vehicle::wheel_load`]) |
//! | `fe_loaded` | — | — | the scene's `link_loads`, the forces the `fe_loaded` model carries (Table 4.3, 80 km/h row) |
//!
//! The geometric stiffness is linear in the link forces (eq 3.8 assembled):
//! S(P_u, P_l) = P_u S_u + P_l S_l with S_u, S_l built for unit forces. That
//! needs the reduced K and S not to depend on the loads, i.e. no massless
//! freedom condensed through K + S (`fe::condense`); this is checked and
//! reported otherwise ([`LinkLoadError::LoadDependentCondensation`]).

use nalgebra::DMatrix;

use crate::fe::condense::CondenseError;
use crate::fe::frame::Frame;
use crate::fe::wishbone::{self, LinkForces};
use crate::model::{Model, Rayleigh};
use crate::model_id::ModelId;
use crate::scene::build::{loaded_link_forces, wishbone_spec};
use crate::scene::{FrameScene, WishboneScene};
use crate::vehicle::joint_forces::joint_forces;
use crate::vehicle::load_cases;
use crate::vehicle::report::loads_at;
use crate::vehicle::wheel_load::WheelLoad;

/// One load case of the FE double wishbone.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadCase {
    /// `braking_level`, `cornering`, `downhill`, `downhill_braking`,
    /// `combined`, `fe_loaded`, or for a frame scene `scene`.
    pub name: String,
    /// The speed, km/h, for speed-dependent cases.
    pub speed_kmh: Option<f64>,
    /// The wheel load the link forces come from, if any.
    pub wheel_load: Option<WheelLoad>,
    /// Axial force of each link at λ = 1, N, tension positive, in the order
    /// of the model's links.
    pub link_forces_n: Vec<(String, f64)>,
}

/// Why the unit-load model of a scene cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LinkLoadError {
    /// The FE model itself cannot be reduced.
    #[error(transparent)]
    Condense(#[from] CondenseError),
    /// K and M of the loaded model differ from the unloaded one's.
    #[error(
        "the reduced stiffness depends on the axial loads (massless freedoms are condensed through K + S), so S is not linear in the load factor"
    )]
    LoadDependentCondensation,
    /// The elements of one member carry different axial forces.
    #[error(
        "member `{member}`: its elements carry different axial forces; give each a name of its own"
    )]
    MixedMemberForces {
        /// The member's name.
        member: String,
    },
}

/// A model's matrices with the geometric stiffness of each link for a unit
/// axial force (1 N tension), plus the links' geometry.
#[derive(Debug, Clone)]
pub struct UnitLoadModel {
    /// Coordinate labels.
    pub dof_labels: Vec<String>,
    /// Mass M.
    pub mass: DMatrix<f64>,
    /// Elastic stiffness K.
    pub elastic_stiffness: DMatrix<f64>,
    /// Per link: name, S for 1 N in that link, length (m), bending stiffness EI (N·m²).
    pub links: Vec<UnitLink>,
}

/// One link of a [`UnitLoadModel`].
#[derive(Debug, Clone)]
pub struct UnitLink {
    /// The member name.
    pub name: String,
    /// Geometric stiffness for 1 N tension in this link, N/m per N.
    pub geometric_stiffness_per_n: DMatrix<f64>,
    /// Total length of the link's elements, m.
    pub length_m: f64,
    /// E·I of its section, N·m².
    pub bending_stiffness_n_m2: f64,
}

impl UnitLoadModel {
    /// S₁ = Σ Pᵢ Sᵢ for the link forces `forces_n` (one per link, in order).
    pub fn geometric_stiffness(&self, forces_n: &[f64]) -> DMatrix<f64> {
        let n = self.mass.nrows();
        self.links
            .iter()
            .zip(forces_n)
            .fold(DMatrix::zeros(n, n), |acc, (l, p)| {
                acc + &l.geometric_stiffness_per_n * *p
            })
    }
}

/// Length and E·I of each distinct member name of `frame`, in first-seen order.
fn member_geometry(frame: &Frame) -> Vec<(String, f64, f64)> {
    let mut out: Vec<(String, f64, f64)> = Vec::new();
    for (i, m) in frame.members.iter().enumerate() {
        let (length, _) = frame.member_length_and_angle(i);
        match out.iter_mut().find(|(n, _, _)| *n == m.name) {
            Some(entry) => entry.1 += length,
            None => out.push((
                m.name.clone(),
                length,
                m.section.youngs_modulus_pa * m.section.second_moment_m4,
            )),
        }
    }
    out
}

/// Fails unless `loaded` has the same M and K as `unloaded` (no load-dependent condensation).
fn check_linear(unloaded: &Model, loaded: &Model) -> Result<(), LinkLoadError> {
    let same = |a: &DMatrix<f64>, b: &DMatrix<f64>| (a - b).amax() <= 1e-12 * a.amax();
    if unloaded.dof_labels == loaded.dof_labels
        && same(&unloaded.elastic_stiffness, &loaded.elastic_stiffness)
        && same(&unloaded.mass, &loaded.mass)
    {
        Ok(())
    } else {
        Err(LinkLoadError::LoadDependentCondensation)
    }
}

/// The FE double wishbone of `s` with unit-load geometric stiffnesses of the
/// `upper` and `lower` links.
pub fn wishbone_unit_load_model(s: &WishboneScene) -> Result<UnitLoadModel, LinkLoadError> {
    let spec = wishbone_spec(s);
    let build = |forces: LinkForces| {
        wishbone::wishbone_model(ModelId::Fe.name(), &spec, forces, Rayleigh::NONE).map(|b| b.model)
    };
    let unloaded = build(LinkForces::default())?;
    let upper = build(LinkForces {
        upper_n: 1.0,
        lower_n: 0.0,
    })?;
    let lower = build(LinkForces {
        upper_n: 0.0,
        lower_n: 1.0,
    })?;
    check_linear(&unloaded, &upper)?;
    check_linear(&unloaded, &lower)?;
    let geometry = member_geometry(&wishbone::frame(&spec, LinkForces::default()));
    let link = |name: &str, m: Model| {
        let (_, length_m, ei) = geometry
            .iter()
            .find(|g| g.0 == name)
            .cloned()
            .expect("wishbone links are members");
        UnitLink {
            name: name.into(),
            geometric_stiffness_per_n: m.geometric_stiffness,
            length_m,
            bending_stiffness_n_m2: ei,
        }
    };
    Ok(UnitLoadModel {
        dof_labels: unloaded.dof_labels.clone(),
        mass: unloaded.mass.clone(),
        elastic_stiffness: unloaded.elastic_stiffness.clone(),
        links: vec![
            link(wishbone::LINKS[0], upper),
            link(wishbone::LINKS[1], lower),
        ],
    })
}

/// The link forces, N (upper +A_x, lower −B_x), of a wheel load.
fn link_forces_of(s: &WishboneScene, load: &WheelLoad) -> LinkForces {
    let j = joint_forces(load, &s.joints);
    LinkForces {
        upper_n: j.upper_link_n(),
        lower_n: j.lower_link_n(),
    }
}

/// The load cases of a wishbone scene (see the module table), speed-dependent
/// ones at each of the scene's speeds.
pub fn wishbone_load_cases(s: &WishboneScene) -> Vec<LoadCase> {
    let v = &s.vehicle;
    let case = |name: &str, speed_kmh: Option<f64>, load: WheelLoad| {
        let f = link_forces_of(s, &load);
        LoadCase {
            name: name.into(),
            speed_kmh,
            wheel_load: Some(load),
            link_forces_n: forces_list(f),
        }
    };
    let vertical = |g: f64| WheelLoad {
        vertical_n: g,
        lateral_n: 0.0,
    };
    let mut out = vec![
        case(
            "braking_level",
            None,
            vertical(load_cases::braking_level(v, v.braking_deceleration_m_s2).front_n / 2.0),
        ),
        case(
            "downhill",
            None,
            vertical(load_cases::downhill(v).front_n / 2.0),
        ),
    ];
    for &speed in &s.speeds_kmh {
        let m_s = crate::vehicle::kmh_to_m_s(speed);
        let outer = load_cases::cornering(v, m_s).outer_n * v.cg_to_rear_axle_m / v.wheelbase_m;
        out.push(case(
            "cornering",
            Some(speed),
            WheelLoad {
                vertical_n: outer,
                lateral_n: v.friction * outer,
            },
        ));
        out.push(case(
            "downhill_braking",
            Some(speed),
            vertical(load_cases::downhill_braking(v, m_s).axles.front_n / 2.0),
        ));
        out.push(case(
            "combined",
            Some(speed),
            loads_at(v, &s.joints, speed).wheel,
        ));
    }
    out.push(LoadCase {
        name: ModelId::FeLoaded.name().into(),
        speed_kmh: None,
        wheel_load: None,
        link_forces_n: forces_list(loaded_link_forces(s)),
    });
    out
}

fn forces_list(f: LinkForces) -> Vec<(String, f64)> {
    vec![
        (wishbone::LINKS[0].into(), f.upper_n),
        (wishbone::LINKS[1].into(), f.lower_n),
    ]
}

/// A frame scene as a unit-load model (one link per member name) and its one
/// load case `scene`: the members' axial forces as given.
pub fn frame_unit_load_model(s: &FrameScene) -> Result<(UnitLoadModel, LoadCase), LinkLoadError> {
    let build =
        |f: &Frame| wishbone::frame_model(&s.model_name, f, Rayleigh::NONE).map(|(b, _)| b.model);
    let mut zero = s.frame.clone();
    zero.members.iter_mut().for_each(|m| m.axial_force_n = 0.0);
    let unloaded = build(&zero)?;
    let geometry = member_geometry(&s.frame);
    let mut links = Vec::new();
    let mut forces = Vec::new();
    for (name, length_m, ei) in geometry {
        let mut unit = zero.clone();
        unit.members
            .iter_mut()
            .filter(|m| m.name == name)
            .for_each(|m| m.axial_force_n = 1.0);
        let model = build(&unit)?;
        check_linear(&unloaded, &model)?;
        let given: Vec<f64> = s
            .frame
            .members
            .iter()
            .filter(|m| m.name == name)
            .map(|m| m.axial_force_n)
            .collect();
        if given.iter().any(|p| *p != given[0]) {
            return Err(LinkLoadError::MixedMemberForces { member: name });
        }
        forces.push((name.clone(), given[0]));
        links.push(UnitLink {
            name,
            geometric_stiffness_per_n: model.geometric_stiffness,
            length_m,
            bending_stiffness_n_m2: ei,
        });
    }
    let model = UnitLoadModel {
        dof_labels: unloaded.dof_labels.clone(),
        mass: unloaded.mass,
        elastic_stiffness: unloaded.elastic_stiffness,
        links,
    };
    Ok((
        model,
        LoadCase {
            name: "scene".into(),
            speed_kmh: None,
            wheel_load: None,
            link_forces_n: forces,
        },
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{SceneKind, load_embedded_thesis};

    fn thesis() -> WishboneScene {
        match load_embedded_thesis(&[]).unwrap().kind {
            SceneKind::DoubleWishbone(s) => *s,
            SceneKind::Frame(_) => unreachable!(),
        }
    }

    /// S is linear in the link forces: the model built with the scene's
    /// forces has S = P_u S_u + P_l S_l (eq 3.8 is linear in P).
    #[test]
    fn unit_load_superposition_equals_the_loaded_model() {
        let s = thesis();
        let unit = wishbone_unit_load_model(&s).unwrap();
        let f = loaded_link_forces(&s);
        let built = wishbone::wishbone_model("x", &wishbone_spec(&s), f, Rayleigh::NONE)
            .unwrap()
            .model;
        let sum = unit.geometric_stiffness(&[f.upper_n, f.lower_n]);
        assert!(
            (&sum - &built.geometric_stiffness).amax() <= 1e-9 * built.geometric_stiffness.amax()
        );
    }

    /// The `combined` case carries the link forces of the load analysis
    /// (`wishbone loads`: +A_x, −B_x of eqs 2.24–2.26 from G_dyn, S_dyn; they
    /// differ from Table 4.3 because S_dyn = f_s·G_dyn, see
    /// `vehicle::wheel_load`), and the cases with S = 0 follow
    /// F_A = −G b/(c cos δ + (a − b) sin δ), lower = −B_x = −A_x.
    #[test]
    fn case_forces_follow_the_joint_equations() {
        let s = thesis();
        let cases = wishbone_load_cases(&s);
        let combined = cases
            .iter()
            .find(|c| c.name == "combined" && c.speed_kmh == Some(80.0))
            .unwrap();
        let joints = loads_at(&s.vehicle, &s.joints, 80.0).joints;
        assert_eq!(combined.link_forces_n[0].1, joints.upper_link_n());
        assert_eq!(combined.link_forces_n[1].1, joints.lower_link_n());
        let j = &s.joints;
        for c in cases
            .iter()
            .filter(|c| c.wheel_load.is_some_and(|w| w.lateral_n == 0.0))
        {
            let g = c.wheel_load.unwrap().vertical_n;
            let (sd, cd) = j.upper_link_angle_rad.sin_cos();
            let f_a = -g * j.b_m / (j.c_m * cd + (j.a_m - j.b_m) * sd);
            assert!((c.link_forces_n[0].1 / (f_a * cd) - 1.0).abs() < 1e-12);
            assert!(
                (c.link_forces_n[1].1 / (-f_a * cd) - 1.0).abs() < 1e-12,
                "lower = −B_x = −A_x when S = 0"
            );
        }
        assert_eq!(cases.len(), 2 + 3 * s.speeds_kmh.len() + 1);
    }
}
