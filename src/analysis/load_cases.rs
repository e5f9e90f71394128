//! Load cases of the FE double wishbone and their sweeps to linear buckling:
//! the glue between the vehicle loads (thesis Ch. 2), the FE model (Section
//! 3.3.3) and [`super::load_sweep`].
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
//! S(P_u, P_l) = P_u S_u + P_l S_l with S_u, S_l built for unit forces, so a
//! load case scaled by λ has S = λ S₁ and buckles at the smallest positive λ of
//! (K + λ S₁) φ = 0. That needs the reduced K and S not to depend on the loads,
//! i.e. no massless freedom condensed through K + S (`fe::condense`); this is
//! checked and reported otherwise.
//!
//! Per link the utilisation is reported twice: against the system's
//! instability, P/P_cr = 1/λ_cr with P_cr = λ_cr P, and against the link's own
//! pinned–pinned Euler load P_E = π²EI/L² (the links are hinged at both ends).

use nalgebra::{DMatrix, DVector};

use super::AnalysisError;
use super::load_sweep::{Buckling, linear_buckling};
use crate::fe::frame::Frame;
use crate::fe::wishbone::{self, LinkForces};
use crate::model::{Model, Rayleigh};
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

/// How one link stands in a load case.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkUtilisation {
    /// The link's (member's) name.
    pub name: String,
    /// Axial force at λ = 1, N, tension positive.
    pub axial_force_n: f64,
    /// The link's force at the system's instability, λ_cr P, N.
    pub critical_axial_force_n: Option<f64>,
    /// P/P_cr = 1/λ_cr; 0 when the case never buckles.
    pub load_ratio: f64,
    /// The link's length L, m.
    pub length_m: f64,
    /// Its pinned–pinned Euler load P_E = π²EI/L², N (compression).
    pub euler_load_n: f64,
    /// max(0, −P)/P_E: the link's own compression utilisation.
    pub euler_ratio: f64,
}

/// A load case swept from λ = 0 towards λ_cr.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseSweep {
    /// The load case.
    pub case: LoadCase,
    /// Load factors λ, ascending, from 0 to below λ_cr; λ = 1 is included
    /// whenever it lies below the end.
    pub load_factors: Vec<f64>,
    /// ω², rad²/s², ascending per row, one row per load factor.
    pub omega_squared_rad2_per_s2: Vec<Vec<f64>>,
    /// ω, rad/s, one row per load factor.
    pub natural_frequencies_rad_s: Vec<Vec<f64>>,
    /// Index of λ = 1 in `load_factors`, if it is there.
    pub unit_load_index: Option<usize>,
    /// The buckling load factor and mode, `None` if the case only stiffens.
    pub buckling: Option<Buckling>,
    /// Each link's utilisation.
    pub links: Vec<LinkUtilisation>,
}

/// Grid settings of a sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepSettings {
    /// Number of evenly spaced load factors in [0, λ_end).
    pub points: usize,
    /// λ_end of a case that never buckles.
    pub stable_max_load_factor: f64,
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
fn check_linear(unloaded: &Model, loaded: &Model) -> Result<(), String> {
    let same = |a: &DMatrix<f64>, b: &DMatrix<f64>| (a - b).amax() <= 1e-12 * a.amax();
    if unloaded.dof_labels == loaded.dof_labels
        && same(&unloaded.elastic_stiffness, &loaded.elastic_stiffness)
        && same(&unloaded.mass, &loaded.mass)
    {
        Ok(())
    } else {
        Err("the reduced stiffness depends on the axial loads (massless freedoms are condensed through K + S), so S is not linear in the load factor".into())
    }
}

/// The FE double wishbone of `s` with unit-load geometric stiffnesses of the
/// `upper` and `lower` links.
pub fn wishbone_unit_load_model(s: &WishboneScene) -> Result<UnitLoadModel, String> {
    let spec = wishbone_spec(s);
    let build = |forces: LinkForces| {
        wishbone::wishbone_model("fe", &spec, forces, Rayleigh::NONE)
            .map(|b| b.model)
            .map_err(|e| e.to_string())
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
pub fn link_forces_of(s: &WishboneScene, load: &WheelLoad) -> LinkForces {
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
        name: "fe_loaded".into(),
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
pub fn frame_unit_load_model(s: &FrameScene) -> Result<(UnitLoadModel, LoadCase), String> {
    let build = |f: &Frame| {
        wishbone::frame_model(&s.model_name, f, Rayleigh::NONE)
            .map(|(b, _)| b.model)
            .map_err(|e| e.to_string())
    };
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
            return Err(format!(
                "member `{name}`: its elements carry different axial forces; give each a name of its own"
            ));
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

/// The load factors of a sweep: λᵢ = λ_end·i/points, i = 0 … points − 1,
/// with λ = 1 added when 0 < 1 < λ_end. Returns the grid and the index of 1.
pub fn load_factor_grid(end: f64, points: usize) -> (Vec<f64>, Option<usize>) {
    let mut grid: Vec<f64> = (0..points)
        .map(|i| end * i as f64 / points as f64)
        .collect();
    if end > 1.0 && !grid.contains(&1.0) {
        grid.push(1.0);
        grid.sort_by(f64::total_cmp);
    }
    let unit = grid.iter().position(|&l| l == 1.0);
    (grid, unit)
}

/// Sweeps `case` on `model` (issue 6: natural frequencies versus load factor
/// up to λ_cr of (K + λS₁)φ = 0, with the buckling mode and each link's margin).
pub fn sweep_case(
    model: &UnitLoadModel,
    case: &LoadCase,
    settings: SweepSettings,
) -> Result<CaseSweep, AnalysisError> {
    if settings.points == 0 {
        return Err(AnalysisError::InvalidParameter {
            name: "points",
            constraint: "points ≥ 1",
            value: 0.0,
        });
    }
    let forces: Vec<f64> = case.link_forces_n.iter().map(|(_, p)| *p).collect();
    let s1 = model.geometric_stiffness(&forces);
    let k = &model.elastic_stiffness;
    let buckling = linear_buckling(k, &s1)?;
    let end = match &buckling {
        Some(b) => b.load_factor,
        None if settings.stable_max_load_factor > 0.0 => settings.stable_max_load_factor,
        None => {
            return Err(AnalysisError::InvalidParameter {
                name: "stable_max_load_factor",
                constraint: "stable_max_load_factor > 0",
                value: settings.stable_max_load_factor,
            });
        }
    };
    let (load_factors, unit_load_index) = load_factor_grid(end, settings.points);
    // The modal solver resolves the low modes of a stiff FE model through the
    // inverse form (crate::modal); the plain Cholesky reduction loses digits there.
    let natural_frequencies_rad_s: Vec<Vec<f64>> = load_factors
        .iter()
        .map(|&l| {
            crate::modal::solve_matrices(&model.mass, &(k + &s1 * l), &model.dof_labels)
                .map(|m| m.omega_rad_s)
                .map_err(|_| AnalysisError::NotPositiveDefinite {
                    matrix: "K + λS below λ_cr",
                })
        })
        .collect::<Result<_, _>>()?;
    let omega_squared = natural_frequencies_rad_s
        .iter()
        .map(|row| row.iter().map(|w| w * w).collect())
        .collect();
    let links = model
        .links
        .iter()
        .zip(&forces)
        .map(|(l, &p)| {
            let euler =
                std::f64::consts::PI.powi(2) * l.bending_stiffness_n_m2 / (l.length_m * l.length_m);
            LinkUtilisation {
                name: l.name.clone(),
                axial_force_n: p,
                critical_axial_force_n: buckling.as_ref().map(|b| b.load_factor * p),
                load_ratio: buckling.as_ref().map_or(0.0, |b| 1.0 / b.load_factor),
                length_m: l.length_m,
                euler_load_n: euler,
                euler_ratio: (-p).max(0.0) / euler,
            }
        })
        .collect();
    Ok(CaseSweep {
        case: case.clone(),
        load_factors,
        omega_squared_rad2_per_s2: omega_squared,
        natural_frequencies_rad_s,
        unit_load_index,
        buckling,
        links,
    })
}

/// The buckling mode as (label, value) pairs, largest |value| = 1.
pub fn labelled_shape(labels: &[String], shape: &DVector<f64>) -> Vec<(String, f64)> {
    labels.iter().cloned().zip(shape.iter().copied()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::build::solve_scene;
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

    /// At λ = 1 the `fe_loaded` case has the `fe_loaded` model's frequencies
    /// (thesis §4.4.1: 8.005, 76.099 rad/s).
    #[test]
    fn scene_case_at_unit_load_is_the_loaded_model() {
        let s = thesis();
        let unit = wishbone_unit_load_model(&s).unwrap();
        let cases = wishbone_load_cases(&s);
        let case = cases.iter().find(|c| c.name == "fe_loaded").unwrap();
        let sweep = sweep_case(
            &unit,
            case,
            SweepSettings {
                points: 10,
                stable_max_load_factor: 10.0,
            },
        )
        .unwrap();
        let row = &sweep.natural_frequencies_rad_s[sweep.unit_load_index.unwrap()];
        let models = solve_scene(&load_embedded_thesis(&[]).unwrap()).unwrap();
        let loaded = &models
            .iter()
            .find(|m| m.model.name == "fe_loaded")
            .unwrap()
            .modes
            .omega_rad_s;
        for i in 0..2 {
            assert!(
                (row[i] / loaded[i] - 1.0).abs() < 1e-9,
                "{} vs {}",
                row[i],
                loaded[i]
            );
        }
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

    #[test]
    fn grid_includes_unit_load_below_the_end() {
        let (g, i) = load_factor_grid(3.0, 4);
        assert_eq!(g, vec![0.0, 0.75, 1.0, 1.5, 2.25]);
        assert_eq!(i, Some(2));
        let (g, i) = load_factor_grid(0.8, 4);
        assert_eq!(g.len(), 4);
        assert_eq!(i, None);
    }
}
