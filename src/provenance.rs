//! What every JSON document and CSV file of the program records about its
//! inputs (issue 20 §5, "homework-safe"): the program and its version, the
//! scene file and the SHA-256 of its bytes (the same digest `sha256sum`
//! prints, so a reader can check that a result belongs to a file), and the
//! overrides it ran with, in the order they were applied.
//!
//! In JSON it is the top-level `provenance` object (in a sweep's JSON lines,
//! a key of the first line; in its Parquet file, the schema metadata
//! `wishbone.provenance`); in CSV, `# key: value` lines before the header.
//! docs/output-formats.md gives the keys.

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::io::Write;

/// The inputs of one run of a command.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Provenance {
    /// Always `wishbone`.
    pub program: String,
    /// The program's version (`Cargo.toml`).
    pub version: String,
    /// The command, e.g. `modes`.
    pub command: String,
    /// The scene file as given, or the embedded thesis scene's name.
    pub scene: String,
    /// SHA-256 of the scene file's bytes, lower-case hex.
    pub scene_sha256: String,
    /// The `--set KEY=VALUE` overrides, in command-line order.
    pub set: Vec<String>,
    /// The overrides the command's own flags stand for (applied after `set`),
    /// e.g. `vehicle.speeds_kmh=[80]` for `--speed-kmh 80`.
    pub overrides_from_flags: Vec<String>,
}

impl Provenance {
    /// The provenance of `command` run on the scene named `scene` whose file
    /// holds `bytes`, with the overrides `set` and `overrides_from_flags`.
    pub fn new(
        command: &str,
        scene: &str,
        bytes: &[u8],
        set: &[String],
        overrides_from_flags: &[String],
    ) -> Provenance {
        Provenance {
            program: "wishbone".into(),
            version: env!("CARGO_PKG_VERSION").into(),
            command: command.into(),
            scene: scene.into(),
            scene_sha256: sha256_hex(bytes),
            set: set.to_vec(),
            overrides_from_flags: overrides_from_flags.to_vec(),
        }
    }

    /// `doc` with a top-level `provenance` object (a document that is not an
    /// object is left as it is).
    pub fn stamp(&self, mut doc: serde_json::Value) -> serde_json::Value {
        if let Some(o) = doc.as_object_mut() {
            o.insert(
                "provenance".into(),
                serde_json::to_value(self).expect("plain strings serialise"),
            );
        }
        doc
    }

    /// The `#` lines a CSV file starts with, one `# key: value` per field
    /// (a list as its JSON array, which holds any comma or quote verbatim).
    pub fn write_csv_lines(&self, w: &mut dyn Write) -> std::io::Result<()> {
        let list = |v: &Vec<String>| serde_json::to_string(v).expect("strings serialise");
        writeln!(w, "# program: {}", self.program)?;
        writeln!(w, "# version: {}", self.version)?;
        writeln!(w, "# command: {}", self.command)?;
        writeln!(w, "# scene: {}", one_line(&self.scene))?;
        writeln!(w, "# scene_sha256: {}", self.scene_sha256)?;
        writeln!(w, "# set: {}", list(&self.set))?;
        writeln!(
            w,
            "# overrides_from_flags: {}",
            list(&self.overrides_from_flags)
        )
    }

    /// Reads back the lines [`Self::write_csv_lines`] wrote (`None` unless
    /// every field is there and well formed).
    pub fn from_csv_lines<'a>(lines: impl IntoIterator<Item = &'a str>) -> Option<Provenance> {
        let mut fields = std::collections::HashMap::new();
        for line in lines {
            let (k, v) = line.strip_prefix("# ")?.split_once(": ")?;
            fields.insert(k, v);
        }
        let text = |k: &str| fields.get(k).map(|v| v.to_string());
        let list = |k: &str| serde_json::from_str(fields.get(k)?).ok();
        Some(Provenance {
            program: text("program")?,
            version: text("version")?,
            command: text("command")?,
            scene: text("scene")?,
            scene_sha256: text("scene_sha256")?,
            set: list("set")?,
            overrides_from_flags: list("overrides_from_flags")?,
        })
    }
}

/// A path on one line (a newline in a file name would end the comment).
fn one_line(s: &str) -> String {
    s.replace(['\n', '\r'], " ")
}

/// SHA-256 of `bytes` as lower-case hex.
pub fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// FIPS 180-2, appendix B.1: SHA-256("abc").
    #[test]
    fn the_digest_is_sha256() {
        assert_eq!(
            sha256_hex(b"abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
    }

    #[test]
    fn a_document_gets_its_inputs_and_a_csv_its_comment_lines() {
        let mut p = Provenance::new(
            "modes",
            "a\nb.toml",
            b"",
            &["road={profile=\"bump\", length_m=2}".into()],
            &[],
        );
        p.version = "1.2.3".into();
        let doc = p.stamp(serde_json::json!({ "models": [] }));
        assert_eq!(
            doc["provenance"]["set"][0],
            "road={profile=\"bump\", length_m=2}"
        );
        assert_eq!(doc["provenance"]["version"], "1.2.3");
        let mut csv = Vec::new();
        p.write_csv_lines(&mut csv).unwrap();
        let text = String::from_utf8(csv).unwrap();
        assert!(text.lines().all(|l| l.starts_with("# ")), "{text}");
        assert!(text.contains("# scene: a b.toml\n"), "{text}");
        assert!(
            text.contains(r#"# set: ["road={profile=\"bump\", length_m=2}"]"#),
            "{text}"
        );
        let back: Vec<&str> = text.lines().collect();
        let mut expected = p.clone();
        expected.scene = "a b.toml".into();
        assert_eq!(Provenance::from_csv_lines(back.clone()), Some(expected));
        assert_eq!(Provenance::from_csv_lines(back[1..].to_vec()), None);
        // not an object: left alone
        assert_eq!(p.stamp(serde_json::json!([1])), serde_json::json!([1]));
    }
}
