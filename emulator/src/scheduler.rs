//! The timing-mode scheduler's choice: which core runs next and until when.
//!
//! The awake core with the earliest time runs (its clock, or the cycle of the shared request it
//! stopped before, whichever is later; the keys below are those times); among cores at the same
//! time the first in rotating order from the round-robin position wins (the rotation plays the
//! round-robin arbiters of the shared resources). The chosen core may run until its requests reach
//! the earliest time of the other awake cores.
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
/// core is asleep. A core's time is its clock, or later, `parked`, where it stopped before an
/// instruction whose first shared request comes then.
#[inline(always)]
pub fn pick(clock: &[u64], parked: &[u64], asleep: &[bool], rr: usize) -> Option<Choice> {
    let mut keys = [u64::MAX; MAX_CORES];
    let n = clock.len().min(MAX_CORES);
    for (k, key) in keys[..n].iter_mut().enumerate() {
        *key = awake_key(clock[k].max(parked[k]), asleep[k]);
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

/// Keys stored twice in a row (`keys[k] == keys[k + n]` for `k < n`), so that the rotation from
/// any round-robin position is one contiguous window; for the cluster's core counts the window has
/// a length known at build time and the pass is unrolled.
#[derive(Clone, Debug)]
pub struct Doubled {
    keys: [u64; 2 * MAX_CORES],
    n: usize,
    /// From the last pick: its `second`, and how many cores other than the chosen one have that
    /// key (0: no shortcut for the next pick).
    second: u64,
    ties: u32,
}

impl Doubled {
    /// The keys of `clock.len()` cores (at most [`MAX_CORES`]).
    #[inline(always)]
    pub fn new(clock: &[u64], parked: &[u64], asleep: &[bool]) -> Doubled {
        let n = clock.len().min(MAX_CORES);
        let mut d = Doubled {
            keys: [u64::MAX; 2 * MAX_CORES],
            n,
            second: u64::MAX,
            ties: 0,
        };
        for k in 0..n {
            d.set(k, awake_key(clock[k].max(parked[k]), asleep[k]));
        }
        d
    }

    /// Core `c`'s key is now `key`.
    #[inline(always)]
    pub fn set(&mut self, c: usize, key: u64) {
        // (Indices below `2 * MAX_CORES` for `c < n <= MAX_CORES`: the masks only drop the tests.)
        self.keys[c % (2 * MAX_CORES)] = key;
        self.keys[(c + self.n) % (2 * MAX_CORES)] = key;
    }

    /// The same choice as [`pick_keys`]. Between two picks only the core chosen by the first may
    /// change its key (with `rr` the position after it), as in the machine's turns.
    ///
    /// Shortcut: the chosen core ran until its key reached the old `second`, the lowest of the
    /// others. If other cores tie at that key, the first of them in rotating order is the choice,
    /// and when another core stays at that key, `second` is the same key: no pass over the keys is
    /// needed, only a search from `rr` for the first core at that key. Cores in lockstep on SPMD
    /// code take this path on most switches.
    ///
    /// When the choice is the last core at that key, the same search finds it, and `second` is
    /// the lowest key of the other cores: one pass without the rotation. The search is a branch
    /// that the host predicts, so the next turn starts before the keys are compared; the pass over
    /// all the keys in rotation is a chain of conditional moves that the next turn waits for. (All but
    /// one of the 2.9 million switches of the 9-core speed benchmark at OUTER = 4,000 take one of
    /// the two shortcuts.)
    #[inline(always)]
    pub fn pick(&mut self, rr: usize) -> Option<Choice> {
        let n = self.n;
        let m = self.second;
        if self.ties > 0 {
            // The core that ran is the one before `rr`; its key is at `rr + n - 1` of the doubled
            // keys.
            let ran = self.keys[rr + n - 1];
            if ran >= m {
                let ties = self.ties - 1 + (ran == m) as u32;
                // The first core in rotating order at `m`: one of the cores other than the one
                // that ran is (`self.ties` of them), so the search finds it within `n - 1` keys
                // of `rr`. (It runs over a window of fixed length: no bounds tests.)
                let w: &[u64; MAX_CORES] = self.keys[rr..rr + MAX_CORES].try_into().expect("keys");
                let i = rr + w.iter().position(|&k| k == m).unwrap_or(0);
                let core = if i >= n { i - n } else { i };
                if ties > 0 {
                    self.ties = ties;
                    return Some(Choice {
                        core,
                        clock: m,
                        second: m,
                    });
                }
                // The last core at `m` (every other key is later): `second` is the lowest key
                // of the others, which follow it in the doubled keys.
                let (second, eq) = match n {
                    9 => self.lowest::<8>(core + 1),
                    8 => self.lowest::<7>(core + 1),
                    _ => {
                        let w = &self.keys[core + 1..core + n];
                        let lo = w.iter().copied().min().unwrap_or(u64::MAX);
                        (lo, w.iter().filter(|&&k| k == lo).count() as u32)
                    }
                };
                self.ties = 0;
                if second != u64::MAX {
                    (self.second, self.ties) = (second, eq);
                }
                return Some(Choice {
                    core,
                    clock: m,
                    second,
                });
            }
        }
        let ch = match n {
            9 => self.window::<9>(rr),
            8 => self.window::<8>(rr),
            _ => pick_keys(&self.keys[..n], rr),
        };
        self.ties = 0;
        if let Some(c) = ch {
            if c.second != u64::MAX {
                // Cores other than the chosen one at `second` (the chosen one is among the keys
                // equal to it when its own key ties).
                let eq = match n {
                    9 => self.count::<9>(c.second),
                    8 => self.count::<8>(c.second),
                    _ => self.keys[..n].iter().filter(|&&k| k == c.second).count() as u32,
                };
                self.ties = eq - (c.clock == c.second) as u32;
                self.second = c.second;
            }
        }
        ch
    }

    /// The lowest of the `N` keys from `at`, and how many have it (unrolled).
    #[inline(always)]
    fn lowest<const N: usize>(&self, at: usize) -> (u64, u32) {
        let w: &[u64; N] = self.keys[at..at + N].try_into().expect("N keys");
        let lo = w.iter().copied().fold(u64::MAX, u64::min);
        (lo, w.iter().map(|&k| (k == lo) as u32).sum())
    }

    /// How many of the `N` keys equal `v` (unrolled).
    #[inline(always)]
    fn count<const N: usize>(&self, v: u64) -> u32 {
        let w: &[u64; N] = self.keys[..N].try_into().expect("N keys");
        w.iter().map(|&k| (k == v) as u32).sum()
    }

    #[inline(always)]
    fn window<const N: usize>(&self, rr: usize) -> Option<Choice> {
        let w: &[u64; N] = self.keys[rr..rr + N].try_into().expect("N keys");
        let (mut lo, mut hi, mut at) = (u64::MAX, u64::MAX, usize::MAX);
        for (i, &t) in w.iter().enumerate() {
            let less = t < lo;
            hi = if less { lo } else { hi.min(t) };
            at = if less { i } else { at };
            lo = if less { t } else { lo };
        }
        (at != usize::MAX).then_some(Choice {
            core: if rr + at >= N { rr + at - N } else { rr + at },
            clock: lo,
            second: hi,
        })
    }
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
        let mut rng = crate::test_rng::XorShift::new(0x2545_f491_4f6c_dd1du64);
        let mut next = || rng.next();
        for _ in 0..20_000 {
            let n = 1 + (next() % 9) as usize;
            // Few distinct clocks, so ties are common.
            let clock: Vec<u64> = (0..n).map(|_| 1000 + next() % 4).collect();
            let asleep: Vec<bool> = (0..n).map(|_| next() % 4 == 0).collect();
            let rr = (next() % n as u64) as usize;
            assert_eq!(
                pick(&clock, &vec![0; n], &asleep, rr),
                reference(&clock, &asleep, rr),
                "{clock:?} {asleep:?} {rr}"
            );
        }
    }

    #[test]
    fn the_doubled_keys_agree_with_pick() {
        let mut rng = crate::test_rng::XorShift::new(0x9e37_79b9_7f4a_7c15u64);
        let mut next = || rng.next();
        for _ in 0..5_000 {
            let n = 1 + (next() % 9) as usize;
            let mut clock: Vec<u64> = (0..n).map(|_| 1000 + next() % 4).collect();
            let asleep: Vec<bool> = (0..n).map(|_| next() % 4 == 0).collect();
            let mut d = Doubled::new(&clock, &vec![0; n], &asleep);
            let mut rr = (next() % n as u64) as usize;
            for _ in 0..20 {
                let expect = pick(&clock, &vec![0; n], &asleep, rr);
                assert_eq!(d.pick(rr), expect, "{clock:?} {asleep:?} {rr}");
                let Some(ch) = expect else { break };
                clock[ch.core] += next() % 4;
                d.set(ch.core, clock[ch.core]);
                rr = (ch.core + 1) % n;
            }
        }
    }

    #[test]
    fn ties_rotate_and_all_asleep_is_none() {
        let clock = [5, 5, 5];
        assert_eq!(pick(&clock, &[0; 3], &[false; 3], 0).unwrap().core, 0);
        assert_eq!(pick(&clock, &[0; 3], &[false; 3], 1).unwrap().core, 1);
        assert_eq!(pick(&clock, &[0; 3], &[false; 3], 2).unwrap().core, 2);
        assert_eq!(
            pick(&clock, &[0; 3], &[true, false, false], 0)
                .unwrap()
                .core,
            1
        );
        assert_eq!(pick(&clock, &[0; 3], &[true; 3], 1), None);
        let one = pick(&[7], &[0], &[false], 0).unwrap();
        assert_eq!((one.core, one.second), (0, u64::MAX));
    }
}
