//! The thesis' published numbers (Chapter 4), reproduced by the library and
//! by the real binary. Each assertion cites its table or section.

use crate::util::{rel, run_json};
use wishbone::scene::build::solve_scene;
use wishbone::scene::{SceneKind, WishboneScene, load_embedded_thesis};
use wishbone::vehicle::joint_forces::joint_forces;
use wishbone::vehicle::report::load_report;
use wishbone::vehicle::wheel_load::WheelLoad;

fn thesis() -> WishboneScene {
    match load_embedded_thesis(&[]).unwrap().kind {
        SceneKind::DoubleWishbone(s) => *s,
        SceneKind::Frame(_) => unreachable!("the thesis scene is a double wishbone"),
    }
}

/// §4.2.1 (rigid), §4.3.1 (FE), §4.4.1 (FE under the Table 4.3 80 km/h forces).
const PUBLISHED_RAD_S: [(&str, [f64; 2]); 3] = [
    ("rigid", [9.101, 80.190]),
    ("fe", [9.032, 79.043]),
    ("fe_loaded", [8.005, 76.099]),
];

#[test]
fn natural_frequencies_match_sections_4_2_1_4_3_1_4_4_1() {
    let models = solve_scene(&load_embedded_thesis(&[]).unwrap()).unwrap();
    for (name, published) in PUBLISHED_RAD_S {
        let m = models.iter().find(|m| m.model.name == name).expect(name);
        for (i, p) in published.iter().enumerate() {
            let w = m.modes.omega_rad_s[i];
            assert!(rel(w, *p) <= 1e-4, "{name} ω{} = {w} vs thesis {p}", i + 1);
        }
    }
}

#[test]
fn modes_json_of_the_binary_carries_the_thesis_frequencies() {
    let v = run_json(&["modes", "--json"]);
    let models = v["models"].as_array().unwrap();
    let names: Vec<&str> = models.iter().map(|m| m["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["rigid", "fe", "fe_loaded"]);
    for (m, (name, published)) in models.iter().zip(PUBLISHED_RAD_S) {
        assert_eq!(m["name"], name);
        let w: Vec<f64> = m["natural_frequencies_rad_s"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        let hz: Vec<f64> = m["natural_frequencies_hz"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert_eq!(m["dof_count"].as_u64().unwrap() as usize, w.len());
        for i in 0..2 {
            assert!(
                rel(w[i], published[i]) <= 1e-4,
                "{name}: {} vs {}",
                w[i],
                published[i]
            );
            assert!(rel(hz[i] * 2.0 * std::f64::consts::PI, w[i]) < 1e-12);
        }
        assert!(w.windows(2).all(|p| p[0] <= p[1]), "{name} sorted");
        let ratios = m["damping_ratios"].as_array().unwrap();
        let (a1, a2) = (
            m["rayleigh"]["a1"].as_f64().unwrap(),
            m["rayleigh"]["a2"].as_f64().unwrap(),
        );
        for (r, w) in ratios.iter().zip(&w) {
            // eq 3.37
            assert!(rel(r.as_f64().unwrap(), a1 / (2.0 * w) + a2 * w / 2.0) < 1e-12);
        }
        assert_eq!(m["modes"].as_array().unwrap().len(), w.len());
    }
}

#[test]
fn rayleigh_coefficients_section_4_2_thesis_values_and_the_models_own() {
    // The scene uses the thesis' a₁ = 3.236, a₂ = 0.0045 (Section 4.2) and
    // reports eq 3.39 with the model's own ω₁, ω₂ beside them.
    let v = run_json(&["modes", "--json"]);
    let rigid = &v["models"][0];
    assert_eq!(rigid["rayleigh"]["a1"].as_f64(), Some(3.236));
    assert_eq!(rigid["rayleigh"]["a2"].as_f64(), Some(0.0045));
    // The rigid model's ω₁, ω₂ as §4.2.1 prints them (four digits).
    let [w1, w2] = PUBLISHED_RAD_S[0].1;
    let own_a1 = rigid["rayleigh_from_ratio"]["a1"].as_f64().unwrap();
    let own_a2 = rigid["rayleigh_from_ratio"]["a2"].as_f64().unwrap();
    // eq 3.39 evaluated independently here, with ξ = 0.2 (Table 4.4); the
    // printed ω's rounding (±0.0005 rad/s) moves a₁ by less than 1e-4.
    assert!(rel(own_a1, 0.2 * 2.0 * w1 * w2 / (w1 + w2)) < 1e-4);
    assert!(rel(own_a2, 0.2 * 2.0 / (w1 + w2)) < 1e-4);
    // and it lies within 1.1 % of the printed 3.236 (which follows from ω rounded to 9, 80)
    assert!(rel(own_a1, 3.236) < 0.011);
}

#[test]
fn static_loads_match_section_4_1() {
    let s = thesis();
    let r = load_report(&s.vehicle, &s.joints, &s.speeds_kmh);
    // "13164 N (G_FA) and 16755 N (G_RA) ... 6582 N (G_FAw)"
    assert!(rel(r.static_loads.front_axle_n, 13164.0) <= 2e-4);
    assert!(rel(r.static_loads.rear_axle_n, 16755.0) <= 2e-4);
    assert!(rel(r.static_loads.front_wheel_n, 6582.0) <= 2e-4);
}

#[test]
fn joint_forces_of_table_4_3_follow_from_the_loads_of_table_4_2() {
    let s = thesis();
    // Table 4.2 (G_dyn, S_dyn) → Table 4.3 (A_x, A_y, B_x, B_y)
    let rows = [
        ((17162.0, 9081.0), [2927.0, 463.0, 12009.0, 16698.0]),
        ((25992.0, 13754.0), [4434.0, 702.0, 18187.0, 25290.0]),
    ];
    for ((g, sd), table) in rows {
        let j = joint_forces(
            &WheelLoad {
                vertical_n: g,
                lateral_n: sd,
            },
            &s.joints,
        );
        for (name, value, published) in [
            ("A_x", j.a_x, table[0]),
            ("A_y", j.a_y, table[1]),
            ("B_x", j.b_x, table[2]),
            ("B_y", j.b_y, table[3]),
        ] {
            // Table 4.3 is printed to whole newtons. Seven of the eight values
            // agree to 0.05 %; A_y at 80 km/h is 463.6 N against the printed
            // 463 (0.13 %, 0.6 N): with δ = 9° exactly, A_y/A_x = tan 9°, while
            // 463/2927 is tan 8.99° — the table's own rounding.
            let tolerance = if name == "A_y" && g == 17162.0 {
                1.5e-3
            } else {
                5e-4
            };
            assert!(
                rel(value, published) <= tolerance,
                "{name} = {value} vs Table 4.3 {published}"
            );
        }
    }
}

#[test]
fn dynamic_wheel_load_g_dyn_within_half_a_percent_of_table_4_2() {
    let v = run_json(&["loads", "--json"]);
    let speeds = v["speeds"].as_array().unwrap();
    for (entry, (kmh, published)) in speeds.iter().zip([(80.0, 17162.0), (120.0, 25992.0)]) {
        assert_eq!(entry["speed_kmh"].as_f64(), Some(kmh));
        let g = entry["g_dyn_n"].as_f64().unwrap();
        assert!(
            rel(g, published) <= 5e-3,
            "G_dyn {g} vs Table 4.2 {published}"
        );
        // S_dyn is eq 2.9 on that wheel: not the thesis' 0.529 ratio (README: thesis vs physics)
        assert!(rel(entry["s_dyn_n"].as_f64().unwrap(), 0.6 * g) < 1e-12);
        // B_x = S + A_x and B_y = G − A_y (eqs 2.25–2.26), link forces +A_x and −B_x
        let j = &entry["joint_forces_n"];
        let f = |k: &str| j[k].as_f64().unwrap();
        assert!(rel(f("b_x"), entry["s_dyn_n"].as_f64().unwrap() + f("a_x")) < 1e-12);
        assert!(rel(f("b_y"), g - f("a_y")) < 1e-12);
        assert_eq!(
            entry["link_axial_forces_n"]["upper"].as_f64(),
            Some(f("a_x"))
        );
        assert_eq!(
            entry["link_axial_forces_n"]["lower"].as_f64(),
            Some(-f("b_x"))
        );
    }
    let st = &v["static"];
    assert!(rel(st["front_axle_n"].as_f64().unwrap(), 13164.0) <= 2e-4);
    assert!(rel(st["rear_axle_n"].as_f64().unwrap(), 16755.0) <= 2e-4);
    assert!(rel(st["front_wheel_n"].as_f64().unwrap(), 6582.0) <= 2e-4);
}

#[test]
fn coil_rate_of_eq_3_12_is_334_n_per_mm_not_the_340_of_table_4_4() {
    // docs/derivations.md, "Coil spring rate": eq 3.12 with d = 21.2 mm,
    // G = 82 730 N/mm², n = 6.25, R = 50 mm gives 334.2 N/mm; the thesis uses 340 N/mm.
    let s = thesis();
    let k = s.coil.unwrap().rate_n_per_m();
    let by_hand = 8.273e10 * 0.0212_f64.powi(4) / (64.0 * 6.25 * 0.05_f64.powi(3));
    assert!(rel(k, by_hand) < 1e-12);
    assert!((k / 1e3 - 334.2).abs() < 0.05);
    assert_eq!(s.quarter_car.spring_rate_n_per_m, 340.0e3);
}

#[test]
fn loaded_frequencies_from_the_120_kmh_forces_fall_further() {
    // Not in the thesis: the 120 km/h row of Table 4.3 lowers ω further
    // (7.344, 74.547: docs/derivations.md, "The loaded FE model at the 120 km/h forces").
    let scene = load_embedded_thesis(&[
        "link_loads.upper_n=4434".into(),
        "link_loads.lower_n=-18187".into(),
    ])
    .unwrap();
    let models = solve_scene(&scene).unwrap();
    let w = &wishbone::scene::build::find(&models, wishbone::model_id::ModelId::FeLoaded)
        .unwrap()
        .modes
        .omega_rad_s;
    assert!(w[0] < 8.005 && w[1] < 76.099);
    assert!(
        (w[0] - 7.344).abs() < 5e-3 && (w[1] - 74.547).abs() < 5e-3,
        "{w:?}"
    );
}
