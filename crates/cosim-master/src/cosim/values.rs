//! Per-instance value buffers: the value references of one base type and their values,
//! resolved once so that each exchange is one fmi2Get/fmi2Set call per type and instance; and
//! the copies from outputs to inputs between steps, merged into runs of consecutive slots.

use crate::error::FmuError;
use crate::loader::Instance;
use fmi_schema::BaseType;

/// Value references and values of the Real, Integer and Boolean variables an instance
/// exchanges. Index `i` of `*_vrs` goes with index `i` of the values.
#[derive(Clone, Debug, Default)]
pub(crate) struct Values {
    pub real_vrs: Vec<u32>,
    pub real: Vec<f64>,
    pub integer_vrs: Vec<u32>,
    pub integer: Vec<i32>,
    pub boolean_vrs: Vec<u32>,
    pub boolean: Vec<bool>,
}

impl Values {
    /// The index of `vr` of `base_type`, added if new. Strings are not exchanged.
    pub fn slot(&mut self, base_type: BaseType, vr: u32) -> usize {
        fn find_or_push<T: Default>(vrs: &mut Vec<u32>, values: &mut Vec<T>, vr: u32) -> usize {
            if let Some(i) = vrs.iter().position(|&v| v == vr) {
                return i;
            }
            vrs.push(vr);
            values.push(T::default());
            vrs.len() - 1
        }
        match base_type {
            BaseType::Real => find_or_push(&mut self.real_vrs, &mut self.real, vr),
            BaseType::Integer => find_or_push(&mut self.integer_vrs, &mut self.integer, vr),
            BaseType::Boolean => find_or_push(&mut self.boolean_vrs, &mut self.boolean, vr),
            BaseType::String => unreachable!("String variables are refused before this"),
        }
    }

    /// The value at `index` of `base_type`, as f64 (Booleans 0 or 1).
    pub fn as_f64(&self, base_type: BaseType, index: usize) -> f64 {
        match base_type {
            BaseType::Real => self.real[index],
            BaseType::Integer => f64::from(self.integer[index]),
            BaseType::Boolean => f64::from(u8::from(self.boolean[index])),
            BaseType::String => f64::NAN,
        }
    }

    /// Copies the value at `from_index` of `from` into `self` at `to_index`.
    pub fn copy_from(
        &mut self,
        base_type: BaseType,
        to_index: usize,
        from: &Values,
        from_index: usize,
    ) {
        match base_type {
            BaseType::Real => self.real[to_index] = from.real[from_index],
            BaseType::Integer => self.integer[to_index] = from.integer[from_index],
            BaseType::Boolean => self.boolean[to_index] = from.boolean[from_index],
            BaseType::String => {}
        }
    }

    /// Reads every value from the instance (one call per non-empty type).
    pub fn get(&mut self, instance: &mut Instance) -> Result<(), FmuError> {
        if !self.real_vrs.is_empty() {
            instance.get_real(&self.real_vrs, &mut self.real)?;
        }
        if !self.integer_vrs.is_empty() {
            instance.get_integer(&self.integer_vrs, &mut self.integer)?;
        }
        if !self.boolean_vrs.is_empty() {
            instance.get_boolean(&self.boolean_vrs, &mut self.boolean)?;
        }
        Ok(())
    }
}

/// The input values a run last set on one instance, per type, to skip a set that would
/// change nothing: between two steps nothing but the master's own fmi2Set* writes an input
/// (an FMU never changes its inputs, spec 2.1.7), so an instance still holds the values of
/// the last fmi2Set* of the same references that returned fmi2OK. Kept only within one run's
/// steps ([`Sent::forget`] before them: fmi2Reset, the start values and initialization set
/// inputs the other ways), never across a call that failed or warned (the next one sets
/// again), and compared bit for bit (-0.0 is not 0.0; a NaN is the same only with the same
/// bits).
#[derive(Clone, Debug, Default)]
pub(crate) struct Sent {
    real: Kept<f64>,
    integer: Kept<i32>,
    boolean: Kept<bool>,
}

/// The values of one type of the last fmi2Set*, if they are known to be the instance's.
#[derive(Clone, Debug, Default)]
struct Kept<T> {
    values: Vec<T>,
    valid: bool,
}

/// Equality of the bits of a value (for a Real, not `==`: 0.0 == -0.0, NaN != NaN).
trait SameBits: Copy {
    fn same_bits(self, other: Self) -> bool;
}

impl SameBits for f64 {
    fn same_bits(self, other: f64) -> bool {
        self.to_bits() == other.to_bits()
    }
}

impl SameBits for i32 {
    fn same_bits(self, other: i32) -> bool {
        self == other
    }
}

impl SameBits for bool {
    fn same_bits(self, other: bool) -> bool {
        self == other
    }
}

impl<T: SameBits> Kept<T> {
    /// The instance holds `values` already.
    fn holds(&self, values: &[T]) -> bool {
        self.valid
            && self.values.len() == values.len()
            && self.values.iter().zip(values).all(|(&a, &b)| a.same_bits(b))
    }

    /// Sets `values` through `set` unless the instance holds them already; keeps them if the
    /// call returned fmi2OK.
    fn set(
        &mut self,
        values: &[T],
        instance: &mut Instance,
        set: impl FnOnce(&mut Instance) -> Result<(), FmuError>,
    ) -> Result<(), FmuError> {
        if values.is_empty() || self.holds(values) {
            return Ok(());
        }
        self.valid = false;
        set(instance)?;
        if !instance.warned() {
            self.values.clear();
            self.values.extend_from_slice(values);
            self.valid = true;
        }
        Ok(())
    }
}

impl Sent {
    /// Nothing is known of the instance's inputs.
    pub fn forget(&mut self) {
        self.real.valid = false;
        self.integer.valid = false;
        self.boolean.valid = false;
    }

    /// The instance is known to hold what it was last sent of every type `inputs` has.
    pub fn known(&self, inputs: &Values) -> bool {
        (inputs.real.is_empty() || self.real.valid)
            && (inputs.integer.is_empty() || self.integer.valid)
            && (inputs.boolean.is_empty() || self.boolean.valid)
    }
}

impl Values {
    /// Writes every value to the instance (one call per non-empty type), but for the types
    /// whose values it holds already ([`Sent`]).
    pub fn set_changed(&self, instance: &mut Instance, sent: &mut Sent) -> Result<(), FmuError> {
        sent.real.set(&self.real, instance, |i| i.set_real(&self.real_vrs, &self.real))?;
        sent.integer
            .set(&self.integer, instance, |i| i.set_integer(&self.integer_vrs, &self.integer))?;
        sent.boolean
            .set(&self.boolean, instance, |i| i.set_boolean(&self.boolean_vrs, &self.boolean))
    }
}

/// The copies that feed one instance's connected inputs from their sources' observed values,
/// as runs of consecutive slots: connecting a whole signal vector (the plant's 12 pose outputs
/// to the controller's 12 inputs) is one slice copy per step instead of one per link.
#[derive(Clone, Debug, Default)]
pub(crate) struct Copies {
    runs: Vec<Run>,
}

/// `len` values of `base_type` from slot `from_start` of member `from_member`'s observed
/// values to slot `to_start` of the inputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Run {
    base_type: BaseType,
    from_member: usize,
    from_start: usize,
    to_start: usize,
    len: usize,
}

impl Copies {
    /// The runs of one instance's links, each (type, slot in its inputs, source member, slot
    /// in the source's observed values); a link that continues the previous one (same type
    /// and source, both slots one further) extends its run.
    pub fn new(links: impl IntoIterator<Item = (BaseType, usize, usize, usize)>) -> Copies {
        let mut runs: Vec<Run> = Vec::new();
        for (base_type, to_index, from_member, from_index) in links {
            if let Some(run) = runs.last_mut()
                && run.base_type == base_type
                && run.from_member == from_member
                && run.to_start + run.len == to_index
                && run.from_start + run.len == from_index
            {
                run.len += 1;
                continue;
            }
            runs.push(Run {
                base_type,
                from_member,
                from_start: from_index,
                to_start: to_index,
                len: 1,
            });
        }
        Copies { runs }
    }

    /// Copies every connected input into `inputs` from `observed` (every member's observed
    /// values, by member index).
    pub fn apply(&self, inputs: &mut Values, observed: &[Values]) {
        for run in &self.runs {
            let from = &observed[run.from_member];
            let to = run.to_start..run.to_start + run.len;
            let at = run.from_start..run.from_start + run.len;
            match run.base_type {
                BaseType::Real => inputs.real[to].copy_from_slice(&from.real[at]),
                BaseType::Integer => inputs.integer[to].copy_from_slice(&from.integer[at]),
                BaseType::Boolean => inputs.boolean[to].copy_from_slice(&from.boolean[at]),
                BaseType::String => {}
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const REAL: BaseType = BaseType::Real;

    /// Observed values of two members: member 0 with Reals 10, 11, 12, 13 and Booleans
    /// true, false; member 1 with Reals 20, 21.
    fn observed() -> Vec<Values> {
        let a = Values {
            real: vec![10.0, 11.0, 12.0, 13.0],
            boolean: vec![true, false],
            ..Values::default()
        };
        let b = Values { real: vec![20.0, 21.0], ..Values::default() };
        vec![a, b]
    }

    #[test]
    fn kept_values_hold_only_the_same_bits_and_only_while_valid() {
        let mut kept = Kept { values: vec![0.0, f64::NAN, 1.5], valid: true };
        assert!(!kept.holds(&[0.0, 1.0, 1.5]), "another value");
        assert!(!kept.holds(&[-0.0, f64::NAN, 1.5]), "-0.0 == 0.0 but its bits differ");
        assert!(kept.holds(&[0.0, f64::NAN, 1.5]), "the same NaN bits");
        assert!(!kept.holds(&[0.0, f64::NAN]), "another length");
        kept.valid = false;
        assert!(!kept.holds(&[0.0, f64::NAN, 1.5]), "forgotten");
    }

    #[test]
    fn consecutive_links_merge_into_one_run() {
        let links = (0..4).map(|i| (REAL, i, 0, i));
        let copies = Copies::new(links);
        assert_eq!(copies.runs.len(), 1);
        let mut inputs = Values { real: vec![0.0; 4], ..Values::default() };
        copies.apply(&mut inputs, &observed());
        assert_eq!(inputs.real, [10.0, 11.0, 12.0, 13.0]);
    }

    #[test]
    fn every_link_is_copied_whatever_its_order_type_and_source() {
        // Inputs: Reals [from 0.3, from 1.0, from 0.0, from 1.1], Boolean [from 0.b1].
        let links = [
            (REAL, 0, 0, 3),
            (REAL, 1, 1, 0),
            (REAL, 2, 0, 0),
            (REAL, 3, 1, 1),
            (BaseType::Boolean, 0, 0, 1),
        ];
        let copies = Copies::new(links);
        // (1, 1, 0) and (3, 1, 1) are not consecutive in the input slots: separate runs.
        assert_eq!(copies.runs.len(), 5);
        let mut inputs = Values { real: vec![0.0; 4], boolean: vec![true], ..Values::default() };
        copies.apply(&mut inputs, &observed());
        assert_eq!(inputs.real, [13.0, 20.0, 10.0, 21.0]);
        assert_eq!(inputs.boolean, [false]);
    }
}
