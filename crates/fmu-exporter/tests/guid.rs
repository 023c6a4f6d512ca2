//! The GUID and the file depend on the declaration only: the same declaration gives the same
//! bytes, and any change of a variable gives another GUID.

mod common;

use fmu_exporter::describe::model_description;
use fmu_model::{Variable, VariableType};

fn guid_of(xml: &str) -> String {
    let all = common::xml::elements(xml);
    all[0].get("guid").expect("guid attribute").to_string()
}

fn guid_with(change: impl FnOnce(&mut Vec<Variable>)) -> String {
    let mut variables = common::variables();
    change(&mut variables);
    guid_of(&model_description(&common::info(), &variables).expect("valid"))
}

#[test]
fn two_generations_are_identical() {
    let first = fmu_exporter::model_description_xml::<common::Tank>().unwrap();
    let second = fmu_exporter::model_description_xml::<common::Tank>().unwrap();
    assert_eq!(first, second);
    assert_eq!(guid_of(&first), guid_of(&second));
    // The GUID has the 8-4-4-4-12 form in braces.
    let guid = guid_of(&first);
    let groups: Vec<_> = guid
        .trim_matches(['{', '}'])
        .split('-')
        .map(str::len)
        .collect();
    assert_eq!(groups, [8, 4, 4, 4, 12], "{guid}");
}

#[test]
fn changing_a_variable_changes_the_guid() {
    let original = guid_with(|_| {});
    let unit = guid_with(|v| {
        if let VariableType::Real(a) = &mut v[0].kind {
            a.unit = Some("m/s2");
        }
    });
    let name = guid_with(|v| v[0].name = "inflow_rate".into());
    let start = guid_with(|v| {
        if let VariableType::Real(a) = &mut v[2].kind {
            a.start = Some(3.0);
        }
    });
    for (what, guid) in [("unit", &unit), ("name", &name), ("start", &start)] {
        assert_ne!(&original, guid, "changing the {what} must change the GUID");
    }
    assert_ne!(unit, name);
    assert_ne!(name, start);
}
