//! The anti-roll bar and the axle in roll through the real binary
//! (`scenes/passenger_car_arb.toml`, docs/kinematics.md §7): the scene
//! prints what `scenes/passenger_car.toml` prints plus the bar's values; the
//! bar's roll stiffness against the finite difference of the twist along
//! the exact roll sweep; the drop-link force at 1° against the roll sweep's
//! own; the rate form against the solid-bar form (G·J/L); `loads` and
//! `sweep --metrics kinematics` print the same values. The closed forms are
//! in `src/kinematics/tests_roll.rs`.

use crate::util::{rel, run, run_json, scene_path};
use serde_json::Value;

fn arb() -> String {
    scene_path("passenger_car_arb.toml").display().to_string()
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

#[test]
fn the_bar_adds_its_values_and_changes_nothing_else() {
    let car = scene_path("passenger_car.toml").display().to_string();
    let (a, b) = (arb(), car);
    for cmd in [
        vec!["kinematics", "--json", "--points", "9"],
        vec!["loads", "--json"],
    ] {
        let with = {
            let mut args = cmd.clone();
            args.insert(1, &a);
            run_json(&args)
        };
        let without = {
            let mut args = cmd.clone();
            args.insert(1, &b);
            run_json(&args)
        };
        assert!(without.get("axle_roll").is_none());
        let mut without = without;
        // the inputs' record names the scene file: the two differ there alone
        without.as_object_mut().unwrap().remove("provenance");
        let mut stripped = with.clone();
        let obj = stripped.as_object_mut().unwrap();
        obj.remove("provenance");
        assert!(obj.remove("axle_roll").is_some(), "{cmd:?}");
        if let Some(roll) = obj.get_mut("roll").and_then(Value::as_object_mut) {
            assert!(roll.remove("bar_twist_deg").is_some());
            assert!(roll.remove("drop_link_force_n").is_some());
        }
        assert_eq!(stripped, without, "{cmd:?}");
    }
    // the table: the passenger car's lines, then the bar's block and columns
    let (o, _d) = run(&["kinematics", &a, "--points", "5"]);
    assert!(o.status.success());
    let table = String::from_utf8_lossy(&o.stdout);
    assert!(
        table.contains("Anti-roll bar and the axle in roll"),
        "{table}"
    );
    assert!(table.contains("twist°"), "{table}");
}

#[test]
fn the_bar_roll_stiffness_is_the_finite_difference_of_the_exact_twist() {
    let a = arb();
    let doc = run_json(&[
        "kinematics",
        &a,
        "--json",
        "--roll-deg",
        "-0.01:0.01",
        "--points",
        "3",
    ]);
    let r = &doc["axle_roll"];
    let twist = doc["roll"]["bar_twist_deg"].as_array().unwrap();
    let h = 0.01f64.to_radians();
    let dtwist = (f(&twist[2]) - f(&twist[0])).to_radians() / (2.0 * h);
    let k = f(&r["torsional_rate_n_m_per_deg"]).to_degrees(); // N·m/rad
    // U = ½·k·twist², K = k·(dtwist/dφ)², in N·m/deg
    let fd = (k * dtwist * dtwist).to_radians();
    assert!(
        rel(f(&r["roll_stiffness_bar_n_m_per_deg"]), fd) < 1e-6,
        "{r} {fd}"
    );
    // the twist at 1° and the left link's force, as the roll sweep gives them
    let doc = run_json(&[
        "kinematics",
        &a,
        "--json",
        "--roll-deg",
        "-1:1",
        "--points",
        "3",
    ]);
    let force = f(&doc["roll"]["drop_link_force_n"][2]);
    assert!(
        rel(f(&r["drop_link_force_at_1deg_n"]), force) < 1e-12,
        "{r} {force}"
    );
    let twist1 = f(&doc["roll"]["bar_twist_deg"][2]);
    assert!(rel(f(&r["bar_twist_at_1deg_deg"]), twist1) < 1e-12);
    // virtual work at the wheel: the link force through its motion ratio and
    // the wheel's roll lever gives the roll moment K_bar·1° (to O(φ²))
    let moment = 2.0 * force * f(&r["drop_link_motion_ratio"]) * f(&r["roll_lever_m"]);
    assert!(
        rel(moment, f(&r["roll_stiffness_bar_n_m_per_deg"])) < 1e-2,
        "{moment} {r}"
    );
    // series and sum
    let (ks, kb, kt) = (
        f(&r["roll_stiffness_springs_n_m_per_deg"]),
        f(&r["roll_stiffness_bar_n_m_per_deg"]),
        f(&r["roll_stiffness_tires_n_m_per_deg"]),
    );
    assert!(
        rel(
            f(&r["roll_stiffness_n_m_per_deg"]),
            1.0 / (1.0 / (ks + kb) + 1.0 / kt)
        ) < 1e-12
    );
    // the springs: k_w·t²/2 with the scene's 30 N/mm wheel rate and y_W = 0.780 m
    assert!(
        rel(ks, (30e3 * 2.0 * 0.78f64.powi(2)).to_radians()) < 1e-12,
        "{ks}"
    );
    // the tyres: k_t·t²/2 with the 1.560 m track
    assert!(
        rel(kt, (230e3 * 1.56f64.powi(2) / 2.0).to_radians()) < 1e-12,
        "{kt}"
    );
}

#[test]
fn the_rate_form_and_the_solid_bar_form_give_the_same_axle() {
    let a = arb();
    let solid = run_json(&["kinematics", &a, "--json", "--points", "3"]);
    // G·J/L: 79.3 GPa × π·0.022⁴/32 / 0.9 m, in N·m/deg
    let k = 79.3e9 * std::f64::consts::PI * 0.022f64.powi(4) / 32.0 / 0.9;
    let per_deg = k.to_radians();
    assert!(
        rel(
            f(&solid["axle_roll"]["torsional_rate_n_m_per_deg"]),
            per_deg
        ) < 1e-12
    );
    let rate = format!(
        "anti_roll_bar={{bar_pivot_m=[0.190, 0.420, 0.420], bar_arm_end_m=[-0.060, 0.650, 0.420], drop_link_lower_m=[-0.060, 0.660, 0.160], torsional_rate_n_m_per_deg={per_deg:e}}}"
    );
    let given = run_json(&["kinematics", &a, "--json", "--points", "3", "--set", &rate]);
    for key in [
        "roll_stiffness_n_m_per_deg",
        "drop_link_force_at_1deg_n",
        "roll_gradient_deg_per_g",
    ] {
        let (x, y) = (f(&solid["axle_roll"][key]), f(&given["axle_roll"][key]));
        assert!(rel(x, y) < 1e-12, "{key}: {x} {y}");
    }
    // a bar twice as stiff doubles the bar's roll stiffness and nothing else
    let stiff = run_json(&[
        "kinematics",
        &a,
        "--json",
        "--points",
        "3",
        "--set",
        "anti_roll_bar.active_length_m=0.45",
    ]);
    let (s, d) = (&stiff["axle_roll"], &solid["axle_roll"]);
    assert!(
        rel(
            f(&s["roll_stiffness_bar_n_m_per_deg"]),
            2.0 * f(&d["roll_stiffness_bar_n_m_per_deg"])
        ) < 1e-12
    );
    assert_eq!(
        s["roll_stiffness_springs_n_m_per_deg"],
        d["roll_stiffness_springs_n_m_per_deg"]
    );
    assert_eq!(s["drop_link_motion_ratio"], d["drop_link_motion_ratio"]);
}

#[test]
fn the_roll_gradient_balances_the_car_on_its_roll_axis() {
    let a = arb();
    let doc = run_json(&["kinematics", &a, "--json", "--points", "3"]);
    let r = &doc["axle_roll"];
    // 2K·φ = W·h₁·(1 + φ) per g (Gillespie ch. 8), both axles taken as this one
    let k = f(&r["roll_stiffness_n_m_per_deg"]).to_degrees();
    let h1 = 0.55 - f(&doc["design"]["roll_centre_height_m"]);
    assert_eq!(
        r["roll_centre_height_m"],
        doc["design"]["roll_centre_height_m"]
    );
    let w = 1500.0 * 9.81;
    let mut phi = 0.0;
    for _ in 0..100 {
        phi = w * h1 * (1.0 + phi) / (2.0 * k);
    }
    assert!(
        rel(f(&r["roll_gradient_deg_per_g"]), phi.to_degrees()) < 1e-12,
        "{r}"
    );
}

#[test]
fn sweep_metrics_kinematics_gets_the_roll_columns_with_a_bar() {
    let a = arb();
    let (o, _d) = run(&[
        "sweep",
        &a,
        "--vary",
        "anti_roll_bar.diameter_m=0.020:0.024:2",
        "--metrics",
        "kinematics",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8_lossy(&o.stdout);
    let rows: Vec<&str> = text.lines().filter(|l| !l.starts_with('#')).collect();
    let header: Vec<&str> = rows[0].split(',').collect();
    let last: Vec<&str> = rows[2].split(',').collect();
    let doc = run_json(&[
        "kinematics",
        &a,
        "--json",
        "--points",
        "3",
        "--set",
        "anti_roll_bar.diameter_m=0.024",
    ]);
    for key in [
        "roll_stiffness_n_m_per_deg",
        "roll_stiffness_bar_n_m_per_deg",
        "drop_link_force_at_1deg_n",
        "roll_gradient_deg_per_g",
        "bar_motion_ratio_rad_per_m",
        "drop_link_motion_ratio",
    ] {
        let i = header
            .iter()
            .position(|h| *h == format!("kinematics.{key}"))
            .unwrap_or_else(|| panic!("{key} not in {header:?}"));
        let v: f64 = last[i].parse().unwrap();
        assert!(
            rel(v, f(&doc["axle_roll"][key])) < 1e-12,
            "{key}: {v} vs {}",
            doc["axle_roll"][key]
        );
    }
    // without a bar the group keeps its eight columns
    let (o, _d) = run(&[
        "sweep",
        "--vary",
        "quarter_car.body_mass_kg=700:800:2",
        "--metrics",
        "kinematics",
    ]);
    let text = String::from_utf8_lossy(&o.stdout);
    let header = text.lines().find(|l| !l.starts_with('#')).unwrap();
    assert!(!header.contains("roll_stiffness"), "{header}");
}
