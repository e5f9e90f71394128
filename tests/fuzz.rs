//! A seeded mutation fuzzer over scene text: `scenes/thesis.toml`, the
//! reference frames and the bad-scene corpus, mutated (lines deleted,
//! duplicated or swapped; numbers flipped to 0, −1, nan, ±inf, 1e308, …;
//! random bytes; truncation) or given random `--set` overrides, then read with `wishbone::scene::parse` and, when
//! valid, solved with `scene::build::solve_scene` (and, for a double wishbone,
//! swept through bump, roll and rack travel by `kinematics::curves`). Every case must return
//! (`Ok` or a `SceneError` naming the file) without panicking, within a time
//! limit per case.
//!
//! Bounded for CI: it stops after `WISHBONE_FUZZ_SECONDS` (default 3) or
//! `WISHBONE_FUZZ_CASES` cases, whichever comes first. `WISHBONE_FUZZ_SEED`
//! picks the run (default 0, so a plain `cargo test` is reproducible);
//! `WISHBONE_FUZZ_CASE_MS` is the per-case limit (default 1000). A failure
//! prints the seed, the case number and the mutated text.

use crate::util::repo_root;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::time::{Duration, Instant};
use wishbone::scene::{build::solve_scene, load::parse};

fn env_or<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// The valid scenes at the head of [`seeds`]: thesis.toml, passenger_car.toml,
/// the passenger-car starter (damper, stops, unilateral tyre) and the three
/// reference frames.
const GOOD_SEEDS: usize = 6;

/// The texts mutations start from.
fn seeds() -> Vec<(String, String)> {
    let mut paths = vec![
        repo_root().join("scenes/thesis.toml"),
        repo_root().join("scenes/passenger_car.toml"),
        repo_root().join("scenes/starter/passenger_car.toml"),
    ];
    for dir in ["scenes/reference", "tests/bad_scenes"] {
        let mut more: Vec<_> = std::fs::read_dir(repo_root().join(dir))
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        more.sort();
        paths.extend(more);
    }
    paths
        .into_iter()
        // This one sits at the size limit: delete one element and it is a valid
        // 150-element frame, under a second to solve in a release build but
        // ~40 s unoptimised. The limit itself is tested in bad_input.rs.
        .filter(|p| !p.ends_with("too_many_elements.toml"))
        .filter_map(|p| {
            std::fs::read(&p).ok().map(|b| {
                (
                    p.file_name().unwrap().to_string_lossy().into_owned(),
                    String::from_utf8_lossy(&b).into_owned(),
                )
            })
        })
        .collect::<Vec<_>>()
}

/// Values a number is flipped to.
const NUMBERS: &[&str] = &[
    "0",
    "0.0",
    "-1",
    "-1.0",
    "nan",
    "inf",
    "-inf",
    "1e308",
    "-1e308",
    "1e-308",
    "5e-324",
    "1e20",
    "-0.0",
    "99999999999999999999",
    "\"7\"",
    "[]",
    "{}",
    "true",
];

/// Byte ranges of the numbers in `text` (digits with sign, point, exponent).
fn number_spans(text: &str) -> Vec<(usize, usize)> {
    let b = text.as_bytes();
    let mut spans = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit()
            && (i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_'))
        {
            let start = if i > 0 && (b[i - 1] == b'-' || b[i - 1] == b'+') {
                i - 1
            } else {
                i
            };
            let mut j = i;
            while j < b.len()
                && (b[j].is_ascii_digit()
                    || matches!(b[j], b'.' | b'e' | b'E' | b'_')
                    || (matches!(b[j], b'-' | b'+') && matches!(b[j - 1], b'e' | b'E')))
            {
                j += 1;
            }
            spans.push((start, j));
            i = j;
        } else {
            i += 1;
        }
    }
    spans
}

/// One random mutation of `text`.
fn mutate(rng: &mut ChaCha8Rng, text: &str) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    match rng.random_range(0..9) {
        0 if !lines.is_empty() => {
            let i = rng.random_range(0..lines.len());
            lines.remove(i);
        }
        1 if !lines.is_empty() => {
            let i = rng.random_range(0..lines.len());
            let l = lines[i].clone();
            lines.insert(rng.random_range(0..=lines.len()), l);
        }
        2 if lines.len() > 1 => {
            let (i, j) = (
                rng.random_range(0..lines.len()),
                rng.random_range(0..lines.len()),
            );
            lines.swap(i, j);
        }
        3..=5 => {
            let spans = number_spans(text);
            if spans.is_empty() {
                return text.to_string();
            }
            let (a, b) = spans[rng.random_range(0..spans.len())];
            let with = NUMBERS[rng.random_range(0..NUMBERS.len())];
            return format!("{}{with}{}", &text[..a], &text[b..]);
        }
        6 => {
            let mut bytes = text.as_bytes().to_vec();
            for _ in 0..rng.random_range(1..4) {
                if bytes.is_empty() {
                    break;
                }
                let i = rng.random_range(0..bytes.len());
                bytes[i] = if rng.random_bool(0.5) {
                    rng.random_range(0x20..0x7f)
                } else {
                    rng.random()
                };
            }
            return String::from_utf8_lossy(&bytes).into_owned();
        }
        7 => {
            let cut = rng.random_range(0..=text.len());
            let cut = (0..=cut)
                .rev()
                .find(|&c| text.is_char_boundary(c))
                .unwrap_or(0);
            return text[..cut].to_string();
        }
        _ => {
            let snippets = [
                "[[nodes]]",
                "[[elements]]",
                "[simulation]",
                "template = \"frame\"",
                "template = \"double_wishbone\"",
                "x = 1",
                "[links]",
                "divisions = 0",
                "fix = []",
                "[stops]",
                "model = \"damper\"",
                "tire_contact = \"unilateral\"",
                "bump = { velocity_m_s = [0.1, 0.05], force_n = [1.0, 2.0] }",
                "rebound = { velocity_m_s = [0.1], force_n = [0.0] }",
                "coefficient_n_s_per_m = 1e300",
            ];
            let l = snippets[rng.random_range(0..snippets.len())].to_string();
            lines.insert(rng.random_range(0..=lines.len()), l);
        }
    }
    lines.join("\n")
}

/// What one case did.
enum Outcome {
    Valid,
    Rejected,
}

/// Dotted paths of every value in `v` (`elements.0.divisions`), for `--set`.
fn leaf_paths(prefix: &str, v: &toml::Value, out: &mut Vec<String>) {
    let join = |k: &str| {
        if prefix.is_empty() {
            k.to_string()
        } else {
            format!("{prefix}.{k}")
        }
    };
    match v {
        toml::Value::Table(t) => t.iter().for_each(|(k, x)| leaf_paths(&join(k), x, out)),
        toml::Value::Array(a) => a
            .iter()
            .enumerate()
            .for_each(|(i, x)| leaf_paths(&join(&i.to_string()), x, out)),
        _ => out.push(prefix.to_string()),
    }
}

/// A random `--set` for `text`: a real key path (sometimes extended, cut or
/// indexed out of range) and a value from [`NUMBERS`] or garbage.
fn random_override(rng: &mut ChaCha8Rng, text: &str) -> String {
    let mut paths = Vec::new();
    if let Ok(t) = text.parse::<toml::Table>() {
        leaf_paths("", &toml::Value::Table(t), &mut paths);
    }
    let mut path = if paths.is_empty() {
        "x".to_string()
    } else {
        paths[rng.random_range(0..paths.len())].clone()
    };
    match rng.random_range(0..6) {
        0 => path.push_str(".deeper"),
        1 => path.push_str(".99"),
        2 => {
            path = path
                .rsplit_once('.')
                .map(|(a, _)| a.to_string())
                .unwrap_or_default()
        }
        3 => path.push('.'),
        _ => {}
    }
    let value = match rng.random_range(0..4) {
        0 => "\"text\"".to_string(),
        1 => "[1, 2, 3]".to_string(),
        2 => "{ a = 1 }".to_string(),
        _ => NUMBERS[rng.random_range(0..NUMBERS.len())].to_string(),
    };
    if rng.random_bool(0.05) {
        path
    } else {
        format!("{path}={value}")
    }
}

/// A short run of the rigid model of a scene with a damper, stops or a
/// unilateral tyre: the nonlinear path must return (Ok or an error), not panic.
fn short_nonlinear_run(
    scene: &wishbone::scene::Scene,
    models: &[wishbone::scene::build::SolvedModel],
) {
    use wishbone::dynamics::{Discard, SimulationSpec, simulate};
    let wishbone::scene::SceneKind::DoubleWishbone(s) = &scene.kind else {
        return;
    };
    let Some(m) = models.first().filter(|m| m.model.is_nonlinear()) else {
        return;
    };
    let spec = SimulationSpec {
        duration_s: 0.05,
        output_hz: 1000.0,
        integrator: wishbone::dynamics::IntegratorKind::Auto,
        max_steps: 20_000,
        ..SimulationSpec::default()
    };
    let road = wishbone::dynamics::RoadInput::from_kmh(s.road.clone(), s.speeds_kmh[0]);
    let _ = simulate(&m.model, &road, &spec, &mut Discard);
}

fn run_case(text: &str, overrides: &[String]) -> Result<Outcome, String> {
    let result = catch_unwind(AssertUnwindSafe(|| {
        match parse("fuzz.toml", text, overrides) {
            Err(e) => Err(e),
            Ok(scene) => {
                // the kinematic sweeps of a valid corner: Ok or a reach error, never a panic
                if let wishbone::scene::SceneKind::DoubleWishbone(s) = &scene.kind {
                    let ctx = wishbone::kinematics::scene::context(s);
                    let travel: Vec<f64> = (-4..=4).map(|i| i as f64 * 0.02).collect();
                    let _ = wishbone::kinematics::curves::bump(&s.corner, &ctx, &travel);
                    let _ = wishbone::kinematics::curves::roll(&s.corner, &[-0.05, 0.05]);
                    let _ = wishbone::kinematics::curves::steer(&s.corner, &ctx, &[-0.02, 0.02]);
                }
                solve_scene(&scene).map(|models| short_nonlinear_run(&scene, &models))
            }
        }
    }));
    match result {
        Err(p) => Err(format!(
            "panicked: {}",
            p.downcast_ref::<String>()
                .cloned()
                .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default()
        )),
        Ok(Ok(())) => Ok(Outcome::Valid),
        Ok(Err(e)) if e.file == "fuzz.toml" && !e.problem.is_empty() => Ok(Outcome::Rejected),
        Ok(Err(e)) => Err(format!("an error that names no file or problem: {e:?}")),
    }
}

#[test]
fn mutated_scenes_never_panic_or_hang() {
    let budget = Duration::from_secs_f64(env_or("WISHBONE_FUZZ_SECONDS", 3.0));
    let max_cases: u64 = env_or("WISHBONE_FUZZ_CASES", u64::MAX);
    let seed: u64 = env_or("WISHBONE_FUZZ_SEED", 0);
    let case_limit = Duration::from_millis(env_or("WISHBONE_FUZZ_CASE_MS", 1000));
    let seeds = seeds();
    assert!(
        seeds[..GOOD_SEEDS]
            .iter()
            .all(|(_, t)| parse("seed", t, &[]).is_ok()),
        "the first {GOOD_SEEDS} seeds are valid scenes"
    );
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let start = Instant::now();
    let (mut cases, mut valid, mut slowest) = (0u64, 0u64, Duration::ZERO);
    let mut failure = None;
    while start.elapsed() < budget && cases < max_cases {
        // three in four cases start from a valid scene, so that most reach the solver
        let pick = if rng.random_bool(0.75) {
            rng.random_range(0..GOOD_SEEDS)
        } else {
            rng.random_range(0..seeds.len())
        };
        let (name, base) = &seeds[pick];
        let mut text = base.clone();
        let mut overrides = Vec::new();
        if rng.random_bool(0.2) {
            // a valid text with `--set` overrides
            for _ in 0..rng.random_range(1..3) {
                overrides.push(random_override(&mut rng, &text));
            }
        } else {
            for _ in 0..rng.random_range(1..4) {
                text = mutate(&mut rng, &text);
            }
        }
        let t = Instant::now();
        let outcome = run_case(&text, &overrides);
        let took = t.elapsed();
        slowest = slowest.max(took);
        cases += 1;
        match outcome {
            Ok(Outcome::Valid) => valid += 1,
            Ok(Outcome::Rejected) => {}
            Err(why) => {
                failure = Some(format!(
                    "case {cases} (seed {seed}, from {name}, --set {overrides:?}): {why}\n--- text ---\n{text}"
                ));
                break;
            }
        }
        if took > case_limit {
            failure = Some(format!(
                "case {cases} (seed {seed}, from {name}, --set {overrides:?}) took {took:?} > {case_limit:?}\n--- text ---\n{text}"
            ));
            break;
        }
    }
    println!(
        "fuzz: {cases} cases in {:.1?} ({valid} valid scenes solved, the rest rejected), slowest {slowest:.1?}, seed {seed}",
        start.elapsed()
    );
    if let Some(f) = failure {
        panic!("{f}");
    }
    assert!(cases > 0);
}

#[test]
fn number_spans_find_signed_and_exponent_numbers() {
    let t = "a_m = -1.5e-3\nb2 = [0.3, 7]\nname = \"x1\"";
    let found: Vec<&str> = number_spans(t).into_iter().map(|(a, b)| &t[a..b]).collect();
    assert_eq!(found, ["-1.5e-3", "0.3", "7"]);
}
