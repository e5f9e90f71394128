//! The one error type of scene input: which file, which key, what is wrong.

/// A scene that cannot be used. Its message reads
/// `FILE: KEY: PROBLEM`, e.g. `scenes/x.toml: quarter_car.body_mass_kg: must be > 0, got -750`.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneError {
    /// The scene file (or `<embedded thesis.toml>`).
    pub file: String,
    /// The dotted key path, empty for the whole file.
    pub key: String,
    /// The violated constraint.
    pub problem: String,
}

impl std::fmt::Display for SceneError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.key.is_empty() {
            write!(f, "{}: {}", self.file, self.problem)
        } else {
            // a key attributed to a `--set` is already dotted, and the
            // assignment it names is shown as typed
            let key = if self.key.starts_with("--set ") {
                self.key.clone()
            } else {
                dotted_key(&self.key)
            };
            write!(f, "{}: {}: {}", self.file, key, self.problem)
        }
    }
}

/// A key path as `--set` takes it: array indices as dotted parts,
/// `elements[0].divisions` → `elements.0.divisions`.
pub fn dotted_key(key: &str) -> String {
    let mut out = String::with_capacity(key.len());
    let mut chars = key.chars().peekable();
    while let Some(ch) = chars.next() {
        match ch {
            '[' => {
                let mut index = String::new();
                while let Some(d) = chars.next_if(char::is_ascii_digit) {
                    index.push(d);
                }
                if chars.next_if_eq(&']').is_some() && !index.is_empty() {
                    out.push('.');
                    out.push_str(&index);
                } else {
                    out.push('[');
                    out.push_str(&index);
                }
            }
            c => out.push(c),
        }
    }
    out
}

impl std::error::Error for SceneError {}

/// Builds [`SceneError`]s for one file and checks common constraints.
#[derive(Debug, Clone)]
pub struct Checker {
    /// The file errors name.
    pub file: String,
}

impl Checker {
    /// An error at `key`.
    pub fn error(&self, key: &str, problem: impl Into<String>) -> SceneError {
        SceneError {
            file: self.file.clone(),
            key: key.into(),
            problem: problem.into(),
        }
    }

    /// `value` must be finite.
    pub fn finite(&self, key: &str, value: f64) -> Result<f64, SceneError> {
        if value.is_finite() {
            Ok(value)
        } else {
            Err(self.error(key, format!("must be a finite number, got {value}")))
        }
    }

    /// `value` must be finite and > 0.
    pub fn positive(&self, key: &str, value: f64) -> Result<f64, SceneError> {
        if self.finite(key, value)? > 0.0 {
            Ok(value)
        } else {
            Err(self.error(key, format!("must be > 0, got {value}")))
        }
    }

    /// `value` must be finite and ≥ 0.
    pub fn non_negative(&self, key: &str, value: f64) -> Result<f64, SceneError> {
        if self.finite(key, value)? >= 0.0 {
            Ok(value)
        } else {
            Err(self.error(key, format!("must be ≥ 0, got {value}")))
        }
    }

    /// `value` must lie in `[lo, hi]`.
    pub fn within(&self, key: &str, value: f64, lo: f64, hi: f64) -> Result<f64, SceneError> {
        let v = self.finite(key, value)?;
        if (lo..=hi).contains(&v) {
            Ok(v)
        } else {
            Err(self.error(key, format!("must lie in [{lo}, {hi}], got {v}")))
        }
    }

    /// `value` must be finite; converted from degrees to radians, within ±`max_deg`.
    pub fn angle_deg(&self, key: &str, value: f64, max_deg: f64) -> Result<f64, SceneError> {
        Ok(self.within(key, value, -max_deg, max_deg)?.to_radians())
    }

    /// A whole count in `[lo, hi]`.
    pub fn count(&self, key: &str, value: i64, lo: i64, hi: i64) -> Result<usize, SceneError> {
        if (lo..=hi).contains(&value) {
            Ok(value as usize)
        } else {
            Err(self.error(
                key,
                format!("must be a whole number in [{lo}, {hi}], got {value}"),
            ))
        }
    }

    /// A finite point.
    pub fn point(&self, key: &str, p: [f64; 2]) -> Result<[f64; 2], SceneError> {
        self.finite(&format!("{key}[0]"), p[0])?;
        self.finite(&format!("{key}[1]"), p[1])?;
        Ok(p)
    }
}
