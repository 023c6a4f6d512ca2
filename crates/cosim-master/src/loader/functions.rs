//! The FMI 2.0 Co-Simulation functions of a loaded binary, resolved once by name
//! (spec 2.1 and 4.2), with the function-pointer types of our own bindings (`fmi2` crate).

use std::path::Path;

use libloading::Library;

use crate::error::LoadError;

/// Every function the master calls. Those the standard makes mandatory for every
/// Co-Simulation FMU are plain pointers (loading fails without them); those tied to a
/// capability flag are `Option` so that an FMU that leaves them out still loads.
pub(crate) struct Functions {
    pub get_types_platform: unsafe extern "C" fn() -> *const std::os::raw::c_char,
    pub get_version: unsafe extern "C" fn() -> *const std::os::raw::c_char,
    pub instantiate: Inner<fmi2::fmi2InstantiateTYPE>,
    pub free_instance: Inner<fmi2::fmi2FreeInstanceTYPE>,
    pub setup_experiment: Inner<fmi2::fmi2SetupExperimentTYPE>,
    pub enter_initialization_mode: Inner<fmi2::fmi2EnterInitializationModeTYPE>,
    pub exit_initialization_mode: Inner<fmi2::fmi2ExitInitializationModeTYPE>,
    pub terminate: Inner<fmi2::fmi2TerminateTYPE>,
    pub reset: Inner<fmi2::fmi2ResetTYPE>,
    pub get_real: Inner<fmi2::fmi2GetRealTYPE>,
    pub get_integer: Inner<fmi2::fmi2GetIntegerTYPE>,
    pub get_boolean: Inner<fmi2::fmi2GetBooleanTYPE>,
    pub get_string: Inner<fmi2::fmi2GetStringTYPE>,
    pub set_real: Inner<fmi2::fmi2SetRealTYPE>,
    pub set_integer: Inner<fmi2::fmi2SetIntegerTYPE>,
    pub set_boolean: Inner<fmi2::fmi2SetBooleanTYPE>,
    pub set_string: Inner<fmi2::fmi2SetStringTYPE>,
    pub do_step: Inner<fmi2::fmi2DoStepTYPE>,
    pub get_fmu_state: fmi2::fmi2GetFMUstateTYPE,
    pub set_fmu_state: fmi2::fmi2SetFMUstateTYPE,
    pub free_fmu_state: fmi2::fmi2FreeFMUstateTYPE,
    pub serialized_fmu_state_size: fmi2::fmi2SerializedFMUstateSizeTYPE,
    pub serialize_fmu_state: fmi2::fmi2SerializeFMUstateTYPE,
    pub deserialize_fmu_state: fmi2::fmi2DeSerializeFMUstateTYPE,
    pub get_boolean_status: fmi2::fmi2GetBooleanStatusTYPE,
}

/// The function pointer inside one of the bindings' `Option<unsafe extern "C" fn ...>` types.
pub(crate) type Inner<T> = <T as OptionFn>::Fn;

/// Names the pointer type inside an `Option` of a function pointer.
pub(crate) trait OptionFn {
    type Fn: Copy;
}

impl<F: Copy> OptionFn for Option<F> {
    type Fn = F;
}

/// The symbol `name` (NUL-terminated) as `T` = `Option<fn>`; `None` if not exported.
///
/// # Safety
/// `T` must be the symbol's true function-pointer type.
unsafe fn optional<T: Copy>(library: &Library, name: &[u8]) -> Option<T> {
    // SAFETY: the caller names the type; a missing symbol is an Err, not UB.
    unsafe { library.get::<T>(name).ok().map(|symbol| *symbol) }
}

impl Functions {
    /// Resolves every function once.
    ///
    /// # Safety
    /// `library` must be an FMI 2.0 binary whose exported `fmi2*` symbols have the types of
    /// the standard's header (spec 2.1.1).
    pub(crate) unsafe fn resolve(
        library: &Library,
        fmu: &Path,
        library_path: &Path,
    ) -> Result<Self, LoadError> {
        macro_rules! required {
            ($name:literal, $ty:ty) => {{
                // SAFETY: the type is the standard's for this name (caller's contract).
                let found =
                    unsafe { optional::<$ty>(library, concat!($name, "\0").as_bytes()) }.flatten();
                found.ok_or_else(|| LoadError::MissingFunction {
                    path: fmu.to_path_buf(),
                    library: library_path.to_path_buf(),
                    symbol: $name.to_string(),
                })?
            }};
        }
        macro_rules! optional {
            ($name:literal, $ty:ty) => {{
                // SAFETY: as above.
                unsafe { optional::<$ty>(library, concat!($name, "\0").as_bytes()) }.flatten()
            }};
        }
        type CharFn = Option<unsafe extern "C" fn() -> *const std::os::raw::c_char>;
        Ok(Functions {
            get_types_platform: required!("fmi2GetTypesPlatform", CharFn),
            get_version: required!("fmi2GetVersion", CharFn),
            instantiate: required!("fmi2Instantiate", fmi2::fmi2InstantiateTYPE),
            free_instance: required!("fmi2FreeInstance", fmi2::fmi2FreeInstanceTYPE),
            setup_experiment: required!("fmi2SetupExperiment", fmi2::fmi2SetupExperimentTYPE),
            enter_initialization_mode: required!(
                "fmi2EnterInitializationMode",
                fmi2::fmi2EnterInitializationModeTYPE
            ),
            exit_initialization_mode: required!(
                "fmi2ExitInitializationMode",
                fmi2::fmi2ExitInitializationModeTYPE
            ),
            terminate: required!("fmi2Terminate", fmi2::fmi2TerminateTYPE),
            reset: required!("fmi2Reset", fmi2::fmi2ResetTYPE),
            get_real: required!("fmi2GetReal", fmi2::fmi2GetRealTYPE),
            get_integer: required!("fmi2GetInteger", fmi2::fmi2GetIntegerTYPE),
            get_boolean: required!("fmi2GetBoolean", fmi2::fmi2GetBooleanTYPE),
            get_string: required!("fmi2GetString", fmi2::fmi2GetStringTYPE),
            set_real: required!("fmi2SetReal", fmi2::fmi2SetRealTYPE),
            set_integer: required!("fmi2SetInteger", fmi2::fmi2SetIntegerTYPE),
            set_boolean: required!("fmi2SetBoolean", fmi2::fmi2SetBooleanTYPE),
            set_string: required!("fmi2SetString", fmi2::fmi2SetStringTYPE),
            do_step: required!("fmi2DoStep", fmi2::fmi2DoStepTYPE),
            get_fmu_state: optional!("fmi2GetFMUstate", fmi2::fmi2GetFMUstateTYPE),
            set_fmu_state: optional!("fmi2SetFMUstate", fmi2::fmi2SetFMUstateTYPE),
            free_fmu_state: optional!("fmi2FreeFMUstate", fmi2::fmi2FreeFMUstateTYPE),
            serialized_fmu_state_size: optional!(
                "fmi2SerializedFMUstateSize",
                fmi2::fmi2SerializedFMUstateSizeTYPE
            ),
            serialize_fmu_state: optional!(
                "fmi2SerializeFMUstate",
                fmi2::fmi2SerializeFMUstateTYPE
            ),
            deserialize_fmu_state: optional!(
                "fmi2DeSerializeFMUstate",
                fmi2::fmi2DeSerializeFMUstateTYPE
            ),
            get_boolean_status: optional!("fmi2GetBooleanStatus", fmi2::fmi2GetBooleanStatusTYPE),
        })
    }
}
