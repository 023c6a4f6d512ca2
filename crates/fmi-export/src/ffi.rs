//! C pointers to Rust references: NULL, alignment and length checks, in one place.

use std::ffi::{CStr, c_char};

/// Why a pointer argument can not be used.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PointerError {
    Null,
    Misaligned,
    TooLong,
}

impl PointerError {
    pub fn describe(self, argument: &str, len: usize) -> String {
        match self {
            PointerError::Null => format!("{argument} is NULL (with {len} elements)"),
            PointerError::Misaligned => format!("{argument} is not aligned for its type"),
            PointerError::TooLong => format!("{argument} has an impossible length {len}"),
        }
    }
}

fn check<T>(ptr: *const T, len: usize) -> Result<(), PointerError> {
    if ptr.is_null() {
        return Err(PointerError::Null);
    }
    if !ptr.is_aligned() {
        return Err(PointerError::Misaligned);
    }
    if len > isize::MAX as usize / size_of::<T>().max(1) {
        return Err(PointerError::TooLong);
    }
    Ok(())
}

/// `len` elements at `ptr`; an empty slice for `len == 0`, whatever `ptr` is.
///
/// # Safety
/// If `len > 0` and `ptr` is not NULL, `ptr` must point to `len` initialized elements that
/// stay valid and unchanged for `'a` (the FMI caller's promise for array arguments).
pub unsafe fn slice<'a, T>(ptr: *const T, len: usize) -> Result<&'a [T], PointerError> {
    if len == 0 {
        return Ok(&[]);
    }
    check(ptr, len)?;
    // SAFETY: non-NULL, aligned, length in range (checked); validity is the caller's promise.
    Ok(unsafe { std::slice::from_raw_parts(ptr, len) })
}

/// `len` writable elements at `ptr`; an empty slice for `len == 0`.
///
/// # Safety
/// As [`slice`], and nothing else may access the elements during `'a`.
pub unsafe fn slice_mut<'a, T>(ptr: *mut T, len: usize) -> Result<&'a mut [T], PointerError> {
    if len == 0 {
        return Ok(&mut []);
    }
    check(ptr, len)?;
    // SAFETY: as in `slice`; exclusive access is the caller's promise.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, len) })
}

/// A C string argument, `None` for NULL.
///
/// # Safety
/// A non-NULL `ptr` must point to a NUL-terminated string valid for `'a`.
pub unsafe fn c_str<'a>(ptr: *const c_char) -> Option<&'a CStr> {
    if ptr.is_null() {
        None
    } else {
        // SAFETY: non-NULL; termination and validity are the caller's promise.
        Some(unsafe { CStr::from_ptr(ptr) })
    }
}

/// A single writable out-argument.
///
/// # Safety
/// A non-NULL `ptr` must point to a valid, exclusively accessible `T` for `'a`.
pub unsafe fn out<'a, T>(ptr: *mut T) -> Result<&'a mut T, PointerError> {
    check(ptr.cast_const(), 1)?;
    // SAFETY: non-NULL and aligned (checked); validity is the caller's promise.
    Ok(unsafe { &mut *ptr })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn null_with_zero_length_is_empty() {
        let s: &[u32] = unsafe { slice(std::ptr::null(), 0) }.unwrap();
        assert!(s.is_empty());
    }

    #[test]
    fn null_with_length_is_refused() {
        let r: Result<&[u32], _> = unsafe { slice(std::ptr::null(), 3) };
        assert_eq!(r.unwrap_err(), PointerError::Null);
    }

    #[test]
    fn misaligned_is_refused() {
        let data = [0u64; 2];
        let ptr = (data.as_ptr() as *const u8).wrapping_add(1) as *const u64;
        let r: Result<&[u64], _> = unsafe { slice(ptr, 1) };
        assert_eq!(r.unwrap_err(), PointerError::Misaligned);
    }

    #[test]
    fn impossible_length_is_refused() {
        let data = [0u64; 2];
        let r: Result<&[u64], _> = unsafe { slice(data.as_ptr(), usize::MAX / 2) };
        assert_eq!(r.unwrap_err(), PointerError::TooLong);
    }
}
