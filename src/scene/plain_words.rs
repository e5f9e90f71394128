//! Plain-word advice for a model that cannot be solved: which
//! link is past buckling, by how much, with 4 significant figures, and
//! which key to change.

use super::sanity::sig4;
use super::{LinkLoadSource, WishboneScene};
use crate::fe::wishbone::LinkForces;

/// What to do about `model` buckling under `forces` (tension positive);
/// `load_factor` λ_cr scales `forces` to where the links buckle
/// ([`crate::modal::buckling_load_factor`]): the critical value of the link
/// is λ_cr times its force, the other link's force scaled alike.
pub fn buckling_advice(
    model: &str,
    s: &WishboneScene,
    forces: LinkForces,
    load_factor: Option<f64>,
) -> String {
    let (link, key, f) = if forces.lower_n <= forces.upper_n {
        ("lower", "lower_n", forces.lower_n)
    } else {
        ("upper", "upper_n", forces.upper_n)
    };
    let mut load = if f < 0.0 {
        format!("compression of {} kN", sig4(-f / 1e3))
    } else {
        format!("tension of {} kN", sig4(f / 1e3))
    };
    if let Some(l) = load_factor {
        load.push_str(&format!(
            " (it buckles at {} kN, tension positive, with the other link's force scaled alike: this load is {}× that)",
            sig4(l * f / 1e3),
            sig4(1.0 / l)
        ));
    }
    match s.link_loads {
        LinkLoadSource::Explicit(_) => format!(
            "{model}: the {link} link's {load} is past buckling for this car; lower `link_loads.{key}` or set `link_loads.source = \"vehicle\"`"
        ),
        LinkLoadSource::Vehicle { speed_kmh } => format!(
            "{model}: the {link} link's {load} from the load cases at {} km/h is past buckling for this car; lower `link_loads.speed_kmh` or stiffen `links.section`",
            sig4(speed_kmh)
        ),
    }
}

/// serde's type messages in the words of the scene file: `invalid type:
/// string "abc", expected f64` becomes "expected a number in SI units (e.g.
/// -20000), got the string \"abc\"". Other messages pass unchanged.
pub fn type_problem(problem: &str) -> String {
    let Some(rest) = problem.strip_prefix("invalid type: ") else {
        return problem.to_string();
    };
    let Some((got, expected)) = rest.rsplit_once(", expected ") else {
        return problem.to_string();
    };
    let (wanted, quotes) = match expected.trim() {
        "f64" | "f32" => (
            "a number in SI units (e.g. -20000 or 1.5e5)",
            " (a number needs no quotes)",
        ),
        "u64" | "u32" | "usize" | "u16" | "u8" => (
            "a whole number of 0 or more (e.g. 8)",
            " (a number needs no quotes)",
        ),
        "i64" | "i32" | "isize" => ("a whole number (e.g. -3)", " (a number needs no quotes)"),
        "a boolean" => ("true or false", " (without quotes)"),
        "a string" => ("text in quotes (e.g. \"rk45\")", ""),
        "a sequence" => ("a list in brackets (e.g. [80, 120])", ""),
        _ => return problem.to_string(),
    };
    let got = match got.split_once(' ') {
        // a number too large for TOML's integers arrives as text
        Some(("string", s)) if s.trim_matches('"').parse::<f64>().is_ok() => {
            format!("{s}, a number out of range")
        }
        Some(("string", s)) => format!("the text {s}{quotes}"),
        Some(("floating", s)) => format!("the number {}", s.trim_start_matches("point ")),
        Some(("integer", s)) => format!("the number {s}"),
        _ => got.to_string(),
    };
    format!("expected {wanted}, got {got}")
}

#[cfg(test)]
mod tests {
    use super::type_problem;

    #[test]
    fn serde_types_read_as_scene_words() {
        assert_eq!(
            type_problem("invalid type: string \"-20 kN\", expected f64"),
            "expected a number in SI units (e.g. -20000 or 1.5e5), got the text \"-20 kN\" (a number needs no quotes)"
        );
        assert_eq!(
            type_problem("invalid type: floating point `2.5`, expected usize"),
            "expected a whole number of 0 or more (e.g. 8), got the number `2.5`"
        );
        assert_eq!(
            type_problem("missing field `x`"),
            "missing field `x`",
            "other messages unchanged"
        );
    }
}
