//! Which slice of a sweep this process computes: `--shard I/N` (I from 0),
//! else a Slurm job array (`SLURM_ARRAY_TASK_ID` minus `SLURM_ARRAY_TASK_MIN`,
//! of `SLURM_ARRAY_TASK_COUNT`), else a Kubernetes Indexed Job
//! (`JOB_COMPLETION_INDEX` of `--shard-count N`), else the whole sweep.
//! Shard I of N holds the ids ⌊I·V/N⌋ … ⌊(I+1)·V/N⌋ − 1 of the V variants: the
//! shards are contiguous, disjoint and cover every id.

use std::ops::Range;

/// Shard `index` of `count`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// From 0.
    pub index: u64,
    /// At least 1.
    pub count: u64,
}

impl Shard {
    /// The whole sweep.
    pub const WHOLE: Shard = Shard { index: 0, count: 1 };

    /// A shard, checked: `count` ≥ 1 and `index` < `count`; `what` names the source.
    pub fn new(index: u64, count: u64, what: &str) -> Result<Shard, String> {
        if count == 0 {
            return Err(format!("{what}: the shard count must be at least 1"));
        }
        if index >= count {
            return Err(format!(
                "{what}: shard index {index} must be less than the shard count {count} (indices start at 0)"
            ));
        }
        Ok(Shard { index, count })
    }

    /// Parses `I/N`.
    pub fn parse(text: &str) -> Result<Shard, String> {
        let (i, n) = text
            .split_once('/')
            .ok_or_else(|| format!("--shard `{text}`: expected I/N, e.g. 0/4"))?;
        let num = |s: &str| {
            s.trim()
                .parse::<u64>()
                .map_err(|_| format!("--shard `{text}`: `{s}` is not a whole number"))
        };
        Shard::new(num(i)?, num(n)?, &format!("--shard `{text}`"))
    }

    /// The shard from `--shard`, else from the environment (`env` reads a
    /// variable), else the whole sweep.
    pub fn resolve(
        flag: Option<&str>,
        shard_count: Option<u64>,
        env: impl Fn(&str) -> Option<String>,
    ) -> Result<Shard, String> {
        if let Some(text) = flag {
            return Shard::parse(text);
        }
        let num = |name: &str| -> Result<Option<u64>, String> {
            match env(name) {
                None => Ok(None),
                Some(v) => v
                    .trim()
                    .parse::<u64>()
                    .map(Some)
                    .map_err(|_| format!("{name}=`{v}` is not a whole number")),
            }
        };
        if let Some(id) = num("SLURM_ARRAY_TASK_ID")? {
            let count = num("SLURM_ARRAY_TASK_COUNT")?.ok_or(
                "SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not (a Slurm job array sets both)",
            )?;
            let min = num("SLURM_ARRAY_TASK_MIN")?.unwrap_or(0);
            let index = id.checked_sub(min).ok_or_else(|| {
                format!("SLURM_ARRAY_TASK_ID={id} is below SLURM_ARRAY_TASK_MIN={min}")
            })?;
            return Shard::new(index, count, "SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT");
        }
        if let Some(index) = num("JOB_COMPLETION_INDEX")? {
            let count = shard_count.ok_or(
                "JOB_COMPLETION_INDEX is set: give the Indexed Job's completions as --shard-count N",
            )?;
            return Shard::new(index, count, "JOB_COMPLETION_INDEX/--shard-count");
        }
        if shard_count.is_some() {
            return Err("--shard-count needs JOB_COMPLETION_INDEX (a Kubernetes Indexed Job) in the environment".into());
        }
        Ok(Shard::WHOLE)
    }

    /// The ids of this shard among `variants`.
    pub fn ids(&self, variants: u64) -> Range<u64> {
        let at = |i: u64| ((i as u128 * variants as u128) / self.count as u128) as u64;
        at(self.index)..at(self.index + 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_partition_the_ids() {
        for variants in [0u64, 1, 7, 100, 101] {
            for count in 1..9 {
                let mut next = 0;
                for index in 0..count {
                    let r = Shard::new(index, count, "t").unwrap().ids(variants);
                    assert_eq!(r.start, next);
                    next = r.end;
                }
                assert_eq!(next, variants);
            }
        }
    }

    #[test]
    fn reads_flag_then_slurm_then_indexed_job() {
        let none = |_: &str| None;
        assert_eq!(Shard::resolve(None, None, none).unwrap(), Shard::WHOLE);
        assert_eq!(
            Shard::resolve(Some("2/5"), None, none).unwrap(),
            Shard { index: 2, count: 5 }
        );
        let slurm = |k: &str| match k {
            "SLURM_ARRAY_TASK_ID" => Some("4".to_string()),
            "SLURM_ARRAY_TASK_COUNT" => Some("4".to_string()),
            "SLURM_ARRAY_TASK_MIN" => Some("1".to_string()),
            _ => None,
        };
        assert_eq!(
            Shard::resolve(None, None, slurm).unwrap(),
            Shard { index: 3, count: 4 }
        );
        let k8s = |k: &str| (k == "JOB_COMPLETION_INDEX").then(|| "1".to_string());
        assert_eq!(
            Shard::resolve(None, Some(3), k8s).unwrap(),
            Shard { index: 1, count: 3 }
        );
        assert!(
            Shard::resolve(None, None, k8s)
                .unwrap_err()
                .contains("--shard-count")
        );
        assert!(Shard::parse("3/3").unwrap_err().contains("less than"));
        assert!(Shard::parse("0/0").unwrap_err().contains("at least 1"));
        assert!(Shard::parse("x").unwrap_err().contains("I/N"));
    }
}
