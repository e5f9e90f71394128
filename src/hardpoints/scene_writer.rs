//! The scene `wishbone import` writes: the passenger-car starter scene
//! (`scenes/starter/passenger_car.toml`, the one `wishbone init` writes, every
//! key commented with its unit and range) with its `[hardpoints]` replaced by
//! the imported points and `vehicle.track_m` set to twice the contact patch's
//! y, a header that says what came from the file, what from the starter and
//! what the conversion assumed, and each point's source line. Points the
//! file lacks and `--fill-missing` filled are marked `# SUGGESTED`. The keys
//! are those of scenes/README.md.

use super::{Imported, Missing, POINT_KEYS, fmt_trim};
use crate::kinematics::corner::{Point, axis_point_at_x, contact_patch};

/// Where the points came from, for the header.
#[derive(Debug, Clone)]
pub struct Provenance {
    /// The command as typed, e.g. `wishbone import adams front.sub`.
    pub command: String,
    /// What the file is and how it was read, e.g.
    /// `an Adams/Car subsystem; frame x-rearward,y-right,z-up; lengths in mm`.
    pub description: String,
}

/// The tyre of the starter scene, for a file that gives none.
const STARTER_TIRE_RADIUS_M: f64 = 0.316;
const STARTER_TIRE_WIDTH_M: f64 = 0.205;

fn vec3(v: [f64; 3]) -> String {
    format!(
        "[{}, {}, {}]",
        fmt_trim(v[0], 10),
        fmt_trim(v[1], 10),
        fmt_trim(v[2], 10)
    )
}

fn line(key_value: String, comment: &str) -> String {
    format!("{key_value:<40} # {comment}\n")
}

/// A key of the starter's own sections, its comment in their column.
fn starter_line(key_value: String, comment: &str) -> String {
    format!("{key_value:<32} # {comment}\n")
}

/// Which arm the spring seat is nearer, `"lower"` or `"upper"`, by its
/// distance to each arm's line from its pivot axis to its ball joint.
fn spring_arm(points: &std::collections::BTreeMap<&str, [f64; 3]>, seat: [f64; 3]) -> &'static str {
    let p = |s: &str| points.get(s).map(|v| Point::from(*v));
    let dist = |front: &str, rear: &str, outer: &str| -> Option<f64> {
        let (f, r, o) = (p(front)?, p(rear)?, p(outer)?);
        let inner = axis_point_at_x(&f, &r, o.x);
        let d = o - inner;
        let s = Point::from(seat) - inner;
        let t = (s.dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
        Some((s - d * t).norm())
    };
    match (
        dist("lca_front", "lca_rear", "lca_outer"),
        dist("uca_front", "uca_rear", "uca_outer"),
    ) {
        (Some(l), Some(u)) if u < l => "upper",
        _ => "lower",
    }
}

/// The scene text: `starter` (the starter scene) with the points of
/// `imported` and the `filled` suggestions.
pub fn write(imported: &Imported, filled: &[Missing], from: &Provenance, starter: &str) -> String {
    let mut points = imported.points.clone();
    for m in filled {
        if let Some(s) = m.suggestion {
            points.insert(m.stem, s);
        }
    }
    let radius = imported.tire_radius_m.unwrap_or(STARTER_TIRE_RADIUS_M);
    let width = imported.tire_width_m.unwrap_or(STARTER_TIRE_WIDTH_M);
    // a file name goes into comments and the title: one line, no quotes
    let file = &imported.file.replace(|c: char| c.is_control(), "?");
    let mut out = String::new();
    out.push_str(&format!(
        "# Written by `{}`.\n",
        from.command.replace(|c: char| c.is_control(), "?")
    ));
    out.push_str(&format!(
        "# [hardpoints] come from {file}\n# ({}),\n# converted to the scene's frame: ISO 8855 (x forward, y left, z up),\n# metres, the ground at z = 0, the left corner. vehicle.track_m is twice\n# the contact patch's y.\n",
        from.description
    ));
    out.push_str("# Every other section is the passenger-car starter scene's\n# (scenes/starter/passenger_car.toml, as `wishbone init` writes it), not\n# your car: change masses, rates, damping and the road to yours.\n");
    if imported.tire_radius_m.is_none() || imported.tire_width_m.is_none() {
        out.push_str("# The tyre is the starter's too (the file gives none): see tire_radius_m.\n");
    }
    if !filled.is_empty() {
        out.push_str(&format!(
            "# SUGGESTED points (--fill-missing; not in the file, check each): {}.\n",
            filled
                .iter()
                .map(|m| format!("{}_m", m.stem))
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    for w in &imported.warnings {
        out.push_str(&format!(
            "# WARNING: {}\n",
            w.replace(|c: char| c.is_control(), "?")
        ));
    }
    for n in &imported.notes {
        out.push_str(&format!("# - {n}\n"));
    }
    out.push('\n');
    // the contact patch, for the track
    let wc = Point::from(
        points
            .get("wheel_center")
            .copied()
            .unwrap_or([0.0, 0.78, radius]),
    );
    let axis = points
        .get("spindle_inner")
        .map(|s| (wc - Point::from(*s)).normalize())
        .filter(|a| a.iter().all(|v| v.is_finite()))
        .unwrap_or_else(Point::y);
    let cp = contact_patch(&wc, &axis, radius);
    // the starter, its header left out, its hardpoints replaced
    let body = starter
        .find("\ntemplate")
        .map_or(starter, |i| &starter[i + 1..]);
    let mut in_hardpoints = false;
    for l in body.lines() {
        let t = l.trim_start();
        if t.starts_with('[') {
            if in_hardpoints {
                in_hardpoints = false;
            }
            if t.starts_with("[hardpoints]") {
                in_hardpoints = true;
                out.push_str(&hardpoints(imported, filled, &points, radius, width));
                out.push('\n');
                continue;
            }
        }
        if in_hardpoints {
            continue;
        }
        if t.starts_with("title =") {
            let stem = std::path::Path::new(file)
                .file_name()
                .map_or(file.clone(), |f| f.to_string_lossy().into_owned());
            out.push_str(&format!(
                "title = \"{} (imported)\"\n",
                stem.replace(['"', '\\'], "")
            ));
        } else if t.starts_with("track_m =") {
            out.push_str(&starter_line(
                format!("track_m = {}", fmt_trim(2.0 * cp.y, 10)),
                "twice the contact patch's y of the imported hardpoints, m",
            ));
        } else {
            out.push_str(l);
            out.push('\n');
        }
    }
    out
}

fn hardpoints(
    imported: &Imported,
    filled: &[Missing],
    points: &std::collections::BTreeMap<&'static str, [f64; 3]>,
    radius: f64,
    width: f64,
) -> String {
    let mut s = format!(
        "[hardpoints]                     # from {}: ISO 8855 (x forward, y left, z up), m, the ground at z = 0\n",
        imported.file.replace(|c: char| c.is_control(), "?")
    );
    for k in POINT_KEYS {
        let Some(v) = points.get(k.stem) else {
            continue;
        };
        let kv = format!("{}_m = {}", k.stem, vec3(*v));
        let comment = match (
            imported.origin.get(k.stem),
            filled.iter().find(|m| m.stem == k.stem),
        ) {
            (Some(o), _) => format!("{}; {o}", k.meaning),
            (None, Some(m)) => format!("SUGGESTED ({} not in the file): {}", k.stem, m.why),
            (None, None) => k.meaning.to_string(),
        };
        s.push_str(&line(kv, &comment));
        if k.stem == "spring_upper" {
            let arm = points
                .get("spring_lower")
                .map_or("lower", |seat| spring_arm(points, *seat));
            s.push_str(&line(
                format!("spring_arm = \"{arm}\""),
                &format!(
                    "inferred: spring_lower_m is nearest the {arm} arm (\"lower\" or \"upper\")"
                ),
            ));
        }
    }
    let tire = |key: &str, v: f64, given: bool, what: &str| {
        line(
            format!("{key} = {}", fmt_trim(v, 10)),
            &if let (true, Some(from)) = (key == "tire_radius_m", &imported.tire_radius_from) {
                format!("{what}, m: {from}")
            } else if given {
                format!("{what}, m (given)")
            } else {
                format!("{what}, m: FROM THE STARTER SCENE (the file gives none): set your tyre's")
            },
        )
    };
    s.push_str(&tire(
        "tire_radius_m",
        radius,
        imported.tire_radius_m.is_some(),
        "unloaded tyre radius",
    ));
    s.push_str(&tire(
        "tire_width_m",
        width,
        imported.tire_width_m.is_some(),
        "tyre width",
    ));
    s
}
