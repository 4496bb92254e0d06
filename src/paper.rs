//! Published figures of the reference paper (Müller, Zimmerman et al., "Fully On-board Low-Power
//! Localization with Multizone Time-of-Flight Sensors on Nano-UAVs", `docs/reference`), for
//! comparison only: nothing in the emulator is tuned to them.

/// The four MCL steps of Table I, in the table's order.
pub const STEPS: [&str; 4] = ["observation", "motion", "resampling", "pose"];

/// Particle counts of Table I.
pub const PARTICLES: [u32; 5] = [64, 256, 1024, 4096, 16384];

/// Table I: execution time per particle in ns at 400 MHz, `[step][particle column]` as
/// (1 core, 8 cores). Columns 4,096 and 16,384 had the particles in L2.
pub const TABLE_I: [[(f64, f64); 5]; 4] = [
    [
        (8531.0, 1412.0),
        (8484.0, 1313.0),
        (8518.0, 1283.0),
        (8649.0, 1294.0),
        (8704.0, 1295.0),
    ],
    [
        (2828.0, 500.0),
        (2715.0, 391.0),
        (2689.0, 357.0),
        (3002.0, 390.0),
        (2985.0, 386.0),
    ],
    [
        (313.0, 250.0),
        (191.0, 121.0),
        (161.0, 84.0),
        (558.0, 108.0),
        (556.0, 104.0),
    ],
    [
        (750.0, 234.0),
        (633.0, 117.0),
        (604.0, 86.0),
        (777.0, 101.0),
        (775.0, 99.0),
    ],
];

/// Table I value for `step` (index into [`STEPS`]), `particles` and 1 or 8 cores.
pub fn table_i(step: usize, particles: u32, cores: u32) -> Option<f64> {
    let col = PARTICLES.iter().position(|&p| p == particles)?;
    let (one, eight) = *TABLE_I.get(step)?.get(col)?;
    match cores {
        1 => Some(one),
        8 => Some(eight),
        _ => None,
    }
}

/// The paper's total per particle: the sum of the four steps (its text adds about 40 µs per
/// update for preprocessing and transfers, which is not per particle and not included here).
pub fn table_i_total(particles: u32, cores: u32) -> Option<f64> {
    (0..4).map(|s| table_i(s, particles, cores)).sum()
}

/// Table II: average power at 400 MHz and execution time for 1,024 and 16,384 particles.
pub const TABLE_II: [(&str, f64, f64); 4] = [
    ("GAP9@400MHz/1,024 particles", 61.0, 1.901),
    ("GAP9@12MHz/1,024 particles", 13.0, 59.898),
    ("GAP9@400MHz/16,384 particles (L2)", 61.0, 30.880),
    ("GAP9@200MHz/16,384 particles (L2)", 38.0, 61.524),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lookups() {
        assert_eq!(table_i(0, 64, 1), Some(8531.0));
        assert_eq!(table_i(3, 16384, 8), Some(99.0));
        assert_eq!(table_i(0, 100, 1), None);
        assert_eq!(table_i(0, 64, 2), None);
        assert_eq!(table_i_total(1024, 8), Some(1283.0 + 357.0 + 84.0 + 86.0));
    }
}
