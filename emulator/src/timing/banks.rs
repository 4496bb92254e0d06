//! Banked memories and shared ports: each bank (or port) grants one request per cycle; a request
//! that finds its bank taken waits for the next free cycle, and the wait is counted as contention.
//!
//! The TCDM has 16 word-interleaved banks: bank = `addr[5:2]`, so consecutive words go to
//! consecutive banks and 16 words (64 bytes) later the banks repeat (gap9-timing.md: 16 banks of
//! 8 KiB, word-interleaved). The scheduler steps cores in the order of their requests, so
//! requests reach a bank in non-decreasing time, and keeping "the next cycle the bank is free" is
//! exact arbitration; among requests of the same cycle the scheduler's rotating order plays the
//! round-robin arbiter.
//! Each set of banks checks that order: a request earlier than one it already granted is counted
//! as late ([`Banks::late`]; runs report the total, which the scheduler keeps at 0).

/// A set of banks, each busy for `busy` cycles per granted request.
#[derive(Clone, Debug)]
pub struct Banks {
    free: Vec<u64>,
    busy: u64,
    /// Latest request cycle so far, and the requests that came earlier than it.
    latest: u64,
    late: u64,
}

impl Banks {
    pub fn new(n: usize, busy: u64) -> Banks {
        Banks {
            free: vec![0; n],
            busy,
            latest: 0,
            late: 0,
        }
    }

    /// Request bank `b` at cycle `t`: the cycle the request is granted (>= t).
    #[inline]
    pub fn request(&mut self, b: usize, t: u64) -> u64 {
        self.late += (t < self.latest) as u64;
        self.latest = self.latest.max(t);
        let slot = &mut self.free[b];
        let grant = t.max(*slot);
        *slot = grant + self.busy;
        grant
    }

    /// The first cycle bank `b` can grant a request.
    pub fn free_at(&self, b: usize) -> u64 {
        self.free[b]
    }

    /// Keep bank `b` busy until cycle `until` (for requests holding a unit several cycles).
    pub fn hold(&mut self, b: usize, until: u64) {
        self.free[b] = self.free[b].max(until);
    }

    /// Requests that came earlier than a request granted before them (0 when every request
    /// arrives in time order).
    pub fn late(&self) -> u64 {
        self.late
    }

    /// Number of banks.
    pub fn len(&self) -> usize {
        self.free.len()
    }

    pub fn is_empty(&self) -> bool {
        self.free.is_empty()
    }
}

/// TCDM bank of an L1 address (`addr[5:2]` for 16 banks).
#[inline]
pub fn tcdm_bank(addr: u32, banks: u32) -> usize {
    ((addr >> 2) % banks) as usize
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_grant_per_cycle() {
        let mut b = Banks::new(16, 1);
        assert_eq!(b.request(3, 10), 10);
        assert_eq!(b.request(3, 10), 11);
        assert_eq!(b.request(3, 10), 12);
        assert_eq!(b.request(4, 10), 10);
        assert_eq!(b.request(3, 20), 20);
        assert_eq!(b.late(), 0);
    }

    #[test]
    fn a_request_earlier_than_a_granted_one_is_late() {
        let mut b = Banks::new(16, 1);
        b.request(3, 10);
        b.request(4, 12);
        b.request(3, 11);
        assert_eq!(b.late(), 1);
    }

    #[test]
    fn interleaving() {
        assert_eq!(tcdm_bank(0x1000_0000, 16), 0);
        assert_eq!(tcdm_bank(0x1000_0004, 16), 1);
        assert_eq!(tcdm_bank(0x1000_003c, 16), 15);
        assert_eq!(tcdm_bank(0x1000_0040, 16), 0);
    }
}
