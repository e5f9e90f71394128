//! The kinematic curves as a figure, from the exact 3-D solution (the
//! `kinematics` command's sweeps, [`crate::kinematics::curves`];
//! conventions in docs/kinematics.md): over bump travel the camber, toe
//! (bump steer), half-track change, roll-centre height and the motion ratios
//! (spring, damper and, with an anti-roll bar, its drop link); over body
//! roll the roll centre's height and lateral migration; over rack travel the
//! steer angles and Ackermann. The travel spans the scene's stops (rebound
//! to bump) or `--bump-mm`, else ±80 mm; each curve has its own colour. A
//! sweep beyond the linkage's reach draws what it reached and says where it
//! stopped in the legend.

use super::chart::{Figure, Panel, Series};
use super::style::Rgb;
use crate::kinematics::anti_roll_bar::BarLinkage;
use crate::kinematics::curves::{self, BumpPoint};
use crate::kinematics::scene::context;
use crate::kinematics::solver::{Input, Linkage};
use crate::kinematics::sweep::ReachError;
use crate::scene::WishboneScene;

/// The travel the figure spans without stops or `--bump-mm`, mm either side
/// of design (the Kinematics tab's range).
pub const TRAVEL_MM: f64 = 80.0;
/// Points of each sweep drawn.
pub const POINTS: usize = 161;
/// The body roll drawn, ° either side (the `kinematics` command's default).
pub const ROLL_DEG: f64 = 4.0;
/// The rack travel drawn, mm either side (the `kinematics` command's default).
pub const RACK_MM: f64 = 30.0;

/// One colour per curve (Okabe–Ito and Tableau hues, told apart in print):
/// as many as the figure has curves, so that none repeats.
const PALETTE: [Rgb; 12] = [
    (204, 121, 167),
    (86, 180, 233),
    (230, 159, 0),
    (120, 80, 170),
    (0, 114, 178),
    (213, 94, 0),
    (0, 158, 115),
    (160, 60, 60),
    (90, 90, 90),
    (140, 140, 0),
    (0, 90, 90),
    (225, 60, 120),
];

/// The bump travel drawn, m: `flag` when given, else from the scene's stops
/// (−rebound … +bump travel), else ±[`TRAVEL_MM`].
pub fn travel_range_m(s: &WishboneScene, flag: Option<(f64, f64)>) -> (f64, f64) {
    if let Some(r) = flag {
        return r;
    }
    match &s.stops {
        Some(st) => (-st.rebound.travel_m, st.bump.travel_m),
        None => (-TRAVEL_MM / 1e3, TRAVEL_MM / 1e3),
    }
}

fn grid(lo: f64, hi: f64) -> Vec<f64> {
    (0..POINTS)
        .map(|i| lo + (hi - lo) * i as f64 / (POINTS - 1) as f64)
        .collect()
}

/// A legend line for each side of a sweep that stopped short.
fn stopped(what: &str, unit: &str, scale: f64, errors: &[ReachError]) -> Vec<String> {
    errors
        .iter()
        .map(|e| {
            format!(
                "{what} beyond reach past {:+.1} {unit}: {}",
                e.reached * scale,
                e.reason.split(';').next().unwrap_or(&e.reason)
            )
        })
        .collect()
}

/// The kinematics figure of `s`, bump travel over `bump_travel_m`
/// ([`travel_range_m`]).
pub fn kinematics(s: &WishboneScene, bump_travel_m: Option<(f64, f64)>) -> anyhow::Result<Figure> {
    let (lo, hi) = travel_range_m(s, bump_travel_m);
    let ctx = context(s);
    let travel = grid(lo, hi);
    let (bump, bump_errors) = curves::bump_partial(&s.corner, &ctx, &travel);
    let roll_rad: Vec<f64> = grid(-ROLL_DEG, ROLL_DEG)
        .iter()
        .map(|d| d.to_radians())
        .collect();
    let (roll, roll_errors) = curves::roll_partial(&s.corner, &roll_rad);
    let rack: Vec<f64> = grid(-RACK_MM / 1e3, RACK_MM / 1e3);
    let (steer, steer_errors) = curves::steer_partial(&s.corner, &ctx, &rack);
    let bump: Vec<BumpPoint> = bump.into_iter().flatten().collect();
    anyhow::ensure!(
        bump.len() > 1,
        "kinematics figure: the linkage reaches no bump travel in {:.1}…{:.1} mm: {}",
        lo * 1e3,
        hi * 1e3,
        bump_errors
            .first()
            .map_or(String::new(), |e| e.reason.clone())
    );
    let roll: Vec<_> = roll.into_iter().flatten().collect();
    let steer: Vec<_> = steer.into_iter().flatten().collect();
    let mut colours = PALETTE.iter().copied().cycle();
    let mut series = |name: &str, points: Vec<(f64, f64)>| Series {
        name: name.into(),
        rgb: colours.next().expect("cycled"),
        points: points.into_iter().filter(|p| p.1.is_finite()).collect(),
        dashed: false,
    };
    let over_bump = |f: &dyn Fn(&BumpPoint) -> f64| -> Vec<(f64, f64)> {
        bump.iter().map(|p| (p.travel_m * 1e3, f(p))).collect()
    };
    let travel_label = "wheel-centre travel (mm, bump +)";
    let panel = |x: &str, y: &str, series: Vec<Series>| Panel {
        x_label: x.into(),
        y_label: y.into(),
        series,
        ..Panel::default()
    };
    let mut ratios = vec![
        series("spring motion ratio", over_bump(&|p| p.spring_motion_ratio)),
        series("damper motion ratio", over_bump(&|p| p.damper_motion_ratio)),
    ];
    if let Some(a) = &s.anti_roll_bar {
        let linkage = Linkage::new(&s.corner);
        let bar = BarLinkage::new(&a.bar).map_err(|e| anyhow::anyhow!("{}", e.problem))?;
        let input = |z| Input {
            travel_m: z,
            ..Input::default()
        };
        let states = crate::kinematics::sweep::sweep_partial(&linkage, &travel, input).0;
        let points: Vec<(f64, f64)> = travel
            .iter()
            .zip(&states)
            .filter_map(|(&z, st)| {
                let st = st.as_ref()?;
                let pose = bar.pose(&linkage, st).ok()?;
                let t = linkage.tangent(st, &input(z))?;
                Some((z * 1e3, bar.rates(&linkage, st, &pose, &t).1))
            })
            .collect();
        ratios.push(series("drop-link motion ratio (anti-roll bar)", points));
    }
    let deg = f64::to_degrees;
    let panels = vec![
        panel(
            travel_label,
            "camber (°)",
            vec![series(
                "camber γ: top inboard −",
                over_bump(&|p| deg(p.metrics.camber_rad)),
            )],
        ),
        panel(
            travel_label,
            "toe (°)",
            vec![series(
                "toe (bump steer): toe-in +",
                over_bump(&|p| deg(p.metrics.toe_rad)),
            )],
        ),
        panel(
            travel_label,
            "half-track (mm)",
            vec![series(
                "half-track change: outward +",
                over_bump(&|p| p.half_track_change_m * 1e3),
            )],
        ),
        panel(
            travel_label,
            "roll centre (mm)",
            vec![series(
                "roll-centre height over bump",
                over_bump(&|p| p.metrics.roll_centre_height_m().unwrap_or(f64::NAN) * 1e3),
            )],
        ),
        panel(travel_label, "motion ratio", ratios),
        panel(
            "body roll (°, left side up +)",
            "roll centre (mm)",
            vec![
                series(
                    "roll-centre height in roll",
                    roll.iter()
                        .map(|p| {
                            (
                                deg(p.roll_rad),
                                p.roll_centre.map_or(f64::NAN, |c| c[1] * 1e3),
                            )
                        })
                        .collect(),
                ),
                series(
                    "roll-centre lateral migration (y, left +)",
                    roll.iter()
                        .map(|p| {
                            (
                                deg(p.roll_rad),
                                p.roll_centre.map_or(f64::NAN, |c| c[0] * 1e3),
                            )
                        })
                        .collect(),
                ),
            ],
        ),
        panel(
            "rack travel (mm, toward the left +)",
            "steer angle (°)",
            vec![
                series(
                    "steer angle left wheel: left turn +",
                    steer
                        .iter()
                        .map(|p| (p.rack_m * 1e3, deg(p.steer_left_rad)))
                        .collect(),
                ),
                series(
                    "steer angle right wheel: left turn +",
                    steer
                        .iter()
                        .map(|p| (p.rack_m * 1e3, deg(p.steer_right_rad)))
                        .collect(),
                ),
            ],
        ),
        panel(
            "rack travel (mm, toward the left +)",
            "Ackermann (%)",
            vec![series(
                "Ackermann % (100: ideal)",
                steer
                    .iter()
                    .map(|p| (p.rack_m * 1e3, p.ackermann_percent))
                    .collect(),
            )],
        ),
    ];
    let mut notes: Vec<(String, Rgb)> = Vec::new();
    for line in stopped("bump", "mm", 1e3, &bump_errors)
        .into_iter()
        .chain(stopped("roll", "°", 1f64.to_degrees(), &roll_errors))
        .chain(stopped("rack", "mm", 1e3, &steer_errors))
    {
        notes.push((line, super::style::MARK));
    }
    let range = match (bump_travel_m, &s.stops) {
        (Some(_), _) => "--bump-mm",
        (None, Some(_)) => "the stops",
        (None, None) => "±80 mm",
    };
    Ok(Figure {
        title: format!(
            "Kinematics (exact 3-D solution; SAE J670 / ISO 8855 signs), travel {:.0}…{:+.0} mm ({range})",
            lo * 1e3,
            hi * 1e3
        ),
        panels,
        notes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::SceneKind;

    fn scene(rel: &str) -> WishboneScene {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(rel);
        match crate::scene::load(&path, &[]).unwrap().kind {
            SceneKind::DoubleWishbone(s) => *s,
            SceneKind::Frame(_) => unreachable!(),
        }
    }

    fn x_range(s: &Series) -> (f64, f64) {
        (s.points[0].0, s.points[s.points.len() - 1].0)
    }

    #[test]
    fn the_travel_spans_the_stops_or_the_flag_and_every_curve_has_its_colour() {
        // the starter's stops: 70 mm of bump, 80 mm of rebound
        let s = scene("scenes/starter/passenger_car.toml");
        let st = s.stops.unwrap();
        let fig = kinematics(&s, None).unwrap();
        let camber = &fig.panels[0].series[0];
        let (lo, hi) = x_range(camber);
        assert!(
            (lo + st.rebound.travel_m * 1e3).abs() < 1e-9
                && (hi - st.bump.travel_m * 1e3).abs() < 1e-9,
            "{lo} {hi}"
        );
        let fig = kinematics(&s, Some((-0.05, 0.03))).unwrap();
        let (lo, hi) = x_range(&fig.panels[0].series[0]);
        assert!((lo + 50.0).abs() < 1e-9 && (hi - 30.0).abs() < 1e-9);
        for (file, curves) in [
            ("scenes/passenger_car_arb.toml", 12),
            ("scenes/thesis.toml", 11),
        ] {
            let fig = kinematics(&scene(file), None).unwrap();
            let all: Vec<&Series> = fig.panels.iter().flat_map(|p| &p.series).collect();
            assert_eq!(all.len(), curves, "{file}");
            for (i, a) in all.iter().enumerate() {
                assert!(
                    all[..i].iter().all(|b| b.rgb != a.rgb),
                    "{file}: {} repeats a colour",
                    a.name
                );
                assert!(a.points.len() > 100, "{}", a.name);
            }
            assert_eq!(fig.panels.len(), 8);
        }
    }

    /// The curves against the design values computed apart ([`crate::kinematics::design`]):
    /// the roll centre at zero travel and roll, the motion ratios at zero
    /// travel, the drop link's at design ([`crate::kinematics::axle_roll`]).
    #[test]
    fn the_curves_pass_through_the_design_values() {
        let s = scene("scenes/passenger_car_arb.toml");
        let fig = kinematics(&s, None).unwrap();
        let at_zero = |p: usize, k: usize| {
            let pts = &fig.panels[p].series[k].points;
            pts.iter().find(|q| q.0.abs() < 1e-9).unwrap().1
        };
        let rc = s.kinematics.roll_centre_height_m().unwrap() * 1e3;
        assert!((at_zero(3, 0) - rc).abs() < 1e-9);
        assert!((at_zero(5, 0) - rc).abs() < 1e-6);
        assert!(at_zero(5, 1).abs() < 1e-9);
        assert!((at_zero(4, 0) - s.rates.spring_motion_ratio).abs() < 1e-12);
        assert!((at_zero(4, 1) - s.rates.damper_motion_ratio).abs() < 1e-12);
        let bar = s.anti_roll_bar.unwrap().roll;
        assert!((at_zero(4, 2) - bar.drop_link_motion_ratio).abs() < 1e-12);
    }
}
