//! The sweep that chose the controller's defaults (`docs/smrc.md`, "Tuning"):
//! `cargo run --release -p smrc-control --example tune > sweep.md`.
//!
//! On the benchmark path, with speed_nominal = 1 m/s, T_s = 0.1 s and the plant's default
//! parameters (thruster lag 0.1 s, dead zone 0.05), for two bounds e_max (0.25 m and
//! 0.15 m) and every horizontal PD pair of the grid: the best safe fixed speed by bisection
//! (T1), and SMRC over the grid of (gamma, W, k_sigma) (T3). Criterion: among the settings
//! whose SMRC runs complete with max error <= 1.05 e_max for both bounds, the smallest sum
//! of the two T3; ties go to the smaller sum of max errors. The yaw and depth gains stay at
//! their defaults (the benchmark is level, and its heading loop is not the limit).

use ciscrea_physics::VehicleParams;
use smrc_control::ControllerParams;
use smrc_control::mission::{Bisection, Metrics, bisect_fixed_speed};
use smrc_control::path::{Path, load_path};
use smrc_control::sim::{SimError, run_fixed_speed, run_mission};

const KP_GRID_N_PER_M: [f64; 4] = [60.0, 120.0, 240.0, 480.0];
const KD_GRID_N_S_PER_M: [f64; 2] = [60.0, 120.0];
const GAMMA_GRID_PER_S: [f64; 4] = [0.5, 1.0, 2.0, 4.0];
const W_GRID_M_S: [f64; 3] = [1.0, 2.0, 4.0];
const K_SIGMA_GRID_S: [f64; 4] = [0.1, 0.25, 0.5, 1.0];
/// The two bounds the choice must serve, m.
const E_MAX_M: [f64; 2] = [0.25, 0.15];
/// The criterion's tolerance on the bound: max error <= 1.05 e_max.
const BOUND_TOLERANCE: f64 = 1.05;
/// SMRC runs get this long, s (fixed runs get 2 L / v + 60 s).
const SMRC_TIME_LIMIT_S: f64 = 300.0;

struct Setting {
    kp: f64,
    kd: f64,
    gamma: f64,
    w: f64,
    k_sigma: f64,
    t1: [f64; 2],
    runs: [Metrics; 2],
}

impl Setting {
    fn admissible(&self) -> bool {
        self.runs.iter().zip(E_MAX_M).all(|(m, e)| {
            m.completion_time_s.is_some() && m.max_tracking_error_m <= BOUND_TOLERANCE * e
        })
    }

    /// (sum of T3, sum of max errors): smaller is better.
    fn score(&self) -> (f64, f64) {
        let t: f64 = self
            .runs
            .iter()
            .map(|m| m.completion_time_s.unwrap_or(f64::INFINITY))
            .sum();
        let e: f64 = self.runs.iter().map(|m| m.max_tracking_error_m).sum();
        (t, e)
    }

    fn t3(&self, i: usize) -> String {
        self.runs[i]
            .completion_time_s
            .map_or("not completed".to_string(), |t| format!("{t:.1}"))
    }
}

fn best_fixed(
    params: &ControllerParams,
    path: &Path,
    vehicle: &VehicleParams,
    e_max: f64,
) -> Result<f64, Box<dyn std::error::Error>> {
    let search = Bisection {
        lower_m_s: 0.1,
        upper_m_s: params.smrc.speed_nominal_m_s,
        tolerance_m_s: 0.002,
        e_max_m: e_max,
    };
    let result = bisect_fixed_speed(&search, |v| -> Result<Metrics, SimError> {
        run_fixed_speed(params, path, vehicle, v, 2.0 * path.length_m() / v + 60.0)
    })?;
    Ok(result
        .metrics
        .completion_time_s
        .expect("bisection keeps completed runs"))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = load_path("benchmark", None)?;
    let vehicle = VehicleParams::default();
    let base = ControllerParams::default();

    let mut settings = Vec::new();
    for kp in KP_GRID_N_PER_M {
        for kd in KD_GRID_N_S_PER_M {
            let mut params = base;
            params.gains.kp_horizontal_n_per_m = kp;
            params.gains.kd_horizontal_n_s_per_m = kd;
            let t1 = [
                best_fixed(&params, &path, &vehicle, E_MAX_M[0])?,
                best_fixed(&params, &path, &vehicle, E_MAX_M[1])?,
            ];
            for gamma in GAMMA_GRID_PER_S {
                for w in W_GRID_M_S {
                    for k_sigma in K_SIGMA_GRID_S {
                        let mut p = params;
                        p.smrc.filter_bandwidth_per_s = gamma;
                        p.smrc.switch_amplitude_m_s = w;
                        p.smrc.sigma_lead_time_s = k_sigma;
                        let mut run = |e_max: f64| {
                            p.smrc.e_max_m = e_max;
                            run_mission(&p, &path, &vehicle, SMRC_TIME_LIMIT_S, false)
                                .map(|r| r.metrics)
                        };
                        let runs = [run(E_MAX_M[0])?, run(E_MAX_M[1])?];
                        settings.push(Setting {
                            kp,
                            kd,
                            gamma,
                            w,
                            k_sigma,
                            t1,
                            runs,
                        });
                    }
                }
            }
        }
    }
    let better =
        |a: &Setting, b: &Setting| a.score().partial_cmp(&b.score()).expect("finite scores");
    println!("Best SMRC setting per PD pair (e_max = 0.25 m | 0.15 m):");
    println!();
    println!(
        "| Kp (N/m) | Kd (N s/m) | T1 (s) | gamma, W, k_sigma | T3 (s) | max error (m) | T3/T1 |"
    );
    println!("|---|---|---|---|---|---|---|");
    for kp in KP_GRID_N_PER_M {
        for kd in KD_GRID_N_S_PER_M {
            let best = settings
                .iter()
                .filter(|s| s.kp == kp && s.kd == kd && s.admissible())
                .min_by(|a, b| better(a, b));
            match best {
                Some(s) => println!(
                    "| {kp} | {kd} | {:.1} \\| {:.1} | {}, {}, {} | {} \\| {} | {:.3} \\| {:.3} | {:.3} \\| {:.3} |",
                    s.t1[0],
                    s.t1[1],
                    s.gamma,
                    s.w,
                    s.k_sigma,
                    s.t3(0),
                    s.t3(1),
                    s.runs[0].max_tracking_error_m,
                    s.runs[1].max_tracking_error_m,
                    s.runs[0].completion_time_s.unwrap_or(f64::NAN) / s.t1[0],
                    s.runs[1].completion_time_s.unwrap_or(f64::NAN) / s.t1[1],
                ),
                None => println!("| {kp} | {kd} | | none admissible | | | |"),
            }
        }
    }
    let chosen = settings
        .iter()
        .filter(|s| s.admissible())
        .min_by(|a, b| better(a, b))
        .ok_or("no admissible setting")?;
    println!();
    println!(
        "Chosen: Kp = {} N/m, Kd = {} N s/m, gamma = {} 1/s, W = {} m/s, k_sigma = {} s.",
        chosen.kp, chosen.kd, chosen.gamma, chosen.w, chosen.k_sigma
    );
    println!();
    println!("The SMRC grid at the chosen PD gains (e_max = 0.25 m | 0.15 m; * = admissible):");
    println!();
    println!(
        "| gamma (1/s) | W (m/s) | k_sigma (s) | T3 (s) | max error (m) | saturated (s) | w != 0 (s) |"
    );
    println!("|---|---|---|---|---|---|---|");
    for s in settings
        .iter()
        .filter(|s| s.kp == chosen.kp && s.kd == chosen.kd)
    {
        println!(
            "| {} | {} | {} | {} \\| {}{} | {:.3} \\| {:.3} | {:.1} \\| {:.1} | {:.1} \\| {:.1} |",
            s.gamma,
            s.w,
            s.k_sigma,
            s.t3(0),
            s.t3(1),
            if s.admissible() { " *" } else { "" },
            s.runs[0].max_tracking_error_m,
            s.runs[1].max_tracking_error_m,
            s.runs[0].saturation_time_s,
            s.runs[1].saturation_time_s,
            s.runs[0].smrc_active_time_s,
            s.runs[1].smrc_active_time_s,
        );
    }
    Ok(())
}
