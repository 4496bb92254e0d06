//! Emulator speed: emulated instructions per second on one host thread, on a compute-heavy
//! program (benches/programs/mips.s: integer, multiply, loads/stores, float, branches): the
//! functional model on one core, and the full timing model on one core and on the 9 cores of the
//! cluster (every core runs the loop; the run ends when the first core finishes).
//! Criterion reports the throughput in "elements" = emulated instructions. The integer-only variant
//! of the program (`INT_ONLY`: the loop's float instructions replaced by integer ones) runs first.
//! tools/compare_qemu.sh times the same program against QEMU.
//!
//! Run: `cargo bench --bench emulator_mips`

#[path = "../tests/common/mod.rs"]
mod common;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use emulator::{Config, Machine, Program};

fn bench(c: &mut Criterion, name: &str, defines: &str, mode: &str, cores: u32) {
    let src = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/programs/mips.s"),
    )
    .unwrap();
    let elf = common::assemble(name, &format!("{defines}{src}"), common::ALL_ATTRS);
    let program = Program::parse(&std::fs::read(elf).unwrap()).unwrap();
    let config = Config {
        cores,
        timing: mode == "timing",
        ..Config::default()
    };
    let mut m = Machine::new(&program, &config).unwrap();
    let outcome = m.run(None);
    assert!(outcome.exit.success(), "{}", outcome.exit);
    let instructions = outcome.instructions();

    let mut g = c.benchmark_group("emulator");
    g.sample_size(10);
    g.throughput(Throughput::Elements(instructions));
    g.bench_function(format!("{mode}_{cores}core_{name}_program"), |b| {
        b.iter(|| {
            let mut m = Machine::new(&program, &config).unwrap();
            let o = m.run(None);
            assert_eq!(o.instructions(), instructions);
        })
    });
    g.finish();
}

fn mips(c: &mut Criterion) {
    bench(c, "mips_int", ".set INT_ONLY, 1\n", "functional", 1);
    bench(c, "mips", "", "functional", 1);
    bench(c, "mips", "", "timing", 1);
    bench(c, "mips", "", "timing", 9);
}

criterion_group!(benches, mips);
criterion_main!(benches);
