//! modelDescription/CiscreaAuv.xml is what the code declares now (regenerate with
//! `scripts/dist --update-descriptions`).

use ciscrea_auv_fmu::CiscreaAuv;
use fmu_exporter::committed::assert_current;

#[test]
fn committed_model_description_is_current() {
    assert_current::<CiscreaAuv>(env!("CARGO_MANIFEST_DIR"));
}
