//! Loading ELF32 RISC-V executables (with goblin): the PT_LOAD segments are copied to their
//! `p_vaddr` and zero-filled from `p_filesz` to `p_memsz`; the entry point and the symbol table are
//! kept (the HTIF `tohost` symbol, and symbols for the host to find mailboxes).
//!
//! Every malformed input is a [`LoadError`] with one readable line, never a panic. Besides the
//! header checks (class, data encoding, machine, type) and segments that lie outside the file or
//! mapped RAM or overlap, an executable must have at least one PT_LOAD segment with `p_memsz > 0`
//! and an even entry point (2 mod 4 is legal: compressed instructions).

use crate::memory::Bus;
use goblin::elf::{header, program_header::PT_LOAD, Elf};
use std::collections::BTreeMap;

/// Why a file cannot be loaded.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum LoadError {
    #[error("not an ELF file (bad magic number)")]
    NotElf,
    #[error("truncated ELF file: {0}")]
    Truncated(String),
    #[error("wrong ELF class: {0}, expected ELF32")]
    WrongClass(&'static str),
    #[error("big-endian ELF, expected little-endian RISC-V")]
    BigEndian,
    #[error("invalid ELF data encoding: EI_DATA = {0}, expected 1 (little-endian)")]
    InvalidDataEncoding(u8),
    #[error("wrong machine: e_machine = {0}, expected RISC-V (243)")]
    WrongMachine(u16),
    #[error("not an executable: e_type = {0}, expected ET_EXEC")]
    NotExecutable(u16),
    #[error("malformed ELF: {0}")]
    Malformed(String),
    #[error("segment at 0x{vaddr:08x} of {memsz} bytes lies outside mapped RAM")]
    OutsideMemory { vaddr: u32, memsz: u32 },
    #[error("segments overlap: 0x{a:08x} and 0x{b:08x}")]
    Overlap { a: u32, b: u32 },
    #[error("no loadable segment: the ELF has no PT_LOAD segment with p_memsz > 0")]
    NoSegment,
    #[error("entry point 0x{0:08x} is odd: instructions start at even addresses")]
    OddEntry(u32),
    #[error(
        "a test RAM of {0} bytes does not fit at 0x80000000: at most {max} bytes (2 GiB) fit below the end of the 32-bit address space",
        max = cost_models::memory_map::TEST_RAM_MAX
    )]
    TestRamTooLarge(u32),
}

/// One loadable segment.
#[derive(Clone, Debug)]
pub struct Segment {
    pub vaddr: u32,
    pub memsz: u32,
    pub data: Vec<u8>,
}

/// A parsed executable.
#[derive(Clone, Debug)]
pub struct Program {
    pub entry: u32,
    pub segments: Vec<Segment>,
    /// Symbol name to address.
    pub symbols: BTreeMap<String, u32>,
}

impl Program {
    /// Parse an ELF32 little-endian RISC-V executable.
    pub fn parse(bytes: &[u8]) -> Result<Program, LoadError> {
        if bytes.len() < 4 || &bytes[..4] != b"\x7fELF" {
            return Err(LoadError::NotElf);
        }
        if bytes.len() < 52 {
            return Err(LoadError::Truncated(format!(
                "{} bytes, shorter than the 52-byte ELF32 header",
                bytes.len()
            )));
        }
        match bytes[header::EI_CLASS] {
            header::ELFCLASS32 => {}
            header::ELFCLASS64 => return Err(LoadError::WrongClass("ELF64")),
            _ => return Err(LoadError::WrongClass("invalid class byte")),
        }
        match bytes[header::EI_DATA] {
            header::ELFDATA2LSB => {}
            header::ELFDATA2MSB => return Err(LoadError::BigEndian),
            d => return Err(LoadError::InvalidDataEncoding(d)),
        }
        let machine = u16::from_le_bytes([bytes[18], bytes[19]]);
        if machine != header::EM_RISCV {
            return Err(LoadError::WrongMachine(machine));
        }
        let etype = u16::from_le_bytes([bytes[16], bytes[17]]);
        if etype != header::ET_EXEC {
            return Err(LoadError::NotExecutable(etype));
        }
        // Check the program header table lies inside the file before goblin reads it.
        let phoff = u32::from_le_bytes(bytes[28..32].try_into().unwrap()) as u64;
        let phentsize = u16::from_le_bytes([bytes[42], bytes[43]]) as u64;
        let phnum = u16::from_le_bytes([bytes[44], bytes[45]]) as u64;
        if phoff + phentsize * phnum > bytes.len() as u64 {
            return Err(LoadError::Truncated(
                "program header table extends past the end of the file".into(),
            ));
        }
        let elf = Elf::parse(bytes).map_err(|e| match e {
            goblin::error::Error::Scroll(_) | goblin::error::Error::BufferTooShort(..) => {
                LoadError::Truncated(e.to_string())
            }
            e => LoadError::Malformed(e.to_string()),
        })?;
        let mut segments = Vec::new();
        for ph in elf.program_headers.iter().filter(|p| p.p_type == PT_LOAD) {
            if ph.p_memsz == 0 {
                continue;
            }
            if ph.p_filesz > ph.p_memsz {
                return Err(LoadError::Malformed(format!(
                    "segment at 0x{:08x} has p_filesz {} > p_memsz {}",
                    ph.p_vaddr, ph.p_filesz, ph.p_memsz
                )));
            }
            let end = ph
                .p_offset
                .checked_add(ph.p_filesz)
                .filter(|&e| e <= bytes.len() as u64);
            let Some(end) = end else {
                return Err(LoadError::Truncated(format!(
                    "segment at 0x{:08x} needs bytes {}..{} of a {}-byte file",
                    ph.p_vaddr,
                    ph.p_offset,
                    ph.p_offset.saturating_add(ph.p_filesz),
                    bytes.len()
                )));
            };
            if ph.p_vaddr + ph.p_memsz > 1 << 32 {
                return Err(LoadError::OutsideMemory {
                    vaddr: ph.p_vaddr as u32,
                    memsz: ph.p_memsz as u32,
                });
            }
            segments.push(Segment {
                vaddr: ph.p_vaddr as u32,
                memsz: ph.p_memsz as u32,
                data: bytes[ph.p_offset as usize..end as usize].to_vec(),
            });
        }
        if segments.is_empty() {
            return Err(LoadError::NoSegment);
        }
        // 32-bit instructions may start at 2 mod 4 (compressed code), never at an odd address.
        if elf.entry & 1 != 0 {
            return Err(LoadError::OddEntry(elf.entry as u32));
        }
        segments.sort_by_key(|s| s.vaddr);
        for w in segments.windows(2) {
            if w[0].vaddr as u64 + w[0].memsz as u64 > w[1].vaddr as u64 {
                return Err(LoadError::Overlap {
                    a: w[0].vaddr,
                    b: w[1].vaddr,
                });
            }
        }
        let mut symbols = BTreeMap::new();
        for sym in elf.syms.iter() {
            if let Some(name) = elf.strtab.get_at(sym.st_name) {
                if !name.is_empty() && sym.st_shndx != 0 {
                    symbols.insert(name.to_string(), sym.st_value as u32);
                }
            }
        }
        Ok(Program {
            entry: elf.entry as u32,
            segments,
            symbols,
        })
    }

    /// Copy the segments into the bus's RAM; every segment must fit in one RAM region.
    pub fn load_into(&self, bus: &mut Bus) -> Result<(), LoadError> {
        for s in &self.segments {
            if !bus.is_ram(s.vaddr, s.memsz) {
                return Err(LoadError::OutsideMemory {
                    vaddr: s.vaddr,
                    memsz: s.memsz,
                });
            }
        }
        for s in &self.segments {
            let mut image = s.data.clone();
            image.resize(s.memsz as usize, 0);
            bus.write_bytes(s.vaddr, &image)
                .map_err(|_| LoadError::OutsideMemory {
                    vaddr: s.vaddr,
                    memsz: s.memsz,
                })?;
        }
        bus.tohost = self.symbols.get("tohost").copied();
        Ok(())
    }

    /// Address of a symbol.
    pub fn symbol(&self, name: &str) -> Option<u32> {
        self.symbols.get(name).copied()
    }
}
