//! Prints the parameter registry as the Markdown table of `docs/plant.md`.
//!
//! `cargo run -p ciscrea-physics --example param_table`

fn main() {
    print!("{}", ciscrea_physics::params::markdown_table());
}
