//! modelDescription/SmrcController.xml is what the code declares now (regenerate with
//! `scripts/dist --update-descriptions`).

use fmu_exporter::committed::assert_current;
use smrc_controller_fmu::SmrcController;

#[test]
fn committed_model_description_is_current() {
    assert_current::<SmrcController>(env!("CARGO_MANIFEST_DIR"));
}
