//! The four load cases of Chapter 2 through `wishbone loads --json`, each
//! against its equation evaluated here by hand from Table 4.1, and the
//! equilibria they must satisfy.

use crate::util::{rel, run_json};

// Table 4.1 and Section 4.1
const M: f64 = 3050.0;
const G_ACC: f64 = 9.81;
const L: f64 = 2.9;
const L_F: f64 = 1.624;
const L_R: f64 = 1.276;
const H: f64 = 1.16;
const B_TRACK: f64 = 1.67;
const R: f64 = 100.0;
const F_S: f64 = 0.6;

fn case(v: &serde_json::Value, speed: usize, case: &str, key: &str) -> f64 {
    v["speeds"][speed]["load_cases"][case][key]
        .as_f64()
        .unwrap_or_else(|| panic!("{case}.{key}"))
}

#[test]
fn case_1_braking_on_level_ground_follows_eqs_2_5_and_2_6() {
    let v = run_json(&["loads", "--json"]);
    let (g, a) = (M * G_ACC, 5.8);
    assert!(
        rel(
            case(&v, 0, "braking_level", "front_axle_n"),
            (g * L_R + M * a * H) / L
        ) < 1e-12
    );
    assert!(
        rel(
            case(&v, 0, "braking_level", "rear_axle_n"),
            (g * L_F - M * a * H) / L
        ) < 1e-12
    );
}

#[test]
fn case_2_cornering_follows_eqs_2_10_and_2_11_and_sums_to_the_weight() {
    let v = run_json(&["loads", "--json"]);
    let g = M * G_ACC;
    for (i, kmh) in [80.0_f64, 120.0].iter().enumerate() {
        let lateral = (kmh / 3.6).powi(2) / (G_ACC * R);
        // β = 0: G_RS = G/B (V²/(gR)·H + B/2), G_LS = G/B (−V²/(gR)·H + B/2)
        assert!(
            rel(
                case(&v, i, "cornering", "outer_side_n"),
                g / B_TRACK * (lateral * H + B_TRACK / 2.0)
            ) < 1e-12
        );
        assert!(
            rel(
                case(&v, i, "cornering", "inner_side_n"),
                g / B_TRACK * (-lateral * H + B_TRACK / 2.0)
            ) < 1e-12
        );
        let sum =
            case(&v, i, "cornering", "outer_side_n") + case(&v, i, "cornering", "inner_side_n");
        assert!(rel(sum, g) < 1e-12);
        assert!(rel(case(&v, i, "cornering", "cornering_force_n"), F_S * g) < 1e-12); // eq 2.9
    }
}

#[test]
fn case_3_downhill_follows_eqs_2_13_and_2_14() {
    let v = run_json(&["loads", "--json"]);
    let (g, alpha) = (M * G_ACC, 11.0_f64.to_radians());
    assert!(
        rel(
            case(&v, 0, "downhill", "front_axle_n"),
            g / L * (H * alpha.sin() + L_R * alpha.cos())
        ) < 1e-12
    );
    assert!(
        rel(
            case(&v, 0, "downhill", "rear_axle_n"),
            g / L * (L_F * alpha.cos() - H * alpha.sin())
        ) < 1e-12
    );
}

#[test]
fn case_4_braking_downhill_balances_eqs_2_16_to_2_23() {
    let v = run_json(&["loads", "--json"]);
    let (g, alpha) = (M * G_ACC, 11.0_f64.to_radians());
    for (i, kmh) in [80.0_f64, 120.0].iter().enumerate() {
        let speed = kmh / 3.6;
        let drag = 0.32 * (0.8 * 1.961 * 2.22) * 1.228 / 2.0 * speed * speed; // eqs 2.19–2.20
        assert!(rel(case(&v, i, "downhill_braking", "drag_n"), drag) < 1e-12);
        let rolling = g * 0.015 * alpha.cos(); // eq 2.22
        assert!(
            rel(
                case(&v, i, "downhill_braking", "rolling_resistance_n"),
                rolling
            ) < 1e-12
        );
        let (front, rear) = (
            case(&v, i, "downhill_braking", "front_axle_n"),
            case(&v, i, "downhill_braking", "rear_axle_n"),
        );
        // the normal loads carry the weight's normal component (eqs 2.16 + 2.17)
        assert!(rel(front + rear, g * alpha.cos()) < 1e-12);
        // eq 2.23 at the friction limit: f_s (G_FA + G_RA) = m a − F_R − F_D + G sin α
        let inertia = case(&v, i, "downhill_braking", "inertia_force_n");
        assert!(
            rel(
                F_S * (front + rear),
                inertia - rolling - drag + g * alpha.sin()
            ) < 1e-12
        );
        assert!(
            rel(
                case(&v, i, "downhill_braking", "deceleration_m_s2"),
                inertia / M
            ) < 1e-12
        );
        // and the G_dyn of Table 4.2 is this front axle load times the Case 2 outer share
        let share = case(&v, i, "cornering", "outer_side_n") / g;
        assert!(rel(v["speeds"][i]["g_dyn_n"].as_f64().unwrap(), front * share) < 1e-12);
    }
}
