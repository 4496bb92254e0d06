//! The program's functions, from its ELF symbol table: each function symbol (`STT_FUNC`, and
//! the untyped labels of executable sections that hand-written assembly leaves, such as
//! `_start`) with its address range, sorted by address, and the lookup from a pc to the
//! function it lies in. Rust names are demangled (legacy `_ZN...E` and v0 `_R...` manglings,
//! printed without the hash suffix); C names stay as they are.

use goblin::elf::{section_header::SHF_EXECINSTR, sym, Elf};

/// One function: its start, end (exclusive) and printed name.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Function {
    pub start: u32,
    pub end: u32,
    pub name: String,
}

/// The functions of a program, sorted by start, not overlapping.
#[derive(Clone, Debug, Default)]
pub struct Symbols {
    functions: Vec<Function>,
}

/// The most symbols read from one ELF (more are ignored: a bound on what bad input costs).
pub const MAX_SYMBOLS: usize = 1 << 20;

/// A symbol name as a flame graph frame: demangled (Rust), without characters the collapsed
/// stack format reserves (`;` separates frames, a line ends a stack).
pub fn frame_name(raw: &str) -> String {
    let name = match rustc_demangle::try_demangle(raw) {
        Ok(d) => format!("{d:#}"),
        Err(_) => raw.to_string(),
    };
    name.replace(';', ",").replace(['\n', '\r'], " ")
}

impl Symbols {
    /// The functions of the ELF image `elf` (an image without symbols has none: every pc is
    /// then `[unknown]`).
    pub fn parse(elf: &[u8]) -> Result<Symbols, String> {
        let e = Elf::parse(elf).map_err(|e| format!("cannot read the ELF symbols: {e}"))?;
        let exec = |shndx: usize| {
            e.section_headers
                .get(shndx)
                .is_some_and(|s| s.sh_flags & u64::from(SHF_EXECINSTR) != 0)
        };
        // (start, size, rank, name): rank orders aliases at one address (a typed global first).
        let mut raw: Vec<(u32, u32, u8, String)> = Vec::new();
        for s in e.syms.iter().take(MAX_SYMBOLS) {
            let typed = s.st_type() == sym::STT_FUNC;
            let label = s.st_type() == sym::STT_NOTYPE && exec(s.st_shndx);
            if !(typed || label) || s.st_shndx == 0 {
                continue;
            }
            let Some(name) = e.strtab.get_at(s.st_name) else {
                continue;
            };
            // Mapping symbols ($x, $d) and assembler temporaries are not functions.
            if name.is_empty() || name.starts_with('$') || name.starts_with(".L") {
                continue;
            }
            let Ok(start) = u32::try_from(s.st_value & !1) else {
                continue;
            };
            let size = u32::try_from(s.st_size).unwrap_or(u32::MAX);
            let rank = u8::from(!typed) * 2 + u8::from(s.st_bind() != sym::STB_GLOBAL);
            raw.push((start, size, rank, frame_name(name)));
        }
        raw.sort();
        raw.dedup_by_key(|r| r.0);
        let mut functions = Vec::with_capacity(raw.len());
        for (k, (start, size, _, name)) in raw.iter().enumerate() {
            let next = raw.get(k + 1).map_or(u32::MAX, |r| r.0);
            // A sized symbol ends at its size (but not past the next one); a label at the next.
            let end = if *size > 0 {
                start.saturating_add(*size).min(next)
            } else {
                next
            };
            functions.push(Function {
                start: *start,
                end,
                name: name.clone(),
            });
        }
        Ok(Symbols { functions })
    }

    /// The functions, sorted by start.
    pub fn functions(&self) -> &[Function] {
        &self.functions
    }

    /// The index of the function `pc` lies in.
    pub fn find(&self, pc: u32) -> Option<usize> {
        let k = self.functions.partition_point(|f| f.start <= pc);
        let f = self.functions.get(k.checked_sub(1)?)?;
        (pc < f.end).then_some(k - 1)
    }

    /// The index of the function that starts at `pc`.
    pub fn starting_at(&self, pc: u32) -> Option<usize> {
        self.functions.binary_search_by_key(&pc, |f| f.start).ok()
    }

    /// The name of function `k`.
    pub fn name(&self, k: usize) -> &str {
        &self.functions[k].name
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rust_names_are_demangled_without_their_hash() {
        assert_eq!(
            frame_name("_ZN7kernels11observation6update17h0123456789abcdefE"),
            "kernels::observation::update"
        );
        // v0 mangling of `kernels::observation::update` (crate disambiguator 0).
        assert_eq!(
            frame_name("_RNvNtCs1234_7kernels11observation6update"),
            "kernels::observation::update"
        );
        assert_eq!(frame_name("memcpy"), "memcpy");
        assert_eq!(frame_name("a;b"), "a,b");
    }
}
