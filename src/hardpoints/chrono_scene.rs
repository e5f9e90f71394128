//! The scene `wishbone import chrono` writes (docs/hardpoints.md): the
//! imported scene of [`super::scene_writer`] (the starter with the file's
//! hardpoints) amended with what a Chrono `DoubleWishbone` file also holds —
//! a `[multibody]` table with the arms' and the unsprung body's masses,
//! centres of mass and vehicle-frame inertias ([`super::chrono`]) and the
//! spring's free length and curve, the quarter car's unsprung mass and coil
//! rate at the design pose, the shock as the `[damping]` damper — and the
//! starter's `[stops]` left out (Chrono's bistops are on the spring's
//! length, not imported). Every changed line says where its number came from.

use super::chrono::{ChronoPart, ChronoShock, ChronoSpring, ChronoSuspension};
use super::fmt_trim;

/// What the amendment needs beyond the file.
#[derive(Debug, Clone)]
pub struct Amend<'a> {
    /// The file as read.
    pub suspension: &'a ChronoSuspension,
    /// The arms' and the unsprung body's parts in the scene's frame
    /// (centres converted with the hardpoints).
    pub lower_arm: ChronoPart,
    /// Upper arm.
    pub upper_arm: ChronoPart,
    /// Upright + spindle (+ wheel).
    pub unsprung: ChronoPart,
    /// What the unsprung body is made of, for its comment.
    pub unsprung_what: String,
    /// The sprung body's mass on this corner, kg, and where it came from.
    pub body_mass_kg: (f64, String),
    /// The coil rate at the design pose, N/m, for the rigid and FE models.
    pub design_rate_n_per_m: f64,
}

fn num(v: f64) -> String {
    let s = fmt_trim(v, 10);
    if s.contains('.') || s.contains('e') {
        s
    } else {
        format!("{s}.0")
    }
}

fn list(v: &[f64]) -> String {
    format!(
        "[{}]",
        v.iter().map(|x| num(*x)).collect::<Vec<_>>().join(", ")
    )
}

fn part_table(p: &ChronoPart) -> String {
    format!(
        "{{ mass_kg = {}, com_m = {}, inertia_kg_m2 = {} }}",
        num(p.mass_kg),
        list(&p.com_m),
        list(&p.scene_inertia())
    )
}

fn commented(key_value: String, comment: &str) -> String {
    format!("{key_value:<32} # {comment}\n")
}

/// The scene text `scene` with the Chrono file's masses, spring and shock.
pub fn amend(scene: &str, a: &Amend) -> String {
    let s = a.suspension;
    let mut out = String::new();
    let mut section = String::new();
    for l in scene.lines() {
        let t = l.trim_start();
        if t.starts_with('[') {
            section = t
                .split(']')
                .next()
                .unwrap_or("")
                .trim_start_matches('[')
                .to_string();
            if section == "stops" {
                out.push_str("# [stops] left out: the starter's are not this car's, and Chrono's\n# bistops act on the spring's length (see the header).\n\n");
                continue;
            }
        }
        if section == "stops" {
            continue;
        }
        let key = t.split('=').next().unwrap_or("").trim();
        match (section.as_str(), key) {
            ("quarter_car", "body_mass_kg") => out.push_str(&commented(
                format!("body_mass_kg = {}", num(a.body_mass_kg.0)),
                &format!("sprung mass on this corner, kg: {}", a.body_mass_kg.1),
            )),
            ("quarter_car", "wheel_mass_kg") => out.push_str(&commented(
                format!("wheel_mass_kg = {}", num(a.unsprung.mass_kg)),
                &format!("unsprung mass, kg: {} (the rigid and FE models; the arms are [multibody]'s)", a.unsprung_what),
            )),
            ("quarter_car", "wheel_rate_n_per_m") => out.push_str(&commented(
                format!("spring_rate_n_per_m = {}", num(a.design_rate_n_per_m)),
                "coil rate, N/m: Chrono's spring at the design pose (its slope there), for the rigid and FE models",
            )),
            ("damping", "ratio") => match &s.shock {
                ChronoShock::Linear(c) => out.push_str(&commented(
                    format!("coefficient_n_s_per_m = {}", num(*c)),
                    "the Chrono shock's Damping Coefficient, N·s/m",
                )),
                ChronoShock::Table { bump, rebound } => {
                    out.push_str("# the Chrono shock's Damping Curve Data, compression and extension:\n");
                    out.push_str(&format!(
                        "bump = {{ velocity_m_s = {}, force_n = {} }}\n",
                        list(&bump.0),
                        list(&bump.1)
                    ));
                    out.push_str(&format!(
                        "rebound = {{ velocity_m_s = {}, force_n = {} }}\n",
                        list(&rebound.0),
                        list(&rebound.1)
                    ));
                }
            },
            _ => {
                out.push_str(l);
                out.push('\n');
            }
        }
    }
    out.push_str(&multibody_table(a));
    out
}

fn multibody_table(a: &Amend) -> String {
    let s = a.suspension;
    let frame = if s.vehicle_frame_inertia {
        "the file's vehicle-frame inertias (\"Vehicle-Frame Inertia\": true)"
    } else {
        "each arm's inertia turned from its own frame (x front − back pivot, z normal to its three points, as ChDoubleWishbone builds it) into the vehicle frame"
    };
    let mut t = String::from(
        "\n[multibody]                      # the corner as a multibody system: the model `multibody` (docs/multibody.md)\n",
    );
    t.push_str(&format!(
        "# From the Chrono file: masses, centres of mass (converted with the hardpoints), and\n# {frame}; products of inertia as ∫xy dm (Chrono's are −∫xy dm).\n"
    ));
    for w in &s.warnings {
        t.push_str(&format!("# WARNING: {w}\n"));
    }
    for n in &s.notes {
        t.push_str(&format!("# - {n}\n"));
    }
    t.push_str(&commented(
        format!("body_mass_kg = {}", num(a.body_mass_kg.0)),
        &format!("kg: {}", a.body_mass_kg.1),
    ));
    t.push_str(&format!(
        "lower_arm = {}   # Lower Control Arm\n",
        part_table(&a.lower_arm)
    ));
    t.push_str(&format!(
        "upper_arm = {}   # Upper Control Arm\n",
        part_table(&a.upper_arm)
    ));
    t.push_str(&format!(
        "upright = {}   # {}\n",
        part_table(&a.unsprung),
        a.unsprung_what
    ));
    match &s.spring {
        ChronoSpring::Linear {
            rate_n_per_m,
            preload_n,
        } if *preload_n == 0.0 => {
            t.push_str(&format!(
                "spring = {{ free_length_m = {} }}   # Chrono's Free Length; the rate {} N/m is quarter_car.spring_rate_n_per_m\n",
                num(s.free_length_m),
                num(*rate_n_per_m)
            ));
        }
        ChronoSpring::Linear {
            rate_n_per_m,
            preload_n,
        } => {
            t.push_str(&format!(
                "spring = {{ free_length_m = {}, deflection_m = [0.0, 0.1], force_n = [{}, {}] }}   # Chrono's Free Length, Spring Coefficient {} N/m and Preload {} N\n",
                num(s.free_length_m),
                num(*preload_n),
                num(preload_n + rate_n_per_m * 0.1),
                num(*rate_n_per_m),
                num(*preload_n)
            ));
        }
        ChronoSpring::Table {
            deflection_m,
            force_n,
        } => {
            t.push_str(&format!(
                "# Chrono's Spring Curve Data [x = L − L₀, f] as deflection δ = −x (compression +) and force P − f(x) (pushing apart):\nspring = {{ free_length_m = {}, deflection_m = {}, force_n = {} }}\n",
                num(s.free_length_m),
                list(deflection_m),
                list(force_n)
            ));
        }
    }
    t
}
