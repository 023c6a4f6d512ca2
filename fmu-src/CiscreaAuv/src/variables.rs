//! The FMU's variables (`shared/design/fmu-interface.md`, plant `CiscreaAuv`) and their
//! value references. Real value references:
//!
//! | range | variables |
//! |---|---|
//! | 1-6 | `thruster_cmd[1..6]` (input) |
//! | 7-9 | `current_north`, `current_east`, `current_down` (input) |
//! | 10-21 | `x y z phi theta psi u v w p q r` (output) |
//! | 22-27 | `thrust[1..6]` (output) |
//! | 100 + i | parameter i of `ciscrea_physics::PARAMS` (the Boolean `coriolis_enabled` too) |

use ciscrea_physics::THRUSTER_COUNT;
use ciscrea_physics::params::{PARAMS, ParamKind, ParamSpec};
use fmu_model::{ValueReference, Variable};

/// `thruster_cmd[i]` is `FIRST_COMMAND + i - 1`.
pub const FIRST_COMMAND: ValueReference = 1;
/// `current_north`, then east and down.
pub const FIRST_CURRENT: ValueReference = 7;
/// `x y z phi theta psi u v w p q r`, in this order.
pub const FIRST_POSE: ValueReference = 10;
/// `thrust[i]` is `FIRST_THRUST + i - 1`.
pub const FIRST_THRUST: ValueReference = 22;
/// Parameter i of the registry is `FIRST_PARAMETER + i`.
pub const FIRST_PARAMETER: ValueReference = 100;

/// What a value reference stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slot {
    Command(usize),
    Current(usize),
    /// Index into `eta` (0-5) or `6 + ` index into `nu`.
    Pose(usize),
    Thrust(usize),
    Parameter(usize),
}

const POSE_COUNT: u32 = 12;

/// The slot of a value reference, by its range.
pub fn slot(vr: ValueReference) -> Option<Slot> {
    let count = THRUSTER_COUNT as u32;
    match vr {
        v if (FIRST_COMMAND..FIRST_COMMAND + count).contains(&v) => {
            Some(Slot::Command((v - FIRST_COMMAND) as usize))
        }
        v if (FIRST_CURRENT..FIRST_CURRENT + 3).contains(&v) => {
            Some(Slot::Current((v - FIRST_CURRENT) as usize))
        }
        v if (FIRST_POSE..FIRST_POSE + POSE_COUNT).contains(&v) => {
            Some(Slot::Pose((v - FIRST_POSE) as usize))
        }
        v if (FIRST_THRUST..FIRST_THRUST + count).contains(&v) => {
            Some(Slot::Thrust((v - FIRST_THRUST) as usize))
        }
        v if v >= FIRST_PARAMETER && ((v - FIRST_PARAMETER) as usize) < PARAMS.len() => {
            Some(Slot::Parameter((v - FIRST_PARAMETER) as usize))
        }
        _ => None,
    }
}

/// (name, unit, quantity, display unit, description) of the 12 pose and velocity outputs.
const POSE_OUTPUTS: [(&str, &str, &str, Option<&str>, &str); 12] = [
    ("x", "m", "Position", None, "North position in NED (eta_1)"),
    ("y", "m", "Position", None, "East position in NED (eta_2)"),
    ("z", "m", "Position", None, "Depth, NED down (eta_3)"),
    (
        "phi",
        "rad",
        "Angle",
        Some("deg"),
        "Roll angle phi (zyx Euler, from the attitude quaternion)",
    ),
    (
        "theta",
        "rad",
        "Angle",
        Some("deg"),
        "Pitch angle theta (zyx Euler, from the attitude quaternion)",
    ),
    (
        "psi",
        "rad",
        "Angle",
        Some("deg"),
        "Yaw angle psi in (-pi, pi] (zyx Euler, from the attitude quaternion)",
    ),
    (
        "u",
        "m/s",
        "Velocity",
        None,
        "Surge velocity, body frame (nu_1)",
    ),
    (
        "v",
        "m/s",
        "Velocity",
        None,
        "Sway velocity, body frame (nu_2)",
    ),
    (
        "w",
        "m/s",
        "Velocity",
        None,
        "Heave velocity, body frame (nu_3)",
    ),
    (
        "p",
        "rad/s",
        "AngularVelocity",
        Some("deg/s"),
        "Roll rate, body frame (nu_4)",
    ),
    (
        "q",
        "rad/s",
        "AngularVelocity",
        Some("deg/s"),
        "Pitch rate, body frame (nu_5)",
    ),
    (
        "r",
        "rad/s",
        "AngularVelocity",
        Some("deg/s"),
        "Yaw rate, body frame (nu_6)",
    ),
];

const THRUSTER_NAMES: [&str; THRUSTER_COUNT] = [
    "front starboard",
    "front port",
    "rear starboard",
    "rear port",
    "starboard vertical",
    "port vertical",
];

/// A parameter's description for modelDescription.xml: what it is, then its provenance.
pub fn parameter_description(spec: &ParamSpec) -> String {
    format!(
        "{} [{}: {}]",
        spec.description,
        spec.provenance.tag(),
        spec.provenance.basis()
    )
}

fn parameter_variable(index: usize, spec: &ParamSpec) -> Variable {
    let vr = FIRST_PARAMETER + index as ValueReference;
    let description = parameter_description(spec);
    match spec.kind {
        ParamKind::Boolean => Variable::boolean(vr, spec.name, &description)
            .parameter()
            .start_boolean(spec.default_value() != 0.0),
        ParamKind::Real => {
            let mut variable = Variable::real(vr, spec.name, &description)
                .parameter()
                .unit(spec.unit)
                .start(spec.default_value());
            if spec.unit == "rad" {
                variable = variable.display_unit("deg");
            }
            if spec.unit == "rad/s" {
                variable = variable.display_unit("deg/s");
            }
            if spec.min.is_finite() {
                variable = variable.min(spec.min);
            }
            if spec.max.is_finite() {
                variable = variable.max(spec.max);
            }
            variable
        }
    }
}

/// Every variable of the FMU.
pub fn variables() -> Vec<Variable> {
    let mut variables = Vec::new();
    for (i, name) in THRUSTER_NAMES.iter().enumerate() {
        variables.push(
            Variable::real(
                FIRST_COMMAND + i as ValueReference,
                &format!("thruster_cmd[{}]", i + 1),
                &format!(
                    "Command of thruster {} ({name}), fraction of full thrust; saturating: \
                     values outside [-1, 1] are clamped with a warning",
                    i + 1
                ),
            )
            .input()
            .unit("1")
            .start(0.0)
            .min(-1.0)
            .max(1.0)
            .saturating(),
        );
    }
    for (i, axis) in ["north", "east", "down"].iter().enumerate() {
        variables.push(
            Variable::real(
                FIRST_CURRENT + i as ValueReference,
                &format!("current_{axis}"),
                &format!("Ocean current towards {axis}, NED, irrotational and uniform (tau_env)"),
            )
            .input()
            .unit("m/s")
            .quantity("Velocity")
            .start(0.0),
        );
    }
    for (i, (name, unit, quantity, display, description)) in POSE_OUTPUTS.iter().enumerate() {
        let mut variable = Variable::real(FIRST_POSE + i as ValueReference, name, description)
            .output()
            .unit(unit)
            .quantity(quantity);
        if let Some(display) = display {
            variable = variable.display_unit(display);
        }
        variables.push(variable);
    }
    for (i, name) in THRUSTER_NAMES.iter().enumerate() {
        let command = FIRST_COMMAND + i as ValueReference;
        variables.push(
            Variable::real(
                FIRST_THRUST + i as ValueReference,
                &format!("thrust[{}]", i + 1),
                &format!(
                    "Thrust delivered by thruster {} ({name}), after saturation, dead zone \
                     and lag",
                    i + 1
                ),
            )
            .output()
            .unit("N")
            .quantity("Force")
            // Without lag (thruster_time_constant = 0) the thrust follows the command at once.
            .depends_on(&[command]),
        );
    }
    for (index, spec) in PARAMS.iter().enumerate() {
        variables.push(parameter_variable(index, spec));
    }
    variables
}
