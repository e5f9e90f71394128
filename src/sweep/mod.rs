//! Design studies: sweeps of a scene over numeric keys (a grid or a Latin
//! hypercube), each variant solved and measured by the analysis functions
//! the single-run commands use, rows streamed in id order to CSV, JSON lines
//! or Parquet, sliced into shards for job arrays and merged back, with the
//! Pareto front of chosen metrics. No viewer types here.
//!
//! | module | concept |
//! |---|---|
//! | [`spec`] | `--vary KEY=START:STOP[:N]`, checked against the scene |
//! | [`link`] | `--link KEY=SOURCE[+OFFSET]`: a key that follows another |
//! | [`design`] | grid and Latin hypercube (McKay et al. 1979) values per variant id |
//! | [`shard`] | `--shard I/N`, Slurm job arrays, Kubernetes Indexed Jobs |
//! | [`metrics`] | named metric groups (`modes`, `ride`, `comfort`, `buckling`) |
//! | [`road_holding`] | RMS tire load and travel on an ISO 8608 road, spectrally |
//! | [`plan`] | parse once, evaluate variants in parallel, in id order |
//! | [`table`], [`csv`], [`jsonl`], [`parquet`], [`output`] | rows, header, the three formats |
//! | [`pareto`] | the non-dominated variants |
//! | [`merge`] | shards joined, every id once, one sweep hash |
//! | [`carpet`] | the comfort–road-holding carpet as plain data |

pub mod carpet;
pub mod csv;
pub mod design;
pub mod jsonl;
pub mod link;
pub mod merge;
pub mod metrics;
pub mod output;
pub mod pareto;
pub mod parquet;
pub mod plan;
pub mod road_holding;
pub mod shard;
pub mod spec;
pub mod table;
