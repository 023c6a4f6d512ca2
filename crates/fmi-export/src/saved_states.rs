//! The FMU states an instance has handed out (spec 2.1.8).
//!
//! An `fmi2FMUstate` is a pointer to a boxed [`SavedState`]. The instance keeps the list of
//! the ones it made (fmi2GetFMUstate, fmi2DeSerializeFMUstate) and not yet freed, so that
//! - every function that takes a state accepts only those: a pointer of another instance,
//!   of another FMU, a freed one or garbage is refused with a message, never dereferenced;
//! - fmi2FreeInstance frees the ones the importer did not free (spec 2.1.5: it "frees all
//!   the allocated memory and other resources that have been allocated by the functions of
//!   the FMU interface").

use std::ffi::c_void;

use crate::fmu_state::SavedState;

pub struct SavedStates<M> {
    /// Pointers from `Box::into_raw`, each owned by this list until freed.
    live: Vec<*mut SavedState<M>>,
}

// SAFETY: the list owns its boxes as a Vec<Box<SavedState<M>>> would; the raw pointers are
// only an address the importer also holds, never shared between threads by this layer.
unsafe impl<M: Send> Send for SavedStates<M> {}

impl<M> Default for SavedStates<M> {
    fn default() -> Self {
        SavedStates { live: Vec::new() }
    }
}

impl<M> SavedStates<M> {
    /// Keeps `state` and returns the pointer the importer gets.
    pub fn add(&mut self, state: SavedState<M>) -> *mut c_void {
        let pointer = Box::into_raw(Box::new(state));
        self.live.push(pointer);
        pointer.cast()
    }

    /// The state behind `pointer`, if it is one of this instance's live states.
    pub fn get(&mut self, pointer: *mut c_void) -> Option<&mut SavedState<M>> {
        let pointer = pointer.cast::<SavedState<M>>();
        if self.live.contains(&pointer) {
            // SAFETY: in the list, so it came from `add` and has not been freed; `&mut self`
            // makes the borrow unique.
            Some(unsafe { &mut *pointer })
        } else {
            None
        }
    }

    /// Frees the state behind `pointer`; false if it is not one of this instance's.
    pub fn free(&mut self, pointer: *mut c_void) -> bool {
        let pointer = pointer.cast::<SavedState<M>>();
        match self.live.iter().position(|&p| p == pointer) {
            Some(index) => {
                self.live.swap_remove(index);
                // SAFETY: came from `Box::into_raw` in `add`, removed from the list: freed once.
                drop(unsafe { Box::from_raw(pointer) });
                true
            }
            None => false,
        }
    }

    /// How many states are alive.
    pub fn len(&self) -> usize {
        self.live.len()
    }

    pub fn is_empty(&self) -> bool {
        self.live.is_empty()
    }
}

impl<M> Drop for SavedStates<M> {
    fn drop(&mut self) {
        for pointer in self.live.drain(..) {
            // SAFETY: as in `free`.
            drop(unsafe { Box::from_raw(pointer) });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::instance::LayerState;

    fn state(model: u32) -> SavedState<u32> {
        SavedState {
            model,
            layer: LayerState::new(),
        }
    }

    #[test]
    fn only_live_states_of_this_list_are_accepted() {
        let mut ours = SavedStates::default();
        let mut theirs = SavedStates::default();
        let a = ours.add(state(1));
        let b = theirs.add(state(2));
        assert_eq!(ours.get(a).map(|s| s.model), Some(1));
        assert!(ours.get(b).is_none());
        assert!(ours.get(std::ptr::null_mut()).is_none());
        assert!(!ours.free(b));
        assert!(ours.free(a));
        assert!(ours.get(a).is_none(), "a freed state is refused");
        assert!(!ours.free(a), "and is not freed twice");
        assert!(theirs.free(b));
    }

    #[test]
    fn what_is_left_is_freed_with_the_list() {
        let mut states = SavedStates::default();
        states.add(state(1));
        states.add(state(2));
        assert_eq!(states.len(), 2);
        drop(states); // Miri or valgrind would see a leak otherwise
    }
}
