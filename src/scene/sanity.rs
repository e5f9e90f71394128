//! Sanity warnings on a valid scene: numbers that pass
//! validation but are probably not what was meant. Each names the key to
//! check; they go to stderr and `--quiet` silences them. Checked:
//!
//! - ride frequency of the rigid model and wheel hop outside the bands of
//!   the car's `vehicle.class` ([`super::vehicle_class`]; passenger cars
//!   0.5–3 Hz and 5–25 Hz around their usual 1–1.5 Hz and 10–15 Hz);
//! - a rate that looks like N/mm entered as N/m (spring < 1 kN/m, tyre
//!   < 10 kN/m, stop < 100 N/m), a Young's modulus below 1 GPa (MPa or
//!   N/mm² entered as Pa);
//! - the spring's static sag at the damper beyond the whole travel between
//!   the stops;
//! - a load case with a negative wheel load (it cannot be driven), for the
//!   commands that show loads ([`load_case_warnings`]);
//! - explicit link loads whose sign is the opposite of the load cases' (tension
//!   and compression swapped);
//! - arms that cross in the suspension plane;
//! - the frame of the hardpoints (docs/hardpoints.md): a `_front` pivot
//!   behind its `_rear` one (x may point rearward), a contact patch off the
//!   ground z = 0, `vehicle.track_m` more than 2 % off twice the contact
//!   patch's y.
//!
//! Each warning has a name ([`ALLOWABLE`]) and names the keys the user set
//! (the wheel rate where the scene gives `wheel_rate_n_per_m`, not the coil
//! rate derived from it); the scene's `[warnings] allow = [...]` and the
//! command line's `--allow NAME` silence one by name.

use super::build_suspension::damper_motion_ratio;
use super::{Scene, SceneKind, WishboneScene};
use crate::model::Rayleigh;
use crate::rigid::rigid_model;
use crate::vehicle::report::loads_at;

/// 4 significant figures, the way messages print numbers.
pub fn sig4(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let digits = 3 - v.abs().log10().floor() as i32;
    if digits >= 0 {
        let d = digits as usize;
        format!("{v:.d$}")
    } else {
        let unit = 10f64.powi(-digits);
        format!("{:.0}", (v / unit).round() * unit)
    }
}

/// The warnings a scene may silence with `[warnings] allow = [...]` or a
/// command with `--allow NAME`.
pub const ALLOWABLE: [&str; 14] = [
    RIDE_FREQUENCY,
    WHEEL_HOP_FREQUENCY,
    SPRING_RATE_UNITS,
    TIRE_RATE_UNITS,
    STOP_RATE_UNITS,
    STATIC_SAG,
    YOUNGS_MODULUS_UNITS,
    LINK_LOAD_SIGN,
    CROSSING_ARMS_NAME,
    FRONT_BEHIND_REAR,
    GROUND_OFF_ORIGIN,
    TRACK_VS_CONTACT_PATCH,
    NEGATIVE_WHEEL_LOAD,
    REFERENCE_WITHHELD,
];

/// The ride frequency outside the class's band.
pub const RIDE_FREQUENCY: &str = "ride_frequency";
/// The wheel-hop frequency outside the class's band.
pub const WHEEL_HOP_FREQUENCY: &str = "wheel_hop_frequency";
/// A spring (or wheel) rate that looks like N/mm entered as N/m.
pub const SPRING_RATE_UNITS: &str = "spring_rate_units";
/// A tyre rate that looks like N/mm entered as N/m.
pub const TIRE_RATE_UNITS: &str = "tire_rate_units";
/// A stop rate that looks like N/mm entered as N/m.
pub const STOP_RATE_UNITS: &str = "stop_rate_units";
/// The static sag beyond the travel between the stops.
pub const STATIC_SAG: &str = "static_sag";
/// A Young's modulus that looks like MPa entered as Pa.
pub const YOUNGS_MODULUS_UNITS: &str = "youngs_modulus_units";
/// Explicit link loads with the opposite sign of the load cases'.
pub const LINK_LOAD_SIGN: &str = "link_load_sign";
/// The arms cross in the front view.
pub const CROSSING_ARMS_NAME: &str = "crossing_arms";
/// A load case with a negative wheel load.
pub const NEGATIVE_WHEEL_LOAD: &str = "negative_wheel_load";
/// Published reference values withheld (they are for another car).
pub const REFERENCE_WITHHELD: &str = "reference_withheld";
/// A `_front` pivot behind its `_rear` one.
pub const FRONT_BEHIND_REAR: &str = "front_behind_rear";
/// The contact patch not on the ground z = 0.
pub const GROUND_OFF_ORIGIN: &str = "ground_off_origin";
/// `vehicle.track_m` against twice the contact patch's y.
pub const TRACK_VS_CONTACT_PATCH: &str = "track_vs_contact_patch";

/// Checks the names of `--allow` (each one of [`ALLOWABLE`]); the error's
/// problem lists the valid names.
pub fn check_allowed(names: &[String]) -> Result<(), String> {
    for n in names {
        if !ALLOWABLE.contains(&n.as_str()) {
            let hint = super::suggest::nearest(n, ALLOWABLE.iter().copied())
                .map(|s| format!("did you mean `{s}`? "))
                .unwrap_or_default();
            return Err(format!(
                "`{n}` is not a warning that can be allowed: {hint}expected one of {}",
                ALLOWABLE
                    .iter()
                    .map(|k| format!("`{k}`"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
        }
    }
    Ok(())
}

/// The hint at the end of a warning: how to silence it.
fn silence_hint(name: &str) -> String {
    format!(" (if this is meant: --allow {name})")
}

/// The largest height of the contact patch off z = 0 that passes, m.
pub const GROUND_TOLERANCE_M: f64 = 1e-3;
/// The largest relative difference of the track from twice the contact
/// patch's y that passes.
pub const TRACK_TOLERANCE: f64 = 0.02;

/// `v` m in mm, rounded to the µm (so that 0.01 m is 10.00 mm, not 9.99999…).
fn mm(v: f64) -> f64 {
    (v * 1e6).round() / 1e3
}

/// The frame checks of the hardpoints: each `(name, warning)`.
pub fn frame_warnings(s: &WishboneScene) -> Vec<(&'static str, String)> {
    let c = &s.corner;
    let mut out = Vec::new();
    let silence = |name: &str| format!(" (if this is meant: [warnings] allow = [\"{name}\"])");
    for (arm, front, rear) in [
        ("lca", c.lca_front, c.lca_rear),
        ("uca", c.uca_front, c.uca_rear),
    ] {
        if front.x < rear.x {
            out.push((
                FRONT_BEHIND_REAR,
                format!(
                    "hardpoints.{arm}_front_m, hardpoints.{arm}_rear_m: the front pivot is {} mm behind the rear one: x may point rearward (the scene's x points forward, ISO 8855; `wishbone import --frame x-rearward` converts a file whose x points rearward){}",
                    sig4(mm(rear.x - front.x)),
                    silence(FRONT_BEHIND_REAR)
                ),
            ));
        }
    }
    let cp = c.contact_patch();
    if cp.z.abs() > GROUND_TOLERANCE_M {
        out.push((
            GROUND_OFF_ORIGIN,
            format!(
                "hardpoints.wheel_center_m, hardpoints.tire_radius_m: the contact patch is {} mm {} the frame's origin: the ground must be z = 0 (`wishbone import --ground-z` moves a file's points onto it){}",
                sig4(mm(cp.z.abs())),
                if cp.z < 0.0 { "below" } else { "above" },
                silence(GROUND_OFF_ORIGIN)
            ),
        ));
    }
    let track = s.vehicle.track_m;
    let from_patch = 2.0 * cp.y;
    let off = (track - from_patch) / track;
    if off.abs() > TRACK_TOLERANCE {
        out.push((
            TRACK_VS_CONTACT_PATCH,
            format!(
                "vehicle.track_m, hardpoints.wheel_center_m: the track is {} m but twice the contact patch's y is {} m ({} % {}): y = 0 may not be the car's centreline{}",
                sig4(track),
                sig4(from_patch),
                sig4(off.abs() * 100.0),
                if off > 0.0 { "narrower" } else { "wider" },
                silence(TRACK_VS_CONTACT_PATCH)
            ),
        ));
    }
    out.retain(|(name, _)| !s.allowed_warnings.iter().any(|a| a == name));
    out
}

/// The warnings of `scene`, each one line naming the key, without those the
/// scene allows; the load cases' warnings are [`load_case_warnings`], for
/// the commands that show loads.
pub fn warnings(scene: &Scene) -> Vec<String> {
    named_warnings(scene).into_iter().map(|(_, w)| w).collect()
}

/// [`warnings`] with their names ([`ALLOWABLE`]).
pub fn named_warnings(scene: &Scene) -> Vec<(&'static str, String)> {
    match &scene.kind {
        SceneKind::DoubleWishbone(s) => {
            let mut out = wishbone(s);
            out.retain(|(name, _)| !s.allowed_warnings.iter().any(|a| a == name));
            out
        }
        SceneKind::Frame(_) => Vec::new(),
    }
}

/// Load cases with a negative wheel load (they cannot be driven), for the
/// commands whose output they concern (`loads`, `run`). On the thesis' own
/// car the warning says that the load case is the thesis' data, kept as
/// published.
pub fn load_case_warnings(scene: &Scene) -> Vec<String> {
    named_load_case_warnings(scene)
        .into_iter()
        .map(|(_, w)| w)
        .collect()
}

/// [`load_case_warnings`] with their name, [`NEGATIVE_WHEEL_LOAD`].
pub fn named_load_case_warnings(scene: &Scene) -> Vec<(&'static str, String)> {
    let SceneKind::DoubleWishbone(s) = &scene.kind else {
        return Vec::new();
    };
    if s.allowed_warnings.iter().any(|a| a == NEGATIVE_WHEEL_LOAD) {
        return Vec::new();
    }
    // the thesis' load cases: its vehicle, speeds and joint levers as published
    let thesis_car = matches!(
        crate::scene::load_embedded_thesis(&[]).map(|t| t.kind),
        Ok(SceneKind::DoubleWishbone(t))
            if t.vehicle == s.vehicle && t.speeds_kmh == s.speeds_kmh && t.joints == s.joints
    );
    let mut out = Vec::new();
    for &v in &s.speeds_kmh {
        let l = loads_at(&s.vehicle, &s.joints, v);
        let cases = [
            ("braking, front axle", l.braking_level.front_n),
            ("braking, rear axle", l.braking_level.rear_n),
            ("cornering, inner wheels", l.cornering.inner_n),
            ("downhill, front axle", l.downhill.front_n),
            ("downhill, rear axle", l.downhill.rear_n),
            (
                "downhill braking, front axle",
                l.downhill_braking.axles.front_n,
            ),
            (
                "downhill braking, rear axle",
                l.downhill_braking.axles.rear_n,
            ),
        ];
        for (case, load) in cases {
            if load < 0.0 {
                let why = if thesis_car {
                    " This is the thesis' own load case (Ch. 2 data, Table 4.2), kept as published; its joint and link forces are not those of a car on the road"
                } else {
                    ""
                };
                out.push((
                    NEGATIVE_WHEEL_LOAD,
                    format!(
                        "vehicle.speeds_kmh, vehicle.curve_radius_m: at {v} km/h the {case} load is {} kN, negative: the car cannot be driven like this (it would tip or slide first).{why}",
                        sig4(load / 1e3)
                    ),
                ));
            }
        }
    }
    out
}

/// The rigid model's two frequencies, Hz (undamped).
pub fn rigid_frequencies_hz(s: &WishboneScene) -> [f64; 2] {
    let m = rigid_model(&s.quarter_car, Rayleigh::NONE);
    let (mb, mw) = (m.mass[(0, 0)], m.mass[(1, 1)]);
    // symmetric form M^-1/2 K M^-1/2
    let mut a = m.elastic_stiffness.clone();
    a[(0, 0)] /= mb;
    a[(1, 1)] /= mw;
    a[(0, 1)] /= (mb * mw).sqrt();
    a[(1, 0)] /= (mb * mw).sqrt();
    // eigenvalues of the symmetric 2×2, in closed form
    let (p, q, r) = (a[(0, 0)], a[(1, 1)], a[(0, 1)]);
    let mid = 0.5 * (p + q);
    let rad = (0.25 * (p - q).powi(2) + r * r).sqrt();
    let hz = |l: f64| l.max(0.0).sqrt() / std::f64::consts::TAU;
    [hz(mid - rad), hz(mid + rad)]
}

fn wishbone(s: &WishboneScene) -> Vec<(&'static str, String)> {
    let mut out: Vec<(&'static str, String)> = s
        .reference
        .withheld
        .iter()
        .map(|w| (REFERENCE_WITHHELD, w.clone()))
        .collect();
    let q = &s.quarter_car;
    let class = s.vehicle_class;
    let [ride, hop] = rigid_frequencies_hz(s);
    let band = |(lo, hi): (f64, f64)| {
        let usual = format!("outside the usual {lo}–{hi} Hz");
        match class {
            super::vehicle_class::VehicleClass::Passenger => usual,
            c => format!("{usual} of vehicle.class = \"{}\"", c.as_str()),
        }
    };
    let (lo, hi) = class.ride_hz();
    if !(lo..=hi).contains(&ride) {
        out.push((
            RIDE_FREQUENCY,
            format!(
                "{}, quarter_car.body_mass_kg: the ride frequency is {} Hz, {}",
                s.spring_rate_key,
                sig4(ride),
                band((lo, hi))
            ),
        ));
    }
    let (lo, hi) = class.wheel_hop_hz();
    if !(lo..=hi).contains(&hop) {
        out.push((
            WHEEL_HOP_FREQUENCY,
            format!(
                "quarter_car.tire_rate_n_per_m, quarter_car.wheel_mass_kg: the wheel hop frequency is {} Hz, {}",
                sig4(hop),
                band((lo, hi))
            ),
        ));
    }
    // the rate the user set: the coil's, or the wheel's where the scene gives that
    let given_spring = if s.spring_rate_key == "quarter_car.wheel_rate_n_per_m" {
        s.rates.wheel_rate_n_per_m
    } else {
        q.spring_rate_n_per_m
    };
    for (name, key, v, below) in [
        (SPRING_RATE_UNITS, s.spring_rate_key, given_spring, 1e3),
        (
            TIRE_RATE_UNITS,
            "quarter_car.tire_rate_n_per_m",
            q.tire_rate_n_per_m,
            1e4,
        ),
    ] {
        if v < below {
            out.push((
                name,
                format!(
                    "{key}: {} N/m looks like N/mm entered as N/m (did you mean {} N/m?)",
                    sig4(v),
                    sig4(v * 1e3)
                ),
            ));
        }
    }
    if let Some(st) = s.stops {
        for (key, v) in [
            ("stops.bump_rate_n_per_m", st.bump.rate_n_per_m),
            ("stops.rebound_rate_n_per_m", st.rebound.rate_n_per_m),
        ] {
            if v < 100.0 {
                out.push((
                    STOP_RATE_UNITS,
                    format!(
                        "{key}: {} N/m looks like N/mm entered as N/m (did you mean {} N/m?)",
                        sig4(v),
                        sig4(v * 1e3)
                    ),
                ));
            }
        }
        let mr = damper_motion_ratio(s);
        let sag = q.body_mass_kg * s.vehicle.gravity_m_s2 / (mr * q.spring_rate_n_per_m);
        let travel = st.bump.travel_m + st.rebound.travel_m;
        if sag > travel {
            out.push((
                STATIC_SAG,
                format!(
                    "{}, stops.rebound_travel_m: the spring's static sag of {} mm is more than the whole travel of {} mm between the stops",
                    s.spring_rate_key,
                    sig4(sag * 1e3),
                    sig4(travel * 1e3)
                ),
            ));
        }
    }
    if s.section.youngs_modulus_pa < 1e9 {
        out.push((
            YOUNGS_MODULUS_UNITS,
            format!(
                "links.section.youngs_modulus_pa: {} Pa looks like MPa (N/mm²) entered as Pa (steel is 2.1e11 Pa)",
                sig4(s.section.youngs_modulus_pa)
            ),
        ));
    }
    out.extend(
        link_load_sign_slips(s)
            .into_iter()
            .map(|w| (LINK_LOAD_SIGN, w)),
    );
    let h = &s.hardpoints;
    if segments_cross(
        h.upper_inner_m,
        h.upper_outer_m,
        h.lower_inner_m,
        h.lower_outer_m,
    ) {
        out.push((CROSSING_ARMS_NAME, CROSSING_ARMS.into()));
    }
    for (name, w) in out.iter_mut() {
        w.push_str(&silence_hint(name));
    }
    out.extend(frame_warnings(s));
    out
}

/// The crossing-arms warning: the keys that place the arms in the front view.
const CROSSING_ARMS: &str = "hardpoints.uca_front_m, hardpoints.uca_rear_m, hardpoints.uca_outer_m, hardpoints.lca_front_m, hardpoints.lca_rear_m, hardpoints.lca_outer_m: the upper and lower arms cross in the front view";

/// Whether segments ab and cd intersect (proper crossing or touching).
pub fn segments_cross(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let orient = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| {
        (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
    };
    let (d1, d2) = (orient(c, d, a), orient(c, d, b));
    let (d3, d4) = (orient(a, b, c), orient(a, b, d));
    d1 * d2 < 0.0 && d3 * d4 < 0.0
}

/// Explicit link loads whose signs are the opposite of what the vehicle's
/// own load cases give the same links (eqs 2.24–2.26 at the first speed):
/// most likely tension and compression swapped. Tension is positive.
fn link_load_sign_slips(s: &WishboneScene) -> Vec<String> {
    let (super::LinkLoadSource::Explicit(given), Some(&v)) = (&s.link_loads, s.speeds_kmh.first())
    else {
        return Vec::new();
    };
    let j = loads_at(&s.vehicle, &s.joints, v).joints;
    let mut out = Vec::new();
    for (key, given, cases) in [
        ("link_loads.upper_n", given.upper_n, j.upper_link_n()),
        ("link_loads.lower_n", given.lower_n, j.lower_link_n()),
    ] {
        if given * cases < 0.0 {
            let word = |f: f64| if f > 0.0 { "tension" } else { "compression" };
            out.push(format!(
                "{key}: {} N is {} (tension is positive), but the load cases at {v} km/h put this link in {} ({} N): a sign slip?",
                sig4(given),
                word(given),
                word(cases),
                sig4(cases)
            ));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn four_significant_figures() {
        assert_eq!(sig4(12.009), "12.01");
        assert_eq!(sig4(-8.6234), "-8.623");
        assert_eq!(sig4(0.02234), "0.02234");
        assert_eq!(sig4(2053.133), "2053");
        assert_eq!(sig4(12009.0), "12010");
    }

    /// The thesis' Table 4.3 forces (upper +2927 N tension, lower −12009 N
    /// compression) agree in sign with its load cases; a flipped sign is named.
    #[test]
    fn a_flipped_link_load_sign_is_named() {
        let scene = crate::scene::load_embedded_thesis(&[]).unwrap();
        assert!(warnings(&scene).iter().all(|w| !w.contains("sign slip")));
        let flipped =
            crate::scene::load_embedded_thesis(&["link_loads.lower_n=12009".into()]).unwrap();
        let w: Vec<String> = warnings(&flipped)
            .into_iter()
            .filter(|w| w.contains("sign slip"))
            .collect();
        assert_eq!(w.len(), 1, "{w:?}");
        assert!(
            w[0].starts_with("link_loads.lower_n: 12010 N is tension (tension is positive)")
                && w[0].contains("in compression"),
            "{w:?}"
        );
    }

    #[test]
    fn the_crossing_arms_warning_names_keys_that_exist() {
        let table: toml::Table = crate::scene::THESIS_SCENE.parse().unwrap();
        let points = table["hardpoints"].as_table().unwrap();
        let (keys, _) = CROSSING_ARMS.split_once(": ").unwrap();
        for key in keys.split(", ") {
            let name = key.strip_prefix("hardpoints.").unwrap();
            assert!(points.contains_key(name), "{key}");
        }
    }

    #[test]
    fn crossing_arms() {
        assert!(segments_cross(
            [0.0, 0.0],
            [1.0, 1.0],
            [0.0, 1.0],
            [1.0, 0.0]
        ));
        assert!(!segments_cross(
            [0.0, 0.0],
            [1.0, 0.0],
            [0.0, 1.0],
            [1.0, 1.0]
        ));
    }

    #[test]
    fn the_thesis_car_gives_the_curve_warning_only() {
        let scene = crate::scene::load_embedded_thesis(&[]).unwrap();
        // ride 1.45 Hz, hop 12.8 Hz: no frequency warning, no other warning
        assert_eq!(warnings(&scene), Vec::<String>::new());
        // the cornering case at 120 km/h on R = 100 m unloads the inner
        // wheels: inner load = m·g/2·(1 − 2h·a/(g·t))-like terms go negative
        // (eqs 2.7–2.12); said once, as the thesis' own data
        let w = load_case_warnings(&scene);
        assert_eq!(w.len(), 1, "{w:?}");
        assert!(
            w[0].contains("at 120 km/h the cornering, inner wheels load")
                && w[0].contains("the thesis' own load case"),
            "{w:?}"
        );
        // another car (a changed mass) gets the warning without the thesis note
        let other =
            crate::scene::load_embedded_thesis(&["vehicle.curve_radius_m=60".into()]).unwrap();
        let w = load_case_warnings(&other);
        assert!(
            !w.is_empty(),
            "a tighter curve unloads the inner wheels more"
        );
        for l in w {
            assert!(!l.contains("thesis"), "{l}");
        }
    }
}
