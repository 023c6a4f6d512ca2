fn main() {
    fmu_exporter::cli::main::<ciscrea_auv_fmu::CiscreaAuv>()
}
