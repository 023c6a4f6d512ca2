//! The controller FMU through its model trait (no FFI): sampling, held outputs, initial
//! outputs, parameter and path errors, resources, and the closed loop with the plant
//! equal to the pure-Rust loop of `smrc_control::sim`.

use ciscrea_physics::{Vehicle, VehicleParams};
use fmu_model::{Experiment, FmuModel, InstantiationContext, Log, StepRequest};
use nalgebra::Vector6;
use smrc_control::ControllerParams;
use smrc_control::path::load_path;
use smrc_control::sim::run_mission;
use smrc_controller_fmu::SmrcController;
use smrc_controller_fmu::variables::*;

#[derive(Default)]
struct TestLog {
    warnings: Vec<String>,
}

impl Log for TestLog {
    fn info(&mut self, _category: &str, _message: &str) {}
    fn warning(&mut self, _category: &str, message: &str) {
        self.warnings.push(message.to_string());
    }
    fn enabled(&self, _category: &str) -> bool {
        true
    }
}

fn context(resource_dir: Option<std::path::PathBuf>) -> InstantiationContext {
    InstantiationContext {
        instance_name: "controller".into(),
        resource_dir,
    }
}

fn initialized(path: &str, log: &mut TestLog) -> Result<SmrcController, fmu_model::ModelError> {
    let mut m = SmrcController::instantiate(&context(None))?;
    m.set_string(PATH, path)?;
    m.enter_initialization(
        &Experiment {
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
        },
        log,
    )?;
    m.exit_initialization(log)?;
    Ok(m)
}

fn commands(m: &SmrcController) -> [f64; 6] {
    std::array::from_fn(|i| m.get_real(FIRST_COMMAND + i as u32).unwrap())
}

fn step(m: &mut SmrcController, k: u64, h: f64, log: &mut TestLog) -> fmu_model::StepOutcome {
    m.do_step(
        &StepRequest {
            time: k as f64 * h,
            step_size: h,
            step_index: k,
        },
        log,
    )
    .unwrap()
}

/// Plant outputs into controller inputs, as the master connects them.
fn connect(vehicle: &Vehicle, m: &mut SmrcController) {
    let (eta, nu) = (vehicle.eta(), vehicle.nu());
    for i in 0..6 {
        m.set_real(FIRST_INPUT + i as u32, eta[i]).unwrap();
        m.set_real(FIRST_INPUT + 6 + i as u32, nu[i]).unwrap();
    }
}

#[test]
fn closed_loop_through_the_model_equals_the_pure_rust_loop() {
    let mut log = TestLog::default();
    let mut m = initialized("benchmark", &mut log).unwrap();
    let path = load_path("benchmark", None).unwrap();
    let start = path.sample(0.0);
    let params = VehicleParams {
        initial_eta: Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, start.heading_rad),
        ..Default::default()
    };
    let mut vehicle = Vehicle::new(params.clone()).unwrap();
    let reference = run_mission(&ControllerParams::default(), &path, &params, 300.0, true).unwrap();
    let h = ControllerParams::default().sample_period_s;
    for (k, expected) in reference.trace.iter().enumerate().take(200) {
        connect(&vehicle, &mut m);
        step(&mut m, k as u64, h, &mut log);
        assert_eq!(commands(&m), expected.output.thruster_cmd, "sample {k}");
        assert_eq!(m.get_real(LAMBDA).unwrap(), expected.output.lambda_m);
        assert_eq!(m.get_real(SIGMA).unwrap(), expected.output.sigma_m);
        assert_eq!(
            m.get_boolean(SMRC_ACTIVE).unwrap(),
            expected.output.smrc_active
        );
        vehicle.set_commands(commands(&m));
        vehicle.step(h).unwrap();
    }
    assert!(log.warnings.is_empty(), "{:?}", log.warnings);
}

#[test]
fn outputs_are_held_between_sample_instants() {
    let mut log = TestLog::default();
    let mut m = initialized("square", &mut log).unwrap();
    // Half the sample period: a new sample every other step only.
    let h = 0.05;
    let mut lambdas = Vec::new();
    for k in 0..40u64 {
        m.set_real(FIRST_INPUT, -0.01 * k as f64).unwrap(); // inputs change every step
        step(&mut m, k, h, &mut log);
        lambdas.push((m.get_real(LAMBDA).unwrap(), commands(&m)));
    }
    for pair in lambdas.chunks(2) {
        assert_eq!(pair[0], pair[1], "changed inside a sample period");
    }
    assert!(lambdas[39].0 > lambdas[1].0, "the reference did not move");
    assert!(
        log.warnings.is_empty(),
        "a divisor step is as designed: {:?}",
        log.warnings
    );
}

#[test]
fn initial_outputs_come_from_the_initial_inputs() {
    let mut log = TestLog::default();
    let mut m = SmrcController::instantiate(&context(None)).unwrap();
    m.set_real(FIRST_INPUT, -1.0).unwrap(); // 1 m behind the start, facing north
    m.enter_initialization(
        &Experiment {
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
        },
        &mut log,
    )
    .unwrap();
    m.exit_initialization(&mut log).unwrap();
    assert_eq!(m.get_real(TRACKING_ERROR).unwrap(), 1.0);
    assert_eq!(m.get_real(LAMBDA).unwrap(), 0.0);
    // A forward push: all four horizontal thrusters positive (ciscrea-model.md).
    let u = commands(&m);
    assert!(u[..4].iter().all(|c| *c > 0.0), "{u:?}");
    assert!(m.get_real(PATH_LENGTH).unwrap() > 28.0);
}

#[test]
fn a_step_longer_than_the_sample_period_warns_once() {
    let mut log = TestLog::default();
    let mut m = initialized("benchmark", &mut log).unwrap();
    let h = 0.2;
    assert!(step(&mut m, 0, h, &mut log).warning);
    assert!(!step(&mut m, 1, h, &mut log).warning);
    assert_eq!(log.warnings.len(), 1);
    assert!(log.warnings[0].contains("sample_period"));
    // Two samples per step: lambda keeps real time (4 samples after two steps).
    let four_samples = {
        let p = ControllerParams::default();
        let mut s = smrc_control::smrc::SmrcState::default();
        for _ in 0..4 {
            s = p.smrc.advance(&s, 0.0, p.sample_period_s, 100.0);
        }
        s.lambda_m
    };
    // The held output is sample 3's lambda (the state before the 4th advance).
    let lambda = m.get_real(LAMBDA).unwrap();
    assert!(lambda > 0.0 && lambda < four_samples);
}

#[test]
fn bad_paths_and_parameters_are_refused_at_initialization_with_their_place() {
    let mut log = TestLog::default();
    let e = initialized("0 0 0; 4 y 0", &mut log).unwrap_err();
    assert_eq!(
        e.message,
        "parameter path = \"0 0 0; 4 y 0\": point 2, field y: 'y' is not a number"
    );
    let e = initialized("file:paths/benchmark.txt", &mut log).unwrap_err();
    assert!(
        e.message.contains("resources folder is unknown"),
        "{}",
        e.message
    );

    let mut m = SmrcController::instantiate(&context(None)).unwrap();
    m.set_real(SAMPLE_PERIOD, 0.0).unwrap();
    let e = m.exit_initialization(&mut log).unwrap_err();
    assert!(e.message.contains("sample_period = 0"), "{}", e.message);
}

#[test]
fn the_shipped_sample_path_file_is_the_benchmark() {
    let dir = std::env::temp_dir().join(format!("smrc-fmu-resources-{}", std::process::id()));
    for (name, content) in SmrcController::info().resources {
        let file = dir.join(&name);
        std::fs::create_dir_all(file.parent().unwrap()).unwrap();
        std::fs::write(file, content).unwrap();
    }
    let mut log = TestLog::default();
    let mut m = SmrcController::instantiate(&context(Some(dir.clone()))).unwrap();
    m.set_string(PATH, "file:paths/benchmark.txt").unwrap();
    m.exit_initialization(&mut log).unwrap();
    let from_file = m.get_real(PATH_LENGTH).unwrap();
    let by_name = initialized("benchmark", &mut log)
        .unwrap()
        .get_real(PATH_LENGTH)
        .unwrap();
    assert_eq!(from_file, by_name);

    let mut m = SmrcController::instantiate(&context(Some(dir.clone()))).unwrap();
    m.set_string(PATH, "file:paths/missing.txt").unwrap();
    let e = m.exit_initialization(&mut log).unwrap_err();
    assert!(
        e.message.contains("missing.txt does not exist"),
        "{}",
        e.message
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_serialized_state_continues_bit_for_bit() {
    let mut log = TestLog::default();
    let mut m = initialized("zigzag", &mut log).unwrap();
    for k in 0..15 {
        m.set_real(FIRST_INPUT + 1, 0.02 * k as f64).unwrap();
        step(&mut m, k, 0.1, &mut log);
    }
    let bytes = bincode::serialize(&m).unwrap();
    let mut restored: SmrcController = bincode::deserialize(&bytes).unwrap();
    for k in 15..30 {
        for model in [&mut m, &mut restored] {
            model.set_real(FIRST_INPUT, 0.03 * k as f64).unwrap();
            step(model, k, 0.1, &mut log);
        }
        assert_eq!(commands(&m), commands(&restored));
        assert_eq!(
            m.get_real(LAMBDA).unwrap(),
            restored.get_real(LAMBDA).unwrap()
        );
    }
}

#[test]
fn a_switch_amplitude_below_speed_nominal_is_warned_about() {
    // smrc.md, step 2: W >= speed_nominal, or the switching can not stop the reference.
    let mut log = TestLog::default();
    let mut m = SmrcController::instantiate(&context(None)).unwrap();
    m.set_real(SPEED_NOMINAL, 1.0).unwrap();
    m.set_real(SWITCH_AMPLITUDE, 0.5).unwrap();
    m.exit_initialization(&mut log).unwrap();
    assert!(
        log.warnings
            .iter()
            .any(|w| w.contains("switch_amplitude = 0.5") && w.contains("speed_nominal = 1")),
        "{:?}",
        log.warnings
    );

    let mut quiet = TestLog::default();
    let mut m = SmrcController::instantiate(&context(None)).unwrap();
    m.exit_initialization(&mut quiet).unwrap();
    assert!(quiet.warnings.is_empty(), "{:?}", quiet.warnings);
}
