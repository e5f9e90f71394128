//! `--free KEY=MIN:MAX`: a scene key the optimiser may move, within its
//! bounds. KEY is any real-valued dotted scene key `--set` takes
//! (`hardpoints.uca_front_m.2`, `quarter_car.spring_rate_n_per_m`), checked
//! against the scene as `sweep --vary` checks its keys; it starts from the
//! scene's own value, which must lie within the bounds.

use crate::sweep::link::number_at;
use crate::sweep::spec::check_key;

/// One free key.
#[derive(Debug, Clone, PartialEq)]
pub struct Free {
    /// The dotted key.
    pub key: String,
    /// Lower bound.
    pub min: f64,
    /// Upper bound.
    pub max: f64,
    /// The scene's value (set by [`resolve`]).
    pub start: f64,
}

impl Free {
    /// Decimals a value of this key is written with: six significant digits
    /// of its range (0.01 µm for a 40 mm range of a point in metres).
    pub fn decimals(&self) -> usize {
        let span = self.max - self.min;
        (6 - span.log10().floor() as i64).clamp(0, 15) as usize
    }

    /// `x` rounded to [`Self::decimals`] and kept within the bounds: the
    /// value the optimum is reported and written with.
    pub fn tidy(&self, x: f64) -> f64 {
        let d = self.decimals();
        let t: f64 = format!("{x:.d$}").parse().expect("a formatted number");
        t.clamp(self.min, self.max)
    }
}

/// Parses `KEY=MIN:MAX`.
pub fn parse_free(text: &str) -> Result<Free, String> {
    let bad = |problem: String| format!("--free `{text}`: {problem}");
    let (key, range) = text
        .split_once('=')
        .ok_or_else(|| bad("expected KEY=MIN:MAX".into()))?;
    let key = key.trim();
    if key.is_empty() || key.split('.').any(|k| k.is_empty()) {
        return Err(bad(format!("`{key}` is not a dotted key path")));
    }
    let (lo, hi) = range
        .split_once(':')
        .ok_or_else(|| bad("expected KEY=MIN:MAX".into()))?;
    let number = |what: &str, s: &str| {
        s.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| bad(format!("{what} `{}` is not a finite number", s.trim())))
    };
    let (min, max) = (number("MIN", lo)?, number("MAX", hi)?);
    if min >= max {
        return Err(bad(format!("MIN ({min}) must be less than MAX ({max})")));
    }
    Ok(Free {
        key: key.into(),
        min,
        max,
        start: f64::NAN,
    })
}

/// Checks the free keys against the parsed scene `table` (named `file`):
/// each a real-valued key the scene holds, given once, its scene value
/// within its bounds (which becomes its start).
pub fn resolve(file: &str, table: &toml::Table, free: &mut [Free]) -> Result<(), String> {
    for i in 0..free.len() {
        let (before, rest) = free.split_at_mut(i);
        let f = &mut rest[0];
        let bad = |problem: String| format!("--free {}: {problem}", f.key);
        if before.iter().any(|b| b.key == f.key) {
            return Err(bad("the key is given twice".into()));
        }
        if check_key("--free", file, table, &f.key, &[f.min, f.max])? {
            return Err(bad(format!(
                "the scene writes it as a whole number ({}): write it with a decimal point (e.g. {}.0) to let it move",
                number_at(table, &f.key).unwrap_or(0.0),
                number_at(table, &f.key).unwrap_or(0.0)
            )));
        }
        let start = number_at(table, &f.key).ok_or_else(|| {
            bad(format!(
                "the scene does not give this key: set its start value with --set {}=VALUE",
                f.key
            ))
        })?;
        if !(f.min..=f.max).contains(&start) {
            return Err(bad(format!(
                "the scene's value {start} lies outside MIN:MAX = {}:{}; the optimiser starts from the scene",
                f.min, f.max
            )));
        }
        f.start = start;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_checks_free_keys() {
        let f = parse_free("hardpoints.uca_front_m.2=0.48:0.52").unwrap();
        assert_eq!((f.min, f.max), (0.48, 0.52));
        assert_eq!(f.decimals(), 8);
        assert_eq!(f.tidy(0.4912345678), 0.49123457);
        assert_eq!(f.tidy(0.6), 0.52);
        for (text, needle) in [
            ("k=2:1", "MIN (2) must be less than MAX (1)"),
            ("k=1:1", "must be less than"),
            ("k=a:1", "MIN `a`"),
            ("k=1", "KEY=MIN:MAX"),
            ("=1:2", "not a dotted key path"),
        ] {
            let e = parse_free(text).unwrap_err();
            assert!(e.contains(needle) && e.contains(text), "{text}: {e}");
        }
        let table: toml::Table = crate::scene::THESIS_SCENE.parse().unwrap();
        let check = |text: &str| {
            let mut f = vec![parse_free(text).unwrap()];
            resolve("t", &table, &mut f).map(|_| f[0].start)
        };
        assert_eq!(check("hardpoints.uca_front_m.2=0.4:0.6"), Ok(0.51384));
        for (text, needle) in [
            ("hardpoints.uca_frnt_m.2=0.4:0.6", "uca_frnt_m"),
            ("hardpoints.uca_front_m.5=0.4:0.6", "out of range"),
            ("hardpoints.uca_front_m.2=0.6:0.7", "outside MIN:MAX"),
            ("links.elements_per_arm=1:4", "whole number"),
            ("title=1:2", "not a number"),
            ("hardpoints.spring_arm=1:2", "not a number"),
        ] {
            let e = check(text).unwrap_err();
            assert!(e.contains(needle) && e.contains("--free"), "{text}: {e}");
        }
    }
}
