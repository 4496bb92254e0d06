//! The timing-mode scheduler's choice: which core runs next and until when.
//!
//! The awake core with the lowest local clock runs; among cores at the same clock the first in
//! rotating order from the round-robin position wins (the rotation plays the round-robin arbiters
//! of the shared resources). The chosen core may run until its clock reaches the lowest clock of
//! the other awake cores.
//!
//! The choice runs at every core switch (with cores in lockstep on SPMD code, every few
//! instructions), so it is one pass over the clocks in rotation order, from the round-robin
//! position to the end and then from the start: a strict `<` keeps the first core in that order
//! among equal clocks, and the pass keeps the lowest and the second-lowest clock with conditional
//! moves (no data-dependent branches).

/// The scheduler's choice.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Choice {
    /// Core to run.
    pub core: usize,
    /// Its clock.
    pub clock: u64,
    /// Lowest clock among the other awake cores (`u64::MAX` if none).
    pub second: u64,
}

/// Pick the next core among `clock.len()` cores from round-robin position `rr`; `None` if every
/// core is asleep.
#[inline(always)]
pub fn pick(clock: &[u64], asleep: &[bool], rr: usize) -> Option<Choice> {
    let mut keys = [u64::MAX; MAX_CORES];
    let n = clock.len().min(MAX_CORES);
    for (k, key) in keys[..n].iter_mut().enumerate() {
        *key = awake_key(clock[k], asleep[k]);
    }
    pick_keys(&keys[..n], rr)
}

/// Most cores [`pick`] handles.
pub const MAX_CORES: usize = 16;

/// The key [`pick_keys`] takes for a core: its clock, or `u64::MAX` if it is asleep (awake clocks
/// stay below `u64::MAX`).
#[inline(always)]
pub fn awake_key(clock: u64, asleep: bool) -> u64 {
    if asleep {
        u64::MAX
    } else {
        clock
    }
}

/// [`pick`] over keys from [`awake_key`].
#[inline(always)]
pub fn pick_keys(keys: &[u64], rr: usize) -> Option<Choice> {
    let n = keys.len();
    debug_assert!(rr < n.max(1));
    let (mut lo, mut hi, mut core) = (u64::MAX, u64::MAX, usize::MAX);
    let mut visit = |k: usize| {
        let t = keys[k];
        let less = t < lo;
        hi = if less { lo } else { hi.min(t) };
        core = if less { k } else { core };
        lo = if less { t } else { lo };
    };
    for k in rr..n {
        visit(k);
    }
    for k in 0..rr.min(n) {
        visit(k);
    }
    (core != usize::MAX).then_some(Choice {
        core,
        clock: lo,
        second: hi,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rule written plainly: lowest clock, ties to the first in rotating order from `rr`.
    fn reference(clock: &[u64], asleep: &[bool], rr: usize) -> Option<Choice> {
        let n = clock.len();
        let order: Vec<usize> = (0..n).map(|i| (rr + i) % n).collect();
        let best = order
            .iter()
            .copied()
            .filter(|&k| !asleep[k])
            .min_by_key(|&k| clock[k])?;
        let second = order
            .iter()
            .copied()
            .filter(|&k| !asleep[k] && k != best)
            .map(|k| clock[k])
            .min()
            .unwrap_or(u64::MAX);
        Some(Choice {
            core: best,
            clock: clock[best],
            second,
        })
    }

    #[test]
    fn agrees_with_the_plain_rule() {
        let mut x = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x
        };
        for _ in 0..20_000 {
            let n = 1 + (next() % 9) as usize;
            // Few distinct clocks, so ties are common.
            let clock: Vec<u64> = (0..n).map(|_| 1000 + next() % 4).collect();
            let asleep: Vec<bool> = (0..n).map(|_| next() % 4 == 0).collect();
            let rr = (next() % n as u64) as usize;
            assert_eq!(
                pick(&clock, &asleep, rr),
                reference(&clock, &asleep, rr),
                "{clock:?} {asleep:?} {rr}"
            );
        }
    }

    #[test]
    fn ties_rotate_and_all_asleep_is_none() {
        let clock = [5, 5, 5];
        assert_eq!(pick(&clock, &[false; 3], 0).unwrap().core, 0);
        assert_eq!(pick(&clock, &[false; 3], 1).unwrap().core, 1);
        assert_eq!(pick(&clock, &[false; 3], 2).unwrap().core, 2);
        assert_eq!(pick(&clock, &[true, false, false], 0).unwrap().core, 1);
        assert_eq!(pick(&clock, &[true; 3], 1), None);
        let one = pick(&[7], &[false], 0).unwrap();
        assert_eq!((one.core, one.second), (0, u64::MAX));
    }
}
