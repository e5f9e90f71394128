//! Reading a scene: the file (or the embedded thesis scene), `--set`
//! overrides, the template dispatch, serde with key paths, then validation.

use super::error::SceneError;
use super::{Scene, overrides, raw, raw_frame, validate, validate_frame};
use serde::de::DeserializeOwned;
use std::path::Path;

/// `scenes/thesis.toml`, built into the binary: the default scene.
pub const THESIS_SCENE: &str = include_str!("../../scenes/thesis.toml");

/// `scenes/starter/passenger_car.toml`, built into the binary: the scene
/// `wishbone init` writes, and the sections `wishbone import` fills in.
pub const PASSENGER_CAR_STARTER: &str = include_str!("../../scenes/starter/passenger_car.toml");

/// The name the embedded scene goes by in messages.
pub const EMBEDDED_NAME: &str = "<embedded scenes/thesis.toml>";

/// Loads the scene at `path` with `overrides` (`dotted.key=value`).
pub fn load(path: &Path, overrides: &[String]) -> Result<Scene, SceneError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| SceneError {
        file: file.clone(),
        key: String::new(),
        problem: format!("cannot read the scene file: {e}"),
    })?;
    parse(&file, &text, overrides)
}

/// The embedded thesis scene with `overrides`.
pub fn load_embedded_thesis(overrides: &[String]) -> Result<Scene, SceneError> {
    parse(EMBEDDED_NAME, THESIS_SCENE, overrides)
}

/// Parses scene text named `file`.
pub fn parse(file: &str, text: &str, overrides: &[String]) -> Result<Scene, SceneError> {
    from_table(file, parse_table(file, text, overrides)?)
}

/// The TOML value tree of scene text named `file`, `overrides` applied, not
/// yet validated: parse once, then [`from_table`] per variant (`wishbone sweep`).
pub fn parse_table(
    file: &str,
    text: &str,
    overrides: &[String],
) -> Result<toml::Table, SceneError> {
    let error = |key: &str, problem: String| SceneError {
        file: file.into(),
        key: key.into(),
        problem,
    };
    let mut table: toml::Table = text.parse().map_err(|e: toml::de::Error| {
        let place = e
            .span()
            .map(|s| line_col(text, s.start))
            .map(|(l, c)| format!(" at line {l}, column {c}"))
            .unwrap_or_default();
        error("", format!("not valid TOML{place}: {}", e.message()))
    })?;
    for o in overrides {
        overrides::apply(&mut table, o).map_err(|p| error("--set", format!("{o}: {p}")))?;
    }
    Ok(table)
}

/// Validates a scene value tree named `file` (see [`parse_table`]).
pub fn from_table(file: &str, mut table: toml::Table) -> Result<Scene, SceneError> {
    let error = |key: &str, problem: String| SceneError {
        file: file.into(),
        key: key.into(),
        problem,
    };
    let template = match table.remove("template") {
        Some(toml::Value::String(s)) => s,
        Some(other) => {
            return Err(error(
                "template",
                format!("must be a string, got {}", other.type_str()),
            ));
        }
        None => {
            return Err(error(
                "template",
                "missing: say `template = \"double_wishbone\"` or `template = \"frame\"`".into(),
            ));
        }
    };
    let value = toml::Value::Table(table);
    match template.as_str() {
        "double_wishbone" => {
            validate::wishbone(file, deserialize::<raw::RawWishbone>(file, value)?)
        }
        "frame" => validate_frame::frame(file, deserialize::<raw_frame::RawFrame>(file, value)?),
        other => Err(error(
            "template",
            format!(
                "unknown template `{other}`: expected `double_wishbone` or `frame`{}",
                super::suggest::nearest(other, ["double_wishbone", "frame"])
                    .map(|n| format!("; did you mean `{n}`?"))
                    .unwrap_or_default()
            ),
        )),
    }
}

fn deserialize<T: DeserializeOwned>(file: &str, value: toml::Value) -> Result<T, SceneError> {
    serde_path_to_error::deserialize(value).map_err(|e| {
        let path = e.path().to_string();
        let mut key = if path == "." { String::new() } else { path };
        // toml's own message, without the "in `path`" it appends (the key says where)
        let problem = super::suggest::with_suggestion(&super::plain_words::type_problem(
            e.into_inner().message().trim(),
        ));
        // `missing field `x`` is reported at the parent; name the missing key itself
        if let Some(field) = problem
            .strip_prefix("missing field `")
            .and_then(|r| r.strip_suffix('`'))
        {
            key = if key.is_empty() {
                field.to_string()
            } else {
                format!("{key}.{field}")
            };
        }
        SceneError {
            file: file.into(),
            key,
            problem,
        }
    })
}

fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}
