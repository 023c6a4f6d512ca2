//! Missions of a path-following controller FMU and the CiscreaAuv plant FMU, flown through
//! the co-simulation master (`cosim_master`): the one closed-loop driver of the paper
//! comparison, the Monte-Carlo sweep and the workspace's closed-loop tests.
//!
//! - [`metrics`]: what a run achieved ([`Metrics`]), sample by sample ([`MetricsRecorder`]);
//! - [`bisection`]: the largest fixed speed that never saturates, strategy (1), or keeps the
//!   error bound, strategy (1b);
//! - [`strategy`]: the paper's strategies ([`Strategy`]);
//! - [`plant`]: the plant parameters a mission varies ([`plant::PlantDraw`]);
//! - [`family`]: the evaluation family, scenarios generated from a seed;
//! - [`evaluation`]: the four strategies flown on a scenario at every bound;
//! - [`robustness`]: (1b) at its nominally chosen speed and SMRC on wrong plants;
//! - [`summary`]: the family's figures and ASCII histograms;
//! - [`flight`]: the FMUs ([`Fmus`]), a [`Mission`] and the [`MissionLoop`] that flies it any
//!   number of times through one [`cosim_master::Session`] (instantiated once, reset between
//!   runs).
#![deny(unsafe_code)]

pub mod bisection;
pub mod evaluation;
pub mod family;
pub mod flight;
pub mod metrics;
pub mod plant;
pub mod robustness;
pub mod strategy;
pub mod summary;

pub use bisection::{Bisection, BisectionError, BisectionResult, Criterion, bisect_fixed_speed};
pub use flight::{Fmus, LoopOptions, Mission, MissionError, MissionLoop, StartPose, TimeLimit};
pub use metrics::{Metrics, MetricsRecorder, SampleRecord};
pub use strategy::Strategy;
