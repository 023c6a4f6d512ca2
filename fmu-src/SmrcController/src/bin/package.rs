fn main() {
    fmu_exporter::cli::main::<smrc_controller_fmu::SmrcController>()
}
