//! The buckling mode of the `fe_loaded` load case, animated like the other
//! modes ([`crate::viz::modes::animate_shape`]: the arms bend through the
//! element shape functions) under `/modes/<model>/buckling` on the timeline
//! `buckling_<model>`.

use crate::analysis::suite::BucklingShape;
use crate::scene::WishboneScene;
use crate::scene::build::SolvedModel;
use crate::viz::modes::{Animation, animate_shape};
use crate::viz::paths;
use rerun::{RecordingStream, RecordingStreamResult};

/// The label drawn over the buckling mode.
pub fn buckling_label(b: &BucklingShape, m: &SolvedModel, magnification: f64) -> String {
    let forces = m
        .link_forces
        .map(|f| {
            format!(
                " (link forces {:+.0} N / {:+.0} N at λ = 1)",
                f.upper_n, f.lower_n
            )
        })
        .unwrap_or_default();
    format!(
        "{} buckling mode: λ_cr = {:.3}{forces}, drawn ×{magnification}",
        b.case, b.load_factor
    )
}

/// Logs the buckling mode `b` on its model among `models`, if present.
pub fn log_buckling(
    rec: &RecordingStream,
    s: &WishboneScene,
    models: &[SolvedModel],
    b: &BucklingShape,
) -> RecordingStreamResult<()> {
    let Some(m) = models.iter().find(|m| m.model.name == b.model) else {
        return Ok(());
    };
    let (root, timeline) = (
        paths::buckling(&b.model),
        paths::buckling_timeline(&b.model),
    );
    let label = buckling_label(b, m, s.view.magnification);
    animate_shape(
        rec,
        m,
        &crate::drawing::exact_rig(s),
        &s.view,
        Animation {
            root: &root,
            timeline: &timeline,
            label: &label,
        },
        &b.shape,
    )
}
