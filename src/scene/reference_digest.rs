//! Which car a `[reference]` block belongs to: published natural
//! frequencies are shown only beside the car they were published for. The
//! block may carry `inputs_digest`, a 64-bit FNV-1a hash of every number the
//! frequencies depend on (quarter car, link section, elements per arm, arm
//! hardpoints, the `fe_loaded` link forces); when the scene's numbers hash
//! differently — a `--set` or an edit changed the car — the published values
//! are withheld and a warning says so and gives the new digest.

use super::WishboneScene;
use super::build::loaded_link_forces;

/// The digest of the numbers the natural frequencies of `s` depend on.
pub fn inputs_digest(s: &WishboneScene) -> String {
    let q = &s.quarter_car;
    let x = &s.section;
    let h = &s.hardpoints;
    let f = loaded_link_forces(s);
    let mut numbers = vec![
        q.body_mass_kg,
        q.wheel_mass_kg,
        q.spring_rate_n_per_m,
        q.tire_rate_n_per_m,
        q.spring_seat_fraction,
        q.spring_motion_ratio,
        x.youngs_modulus_pa,
        x.area_m2,
        x.second_moment_m4,
        x.density_kg_m3,
        s.elements_per_arm as f64,
        f.upper_n,
        f.lower_n,
    ];
    for p in [
        h.upper_inner_m,
        h.upper_outer_m,
        h.lower_inner_m,
        h.lower_outer_m,
    ] {
        numbers.extend(p);
    }
    let text: String = numbers.iter().map(|v| format!("{v:e};")).collect();
    // FNV-1a, 64 bit
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        hash ^= b as u64;
        hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("{hash:016x}")
}

/// Withholds the published frequencies of `s` when its `inputs_digest`
/// names another car.
pub fn check(s: &mut WishboneScene) {
    let Some(declared) = s.reference.inputs_digest.clone() else {
        return;
    };
    let actual = inputs_digest(s);
    if declared != actual && !s.reference.natural_frequencies_rad_s.is_empty() {
        s.reference.natural_frequencies_rad_s.clear();
        s.reference.withheld = Some(format!(
            "reference: the published values{} are for another car (inputs_digest {declared}; this scene's is {actual}): not shown",
            s.reference
                .source
                .as_ref()
                .map(|x| format!(" of {x}"))
                .unwrap_or_default()
        ));
    }
}

#[cfg(test)]
mod tests {
    use crate::scene::{SceneKind, load_embedded_thesis};

    fn reference_of(set: &[String]) -> crate::scene::Reference {
        let scene = load_embedded_thesis(set).unwrap();
        match scene.kind {
            SceneKind::DoubleWishbone(s) => s.reference,
            SceneKind::Frame(_) => unreachable!(),
        }
    }

    #[test]
    fn the_thesis_shows_its_published_values_and_another_car_does_not() {
        let r = reference_of(&[]);
        assert_eq!(r.natural_frequencies_rad_s["rigid"], [9.101, 80.190]);
        assert!(r.withheld.is_none());
        let r = reference_of(&["quarter_car.body_mass_kg=380".into()]);
        assert!(r.natural_frequencies_rad_s.is_empty());
        assert!(r.withheld.unwrap().contains("are for another car"));
        // the viewer settings are not the car
        let r = reference_of(&["view.magnification=5".into()]);
        assert!(r.withheld.is_none());
    }
}
