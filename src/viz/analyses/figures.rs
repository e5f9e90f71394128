//! The static figures of `wishbone figures` ([`crate::figures`]) shown in
//! the viewer as images beside the interactive plots: log–log axes, units
//! and legends outside the data, visible whatever timeline is active.

use crate::analysis::suite::SceneAnalyses;
use crate::figures::output::png;
use crate::figures::{Inputs, content, names};
use crate::scene::WishboneScene;
use crate::scene::build::SolvedModel;
use crate::viz::paths::analysis::figure;
use rerun::{RecordingStream, RecordingStreamResult};

/// The figures shown, in order.
pub const SHOWN: [&str; 5] = ["bode", "speed_map", "load_sweep", "rayleigh", "comfort"];

/// Picture size of a shown figure, px.
pub const SIZE: (u32, u32) = (1200, 675);

/// Logs each of [`SHOWN`] (that the scene has) as a static PNG image.
pub fn log_figures(
    rec: &RecordingStream,
    s: &WishboneScene,
    models: &[SolvedModel],
    a: &SceneAnalyses,
) -> RecordingStreamResult<()> {
    let inputs = Inputs {
        scene: s,
        models,
        analyses: a,
        bump_travel_m: None,
    };
    let available = names(&inputs);
    for name in SHOWN {
        // A figure the scene cannot draw (no sine road: no speed map; no
        // Rayleigh damping: no ξ(ω) curve) is left out.
        if !available.iter().any(|n| n == name) {
            continue;
        }
        let Ok(c) = content(name, &inputs) else {
            continue;
        };
        let Ok(bytes) = png(&c, &inputs, SIZE) else {
            continue;
        };
        rec.log_static(
            figure(name),
            &rerun::EncodedImage::from_file_contents(bytes).with_media_type(rerun::MediaType::PNG),
        )?;
    }
    Ok(())
}
