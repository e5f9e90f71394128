//! Joining sweep files: `wishbone merge OUT FILES...` and the final pass of
//! a sweep with `--pareto`. Every file must carry the same sweep hash (the
//! same sweep); their ids, ascending in each file, must together be every id
//! of the sweep exactly once (or, for one shard, one contiguous slice).
//! Rows stream from the inputs in id order into the output; with `--pareto`
//! objectives a first pass collects them and the front is marked over all rows.

use super::output::{SweepWriter, read};
use super::pareto::{Objective, front, objectives, point};
use super::table::{Header, Row};
use std::path::{Path, PathBuf};

/// What one input holds.
struct Scan {
    path: PathBuf,
    first: Option<u64>,
    last: u64,
    rows: u64,
}

/// What a merge did.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Merged {
    /// The common header.
    pub header: Header,
    /// Rows written.
    pub rows: u64,
    /// Rows with an error.
    pub failures: u64,
    /// Rows on the Pareto front.
    pub on_front: u64,
}

/// Merges `inputs` into `out` (stdout CSV if `None`). `whole`: the ids must
/// be every id of the sweep; otherwise one contiguous slice (a shard).
/// `observe` sees each row written.
pub fn merge(
    inputs: &[PathBuf],
    out: Option<&Path>,
    whole: bool,
    observe: &mut dyn FnMut(&Row),
) -> anyhow::Result<Merged> {
    anyhow::ensure!(!inputs.is_empty(), "merge: give at least one input file");
    let mut header: Option<(Header, PathBuf)> = None;
    let mut scans = Vec::new();
    let mut points = Vec::new();
    let goals_cell: std::cell::OnceCell<Vec<Objective>> = std::cell::OnceCell::new();
    for path in inputs {
        let name = path.display().to_string();
        let mut scan = Scan {
            path: path.clone(),
            first: None,
            last: 0,
            rows: 0,
        };
        read(
            path,
            |h| {
                match &header {
                    None => {
                        let g = objectives(&h.pareto, h).map_err(anyhow::Error::msg)?;
                        goals_cell.set(g).expect("set once");
                        header = Some((h.clone(), path.clone()));
                    }
                    Some((first, first_path)) if first.sweep_hash != h.sweep_hash => anyhow::bail!(
                        "{name}: sweep hash {} differs from {} of {}: these files come from different sweeps and are not merged",
                        h.sweep_hash,
                        first.sweep_hash,
                        first_path.display()
                    ),
                    Some((first, first_path)) if !first.same_columns(h) => anyhow::bail!(
                        "{name}: its columns differ from those of {} (same sweep hash: a damaged file?)",
                        first_path.display()
                    ),
                    Some(_) => {}
                }
                Ok(())
            },
            |r| {
                if scan.first.is_some() {
                    anyhow::ensure!(
                        r.id > scan.last,
                        "{name}: id {} follows id {}: ids must ascend within a file (id {} twice?)",
                        r.id,
                        scan.last,
                        r.id
                    );
                } else {
                    scan.first = Some(r.id);
                }
                scan.last = r.id;
                scan.rows += 1;
                let goals = goals_cell.get().expect("header read first");
                if !goals.is_empty()
                    && r.error.is_none()
                    && let Some(p) = point(goals, &r.metrics)
                {
                    points.push((r.id, p));
                }
                Ok(())
            },
        )?;
        scans.push(scan);
    }
    let (header, _) = header.expect("at least one input");
    let goals = goals_cell.into_inner().unwrap_or_default();
    let mut filled: Vec<&Scan> = scans.iter().filter(|s| s.first.is_some()).collect();
    filled.sort_by_key(|s| s.first);
    let mut next = filled
        .first()
        .and_then(|s| s.first)
        .filter(|_| !whole)
        .unwrap_or(0);
    let mut previous: Option<&Path> = None;
    for s in &filled {
        let first = s.first.expect("filled");
        anyhow::ensure!(
            first >= next,
            "id {first} appears more than once: in {} and in {}",
            s.path.display(),
            previous.map_or("the same file".into(), |p| p.display().to_string())
        );
        anyhow::ensure!(
            first == next,
            "ids {next}–{} are missing (no file holds them; next is {})",
            first - 1,
            s.path.display()
        );
        anyhow::ensure!(
            s.last - first + 1 == s.rows,
            "{}: ids {first}–{} are not all there ({} rows)",
            s.path.display(),
            s.last,
            s.rows
        );
        next = s.last + 1;
        previous = Some(&s.path);
    }
    if whole {
        anyhow::ensure!(
            next == header.variants,
            "ids {next}–{} of the {} variants are missing",
            header.variants.saturating_sub(1),
            header.variants
        );
    }
    let on = if goals.is_empty() {
        Default::default()
    } else {
        front(points)
    };
    let mut writer = SweepWriter::create(out, &header)?;
    let (mut rows, mut failures) = (0, 0);
    for s in &filled {
        read(
            &s.path,
            |_| Ok(()),
            |mut r| {
                if !goals.is_empty() {
                    r.pareto = Some(on.contains(&r.id));
                }
                rows += 1;
                failures += u64::from(r.error.is_some());
                observe(&r);
                writer.push(r)
            },
        )?;
    }
    writer.commit()?;
    Ok(Merged {
        header,
        rows,
        failures,
        on_front: on.len() as u64,
    })
}
