//! The controller FMU through the export layer (`fmi_export::harness`, no C ABI): sampling and
//! held outputs, initial outputs, refusals at initialization, resources, FMU states, and the
//! closed loop with the plant equal, bit for bit, to the same loop with `smrc_control`'s
//! controller called natively.

use ciscrea_contract::{POSE, THRUSTER_COUNT};
use ciscrea_physics::{Vehicle, VehicleParams};
use fmi_export::fmi2::{fmi2Error, fmi2OK, fmi2Status, fmi2Warning};
use fmi_export::fsm::State;
use fmi_export::harness::Harness;
use fmu_model::Interface;
use smrc_control::path::load_path;
use smrc_control::{Controller, ControllerOutput, ControllerParams, Measurement};
use smrc_controller_fmu::{SAMPLE_PATH_FILE, SmrcController};

/// The benchmark path (`0 0 0; 6 0 0; 6 3 0; 1 3 0; 1 4 0; 6 4 0; 6 7 0; 0 7 0`, radius 0.3):
/// 29 m of legs, six 90-degree corners, each rounded by an arc of r pi / 2 in place of 2 r of
/// legs.
fn benchmark_length_m() -> f64 {
    let r = 0.3;
    29.0 - 6.0 * (2.0 * r - r * std::f64::consts::FRAC_PI_2)
}

fn controller(path: &str) -> Harness<SmrcController> {
    let mut h = Harness::new().expect("the controller instantiates");
    ok(h.set_string("path", path), &h);
    h
}

fn initialized(path: &str) -> Harness<SmrcController> {
    let mut h = controller(path);
    h.initialize(0.0);
    h
}

fn ok(status: fmi2Status, h: &Harness<SmrcController>) {
    assert_eq!(status, fmi2OK, "{}", h.last_message());
}

fn commands(h: &mut Harness<SmrcController>) -> [f64; THRUSTER_COUNT] {
    std::array::from_fn(|i| h.real(&format!("thruster_cmd[{}]", i + 1)))
}

/// Every output of the FMU as an importer reads it: the Reals as bits, then the Booleans.
#[derive(Debug, PartialEq)]
struct Outputs {
    reals: Vec<u64>,
    flags: Vec<bool>,
}

const REAL_OUTPUTS: [&str; 9] = [
    "lambda",
    "lambda_dot",
    "x_ref",
    "y_ref",
    "z_ref",
    "psi_ref",
    "tracking_error",
    "sigma",
    "path_length",
];
const FLAG_OUTPUTS: [&str; 3] = ["smrc_active", "path_complete", "thrust_saturated"];

fn outputs(h: &mut Harness<SmrcController>) -> Outputs {
    let mut reals: Vec<u64> = commands(h).iter().map(|c| c.to_bits()).collect();
    reals.extend(REAL_OUTPUTS.map(|name| h.real(name).to_bits()));
    Outputs { reals, flags: FLAG_OUTPUTS.map(|name| h.boolean(name)).to_vec() }
}

/// The FMU's outputs for a sample of the native controller, as the FMU's documentation maps
/// them (same order as [`outputs`]).
fn expected(o: &ControllerOutput, path_length_m: f64) -> Outputs {
    let mut reals: Vec<u64> = o.thruster_cmd.iter().map(|c| c.to_bits()).collect();
    reals.extend(
        [
            o.lambda_m,
            o.lambda_dot_m_s,
            o.reference_m.x,
            o.reference_m.y,
            o.reference_m.z,
            o.heading_ref_rad,
            o.tracking_error_m,
            o.sigma_m,
            path_length_m,
        ]
        .map(f64::to_bits),
    );
    Outputs { reals, flags: vec![o.smrc_active, o.path_complete, o.saturated] }
}

/// The plant's pose and velocity in the contract's order (eta, then nu).
fn pose_of(vehicle: &Vehicle) -> [f64; 12] {
    let (eta, nu) = (vehicle.eta(), vehicle.nu());
    std::array::from_fn(|i| if i < 6 { eta[i] } else { nu[i - 6] })
}

/// Plant outputs into controller inputs, as the master connects them (same names).
fn connect(vehicle: &Vehicle, h: &mut Harness<SmrcController>) {
    for (signal, value) in POSE.iter().zip(pose_of(vehicle)) {
        ok(h.set_real(signal.name, value), h);
    }
}

fn warnings(h: &Harness<SmrcController>) -> Vec<String> {
    h.records().into_iter().filter(|r| r.status == fmi2Warning).map(|r| r.message).collect()
}

#[test]
fn closed_loop_through_the_fmu_equals_the_native_loop() {
    // The same loop twice: plant stepped natively, commands held over each communication
    // step; the controller once through the FMU, once as smrc_control::Controller sampled
    // every T_s. With two communication steps per sample the FMU must hold its outputs.
    let params = ControllerParams::default();
    let period = params.sample_period_s;
    let path = load_path("benchmark", None).unwrap();
    let start = path.sample(0.0);
    let mut vehicle_params = VehicleParams::default();
    vehicle_params.initial_eta[0] = start.position_m.x;
    vehicle_params.initial_eta[1] = start.position_m.y;
    vehicle_params.initial_eta[2] = start.position_m.z;
    vehicle_params.initial_eta[5] = start.heading_rad;
    let time_limit_s = 300.0;
    for per_sample in [1u64, 2] {
        let step = period / per_sample as f64;
        let mut fmu_plant = Vehicle::new(vehicle_params.clone()).unwrap();
        let mut fmu = controller("benchmark");
        connect(&fmu_plant, &mut fmu);
        fmu.initialize(0.0);
        let mut native_plant = Vehicle::new(vehicle_params.clone()).unwrap();
        let mut native = Controller::new(params, path.clone()).unwrap();
        let length = benchmark_length_m();
        assert!((fmu.real("path_length") - length).abs() < 1e-12);
        let length = fmu.real("path_length");
        // Initial outputs: sample 0 evaluated without advancing.
        let initial = native.evaluate(&Measurement::from_pose(&pose_of(&native_plant)));
        assert_eq!(outputs(&mut fmu), expected(&initial, length));

        let mut held = ControllerOutput::default();
        let mut complete_at = None;
        let steps = (time_limit_s / step) as u64;
        for k in 0..steps {
            connect(&fmu_plant, &mut fmu);
            ok(fmu.do_step(k as f64 * step, step), &fmu);
            if k % per_sample == 0 {
                held = native.step(&Measurement::from_pose(&pose_of(&native_plant)));
            }
            assert_eq!(outputs(&mut fmu), expected(&held, length), "{per_sample}: step {k}");
            fmu_plant.set_commands(commands(&mut fmu));
            fmu_plant.step(step).unwrap();
            native_plant.set_commands(held.thruster_cmd);
            native_plant.step(step).unwrap();
            assert!(fmu_plant == native_plant, "{per_sample}: plants differ after step {k}");
            if held.path_complete {
                complete_at = Some(k);
                break;
            }
        }
        let k = complete_at.expect("the mission completes within 300 s");
        // The reference went the whole path: lambda = L (it stops there).
        assert_eq!(fmu.real("lambda"), length);
        assert!(k > 100, "{per_sample}: a 28 m path at about 1 m/s takes more than 10 s");
        assert!(warnings(&fmu).is_empty(), "{:?}", warnings(&fmu));
    }
}

#[test]
fn outputs_are_held_between_sample_instants() {
    let mut h = initialized("square");
    // Half the sample period: a new sample every other step only.
    let step = 0.05;
    let mut held = Vec::new();
    for k in 0..40u64 {
        ok(h.set_real("x", -0.01 * k as f64), &h); // inputs change every step
        ok(h.do_step(k as f64 * step, step), &h);
        held.push(outputs(&mut h));
    }
    for (i, pair) in held.chunks(2).enumerate() {
        assert_eq!(pair[0], pair[1], "changed inside sample period {i}");
    }
    for i in 1..20 {
        assert_ne!(held[2 * i], held[2 * i - 1], "sample {i} computed nothing new");
    }
    let lambda = |o: &Outputs| f64::from_bits(o.reals[THRUSTER_COUNT]);
    assert!(lambda(&held[39]) > lambda(&held[1]), "the reference did not move");
    assert!(warnings(&h).is_empty(), "a divisor step is as designed: {:?}", warnings(&h));
}

#[test]
fn initial_outputs_come_from_the_initial_inputs() {
    let mut h = controller("benchmark");
    ok(h.set_real("x", -1.0), &h); // 1 m behind the start, facing north
    h.initialize(0.0);
    // The benchmark starts at the origin, going north.
    assert_eq!(h.real("tracking_error"), 1.0);
    assert_eq!(h.real("lambda"), 0.0);
    assert_eq!((h.real("x_ref"), h.real("y_ref"), h.real("z_ref")), (0.0, 0.0, 0.0));
    assert_eq!(h.real("psi_ref"), 0.0);
    // A forward push: all four horizontal thrusters positive (their axes at +-45 degrees to
    // the body x axis; docs/plant.md, "Layout").
    let u = commands(&mut h);
    assert!(u[..4].iter().all(|c| *c > 0.0), "{u:?}");
    let length = h.real("path_length");
    assert!((length - benchmark_length_m()).abs() < 1e-12, "L = {length}");
    // The same as the native controller evaluated on the same measurement.
    let native =
        Controller::new(ControllerParams::default(), load_path("benchmark", None).unwrap())
            .unwrap();
    let mut pose = [0.0; 12];
    pose[0] = -1.0;
    let sample_0 = native.evaluate(&Measurement::from_pose(&pose));
    assert_eq!(outputs(&mut h), expected(&sample_0, length));
    // The first step computes sample 0 again, from the inputs at the start time.
    ok(h.set_real("x", -2.0), &h);
    ok(h.do_step(0.0, 0.1), &h);
    assert_eq!(h.real("tracking_error"), 2.0);
    assert_eq!(h.real("lambda"), 0.0, "sample 0 is at lambda 0");
}

#[test]
fn a_step_longer_than_the_sample_period_is_ok_and_said_once() {
    let mut h = initialized("benchmark");
    let step = 0.2;
    assert_eq!(h.do_step(0.0, step), fmi2OK);
    assert_eq!(h.do_step(step, step), fmi2OK);
    let said = warnings(&h);
    assert_eq!(said.len(), 1, "said once: {said:?}");
    assert!(said[0].contains("does not divide sample_period"), "{}", said[0]);
    // Two samples per step, each from the inputs at the step's start (all zero here): after
    // two steps the held outputs are those of sample 3, as the native controller gives them.
    let mut native =
        Controller::new(ControllerParams::default(), load_path("benchmark", None).unwrap())
            .unwrap();
    let at_rest = Measurement::from_pose(&[0.0; 12]);
    let mut sample = native.step(&at_rest);
    for _ in 1..4 {
        sample = native.step(&at_rest);
    }
    let length = h.real("path_length");
    assert_eq!(outputs(&mut h), expected(&sample, length));
    assert!(sample.lambda_m > 0.0, "lambda keeps real time");
}

#[test]
fn a_sample_instant_that_is_not_a_communication_point_is_ok_and_said_once() {
    let mut h = initialized("benchmark");
    ok(h.do_step(0.0, 0.05), &h); // sample 0 at the step's start: as designed
    assert!(warnings(&h).is_empty());
    // The step from 0.05 s holds the instant 0.1 s, computed from the inputs at 0.05 s.
    ok(h.do_step(0.05, 0.1), &h);
    assert_eq!(warnings(&h).len(), 1);
    ok(h.do_step(0.15, 0.1), &h);
    assert_eq!(warnings(&h).len(), 1, "said once");
}

/// At any communication step h the outputs at each communication point are those of the
/// designed sampled controller on the input signal FMI defines (each value held from its
/// communication point to the next): samples at k T_s (T_s = 0.1 s), sample k from the input
/// set at the last communication point at or before k T_s, the outputs at a communication
/// point those of the last sample before it. Computed here with the native controller,
/// sample by sample, independently of the FMU's step bookkeeping.
#[test]
fn any_communication_step_gives_the_designed_samples_at_every_communication_point() {
    let period = ControllerParams::default().sample_period_s;
    // An input that changes at every communication point: x at point n.
    let x_at = |n: u64| -0.01 * n as f64;
    for h_s in [0.01, 0.03, 0.12, 0.25] {
        let mut fmu = initialized("benchmark");
        let mut native =
            Controller::new(ControllerParams::default(), load_path("benchmark", None).unwrap())
                .unwrap();
        let mut latest = None;
        let mut next_sample = 0u64;
        for n in 0..40u64 {
            let t = n as f64 * h_s;
            ok(fmu.set_real("x", x_at(n)), &fmu);
            assert_eq!(fmu.do_step(t, h_s), fmi2OK, "h = {h_s} s, t = {t} s");
            // The native samples in [t, t + h), from the input held since t.
            let end = (n + 1) as f64 * h_s;
            while (next_sample as f64) * period < end - 1e-9 {
                let mut pose = [0.0; 12];
                pose[0] = x_at(n);
                latest = Some(native.step(&Measurement::from_pose(&pose)));
                next_sample += 1;
            }
            let length = fmu.real("path_length");
            let latest = latest.as_ref().expect("sample 0 is in the first step");
            assert_eq!(outputs(&mut fmu), expected(latest, length), "h = {h_s} s, t = {end} s");
        }
        let said = warnings(&fmu);
        let divides = h_s == 0.01;
        assert_eq!(said.len(), if divides { 0 } else { 1 }, "h = {h_s} s: {said:?}");
    }
}

#[test]
fn a_resource_location_the_fmu_cannot_use_is_reported_with_its_reason() {
    for (location, reason) in [
        ("file:///nonexistent/", "/nonexistent/ does not exist"),
        ("file://otherhost/resources", "otherhost"),
        ("http://example.org/resources", "http"),
    ] {
        let mut h = Harness::<SmrcController>::with_resource_location(Some(location))
            .expect("the controller needs no resources to instantiate");
        ok(h.set_string("path", "file:paths/benchmark.txt"), &h);
        ok(h.enter_initialization(0.0, None), &h);
        assert_eq!(h.exit_initialization(), fmi2Error);
        let message = h.last_message();
        assert!(
            message.contains("resources folder is unusable") && message.contains(reason),
            "{location}: {message}"
        );
        assert!(!message.contains("gave no file://"), "{message}");
    }
}

#[test]
fn paths_that_overflow_are_refused_and_no_output_is_ever_non_finite() {
    for (path, expected) in [
        ("-1e308 0 0; 1e308 0 0", "point 1, field x: -1e308 m is beyond the largest coordinate"),
        ("0 0 0; 1e200 0 0", "point 2, field x: 1e200 m is beyond the largest coordinate"),
        ("0 0 0; 0 0 1e8", "point 2, field z: 1e8 m is beyond"),
    ] {
        let mut h = controller(path);
        ok(h.enter_initialization(0.0, None), &h);
        assert_eq!(h.exit_initialization(), fmi2Error, "{path}");
        assert!(h.last_message().contains(expected), "{path}: {}", h.last_message());
    }
    // The largest accepted path is finite everywhere: L = 2e7 m.
    let mut h = initialized("-1e7 0 0; 1e7 0 0");
    ok(h.do_step(0.0, 0.1), &h);
    assert_eq!(h.real("path_length"), 2e7);
    assert!(commands(&mut h).iter().all(|c| c.is_finite()));
    // A measured pose so far away that the error's norm overflows: fmi2Error, not NaN/inf.
    ok(h.set_real("x", 1e300), &h);
    ok(h.set_real("y", 1e300), &h);
    assert_eq!(h.do_step(0.1, 0.1), fmi2Error);
    let message = h.last_message();
    assert!(message.contains("would be inf") || message.contains("would be NaN"), "{message}");
    assert!(message.contains("x = 1e300"), "{message}");
}

#[test]
fn bad_paths_and_parameters_are_refused_at_initialization_with_their_place() {
    let refused = |h: &mut Harness<SmrcController>| {
        ok(h.enter_initialization(0.0, None), h);
        assert_eq!(h.exit_initialization(), fmi2Error);
        assert_eq!(h.instance().layer.state, State::Error);
        h.last_message()
    };
    let mut h = controller("0 0 0; 4 y 0");
    assert_eq!(
        refused(&mut h),
        "fmi2ExitInitializationMode: parameter path = \"0 0 0; 4 y 0\": point 2, field y: \
         'y' is not a number"
    );
    // The error state admits a reset, after which a good path initializes.
    ok(h.reset(), &h);
    ok(h.set_string("path", "square"), &h);
    h.initialize(0.0);

    let message = refused(&mut controller("file:paths/benchmark.txt"));
    assert!(
        message.contains("resources folder is unusable: the resource location is NULL"),
        "{message}"
    );

    for (value, expected) in [
        (0.0, "parameter sample_period = 0 is out of range"),
        (
            5e-5,
            "parameter sample_period = 0.00005 is out of range: it must be finite and >= 1e-4 s",
        ),
    ] {
        let mut h = controller("benchmark");
        ok(h.set_real("sample_period", value), &h);
        let message = refused(&mut h);
        assert!(message.contains(expected), "{message}");
    }
    for (name, message) in [
        ("e_max", "parameter e_max = 0 is out of range"),
        ("preview_thrust_fraction", "parameter preview_thrust_fraction = 0 is out of range"),
    ] {
        let mut h = controller("benchmark");
        ok(h.set_real(name, 0.0), &h);
        let refusal = refused(&mut h);
        assert!(refusal.contains(message), "{refusal}");
    }
}

#[test]
fn the_shipped_sample_path_file_is_the_benchmark() {
    let dir = std::env::temp_dir().join(format!("smrc-fmu-resources-{}", std::process::id()));
    let resources = SmrcController::info().resources;
    assert!(resources.iter().any(|r| r.path == SAMPLE_PATH_FILE));
    for resource in resources {
        let file = dir.join(&resource.path);
        std::fs::create_dir_all(file.parent().unwrap()).unwrap();
        std::fs::write(file, resource.contents).unwrap();
    }
    let from_file = |path: &str| {
        let mut h = Harness::<SmrcController>::with_resources(&dir).unwrap();
        ok(h.set_string("path", path), &h);
        h
    };
    let mut file = from_file(&format!("file:{SAMPLE_PATH_FILE}"));
    file.initialize(0.0);
    let length = file.real("path_length");
    assert!((length - benchmark_length_m()).abs() < 1e-12, "L = {length}");
    // The same controller as the named path: the same outputs, step after step.
    let mut named = initialized("benchmark");
    for k in 0..50 {
        let x = 0.02 * k as f64;
        ok(file.set_real("x", x), &file);
        ok(named.set_real("x", x), &named);
        ok(file.do_step(k as f64 * 0.1, 0.1), &file);
        ok(named.do_step(k as f64 * 0.1, 0.1), &named);
        assert_eq!(outputs(&mut file), outputs(&mut named), "step {k}");
    }

    let mut missing = from_file("file:paths/missing.txt");
    ok(missing.enter_initialization(0.0, None), &missing);
    assert_eq!(missing.exit_initialization(), fmi2Error);
    let message = missing.last_message();
    assert!(message.contains("missing.txt does not exist"), "{message}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_serialized_state_continues_bit_for_bit() {
    let mut h = initialized("zigzag");
    for k in 0..15 {
        ok(h.set_real("y", 0.02 * k as f64), &h);
        ok(h.do_step(k as f64 * 0.1, 0.1), &h);
    }
    let bytes = h.serialize_state();
    // Into another instance that only was instantiated (with the default path): it continues
    // on the zigzag from t = 1.5 s.
    let mut restored = Harness::<SmrcController>::new().unwrap();
    assert_eq!(restored.restore_state(&bytes), fmi2OK);
    assert_eq!(restored.instance().layer.state, State::StepComplete);
    for k in 15..30 {
        for h in [&mut h, &mut restored] {
            ok(h.set_real("x", 0.03 * k as f64), h);
            ok(h.do_step(k as f64 * 0.1, 0.1), h);
        }
        assert_eq!(outputs(&mut h), outputs(&mut restored), "step {k}");
    }
    assert!(h.serialize_state() == restored.serialize_state(), "the whole state, bit for bit");
    assert!(h.real("lambda") > 0.0);
}

#[test]
fn a_switch_amplitude_below_speed_nominal_is_warned_about() {
    // docs/smrc.md, step 2: W >= speed_nominal, or the switching can not stop the reference.
    let mut h = controller("benchmark");
    ok(h.set_real("speed_nominal", 1.0), &h);
    ok(h.set_real("switch_amplitude", 0.5), &h);
    h.initialize(0.0);
    let said = warnings(&h);
    assert!(
        said.iter()
            .any(|w| w.contains("switch_amplitude = 0.5") && w.contains("speed_nominal = 1")),
        "{said:?}"
    );
    // W = speed_nominal holds the bound; so do the defaults.
    let mut h = controller("benchmark");
    ok(h.set_real("speed_nominal", 0.5), &h);
    ok(h.set_real("switch_amplitude", 0.5), &h);
    h.initialize(0.0);
    assert!(warnings(&h).is_empty(), "{:?}", warnings(&h));
    let h = initialized("benchmark");
    assert!(warnings(&h).is_empty(), "{:?}", warnings(&h));
}
