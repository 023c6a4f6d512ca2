//! modelDescription/FirstOrder.xml is what the code declares now (regenerate with
//! `scripts/dist --update-descriptions`).

use first_order_fmu::FirstOrder;
use fmu_exporter::committed::assert_current;

#[test]
fn committed_model_description_is_current() {
    assert_current::<FirstOrder>(env!("CARGO_MANIFEST_DIR"));
}
