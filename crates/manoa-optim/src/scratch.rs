//! A zeroed `f64` work buffer whose length is known only at run time: on the stack up to
//! [`STACK_LEN`] values (no allocation on the hot paths of the test functions and the
//! diversity measure), on the heap beyond.

/// The longest buffer kept on the stack.
pub(crate) const STACK_LEN: usize = 64;

/// A zeroed buffer of `len` values.
#[allow(clippy::large_enum_variant)] // the inline variant is the point: no allocation
pub(crate) enum Scratch {
    /// Up to [`STACK_LEN`] values, inline.
    Stack([f64; STACK_LEN], usize),
    /// Longer buffers.
    Heap(Vec<f64>),
}

impl Scratch {
    /// `len` zeros.
    #[inline]
    pub(crate) fn zeroed(len: usize) -> Self {
        if len <= STACK_LEN {
            Scratch::Stack([0.0; STACK_LEN], len)
        } else {
            Scratch::Heap(vec![0.0; len])
        }
    }

    /// The buffer.
    #[inline]
    pub(crate) fn as_mut(&mut self) -> &mut [f64] {
        match self {
            Scratch::Stack(a, len) => &mut a[..*len],
            Scratch::Heap(v) => v,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_storages_give_zeroed_buffers_of_the_asked_length() {
        for len in [0, 1, STACK_LEN, STACK_LEN + 1, 300] {
            let mut s = Scratch::zeroed(len);
            assert_eq!(s.as_mut().len(), len);
            assert!(s.as_mut().iter().all(|&v| v == 0.0));
        }
    }
}
