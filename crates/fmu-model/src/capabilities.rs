//! The `<CoSimulation>` capability flags (spec 4.3.1) that the export layer (`fmi-export`)
//! implements for every model: the exporter writes them, so they are stated here, in pure
//! Rust, rather than read from the FFI layer. `fmi-export`'s tests check its behaviour
//! against them (FMU states, variable steps, no directional derivatives, ...).

use fmi_schema::fmi2::CoSimulation;

/// The flags, with an empty modelIdentifier (the exporter fills in the model's).
pub const CO_SIMULATION: CoSimulation = CoSimulation {
    model_identifier: String::new(),
    needs_execution_tool: false,
    can_handle_variable_communication_step_size: true,
    can_interpolate_inputs: false,
    max_output_derivative_order: 0,
    can_run_asynchronuously: false,
    can_be_instantiated_only_once_per_process: false,
    can_not_use_memory_management_functions: true,
    can_get_and_set_fmu_state: true,
    can_serialize_fmu_state: true,
    provides_directional_derivative: false,
};

/// The `<ModelExchange>` flags (spec 3.3.1) of a model with continuous states, with an empty
/// modelIdentifier: the FMU-state and memory flags of [`CO_SIMULATION`] (one layer serves
/// both), and fmi2CompletedIntegratorStep not needed (it does nothing for our models: the
/// quaternion is kept unit by its derivative, docs/model-exchange.md).
pub const MODEL_EXCHANGE: fmi_schema::fmi2::ModelExchange = fmi_schema::fmi2::ModelExchange {
    model_identifier: String::new(),
    needs_execution_tool: false,
    completed_integrator_step_not_needed: true,
    can_be_instantiated_only_once_per_process: false,
    can_not_use_memory_management_functions: true,
    can_get_and_set_fmu_state: true,
    can_serialize_fmu_state: true,
    provides_directional_derivative: false,
};

/// The FMI 3.0 `<CoSimulation>` flags (spec 4.4) the layer's `fmi3*` functions implement,
/// with an empty modelIdentifier: the FMI 2.0 ones where FMI 3.0 has them (checked by the
/// test below), and no event mode, intermediate update or early return (none of our models
/// needs them).
pub const CO_SIMULATION_FMI3: fmi_schema::fmi3::CoSimulation = fmi_schema::fmi3::CoSimulation {
    model_identifier: String::new(),
    needs_execution_tool: false,
    can_be_instantiated_only_once_per_process: false,
    can_get_and_set_fmu_state: true,
    can_serialize_fmu_state: true,
    provides_directional_derivatives: false,
    can_handle_variable_communication_step_size: true,
    max_output_derivative_order: 0,
    provides_intermediate_update: false,
    might_return_early_from_do_step: false,
    has_event_mode: false,
};

/// The FMI 3.0 `<ModelExchange>` flags (spec 3.4) of a model with continuous states, with an
/// empty modelIdentifier: those of [`MODEL_EXCHANGE`] where FMI 3.0 has them (checked
/// below); fmi3CompletedIntegratorStep is not needed, as in FMI 2.0.
pub const MODEL_EXCHANGE_FMI3: fmi_schema::fmi3::ModelExchange = fmi_schema::fmi3::ModelExchange {
    model_identifier: String::new(),
    needs_execution_tool: false,
    can_be_instantiated_only_once_per_process: false,
    can_get_and_set_fmu_state: true,
    can_serialize_fmu_state: true,
    provides_directional_derivatives: false,
    needs_completed_integrator_step: false,
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fmi3_flags_are_the_fmi2_ones_where_both_have_them() {
        let (two, three) = (CO_SIMULATION, CO_SIMULATION_FMI3);
        assert_eq!(two.needs_execution_tool, three.needs_execution_tool);
        assert_eq!(
            two.can_be_instantiated_only_once_per_process,
            three.can_be_instantiated_only_once_per_process
        );
        assert_eq!(two.can_get_and_set_fmu_state, three.can_get_and_set_fmu_state);
        assert_eq!(two.can_serialize_fmu_state, three.can_serialize_fmu_state);
        assert_eq!(two.provides_directional_derivative, three.provides_directional_derivatives);
        assert_eq!(
            two.can_handle_variable_communication_step_size,
            three.can_handle_variable_communication_step_size
        );
        assert_eq!(two.max_output_derivative_order, three.max_output_derivative_order);
    }

    #[test]
    fn the_fmi3_model_exchange_flags_are_the_fmi2_ones() {
        let (two, three) = (MODEL_EXCHANGE, MODEL_EXCHANGE_FMI3);
        assert_eq!(two.needs_execution_tool, three.needs_execution_tool);
        assert_eq!(
            two.can_be_instantiated_only_once_per_process,
            three.can_be_instantiated_only_once_per_process
        );
        assert_eq!(two.can_get_and_set_fmu_state, three.can_get_and_set_fmu_state);
        assert_eq!(two.can_serialize_fmu_state, three.can_serialize_fmu_state);
        assert_eq!(two.provides_directional_derivative, three.provides_directional_derivatives);
        assert_eq!(
            two.completed_integrator_step_not_needed,
            !three.needs_completed_integrator_step
        );
    }
}
