//! fmi2Get*/fmi2Set* (spec 2.1.7) on slices, in safe Rust, through the model's declaration.
//!
//! A batch is checked whole before anything is applied: an unknown value reference, one of
//! another type, a variable that may not be set in this state (spec 4.2.4, footnotes of the
//! state table), a NaN or infinite Real, a value outside [min, max] (clamped with fmi2Warning
//! for `saturating` Reals instead), a NULL or non-UTF-8 String: fmi2Error, a message naming
//! the variable and the value, nothing applied, and the instance stays in its state. After
//! the checks only the model itself can refuse an entry, and only through a setter declared
//! with `try_set`: a batch with such a setter keeps each previous value as it writes and sets
//! the earlier entries back on a refusal; any other batch is written without reading anything
//! back. After a batch is applied the model updates its outputs
//! ([`fmu_model::FmuModel::update_outputs`]).
//!
//! The success path of fmi2GetReal/fmi2SetReal neither allocates nor formats; each reference
//! is resolved once per pass (fmi2Get* makes one pass, fmi2Set* two: check, then write).

use std::ffi::CString;

use fmi2::{fmi2Boolean, fmi2Error, fmi2OK, fmi2Status, fmi2String, fmi2Warning};
use fmu_model::{Access, BaseType, FmuModel, ModelError, Severity, Value, ValueReference};

use crate::instance::Instance;
use crate::logging::{LOG_CALLS, to_c_string};
use crate::table::{Entry, ModelTable, set_phase};
use fmi_schema::rules::SetPhase;

/// A String argument of fmi2SetString, as read from its C pointer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StringArg<'a> {
    Text(&'a str),
    Null,
    NotUtf8,
}

/// The entry of `vr` in the instance's table if it is a variable of `base_type`, else the
/// message.
fn lookup<'t, M>(
    table: &'t ModelTable<M>,
    function: &str,
    vr: ValueReference,
    base_type: BaseType,
) -> Result<&'t Entry<M>, String> {
    match table.entry(vr) {
        Some(entry) if entry.base_type() == base_type => Ok(entry),
        Some(entry) => Err(format!(
            "{function}: value reference {vr} is the {} variable {:?}, not a {base_type}",
            entry.base_type(),
            entry.name(),
        )),
        None => Err(format!(
            "{function}: value reference {vr} is not a variable of {}",
            table.info.model_identifier
        )),
    }
}

/// A model's refusal of a value call: fmi2Error leaves the state as it is (the call is as if
/// not made), fmi2Fatal moves to the fatal state.
fn model_refused<M: FmuModel>(
    inst: &mut Instance<M>,
    function: &str,
    e: &ModelError,
) -> fmi2Status {
    match e.severity {
        Severity::Error => inst.refuse(&format!("{function}: {}", e.message)),
        Severity::Fatal => inst.model_failed(function, e),
    }
}

#[inline]
fn check_lengths<M: FmuModel>(
    inst: &Instance<M>,
    function: &str,
    vrs: usize,
    values: usize,
) -> Result<(), fmi2Status> {
    #[cold]
    #[inline(never)]
    fn refuse<M: FmuModel>(
        inst: &Instance<M>,
        function: &str,
        vrs: usize,
        values: usize,
    ) -> fmi2Status {
        inst.refuse(&format!("{function}: {vrs} value references but {values} values"))
    }
    if vrs == values { Ok(()) } else { Err(refuse(inst, function, vrs, values)) }
}

/// Why `entry` may not be set to `value` in the instance's current state, if it may not.
fn settable<M: FmuModel>(
    inst: &Instance<M>,
    function: &str,
    entry: &Entry<M>,
    value: &dyn std::fmt::Display,
) -> Result<(), String> {
    let Some(phase) = set_phase(inst.layer.state) else {
        return Err(format!(
            "{function}: no variable can be set in state {}",
            inst.layer.state.name()
        ));
    };
    match entry.refusal[phase as usize] {
        None => Ok(()),
        Some(reason) => Err(format!(
            "{function}: cannot set {:?} (value reference {}) to {value} in state {}: {reason}",
            entry.name(),
            entry.variable.value_reference,
            inst.layer.state.name()
        )),
    }
}

/// fmi2Get* for the three plain types: `T` read through the declaration, `convert`ed to the
/// C type. One pass: each value is written as its reference is resolved; on a refusal (unknown
/// reference, another type) the values before it are written, the rest not, and the call
/// returns fmi2Error (the array's contents are then undefined; the instance is unchanged).
pub fn get<M: FmuModel, T: Value, C>(
    inst: &mut Instance<M>,
    function: &str,
    base_type: BaseType,
    vrs: &[ValueReference],
    out: &mut [C],
    convert: impl Fn(T) -> C,
) -> fmi2Status {
    if let Err(status) = check_lengths(inst, function, vrs.len(), out.len()) {
        return status;
    }
    inst.refresh_outputs();
    let (table, model) = (&inst.table, &inst.model);
    for (slot, &vr) in out.iter_mut().zip(vrs) {
        match table.entry(vr).and_then(|entry| T::getter(&entry.access)) {
            Some(get) => *slot = convert(get(model)),
            None => {
                let message = lookup(table, function, vr, base_type).err().unwrap_or_else(|| {
                    format!("{function}: value reference {vr} has no getter of {base_type}")
                });
                return inst.refuse(&message);
            }
        }
    }
    fmi2OK
}

/// How the last fmi2GetReal batch of an instance is read: its references, and for the
/// values in batch order either runs of consecutive elements of one of the model's arrays
/// ([`fmu_model::RealElement`], one slice copy each) or single entries (one getter call).
/// Masters read the same outputs after every step; the plan depends only on the references
/// and the table (a Real's getter is allowed in every state fmi2GetReal is), so it is not
/// part of an FMU state.
pub struct RealReads<M> {
    vrs: Vec<ValueReference>,
    steps: Vec<ReadStep<M>>,
}

impl<M> Default for RealReads<M> {
    fn default() -> Self {
        RealReads { vrs: Vec::new(), steps: Vec::new() }
    }
}

impl<M> std::fmt::Debug for RealReads<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RealReads")
            .field("vrs", &self.vrs)
            .field("steps", &self.steps.len())
            .finish()
    }
}

/// One step of a [`RealReads`] plan: `len` values from element `from` of the array `array`
/// gives into the output from `at` on, or the value of entry `position` into `at`.
enum ReadStep<M> {
    Run { array: fn(&M) -> &[f64], from: usize, at: usize, len: usize },
    One { position: usize, at: usize },
}

/// The plan of `vrs` (every one a Real with a getter), or `None` if some reference is not
/// one (the plain path then says which).
fn plan_reads<M>(table: &ModelTable<M>, vrs: &[ValueReference], reads: &mut RealReads<M>) -> bool {
    reads.vrs.clear();
    reads.steps.clear();
    for (at, &vr) in vrs.iter().enumerate() {
        let Some(position) = table.position(vr) else { return false };
        let entry = &table.entries[position];
        if f64::getter(&entry.access).is_none() {
            return false;
        }
        let Some(element) = entry.element else {
            reads.steps.push(ReadStep::One { position, at });
            continue;
        };
        // Arrays are the same when their functions are (a function two declarations share
        // gives both the same slice, so one run of them reads the same values).
        if let Some(ReadStep::Run { array, from, len, .. }) = reads.steps.last_mut()
            && std::ptr::fn_addr_eq(*array, element.get)
            && *from + *len == element.index
        {
            *len += 1;
        } else {
            reads.steps.push(ReadStep::Run { array: element.get, from: element.index, at, len: 1 });
        }
    }
    reads.vrs.extend_from_slice(vrs);
    true
}

/// fmi2GetReal: through the plan of the batch ([`RealReads`]), made anew when the
/// references differ from the last call's; a batch with an unknown reference or another
/// type, or an element outside its array, goes the plain way ([`get`]).
pub fn get_real<M: FmuModel>(
    inst: &mut Instance<M>,
    vrs: &[ValueReference],
    out: &mut [f64],
) -> fmi2Status {
    let plain = |inst: &mut Instance<M>, out: &mut [f64]| {
        get(inst, "fmi2GetReal", BaseType::Real, vrs, out, |v: f64| v)
    };
    if vrs.len() != out.len() {
        return plain(inst, out);
    }
    if inst.real_reads.vrs != vrs && !plan_reads(&inst.table, vrs, &mut inst.real_reads) {
        inst.real_reads.vrs.clear();
        return plain(inst, out);
    }
    inst.refresh_outputs();
    let (table, model) = (&inst.table, &inst.model);
    for step in &inst.real_reads.steps {
        match *step {
            ReadStep::Run { array, from, at, len } => {
                match (array(model).get(from..from + len), out.get_mut(at..at + len)) {
                    (Some(values), Some(slots)) => slots.copy_from_slice(values),
                    _ => return plain(inst, out),
                }
            }
            ReadStep::One { position, at } => {
                if let (Some(get), Some(slot)) =
                    (f64::getter(&table.entries[position].access), out.get_mut(at))
                {
                    *slot = get(model);
                }
            }
        }
    }
    fmi2OK
}

/// fmi2GetInteger.
pub fn get_integer<M: FmuModel>(
    inst: &mut Instance<M>,
    vrs: &[ValueReference],
    out: &mut [i32],
) -> fmi2Status {
    get(inst, "fmi2GetInteger", BaseType::Integer, vrs, out, |v: i32| v)
}

/// fmi2GetBoolean: fmi2True or fmi2False.
pub fn get_boolean<M: FmuModel>(
    inst: &mut Instance<M>,
    vrs: &[ValueReference],
    out: &mut [fmi2Boolean],
) -> fmi2Status {
    get(inst, "fmi2GetBoolean", BaseType::Boolean, vrs, out, |v: bool| {
        if v { fmi2::fmi2True as fmi2Boolean } else { fmi2::fmi2False as fmi2Boolean }
    })
}

/// fmi2GetString: the strings stay valid until the next fmi2GetString on this instance
/// (spec 2.1.7); interior NULs are replaced.
pub fn get_string<M: FmuModel>(
    inst: &mut Instance<M>,
    vrs: &[ValueReference],
    out: &mut [fmi2String],
) -> fmi2Status {
    let mut texts = vec![String::new(); vrs.len()];
    let status = get(inst, "fmi2GetString", BaseType::String, vrs, &mut texts, |v: String| v);
    if status != fmi2OK {
        return status;
    }
    // The previous strings are released only now: the pointers handed out last time stay
    // valid through this call.
    inst.strings = texts.iter().map(|t| to_c_string(t)).collect::<Vec<CString>>();
    for (slot, s) in out.iter_mut().zip(&inst.strings) {
        *slot = s.as_ptr();
    }
    fmi2OK
}

/// The entry of `vr` if it is a variable of `base_type` (of Rust type `T`) with a setter that
/// may be set in the instance's state, else the message (`shown`: the value, for it). The
/// common case goes through [`settable_fast`] first; this, the same checks one by one, runs
/// only when one fails, to say which.
#[cold]
#[inline(never)]
fn settable_entry<'i, M: FmuModel, T: Value>(
    inst: &'i Instance<M>,
    function: &str,
    vr: ValueReference,
    base_type: BaseType,
    shown: &dyn std::fmt::Display,
) -> Result<&'i Entry<M>, String> {
    let entry = lookup(&inst.table, function, vr, base_type)?;
    settable(inst, function, entry, shown)?;
    if T::setter(&entry.access).is_none() {
        return Err(format!("{function}: {:?} has no setter", entry.name()));
    }
    Ok(entry)
}

/// The checks of [`settable_entry`] at once, without a message: the entry of `vr` if it has a
/// setter of type `T` (so it is a variable of that type) that may be used in set phase
/// `phase`.
#[inline]
fn settable_fast<M, T: Value>(
    table: &ModelTable<M>,
    phase: Option<SetPhase>,
    vr: ValueReference,
) -> Option<&Entry<M>> {
    let (phase, entry) = (phase?, table.entry(vr)?);
    let settable = T::setter(&entry.access).is_some() && entry.refusal[phase as usize].is_none();
    settable.then_some(entry)
}

/// The entry of `vr` for a value of type `T`, or the message of the first check it fails.
#[inline]
fn checked_entry<'i, M: FmuModel, T: Value>(
    inst: &'i Instance<M>,
    function: &str,
    vr: ValueReference,
    base_type: BaseType,
    shown: &dyn std::fmt::Display,
) -> Result<&'i Entry<M>, String> {
    match settable_fast::<M, T>(&inst.table, set_phase(inst.layer.state), vr) {
        Some(entry) => Ok(entry),
        None => settable_entry::<M, T>(inst, function, vr, base_type, shown),
    }
}

/// The references of the last fmi2SetReal batch of an instance that passed their checks
/// (each a settable Real in the set phase it was checked in), with what the values are
/// checked against. Masters set the same inputs in every step: a batch with the same
/// references in the same phase skips the lookups and reference checks and has only its
/// values checked. Derived from the instance's table and state alone, so it is not part of
/// an FMU state: a different state gives a different phase, and the batch is checked anew.
pub struct RealBatch<M> {
    /// `None` while no batch is valid.
    phase: Option<SetPhase>,
    vrs: Vec<ValueReference>,
    /// Per reference: the entry's position in the table and its declared range.
    items: Vec<RealItem>,
    /// The writes of the batch in order when nothing is clamped: runs of consecutive
    /// elements of one array ([`fmu_model::RealElement`] with its `set`), one slice copy
    /// each, and single entries, one setter call each.
    writes: Vec<WriteStep<M>>,
    /// Some entry's setter may refuse a value.
    may_refuse: bool,
}

impl<M> Default for RealBatch<M> {
    fn default() -> Self {
        RealBatch {
            phase: None,
            vrs: Vec::new(),
            items: Vec::new(),
            writes: Vec::new(),
            may_refuse: false,
        }
    }
}

impl<M> std::fmt::Debug for RealBatch<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RealBatch")
            .field("phase", &self.phase)
            .field("vrs", &self.vrs)
            .field("items", &self.items)
            .field("writes", &self.writes.len())
            .field("may_refuse", &self.may_refuse)
            .finish()
    }
}

/// One step of [`RealBatch::writes`]: the values from `at` on into `len` elements of the
/// array `array` gives from `from` on, or the value at `at` through the setter of entry
/// `position`.
enum WriteStep<M> {
    Run { array: fn(&mut M) -> &mut [f64], from: usize, at: usize, len: usize },
    One { position: usize, at: usize },
}

#[derive(Clone, Copy, Debug)]
struct RealItem {
    position: usize,
    min: f64,
    max: f64,
}

impl<M> RealBatch<M> {
    /// Whether `vrs` in `phase` is this batch (a `None` phase is never one).
    #[inline]
    fn is(&self, phase: Option<SetPhase>, vrs: &[ValueReference]) -> bool {
        phase.is_some() && self.phase == phase && self.vrs == vrs
    }
}

/// Checks every reference of an fmi2SetReal batch (unknown, another type, not settable now)
/// and records the batch in `inst.real_batch`; the message of the first that fails otherwise
/// (the batch is then left invalid).
fn check_real_references<M: FmuModel>(
    inst: &mut Instance<M>,
    function: &str,
    phase: Option<SetPhase>,
    vrs: &[ValueReference],
    values: &[f64],
) -> Result<(), String> {
    let mut batch = std::mem::take(&mut inst.real_batch);
    batch.phase = None;
    batch.vrs.clear();
    batch.items.clear();
    batch.writes.clear();
    batch.may_refuse = false;
    for (&vr, value) in vrs.iter().zip(values) {
        let entry = match settable_fast::<M, f64>(&inst.table, phase, vr) {
            Some(entry) => entry,
            None => match settable_entry::<M, f64>(inst, function, vr, BaseType::Real, value) {
                Ok(entry) => entry,
                Err(message) => {
                    inst.real_batch = batch;
                    return Err(message);
                }
            },
        };
        let (min, max) = entry.real_range();
        let position = inst.table.position(vr).unwrap_or(usize::MAX);
        let at = batch.items.len();
        batch.items.push(RealItem { position, min, max });
        batch.may_refuse |= entry.may_refuse;
        match entry.element.and_then(|e| Some((e.set?, e.index))) {
            Some((set, index)) => {
                if let Some(WriteStep::Run { array, from, len, .. }) = batch.writes.last_mut()
                    && std::ptr::fn_addr_eq(*array, set)
                    && *from + *len == index
                {
                    *len += 1;
                } else {
                    batch.writes.push(WriteStep::Run { array: set, from: index, at, len: 1 });
                }
            }
            None => batch.writes.push(WriteStep::One { position, at }),
        }
    }
    batch.vrs.extend_from_slice(vrs);
    batch.phase = phase;
    inst.real_batch = batch;
    Ok(())
}

/// The value checks of an fmi2SetReal entry whose value failed the batch's quick check (not
/// finite, or outside its range): whether it is clamped (a saturating variable), or why it
/// is refused.
#[cold]
#[inline(never)]
fn real_value_checked<M>(
    function: &str,
    entry: &Entry<M>,
    vr: ValueReference,
    value: f64,
) -> Result<bool, String> {
    if !value.is_finite() {
        return Err(format!(
            "{function}: {:?} (value reference {vr}) = {value} is not a finite number",
            entry.name()
        ));
    }
    let (min, max) = entry.real_range();
    let inside = value >= min && value <= max;
    if !inside && !entry.saturating() {
        return Err(format!(
            "{function}: {:?} (value reference {vr}) = {value} is outside its range \
             [{min}, {max}]",
            entry.name(),
        ));
    }
    Ok(!inside)
}

/// fmi2SetReal: finite values only; outside [min, max] refused, or clamped with fmi2Warning
/// for saturating variables. The references are checked first (once for a batch like the
/// last one, see [`RealBatch`]), then the values.
pub fn set_real<M: FmuModel>(
    inst: &mut Instance<M>,
    vrs: &[ValueReference],
    values: &[f64],
) -> fmi2Status {
    let function = "fmi2SetReal";
    if let Err(status) = check_lengths(inst, function, vrs.len(), values.len()) {
        return status;
    }
    if inst.log.wants(LOG_CALLS) {
        inst.log.info(LOG_CALLS, &format!("{function}(vr={vrs:?}, value={values:?})"));
    }
    let phase = set_phase(inst.layer.state);
    if !inst.real_batch.is(phase, vrs)
        && let Err(message) = check_real_references(inst, function, phase, vrs, values)
    {
        return inst.refuse(&message);
    }
    let items = &inst.real_batch.items;
    let inside =
        |item: &RealItem, value: f64| value.is_finite() && value >= item.min && value <= item.max;
    let mut clamped_any = false;
    if !items.iter().zip(values).all(|(item, &value)| inside(item, value)) {
        for (i, (item, &value)) in items.iter().zip(values).enumerate() {
            if inside(item, value) {
                continue;
            }
            let entry = &inst.table.entries[item.position];
            match real_value_checked(function, entry, vrs[i], value) {
                Ok(clamped) => clamped_any |= clamped,
                Err(message) => return inst.refuse(&message),
            }
        }
    }
    let positions = items.iter().map(|item| item.position);
    let written = if clamped_any || inst.real_batch.may_refuse {
        let undo = inst.real_batch.may_refuse.then_some(&mut inst.undo_real);
        write(&inst.table, &mut inst.model, positions, undo, |_, i| {
            values[i].clamp(items[i].min, items[i].max)
        })
    } else {
        // The common case: every value inside its range (clamping would change nothing), no
        // setter that may refuse (nothing to keep).
        write_plain_reals(&inst.table.entries, &mut inst.model, &inst.real_batch, values)
    };
    let status = written_status(inst, function, written);
    if status != fmi2OK || !clamped_any {
        return status;
    }
    for (&vr, &value) in vrs.iter().zip(values) {
        let Some(entry) = inst.table.entry(vr) else { continue };
        let (min, max) = entry.real_range();
        if !(value >= min && value <= max) {
            inst.log.warning(&format!(
                "{function}: {:?} (value reference {vr}) = {value} is outside its range \
                 [{min}, {max}]: clamped to {} (saturating variable)",
                entry.name(),
                value.clamp(min, max)
            ));
        }
    }
    fmi2Warning
}

/// fmi2SetInteger: values outside [min, max] refused.
pub fn set_integer<M: FmuModel>(
    inst: &mut Instance<M>,
    vrs: &[ValueReference],
    values: &[i32],
) -> fmi2Status {
    let function = "fmi2SetInteger";
    if let Err(status) = check_lengths(inst, function, vrs.len(), values.len()) {
        return status;
    }
    let mut may_refuse = false;
    for (&vr, &value) in vrs.iter().zip(values) {
        let checked = checked_entry::<M, i32>(inst, function, vr, BaseType::Integer, &value)
            .and_then(|entry| {
                let (min, max) = entry.integer_range();
                if value < min || value > max {
                    return Err(format!(
                        "{function}: {:?} (value reference {vr}) = {value} is outside its range \
                         [{min}, {max}]",
                        entry.name(),
                    ));
                }
                Ok(entry.may_refuse)
            });
        match checked {
            Ok(refusable) => may_refuse |= refusable,
            Err(message) => return inst.refuse(&message),
        }
    }
    apply(inst, function, vrs, may_refuse.then_some(&mut Vec::new()), |_, i| values[i])
}

/// fmi2SetBoolean: any non-zero value is true (spec 2.1.2: fmi2True is 1, but C's truth is
/// non-zero).
pub fn set_boolean<M: FmuModel>(
    inst: &mut Instance<M>,
    vrs: &[ValueReference],
    values: &[fmi2Boolean],
) -> fmi2Status {
    let function = "fmi2SetBoolean";
    if let Err(status) = check_lengths(inst, function, vrs.len(), values.len()) {
        return status;
    }
    let mut may_refuse = false;
    for (&vr, &value) in vrs.iter().zip(values) {
        match checked_entry::<M, bool>(inst, function, vr, BaseType::Boolean, &(value != 0)) {
            Ok(entry) => may_refuse |= entry.may_refuse,
            Err(message) => return inst.refuse(&message),
        }
    }
    apply(inst, function, vrs, may_refuse.then_some(&mut Vec::new()), |_, i| values[i] != 0)
}

/// fmi2SetString: NULL and non-UTF-8 refused.
pub fn set_string<M: FmuModel>(
    inst: &mut Instance<M>,
    vrs: &[ValueReference],
    values: &[StringArg<'_>],
) -> fmi2Status {
    let function = "fmi2SetString";
    if let Err(status) = check_lengths(inst, function, vrs.len(), values.len()) {
        return status;
    }
    let mut may_refuse = false;
    for (i, (&vr, value)) in vrs.iter().zip(values).enumerate() {
        let checked = lookup(&inst.table, function, vr, BaseType::String).and_then(|entry| {
            let text = match value {
                StringArg::Text(text) => *text,
                StringArg::Null => {
                    return Err(format!(
                        "{function}: value[{i}] for {:?} (value reference {vr}) is a NULL pointer",
                        entry.name()
                    ));
                }
                StringArg::NotUtf8 => {
                    return Err(format!(
                        "{function}: value[{i}] for {:?} (value reference {vr}) is not UTF-8",
                        entry.name()
                    ));
                }
            };
            let shown = format_args!("{text:?}");
            settable_entry::<M, String>(inst, function, vr, BaseType::String, &shown)
        });
        match checked {
            Ok(entry) => may_refuse |= entry.may_refuse,
            Err(message) => return inst.refuse(&message),
        }
    }
    apply(inst, function, vrs, may_refuse.then_some(&mut Vec::new()), |_, i| match values[i] {
        StringArg::Text(text) => text.to_string(),
        StringArg::Null | StringArg::NotUtf8 => String::new(), // refused above
    })
}

/// Writes a checked batch through the model's setters: `positions` are the entries (in the
/// table) in batch order, `value(entry, i)` what to write into the `i`-th. The checks before
/// leave only the model's own refusal (a `try_set` setter) as a way to fail here, so only a
/// batch with such a setter passes an `undo` buffer: each previous value is read just before
/// it is written, and a refusal sets the earlier ones back. Any other batch is written without
/// reading anything back.
fn write<M: FmuModel, T: Value>(
    table: &ModelTable<M>,
    model: &mut M,
    positions: impl Iterator<Item = usize>,
    mut undo: Option<&mut Vec<(usize, T)>>,
    value: impl Fn(&Entry<M>, usize) -> T,
) -> Result<(), ModelError> {
    if let Some(undo) = undo.as_deref_mut() {
        undo.clear();
    }
    for (i, position) in positions.enumerate() {
        // Every position is a settable variable of type T: checked by the caller.
        let Some(entry) = table.entries.get(position) else { continue };
        let (Some(get), Some(set)) = (T::getter(&entry.access), T::setter(&entry.access)) else {
            continue;
        };
        if let Some(undo) = undo.as_deref_mut() {
            undo.push((position, get(model)));
        }
        if let Err(e) = set(model, value(entry, i)) {
            if let Some(undo) = undo {
                // The last one is the refused entry's own previous value: it was not written.
                undo.pop();
                for (position, old) in undo.drain(..).rev() {
                    if let Some(set) =
                        table.entries.get(position).and_then(|e| T::setter(&e.access))
                    {
                        let _ = set(model, old);
                    }
                }
            }
            return Err(e);
        }
    }
    Ok(())
}

/// [`write`] of an fmi2SetReal batch with neither clamping nor undo: its
/// [`RealBatch::writes`] in order.
#[inline]
fn write_plain_reals<M>(
    entries: &[Entry<M>],
    model: &mut M,
    batch: &RealBatch<M>,
    values: &[f64],
) -> Result<(), ModelError> {
    // Every position is a settable Real: checked by the caller.
    let set_one =
        |model: &mut M, position: usize, value: f64| match entries.get(position).map(|e| &e.access)
        {
            Some(Access::Real(_, Some(set))) => set(model, value),
            _ => Ok(()),
        };
    for step in &batch.writes {
        match *step {
            WriteStep::Run { array, from, at, len } => {
                let Some(run) = values.get(at..at + len) else { continue };
                match array(model).get_mut(from..from + len) {
                    Some(slots) => slots.copy_from_slice(run),
                    // An element outside its array: each setter, as declared (it panics).
                    None => {
                        for (k, &value) in run.iter().enumerate() {
                            set_one(model, batch.items[at + k].position, value)?;
                        }
                    }
                }
            }
            WriteStep::One { position, at } => {
                if let Some(&value) = values.get(at) {
                    set_one(model, position, value)?;
                }
            }
        }
    }
    Ok(())
}

/// After [`write`]: the outputs are due for an update, and the status (a refusal of the
/// model logged).
fn written_status<M: FmuModel>(
    inst: &mut Instance<M>,
    function: &str,
    written: Result<(), ModelError>,
) -> fmi2Status {
    inst.outputs_changed();
    match written {
        Ok(()) => fmi2OK,
        Err(e) => model_refused(inst, function, &e),
    }
}

/// [`write`] of a batch given by value references (checked by the caller), and its status.
fn apply<M: FmuModel, T: Value>(
    inst: &mut Instance<M>,
    function: &str,
    vrs: &[ValueReference],
    undo: Option<&mut Vec<(usize, T)>>,
    value: impl Fn(&Entry<M>, usize) -> T,
) -> fmi2Status {
    let table = &inst.table;
    let positions = vrs.iter().map(|&vr| table.position(vr).unwrap_or(usize::MAX));
    let written = write(table, &mut inst.model, positions, undo, value);
    written_status(inst, function, written)
}

/// The status for a function the layer refuses by design (the FMU's capability flags say
/// so): fmi2Error with the reason.
pub fn unsupported<M: FmuModel>(inst: &Instance<M>, function: &str, reason: &str) -> fmi2Status {
    inst.log.error(&format!("{function}: not supported: {reason}"));
    fmi2Error
}

#[cfg(test)]
mod tests {
    use std::cell::Cell;

    use fmi2::{fmi2Error, fmi2OK};
    use fmu_model::{Declarations, Interface, Log, ModelInfo, ModelResult, StepOutcome};
    use fmu_model::{StepRequest, ValueReference};
    use serde::{Deserialize, Serialize};

    use crate::harness::Harness;

    /// The largest `b` the model accepts (its own judgement, through `try_set`).
    const B_LIMIT: f64 = 10.0;

    /// `a` has a plain setter, `b` one that refuses values above [`B_LIMIT`]; both getters
    /// count their calls, and the output `y = a + b` is kept by `update_outputs`. `k` is a
    /// fixed parameter (settable until initialization ends), `c` an input in [-1, 1] that
    /// saturates.
    #[derive(Clone, Debug, Default, Serialize, Deserialize)]
    struct Gate {
        a: f64,
        b: f64,
        y: f64,
        k: f64,
        c: f64,
        reads: Cell<u32>,
        /// Calls of `update_outputs`.
        updates: u32,
    }

    impl Gate {
        fn read(&self, value: f64) -> f64 {
            self.reads.set(self.reads.get() + 1);
            value
        }
    }

    impl Interface for Gate {
        fn info() -> ModelInfo {
            crate::table::test_info(&[])
        }
        fn declare(d: &mut Declarations<Self>) {
            d.real("a", |m| m.read(m.a)).set(|m, v| m.a = v).input().start(0.0);
            d.real("b", |m| m.read(m.b))
                .try_set(|m, v| {
                    if v > B_LIMIT {
                        return Err(fmu_model::ModelError::error(format!("b = {v} is too large")));
                    }
                    m.b = v;
                    Ok(())
                })
                .input()
                .start(0.0);
            d.real("y", |m| m.y).output();
            d.real("k", |m| m.k).set(|m, v| m.k = v).parameter().start(0.0);
            d.real("c", |m| m.c)
                .set(|m, v| m.c = v)
                .input()
                .start(0.0)
                .range(-1.0, 1.0)
                .saturating();
        }
        fn at_start() -> Option<Self> {
            Some(Gate::default())
        }
    }

    impl fmu_model::FmuModel for Gate {
        fn update_outputs(&mut self) {
            self.y = self.a + self.b;
            self.updates += 1;
        }
        fn do_step(&mut self, _: &StepRequest, _: &mut dyn Log) -> ModelResult<StepOutcome> {
            Ok(StepOutcome::OK)
        }
    }

    /// The test model in initialization mode (inputs settable, outputs readable).
    fn gate() -> (Harness<Gate>, [ValueReference; 3]) {
        let mut h = Harness::<Gate>::new().unwrap();
        assert_eq!(h.enter_initialization(0.0, None), fmi2OK);
        let vrs = [h.vr("a"), h.vr("b"), h.vr("y")];
        (h, vrs)
    }

    #[test]
    fn a_batch_of_plain_setters_is_written_without_reading_back() {
        let (mut h, [a, _, y]) = gate();
        assert_eq!(h.set_reals(&[a], &[2.5]), fmi2OK);
        assert_eq!(h.model().reads.get(), 0, "no getter called for the undo buffer");
        assert_eq!(h.model().a, 2.5);
        let mut out = [0.0];
        assert_eq!(h.get_reals(&[y], &mut out), fmi2OK);
        assert_eq!(out[0], 2.5, "y = a + b = 2.5 + 0 after the set");
    }

    /// The Real `vr` as an importer reads it.
    fn read(h: &mut Harness<Gate>, vr: ValueReference) -> f64 {
        let mut out = [0.0];
        assert_eq!(h.get_reals(&[vr], &mut out), fmi2OK, "{}", h.last_message());
        out[0]
    }

    #[test]
    fn outputs_are_updated_once_per_change_and_only_when_read() {
        let (mut h, [a, _, y]) = gate();
        let read_y = |h: &mut Harness<Gate>| read(h, y);
        let start = h.model().updates;
        assert_eq!(h.set_reals(&[a], &[1.0]), fmi2OK);
        assert_eq!(h.set_reals(&[a], &[2.0]), fmi2OK);
        assert_eq!(h.model().updates, start, "sets compute no output");
        assert_eq!((read_y(&mut h), read_y(&mut h)), (2.0, 2.0));
        assert_eq!(h.model().updates, start + 1, "one update for two reads");
        assert_eq!(h.exit_initialization(), fmi2OK);
        for k in 0..3 {
            assert_eq!(h.do_step(k as f64, 1.0), fmi2OK);
        }
        assert_eq!(h.model().updates, start + 1, "steps nobody reads compute no output");
        assert_eq!(read_y(&mut h), 2.0);
        assert_eq!(h.model().updates, start + 2);
        // An FMU state is taken with its outputs up to date: the same bytes whether the
        // outputs were read before or not.
        assert_eq!(h.set_reals(&[a], &[4.0]), fmi2OK);
        let mut read_first = Harness::<Gate>::new().unwrap();
        let mut not_read = Harness::<Gate>::new().unwrap();
        for g in [&mut read_first, &mut not_read] {
            assert_eq!(g.enter_initialization(0.0, None), fmi2OK);
            assert_eq!(g.set_reals(&[a], &[4.0]), fmi2OK);
        }
        assert_eq!(read_y(&mut read_first), 4.0);
        assert_eq!(read_first.serialize_state(), not_read.serialize_state());
        // A restored state's outputs are those of the state.
        let bytes = read_first.serialize_state();
        assert_eq!(h.set_reals(&[a], &[7.0]), fmi2OK);
        assert_eq!(h.restore_state(&bytes), fmi2OK);
        assert_eq!(read_y(&mut h), 4.0);
    }

    #[test]
    fn a_model_refusal_sets_the_earlier_entries_back() {
        let (mut h, [a, b, y]) = gate();
        // (a, b) as set, and y as an importer reads it (the layer updates it on read).
        let state = |h: &mut Harness<Gate>| {
            let y = read(h, y);
            (h.model().a, h.model().b, y)
        };
        assert_eq!(h.set_reals(&[a, b], &[1.0, 2.0]), fmi2OK);
        assert_eq!(state(&mut h), (1.0, 2.0, 3.0));
        assert_eq!(h.set_reals(&[a, b], &[5.0, B_LIMIT + 1.0]), fmi2Error);
        assert!(h.last_message().contains("b = 11 is too large"), "{}", h.last_message());
        assert_eq!(state(&mut h), (1.0, 2.0, 3.0), "a set back");
        // The same batch within the model's limit is applied whole.
        assert_eq!(h.set_reals(&[a, b], &[5.0, B_LIMIT]), fmi2OK);
        assert_eq!(state(&mut h), (5.0, B_LIMIT, 5.0 + B_LIMIT));
    }

    #[test]
    fn a_layer_refusal_applies_nothing_and_reads_nothing() {
        let (mut h, [a, b, y]) = gate();
        let unknown = y + 100;
        assert_eq!(h.set_reals(&[a, unknown], &[4.0, 1.0]), fmi2Error);
        assert!(h.last_message().contains(&format!("value reference {unknown} is not")));
        assert_eq!(h.set_reals(&[a, b], &[4.0, f64::NAN]), fmi2Error);
        assert_eq!(h.set_reals(&[a, y], &[4.0, 1.0]), fmi2Error, "an output");
        assert_eq!((h.model().a, h.model().reads.get()), (0.0, 0));
    }

    #[test]
    fn get_resolves_each_reference_and_names_a_bad_one() {
        let (mut h, [a, b, y]) = gate();
        assert_eq!(h.set_reals(&[a, b], &[1.5, 0.25]), fmi2OK);
        let mut out = [0.0; 3];
        assert_eq!(h.get_reals(&[y, a, b], &mut out), fmi2OK);
        assert_eq!(out, [1.75, 1.5, 0.25]);
        let unknown = y + 100;
        assert_eq!(h.get_reals(&[a, unknown, b], &mut out), fmi2Error);
        assert!(h.last_message().contains(&format!("value reference {unknown} is not")));
    }

    #[test]
    fn a_batch_like_the_last_one_still_has_its_values_checked() {
        let (mut h, [a, b, _]) = gate();
        assert_eq!(h.set_reals(&[a, b], &[1.0, 2.0]), fmi2OK);
        for bad in [f64::NAN, f64::INFINITY] {
            assert_eq!(h.set_reals(&[a, b], &[3.0, bad]), fmi2Error, "{bad}");
            assert!(h.last_message().contains("not a finite number"), "{}", h.last_message());
        }
        assert_eq!((h.model().a, h.model().b), (1.0, 2.0), "nothing of the refused batches");
        let c = h.vr("c");
        assert_eq!(h.set_reals(&[a, c], &[1.0, 0.5]), fmi2OK);
        // Outside [-1, 1]: clamped to the bound with a warning, the same batch once more.
        assert_eq!(h.set_reals(&[a, c], &[4.0, 2.0]), fmi2::fmi2Warning);
        assert!(h.last_message().contains("clamped to 1"), "{}", h.last_message());
        assert_eq!((h.model().a, h.model().c), (4.0, 1.0));
    }

    #[test]
    fn a_batch_checked_in_initialization_is_checked_again_after_it() {
        let (mut h, [a, _, _]) = gate();
        let k = h.vr("k");
        assert_eq!(h.set_reals(&[a, k], &[1.0, 5.0]), fmi2OK, "a fixed parameter in init");
        assert_eq!(h.exit_initialization(), fmi2OK);
        // The same references in stepComplete: k is fixed now, the batch is refused whole.
        assert_eq!(h.set_reals(&[a, k], &[2.0, 6.0]), fmi2Error);
        assert!(h.last_message().contains("cannot set \"k\""), "{}", h.last_message());
        assert_eq!((h.model().a, h.model().k), (1.0, 5.0));
        assert_eq!(h.set_reals(&[a], &[2.0]), fmi2OK, "a is still an input");
        assert_eq!(h.model().a, 2.0);
    }

    /// Inputs `u[0..3]` and outputs `x[0..3]` as elements of two arrays, `x[3]` an element
    /// beyond its array (a declaration error of the model), and a plain output `w`
    /// declared between `u` and `x`. `update_outputs` keeps `x[i] = 10 u[i]`.
    #[derive(Clone, Debug, Default, Serialize, Deserialize)]
    struct Arrays {
        u: [f64; 3],
        x: [f64; 3],
        w: f64,
    }

    impl Interface for Arrays {
        fn info() -> ModelInfo {
            crate::table::test_info(&[])
        }
        fn declare(d: &mut Declarations<Self>) {
            for (i, name) in ["u0", "u1", "u2"].into_iter().enumerate() {
                d.real_element(name, |m| &m.u, i).set_element(|m| &mut m.u).input().start(0.0);
            }
            d.real("w", |m| m.w).output();
            for (i, name) in ["x0", "x1", "x2", "x3"].into_iter().enumerate() {
                d.real_element(name, |m| &m.x, i).output();
            }
        }
        fn at_start() -> Option<Self> {
            Some(Arrays::default())
        }
    }

    impl fmu_model::FmuModel for Arrays {
        fn update_outputs(&mut self) {
            self.x = self.u.map(|u| 10.0 * u);
            self.w = -1.0;
        }
        fn do_step(&mut self, _: &StepRequest, _: &mut dyn Log) -> ModelResult<StepOutcome> {
            Ok(StepOutcome::OK)
        }
    }

    #[test]
    fn elements_of_an_array_are_read_and_written_in_any_order_mixed_with_plain_entries() {
        let mut h = Harness::<Arrays>::new().unwrap();
        assert_eq!(h.enter_initialization(0.0, None), fmi2OK);
        let [u0, u1, u2, w, x0, x1, x2] =
            ["u0", "u1", "u2", "w", "x0", "x1", "x2"].map(|n| h.vr(n));
        // A run of three, then out of order and repeated (the last write of u1 wins).
        assert_eq!(h.set_reals(&[u0, u1, u2], &[1.0, 2.0, 3.0]), fmi2OK);
        assert_eq!(h.model().u, [1.0, 2.0, 3.0]);
        for _ in 0..2 {
            assert_eq!(h.set_reals(&[u2, u1, u0, u1], &[4.0, 5.0, 6.0, 7.0]), fmi2OK);
            assert_eq!(h.model().u, [6.0, 7.0, 4.0]);
        }
        // Reads: the same batch twice (the kept plan), then others.
        let mut out = [0.0; 5];
        for _ in 0..2 {
            assert_eq!(h.get_reals(&[x1, x2, w, x0, u1], &mut out), fmi2OK);
            assert_eq!(out, [70.0, 40.0, -1.0, 60.0, 7.0]);
        }
        let mut run = [0.0; 3];
        assert_eq!(h.get_reals(&[x0, x1, x2], &mut run), fmi2OK);
        assert_eq!(run, [60.0, 70.0, 40.0]);
        // A refused value in a kept batch applies nothing.
        assert_eq!(h.set_reals(&[u2, u1, u0, u1], &[1.0, 1.0, f64::NAN, 1.0]), fmi2Error);
        assert_eq!(h.model().u, [6.0, 7.0, 4.0]);
    }

    #[test]
    fn an_element_beyond_its_array_panics_alone_and_in_a_run_as_its_getter_does() {
        // The shims turn the panic into fmi2Fatal; the harness calls the values code bare.
        let mut h = Harness::<Arrays>::new().unwrap();
        assert_eq!(h.enter_initialization(0.0, None), fmi2OK);
        let [x2, x3] = ["x2", "x3"].map(|n| h.vr(n));
        for vrs in [vec![x3], vec![x2, x3]] {
            let mut out = vec![0.0; vrs.len()];
            let read = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                h.get_reals(&vrs, &mut out)
            }));
            assert!(read.is_err(), "reading {vrs:?} did not panic");
        }
    }
}
