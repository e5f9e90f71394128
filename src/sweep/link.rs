//! `--link KEY=SOURCE[+OFFSET]`: a scene key that follows another, so that
//! a pivot axis or a whole point moves as one in a sweep (`--vary`) or an
//! optimisation (`--free`). The linked key takes SOURCE's value in the
//! variant plus OFFSET; without OFFSET the offset is the one the two keys
//! have in the base scene (`KEY − SOURCE` there), so the pair keeps its
//! design relation: `--link hardpoints.uca_rear_m.2=hardpoints.uca_front_m.2`
//! raises the upper arm's rear pivot with its front one, the axis' slope
//! unchanged. Links apply in the order given, after the varied values, so a
//! link may follow a key linked before it.

use super::spec::{check_key, lookup};
use crate::scene::overrides;

/// One linked key.
#[derive(Debug, Clone, PartialEq)]
pub struct Link {
    /// The dotted key that follows.
    pub key: String,
    /// The dotted key it follows.
    pub source: String,
    /// Added to the source's value; `None` until resolved against a scene
    /// when the text gave none (see [`resolve`]).
    pub offset: Option<f64>,
}

impl Link {
    /// The text of the link (canonical, for a sweep's hash).
    pub fn canonical(&self) -> String {
        match self.offset {
            Some(o) => format!("{}={}{o:+e}", self.key, self.source),
            None => format!("{}={}", self.key, self.source),
        }
    }

    /// The resolved offset (0 before [`resolve`]).
    pub fn offset(&self) -> f64 {
        self.offset.unwrap_or(0.0)
    }
}

fn dotted(key: &str) -> bool {
    !key.is_empty() && key.split('.').all(|k| !k.is_empty())
}

/// Parses `KEY=SOURCE`, `KEY=SOURCE+OFFSET` or `KEY=SOURCE-OFFSET`.
pub fn parse_link(text: &str) -> Result<Link, String> {
    let bad = |problem: String| format!("--link `{text}`: {problem}");
    let (key, rest) = text
        .split_once('=')
        .ok_or_else(|| bad("expected KEY=SOURCE[+OFFSET]".into()))?;
    let (key, rest) = (key.trim(), rest.trim());
    if !dotted(key) {
        return Err(bad(format!("`{key}` is not a dotted key path")));
    }
    // the offset starts at the first sign after the key path (keys hold no signs)
    let (source, offset) = match rest.find(['+', '-']) {
        Some(i) => {
            let o = rest[i..].trim();
            let v = o
                .replace(' ', "")
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| bad(format!("OFFSET `{o}` is not a finite number")))?;
            (rest[..i].trim(), Some(v))
        }
        None => (rest, None),
    };
    if !dotted(source) {
        return Err(bad(format!("`{source}` is not a dotted key path")));
    }
    if source == key {
        return Err(bad("a key cannot follow itself".into()));
    }
    Ok(Link {
        key: key.into(),
        source: source.into(),
        offset,
    })
}

/// A scene number of `table` at `key`, if it holds one.
pub fn number_at(table: &toml::Table, key: &str) -> Option<f64> {
    match lookup(table, key)? {
        toml::Value::Float(v) => Some(*v),
        toml::Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

/// Checks `links` against the base scene `table` (named `file`) and the
/// keys that `driven` sets (the varied or free keys, `flag` naming them):
/// both keys of a link are real-valued keys the scene knows, the source
/// holds a number in the scene or is driven, a key is linked at most once
/// and is not driven itself, and a link without an offset gets the base
/// scene's `KEY − SOURCE` (then both must be in the scene).
pub fn resolve(
    file: &str,
    table: &toml::Table,
    driven: &[String],
    flag: &str,
    links: &mut [Link],
) -> Result<(), String> {
    for i in 0..links.len() {
        let (before, rest) = links.split_at_mut(i);
        let link = &mut rest[0];
        let bad = |problem: String| format!("--link {}: {problem}", link.key);
        if driven.contains(&link.key) {
            return Err(bad(format!(
                "the key is also given to {flag}: a key either moves freely or follows another"
            )));
        }
        if before.iter().any(|b| b.key == link.key) {
            return Err(bad("the key is linked twice".into()));
        }
        for key in [&link.key, &link.source] {
            let here = number_at(table, key).unwrap_or(0.0);
            if check_key("--link", file, table, key, &[here])? {
                return Err(bad(format!(
                    "`{key}` holds a whole number: only real-valued keys can be linked"
                )));
            }
        }
        let source_known = number_at(table, &link.source).is_some()
            || driven.contains(&link.source)
            || before.iter().any(|b| b.key == link.source);
        if !source_known {
            return Err(bad(format!(
                "`{}` is not in the scene: give its value with --set {}=VALUE",
                link.source, link.source
            )));
        }
        if link.offset.is_none() {
            match (number_at(table, &link.key), number_at(table, &link.source)) {
                // rounded to 1e-12 of the key's unit: 0.5 − 0.485 is 0.015, not 0.015000000000000013
                (Some(k), Some(s)) => link.offset = Some(((k - s) * 1e12).round() / 1e12),
                _ => {
                    return Err(bad(format!(
                        "without an OFFSET the link keeps the scene's own {} − {}, but one of them is not in the scene: write KEY=SOURCE+OFFSET",
                        link.key, link.source
                    )));
                }
            }
        }
    }
    Ok(())
}

/// Sets every linked key of `table` from its source (in order), as `--set`
/// would; returns the values set.
pub fn apply_links(table: &mut toml::Table, links: &[Link]) -> Result<Vec<f64>, String> {
    let mut out = Vec::with_capacity(links.len());
    for l in links {
        let source = number_at(table, &l.source)
            .ok_or_else(|| format!("--link {}: `{}` holds no number", l.key, l.source))?;
        let v = source + l.offset();
        overrides::apply(table, &format!("{}={v:?}", l.key))
            .map_err(|e| format!("--link {}: {e}", l.key))?;
        out.push(v);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_links_with_and_without_offsets() {
        let l = parse_link("a.b.2=a.c.2").unwrap();
        assert_eq!(
            (l.key.as_str(), l.source.as_str(), l.offset),
            ("a.b.2", "a.c.2", None)
        );
        assert_eq!(parse_link("a=b+0.01").unwrap().offset, Some(0.01));
        assert_eq!(parse_link("a = b - 2e-3").unwrap().offset, Some(-2e-3));
        for (text, needle) in [
            ("a", "KEY=SOURCE"),
            ("a=", "not a dotted key path"),
            ("a=b+x", "OFFSET `+x`"),
            ("a=a", "follow itself"),
            ("a..b=c", "not a dotted key path"),
        ] {
            let e = parse_link(text).unwrap_err();
            assert!(e.contains(needle) && e.contains(text), "{text}: {e}");
        }
    }

    #[test]
    fn a_link_keeps_the_scene_offset_and_follows_its_source() {
        let text = crate::scene::THESIS_SCENE;
        let mut table: toml::Table = text.parse().unwrap();
        let mut links = vec![
            parse_link("hardpoints.uca_rear_m.2=hardpoints.uca_front_m.2").unwrap(),
            parse_link("hardpoints.uca_outer_m.2=hardpoints.uca_rear_m.2+0.01").unwrap(),
        ];
        resolve(
            "t",
            &table,
            &["hardpoints.uca_front_m.2".into()],
            "--free",
            &mut links,
        )
        .unwrap();
        // the thesis' upper pivots are level: offset 0
        assert_eq!(links[0].offset, Some(0.0));
        overrides::apply(&mut table, "hardpoints.uca_front_m.2=0.6").unwrap();
        let set = apply_links(&mut table, &links).unwrap();
        assert_eq!(set, vec![0.6, 0.6 + 0.01]);
        assert_eq!(number_at(&table, "hardpoints.uca_rear_m.2"), Some(0.6));
        assert_eq!(number_at(&table, "hardpoints.uca_outer_m.2"), Some(0.61));
    }

    #[test]
    fn refuses_bad_links_naming_them() {
        let table: toml::Table = crate::scene::THESIS_SCENE.parse().unwrap();
        let free = vec!["hardpoints.uca_front_m.2".to_string()];
        let check = |text: &str| {
            let mut l = vec![parse_link(text).unwrap()];
            resolve("t", &table, &free, "--free", &mut l).unwrap_err()
        };
        assert!(check("hardpoints.uca_front_m.2=hardpoints.uca_rear_m.2").contains("also given"));
        assert!(check("hardpoints.nope_m.2=hardpoints.uca_front_m.2").contains("nope_m"));
        assert!(check("links.elements_per_arm=hardpoints.uca_front_m.2").contains("whole number"));
        assert!(check("title=hardpoints.uca_front_m.2").contains("not a number"));
        let mut twice = vec![
            parse_link("hardpoints.uca_rear_m.2=hardpoints.uca_front_m.2").unwrap(),
            parse_link("hardpoints.uca_rear_m.2=hardpoints.uca_front_m.2").unwrap(),
        ];
        let e = resolve("t", &table, &free, "--free", &mut twice).unwrap_err();
        assert!(e.contains("linked twice"), "{e}");
    }
}
