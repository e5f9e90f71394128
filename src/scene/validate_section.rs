//! Unit slips in a wishbone's link section: an area, a second moment or a
//! radius of gyration that no suspension link can have, most often a value
//! in cm² / cm⁴ / mm² / mm⁴ typed as m² / m⁴. Checked before any other key
//! of the scene, so that with several problems the slip is reported first
//! (it explains the others: `I = 12, A = 600` makes arms of 1 900 t).
//!
//! The bounds hold any solid or tubular steel or aluminium link of a road
//! or race vehicle with room to spare: area 1 mm²–100 cm², second moment
//! 1 mm⁴–10⁴ cm⁴, radius of gyration √(I/A) 2–100 mm (a 2 mm radius of
//! gyration is an 8 mm solid rod; 100 mm a tube of about 280 mm diameter).

use super::error::{Checker, SceneError};
use super::raw::RawSection;
use super::sanity::sig4;

/// Area bounds, m² (1 mm² and 100 cm²).
pub const AREA_M2: (f64, f64) = (1e-6, 1e-2);
/// Second-moment bounds, m⁴ (1 mm⁴ and 10⁴ cm⁴).
pub const SECOND_MOMENT_M4: (f64, f64) = (1e-12, 1e-4);
/// Radius-of-gyration bounds √(I/A), m (2 mm and 100 mm).
pub const RADIUS_OF_GYRATION_M: (f64, f64) = (2e-3, 0.1);

/// Refuses a link section `s` at `key` that no link can have, naming the
/// value in the units a slip most likely came from.
pub fn link_section(c: &Checker, key: &str, s: &RawSection) -> Result<(), SceneError> {
    let (a, i) = (s.area_m2, s.second_moment_m4);
    if !(a.is_finite() && i.is_finite() && a > 0.0 && i > 0.0) {
        return Ok(()); // the ordinary checks name these
    }
    if !(AREA_M2.0..=AREA_M2.1).contains(&a) {
        return Err(c.error(
            &format!("{key}.area_m2"),
            format!(
                "{} m² = {} cm² is outside what a link can have (1 mm² to 100 cm², i.e. 1e-6 to 1e-2 m²): A in {}? The scene wants m² (6 cm² is 6.0e-4)",
                sig4(a),
                sig4(a * 1e4),
                if a > AREA_M2.1 { "mm² or cm²" } else { "a smaller unit than m² by mistake, or m² meant as cm²" }
            ),
        ));
    }
    if !(SECOND_MOMENT_M4.0..=SECOND_MOMENT_M4.1).contains(&i) {
        return Err(c.error(
            &format!("{key}.second_moment_m4"),
            format!(
                "{} m⁴ = {} cm⁴ is outside what a link can have (1 mm⁴ to 10⁴ cm⁴, i.e. 1e-12 to 1e-4 m⁴): I in {}? The scene wants m⁴ (12 cm⁴ is 1.2e-7)",
                sig4(i),
                sig4(i * 1e8),
                if i > SECOND_MOMENT_M4.1 { "cm⁴ or mm⁴" } else { "a smaller unit than m⁴" }
            ),
        ));
    }
    let r = (i / a).sqrt();
    if !(RADIUS_OF_GYRATION_M.0..=RADIUS_OF_GYRATION_M.1).contains(&r) {
        return Err(c.error(
            &format!("{key}.second_moment_m4, {key}.area_m2"),
            format!(
                "together they give a radius of gyration √(I/A) of {} mm, outside the 2–100 mm of any link: I in cm⁴? A in mm²? (I = {} m⁴, A = {} m²)",
                sig4(r * 1e3),
                sig4(i),
                sig4(a)
            ),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn section(area_m2: f64, second_moment_m4: f64) -> RawSection {
        RawSection {
            youngs_modulus_pa: 2.1e11,
            density_kg_m3: 7830.0,
            area_m2,
            second_moment_m4,
        }
    }

    fn check(a: f64, i: f64) -> Result<(), SceneError> {
        link_section(
            &Checker { file: "f".into() },
            "links.section",
            &section(a, i),
        )
    }

    #[test]
    fn the_thesis_section_and_real_tubes_pass() {
        // thesis Table 4.1: A = 6 cm², I = 12 cm⁴ (r = 14 mm)
        check(6e-4, 1.2e-7).unwrap();
        // solid round rods of 8 mm and 40 mm: A = πd²/4, I = πd⁴/64, r = d/4
        for d in [0.008_f64, 0.04] {
            let pi = std::f64::consts::PI;
            check(pi * d * d / 4.0, pi * d.powi(4) / 64.0).unwrap();
        }
    }

    #[test]
    fn area_and_second_moment_in_the_wrong_units_are_named() {
        // I in cm⁴ and A in mm² typed as SI
        let e = check(600.0, 12.0).unwrap_err();
        assert_eq!(e.key, "links.section.area_m2");
        assert!(e.problem.contains("mm² or cm²"), "{}", e.problem);
        let e = check(6e-4, 12.0).unwrap_err();
        assert_eq!(e.key, "links.section.second_moment_m4");
        assert!(e.problem.contains("cm⁴ or mm⁴"), "{}", e.problem);
        // each value plausible alone, the pair not: I in cm⁴ scaled as mm⁴
        let e = check(6e-4, 1.2e-11).unwrap_err();
        assert!(e.problem.contains("radius of gyration"), "{}", e.problem);
        // √(1.2e-11 / 6e-4) = 0.1414 mm
        assert!(e.problem.contains("0.1414 mm"), "{}", e.problem);
    }
}
