//! The check behind each FMU crate's `tests/model_description.rs`.

mod common;

use fmu_exporter::committed::{REGENERATE, check};

#[test]
fn passes_on_the_same_text_and_fails_with_the_fix_otherwise() {
    let dir = std::env::temp_dir().join(format!("fmu-exporter-committed-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("Tank.xml");

    let missing = check::<common::Tank>(&dir).unwrap_err();
    assert!(missing.contains(REGENERATE), "{missing}");

    let xml = fmu_exporter::model_description_xml::<common::Tank>().unwrap();
    std::fs::write(&path, &xml).unwrap();
    assert_eq!(check::<common::Tank>(&dir), Ok(()));

    std::fs::write(&path, xml.replace("Water level", "Old description")).unwrap();
    let stale = check::<common::Tank>(&dir).unwrap_err();
    assert!(
        stale.contains("out of date") && stale.contains(REGENERATE),
        "{stale}"
    );
    assert!(
        stale.contains("Old description"),
        "says what differs: {stale}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
