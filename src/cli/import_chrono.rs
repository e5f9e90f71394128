//! `wishbone import chrono FILE.json`: the Chrono-specific steps of
//! [`super::import`] (docs/hardpoints.md): the file read
//! ([`crate::hardpoints::chrono`]), its parts' centres of mass carried
//! through the same conversion as the hardpoints, and the written scene
//! amended with the `[multibody]` table, unsprung mass, coil rate and shock
//! ([`crate::hardpoints::chrono_scene`]); the sprung mass, when not given,
//! the one that holds the design pose in static equilibrium
//! ([`crate::multibody::statics::body_mass_for_design`]).

use crate::hardpoints::chrono::{COM_STEMS, ChronoPart, ChronoSpring, ChronoSuspension, combine};
use crate::hardpoints::chrono_scene::{Amend, amend};
use crate::hardpoints::{ImportError, Imported};
use crate::multibody::SpringLaw;
use nalgebra::Matrix3;

/// The Chrono-only options.
#[derive(Debug, Clone, Copy)]
pub struct ChronoOptions {
    /// The sprung mass on this corner, kg (`--body-mass-kg`).
    pub body_mass_kg: Option<f64>,
    /// Wheel and tyre, kg (`--wheel-mass-kg`), at the wheel centre.
    pub wheel_mass_kg: Option<f64>,
}

/// Takes the parts' centres of mass out of `imported` (they travelled
/// with the hardpoints), in the order of [`COM_STEMS`].
pub fn take_centres(imported: &mut Imported) -> [[f64; 3]; 3] {
    COM_STEMS.map(|stem| {
        imported.origin.remove(stem);
        imported
            .points
            .remove(stem)
            .expect("the reader adds every centre of mass")
    })
}

/// A part moved to `com` (the scene's frame), mirrored in y where the
/// conversion mirrored the corner (the products with y flip).
fn placed(p: &ChronoPart, com: [f64; 3], mirrored: bool) -> ChronoPart {
    let mut tensor = p.tensor;
    if mirrored {
        let s = Matrix3::from_diagonal(&nalgebra::Vector3::new(1.0, -1.0, 1.0));
        tensor = s * tensor * s;
    }
    ChronoPart {
        mass_kg: p.mass_kg,
        com_m: com,
        tensor,
    }
}

/// The scene text `written` (from the scene writer) amended with the
/// file's masses, spring and shock; `reload` parses a scene text as every
/// command would, for the design-pose sprung mass.
pub fn finish(
    written: &str,
    file: &str,
    sus: &ChronoSuspension,
    imported: &Imported,
    centres: [[f64; 3]; 3],
    options: ChronoOptions,
    reload: impl Fn(&str) -> anyhow::Result<crate::scene::Scene>,
) -> anyhow::Result<String> {
    let error = |field: &str, problem: String| ImportError::new(file, None, field, problem);
    let source_y = sus.table.points["wheel_center"].0.xyz[1];
    let wc = imported.points["wheel_center"];
    let mirrored = source_y.signum() != wc[1].signum();
    let lower_arm = placed(&sus.lower_arm, centres[0], mirrored);
    let upper_arm = placed(&sus.upper_arm, centres[1], mirrored);
    // the spindle's centre is the wheel centre
    let mut pieces = vec![
        placed(&sus.upright, centres[2], mirrored),
        placed(&sus.spindle, wc, mirrored),
    ];
    let mut what = format!(
        "Upright {} kg + Spindle {} kg (its spin moment left out: it turns on its bearing)",
        sus.upright.mass_kg, sus.spindle.mass_kg
    );
    if let Some(m) = options.wheel_mass_kg {
        let r = imported.tire_radius_m.unwrap_or(0.0);
        let a = nalgebra::Vector3::from(sus.spin_axis);
        // a disc of the tyre radius, transverse moments ¼ m r²
        let tensor = (Matrix3::identity() - a * a.transpose()) * (0.25 * m * r * r);
        pieces.push(ChronoPart {
            mass_kg: m,
            com_m: wc,
            tensor,
        });
        what.push_str(&format!(
            " + wheel and tyre {m} kg (--wheel-mass-kg, a disc of the tyre radius)"
        ));
    } else {
        what.push_str("; no wheel and tyre (Chrono keeps them in other files: --wheel-mass-kg)");
    }
    let unsprung = combine(&pieces);
    // the coil rate at the design pose
    let p = |s: &str| nalgebra::Vector3::from(imported.points[s]);
    let design_length = (p("spring_upper") - p("spring_lower")).norm();
    let delta = sus.free_length_m - design_length;
    let design_rate_n_per_m = match &sus.spring {
        ChronoSpring::Linear { rate_n_per_m, .. } => *rate_n_per_m,
        ChronoSpring::Table {
            deflection_m,
            force_n,
        } => SpringLaw::Table {
            deflection_m: deflection_m.clone(),
            force_n: force_n.clone(),
        }
        .rate_n_per_m(delta),
    };
    let amended = |body: (f64, String)| {
        amend(
            written,
            &Amend {
                suspension: sus,
                lower_arm,
                upper_arm,
                unsprung,
                unsprung_what: what.clone(),
                body_mass_kg: body,
                design_rate_n_per_m,
            },
        )
    };
    if let Some(m) = options.body_mass_kg {
        return Ok(amended((m, "given (--body-mass-kg)".into())));
    }
    // the mass the spring holds at the design pose
    let trial = amended((100.0, String::new()));
    let scene = reload(&trial)?;
    let crate::scene::SceneKind::DoubleWishbone(s) = &scene.kind else {
        unreachable!("the starter is a double wishbone scene")
    };
    let params = s
        .multibody
        .as_ref()
        .expect("the amended scene has [multibody]");
    let model = crate::multibody::Multibody::new(params).map_err(|e| {
        error(
            "[multibody]",
            format!("the imported corner is not valid: {e}"),
        )
    })?;
    let m = crate::multibody::statics::body_mass_for_design(&model).ok_or_else(|| {
        error(
            "Spring",
            format!(
                "at the design pose the spring ({:.1} mm from its free length) carries no sprung mass: give --body-mass-kg",
                delta * 1e3
            ),
        )
    })?;
    Ok(amended((
        m,
        format!(
            "the mass that holds the design pose in static equilibrium on Chrono's spring ({:.1} mm compressed there); the file has none: --body-mass-kg sets it",
            delta * 1e3
        ),
    )))
}
