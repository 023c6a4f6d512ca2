//! `docs/plant.md` carries the registry's table; this keeps the copy current.

#[test]
fn the_parameter_table_in_the_docs_is_current() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/plant.md");
    let docs = std::fs::read_to_string(path).expect("docs/plant.md");
    let table = ciscrea_physics::params::markdown_table();
    assert!(
        docs.contains(&table),
        "docs/plant.md's parameter table is stale: regenerate it with \
         `cargo run -p ciscrea-physics --example param_table`"
    );
}
