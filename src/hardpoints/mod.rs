//! Hardpoints in and out: the corner's points read from other tools' files
//! and written back (`wishbone import`, `wishbone export`; docs/hardpoints.md).
//!
//! A reader ([`adams`]: an Adams/Car subsystem file; [`csv`]: a `name,x,y,z`
//! table; [`chrono`]: a Project Chrono `DoubleWishbone` suspension, whose
//! masses, spring and shock [`chrono_scene`] adds as a `[multibody]` table) gives a [`SourceTable`] — the points as the file wrote them, in its
//! own frame and length unit, each with the line it came from. [`convert`]
//! maps the names to the scene keys, the frame to ISO 8855 (x forward, y
//! left, z up) and the unit to metres ([`frame`]), puts the ground at z = 0
//! and mirrors a right corner to the left one; [`scene_writer`] writes the
//! commented scene. Export goes the other way from a loaded scene
//! ([`export_points`]). The point names are the scene's `[hardpoints]` keys
//! without `_m` (scenes/README.md, with their Lotus Suspension Analysis
//! numbers), which are also the Adams/Car double-wishbone template's names
//! (`hpl_` for the left side).

pub mod adams;
pub mod chrono;
pub mod chrono_scene;
pub mod csv;
pub mod frame;
pub mod scene_writer;

use crate::kinematics::corner::{Corner, Point, contact_patch};
use frame::{Frame, Units};
use std::collections::BTreeMap;

/// A problem with an input file: `FILE: line N: FIELD: PROBLEM`.
#[derive(Debug, Clone, PartialEq)]
pub struct ImportError {
    /// The file read.
    pub file: String,
    /// The line (1-based), when the problem has one.
    pub line: Option<usize>,
    /// The block, column, point or option at fault; empty for the whole file.
    pub field: String,
    /// What is wrong.
    pub problem: String,
}

impl std::fmt::Display for ImportError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.file)?;
        if let Some(l) = self.line {
            write!(f, ": line {l}")?;
        }
        if !self.field.is_empty() {
            write!(f, ": {}", self.field)?;
        }
        write!(f, ": {}", self.problem)
    }
}

impl std::error::Error for ImportError {}

impl ImportError {
    /// An error at `line` (if any) and `field` of `file`.
    pub fn new(
        file: &str,
        line: Option<usize>,
        field: impl Into<String>,
        problem: impl Into<String>,
    ) -> Self {
        ImportError {
            file: file.into(),
            line,
            field: field.into(),
            problem: problem.into(),
        }
    }
}

/// One scene point: its key stem (the `[hardpoints]` key without `_m`),
/// what it is, and whether the scene needs it.
#[derive(Debug, Clone, Copy)]
pub struct PointKey {
    /// `lca_front`, … (the scene key is `lca_front_m`).
    pub stem: &'static str,
    /// What the point is, for comments.
    pub meaning: &'static str,
    /// Required by the scene (the damper ends default to the spring's).
    pub required: bool,
}

/// Every point of `[hardpoints]`, in the order the scene writes them.
pub const POINT_KEYS: [PointKey; 14] = [
    key("lca_front", "lower arm front chassis pivot (Lotus 1)", true),
    key("lca_rear", "lower arm rear chassis pivot (Lotus 2)", true),
    key("lca_outer", "lower ball joint B (Lotus 3)", true),
    key("uca_front", "upper arm front chassis pivot (Lotus 5)", true),
    key("uca_rear", "upper arm rear chassis pivot (Lotus 6)", true),
    key("uca_outer", "upper ball joint A (Lotus 7)", true),
    key("tierod_inner", "tie rod rack end (Lotus 12)", true),
    key("tierod_outer", "tie rod upright end (Lotus 11)", true),
    key("spring_lower", "spring seat on the arm", true),
    key("spring_upper", "spring seat on the body", true),
    key("damper_lower", "damper end on the arm (Lotus 8)", false),
    key("damper_upper", "damper end on the body (Lotus 9)", false),
    key("wheel_center", "wheel centre (Lotus 19)", true),
    key(
        "spindle_inner",
        "a second point on the spin axis, inboard (Lotus 18)",
        true,
    ),
];

const fn key(stem: &'static str, meaning: &'static str, required: bool) -> PointKey {
    PointKey {
        stem,
        meaning,
        required,
    }
}

/// Other names the readers accept for a point, normalised (lower case,
/// anything but letters and digits as `_`): British spellings and the
/// descriptive names of OptimumK-style and Lotus-style tables.
const ALIASES: [(&str, &str); 34] = [
    ("wheel_centre", "wheel_center"),
    ("wheel_center_point", "wheel_center"),
    ("spindle", "spindle_inner"),
    ("spin_axis_inner", "spindle_inner"),
    ("tie_rod_inner", "tierod_inner"),
    ("tie_rod_outer", "tierod_outer"),
    ("tierod_chassis", "tierod_inner"),
    ("tierod_upright", "tierod_outer"),
    ("tie_rod_chassis_pivot", "tierod_inner"),
    ("tie_rod_upright_pivot", "tierod_outer"),
    ("lower_wishbone_front_pivot", "lca_front"),
    ("lower_wishbone_rear_pivot", "lca_rear"),
    ("lower_wishbone_outer_ball_joint", "lca_outer"),
    ("lower_wishbone_upright_pivot", "lca_outer"),
    ("upper_wishbone_front_pivot", "uca_front"),
    ("upper_wishbone_rear_pivot", "uca_rear"),
    ("upper_wishbone_outer_ball_joint", "uca_outer"),
    ("upper_wishbone_upright_pivot", "uca_outer"),
    ("lower_front_pivot", "lca_front"),
    ("lower_rear_pivot", "lca_rear"),
    ("lower_ball_joint", "lca_outer"),
    ("upper_front_pivot", "uca_front"),
    ("upper_rear_pivot", "uca_rear"),
    ("upper_ball_joint", "uca_outer"),
    ("spring_chassis_point", "spring_upper"),
    ("spring_wishbone_point", "spring_lower"),
    ("spring_body", "spring_upper"),
    ("spring_arm_point", "spring_lower"),
    ("damper_chassis_point", "damper_upper"),
    ("damper_wishbone_point", "damper_lower"),
    ("damper_body", "damper_upper"),
    ("damper_arm_point", "damper_lower"),
    ("top_mount", "damper_upper"),
    ("lower_strut_mount", "damper_lower"),
];

/// Which side of the car a name says it is on (Adams' `hpl_`/`hpr_`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// `hpl_` or no prefix.
    Left,
    /// `hpr_`: mirrored to the left.
    Right,
}

/// The scene key stem of a point name as a file writes it (`hpl_lca_front`,
/// `'lca_front'`, `LCA_FRONT`, `lca_front_m`, `Wheel Centre`), and its side;
/// `None` for a point the scene has no use for.
pub fn stem_of(name: &str) -> Option<(&'static str, Side)> {
    let norm: String = name
        .trim()
        .trim_matches(['\'', '"'])
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '_'
            }
        })
        .collect();
    let norm = norm.trim_matches('_');
    let (side, rest) = if let Some(r) = norm.strip_prefix("hpl_") {
        (Side::Left, r)
    } else if let Some(r) = norm.strip_prefix("hpr_") {
        (Side::Right, r)
    } else if let Some(r) = norm.strip_prefix("hps_") {
        (Side::Left, r)
    } else {
        (Side::Left, norm)
    };
    let rest = rest.strip_suffix("_m").unwrap_or(rest);
    POINT_KEYS
        .iter()
        .map(|k| k.stem)
        .find(|s| *s == rest)
        .or_else(|| ALIASES.iter().find(|(a, _)| *a == rest).map(|(_, s)| *s))
        .map(|s| (s, side))
}

/// A point as a file wrote it.
#[derive(Debug, Clone, PartialEq)]
pub struct SourcePoint {
    /// The name in the file.
    pub name: String,
    /// The line it is on (1-based).
    pub line: usize,
    /// Its coordinates in the file's frame and unit.
    pub xyz: [f64; 3],
}

/// What a reader found in a file: points in the file's frame and unit.
#[derive(Debug, Clone, Default)]
pub struct SourceTable {
    /// The file, for messages.
    pub file: String,
    /// The length unit the file declares (`[UNITS] LENGTH` of an Adams file).
    pub units: Option<Units>,
    /// The points the scene uses, by key stem, each with its side.
    pub points: BTreeMap<&'static str, (SourcePoint, Side)>,
    /// Right-side points left out because the left one is there too.
    pub right_duplicates: Vec<String>,
    /// Points the scene has no use for (named in a note).
    pub ignored: Vec<String>,
    /// Tyre radius in the file's unit (a `tire_radius` row of a table).
    pub tire_radius: Option<(f64, usize)>,
    /// Tyre width in the file's unit.
    pub tire_width: Option<(f64, usize)>,
    /// Static camber, degrees (SAE: negative top inboard), and its line.
    pub camber_deg: Option<(f64, usize)>,
    /// Static toe, degrees (positive toe-in), and its line.
    pub toe_deg: Option<(f64, usize)>,
}

impl SourceTable {
    /// An empty table for `file`.
    pub fn new(file: &str) -> Self {
        SourceTable {
            file: file.into(),
            ..Default::default()
        }
    }

    /// Adds a point named `name` on `line`: a duplicate is an error; a
    /// right-side point where the left is there (or comes) is noted and left
    /// out; a point of no use is noted.
    pub fn add(&mut self, name: &str, line: usize, xyz: [f64; 3]) -> Result<(), ImportError> {
        let Some((stem, side)) = stem_of(name) else {
            self.ignored
                .push(name.trim_matches(['\'', '"']).to_string());
            return Ok(());
        };
        let point = SourcePoint {
            name: name.trim_matches(['\'', '"']).to_string(),
            line,
            xyz,
        };
        match self.points.get(stem) {
            Some((old, old_side)) if *old_side == side => Err(ImportError::new(
                &self.file,
                Some(line),
                point.name.clone(),
                format!(
                    "`{stem}` is given twice: here and on line {} (`{}`); keep one",
                    old.line, old.name
                ),
            )),
            Some((_, Side::Left)) => {
                self.right_duplicates.push(point.name);
                Ok(())
            }
            Some((old, Side::Right)) => {
                self.right_duplicates.push(old.name.clone());
                self.points.insert(stem, (point, side));
                Ok(())
            }
            None => {
                self.points.insert(stem, (point, side));
                Ok(())
            }
        }
    }
}

/// Where the ground is in the source frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Ground {
    /// At this z of the source frame, in metres (`--ground-z`).
    AtSourceZ(f64),
    /// Under the tyre's contact patch (needs the wheel centre and a radius);
    /// when there is no radius, z = 0 of the source frame, with a note.
    FromTire,
}

/// How to read a table: its frame, unit and ground, and the tyre if the
/// file has none.
#[derive(Debug, Clone, Copy)]
pub struct Conversion {
    /// The file's axes.
    pub frame: Frame,
    /// The file's length unit.
    pub units: Units,
    /// Where the ground is.
    pub ground: Ground,
    /// A tyre radius, m, that overrides the file's (`--tire-radius-m`).
    pub tire_radius_m: Option<f64>,
    /// A tyre width, m, that overrides the file's.
    pub tire_width_m: Option<f64>,
}

/// The points of a file in the scene's frame: ISO 8855, metres, the ground
/// at z = 0, the left corner.
#[derive(Debug, Clone, PartialEq)]
pub struct Imported {
    /// The file.
    pub file: String,
    /// The points by key stem, ISO 8855, m.
    pub points: BTreeMap<&'static str, [f64; 3]>,
    /// Where each point came from (`hpl_lca_front, line 23`).
    pub origin: BTreeMap<&'static str, String>,
    /// The tyre radius, m, if the file or the options gave one.
    pub tire_radius_m: Option<f64>,
    /// Where the tyre radius came from when the file did not give it.
    pub tire_radius_from: Option<String>,
    /// The tyre width, m, if given.
    pub tire_width_m: Option<f64>,
    /// Static camber and toe, degrees, if the file gives them (Adams'
    /// `camber_angle`, `toe_angle`), each with its line.
    pub alignment_deg: Option<([f64; 2], String)>,
    /// What the conversion did and assumed, one line each (printed).
    pub notes: Vec<String>,
    /// Warnings (printed as `warning:`).
    pub warnings: Vec<String>,
}

/// Converts `table` to the scene's frame (see [`Imported`]).
pub fn convert(table: &SourceTable, how: &Conversion) -> Result<Imported, ImportError> {
    let f = |v: f64| how.units.to_metres(v);
    let mut notes = Vec::new();
    let mut warnings = Vec::new();
    if table.points.is_empty() {
        return Err(ImportError::new(
            &table.file,
            None,
            "",
            format!(
                "no point the scene uses was found{}; the names it knows are {} (with or without an `hpl_` prefix)",
                if table.ignored.is_empty() {
                    String::new()
                } else {
                    format!(" (the file has {})", table.ignored.join(", "))
                },
                POINT_KEYS
                    .iter()
                    .map(|k| k.stem)
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        ));
    }
    // right-side points are mirrored to the left in the source frame's y
    let mut points: BTreeMap<&'static str, [f64; 3]> = BTreeMap::new();
    let mut origin = BTreeMap::new();
    for (stem, (p, side)) in &table.points {
        let mut iso = how.frame.to_iso(p.xyz, how.units);
        if *side == Side::Right {
            iso[1] = -iso[1];
        }
        points.insert(*stem, iso);
        origin.insert(*stem, format!("`{}`, line {}", p.name, p.line));
    }
    if table.points.values().any(|(_, s)| *s == Side::Right) {
        notes.push("right-side points (`hpr_`) were mirrored to the left corner".into());
    }
    if !table.right_duplicates.is_empty() {
        notes.push(format!(
            "the right-side points {} were left out: the scene is the left corner, which the file also gives",
            table.right_duplicates.join(", ")
        ));
    }
    // the scene is the left corner: y > 0 at the wheel (or on average)
    let y_side = points
        .get("wheel_center")
        .map_or_else(|| points.values().map(|p| p[1]).sum::<f64>(), |w| w[1]);
    if y_side < 0.0 {
        for p in points.values_mut() {
            p[1] = -p[1];
        }
        notes.push(
            "the points are a right corner in ISO 8855 (y < 0): mirrored to the left (y → −y)"
                .into(),
        );
    }
    let radius_m = how.tire_radius_m.or(table.tire_radius.map(|(r, _)| f(r)));
    let width_m = how.tire_width_m.or(table.tire_width.map(|(w, _)| f(w)));
    for (what, v, line) in [
        ("tire_radius", radius_m, table.tire_radius.map(|t| t.1)),
        ("tire_width", width_m, table.tire_width.map(|t| t.1)),
    ] {
        if let Some(v) = v
            && !(v.is_finite() && v > 0.0)
        {
            return Err(ImportError::new(
                &table.file,
                line,
                what,
                format!("must be > 0, got {v} m"),
            ));
        }
    }
    // the ground
    let ground_iso_z = match how.ground {
        Ground::AtSourceZ(z_m) => {
            let z = how.frame.z.sign() * z_m;
            notes.push(format!(
                "the ground is at z = {} mm of the file's frame (--ground-z): the scene's ground is z = 0",
                fmt_trim(z_m * 1e3, 6)
            ));
            Some(z)
        }
        Ground::FromTire => match (points.get("wheel_center"), radius_m) {
            (Some(w), Some(r)) => {
                let wc = Point::from(*w);
                let axis = spin_axis_of(&points, table);
                let cp = contact_patch(&wc, &axis, r);
                notes.push(format!(
                    "the ground is under the tyre's contact patch (wheel centre less the {} mm radius): z = {} mm of the file's frame, now z = 0",
                    fmt_trim(r * 1e3, 3),
                    fmt_trim(how.frame.z.sign() * cp.z * 1e3, 3)
                ));
                Some(cp.z)
            }
            _ => {
                warnings.push(format!(
                    "{}: the ground is taken as z = 0 of the file's frame ({}): give --ground-z (the ground's height in the file's frame) or --tire-radius-m to place it",
                    table.file,
                    if points.contains_key("wheel_center") {
                        "the file gives no tyre radius"
                    } else {
                        "the file gives no wheel centre"
                    }
                ));
                None
            }
        },
    };
    if let Some(g) = ground_iso_z {
        for p in points.values_mut() {
            p[2] -= g;
        }
    }
    // a known ground and no radius: the radius that puts the contact patch on it
    let mut tire_radius_from = None;
    let mut radius_m = radius_m;
    if let (Ground::AtSourceZ(_), None, Some(w)) =
        (how.ground, radius_m, points.get("wheel_center"))
    {
        let wc = Point::from(*w);
        let axis = spin_axis_of(&points, table);
        let n = (1.0 - axis.z * axis.z).max(0.0).sqrt();
        let r = wc.z / n.max(1e-9);
        if (0.05..=2.0).contains(&r) {
            radius_m = Some(r);
            let why = format!(
                "the wheel centre's height above the ground, {} mm (the file gives no tyre radius)",
                fmt_trim(r * 1e3, 3)
            );
            notes.push(format!("tire_radius_m is {why}"));
            tire_radius_from = Some(why);
        }
    }
    for (stem, p) in &points {
        if p.iter().any(|v| !v.is_finite()) {
            return Err(ImportError::new(
                &table.file,
                table.points.get(stem).map(|(sp, _)| sp.line),
                *stem,
                "is not a finite point",
            ));
        }
    }
    if !table.ignored.is_empty() {
        notes.push(format!(
            "not used by the scene: {}",
            table.ignored.join(", ")
        ));
    }
    Ok(Imported {
        file: table.file.clone(),
        points,
        origin,
        tire_radius_m: radius_m,
        tire_radius_from,
        tire_width_m: width_m,
        alignment_deg: alignment(table),
        notes,
        warnings,
    })
}

/// The wheel's unit spin axis, outboard: from the spindle when the file
/// gives one, else from the file's camber and toe, else level.
fn spin_axis_of(points: &BTreeMap<&'static str, [f64; 3]>, table: &SourceTable) -> Point {
    let from_spindle = points
        .get("wheel_center")
        .zip(points.get("spindle_inner"))
        .map(|(w, s)| (Point::from(*w) - Point::from(*s)).normalize());
    from_spindle
        .filter(|a| a.iter().all(|v| v.is_finite()))
        .or_else(|| alignment(table).map(|([c, t], _)| Point::from(spin_axis(c, t))))
        .unwrap_or_else(Point::y)
}

/// The file's static camber and toe, degrees, and where they are.
fn alignment(t: &SourceTable) -> Option<([f64; 2], String)> {
    if t.camber_deg.is_none() && t.toe_deg.is_none() {
        return None;
    }
    let at = |name: &str, v: Option<(f64, usize)>| {
        v.map_or(format!("no {name} (0°)"), |(d, l)| {
            format!("{name} {}° on line {l}", fmt_trim(d, 6))
        })
    };
    Some((
        [
            t.camber_deg.map_or(0.0, |c| c.0),
            t.toe_deg.map_or(0.0, |c| c.0),
        ],
        format!(
            "{}, {}",
            at("camber_angle", t.camber_deg),
            at("toe_angle", t.toe_deg)
        ),
    ))
}

/// The unit spin axis of a left wheel, outboard, of camber γ and toe τ
/// (SAE signs: camber negative top inboard, toe positive toe-in): the axis
/// for which `wishbone kinematics` reports them, camber = −asin(s_z) and
/// toe = atan2(s_x, s_y).
pub fn spin_axis(camber_deg: f64, toe_deg: f64) -> [f64; 3] {
    let (g, t) = (camber_deg.to_radians(), toe_deg.to_radians());
    [t.sin() * g.cos(), t.cos() * g.cos(), -g.sin()]
}

/// A point the scene needs that the file lacks, and what to put there.
#[derive(Debug, Clone, PartialEq)]
pub struct Missing {
    /// The key stem.
    pub stem: &'static str,
    /// A suggested value, ISO 8855 m, where one follows from the other points.
    pub suggestion: Option<[f64; 3]>,
    /// Why that value.
    pub why: String,
}

/// The required points `imported` lacks, each with a suggestion where the
/// other points give one.
pub fn missing(imported: &Imported) -> Vec<Missing> {
    let p = &imported.points;
    let get = |s: &str| p.get(s).copied();
    let mm = |v: [f64; 3]| {
        format!(
            "[{}, {}, {}] m",
            fmt_trim(v[0], 6),
            fmt_trim(v[1], 6),
            fmt_trim(v[2], 6)
        )
    };
    let mut out = Vec::new();
    for k in POINT_KEYS.iter().filter(|k| k.required) {
        if p.contains_key(k.stem) {
            continue;
        }
        let (suggestion, why) = match k.stem {
            "spindle_inner" => match get("wheel_center") {
                Some(w) if imported.alignment_deg.is_some() => {
                    let ([camber, toe], from) = imported.alignment_deg.clone().unwrap_or_default();
                    let a = spin_axis(camber, toe);
                    let s = [w[0] - 0.1 * a[0], w[1] - 0.1 * a[1], w[2] - 0.1 * a[2]];
                    (
                        Some(s),
                        format!(
                            "on the wheel's spin axis 100 mm inboard of the wheel centre, {}: the file's static {from} (read as camber − top inboard, toe + toe-in; `wishbone kinematics` shows what results)",
                            mm(s)
                        ),
                    )
                }
                Some(w) => {
                    let s = [w[0], w[1] - 0.1, w[2]];
                    (
                        Some(s),
                        format!(
                            "on the wheel's spin axis 100 mm inboard of the wheel centre, {}: zero static camber and toe",
                            mm(s)
                        ),
                    )
                }
                None => (None, "a point on the spin axis, inboard of the wheel centre (which the file lacks too)".into()),
            },
            "spring_lower" | "spring_upper" => {
                let damper = if k.stem == "spring_lower" { "damper_lower" } else { "damper_upper" };
                match get(damper) {
                    Some(d) => (Some(d), format!("the damper's end `{damper}`, {} (a coil-over)", mm(d))),
                    None => (None, "the spring seat (or give damper_lower and damper_upper: a coil-over's spring takes the damper's ends)".into()),
                }
            }
            "wheel_center" => match (get("lca_outer"), get("uca_outer"), imported.tire_radius_m) {
                (Some(b), Some(a), r) => {
                    let z = r.unwrap_or(0.5 * (a[2] + b[2]));
                    let w = [0.5 * (a[0] + b[0]), a[1].max(b[1]) + 0.08, z];
                    (Some(w), format!("80 mm outboard of the outer ball joint, at the tyre radius' height, {}", mm(w)))
                }
                _ => (None, "the wheel centre".into()),
            },
            "tierod_outer" => match (get("lca_outer"), get("uca_outer")) {
                (Some(b), Some(a)) => {
                    let t = [b[0] + 0.13, b[1] - 0.02, b[2] + 0.25 * (a[2] - b[2])];
                    (Some(t), format!("a steering arm 130 mm ahead of the lower ball joint, {}", mm(t)))
                }
                _ => (None, "the tie rod's upright end".into()),
            },
            "tierod_inner" => match (get("tierod_outer"), get("lca_front"), get("lca_rear")) {
                (Some(t), Some(f), Some(r)) => {
                    let y = 0.5 * (f[1] + r[1]);
                    let ti = [t[0], y, t[2]];
                    (Some(ti), format!("level with the outer end, at the lower pivots' y, {}", mm(ti)))
                }
                _ => (None, "the tie rod's rack end".into()),
            },
            _ => (None, format!("{}: the linkage needs it from the file", k.meaning)),
        };
        out.push(Missing {
            stem: k.stem,
            suggestion,
            why,
        });
    }
    out
}

/// The scene's points as an export writes them: `(stem, ISO 8855 m)` in
/// [`POINT_KEYS`] order, the damper ends only where they differ from the
/// spring's (the scene's default), then a pushrod's and rocker's points
/// (`pushrod_outer`, `pushrod_inner`, `rocker_pivot`, `rocker_axis`; not
/// read back by `import`, which takes direct actuation).
pub fn export_points(c: &Corner) -> Vec<(&'static str, [f64; 3])> {
    let v = |p: Point| [p.x, p.y, p.z];
    let mut out = vec![
        ("lca_front", v(c.lca_front)),
        ("lca_rear", v(c.lca_rear)),
        ("lca_outer", v(c.lca_outer)),
        ("uca_front", v(c.uca_front)),
        ("uca_rear", v(c.uca_rear)),
        ("uca_outer", v(c.uca_outer)),
        ("tierod_inner", v(c.tierod_inner)),
        ("tierod_outer", v(c.tierod_outer)),
        ("spring_lower", v(c.spring_lower)),
        ("spring_upper", v(c.spring_upper)),
    ];
    if c.damper_lower != c.spring_lower || c.damper_upper != c.spring_upper {
        out.push(("damper_lower", v(c.damper_lower)));
        out.push(("damper_upper", v(c.damper_upper)));
    }
    out.push(("wheel_center", v(c.wheel_center)));
    out.push(("spindle_inner", v(c.spindle_inner)));
    if let Some(r) = &c.rocker {
        // the pushrod (pullrod) and rocker, under the scene's own names
        out.push(("pushrod_outer", v(r.rod_outer)));
        out.push(("pushrod_inner", v(r.rod_inner)));
        out.push(("rocker_pivot", v(r.pivot)));
        out.push(("rocker_axis", v(r.axis_point)));
    }
    out
}

/// `v` with at most `decimals` decimals, trailing zeros dropped (one kept
/// after the point), `-0` as `0`: the numbers files are written with.
pub fn fmt_trim(v: f64, decimals: usize) -> String {
    let mut s = format!("{v:.decimals$}");
    if s.contains('.') {
        while s.ends_with('0') {
            s.pop();
        }
        if s.ends_with('.') {
            s.push('0');
        }
    }
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        s = s.trim_start_matches('-').to_string();
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_map_to_scene_keys() {
        assert_eq!(stem_of("hpl_lca_front"), Some(("lca_front", Side::Left)));
        assert_eq!(stem_of("'hpr_uca_outer'"), Some(("uca_outer", Side::Right)));
        assert_eq!(stem_of("LCA_REAR"), Some(("lca_rear", Side::Left)));
        assert_eq!(
            stem_of("wheel_center_m"),
            Some(("wheel_center", Side::Left))
        );
        assert_eq!(stem_of("Wheel Centre"), Some(("wheel_center", Side::Left)));
        assert_eq!(
            stem_of("Lower Wishbone Front Pivot"),
            Some(("lca_front", Side::Left))
        );
        assert_eq!(stem_of("drive_shaft_inr"), None);
    }

    fn close(a: [f64; 3], b: [f64; 3]) -> bool {
        (0..3).all(|i| (a[i] - b[i]).abs() < 1e-15)
    }

    fn adams_table(side: &str) -> SourceTable {
        let mut t = SourceTable::new("f.sub");
        t.add(&format!("{side}_lca_front"), 1, [-200.0, -360.0, 50.0])
            .unwrap();
        t.add(&format!("{side}_wheel_center"), 2, [0.0, -780.0, 211.0])
            .unwrap();
        t.add(&format!("{side}_spindle_inner"), 3, [0.0, -680.0, 211.0])
            .unwrap();
        t
    }

    fn adams(ground: Ground, radius: Option<f64>) -> Conversion {
        Conversion {
            frame: Frame::ADAMS,
            units: Units::Mm,
            ground,
            tire_radius_m: radius,
            tire_width_m: None,
        }
    }

    #[test]
    fn conversion_against_hand_derived_numbers() {
        // Adams (x rearward, y right, mm), origin 105 mm above the ground:
        // ISO x = 200 mm ahead, y = 360 mm left, z = 50 + 105 mm up
        let by_ground =
            convert(&adams_table("hpl"), &adams(Ground::AtSourceZ(-0.105), None)).unwrap();
        assert!(close(by_ground.points["lca_front"], [0.2, 0.36, 0.155]));
        assert!(close(by_ground.points["wheel_center"], [0.0, 0.78, 0.316]));
        // no radius given: the wheel centre's height above the ground
        assert!((by_ground.tire_radius_m.unwrap() - 0.316).abs() < 1e-15);
        assert!(by_ground.tire_radius_from.is_some());
        // the same ground from a 316 mm tyre under the wheel centre
        let by_tire = convert(&adams_table("hpl"), &adams(Ground::FromTire, Some(0.316))).unwrap();
        for (k, p) in &by_ground.points {
            assert!(close(by_tire.points[k], *p), "{k}");
        }
        assert!(by_tire.warnings.is_empty());
        // neither: z = 0 of the file, with a warning
        let unplaced = convert(&adams_table("hpl"), &adams(Ground::FromTire, None)).unwrap();
        assert!(close(unplaced.points["wheel_center"], [0.0, 0.78, 0.211]));
        assert!(
            unplaced.warnings[0].contains("the ground is taken as z = 0"),
            "{:?}",
            unplaced.warnings
        );
    }

    #[test]
    fn a_right_corner_is_mirrored_to_the_left() {
        // hpr_ rows of a left/right pair: y right of the centreline in Adams is
        // y > 0 there; mirrored, the left corner again
        let mut t = SourceTable::new("r.sub");
        t.add("hpr_lca_front", 1, [-200.0, 360.0, 50.0]).unwrap();
        t.add("hpr_wheel_center", 2, [0.0, 780.0, 211.0]).unwrap();
        let i = convert(&t, &adams(Ground::AtSourceZ(-0.105), Some(0.316))).unwrap();
        assert!(close(i.points["lca_front"], [0.2, 0.36, 0.155]));
        assert!(
            i.notes.iter().any(|n| n.contains("mirrored")),
            "{:?}",
            i.notes
        );
        // a table of the right corner without prefixes: y < 0 in ISO, mirrored
        let mut t = SourceTable::new("r.csv");
        t.add("lca_front", 1, [0.2, -0.36, 0.155]).unwrap();
        t.add("wheel_center", 2, [0.0, -0.78, 0.316]).unwrap();
        let c = Conversion {
            frame: Frame::ISO,
            units: Units::M,
            ..adams(Ground::AtSourceZ(0.0), None)
        };
        let i = convert(&t, &c).unwrap();
        assert!(close(i.points["wheel_center"], [0.0, 0.78, 0.316]));
    }

    #[test]
    fn missing_points_get_suggestions() {
        let i = convert(&adams_table("hpl"), &adams(Ground::AtSourceZ(-0.105), None)).unwrap();
        let m = missing(&i);
        let stems: Vec<_> = m.iter().map(|m| m.stem).collect();
        assert!(
            stems.contains(&"lca_rear") && !stems.contains(&"spindle_inner"),
            "{stems:?}"
        );
        assert!(
            m.iter()
                .find(|m| m.stem == "lca_rear")
                .unwrap()
                .suggestion
                .is_none()
        );
        let mut t = adams_table("hpl");
        t.points.remove("spindle_inner");
        let i = convert(&t, &adams(Ground::AtSourceZ(-0.105), None)).unwrap();
        let s = missing(&i)
            .into_iter()
            .find(|m| m.stem == "spindle_inner")
            .unwrap();
        assert!(close(s.suggestion.unwrap(), [0.0, 0.68, 0.316]));
    }

    #[test]
    fn the_spin_axis_has_the_camber_and_toe_asked_for() {
        assert_eq!(spin_axis(0.0, 0.0), [0.0, 1.0, 0.0]);
        // 1° of negative camber tips the axis' outboard end up by sin 1°
        let a = spin_axis(-1.0, 0.0);
        assert!((a[2] - 1f64.to_radians().sin()).abs() < 1e-15);
        // toe-in turns it forward (x > 0) on the left wheel
        let s = spin_axis(-1.5, 0.25);
        assert!((-s[2].asin().to_degrees() - -1.5).abs() < 1e-12);
        assert!((s[0].atan2(s[1]).to_degrees() - 0.25).abs() < 1e-12);
        assert!((s.iter().map(|v| v * v).sum::<f64>() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn numbers_are_trimmed() {
        assert_eq!(fmt_trim(0.2, 9), "0.2");
        assert_eq!(fmt_trim(-200.0, 6), "-200.0");
        assert_eq!(fmt_trim(-0.0000000001, 9), "0.0");
        assert_eq!(fmt_trim(0.123456789012, 9), "0.123456789");
    }

    #[test]
    fn a_duplicate_is_an_error_and_a_right_twin_is_left_out() {
        let mut t = SourceTable::new("f.csv");
        t.add("lca_front", 2, [0.0; 3]).unwrap();
        let e = t.add("hpl_lca_front", 5, [0.0; 3]).unwrap_err();
        assert_eq!(e.line, Some(5));
        assert!(e.to_string().contains("given twice"), "{e}");
        t.add("hpr_lca_front", 6, [0.0; 3]).unwrap();
        assert_eq!(t.right_duplicates, ["hpr_lca_front"]);
    }
}
