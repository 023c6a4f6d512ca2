//! The parameter registry: complete, consistent, and each entry reads and writes its own
//! field.

use ciscrea_physics::params::{PARAMS, ParamKind, param};
use ciscrea_physics::{Vehicle, VehicleParams};

#[test]
fn names_are_unique_and_defaults_valid() {
    let mut names: Vec<_> = PARAMS.iter().map(|p| p.name).collect();
    names.sort();
    let count = names.len();
    names.dedup();
    assert_eq!(names.len(), count, "duplicate parameter names");
    assert!(VehicleParams::default().validate().is_ok());
    for spec in PARAMS {
        let value = spec.default_value();
        assert!(value >= spec.min && value <= spec.max, "{}", spec.name);
        assert!(!spec.description.is_empty() && !spec.provenance.basis().is_empty());
    }
}

#[test]
fn every_entry_sets_its_own_field_only() {
    for spec in PARAMS {
        let mut params = VehicleParams::default();
        let new_value = match spec.kind {
            ParamKind::Boolean => 1.0 - spec.default_value(),
            ParamKind::Real => spec.default_value() * 0.5 + 0.125,
        };
        (spec.set)(&mut params, new_value);
        assert_eq!((spec.get)(&params), new_value, "{}", spec.name);
        for other in PARAMS.iter().filter(|o| o.name != spec.name) {
            assert_eq!(
                (other.get)(&params),
                other.default_value(),
                "setting {} changed {}",
                spec.name,
                other.name
            );
        }
    }
}

#[test]
fn the_vehicle_class_is_fully_parametrized() {
    // 32 vehicle parameters, 5 per thruster, 12 initial values.
    assert_eq!(PARAMS.len(), 32 + 6 * 5 + 12);
    for name in [
        "mass",
        "buoyancy",
        "bg_z",
        "thruster_heading[4]",
        "psi0",
        "r0",
    ] {
        assert!(param(name).is_some(), "{name}");
    }
}

#[test]
fn invalid_parameters_are_refused_with_their_name() {
    let params = VehicleParams {
        dead_zone: 1.0,
        ..VehicleParams::default()
    };
    let error = Vehicle::new(params).unwrap_err();
    assert_eq!(error.name, "dead_zone");
    let params = VehicleParams {
        mass_kg: f64::NAN,
        ..VehicleParams::default()
    };
    assert_eq!(Vehicle::new(params).unwrap_err().name, "mass");
    let params = VehicleParams {
        internal_step_s: 0.0,
        ..VehicleParams::default()
    };
    assert!(Vehicle::new(params).is_err());
}
