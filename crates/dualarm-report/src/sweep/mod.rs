//! The report of a sweep folder: `sweep.json` and `results.csv` read back
//! ([`data`]), the scatter plots and histograms ([`figures`]), the holding
//! map of two keys ([`map`]), the statistics with bootstrap intervals
//! ([`stats`]) and the page ([`report`]).

pub mod data;
pub mod figures;
pub mod map;
pub mod report;
pub mod stats;

pub use report::write_sweep_report;
