fn main() {
    fmu_exporter::cli::main::<first_order_fmu::FirstOrder>()
}
