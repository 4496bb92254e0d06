//! Flame graphs as SVG, drawn by the `inferno` crate (the Rust port of Brendan Gregg's
//! `flamegraph.pl` and `difffolded.pl`): one from collapsed stacks, and a differential one
//! from two (the widths are the second run's cycles, red frames grew, blue ones shrank). Colours
//! are chosen from the frame names, so the same stacks draw the same bytes.

use std::collections::BTreeMap;

/// inferno's options for a graph titled `title` whose counts are cycles.
fn options(title: &str) -> inferno::flamegraph::Options<'static> {
    let mut o = inferno::flamegraph::Options::default();
    o.title = title.to_string();
    o.count_name = "cycles".to_string();
    o.deterministic = true;
    o
}

/// The SVG flame graph of `stacks` (stack -> cycles).
pub fn svg(stacks: &BTreeMap<String, u64>, title: &str) -> std::io::Result<Vec<u8>> {
    let text = super::folded::lines(stacks);
    let mut out = Vec::new();
    let mut o = options(title);
    if stacks.is_empty() {
        // inferno refuses an empty profile; an empty run still gets a (blank) graph.
        o.subtitle = Some("no cycles were attributed".into());
        return inferno::flamegraph::from_lines(&mut o, ["[none] 1"], &mut out).map(|_| out);
    }
    inferno::flamegraph::from_lines(&mut o, text.lines(), &mut out)?;
    Ok(out)
}

/// The differential flame graph from `before` to `after` (stack -> cycles each).
pub fn differential_svg(
    before: &BTreeMap<String, u64>,
    after: &BTreeMap<String, u64>,
    title: &str,
) -> std::io::Result<Vec<u8>> {
    let (a, b) = (super::folded::lines(before), super::folded::lines(after));
    let mut folded = Vec::new();
    inferno::differential::from_readers(
        inferno::differential::Options::default(),
        a.as_bytes(),
        b.as_bytes(),
        &mut folded,
    )?;
    let text = String::from_utf8_lossy(&folded);
    let mut lines: Vec<&str> = text.lines().collect();
    lines.sort_unstable();
    let mut out = Vec::new();
    let mut o = options(title);
    o.subtitle = Some("widths: the second run's cycles; red grew, blue shrank".into());
    if lines.is_empty() {
        return inferno::flamegraph::from_lines(&mut o, ["[none] 1 1"], &mut out).map(|_| out);
    }
    inferno::flamegraph::from_lines(&mut o, lines, &mut out)?;
    Ok(out)
}
