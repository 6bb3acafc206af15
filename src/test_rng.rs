//! Deterministic test data for the unit tests: one xorshift64 generator (shifts 13, 7, 17)
//! instead of a copy in every test module.

/// xorshift64 with shifts (13, 7, 17); the seed must not be 0.
pub(crate) struct XorShift(pub u64);

impl XorShift {
    /// The next state.
    pub(crate) fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    /// A value in -m..=m (m >= 0) from the next state.
    pub(crate) fn signed(&mut self, m: i64) -> i64 {
        (self.next() % (2 * m as u64 + 1)) as i64 - m
    }
}
