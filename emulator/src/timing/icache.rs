//! The cluster's shared instruction cache: 4 KiB, 4-way set associative, 16-byte lines, LRU
//! replacement, refilled from L2 (gap9-timing.md: 4 KiB shared, 4-way, 16 B lines, miss refill
//! about 18-20 cycles). Code in L1 (TCDM) is fetched without the cache.
//!
//! A line being refilled for one core is usable by another only once the refill is done, so two
//! cores missing on the same line at nearly the same time pay one refill, the second one waiting
//! for it.

/// The tag of an invalid way (real tags are line numbers shifted right, far below it).
const INVALID: u32 = u32::MAX;

/// Ways per set (`cost_models::cluster::ICACHE_WAYS`), fixed at build time so a lookup is a few
/// unrolled compares.
const WAYS: usize = cost_models::cluster::ICACHE_WAYS as usize;

/// The ways of one set.
#[derive(Clone, Copy, Debug)]
struct Set {
    /// Tag of each way ([`INVALID`] if the way holds nothing).
    tag: [u32; WAYS],
    /// Cycle at which each way's data is present.
    ready: [u64; WAYS],
    /// Last use of each way, for LRU.
    used: [u64; WAYS],
}

/// The instruction cache: its sets, each with the fields of its ways side by side.
#[derive(Clone, Debug)]
pub struct ICache {
    sets: Vec<Set>,
    line_shift: u32,
    set_mask: u32,
    tag_shift: u32,
    refill: u64,
    tick: u64,
    /// Latest fetch cycle so far, and the fetches that came earlier than it (the time-order
    /// self-check, as [`super::banks::Banks::late`]).
    latest: u64,
    late: u64,
}

/// Result of a fetch lookup.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Lookup {
    /// Cycle at which the instruction bytes are available (>= the request cycle).
    pub ready: u64,
    /// The lookup missed and started a refill.
    pub miss: bool,
}

impl ICache {
    /// A cache of `bytes` in lines of `line` bytes (`WAYS` ways), refilled in `refill` cycles.
    pub fn new(bytes: u32, line: u32, refill: u64) -> ICache {
        let sets = (bytes / line / WAYS as u32) as usize;
        ICache {
            sets: vec![
                Set {
                    tag: [INVALID; WAYS],
                    ready: [0; WAYS],
                    used: [0; WAYS],
                };
                sets
            ],
            line_shift: line.trailing_zeros(),
            set_mask: sets as u32 - 1,
            tag_shift: sets.trailing_zeros(),
            refill,
            tick: 0,
            latest: 0,
            late: 0,
        }
    }

    /// Line number of an address.
    #[inline]
    pub fn line(&self, addr: u32) -> u32 {
        addr >> self.line_shift
    }

    /// Fetch from line `line` at cycle `t`.
    #[inline]
    pub fn fetch(&mut self, line: u32, t: u64) -> Lookup {
        self.tick += 1;
        self.late += (t < self.latest) as u64;
        self.latest = self.latest.max(t);
        let tag = line >> self.tag_shift;
        let set = &mut self.sets[(line & self.set_mask) as usize];
        if let Some(w) = (0..WAYS).find(|&w| set.tag[w] == tag) {
            set.used[w] = self.tick;
            return Lookup {
                ready: t.max(set.ready[w]),
                miss: false,
            };
        }
        // Victim: an invalid way if any, else the least recently used (the first on ties).
        let victim = (0..WAYS)
            .min_by_key(|&w| (set.tag[w] != INVALID, set.used[w]))
            .expect("at least one way");
        set.tag[victim] = tag;
        set.ready[victim] = t + self.refill;
        set.used[victim] = self.tick;
        Lookup {
            ready: t + self.refill,
            miss: true,
        }
    }

    /// Fetches that came earlier than a fetch before them (0 when all arrive in time order).
    pub fn late(&self) -> u64 {
        self.late
    }

    /// Drop every line (the icache-control flush register).
    pub fn flush(&mut self) {
        for s in &mut self.sets {
            s.tag = [INVALID; WAYS];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hit_miss_and_lru() {
        let mut c = ICache::new(4096, 16, 19);
        let l = c.line(0x1c01_0000);
        assert_eq!(
            c.fetch(l, 100),
            Lookup {
                ready: 119,
                miss: true
            }
        );
        // Another core asking before the refill completes waits for it.
        assert_eq!(
            c.fetch(l, 105),
            Lookup {
                ready: 119,
                miss: false
            }
        );
        assert_eq!(
            c.fetch(l, 200),
            Lookup {
                ready: 200,
                miss: false
            }
        );
        // Five lines mapping to the same set (64 sets): the least recently used is evicted.
        let same_set: Vec<u32> = (0..5).map(|k| l + 64 * k).collect();
        for (k, &x) in same_set.iter().enumerate().skip(1) {
            assert!(c.fetch(x, 300 + k as u64).miss);
        }
        assert!(c.fetch(l, 500).miss, "the first line was the LRU victim");
    }

    #[test]
    fn loop_larger_than_cache_always_misses() {
        let mut c = ICache::new(4096, 16, 19);
        // 8 KiB of straight-line code, twice: every line misses both times (LRU thrashing).
        let mut misses = 0;
        for _ in 0..2 {
            for line in 0..512 {
                misses += c.fetch(line, 0).miss as u32;
            }
        }
        assert_eq!(misses, 1024);
        // 2 KiB loop: misses only the first time.
        let mut c = ICache::new(4096, 16, 19);
        let mut misses = 0;
        for _ in 0..3 {
            for line in 0..128 {
                misses += c.fetch(line, 0).miss as u32;
            }
        }
        assert_eq!(misses, 128);
    }
}
