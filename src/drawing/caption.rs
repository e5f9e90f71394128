//! Mode captions for the viewer, the figures and the animations: mode
//! number, a name when the mode's kinetic energy (φᵢ (Mφ)ᵢ, which sums to 1
//! for a mass-normalised mode) sits mostly in one part, f in Hz, the
//! Rayleigh damping ratio ξ(ω) = a₁/(2ω) + a₂ω/2 (eq 3.37) and the thesis
//! value. A mode with ξ ≥ 1 is overdamped: it decays without oscillating,
//! so it is captioned as such and never animated as an oscillation.

use crate::scene::build::SolvedModel;
use std::f64::consts::TAU;

/// Share of the kinetic energy above which a part names the mode.
pub const NAMING_SHARE: f64 = 0.6;

/// What a caption says about one mode.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeCaption {
    /// The model's name.
    pub model: String,
    /// Mode number, from 1.
    pub number: usize,
    /// A name when the dominant coordinates make it evident.
    pub name: Option<String>,
    /// ω, rad/s.
    pub omega_rad_s: f64,
    /// Rayleigh damping ratio at ω.
    pub damping_ratio: f64,
    /// The published ω, rad/s.
    pub thesis_rad_s: Option<f64>,
}

impl ModeCaption {
    /// f = ω / 2π, Hz.
    pub fn frequency_hz(&self) -> f64 {
        self.omega_rad_s / TAU
    }

    /// ξ ≥ 1: decays without oscillating.
    pub fn overdamped(&self) -> bool {
        self.damping_ratio >= 1.0
    }

    /// `fe mode 1 — body bounce`.
    pub fn title(&self) -> String {
        let name = self
            .name
            .as_deref()
            .map(|n| format!(" — {n}"))
            .unwrap_or_default();
        format!("{} mode {}{name}", self.model, self.number)
    }

    /// `f = 1.437 Hz, ξ = 0.188 (thesis ω 9.032 rad/s)` or the overdamped note.
    pub fn detail(&self) -> String {
        let thesis = self
            .thesis_rad_s
            .map(|w| format!(", thesis ω = {w:.3} rad/s"))
            .unwrap_or_default();
        if self.overdamped() {
            format!(
                "overdamped, ξ = {:.3} ≥ 1: decays without oscillating; f = {:.1} Hz{thesis}",
                self.damping_ratio,
                self.frequency_hz()
            )
        } else {
            format!(
                "f = {:.4} Hz (ω = {:.3} rad/s), ξ = {:.4}{thesis}",
                self.frequency_hz(),
                self.omega_rad_s,
                self.damping_ratio
            )
        }
    }

    /// Title and detail on one line.
    pub fn line(&self) -> String {
        format!("{}: {}", self.title(), self.detail())
    }
}

/// Which part a coordinate label belongs to, and whether it moves along x.
fn group(label: &str) -> (&'static str, bool) {
    let axial_dof = label.ends_with(".u");
    if label.starts_with("body") {
        ("body", axial_dof)
    } else if label.starts_with("wheel") {
        ("wheel", axial_dof)
    } else if label.starts_with("upper") {
        ("upper", axial_dof)
    } else {
        ("lower", axial_dof)
    }
}

/// The name of mode `i` of `m` from its kinetic-energy distribution, if one
/// part (body, wheel, a link's bending or its stretching) holds more than
/// [`NAMING_SHARE`] of it. Links are taken as lying in the lateral direction
/// (true of the thesis geometry), so `u` is their axial freedom.
pub fn mode_name(m: &SolvedModel, i: usize) -> Option<String> {
    let phi = m.modes.shape(i);
    let mphi = &m.model.mass * &phi;
    let total: f64 = phi.dot(&mphi);
    if total <= 0.0 {
        return None;
    }
    let mut shares: std::collections::BTreeMap<String, f64> = Default::default();
    for (k, label) in m.model.dof_labels.iter().enumerate() {
        let (g, axial) = group(label);
        let key = match g {
            "body" => "body bounce".to_string(),
            "wheel" => "wheel hop".to_string(),
            link if axial => format!("{link}-link stretching"),
            link => format!("{link}-link bending"),
        };
        *shares.entry(key).or_default() += phi[k] * mphi[k] / total;
    }
    shares
        .into_iter()
        .filter(|(_, s)| *s > NAMING_SHARE)
        .map(|(n, _)| n)
        .next()
}

/// The captions of the first `count` modes of `m`; `published` are the
/// thesis ω, rad/s.
pub fn mode_captions(
    m: &SolvedModel,
    published: Option<&Vec<f64>>,
    count: usize,
) -> Vec<ModeCaption> {
    let n = count.min(m.modes.omega_rad_s.len());
    (0..n)
        .map(|i| {
            let w = m.modes.omega_rad_s[i];
            ModeCaption {
                model: m.model.name.clone(),
                number: i + 1,
                name: mode_name(m, i),
                omega_rad_s: w,
                damping_ratio: m.model.damping.ratio_at(w),
                thesis_rad_s: published.and_then(|p| p.get(i).copied()),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model_id::ModelId;
    use crate::scene::build::{find, solve_scene};
    use crate::scene::load_embedded_thesis;

    fn thesis() -> (Vec<SolvedModel>, crate::scene::WishboneScene) {
        let scene = load_embedded_thesis(&[]).unwrap();
        let crate::scene::SceneKind::DoubleWishbone(s) = &scene.kind else {
            panic!("wishbone scene")
        };
        (solve_scene(&scene).unwrap(), (**s).clone())
    }

    #[test]
    fn the_thesis_modes_are_named_by_where_their_energy_is() {
        let (models, s) = thesis();
        for m in &models {
            let c = mode_captions(m, None, s.view.modes_per_model);
            assert_eq!(
                c[0].name.as_deref(),
                Some("body bounce"),
                "{}",
                m.model.name
            );
            assert_eq!(c[1].name.as_deref(), Some("wheel hop"), "{}", m.model.name);
            // Kinetic-energy shares of a mass-normalised mode sum to 1.
            let phi = m.modes.shape(0);
            assert!((phi.dot(&(&m.model.mass * &phi)) - 1.0).abs() < 1e-9);
        }
        let fe = mode_captions(find(&models, ModelId::Fe).unwrap(), None, 4);
        assert!(
            fe[2].name.as_deref().is_some_and(|n| n.contains("-link")),
            "{:?}",
            fe[2]
        );
    }

    #[test]
    fn damping_ratio_is_eq_3_37_and_overdamped_modes_say_so() {
        let (models, s) = thesis();
        for m in &models {
            let published = s.reference.natural_frequencies_rad_s.get(&m.model.name);
            for c in mode_captions(m, published, 4) {
                let (a1, a2, w) = (
                    m.model.damping.a1_per_s,
                    m.model.damping.a2_s,
                    c.omega_rad_s,
                );
                assert!((c.damping_ratio - (a1 / (2.0 * w) + a2 * w / 2.0)).abs() < 1e-12);
                assert_eq!(c.overdamped(), c.damping_ratio >= 1.0);
                assert_eq!(
                    c.detail().starts_with("overdamped"),
                    c.overdamped(),
                    "{}",
                    c.line()
                );
                assert_eq!(
                    c.thesis_rad_s,
                    published.and_then(|p| p.get(c.number - 1).copied())
                );
            }
        }
        // The FE axial/bending link modes are far past critical damping; the
        // two quarter-car modes are not (thesis §4.2: ξ ≈ 0.2).
        let fe = mode_captions(find(&models, ModelId::Fe).unwrap(), None, 4);
        assert!(!fe[0].overdamped() && !fe[1].overdamped() && fe[2].overdamped());
    }
}
