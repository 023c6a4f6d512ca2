//! The paper's three strategies on a named path, with the pure-Rust closed loop:
//! `cargo run --release -p smrc-control --example strategies -- [path] [e_max_m] [speed_nominal_m_s]`;
//! exploratory overrides by environment: KP, KD, KPY, KDY (gains), GAMMA, W, KS (SMRC), TS
//! (sample period), VERBOSE (list the bisection runs).

use ciscrea_physics::VehicleParams;
use smrc_control::ControllerParams;
use smrc_control::mission::{Bisection, bisect_fixed_speed};
use smrc_control::path::load_path;
use smrc_control::sim::{run_fixed_speed, run_mission};

/// Time limit of one run, s.
const TIME_LIMIT_S: f64 = 600.0;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let name = args.first().map_or("benchmark", String::as_str);
    let path = load_path(name, None)?;
    let mut params = ControllerParams::default();
    if let Some(e) = args.get(1) {
        params.smrc.e_max_m = e.parse()?;
    }
    if let Some(v) = args.get(2) {
        params.smrc.speed_nominal_m_s = v.parse()?;
    }
    let env = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<f64>().ok());
    if let Some(v) = env("KP") {
        params.gains.kp_horizontal_n_per_m = v;
    }
    if let Some(v) = env("KD") {
        params.gains.kd_horizontal_n_s_per_m = v;
    }
    if let Some(v) = env("KPY") {
        params.gains.kp_yaw_n_m_per_rad = v;
    }
    if let Some(v) = env("KDY") {
        params.gains.kd_yaw_n_m_s_per_rad = v;
    }
    if let Some(v) = env("GAMMA") {
        params.smrc.filter_bandwidth_per_s = v;
    }
    if let Some(v) = env("W") {
        params.smrc.switch_amplitude_m_s = v;
    }
    if let Some(v) = env("KS") {
        params.smrc.sigma_lead_time_s = v;
    }
    if let Some(v) = env("TS") {
        params.sample_period_s = v;
    }
    let vehicle = VehicleParams::default();
    let e_max = params.smrc.e_max_m;
    println!(
        "path {name}: L = {:.2} m, e_max = {e_max} m",
        path.length_m()
    );
    let search = Bisection {
        lower_m_s: 0.1,
        upper_m_s: params.smrc.speed_nominal_m_s,
        tolerance_m_s: 0.002,
        e_max_m: e_max,
    };
    let best = bisect_fixed_speed(&search, |v| {
        run_fixed_speed(
            &params,
            &path,
            &vehicle,
            v,
            2.0 * path.length_m() / v + 60.0,
        )
    })?;
    for (v, m) in best.runs.iter().filter(|_| env("VERBOSE").is_some()) {
        println!(
            "  fixed {v:.4} m/s: T = {:?} s, max error {:.3} m",
            m.completion_time_s, m.max_tracking_error_m
        );
    }
    let fast = run_fixed_speed(
        &params,
        &path,
        &vehicle,
        params.smrc.speed_nominal_m_s,
        TIME_LIMIT_S,
    )?;
    let smrc = run_mission(&params, &path, &vehicle, TIME_LIMIT_S, false)?.metrics;
    println!("(1) fixed {:.3} m/s: {:?}", best.speed_m_s, best.metrics);
    println!(
        "(2) fixed {:.3} m/s: {fast:?}",
        params.smrc.speed_nominal_m_s
    );
    println!("(3) SMRC: {smrc:?}");
    if let (Some(t1), Some(t3)) = (best.metrics.completion_time_s, smrc.completion_time_s) {
        println!("T3/T1 = {:.3}", t3 / t1);
    }
    Ok(())
}
