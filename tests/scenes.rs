//! Every shipped scene loads and solves, the embedded default is
//! `scenes/thesis.toml`, and every key the shipped scenes use is documented
//! in `scenes/README.md`.

use crate::util::{repo_root, run_json};
use wishbone::scene::build::solve_scene;
use wishbone::scene::load;

fn shipped_scenes() -> Vec<std::path::PathBuf> {
    let mut out = Vec::new();
    let mut dirs = vec![repo_root().join("scenes")];
    while let Some(d) = dirs.pop() {
        for e in std::fs::read_dir(d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                dirs.push(p);
            } else if p.extension().is_some_and(|x| x == "toml") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

#[test]
fn every_shipped_scene_loads_and_solves() {
    let scenes = shipped_scenes();
    assert!(scenes.len() >= 4);
    for p in scenes {
        let scene = load(&p, &[]).unwrap_or_else(|e| panic!("{e}"));
        assert!(
            !solve_scene(&scene)
                .unwrap_or_else(|e| panic!("{e}"))
                .is_empty()
        );
    }
}

#[test]
fn the_embedded_default_is_scenes_thesis_toml() {
    let file = repo_root().join("scenes/thesis.toml");
    let mut explicit = run_json(&["modes", "--json", file.to_str().unwrap()]);
    let mut default = run_json(&["modes", "--json"]);
    // the same bytes (the file read now, the embedded copy built in) ...
    assert_eq!(
        default["provenance"]["scene_sha256"],
        explicit["provenance"]["scene_sha256"]
    );
    assert_eq!(explicit["provenance"]["scene"], file.to_str().unwrap());
    // ... and the same results; only the scene's name differs
    for doc in [&mut explicit, &mut default] {
        doc["provenance"]["scene"] = serde_json::Value::Null;
    }
    assert_eq!(default, explicit);
}

fn keys(prefix: &str, value: &toml::Value, out: &mut Vec<String>) {
    match value {
        toml::Value::Table(t) => {
            for (k, v) in t {
                out.push(k.clone());
                keys(&format!("{prefix}{k}."), v, out);
            }
        }
        toml::Value::Array(a) => a.iter().for_each(|v| keys(prefix, v, out)),
        _ => {}
    }
}

#[test]
fn every_key_of_the_shipped_scenes_is_documented() {
    let doc = std::fs::read_to_string(repo_root().join("scenes/README.md")).unwrap();
    for p in shipped_scenes() {
        let value: toml::Value = std::fs::read_to_string(&p)
            .unwrap()
            .parse::<toml::Table>()
            .map(toml::Value::Table)
            .unwrap();
        let mut all = Vec::new();
        keys("", &value, &mut all);
        for k in all {
            // model names inside the reference table are data, not keys
            if ["rigid", "fe", "fe_loaded", "steel"].contains(&k.as_str()) {
                continue;
            }
            let documented = [
                format!("`{k}"),
                format!("{k}`"),
                format!(".{k}"),
                format!("[{k}"),
            ]
            .iter()
            .any(|p| doc.contains(p.as_str()));
            assert!(
                documented,
                "{}: key `{k}` is not in scenes/README.md",
                p.display()
            );
        }
    }
}
