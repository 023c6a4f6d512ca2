//! The wrong-model check (docs/smrc.md, "Robustness"): the controller keeps its nominal
//! model while the plant it flies is another one. Strategy (1b) flies at the speed its
//! bisection chose on the nominal plant, as a fixed speed found in a tank test would be
//! used at sea; SMRC flies at speed_nominal, as always, and needs no such search.
//!
//! The plants: each error alone (damping, added mass, thrust, a current from each of four
//! directions) and the worst combination of them for a fixed speed.

use crate::bisection::{Bisection, bisect_fixed_speed};
use crate::evaluation::Settings;
use crate::flight::{Fmus, LoopOptions, Mission, MissionError, MissionLoop};
use crate::metrics::Metrics;
use crate::plant::{PlantDraw, PlantVariables};
use crate::strategy::Strategy;

/// The damping error of the check, 1 (+-30 %: the sweep draws 0.6-1.4, docs/sweeps.md).
pub const DAMPING_ERROR: f64 = 0.3;
/// The added-mass error of the check, 1 (+-30 %: the sweep's range, 0.7-1.3).
pub const ADDED_MASS_ERROR: f64 = 0.3;
/// The thrust lost, 1 (20 %: the sweep's lower end, 11.77 N of the nominal 14.71 N).
pub const THRUST_LOSS: f64 = 0.2;
/// The current's speed, m/s (the sweep's and the evaluation family's largest).
pub const CURRENT_M_S: f64 = 0.2;

/// One wrong plant.
#[derive(Clone, Debug, PartialEq)]
pub struct WrongModel {
    /// What differs from the nominal plant, e.g. `damping x0.7` (made from the constants
    /// above).
    pub name: String,
    pub plant: PlantDraw,
}

/// The nominal plant with `change` applied.
fn plant(change: impl FnOnce(&mut PlantDraw)) -> PlantDraw {
    let mut draw = PlantDraw::nominal();
    change(&mut draw);
    draw
}

/// The plants of the check: the nominal one first (where (1b) keeps the bound by its
/// bisection), then each error alone, then the errors that slow the vehicle all at once
/// (more drag, more inertia, less thrust, and a current against the first leg).
pub fn wrong_models() -> Vec<WrongModel> {
    let model = |name: String, plant: PlantDraw| WrongModel { name, plant };
    let (damping_low, damping_high) = (1.0 - DAMPING_ERROR, 1.0 + DAMPING_ERROR);
    let (mass_low, mass_high) = (1.0 - ADDED_MASS_ERROR, 1.0 + ADDED_MASS_ERROR);
    let thrust_factor = 1.0 - THRUST_LOSS;
    let thrust = PlantDraw::nominal().thrust_max_n * thrust_factor;
    let currents =
        [("north", 1.0, 0.0), ("east", 0.0, 1.0), ("south", -1.0, 0.0), ("west", 0.0, -1.0)];
    let current = |north: f64, east: f64| [CURRENT_M_S * north, CURRENT_M_S * east, 0.0];
    // The current against the first leg (which heads north).
    let (against, against_north, against_east) = currents[2];
    let mut models = vec![
        model("nominal".to_string(), PlantDraw::nominal()),
        model(format!("damping x{damping_low}"), plant(|p| p.damping_scale = damping_low)),
        model(format!("damping x{damping_high}"), plant(|p| p.damping_scale = damping_high)),
        model(format!("added mass x{mass_low}"), plant(|p| p.added_mass_scale = mass_low)),
        model(format!("added mass x{mass_high}"), plant(|p| p.added_mass_scale = mass_high)),
        model(format!("thrust x{thrust_factor}"), plant(|p| p.thrust_max_n = thrust)),
    ];
    for (to, north, east) in currents {
        models.push(model(
            format!("current {CURRENT_M_S} m/s to {to}"),
            plant(|p| p.current_ned_m_s = current(north, east)),
        ));
    }
    models.push(model(
        format!(
            "all: damping x{damping_high}, added mass x{mass_high}, thrust x{thrust_factor}, \
             current to {against}"
        ),
        PlantDraw {
            added_mass_scale: mass_high,
            damping_scale: damping_high,
            thrust_max_n: thrust,
            current_ned_m_s: current(against_north, against_east),
        },
    ));
    models
}

/// The two strategies on one wrong plant.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    pub model: WrongModel,
    /// (1b) at the speed chosen on the nominal plant.
    pub fixed: Metrics,
    /// (3) at speed_nominal.
    pub smrc: Metrics,
}

/// The check of one path and bound: (1b)'s speed bisected on the nominal plant, then both
/// strategies on every plant of [`wrong_models`].
#[derive(Clone, Debug, PartialEq)]
pub struct Check {
    pub path: String,
    pub e_max_m: f64,
    /// (1b)'s speed on the nominal plant, m/s.
    pub fixed_speed_m_s: f64,
    pub rows: Vec<Row>,
}

/// Runs the check of `path` at `e_max_m` with the evaluation's settings (step, bisection,
/// time limit, speed_nominal; its bounds are not used).
pub fn check(
    fmus: &Fmus,
    path: &str,
    e_max_m: f64,
    settings: &Settings,
) -> Result<Check, MissionError> {
    let mission = Mission::new(path, e_max_m, settings.time_limit)?;
    let options = LoopOptions { step_s: Some(settings.step_s), ..LoopOptions::default() };
    let mut flights = MissionLoop::new(fmus, mission, &options)?;
    for (name, value) in &settings.controller {
        flights.set_controller(name, *value)?;
    }
    let plants = PlantVariables::new(&flights)?;
    plants.set(&mut flights, &PlantDraw::nominal())?;
    let search = Bisection {
        lower_m_s: settings.bisection_lower_m_s,
        upper_m_s: settings.speed_nominal_m_s,
        tolerance_m_s: settings.bisection_tolerance_m_s,
        criterion: Strategy::FixedSafe.fixed_speed_criterion(e_max_m).expect("a fixed speed"),
    };
    let fixed_speed_m_s =
        bisect_fixed_speed(&search, |speed| flights.fly(Strategy::FixedSafe, speed))?.speed_m_s;
    let mut rows = Vec::new();
    for model in wrong_models() {
        plants.set(&mut flights, &model.plant)?;
        let fixed = flights.fly(Strategy::FixedSafe, fixed_speed_m_s)?;
        let smrc = flights.fly(Strategy::Smrc, settings.speed_nominal_m_s)?;
        rows.push(Row { model, fixed, smrc });
    }
    Ok(Check { path: path.to_string(), e_max_m, fixed_speed_m_s, rows })
}

/// A completion time for a table, s, or `-` when the run did not complete.
fn time(metrics: &Metrics) -> String {
    metrics.completion_time_s.map_or("-".to_string(), |t| format!("{t:.1}"))
}

/// The check as a Markdown table: per plant, T and max error / e_max of both strategies.
pub fn table(check: &Check) -> String {
    let mut out = format!(
        "path {}, e_max {} m; (1b) at {:.3} m/s (bisected on the nominal plant), SMRC at speed_nominal\n\n",
        check.path, check.e_max_m, check.fixed_speed_m_s
    );
    out.push_str("| plant | T1b (s) | max error / e_max (1b) | T3 (s) | max error / e_max (3) |\n");
    out.push_str("|---|---|---|---|---|\n");
    for row in &check.rows {
        out.push_str(&format!(
            "| {} | {} | {:.3} | {} | {:.3} |\n",
            row.model.name,
            time(&row.fixed),
            row.fixed.max_tracking_error_m / check.e_max_m,
            time(&row.smrc),
            row.smrc.max_tracking_error_m / check.e_max_m,
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_wrong_models_stay_within_the_sweeps_ranges() {
        let models = wrong_models();
        assert_eq!(models[0].plant, PlantDraw::nominal());
        for model in &models {
            let p = model.plant;
            assert!((0.6..=1.4).contains(&p.damping_scale), "{}", model.name);
            assert!((0.7..=1.3).contains(&p.added_mass_scale), "{}", model.name);
            // 11.77 N is the sweep's lower end of the thrust (docs/sweeps.md).
            assert!(p.thrust_max_n >= 11.76, "{}", model.name);
            let current = p.current_ned_m_s.iter().map(|c| c * c).sum::<f64>().sqrt();
            assert!(current <= CURRENT_M_S + 1e-12, "{}", model.name);
        }
        // Each current direction once, all of the same speed.
        let currents: Vec<_> =
            models.iter().filter(|m| m.name.starts_with("current")).map(|m| m.plant).collect();
        assert_eq!(currents.len(), 4);
    }

    #[test]
    fn the_names_say_what_differs_as_the_robustness_table_reads() {
        // The row names of docs/smrc.md's robustness tables, made from the constants.
        let names: Vec<String> = wrong_models().into_iter().map(|m| m.name).collect();
        let expected = [
            "nominal",
            "damping x0.7",
            "damping x1.3",
            "added mass x0.7",
            "added mass x1.3",
            "thrust x0.8",
            "current 0.2 m/s to north",
            "current 0.2 m/s to east",
            "current 0.2 m/s to south",
            "current 0.2 m/s to west",
            "all: damping x1.3, added mass x1.3, thrust x0.8, current to south",
        ];
        assert_eq!(names, expected);
        // North is +x, east +y in NED.
        let east = &wrong_models()[7];
        assert_eq!(east.plant.current_ned_m_s, [0.0, CURRENT_M_S, 0.0], "{}", east.name);
    }
}
