//! A small deterministic random generator for the unit tests (Marsaglia's xorshift64 with the
//! shifts 13, 7, 17), so that a failing case is the same on every run.

/// The generator; `next` gives the next 64-bit value.
pub struct XorShift(u64);

impl XorShift {
    /// A generator from a nonzero seed.
    pub fn new(seed: u64) -> XorShift {
        assert_ne!(seed, 0, "xorshift needs a nonzero seed");
        XorShift(seed)
    }

    /// The next value.
    pub fn next(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        self.0 = x;
        x
    }
}
