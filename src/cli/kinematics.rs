//! `wishbone kinematics`: the corner's exact kinematics against bump travel,
//! body roll and rack travel — camber, toe, caster, kingpin inclination,
//! scrub radius, trail, half-track change, recession, instant and roll
//! centres, anti-dive, motion ratios and wheel rate (docs/kinematics.md).

use super::SceneArgs;
use super::analysis_args::{OutputArgs, count, num};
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
fn range(flag: &str, text: &str, limit: f64) -> anyhow::Result<(f64, f64)> {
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

/// The three sweeps of a scene.
pub struct Kinematics {
    /// The scene.
    pub scene: WishboneScene,
    /// Curve context.
    pub context: Context,
    /// Bump sweep.
    pub bump: Vec<BumpPoint>,
    /// Roll sweep.
    pub roll: Vec<RollPoint>,
    /// Steer sweep.
    pub steer: Vec<SteerPoint>,
    /// The actuation (motion ratios, pushrod and rocker) along the sweeps.
    pub actuation: super::kinematics_actuation::ActuationSweeps,
}

fn unreachable(
    file: &str,
    flag: &str,
    what: &str,
    unit: &str,
    scale: f64,
    e: ReachError,
) -> anyhow::Error {
    anyhow::anyhow!(
        "{file}: {flag}: the linkage cannot reach {:+.1} {unit} of {what} (solved up to {:+.2} {unit}): {}",
        e.target * scale,
        e.reached * scale,
        e.reason
    )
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
    let (travel, roll_rad, rack_m) = (
        grid(bump.0, bump.1, points, 1e-3),
        grid(roll.0, roll.1, points, 1f64.to_radians()),
        grid(rack.0, rack.1, points, 1e-3),
    );
    let actuation = super::kinematics_actuation::sweeps(&s, &travel, &roll_rad, &rack_m).map_err(
        |(sweep, e)| match sweep {
            "bump" => unreachable(&scene.file, "--bump-mm", "bump travel", "mm", 1e3, e),
            "roll" => unreachable(
                &scene.file,
                "--roll-deg",
                "body roll",
                "°",
                1f64.to_degrees(),
                e,
            ),
            _ => unreachable(&scene.file, "--rack-mm", "rack travel", "mm", 1e3, e),
        },
    )?;
    let k = Kinematics {
        bump: curves::bump(c, &ctx, &travel)
            .map_err(|e| unreachable(&scene.file, "--bump-mm", "bump travel", "mm", 1e3, e))?,
        roll: curves::roll(c, &roll_rad).map_err(|e| {
            unreachable(
                &scene.file,
                "--roll-deg",
                "body roll",
                "°",
                1f64.to_degrees(),
                e,
            )
        })?,
        steer: curves::steer(c, &ctx, &rack_m)
            .map_err(|e| unreachable(&scene.file, "--rack-mm", "rack travel", "mm", 1e3, e))?,
        actuation,
        context: ctx,
        scene: s,
    };
    args.out.emit(
        |w| write_csv(w, &k),
        || to_json(&k),
        |w| print_table(w, &scene.title, &k),
    )?;
    Ok(ExitCode::SUCCESS)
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
    let anti_dive = 100.0 * ctx.wheelbase_m / ctx.cg_height_m * ctx.front_brake_fraction;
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
        "anti_dive_percent": opt(Some(anti_dive * m.sv_tan_angle)),
        "front_brake_fraction": ctx.front_brake_fraction,
        "camber_gain_deg_per_m": deg(d.camber_gain_rad_per_m),
        "bump_steer_deg_per_m": deg(d.bump_steer_rad_per_m),
    });
    // The rates as in the `suspension` block of `modes --json` / `loads --json`.
    if let (Value::Object(design), Value::Object(rates)) =
        (&mut design, super::json::suspension(&s.rates))
    {
        design.extend(rates);
    }
    design
}

fn to_json(k: &Kinematics) -> Value {
    let b = &k.bump;
    let col = |f: &dyn Fn(&BumpPoint) -> Value| b.iter().map(f).collect::<Vec<_>>();
    let r = &k.roll;
    let rcol = |f: &dyn Fn(&RollPoint) -> Value| r.iter().map(f).collect::<Vec<_>>();
    let st = &k.steer;
    let scol = |f: &dyn Fn(&SteerPoint) -> Value| st.iter().map(f).collect::<Vec<_>>();
    json!({
        "design": design_json(&k.scene, &k.context),
        "bump": {
            "travel_m": col(&|p| json!(p.travel_m)),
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
            "roll_deg": rcol(&|p| json!(deg(p.roll_rad))),
            "camber_deg": rcol(&|p| json!(deg(p.left.camber_rad))),
            "toe_deg": rcol(&|p| json!(deg(p.left.toe_rad))),
            "camber_right_deg": rcol(&|p| json!(deg(p.right.camber_rad))),
            "toe_right_deg": rcol(&|p| json!(deg(p.right.toe_rad))),
            "roll_centre_y_m": rcol(&|p| opt(p.roll_centre.map(|c| c[0]))),
            "roll_centre_height_m": rcol(&|p| opt(p.roll_centre.map(|c| c[1]))),
        },
        "steer": {
            "rack_m": scol(&|p| json!(p.rack_m)),
            "toe_left_deg": scol(&|p| json!(deg(p.toe_left_rad))),
            "toe_right_deg": scol(&|p| json!(deg(p.toe_right_rad))),
            "steer_left_deg": scol(&|p| json!(deg(p.steer_left_rad))),
            "steer_right_deg": scol(&|p| json!(deg(p.steer_right_rad))),
            "ackermann_percent": scol(&|p| opt(Some(p.ackermann_percent))),
        },
        "actuation": super::kinematics_actuation::to_json(&k.actuation),
    })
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

/// One row per sweep point: `sweep` (bump, roll, steer), then [`CSV_COLUMNS`].
fn write_csv(w: &mut dyn Write, k: &Kinematics) -> std::io::Result<()> {
    writeln!(w, "sweep,{}", CSV_COLUMNS.join(","))?;
    let row = |w: &mut dyn Write, sweep: &str, values: &[(&str, Option<f64>)]| {
        let cells: Vec<String> = CSV_COLUMNS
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
    for (p, a) in k.bump.iter().zip(&k.actuation.bump) {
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
    for (p, a) in k.roll.iter().zip(&k.actuation.roll) {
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
                ][..],
                &extra(a)[..],
            ]
            .concat(),
        )?;
    }
    for (p, a) in k.steer.iter().zip(&k.actuation.steer) {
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
        "  roll-centre height {} mm  camber gain {:.3}°/m  bump steer {:.3}°/m",
        or_dash(m.roll_centre_height_m(), 1e3, 1),
        deg(d.camber_gain_rad_per_m),
        deg(d.bump_steer_rad_per_m)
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
    for p in &k.bump {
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
    let travel: Vec<f64> = k.bump.iter().map(|p| p.travel_m).collect();
    super::kinematics_actuation::print(w, &k.actuation, &travel)?;
    writeln!(w, "\nRoll")?;
    writeln!(
        w,
        "  {:>8} {:>10} {:>10} {:>10} {:>10} {:>9} {:>9}",
        "roll°", "camber L°", "camber R°", "toe L°", "toe R°", "RC y mm", "RC z mm"
    )?;
    for p in &k.roll {
        writeln!(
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
    }
    writeln!(w, "\nSteer")?;
    writeln!(
        w,
        "  {:>8} {:>10} {:>10} {:>10} {:>10} {:>11}",
        "rack mm", "toe L°", "toe R°", "steer L°", "steer R°", "Ackermann %"
    )?;
    for p in &k.steer {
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
    writeln!(w, "\n{CONVENTIONS}")?;
    Ok(())
}
