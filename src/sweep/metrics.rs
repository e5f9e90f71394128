//! What a sweep reports per variant: named metric groups, each a fixed list
//! of columns (name, unit) set by the base scene and a function filling them
//! from a solved variant. Every value comes from the analysis functions the
//! single-run commands use (`modes`, `frf`, `comfort`, `load-sweep`), with
//! their default grids ([`crate::analysis::suite`]), so a sweep row equals
//! those commands' JSON for the same `--set`.
//!
//! | group | columns | from |
//! |---|---|---|
//! | `modes` | `modes.<model>.<i>.omega_rad_s`, `….damping_ratio` | eq 3.41 ([`crate::modal`]), eq 3.37 |
//! | `ride` | `ride.<model>.frequency_hz` (mode 1), `ride.<model>.body_transmissibility` (\|X_body\| at ω₁) | eq 3.41, eq 3.40 |
//! | `comfort` | `comfort.<model>.<V>kmh.a_w_m_s2`, `….tire_load_rms_ratio`, `….suspension_deflection_rms_m` | ISO 2631-1, ISO 8608 ([`super::road_holding`]) |
//! | `buckling` | `buckling.<case>.lambda_cr`, `buckling.lambda_cr_min`, `buckling.max_load_ratio` | (K + λS₁)φ = 0 |
//! | `kinematics` | `kinematics.<name>` at design: spring and damper motion ratio, wheel and ride rate, ride frequency, camber gain, bump steer, roll-centre height (the `kinematics --json` design values); with an `[anti_roll_bar]` in the base scene also the axle's roll stiffness (total, springs, bar), the bar's and the drop link's motion ratios, the drop-link force at 1° and the roll gradient (`kinematics --json`'s `axle_roll`) | [`crate::kinematics::scene::design_metrics`], [`crate::kinematics::axle_roll`] |
//!
//! A scene with a `[multibody]` table adds the model `multibody` (its
//! linearisation at rest, [`crate::multibody::linear_model`]) to the
//! `modes`, `ride` and `comfort` groups: its `modes.multibody.*` are those
//! of `modes --json` (|λ| and −Re λ/|λ| of the damped eigenvalues), its
//! `ride.multibody.frequency_hz` the undamped ω₁/2π as for every model, its
//! tyre-load ratio over the static tyre load of its own equilibrium.
//!
//! A new group implements [`MetricGroup`] and joins [`group_names`] / [`build_group`].

use super::road_holding::random_road_rms;
use crate::analysis::frequency_response::{frequency_response, log_grid, quarter_car_response};
use crate::analysis::link_load_cases::{LoadCase, wishbone_load_cases, wishbone_unit_load_model};
use crate::analysis::load_sweep::linear_buckling;
use crate::analysis::ride_comfort::{RoadClass, ride_comfort};
use crate::analysis::suite::{COMFORT_F_MAX_HZ, COMFORT_F_MIN_HZ};
use crate::dynamics::Channel;
use crate::scene::WishboneScene;
use crate::scene::build::{MULTIBODY, SolvedModel, SolvedMultibody};
use std::f64::consts::TAU;

/// One output column.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Column {
    /// Dotted name, e.g. `comfort.rigid.80kmh.a_w_m_s2`.
    pub name: String,
    /// Unit, e.g. `m/s²`; `1` for ratios.
    pub unit: String,
}

impl Column {
    fn new(name: String, unit: &str) -> Column {
        Column {
            name,
            unit: unit.into(),
        }
    }
}

/// A variant ready for its metrics: the validated scene and its solved models.
pub struct Solved<'a> {
    /// The wishbone scene of the variant.
    pub scene: &'a WishboneScene,
    /// Its models (`rigid`, `fe`, `fe_loaded`, and `multibody`'s
    /// linearisation when the scene has a `[multibody]` table).
    pub models: &'a [SolvedModel],
    /// The multibody corner, when the scene has one: its modes from the
    /// complex eigenvalues and its static tyre load.
    pub multibody: Option<&'a SolvedMultibody>,
}

/// A named group of metric columns.
pub trait MetricGroup: Send + Sync {
    /// The group's name in `--metrics`.
    fn name(&self) -> &'static str;
    /// Its columns, fixed for the sweep.
    fn columns(&self) -> &[Column];
    /// Appends one value per column (NaN where there is none) for `v`.
    fn evaluate(&self, v: &Solved, out: &mut Vec<f64>) -> Result<(), String>;
}

/// What the groups need beyond the scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MetricOptions {
    /// The ISO 8608 road class of the comfort group.
    pub class: RoadClass,
    /// Points of the comfort group's log grid over 0.5–80 Hz (the `comfort`
    /// command's `--points`; 800 by default).
    pub comfort_points: usize,
}

/// The groups `--metrics` knows, in the default order.
pub fn group_names() -> &'static [&'static str] {
    &["modes", "ride", "comfort", "buckling", "kinematics"]
}

/// Builds group `name` for the `base` variant (its columns follow the base).
pub fn build_group(
    name: &str,
    base: &Solved,
    options: MetricOptions,
) -> Result<Box<dyn MetricGroup>, String> {
    Ok(match name {
        "modes" => Box::new(Modes::new(base)),
        "ride" => Box::new(Ride::new(base)),
        "comfort" => Box::new(Comfort::new(base, options.class, options.comfort_points)?),
        "buckling" => Box::new(BucklingGroup::new(base)),
        "kinematics" => Box::new(KinematicsGroup::new(base)),
        other => {
            return Err(format!(
                "--metrics: unknown group `{other}`: expected one of {}",
                group_names().join(", ")
            ));
        }
    })
}

fn model_of<'a>(v: &'a Solved, name: &str) -> Result<&'a SolvedModel, String> {
    v.models
        .iter()
        .find(|m| m.model.name == name)
        .ok_or_else(|| format!("the variant has no model `{name}`"))
}

/// ω and ξ of each mode of every model.
struct Modes {
    models: Vec<(String, usize)>,
    columns: Vec<Column>,
}

impl Modes {
    fn new(base: &Solved) -> Modes {
        let models: Vec<(String, usize)> = base
            .models
            .iter()
            .map(|m| (m.model.name.clone(), m.modes.omega_rad_s.len()))
            .collect();
        let mut columns = Vec::new();
        for (name, n) in &models {
            for i in 1..=*n {
                columns.push(Column::new(
                    format!("modes.{name}.{i}.omega_rad_s"),
                    "rad/s",
                ));
                columns.push(Column::new(format!("modes.{name}.{i}.damping_ratio"), "1"));
            }
        }
        Modes { models, columns }
    }
}

impl MetricGroup for Modes {
    fn name(&self) -> &'static str {
        "modes"
    }
    fn columns(&self) -> &[Column] {
        &self.columns
    }
    fn evaluate(&self, v: &Solved, out: &mut Vec<f64>) -> Result<(), String> {
        for (name, n) in &self.models {
            let m = model_of(v, name)?;
            if let (true, Some(mb)) = (name == MULTIBODY, v.multibody) {
                // as `modes --json` gives them: |λ| and −Re λ/|λ|
                for i in 0..*n {
                    match mb.modes.get(i) {
                        Some(x) => out.extend([x.natural_hz * TAU, x.damping_ratio]),
                        None => out.extend([f64::NAN, f64::NAN]),
                    }
                }
                continue;
            }
            let w = &m.modes.omega_rad_s;
            for i in 0..*n {
                match w.get(i) {
                    Some(&w) => out.extend([w, m.model.damping.ratio_at(w)]),
                    None => out.extend([f64::NAN, f64::NAN]),
                }
            }
        }
        Ok(())
    }
}

/// Ride frequency (mode 1) and body transmissibility there.
struct Ride {
    models: Vec<String>,
    columns: Vec<Column>,
}

impl Ride {
    fn new(base: &Solved) -> Ride {
        let models: Vec<String> = base.models.iter().map(|m| m.model.name.clone()).collect();
        let columns = models
            .iter()
            .flat_map(|n| {
                [
                    Column::new(format!("ride.{n}.frequency_hz"), "Hz"),
                    Column::new(format!("ride.{n}.body_transmissibility"), "m/m"),
                ]
            })
            .collect();
        Ride { models, columns }
    }
}

impl MetricGroup for Ride {
    fn name(&self) -> &'static str {
        "ride"
    }
    fn columns(&self) -> &[Column] {
        &self.columns
    }
    fn evaluate(&self, v: &Solved, out: &mut Vec<f64>) -> Result<(), String> {
        for name in &self.models {
            let m = model_of(v, name)?;
            let w1 = m.modes.omega_rad_s[0];
            let h =
                quarter_car_response(&m.model, w1).map_err(|e| format!("model `{name}`: {e}"))?;
            out.extend([m.modes.frequencies_hz()[0], h.body_displacement.norm()]);
        }
        Ok(())
    }
}

/// a_w, dynamic tire load RMS / static load and suspension deflection RMS per model and speed.
struct Comfort {
    models: Vec<String>,
    speeds_kmh: Vec<f64>,
    class: RoadClass,
    grid: Vec<f64>,
    columns: Vec<Column>,
}

impl Comfort {
    fn new(base: &Solved, class: RoadClass, points: usize) -> Result<Comfort, String> {
        let models: Vec<String> = base.models.iter().map(|m| m.model.name.clone()).collect();
        let speeds_kmh = base.scene.speeds_kmh.clone();
        let mut columns = Vec::new();
        for n in &models {
            for v in &speeds_kmh {
                columns.push(Column::new(format!("comfort.{n}.{v}kmh.a_w_m_s2"), "m/s²"));
                columns.push(Column::new(
                    format!("comfort.{n}.{v}kmh.tire_load_rms_ratio"),
                    "1",
                ));
                columns.push(Column::new(
                    format!("comfort.{n}.{v}kmh.suspension_deflection_rms_m"),
                    "m",
                ));
            }
        }
        Ok(Comfort {
            models,
            speeds_kmh,
            class,
            grid: log_grid(COMFORT_F_MIN_HZ, COMFORT_F_MAX_HZ, points)
                .map_err(|e| format!("--comfort-points: {e}"))?,
            columns,
        })
    }
}

impl MetricGroup for Comfort {
    fn name(&self) -> &'static str {
        "comfort"
    }
    fn columns(&self) -> &[Column] {
        &self.columns
    }
    fn evaluate(&self, v: &Solved, out: &mut Vec<f64>) -> Result<(), String> {
        for name in &self.models {
            let m = model_of(v, name)?;
            let err = |e: crate::analysis::AnalysisError| format!("model `{name}`: {e}");
            // g·uᵀMu, as `simulate` reports it (the tire carries every mass
            // that rises with the road: the links' too on the FE models).
            let static_n = crate::scene::build_suspension::static_wheel_load_n(
                &m.model,
                v.scene.vehicle.gravity_m_s2,
            )
            .ok_or_else(|| format!("model `{name}`: K + S is singular: no static wheel load"))?;
            let frf = frequency_response(&m.model, &self.grid).map_err(err)?;
            let channel = |c: Channel| &frf.channel(c).expect("every channel").values;
            for &kmh in &self.speeds_kmh {
                let speed = kmh / 3.6;
                let a_w = ride_comfort(
                    &self.grid,
                    channel(Channel::BodyAcceleration),
                    self.class,
                    speed,
                )
                .map_err(err)?
                .weighted_rms_m_per_s2;
                let tire =
                    random_road_rms(&self.grid, channel(Channel::TireForce), self.class, speed);
                let travel = random_road_rms(
                    &self.grid,
                    channel(Channel::SuspensionDeflection),
                    self.class,
                    speed,
                );
                out.extend([a_w, tire / static_n, travel]);
            }
        }
        Ok(())
    }
}

/// λ_cr of each load case on the FE model, the least, and the largest P/P_cr.
struct BucklingGroup {
    cases: Vec<String>,
    columns: Vec<Column>,
}

/// A load case's column label: its name, with `_<V>kmh` for per-speed cases.
fn case_label(c: &LoadCase) -> String {
    match c.speed_kmh {
        Some(v) => format!("{}_{v}kmh", c.name),
        None => c.name.clone(),
    }
}

impl BucklingGroup {
    fn new(base: &Solved) -> BucklingGroup {
        let cases: Vec<String> = wishbone_load_cases(base.scene)
            .iter()
            .map(case_label)
            .collect();
        let mut columns: Vec<Column> = cases
            .iter()
            .map(|c| Column::new(format!("buckling.{c}.lambda_cr"), "1"))
            .collect();
        columns.push(Column::new("buckling.lambda_cr_min".into(), "1"));
        columns.push(Column::new("buckling.max_load_ratio".into(), "1"));
        BucklingGroup { cases, columns }
    }
}

impl MetricGroup for BucklingGroup {
    fn name(&self) -> &'static str {
        "buckling"
    }
    fn columns(&self) -> &[Column] {
        &self.columns
    }
    fn evaluate(&self, v: &Solved, out: &mut Vec<f64>) -> Result<(), String> {
        let unit = wishbone_unit_load_model(v.scene).map_err(|e| format!("load sweep: {e}"))?;
        let cases = wishbone_load_cases(v.scene);
        let mut least = f64::INFINITY;
        for label in &self.cases {
            let lambda = match cases.iter().find(|c| &case_label(c) == label) {
                Some(c) => {
                    let forces: Vec<f64> = c.link_forces_n.iter().map(|(_, p)| *p).collect();
                    let s1 = unit.geometric_stiffness(&forces);
                    linear_buckling(&unit.elastic_stiffness, &s1)
                        .map_err(|e| format!("load case `{label}`: {e}"))?
                        .map_or(f64::NAN, |b| b.load_factor)
                }
                None => f64::NAN,
            };
            if lambda < least {
                least = lambda;
            }
            out.push(lambda);
        }
        if least.is_finite() {
            out.extend([least, 1.0 / least]);
        } else {
            // No case buckles: no λ_cr, and P/P_cr = 0 as in `load-sweep`.
            out.extend([f64::NAN, 0.0]);
        }
        Ok(())
    }
}

/// The corner's design-point kinematics (`kinematics --json`'s `design`).
struct KinematicsGroup {
    columns: Vec<Column>,
}

/// The kinematics group's columns: name and unit.
const KINEMATICS_COLUMNS: [(&str, &str); 8] = [
    ("spring_motion_ratio", "m/m"),
    ("damper_motion_ratio", "m/m"),
    ("wheel_rate_n_per_m", "N/m"),
    ("ride_rate_n_per_m", "N/m"),
    ("ride_frequency_hz", "Hz"),
    ("camber_gain_deg_per_m", "°/m"),
    ("bump_steer_deg_per_m", "°/m"),
    ("roll_centre_height_m", "m"),
];

/// The columns a base scene with an anti-roll bar adds (`kinematics --json`'s
/// `axle_roll`).
const AXLE_ROLL_COLUMNS: [(&str, &str); 7] = [
    ("roll_stiffness_n_m_per_deg", "N·m/°"),
    ("roll_stiffness_springs_n_m_per_deg", "N·m/°"),
    ("roll_stiffness_bar_n_m_per_deg", "N·m/°"),
    ("bar_motion_ratio_rad_per_m", "rad/m"),
    ("drop_link_motion_ratio", "m/m"),
    ("drop_link_force_at_1deg_n", "N"),
    ("roll_gradient_deg_per_g", "°/g"),
];

impl KinematicsGroup {
    fn new(base: &Solved) -> KinematicsGroup {
        let bar = base.scene.anti_roll_bar.is_some();
        let columns = KINEMATICS_COLUMNS
            .iter()
            .chain(AXLE_ROLL_COLUMNS.iter().filter(|_| bar))
            .map(|(name, unit)| Column::new(format!("kinematics.{name}"), unit))
            .collect();
        KinematicsGroup { columns }
    }
}

impl MetricGroup for KinematicsGroup {
    fn name(&self) -> &'static str {
        "kinematics"
    }
    fn columns(&self) -> &[Column] {
        &self.columns
    }
    fn evaluate(&self, v: &Solved, out: &mut Vec<f64>) -> Result<(), String> {
        let d = crate::kinematics::scene::design_metrics(v.scene);
        out.extend([
            d.spring_motion_ratio,
            d.damper_motion_ratio,
            d.wheel_rate_n_per_m,
            d.ride_rate_n_per_m,
            d.ride_frequency_hz,
            d.camber_gain_deg_per_m,
            d.bump_steer_deg_per_m,
            d.roll_centre_height_m,
        ]);
        if self.columns.len() > KINEMATICS_COLUMNS.len() {
            let r = v.scene.anti_roll_bar.as_ref().map(|a| a.roll);
            let per_deg = |f: fn(&crate::kinematics::axle_roll::AxleRoll) -> f64| {
                r.as_ref().map_or(f64::NAN, |r| f(r).to_radians())
            };
            out.extend([
                per_deg(|r| r.axle_n_m_per_rad),
                per_deg(|r| r.springs_n_m_per_rad),
                per_deg(|r| r.bar_n_m_per_rad),
                r.map_or(f64::NAN, |r| r.bar_motion_ratio_rad_per_m),
                r.map_or(f64::NAN, |r| r.drop_link_motion_ratio),
                r.map_or(f64::NAN, |r| r.drop_link_force_at_1deg_n),
                r.map_or(f64::NAN, |r| r.roll_gradient_rad_per_g.to_degrees()),
            ]);
        }
        Ok(())
    }
}
