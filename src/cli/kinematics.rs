//! `wishbone kinematics`: the corner's exact kinematics against bump travel,
//! body roll and rack travel — camber, toe, caster, kingpin inclination,
//! scrub radius, trail, half-track change, recession, instant and roll
//! centres, anti-dive, motion ratios and wheel rate (docs/kinematics.md).

use super::SceneArgs;
use super::analysis_args::{OutputArgs, count, num};
use crate::kinematics::axle_roll::{BarRollPoint, bar_roll};
use crate::kinematics::curves::{self, BumpPoint, Context, RollPoint, SteerPoint};
use crate::kinematics::scene::context;
use crate::kinematics::sweep::ReachError;
use crate::scene::WishboneScene;
use clap::Args;
use serde_json::{Value, json};
use std::io::Write;
use std::process::ExitCode;

/// Sign conventions, printed under every table and in `--help`.
pub const CONVENTIONS: &str = "Conventions (SAE J670 / ISO 8855, left front wheel; x forward, y left, z up): bump travel + up; camber − top inboard; toe + toe-in; caster + axis top rearward; KPI + axis top inboard; scrub radius + axis meets the ground inboard of the contact patch; trail + ahead of it; half-track change + outward; recession + rearward; roll + left side up (body about the x axis through the ground on the centreline); rack + toward the left; steer angle + left turn; motion ratio = spring compression per wheel travel.";

/// Arguments of `wishbone kinematics`.
#[derive(Debug, Args)]
#[command(after_long_help = CONVENTIONS)]
pub struct KinematicsArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// Bump travel range of the wheel centre, mm (bump +).
    #[arg(
        long,
        value_name = "MIN:MAX",
        default_value = "-80:80",
        allow_hyphen_values = true
    )]
    bump_mm: String,
    /// Body roll range, degrees (left side up +).
    #[arg(
        long,
        value_name = "MIN:MAX",
        default_value = "-4:4",
        allow_hyphen_values = true
    )]
    roll_deg: String,
    /// Rack travel range, mm (toward the left +).
    #[arg(
        long,
        value_name = "MIN:MAX",
        default_value = "-30:30",
        allow_hyphen_values = true
    )]
    rack_mm: String,
    /// Points per sweep, evenly spaced, ends included.
    #[arg(long, default_value_t = 33)]
    points: usize,
    #[command(flatten)]
    out: OutputArgs,
}

/// `MIN:MAX` of `flag`, finite, MIN < MAX, both within ±`limit`.
pub(super) fn range(flag: &str, text: &str, limit: f64) -> anyhow::Result<(f64, f64)> {
    let parsed = text
        .split_once(':')
        .and_then(|(a, b)| Some((a.trim().parse::<f64>().ok()?, b.trim().parse::<f64>().ok()?)));
    let Some((lo, hi)) = parsed else {
        anyhow::bail!("{flag}: must be MIN:MAX, e.g. -80:80, got `{text}`");
    };
    anyhow::ensure!(
        lo.is_finite() && hi.is_finite() && lo < hi,
        "{flag}: MIN must be less than MAX, both finite, got `{text}`"
    );
    anyhow::ensure!(
        lo >= -limit && hi <= limit,
        "{flag}: must lie within ±{limit}, got `{text}`"
    );
    Ok((lo, hi))
}

fn grid(lo: f64, hi: f64, n: usize, scale: f64) -> Vec<f64> {
    (0..n)
        .map(|i| scale * (lo + (hi - lo) * i as f64 / (n - 1) as f64))
        .collect()
}

/// Exit status when a sweep went beyond reach and the others' results were printed.
pub const EXIT_PARTIAL: u8 = 3;

/// The three sweeps of a scene; a point beyond the linkage's reach is `None`.
pub struct Kinematics {
    /// The scene.
    pub scene: WishboneScene,
    /// Curve context.
    pub context: Context,
    /// Bump sweep.
    pub bump: Vec<Option<BumpPoint>>,
    /// Roll sweep.
    pub roll: Vec<Option<RollPoint>>,
    /// The anti-roll bar along the roll sweep (scenes with a bar).
    pub bar_roll: Option<Vec<Option<BarRollPoint>>>,
    /// Steer sweep.
    pub steer: Vec<Option<SteerPoint>>,
    /// Where a sweep stopped short.
    pub unreached: Vec<Unreached>,
    /// The sweeps' parameters: bump travel (m), roll (rad), rack travel (m).
    pub grids: [Vec<f64>; 3],
    /// The actuation (motion ratios, pushrod and rocker) along the sweeps.
    pub actuation: super::kinematics_actuation::ActuationSweeps,
}

/// A sweep that stopped short of its range.
pub struct Unreached {
    /// `bump`, `roll` or `steer`.
    pub sweep: &'static str,
    /// The flag of its range.
    pub flag: &'static str,
    /// The value asked for and the last solved, in the sweep's SI unit (m, rad).
    pub target: f64,
    /// The last value solved.
    pub reached: f64,
    /// Why it stopped.
    pub reason: String,
    /// The one-line message.
    pub message: String,
}

fn unreachable(
    file: &str,
    sweep: &'static str,
    flag: &'static str,
    (what, unit, scale): (&str, &str, f64),
    e: ReachError,
) -> Unreached {
    Unreached {
        sweep,
        flag,
        target: e.target,
        reached: e.reached,
        message: format!(
            "{file}: {flag}: the linkage cannot reach {:+.1} {unit} of {what} (solved up to {:+.2} {unit}): {}",
            e.target * scale,
            e.reached * scale,
            e.reason
        ),
        reason: e.reason,
    }
}

/// The anti-roll bar at the roll points reached (`None` elsewhere), or why
/// the bar could not follow.
fn bar_along(
    s: &WishboneScene,
    roll_rad: &[f64],
    roll: &[Option<RollPoint>],
) -> Option<Result<Vec<Option<BarRollPoint>>, String>> {
    let a = s.anti_roll_bar.as_ref()?;
    let reached: Vec<f64> = roll_rad
        .iter()
        .zip(roll)
        .filter(|(_, p)| p.is_some())
        .map(|(&v, _)| v)
        .collect();
    Some(bar_roll(&s.corner, &a.bar, &reached).map(|pts| {
        let mut it = pts.into_iter();
        roll.iter()
            .map(|p| p.as_ref().and_then(|_| it.next()))
            .collect()
    }))
}

/// Runs the command.
pub fn run(args: &KinematicsArgs) -> anyhow::Result<ExitCode> {
    let bump = range("--bump-mm", &args.bump_mm, 500.0)?;
    let roll = range("--roll-deg", &args.roll_deg, 20.0)?;
    let rack = range("--rack-mm", &args.rack_mm, 300.0)?;
    let points = count("--points", args.points, 2, 2001)?;
    let scene = args.scene.load()?;
    let s = super::loads::wishbone_scene(&scene, "kinematics")?;
    let ctx = context(&s);
    let c = &s.corner;
    let file = &scene.file;
    let mut unreached = Vec::new();
    // per side of the design position, the wheel (left or right) that stops first
    let mut first = |sweep, flag, what, errors: Vec<ReachError>| {
        for positive in [true, false] {
            let side = errors
                .iter()
                .filter(|e| (e.target > 0.0) == positive)
                .min_by(|a, b| a.reached.abs().total_cmp(&b.reached.abs()));
            if let Some(e) = side {
                unreached.push(unreachable(file, sweep, flag, what, e.clone()));
            }
        }
    };
    let grids = [
        grid(bump.0, bump.1, points, 1e-3),
        grid(roll.0, roll.1, points, 1f64.to_radians()),
        grid(rack.0, rack.1, points, 1e-3),
    ];
    let (bump, errors) = curves::bump_partial(c, &ctx, &grids[0]);
    first("bump", "--bump-mm", ("bump travel", "mm", 1e3), errors);
    let roll_rad = &grids[1];
    let (roll, errors) = curves::roll_partial(c, roll_rad);
    first(
        "roll",
        "--roll-deg",
        ("body roll", "°", 1f64.to_degrees()),
        errors,
    );
    let (steer, errors) = curves::steer_partial(c, &ctx, &grids[2]);
    first("steer", "--rack-mm", ("rack travel", "mm", 1e3), errors);
    let bar_roll = match bar_along(&s, roll_rad, &roll) {
        None => None,
        Some(Ok(b)) => Some(b),
        Some(Err(reason)) => {
            unreached.push(Unreached {
                sweep: "roll",
                flag: "--roll-deg",
                target: roll_rad[roll_rad.len() - 1],
                reached: 0.0,
                message: format!(
                    "{file}: --roll-deg: anti_roll_bar: the bar cannot follow the roll: {reason}"
                ),
                reason,
            });
            Some(vec![None; roll.len()])
        }
    };
    let actuation = super::kinematics_actuation::sweeps(&s, &grids[0], &grids[1], &grids[2]);
    let k = Kinematics {
        bump,
        roll,
        bar_roll,
        steer,
        unreached,
        grids,
        actuation,
        context: ctx,
        scene: s,
    };
    args.out.emit(
        &args.scene.provenance("kinematics")?,
        |w| write_csv(w, &k),
        || to_json(&k),
        |w| print_table(w, &scene.title, &k),
    )?;
    if k.unreached.is_empty() {
        return Ok(ExitCode::SUCCESS);
    }
    for u in &k.unreached {
        eprintln!(
            "error: {} (the other sweeps' results are printed)",
            u.message
        );
    }
    Ok(ExitCode::from(EXIT_PARTIAL))
}

fn deg(v: f64) -> f64 {
    v.to_degrees()
}

fn opt(v: Option<f64>) -> Value {
    v.filter(|x| x.is_finite())
        .map_or(Value::Null, |x| json!(x))
}

fn pair(v: Option<[f64; 2]>) -> Value {
    v.map_or(Value::Null, |p| json!(p))
}

/// The `design` block: static values and rates.
pub fn design_json(s: &WishboneScene, ctx: &Context) -> Value {
    let d = &s.kinematics;
    let m = &d.metrics;
    let mut design = json!({
        "camber_deg": deg(m.camber_rad),
        "toe_deg": deg(m.toe_rad),
        "caster_deg": deg(m.caster_rad),
        "kingpin_deg": deg(m.kingpin_rad),
        "scrub_radius_m": m.scrub_radius_m,
        "mechanical_trail_m": m.mechanical_trail_m,
        "contact_patch_m": [m.contact_patch.x, m.contact_patch.y, m.contact_patch.z],
        "track_m": 2.0 * m.contact_patch.y,
        "fv_instant_centre_m": pair(m.fv_instant_centre),
        "fv_swing_arm_m": opt(Some(m.swing_arm_m())),
        "roll_centre_height_m": opt(m.roll_centre_height_m()),
        "sv_instant_centre_m": pair(m.sv_instant_centre),
        "anti_dive_percent": opt(Some(ctx.anti_dive_percent(m.sv_tan_angle))),
        "front_brake_fraction": ctx.front_brake_fraction,
        "camber_gain_deg_per_m": deg(d.camber_gain_rad_per_m),
        "bump_steer_deg_per_m": deg(d.bump_steer_rad_per_m),
        "roll_camber_deg_per_deg": opt(curves::roll_camber(&s.corner).ok()),
    });
    // The rates as in the `suspension` block of `modes --json` / `loads --json`.
    if let (Value::Object(design), Value::Object(rates)) =
        (&mut design, super::json::suspension(&s.rates))
    {
        design.extend(rates);
    }
    design
}

/// One JSON column over a sweep's points, `null` where a point is beyond reach.
fn column<T>(points: &[Option<T>], f: impl Fn(&T) -> Value) -> Vec<Value> {
    points
        .iter()
        .map(|p| p.as_ref().map_or(Value::Null, &f))
        .collect()
}

fn to_json(k: &Kinematics) -> Value {
    let b = &k.bump;
    let col = |f: &dyn Fn(&BumpPoint) -> Value| column(b, f);
    let r = &k.roll;
    let rcol = |f: &dyn Fn(&RollPoint) -> Value| column(r, f);
    let st = &k.steer;
    let scol = |f: &dyn Fn(&SteerPoint) -> Value| column(st, f);
    let grids = &k.grids;
    let mut doc = json!({
        "design": design_json(&k.scene, &k.context),
        "bump": {
            "travel_m": grids[0],
            "camber_deg": col(&|p| json!(deg(p.metrics.camber_rad))),
            "toe_deg": col(&|p| json!(deg(p.metrics.toe_rad))),
            "caster_deg": col(&|p| json!(deg(p.metrics.caster_rad))),
            "kingpin_deg": col(&|p| json!(deg(p.metrics.kingpin_rad))),
            "scrub_radius_m": col(&|p| json!(p.metrics.scrub_radius_m)),
            "mechanical_trail_m": col(&|p| json!(p.metrics.mechanical_trail_m)),
            "half_track_change_m": col(&|p| json!(p.half_track_change_m)),
            "wheel_recession_m": col(&|p| json!(p.wheel_recession_m)),
            "roll_centre_height_m": col(&|p| opt(p.metrics.roll_centre_height_m())),
            "fv_instant_centre_m": col(&|p| pair(p.metrics.fv_instant_centre)),
            "fv_swing_arm_m": col(&|p| opt(Some(p.metrics.swing_arm_m()))),
            "anti_dive_percent": col(&|p| opt(Some(p.anti_dive_percent))),
            "spring_motion_ratio": col(&|p| opt(Some(p.spring_motion_ratio))),
            "damper_motion_ratio": col(&|p| opt(Some(p.damper_motion_ratio))),
            "wheel_rate_n_per_m": col(&|p| opt(Some(p.wheel_rate_n_per_m))),
        },
        "roll": {
            "roll_deg": grids[1].iter().map(|&v| deg(v)).collect::<Vec<_>>(),
            "camber_deg": rcol(&|p| json!(deg(p.left.camber_rad))),
            "toe_deg": rcol(&|p| json!(deg(p.left.toe_rad))),
            "camber_right_deg": rcol(&|p| json!(deg(p.right.camber_rad))),
            "toe_right_deg": rcol(&|p| json!(deg(p.right.toe_rad))),
            "roll_centre_y_m": rcol(&|p| opt(p.roll_centre.map(|c| c[0]))),
            "roll_centre_height_m": rcol(&|p| opt(p.roll_centre.map(|c| c[1]))),
        },
        "steer": {
            "rack_m": grids[2],
            "toe_left_deg": scol(&|p| json!(deg(p.toe_left_rad))),
            "toe_right_deg": scol(&|p| json!(deg(p.toe_right_rad))),
            "steer_left_deg": scol(&|p| json!(deg(p.steer_left_rad))),
            "steer_right_deg": scol(&|p| json!(deg(p.steer_right_rad))),
            "ackermann_percent": scol(&|p| opt(Some(p.ackermann_percent))),
        },
        "actuation": super::kinematics_actuation::to_json(&k.actuation),
    });
    if let (Some(a), Some(bar)) = (&k.scene.anti_roll_bar, &k.bar_roll) {
        doc["axle_roll"] = super::json_roll::axle_roll(a);
        doc["roll"]["bar_twist_deg"] = json!(column(bar, |p| json!(deg(p.twist_rad))));
        doc["roll"]["drop_link_force_n"] = json!(column(bar, |p| json!(p.drop_link_force_n)));
    }
    if !k.unreached.is_empty() {
        doc["unreached"] = k
            .unreached
            .iter()
            .map(|u| {
                json!({
                    "sweep": u.sweep,
                    "flag": u.flag,
                    "target": u.target,
                    "reached": u.reached,
                    "unit": if u.sweep == "roll" { "rad" } else { "m" },
                    "reason": u.reason,
                })
            })
            .collect();
    }
    doc
}

/// The CSV columns after `sweep`; a sweep leaves the others empty.
const CSV_COLUMNS: [&str; 31] = [
    "travel_m",
    "roll_deg",
    "rack_m",
    "camber_deg",
    "toe_deg",
    "caster_deg",
    "kingpin_deg",
    "scrub_radius_m",
    "mechanical_trail_m",
    "half_track_change_m",
    "wheel_recession_m",
    "roll_centre_height_m",
    "fv_instant_centre_y_m",
    "fv_instant_centre_z_m",
    "anti_dive_percent",
    "spring_motion_ratio",
    "damper_motion_ratio",
    "wheel_rate_n_per_m",
    "camber_right_deg",
    "toe_right_deg",
    "roll_centre_y_m",
    "toe_left_deg",
    "steer_left_deg",
    "steer_right_deg",
    "ackermann_percent",
    "pushrod_ratio",
    "rocker_ratio",
    "rocker_angle_deg",
    "spring_force_n",
    "pushrod_force_n",
    "rocker_pivot_force_n",
];

fn cell(v: Option<f64>) -> String {
    v.filter(|x| x.is_finite()).map(num).unwrap_or_default()
}

/// The CSV columns the anti-roll bar adds to the roll rows (scenes with a bar).
const BAR_COLUMNS: [&str; 2] = ["bar_twist_deg", "drop_link_force_n"];

/// One row per sweep point: `sweep` (bump, roll, steer), then [`CSV_COLUMNS`]
/// (and [`BAR_COLUMNS`] with a bar); a point beyond reach has its parameter only.
fn write_csv(w: &mut dyn Write, k: &Kinematics) -> std::io::Result<()> {
    let mut columns: Vec<&str> = CSV_COLUMNS.to_vec();
    if k.bar_roll.is_some() {
        columns.extend(BAR_COLUMNS);
    }
    writeln!(w, "sweep,{}", columns.join(","))?;
    let row = |w: &mut dyn Write, sweep: &str, values: &[(&str, Option<f64>)]| {
        let cells: Vec<String> = columns
            .iter()
            .map(|c| {
                values
                    .iter()
                    .find(|(name, _)| name == c)
                    .map_or(String::new(), |(_, v)| cell(*v))
            })
            .collect();
        writeln!(w, "{sweep},{}", cells.join(","))
    };
    let extra = super::kinematics_actuation::csv_values;
    for ((p, &z), a) in k.bump.iter().zip(&k.grids[0]).zip(&k.actuation.bump) {
        let Some(p) = p else {
            row(w, "bump", &[("travel_m", Some(z))])?;
            continue;
        };
        let m = &p.metrics;
        let ic = m.fv_instant_centre;
        row(
            w,
            "bump",
            &[
                &[
                    ("travel_m", Some(p.travel_m)),
                    ("camber_deg", Some(deg(m.camber_rad))),
                    ("toe_deg", Some(deg(m.toe_rad))),
                    ("caster_deg", Some(deg(m.caster_rad))),
                    ("kingpin_deg", Some(deg(m.kingpin_rad))),
                    ("scrub_radius_m", Some(m.scrub_radius_m)),
                    ("mechanical_trail_m", Some(m.mechanical_trail_m)),
                    ("half_track_change_m", Some(p.half_track_change_m)),
                    ("wheel_recession_m", Some(p.wheel_recession_m)),
                    ("roll_centre_height_m", m.roll_centre_height_m()),
                    ("fv_instant_centre_y_m", ic.map(|c| c[0])),
                    ("fv_instant_centre_z_m", ic.map(|c| c[1])),
                    ("anti_dive_percent", Some(p.anti_dive_percent)),
                    ("spring_motion_ratio", Some(p.spring_motion_ratio)),
                    ("damper_motion_ratio", Some(p.damper_motion_ratio)),
                    ("wheel_rate_n_per_m", Some(p.wheel_rate_n_per_m)),
                ][..],
                &extra(a)[..],
            ]
            .concat(),
        )?;
    }
    for (i, ((p, &phi), a)) in k
        .roll
        .iter()
        .zip(&k.grids[1])
        .zip(&k.actuation.roll)
        .enumerate()
    {
        let Some(p) = p else {
            row(w, "roll", &[("roll_deg", Some(deg(phi)))])?;
            continue;
        };
        let bar = k.bar_roll.as_ref().and_then(|b| b[i]);
        row(
            w,
            "roll",
            &[
                &[
                    ("roll_deg", Some(deg(p.roll_rad))),
                    ("camber_deg", Some(deg(p.left.camber_rad))),
                    ("toe_deg", Some(deg(p.left.toe_rad))),
                    ("camber_right_deg", Some(deg(p.right.camber_rad))),
                    ("toe_right_deg", Some(deg(p.right.toe_rad))),
                    ("roll_centre_y_m", p.roll_centre.map(|c| c[0])),
                    ("roll_centre_height_m", p.roll_centre.map(|c| c[1])),
                    ("bar_twist_deg", bar.map(|b| deg(b.twist_rad))),
                    ("drop_link_force_n", bar.map(|b| b.drop_link_force_n)),
                ][..],
                &extra(a)[..],
            ]
            .concat(),
        )?;
    }
    for ((p, &r), a) in k.steer.iter().zip(&k.grids[2]).zip(&k.actuation.steer) {
        let Some(p) = p else {
            row(w, "steer", &[("rack_m", Some(r))])?;
            continue;
        };
        row(
            w,
            "steer",
            &[
                &[
                    ("rack_m", Some(p.rack_m)),
                    ("toe_left_deg", Some(deg(p.toe_left_rad))),
                    ("toe_right_deg", Some(deg(p.toe_right_rad))),
                    ("steer_left_deg", Some(deg(p.steer_left_rad))),
                    ("steer_right_deg", Some(deg(p.steer_right_rad))),
                    ("ackermann_percent", Some(p.ackermann_percent)),
                ][..],
                &extra(a)[..],
            ]
            .concat(),
        )?;
    }
    Ok(())
}

fn or_dash(v: Option<f64>, scale: f64, digits: usize) -> String {
    match v.filter(|x| x.is_finite()) {
        Some(x) => format!("{:.*}", digits, x * scale),
        None => "—".into(),
    }
}

fn print_table(w: &mut dyn Write, title: &str, k: &Kinematics) -> std::io::Result<()> {
    let s = &k.scene;
    let d = &s.kinematics;
    let m = &d.metrics;
    let r = &s.rates;
    writeln!(w, "{title}: kinematics of the left front corner")?;
    writeln!(w, "\nDesign position")?;
    writeln!(
        w,
        "  camber {:.3}°  toe {:.3}°  caster {:.3}°  KPI {:.3}°",
        deg(m.camber_rad),
        deg(m.toe_rad),
        deg(m.caster_rad),
        deg(m.kingpin_rad)
    )?;
    writeln!(
        w,
        "  scrub radius {:.1} mm  mechanical trail {:.1} mm  track {:.3} m",
        m.scrub_radius_m * 1e3,
        m.mechanical_trail_m * 1e3,
        2.0 * m.contact_patch.y
    )?;
    let ic = match m.fv_instant_centre {
        Some(c) => format!("y {:.3} m, z {:.3} m", c[0], c[1]),
        None => "at infinity (the arms are parallel in the front view)".into(),
    };
    writeln!(
        w,
        "  front-view instant centre {ic}; swing arm {} m",
        or_dash(Some(m.swing_arm_m()), 1.0, 3)
    )?;
    writeln!(
        w,
        "  roll-centre height {} mm  camber gain {:.3}°/m  bump steer {:.3}°/m  roll camber {}°/°",
        or_dash(m.roll_centre_height_m(), 1e3, 1),
        deg(d.camber_gain_rad_per_m),
        deg(d.bump_steer_rad_per_m),
        or_dash(curves::roll_camber(&s.corner).ok(), 1.0, 3)
    )?;
    writeln!(
        w,
        "  motion ratio spring {:.4}, damper {:.4}; wheel rate k·MR² = {:.1} N/mm (coil {:.1} N/mm)",
        r.spring_motion_ratio,
        r.damper_motion_ratio,
        r.wheel_rate_n_per_m / 1e3,
        r.spring_rate_n_per_m / 1e3
    )?;
    writeln!(
        w,
        "  ride rate {:.1} N/mm (tire {:.1} N/mm in series), ride frequency {:.3} Hz",
        r.ride_rate_n_per_m / 1e3,
        r.tire_rate_n_per_m / 1e3,
        r.ride_frequency_hz
    )?;
    if let Some(a) = &s.anti_roll_bar {
        super::json_roll::print_axle_roll(w, a, s.vehicle.mass_kg, s.vehicle.cg_height_m)?;
    }
    let beyond = |w: &mut dyn Write, sweep: &str| -> std::io::Result<()> {
        for u in k.unreached.iter().filter(|u| u.sweep == sweep) {
            writeln!(w, "  beyond reach ({}): {}", u.flag, u.reason)?;
        }
        Ok(())
    };
    writeln!(w, "\nBump")?;
    writeln!(
        w,
        "  {:>8} {:>8} {:>8} {:>8} {:>8} {:>9} {:>9} {:>8} {:>8} {:>10}",
        "z mm",
        "camber°",
        "toe°",
        "caster°",
        "KPI°",
        "½track mm",
        "recess mm",
        "RC mm",
        "MR",
        "k_w N/mm"
    )?;
    for (p, &z) in k.bump.iter().zip(&k.grids[0]) {
        let Some(p) = p else {
            writeln!(w, "  {:>8.1} beyond reach", z * 1e3)?;
            continue;
        };
        let m = &p.metrics;
        writeln!(
            w,
            "  {:>8.1} {:>8.3} {:>8.3} {:>8.3} {:>8.3} {:>9.2} {:>9.2} {:>8} {:>8.4} {:>10.2}",
            p.travel_m * 1e3,
            deg(m.camber_rad),
            deg(m.toe_rad),
            deg(m.caster_rad),
            deg(m.kingpin_rad),
            p.half_track_change_m * 1e3,
            p.wheel_recession_m * 1e3,
            or_dash(m.roll_centre_height_m(), 1e3, 1),
            p.spring_motion_ratio,
            p.wheel_rate_n_per_m / 1e3
        )?;
    }
    beyond(w, "bump")?;
    super::kinematics_actuation::print(w, &k.actuation, &k.grids[0])?;
    writeln!(w, "\nRoll")?;
    write!(
        w,
        "  {:>8} {:>10} {:>10} {:>10} {:>10} {:>9} {:>9}",
        "roll°", "camber L°", "camber R°", "toe L°", "toe R°", "RC y mm", "RC z mm"
    )?;
    if k.bar_roll.is_some() {
        write!(w, " {:>9} {:>10}", "twist°", "link N")?;
    }
    writeln!(w)?;
    for (i, (p, &phi)) in k.roll.iter().zip(&k.grids[1]).enumerate() {
        let Some(p) = p else {
            writeln!(w, "  {:>8.2} beyond reach", deg(phi))?;
            continue;
        };
        write!(
            w,
            "  {:>8.2} {:>10.3} {:>10.3} {:>10.3} {:>10.3} {:>9} {:>9}",
            deg(p.roll_rad),
            deg(p.left.camber_rad),
            deg(p.right.camber_rad),
            deg(p.left.toe_rad),
            deg(p.right.toe_rad),
            or_dash(p.roll_centre.map(|c| c[0]), 1e3, 1),
            or_dash(p.roll_centre.map(|c| c[1]), 1e3, 1)
        )?;
        if let Some(bar) = &k.bar_roll {
            let b = bar[i];
            write!(
                w,
                " {:>9} {:>10}",
                or_dash(b.map(|b| deg(b.twist_rad) + 0.0), 1.0, 3),
                or_dash(b.map(|b| b.drop_link_force_n + 0.0), 1.0, 1)
            )?;
        }
        writeln!(w)?;
    }
    beyond(w, "roll")?;
    writeln!(w, "\nSteer")?;
    writeln!(
        w,
        "  {:>8} {:>10} {:>10} {:>10} {:>10} {:>11}",
        "rack mm", "toe L°", "toe R°", "steer L°", "steer R°", "Ackermann %"
    )?;
    for (p, &r) in k.steer.iter().zip(&k.grids[2]) {
        let Some(p) = p else {
            writeln!(w, "  {:>8.1} beyond reach", r * 1e3)?;
            continue;
        };
        writeln!(
            w,
            "  {:>8.1} {:>10.3} {:>10.3} {:>10.3} {:>10.3} {:>11}",
            p.rack_m * 1e3,
            deg(p.toe_left_rad),
            deg(p.toe_right_rad),
            deg(p.steer_left_rad),
            deg(p.steer_right_rad),
            or_dash(Some(p.ackermann_percent), 1.0, 1)
        )?;
    }
    beyond(w, "steer")?;
    writeln!(w, "\n{CONVENTIONS}")?;
    Ok(())
}
