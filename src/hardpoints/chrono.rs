//! A Project Chrono `DoubleWishbone` suspension file (Chrono::Vehicle JSON,
//! read by Chrono's `DoubleWishbone::Create` and built by
//! `ChDoubleWishbone::InitializeSide`; docs/hardpoints.md): its hardpoints
//! as a [`SourceTable`] in Chrono's suspension frame (ISO 8855 axes, metres,
//! the origin the suspension's reference, so the ground comes from the tyre
//! radius or `--ground-z`), and the mass properties, spring and shock the
//! multibody model takes.
//!
//! Chrono's conventions, as its code has them:
//! - products of inertia are the tensor's off-diagonal entries, −∫xy dm
//!   (`ChBody::SetInertiaXY`); the scene's `inertia_kg_m2` products are
//!   ∫xy dm, so their signs flip;
//! - `"Vehicle-Frame Inertia": false` (Chrono's default) gives each arm's
//!   inertia in the arm's own centroidal frame: x along front − back pivot,
//!   z the normal (B − U) × (F − U) of the plane of its three points, y = z × x
//!   (U the ball joint); the upright's in the chassis frame; the spindle's
//!   diagonal in the spindle frame, its y the spin axis turned by toe and
//!   camber (R_z(−toe)·R_x(−camber) on the left). The scene's inertia is in
//!   the vehicle frame: I = R J Rᵀ;
//! - a spring (TSDA) pushes its ends apart by P − f(L − L₀) (`Spring
//!   Coefficient` k: f = k·x; `Spring Curve Data` [x, f] pairs), so the
//!   scene's table of deflection δ = L₀ − L against the force pushing apart
//!   is δ = −x, F = P − f(x); a shock's force is −c·L̇ (`Damping Coefficient`)
//!   or −f(L̇) (`Damping Curve Data` [L̇, f]).
//!
//! The unsprung body of the multibody model is the upright and the spindle
//! (and a wheel and tyre of `--wheel-mass-kg`, which Chrono keeps in other
//! files) as one rigid body; the spindle turns freely on its bearing, so its
//! moment about the spin axis does not follow the upright and is left out
//! (its transverse moments are kept).

use super::{ImportError, Side, SourcePoint, SourceTable};
use crate::kinematics::corner::Point;
use nalgebra::Matrix3;
use serde_json::Value;

/// One rigid part from the file: mass, centre of mass (Chrono's frame, m)
/// and inertia about it in the vehicle frame, kg·m² (the tensor).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChronoPart {
    /// Mass, kg.
    pub mass_kg: f64,
    /// Centre of mass, Chrono's suspension frame, m.
    pub com_m: [f64; 3],
    /// Inertia tensor about the centre of mass, vehicle frame, kg·m².
    pub tensor: Matrix3<f64>,
}

impl ChronoPart {
    /// The scene's six numbers [Ixx, Iyy, Izz, Ixy, Ixz, Iyz], products ∫xy dm.
    pub fn scene_inertia(&self) -> [f64; 6] {
        let t = &self.tensor;
        [
            t[(0, 0)],
            t[(1, 1)],
            t[(2, 2)],
            -t[(0, 1)],
            -t[(0, 2)],
            -t[(1, 2)],
        ]
    }
}

/// The spring's force law in the scene's terms.
#[derive(Debug, Clone, PartialEq)]
pub enum ChronoSpring {
    /// A coil rate, N/m, and a preload, N.
    Linear {
        /// k, N/m.
        rate_n_per_m: f64,
        /// P, N (pushing apart).
        preload_n: f64,
    },
    /// Deflection (compression +, m) against force (pushing apart, N), rising.
    Table {
        /// δ = −x, ascending.
        deflection_m: Vec<f64>,
        /// P − f(x).
        force_n: Vec<f64>,
    },
}

/// The shock's law in the scene's terms.
#[derive(Debug, Clone, PartialEq)]
pub enum ChronoShock {
    /// c, N·s/m.
    Linear(f64),
    /// Compression (bump) and extension (rebound) branches: speeds rising
    /// from 0 (origin left out), forces ≥ 0.
    Table {
        /// Bump (compression) speeds, m/s, and forces, N.
        bump: (Vec<f64>, Vec<f64>),
        /// Rebound (extension) speeds, m/s, and forces, N.
        rebound: (Vec<f64>, Vec<f64>),
    },
}

/// What the importer takes from the file.
#[derive(Debug, Clone)]
pub struct ChronoSuspension {
    /// The hardpoints (and the parts' centres of mass as `*_com` points),
    /// ISO 8855 axes, metres, Chrono's origin.
    pub table: SourceTable,
    /// The file's `Name`.
    pub name: String,
    /// Whether the inertias were in the vehicle frame (`"Vehicle-Frame Inertia"`).
    pub vehicle_frame_inertia: bool,
    /// Lower and upper arm.
    pub lower_arm: ChronoPart,
    /// The upper arm.
    pub upper_arm: ChronoPart,
    /// The upright and the spindle, each as the file gives it.
    pub upright: ChronoPart,
    /// The spindle, its spin moment left out.
    pub spindle: ChronoPart,
    /// The spin axis (outboard, unit).
    pub spin_axis: [f64; 3],
    /// The spring's free length, m.
    pub free_length_m: f64,
    /// The spring's law.
    pub spring: ChronoSpring,
    /// The shock's law.
    pub shock: ChronoShock,
    /// Static camber and toe, degrees.
    pub camber_toe_deg: [f64; 2],
    /// What the reading noticed (stops, bushings, a tie rod body), one line each.
    pub notes: Vec<String>,
    /// What it had to change (an unphysical inertia), one line each.
    pub warnings: Vec<String>,
}

/// The stems under which the parts' centres of mass travel through
/// [`super::convert`] with the hardpoints (the same frame, ground and mirror).
pub const COM_STEMS: [&str; 3] = ["lower_arm_com", "upper_arm_com", "upright_com"];

/// Distance of `spindle_inner` inboard of the wheel centre along the spin axis, m.
pub const SPINDLE_INNER_OFFSET_M: f64 = 0.1;

struct Reader<'a> {
    file: &'a str,
    text: &'a str,
}

impl Reader<'_> {
    fn error(&self, field: &str, problem: impl Into<String>) -> ImportError {
        ImportError::new(self.file, self.line_of(field), field, problem)
    }

    /// The line of `Block.Key` in the text: the first `"Key"` after `"Block"`.
    fn line_of(&self, field: &str) -> Option<usize> {
        let mut at = 0;
        for part in field.split('.') {
            at += self.text[at..].find(&format!("\"{part}\""))?;
        }
        Some(self.text[..at].matches('\n').count() + 1)
    }

    fn get<'v>(&self, v: &'v Value, path: &str) -> Result<&'v Value, ImportError> {
        let mut cur = v;
        for part in path.split('.') {
            cur = cur
                .get(part)
                .ok_or_else(|| self.error(path, "missing (Chrono's DoubleWishbone needs it)"))?;
        }
        Ok(cur)
    }

    fn number(&self, v: &Value, path: &str) -> Result<f64, ImportError> {
        match self.get(v, path)?.as_f64() {
            Some(x) if x.is_finite() => Ok(x),
            _ => Err(self.error(path, "must be a number")),
        }
    }

    fn positive(&self, v: &Value, path: &str) -> Result<f64, ImportError> {
        let x = self.number(v, path)?;
        if x > 0.0 {
            Ok(x)
        } else {
            Err(self.error(path, format!("must be > 0, got {x}")))
        }
    }

    fn vec3(&self, v: &Value, path: &str) -> Result<[f64; 3], ImportError> {
        let a = self.get(v, path)?.as_array();
        match a.map(|a| a.iter().map(Value::as_f64).collect::<Option<Vec<f64>>>()) {
            Some(Some(x)) if x.len() == 3 && x.iter().all(|c| c.is_finite()) => {
                Ok([x[0], x[1], x[2]])
            }
            _ => Err(self.error(path, "must be three numbers [x, y, z]")),
        }
    }

    fn pairs(&self, v: &Value, path: &str) -> Result<Vec<(f64, f64)>, ImportError> {
        let rows = self
            .get(v, path)?
            .as_array()
            .ok_or_else(|| self.error(path, "must be a list of [x, f] pairs"))?;
        let mut out = Vec::with_capacity(rows.len());
        for (i, r) in rows.iter().enumerate() {
            match r.as_array().map(|p| {
                (
                    p.len(),
                    p.first().and_then(Value::as_f64),
                    p.get(1).and_then(Value::as_f64),
                )
            }) {
                Some((2, Some(x), Some(f))) if x.is_finite() && f.is_finite() => out.push((x, f)),
                _ => {
                    return Err(
                        self.error(path, format!("row {i} must be a pair of numbers [x, f]"))
                    );
                }
            }
        }
        if out.len() < 2 {
            return Err(self.error(path, format!("needs at least two rows, got {}", out.len())));
        }
        if let Some(i) = (1..out.len()).find(|&i| out[i].0 <= out[i - 1].0) {
            return Err(self.error(
                path,
                format!(
                    "not monotonic: row {i}'s first entry ({}) must be greater than row {}'s ({})",
                    out[i].0,
                    i - 1,
                    out[i - 1].0
                ),
            ));
        }
        Ok(out)
    }

    fn moments(&self, v: &Value, block: &str) -> Result<(Matrix3<f64>, String), ImportError> {
        let m = self.vec3(v, &format!("{block}.Moments of Inertia"))?;
        let p = self.vec3(v, &format!("{block}.Products of Inertia"))?;
        if let Some(i) = m.iter().position(|x| *x < 0.0) {
            return Err(self.error(
                &format!("{block}.Moments of Inertia"),
                format!("entry {i} is negative ({})", m[i]),
            ));
        }
        Ok((
            Matrix3::new(m[0], p[0], p[1], p[0], m[1], p[2], p[1], p[2], m[2]),
            block.to_string(),
        ))
    }
}

/// An arm's centroidal frame as `ChDoubleWishbone::InitializeSide` builds
/// it: columns x = (F − B)/|F − B|, z = the unit normal of (B − U) × (F − U),
/// y = z × x.
pub fn arm_frame(front: [f64; 3], back: [f64; 3], upright: [f64; 3]) -> Option<Matrix3<f64>> {
    let (f, b, u) = (Point::from(front), Point::from(back), Point::from(upright));
    let w = (b - u).cross(&(f - u));
    let x = f - b;
    if w.norm() < 1e-9 || x.norm() < 1e-9 {
        return None;
    }
    let (w, x) = (w.normalize(), x.normalize());
    let y = w.cross(&x);
    Some(Matrix3::from_columns(&[x, y, w]))
}

fn rot_x(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

fn rot_z(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// Reads a Chrono `DoubleWishbone` JSON file.
pub fn read(file: &str, text: &str) -> Result<ChronoSuspension, ImportError> {
    let r = Reader { file, text };
    let d: Value = serde_json::from_str(text).map_err(|e| {
        ImportError::new(
            file,
            Some(e.line()),
            "",
            format!("not valid JSON: {e} (Chrono's JSON has no comments outside strings here)"),
        )
    })?;
    match d.get("Template").and_then(Value::as_str) {
        Some("DoubleWishbone") => {}
        Some(other) => {
            return Err(r.error(
                "Template",
                format!("is `{other}`: only Chrono's `DoubleWishbone` suspension is read (not DoubleWishboneReduced, MacPhersonStrut, …)"),
            ));
        }
        None => {
            return Err(r.error(
                "Template",
                "missing: not a Chrono suspension file (want \"Template\": \"DoubleWishbone\")",
            ));
        }
    }
    let vehicle_frame_inertia = match d.get("Vehicle-Frame Inertia") {
        None => false,
        Some(v) => v
            .as_bool()
            .ok_or_else(|| r.error("Vehicle-Frame Inertia", "must be true or false"))?,
    };
    let degrees = |k: &str| -> Result<f64, ImportError> {
        match d.get(k) {
            None => Ok(0.0),
            Some(_) => r.number(&d, k),
        }
    };
    let camber_toe_deg = [degrees("Camber Angle (deg)")?, degrees("Toe Angle (deg)")?];
    let mut notes = Vec::new();
    let mut table = SourceTable::new(file);
    let mut point = |stem: &'static str, path: &str| -> Result<[f64; 3], ImportError> {
        let xyz = r.vec3(&d, path)?;
        table.points.insert(
            stem,
            (
                SourcePoint {
                    name: path.to_string(),
                    line: r.line_of(path).unwrap_or(0),
                    xyz,
                },
                Side::Left,
            ),
        );
        Ok(xyz)
    };
    let lf = point("lca_front", "Lower Control Arm.Location Chassis Front")?;
    let lb = point("lca_rear", "Lower Control Arm.Location Chassis Back")?;
    let lu = point("lca_outer", "Lower Control Arm.Location Upright")?;
    let uf = point("uca_front", "Upper Control Arm.Location Chassis Front")?;
    let ub = point("uca_rear", "Upper Control Arm.Location Chassis Back")?;
    let uu = point("uca_outer", "Upper Control Arm.Location Upright")?;
    point("tierod_inner", "Tierod.Location Chassis")?;
    point("tierod_outer", "Tierod.Location Upright")?;
    point("spring_upper", "Spring.Location Chassis")?;
    let spring_seat = point("spring_lower", "Spring.Location Arm")?;
    point("damper_upper", "Shock.Location Chassis")?;
    let shock_seat = point("damper_lower", "Shock.Location Arm")?;
    let wc = point("wheel_center", "Spindle.COM")?;
    point("lower_arm_com", "Lower Control Arm.COM")?;
    point("upper_arm_com", "Upper Control Arm.COM")?;
    let upright_com = point("upright_com", "Upright.COM")?;
    if spring_seat != shock_seat {
        notes.push("the spring and the shock sit at different points of the arm".into());
    }
    // the spin axis from camber and toe, as Chrono turns the spindle
    let [camber, toe] = camber_toe_deg.map(f64::to_radians);
    let spindle_rot = rot_z(-toe) * rot_x(-camber);
    let axis = spindle_rot.column(1).into_owned();
    let inner = Point::from(wc) - axis * SPINDLE_INNER_OFFSET_M;
    table.points.insert(
        "spindle_inner",
        (
            SourcePoint {
                name: format!(
                    "Spindle.COM less {SPINDLE_INNER_OFFSET_M} m along the spin axis (camber, toe)"
                ),
                line: r.line_of("Spindle.COM").unwrap_or(0),
                xyz: [inner.x, inner.y, inner.z],
            },
            Side::Left,
        ),
    );
    table.camber_deg = Some((
        camber_toe_deg[0],
        r.line_of("Camber Angle (deg)").unwrap_or(0),
    ));
    table.toe_deg = Some((camber_toe_deg[1], r.line_of("Toe Angle (deg)").unwrap_or(0)));
    // the parts
    let arm = |block: &str,
               f: [f64; 3],
               b: [f64; 3],
               u: [f64; 3]|
     -> Result<(ChronoPart, Option<String>), ImportError> {
        let mass_kg = r.positive(&d, &format!("{block}.Mass"))?;
        let com_m = r.vec3(&d, &format!("{block}.COM"))?;
        let (j, _) = r.moments(&d, block)?;
        let tensor = if vehicle_frame_inertia {
            j
        } else {
            let rot = arm_frame(f, b, u).ok_or_else(|| {
                r.error(
                    &format!("{block}.Location Upright"),
                    "the arm's three points are on a line: its frame (and inertia) is undefined",
                )
            })?;
            rot * j * rot.transpose()
        };
        let (tensor, note) = physical(block, tensor);
        Ok((
            ChronoPart {
                mass_kg,
                com_m,
                tensor,
            },
            note,
        ))
    };
    let mut warnings = Vec::new();
    let (lower_arm, w) = arm("Lower Control Arm", lf, lb, lu)?;
    warnings.extend(w);
    let (upper_arm, w) = arm("Upper Control Arm", uf, ub, uu)?;
    warnings.extend(w);
    let (upright_j, _) = r.moments(&d, "Upright")?;
    let (upright_j, w) = physical("Upright", upright_j);
    warnings.extend(w);
    let upright = ChronoPart {
        mass_kg: r.positive(&d, "Upright.Mass")?,
        com_m: upright_com,
        tensor: upright_j,
    };
    let spindle_moments = r.vec3(&d, "Spindle.Inertia")?;
    if let Some(i) = spindle_moments.iter().position(|x| *x < 0.0) {
        return Err(r.error("Spindle.Inertia", format!("entry {i} is negative")));
    }
    // the spindle's diagonal inertia turned into the vehicle frame, less its spin moment
    let diag = Matrix3::from_diagonal(&nalgebra::Vector3::new(
        spindle_moments[0],
        0.0,
        spindle_moments[2],
    ));
    let spindle = ChronoPart {
        mass_kg: r.positive(&d, "Spindle.Mass")?,
        com_m: wc,
        tensor: spindle_rot * diag * spindle_rot.transpose(),
    };
    // the spring
    let spring_block = r.get(&d, "Spring")?;
    let preload_n = match spring_block.get("Preload") {
        None => 0.0,
        Some(_) => r.number(&d, "Spring.Preload")?,
    };
    let free_length_m = r.positive(&d, "Spring.Free Length")?;
    let spring = if spring_block.get("Spring Curve Data").is_some() {
        let pairs = r.pairs(&d, "Spring.Spring Curve Data")?;
        // δ = −x ascending: the rows reversed
        let deflection_m: Vec<f64> = pairs.iter().rev().map(|(x, _)| -x).collect();
        let force_n: Vec<f64> = pairs.iter().rev().map(|(_, f)| preload_n - f).collect();
        if let Some(i) = (1..force_n.len()).find(|&i| force_n[i] <= force_n[i - 1]) {
            return Err(r.error(
                "Spring.Spring Curve Data",
                format!(
                    "the force must rise with the compression: {} N at {} m compression is not above {} N",
                    force_n[i],
                    deflection_m[i],
                    force_n[i - 1]
                ),
            ));
        }
        ChronoSpring::Table {
            deflection_m,
            force_n,
        }
    } else if spring_block.get("Spring Coefficient").is_some() {
        ChronoSpring::Linear {
            rate_n_per_m: r.positive(&d, "Spring.Spring Coefficient")?,
            preload_n,
        }
    } else {
        return Err(r.error(
            "Spring",
            "has neither `Spring Coefficient` nor `Spring Curve Data` (a `Map Data` spring is not read)",
        ));
    };
    if spring_block.get("Minimum Length").is_some() || spring_block.get("Maximum Length").is_some()
    {
        notes.push(format!(
            "Chrono's spring bistops (Minimum Length {} m, Maximum Length {} m) are not imported: the scene's [stops] act on the damper's travel",
            spring_block.get("Minimum Length").and_then(Value::as_f64).map_or("–".into(), |v| v.to_string()),
            spring_block.get("Maximum Length").and_then(Value::as_f64).map_or("–".into(), |v| v.to_string()),
        ));
    }
    // the shock
    let shock_block = r.get(&d, "Shock")?;
    let shock = if shock_block.get("Damping Curve Data").is_some() {
        let pairs = r.pairs(&d, "Shock.Damping Curve Data")?;
        // force pushing apart −f(L̇): compression (L̇ < 0) pushes apart
        let mut bump = (Vec::new(), Vec::new());
        let mut rebound = (Vec::new(), Vec::new());
        for &(v, f) in &pairs {
            if v < 0.0 {
                bump.0.insert(0, -v);
                bump.1.insert(0, -f);
            } else if v > 0.0 {
                rebound.0.push(v);
                rebound.1.push(f);
            }
        }
        for (what, (_, forces)) in [("compression", &bump), ("extension", &rebound)] {
            if forces.is_empty() || forces.iter().any(|f| *f < 0.0) || forces[0] <= 0.0 {
                return Err(r.error(
                    "Shock.Damping Curve Data",
                    format!("the {what} branch must have speeds on its side of 0 and forces that resist the motion"),
                ));
            }
        }
        ChronoShock::Table { bump, rebound }
    } else if shock_block.get("Degressivity Compression").is_some()
        || shock_block.get("Map Data").is_some()
    {
        return Err(r.error(
            "Shock",
            "a degressive or map shock is not read: give `Damping Coefficient` or `Damping Curve Data`",
        ));
    } else {
        let c = r.number(&d, "Shock.Damping Coefficient")?;
        if c < 0.0 {
            return Err(r.error("Shock.Damping Coefficient", format!("must be ≥ 0, got {c}")));
        }
        ChronoShock::Linear(c)
    };
    if shock_block.get("Spring Coefficient").is_some()
        || shock_block.get("Spring Curve Data").is_some()
    {
        notes.push("the shock's own spring is not imported".into());
    }
    for (block, what) in [
        ("Upper Control Arm", "Bushing Data"),
        ("Lower Control Arm", "Bushing Data"),
        ("Tierod", "Bushing Data"),
    ] {
        if d.get(block).and_then(|b| b.get(what)).is_some() {
            notes.push(format!(
                "{block}'s bushings are not imported: the scene's joints are rigid"
            ));
        }
    }
    if d.get("Tierod").and_then(|t| t.get("Mass")).is_some() {
        notes.push(
            "the tie rod's mass is not imported: the scene's tie rod is a massless link".into(),
        );
    }
    Ok(ChronoSuspension {
        table,
        name: d
            .get("Name")
            .and_then(Value::as_str)
            .unwrap_or("")
            .to_string(),
        vehicle_frame_inertia,
        lower_arm,
        upper_arm,
        upright,
        spindle,
        spin_axis: [axis.x, axis.y, axis.z],
        free_length_m,
        spring,
        shock,
        camber_toe_deg,
        notes,
        warnings,
    })
}

/// A tensor that breaks the triangle inequality (Iₖ > Iᵢ + Iⱼ of its
/// principal moments, which no body has: Chrono does not check) made
/// physical by raising the two smaller moments by half the excess each (to
/// the flat-body limit Iₖ = Iᵢ + Iⱼ), about the same principal axes; the
/// note says what changed. A physical tensor comes back as it is.
pub fn physical(block: &str, tensor: Matrix3<f64>) -> (Matrix3<f64>, Option<String>) {
    let eig = nalgebra::SymmetricEigen::new(tensor);
    let mut order = [0usize, 1, 2];
    order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
    let l = order.map(|i| eig.eigenvalues[i]);
    let excess = l[2] - l[0] - l[1];
    if excess <= 1e-12 * l[2].abs() {
        return (tensor, None);
    }
    let mut raised = eig.eigenvalues;
    raised[order[0]] += excess / 2.0;
    raised[order[1]] += excess / 2.0;
    let fixed = eig.eigenvectors * Matrix3::from_diagonal(&raised) * eig.eigenvectors.transpose();
    let note = format!(
        "{block}: Chrono's inertia breaks the triangle inequality (principal moments {:.6}, {:.6}, {:.6} kg·m²: the largest exceeds the sum of the others, which no body can); the two smaller are raised by half the excess each, to {:.6} and {:.6} kg·m² (the flat-body limit)",
        l[0],
        l[1],
        l[2],
        l[0] + excess / 2.0,
        l[1] + excess / 2.0
    );
    (0.5 * (fixed + fixed.transpose()), Some(note))
}

/// Combines parts about their common centre of mass (parallel-axis
/// theorem): mass, centre, tensor.
pub fn combine(parts: &[ChronoPart]) -> ChronoPart {
    let mass_kg: f64 = parts.iter().map(|p| p.mass_kg).sum();
    let mut c = Point::zeros();
    for p in parts {
        c += Point::from(p.com_m) * p.mass_kg;
    }
    c /= mass_kg;
    let mut tensor = Matrix3::zeros();
    for p in parts {
        let r = Point::from(p.com_m) - c;
        tensor += p.tensor + (Matrix3::identity() * r.dot(&r) - r * r.transpose()) * p.mass_kg;
    }
    ChronoPart {
        mass_kg,
        com_m: [c.x, c.y, c.z],
        tensor,
    }
}
