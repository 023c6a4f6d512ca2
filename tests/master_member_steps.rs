//! Member steps (docs/master.md, "Member steps") with the two FMUs of dist/: SmrcController
//! declares itself sampled at its `sample_period` (a vendor annotation of its
//! modelDescription.xml), so the master steps it every T_s while the plant steps every
//! 10 ms; every value of every row must be what stepping both every 10 ms gives, in both
//! orders, with the FMI 2.0 and the FMI 3.0 FMUs. A step given with `member_step` overrides
//! the annotation; one that is not a whole
//! multiple of the communication step is refused. Needs dist/ (scripts/dist).

use std::path::Path;

use cosim_master::{
    CoSimError, CoSimulation, Fmu, Order, Recording, Session, SimulationResult, VariablePath,
};

/// The plant's communication step, s (its DefaultExperiment stepSize).
const STEP_S: f64 = 0.01;
/// SmrcController's default sample period T_s, s (its `sample_period`).
const SAMPLE_PERIOD_S: f64 = 0.1;

fn dist(name: &str) -> Fmu {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("dist").join(name);
    assert!(path.is_file(), "{} is missing: build the FMUs first (scripts/dist)", path.display());
    Fmu::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// The closed loop of the FMUs of `dist/<folder>` (`""` for FMI 2.0, `"fmi3/"`) on `path`
/// with SMRC on, at `step_s`, to `stop_s`, every output recorded unless `recorded` names some.
fn closed_loop(
    folder: &str,
    path: &str,
    order: Order,
    step_s: f64,
    stop_s: f64,
    recorded: &[&str],
) -> CoSimulation {
    let mut sim = CoSimulation::new();
    sim.add("controller", dist(&format!("{folder}SmrcController.fmu"))).unwrap();
    sim.add("plant", dist(&format!("{folder}CiscreaAuv.fmu"))).unwrap();
    sim.connect_by_name()
        .set_assignment(&format!("controller.path={path}"))
        .unwrap()
        .set_assignment("controller.smrc_enabled=true")
        .unwrap()
        .order(order)
        .step_size(step_s)
        .stop_time(stop_s);
    if !recorded.is_empty() {
        let paths = recorded.iter().map(|p| VariablePath::parse(p).unwrap()).collect();
        sim.record(Recording::Selected(paths));
    }
    sim
}

/// One run of `sim`, and each member's step in it as a count of communication steps.
fn run(sim: &CoSimulation) -> (SimulationResult, Vec<u64>) {
    let mut session: Session = sim.session().unwrap_or_else(|e| panic!("{e}"));
    let result = session.run().unwrap_or_else(|e| panic!("{e}"));
    (result, session.member_every().to_vec())
}

/// Every value of `a` and `b`, row by row, the same to the bit.
fn assert_same_bits(a: &SimulationResult, b: &SimulationResult, what: &str) {
    assert_eq!(a.columns(), b.columns(), "{what}: columns");
    assert_eq!(a.rows(), b.rows(), "{what}: rows");
    for row in 0..a.rows() {
        let (x, y) = (a.row(row), b.row(row));
        for (column, (u, v)) in x.iter().zip(y).enumerate() {
            assert!(
                u.to_bits() == v.to_bits(),
                "{what}: row {row} (t = {}), column {}: {u} against {v}",
                x[0],
                a.columns()[column]
            );
        }
    }
}

#[test]
fn the_sampled_controller_is_stepped_at_its_samples_and_computes_every_row_to_the_bit() {
    let cases = [("", "benchmark", 45.0), ("", "lawnmower", 40.0), ("", "square", 30.05)];
    let fmi3 = [("fmi3/", "benchmark", 45.0), ("fmi3/", "square", 30.05)];
    for (folder, path, stop_s) in cases.into_iter().chain(fmi3) {
        for order in [Order::GaussSeidel, Order::Jacobi] {
            let what = format!("{folder}{path}, {order:?}, to {stop_s} s");
            let sim = closed_loop(folder, path, order, STEP_S, stop_s, &[]);
            let (sampled, every) = run(&sim);
            assert_eq!(every, [10, 1], "{what}: the controller every T_s, the plant every h");
            let mut every_step = sim.clone();
            every_step.member_step("controller", STEP_S);
            let (reference, every) = run(&every_step);
            assert_eq!(every, [1, 1], "{what}: a member step of h steps at every h");
            assert_same_bits(&reference, &sampled, &what);
            let mut given = sim.clone();
            given.member_step("controller", SAMPLE_PERIOD_S);
            assert_same_bits(&reference, &run(&given).0, &format!("{what}, member_step T_s"));
            // The loop moved: the vehicle left the origin and the controller's outputs
            // changed, so equal rows are not those of two idle runs.
            let x = reference.column("plant.x").unwrap();
            assert!(x.iter().any(|v| v.abs() > 1.0), "{what}: the vehicle stays near x = 0");
            let lambda = reference.column("controller.lambda").unwrap();
            assert!(lambda.last().unwrap() > &1.0, "{what}: lambda stays near 0");
        }
    }
}

#[test]
fn with_only_controller_outputs_recorded_the_rows_are_the_same() {
    // Then the plant's outputs are read only before the controller's steps.
    let recorded = ["controller.tracking_error", "controller.lambda", "controller.path_complete"];
    for order in [Order::GaussSeidel, Order::Jacobi] {
        let sim = closed_loop("", "benchmark", order, STEP_S, 45.0, &recorded);
        let mut every_step = sim.clone();
        every_step.member_step("controller", STEP_S);
        let what = format!("{order:?}, controller outputs only");
        assert_same_bits(&run(&every_step).0, &run(&sim).0, &what);
    }
}

#[test]
fn the_controllers_step_follows_its_sample_period_where_it_is_a_whole_multiple() {
    // (sample_period, communication step) -> the controller's step in communication steps.
    for (period_s, step_s, expected) in [
        (0.05, 0.01, 5),
        (0.2, 0.02, 10),
        (0.03, 0.02, 1), // 1.5 steps: every step, as any FMU
        (0.1, 0.1, 1),   // the communication step is the sample period
        (0.1, 0.2, 1),   // longer than the sample period
    ] {
        let mut sim = closed_loop("", "benchmark", Order::GaussSeidel, step_s, 5.0, &[]);
        sim.set_assignment(&format!("controller.sample_period={period_s}")).unwrap();
        let (sampled, every) = run(&sim);
        assert_eq!(every, [expected, 1], "sample period {period_s} s at a step of {step_s} s");
        let mut every_step = sim.clone();
        every_step.member_step("controller", step_s);
        let what = format!("sample period {period_s} s, step {step_s} s");
        assert_same_bits(&run(&every_step).0, &sampled, &what);
    }
}

#[test]
fn a_member_step_that_is_not_a_whole_multiple_is_refused() {
    for step_s in [0.015, 0.005, 0.0, -0.1, f64::NAN] {
        let mut sim = closed_loop("", "benchmark", Order::GaussSeidel, STEP_S, 1.0, &[]);
        sim.member_step("controller", step_s);
        match sim.run() {
            Err(CoSimError::BadMemberStep { instance, .. }) => assert_eq!(instance, "controller"),
            other => panic!("a member step of {step_s} s: {other:?}"),
        }
    }
    let mut sim = closed_loop("", "benchmark", Order::GaussSeidel, STEP_S, 1.0, &[]);
    sim.member_step("nobody", SAMPLE_PERIOD_S);
    assert!(matches!(sim.run(), Err(CoSimError::UnknownInstance(name)) if name == "nobody"));
}
