//! `--vary KEY=START:STOP[:N]`: the axes of a design study. A key is any
//! numeric dotted scene key (the keys `--set` takes, checked the same way:
//! the start value is applied to the parsed scene and the scene validated),
//! the range START < STOP, and N ≥ 1 points for a grid; a Latin hypercube
//! (`--lhs N`) gives the count once for all axes.

use crate::scene::load::from_table;
use crate::scene::overrides;

/// One varied scene key.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// The dotted scene key, e.g. `quarter_car.spring_rate_n_per_m`.
    pub key: String,
    /// Lower end of the range.
    pub start: f64,
    /// Upper end of the range.
    pub stop: f64,
    /// Grid points (ends included); `None` in a Latin hypercube.
    pub points: Option<usize>,
    /// The key holds a whole number in the scene (values are rounded).
    pub integer: bool,
}

impl Axis {
    /// The text of the axis as given (canonical, for the sweep hash).
    pub fn canonical(&self) -> String {
        match self.points {
            Some(n) => format!("{}={:e}:{:e}:{n}", self.key, self.start, self.stop),
            None => format!("{}={:e}:{:e}", self.key, self.start, self.stop),
        }
    }

    /// The override `key=value` for `value` (rounded for whole-number keys).
    pub fn assignment(&self, value: f64) -> String {
        if self.integer {
            format!("{}={}", self.key, value.round() as i64)
        } else {
            format!("{}={value:?}", self.key)
        }
    }

    /// The value a variant stores for `value`: rounded for whole-number keys.
    pub fn stored(&self, value: f64) -> f64 {
        if self.integer { value.round() } else { value }
    }
}

/// Parses `KEY=START:STOP:N` (`lhs` false) or `KEY=START:STOP` (`lhs` true).
pub fn parse_axis(text: &str, lhs: bool) -> Result<Axis, String> {
    let bad = |problem: String| format!("--vary `{text}`: {problem}");
    let (key, range) = text
        .split_once('=')
        .ok_or_else(|| bad("expected KEY=START:STOP:N".into()))?;
    let key = key.trim();
    if key.is_empty() || key.split('.').any(|k| k.is_empty()) {
        return Err(bad(format!("`{key}` is not a dotted key path")));
    }
    let parts: Vec<&str> = range.split(':').map(str::trim).collect();
    let expected = if lhs {
        "KEY=START:STOP (with --lhs)"
    } else {
        "KEY=START:STOP:N"
    };
    if parts.len() != if lhs { 2 } else { 3 } {
        return Err(bad(format!("expected {expected}")));
    }
    let number = |what: &str, s: &str| -> Result<f64, String> {
        s.parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| bad(format!("{what} `{s}` is not a finite number")))
    };
    let start = number("START", parts[0])?;
    let stop = number("STOP", parts[1])?;
    if stop <= start {
        return Err(bad(format!(
            "empty range: STOP ({stop}) must be greater than START ({start})"
        )));
    }
    let points = if lhs {
        None
    } else {
        let n: usize = parts[2]
            .parse()
            .map_err(|_| bad(format!("N `{}` is not a whole number", parts[2])))?;
        if n == 0 {
            return Err(bad("N = 0: a grid axis needs at least one point".into()));
        }
        Some(n)
    };
    Ok(Axis {
        key: key.to_string(),
        start,
        stop,
        points,
        integer: false,
    })
}

/// The value at dotted `key` of `table`, if it is there.
pub fn lookup<'a>(table: &'a toml::Table, key: &str) -> Option<&'a toml::Value> {
    let mut parts = key.split('.');
    let mut here = table.get(parts.next()?)?;
    for p in parts {
        here = match here {
            toml::Value::Table(t) => t.get(p)?,
            toml::Value::Array(a) => a.get(p.parse::<usize>().ok()?)?,
            _ => return None,
        };
    }
    Some(here)
}

/// Checks `axis` against the parsed base scene `table` (named `file`): the
/// key must hold a number there (or be accepted as one when set), and the
/// scene must know the key: setting START and STOP must not fail as an
/// unknown key or a wrong type. Marks whole-number keys.
pub fn check_axis(file: &str, table: &toml::Table, axis: &mut Axis) -> Result<(), String> {
    let ends = [axis.start, axis.stop];
    axis.integer = check_key("--vary", file, table, &axis.key, &ends)?;
    Ok(())
}

/// Checks that dotted `key` of the parsed scene `table` (named `file`) is a
/// numeric key the scene knows: it holds a number there or is absent, and
/// setting it to each of `values` fails neither as an unknown key nor as a
/// wrong type (a value out of its valid range is not refused here). Errors
/// read `FLAG KEY: problem`; `Ok(true)` for a whole-number key.
pub fn check_key(
    flag: &str,
    file: &str,
    table: &toml::Table,
    key: &str,
    values: &[f64],
) -> Result<bool, String> {
    let bad = |problem: String| format!("{flag} {key}: {problem}");
    let integer = match lookup(table, key) {
        Some(toml::Value::Integer(_)) => true,
        Some(toml::Value::Float(_)) | None => false,
        Some(other) => {
            return Err(bad(format!(
                "the scene value is a {}, not a number",
                other.type_str()
            )));
        }
    };
    for &v in values {
        let assignment = if integer {
            format!("{key}={}", v.round() as i64)
        } else {
            format!("{key}={v:?}")
        };
        let mut t = table.clone();
        overrides::apply(&mut t, &assignment).map_err(|e| bad(e.to_string()))?;
        if let Err(e) = from_table(file, t) {
            // An unknown key or one that is not a number is refused; a value
            // out of its valid range is a failing variant (a row with its error).
            let related =
                e.key == key || e.key.is_empty() || key.starts_with(&format!("{}.", e.key));
            let shape = e.problem.starts_with("unknown field")
                || e.problem.starts_with("invalid type")
                || e.problem.contains("not a table or array")
                || e.problem.contains("is not an index");
            if related && shape {
                return Err(bad(e.to_string()));
            }
        }
    }
    Ok(integer)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_grid_and_lhs_axes() {
        let a = parse_axis("quarter_car.spring_rate_n_per_m=2e5:4e5:3", false).unwrap();
        assert_eq!((a.start, a.stop, a.points), (2e5, 4e5, Some(3)));
        let b = parse_axis("damping.ratio=0.1:0.4", true).unwrap();
        assert_eq!(b.points, None);
    }

    #[test]
    fn refuses_bad_axes_naming_them() {
        for (text, lhs, needle) in [
            ("k=1:2:0", false, "N = 0"),
            ("k=2:2:3", false, "empty range"),
            ("k=3:2:3", false, "empty range"),
            ("k=a:2:3", false, "START `a`"),
            ("k=1:2", false, "KEY=START:STOP:N"),
            ("k=1:2:3", true, "--lhs"),
            ("k", false, "KEY=START:STOP:N"),
            ("k=1:2:x", false, "N `x`"),
        ] {
            let e = parse_axis(text, lhs).unwrap_err();
            assert!(e.contains(needle) && e.contains(text), "{text}: {e}");
        }
    }
}
