//! Plain-word advice for a model that cannot be solved: which
//! link is past buckling, by how much, with 4 significant figures, and
//! which key to change.

use super::sanity::sig4;
use super::{LinkLoadSource, WishboneScene};
use crate::fe::wishbone::LinkForces;

/// What to do about `model` buckling under `forces` (tension positive).
pub fn buckling_advice(model: &str, s: &WishboneScene, forces: LinkForces) -> String {
    let (link, key, f) = if forces.lower_n <= forces.upper_n {
        ("lower", "lower_n", forces.lower_n)
    } else {
        ("upper", "upper_n", forces.upper_n)
    };
    let load = if f < 0.0 {
        format!("compression of {} kN", sig4(-f / 1e3))
    } else {
        format!("tension of {} kN", sig4(f / 1e3))
    };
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
