//! The multibody corner's input (docs/multibody.md §1): the hardpoints (a
//! [`Corner`] of the kinematics), the three moving parts' masses, centres of
//! mass and inertia tensors, the sprung body's mass, the spring law and its
//! free length, the damper law, the tyre and gravity; their defaults
//! (arms as slender rods, one per leg; the upright as the wheel's mass at the
//! wheel centre with a disc's inertia) and their validation.
//!
//! Inertia convention (Adams, Project Chrono): the six numbers are
//! `[Ixx, Iyy, Izz, Ixy, Ixz, Iyz]` about the part's centre of mass, in the
//! vehicle frame at the design pose, with the products Ixy = ∫xy dm, so the
//! tensor is [[Ixx, −Ixy, −Ixz], [−Ixy, Iyy, −Iyz], [−Ixz, −Iyz, Izz]]
//! (docs/multibody.md eq 1).

use super::error::ParamsError;
use super::spring::SpringLaw;
use crate::dynamics::damper::{DamperBranch, DamperLaw};
use crate::dynamics::nonlinear::elements::Stops;
use crate::kinematics::corner::{Corner, Point, check};
use nalgebra::{Matrix3, Vector3};

/// An inertia tensor's six numbers about the centre of mass, kg·m²
/// (vehicle frame, design pose; products Ixy = ∫xy dm).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Inertia {
    /// Ixx = ∫(y² + z²) dm.
    pub ixx: f64,
    /// Iyy = ∫(x² + z²) dm.
    pub iyy: f64,
    /// Izz = ∫(x² + y²) dm.
    pub izz: f64,
    /// Ixy = ∫xy dm.
    pub ixy: f64,
    /// Ixz = ∫xz dm.
    pub ixz: f64,
    /// Iyz = ∫yz dm.
    pub iyz: f64,
}

impl Inertia {
    /// From the scene's `[Ixx, Iyy, Izz, Ixy, Ixz, Iyz]`.
    pub fn from_components(c: [f64; 6]) -> Inertia {
        Inertia {
            ixx: c[0],
            iyy: c[1],
            izz: c[2],
            ixy: c[3],
            ixz: c[4],
            iyz: c[5],
        }
    }

    /// The scene's `[Ixx, Iyy, Izz, Ixy, Ixz, Iyz]`.
    pub fn components(&self) -> [f64; 6] {
        [self.ixx, self.iyy, self.izz, self.ixy, self.ixz, self.iyz]
    }

    /// The tensor [[Ixx, −Ixy, −Ixz], [−Ixy, Iyy, −Iyz], [−Ixz, −Iyz, Izz]] (eq 1).
    pub fn tensor(&self) -> Matrix3<f64> {
        Matrix3::new(
            self.ixx, -self.ixy, -self.ixz, //
            -self.ixy, self.iyy, -self.iyz, //
            -self.ixz, -self.iyz, self.izz,
        )
    }

    /// The six numbers of a symmetric tensor (the inverse of [`Inertia::tensor`]).
    pub fn from_tensor(t: &Matrix3<f64>) -> Inertia {
        Inertia {
            ixx: t[(0, 0)],
            iyy: t[(1, 1)],
            izz: t[(2, 2)],
            ixy: -t[(0, 1)],
            ixz: -t[(0, 2)],
            iyz: -t[(1, 2)],
        }
    }
}

/// One rigid part: mass, centre of mass and inertia at the design pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Part {
    /// Mass, kg (≥ 0; the upright's > 0).
    pub mass_kg: f64,
    /// Centre of mass at design, vehicle frame, m.
    pub com_m: Point,
    /// Inertia about the centre of mass (vehicle frame, design pose).
    pub inertia_kg_m2: Inertia,
}

impl Part {
    /// A part with no mass (its centre is immaterial).
    pub fn massless(at: Point) -> Part {
        Part {
            mass_kg: 0.0,
            com_m: at,
            inertia_kg_m2: Inertia::default(),
        }
    }

    /// A wishbone of two slender rods, pivot `front` → `outer` and `rear` →
    /// `outer`, of `kg_per_m` each (density × section area): each leg has
    /// mass μℓ at its midpoint and inertia μℓ·ℓ²/12·(1 − d dᵀ) about it (d
    /// the leg's direction), combined by the parallel-axis theorem (eq 2).
    pub fn slender_wishbone(front: &Point, rear: &Point, outer: &Point, kg_per_m: f64) -> Part {
        let legs = [(front, outer), (rear, outer)];
        let rods: Vec<(f64, Point, Matrix3<f64>)> = legs
            .iter()
            .map(|(a, b)| {
                let v = *b - *a;
                let len = v.norm();
                let m = kg_per_m * len;
                let d = v / len;
                let inertia = (Matrix3::identity() - d * d.transpose()) * (m * len * len / 12.0);
                (m, (*a + *b) / 2.0, inertia)
            })
            .collect();
        combine(&rods)
    }

    /// The unsprung body as the wheel: `mass_kg` at the wheel centre, the
    /// inertia of a thin disc of the tyre radius, ½mr² about the spin axis s
    /// and ¼mr² about any diameter: I = ¼mr²(1 + s sᵀ) (eq 3).
    pub fn wheel_disc(corner: &Corner, mass_kg: f64) -> Part {
        let s = corner.spin_axis();
        let r = corner.tire_radius_m;
        let t = (Matrix3::identity() + s * s.transpose()) * (0.25 * mass_kg * r * r);
        Part {
            mass_kg,
            com_m: corner.wheel_center,
            inertia_kg_m2: Inertia::from_tensor(&t),
        }
    }

    /// Checks mass ≥ 0 (> 0 where `need_mass`), a finite centre, and the
    /// inertia: zero for a massless part, else positive definite with
    /// principal moments meeting the triangle inequality Iᵢ ≤ Iⱼ + Iₖ
    /// (to 1e-9 of the largest, so flat parts pass).
    pub fn validate(&self, name: &str, need_mass: bool) -> Result<(), ParamsError> {
        let m = self.mass_kg;
        if !m.is_finite() || m < 0.0 || (need_mass && m == 0.0) {
            return Err(ParamsError::OutOfRange {
                field: format!("{name}.mass_kg"),
                value: m,
                problem: if need_mass {
                    "the mass must be a finite number > 0".into()
                } else {
                    "the mass must be a finite number ≥ 0 (negative mass)".into()
                },
            });
        }
        if let Some(v) = self.com_m.iter().find(|v| !v.is_finite()) {
            return Err(ParamsError::OutOfRange {
                field: format!("{name}.com_m"),
                value: *v,
                problem: "the centre of mass must be finite".into(),
            });
        }
        let field = format!("{name}.inertia_kg_m2");
        let c = self.inertia_kg_m2.components();
        if let Some(v) = c.iter().find(|v| !v.is_finite()) {
            return Err(ParamsError::OutOfRange {
                field,
                value: *v,
                problem: "every component must be finite".into(),
            });
        }
        if m == 0.0 {
            if c.iter().any(|v| *v != 0.0) {
                return Err(ParamsError::Inertia {
                    field,
                    problem: format!("a massless part can have no inertia, got {c:?}"),
                });
            }
            return Ok(());
        }
        let t = self.inertia_kg_m2.tensor();
        let mut p: Vec<f64> = t.symmetric_eigenvalues().iter().copied().collect();
        p.sort_by(|a, b| a.total_cmp(b));
        let scale = p[2].abs().max(f64::MIN_POSITIVE);
        if p[0] <= 1e-12 * scale {
            return Err(ParamsError::Inertia {
                field,
                problem: format!(
                    "not positive definite: principal moments {:.6e}, {:.6e}, {:.6e} kg·m² (the smallest must be > 0)",
                    p[0], p[1], p[2]
                ),
            });
        }
        if p[2] > (p[0] + p[1]) * (1.0 + 1e-9) {
            return Err(ParamsError::Inertia {
                field,
                problem: format!(
                    "breaks the triangle inequality: the largest principal moment {:.6e} exceeds the sum of the other two {:.6e} + {:.6e} kg·m²",
                    p[2], p[0], p[1]
                ),
            });
        }
        Ok(())
    }
}

/// Lumps rigidly joined pieces `(mass, centre, inertia about the centre)`
/// into one part (parallel-axis theorem, eq 2).
pub fn combine(pieces: &[(f64, Point, Matrix3<f64>)]) -> Part {
    let m: f64 = pieces.iter().map(|p| p.0).sum();
    let com = if m > 0.0 {
        pieces.iter().map(|p| p.1 * p.0).sum::<Vector3<f64>>() / m
    } else {
        pieces.first().map(|p| p.1).unwrap_or_default()
    };
    let mut t = Matrix3::zeros();
    for (mi, ci, ii) in pieces {
        let r = ci - com;
        t += ii + (Matrix3::identity() * r.norm_squared() - r * r.transpose()) * *mi;
    }
    Part {
        mass_kg: m,
        com_m: com,
        inertia_kg_m2: Inertia::from_tensor(&t),
    }
}

/// Checks the damper law: a finite rate ≥ 0, or two branches of at least one
/// point each, speeds > 0 strictly increasing, forces ≥ 0 and not falling.
pub fn validate_damper(law: &DamperLaw) -> Result<(), ParamsError> {
    match law {
        DamperLaw::Linear(c) => {
            if !(c.is_finite() && *c >= 0.0) {
                return Err(ParamsError::OutOfRange {
                    field: "damper.rate_n_s_per_m".into(),
                    value: *c,
                    problem: "the damper rate must be a finite number ≥ 0".into(),
                });
            }
        }
        DamperLaw::Table { bump, rebound } => {
            for (name, b) in [("bump", bump), ("rebound", rebound)] {
                check_branch(name, b)?;
            }
        }
    }
    Ok(())
}

fn check_branch(name: &str, b: &DamperBranch) -> Result<(), ParamsError> {
    let table = |col: &str, problem: String| ParamsError::Table {
        field: format!("damper.{name}.{col}"),
        problem,
    };
    let (v, f) = (&b.velocity_m_s, &b.force_n);
    if v.is_empty() || v.len() != f.len() {
        return Err(table(
            "force_n",
            format!(
                "the branch needs as many forces as speeds, at least one: {} speeds, {} forces",
                v.len(),
                f.len()
            ),
        ));
    }
    for i in 0..v.len() {
        let (prev_v, prev_f) = if i == 0 {
            (0.0, 0.0)
        } else {
            (v[i - 1], f[i - 1])
        };
        if !(v[i].is_finite() && v[i] > prev_v) {
            return Err(table(
                "velocity_m_s",
                format!(
                    "not monotonic: entry {i} ({}) must be greater than {prev_v} (speeds > 0, strictly increasing)",
                    v[i]
                ),
            ));
        }
        if !(f[i].is_finite() && f[i] >= prev_f) {
            return Err(table(
                "force_n",
                format!(
                    "not monotonic: entry {i} ({}) must be at least {prev_f} (forces ≥ 0, not falling with speed)",
                    f[i]
                ),
            ));
        }
    }
    Ok(())
}

/// The spring: its law and free length.
#[derive(Debug, Clone, PartialEq)]
pub struct Spring {
    /// Force against deflection.
    pub law: SpringLaw,
    /// Free length L₀, m; `None`: the one that puts the design pose in
    /// static equilibrium under gravity (eq 16).
    pub free_length_m: Option<f64>,
}

/// The tyre's contact with the road.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TireContact {
    /// A linear spring that also pulls (never lifts off).
    #[default]
    Linear,
    /// Pushes only: no force when the tyre is off the road.
    Unilateral,
}

/// Everything the multibody corner needs.
#[derive(Debug, Clone, PartialEq)]
pub struct MultibodyParams {
    /// The hardpoints (spring and damper seats on the arm `spring_arm` names).
    pub corner: Corner,
    /// The sprung body's mass on its vertical guide, kg (> 0).
    pub body_mass_kg: f64,
    /// The lower control arm.
    pub lower_arm: Part,
    /// The upper control arm.
    pub upper_arm: Part,
    /// The unsprung body: upright, spindle, wheel, tyre (mass > 0).
    pub upright: Part,
    /// The spring.
    pub spring: Spring,
    /// The damper's force against its compression speed along its line
    /// (the `[damping]` law: linear, or bump and rebound tables).
    pub damper: DamperLaw,
    /// Bump and rebound stops on the damper's length, their travel from
    /// the static equilibrium (the `[stops]` table); `None`: no stops.
    pub stops: Option<Stops>,
    /// Tyre vertical rate, N/m (> 0).
    pub tire_rate_n_per_m: f64,
    /// Tyre vertical damping, N·s/m (≥ 0).
    pub tire_damping_n_s_per_m: f64,
    /// Linear or unilateral contact.
    pub tire_contact: TireContact,
    /// Gravity, m/s² (≥ 0), acting in −z on every part.
    pub gravity_m_s2: f64,
}

impl MultibodyParams {
    /// The defaults from quarter-car data: both arms slender rods of
    /// `arm_kg_per_m` per leg, the upright `wheel_mass_kg` at the wheel
    /// centre as a disc, a linear coil spring of `spring_rate_n_per_m` with
    /// the free length from equilibrium, no damping, linear contact.
    pub fn with_defaults(
        corner: &Corner,
        body_mass_kg: f64,
        wheel_mass_kg: f64,
        arm_kg_per_m: f64,
        spring_rate_n_per_m: f64,
        tire_rate_n_per_m: f64,
        gravity_m_s2: f64,
    ) -> MultibodyParams {
        let c = corner;
        MultibodyParams {
            corner: *c,
            body_mass_kg,
            lower_arm: Part::slender_wishbone(
                &c.lca_front,
                &c.lca_rear,
                &c.lca_outer,
                arm_kg_per_m,
            ),
            upper_arm: Part::slender_wishbone(
                &c.uca_front,
                &c.uca_rear,
                &c.uca_outer,
                arm_kg_per_m,
            ),
            upright: Part::wheel_disc(c, wheel_mass_kg),
            spring: Spring {
                law: SpringLaw::Linear {
                    rate_n_per_m: spring_rate_n_per_m,
                },
                free_length_m: None,
            },
            damper: DamperLaw::Linear(0.0),
            stops: None,
            tire_rate_n_per_m,
            tire_damping_n_s_per_m: 0.0,
            tire_contact: TireContact::Linear,
            gravity_m_s2,
        }
    }

    /// Checks every parameter; the first fault found, naming its key.
    /// (Whether a static equilibrium exists is found by
    /// [`super::statics::static_equilibrium`].)
    pub fn validate(&self) -> Result<(), ParamsError> {
        check(&self.corner).map_err(|e| ParamsError::Geometry {
            field: format!("{}_m", e.point),
            problem: e.problem,
        })?;
        crate::kinematics::design(&self.corner).map_err(|e| ParamsError::Geometry {
            field: "corner".into(),
            problem: e.0,
        })?;
        let positive = |field: &str, v: f64, strict: bool| {
            let ok = v.is_finite() && if strict { v > 0.0 } else { v >= 0.0 };
            if ok {
                Ok(())
            } else {
                Err(ParamsError::OutOfRange {
                    field: field.into(),
                    value: v,
                    problem: if strict {
                        "must be a finite number > 0".into()
                    } else {
                        "must be a finite number ≥ 0".into()
                    },
                })
            }
        };
        positive("body_mass_kg", self.body_mass_kg, true)?;
        self.lower_arm.validate("lower_arm", false)?;
        self.upper_arm.validate("upper_arm", false)?;
        self.upright.validate("upright", true)?;
        self.spring.law.validate()?;
        if let Some(l0) = self.spring.free_length_m {
            positive("spring.free_length_m", l0, true)?;
        }
        validate_damper(&self.damper)?;
        if let Some(st) = &self.stops {
            for (name, stop) in [("bump", &st.bump), ("rebound", &st.rebound)] {
                positive(&format!("stops.{name}.travel_m"), stop.travel_m, true)?;
                positive(
                    &format!("stops.{name}.rate_n_per_m"),
                    stop.rate_n_per_m,
                    false,
                )?;
                positive(
                    &format!("stops.{name}.cubic_n_per_m3"),
                    stop.cubic_n_per_m3,
                    false,
                )?;
            }
        }
        positive("tire_rate_n_per_m", self.tire_rate_n_per_m, true)?;
        positive("tire_damping_n_s_per_m", self.tire_damping_n_s_per_m, false)?;
        positive("gravity_m_s2", self.gravity_m_s2, false)?;
        Ok(())
    }
}
