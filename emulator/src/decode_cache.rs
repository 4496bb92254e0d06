//! The predecoded-instruction cache: each instruction is decoded the first time its address is
//! executed and kept, per 4 KiB page, as an [`Inst`] ready to execute. A store over a cached
//! instruction drops it (the bus reports stores into code pages), so self-modifying code stays
//! correct.

use crate::isa::{self, cause, Exception, Inst};
use crate::memory::Bus;

const PAGE_SHIFT: u32 = 12;
const SLOTS: usize = 1 << (PAGE_SHIFT - 1);

type Page = Box<[Inst; SLOTS]>;

/// Decoded instructions by address (one slot per halfword).
pub struct DecodeCache {
    pages: Vec<Option<Page>>,
}

impl Default for DecodeCache {
    fn default() -> Self {
        Self::new()
    }
}

impl DecodeCache {
    pub fn new() -> DecodeCache {
        DecodeCache {
            pages: (0..1usize << (32 - PAGE_SHIFT)).map(|_| None).collect(),
        }
    }

    /// The decoded instruction at `pc`: a fetch access fault if `pc` is not in RAM, an illegal
    /// instruction (with the word in `mtval`) if it does not decode.
    #[inline(always)]
    pub fn get(&mut self, pc: u32, bus: &mut Bus) -> Result<&Inst, Exception> {
        let page = (pc >> PAGE_SHIFT) as usize;
        let slot = ((pc >> 1) as usize) & (SLOTS - 1);
        let cached = matches!(&self.pages[page], Some(p) if p[slot].len != 0);
        if !cached {
            self.fill(pc, bus)?;
        }
        match &self.pages[page] {
            Some(p) => Ok(&p[slot]),
            None => unreachable!("fill created the page"),
        }
    }

    #[cold]
    fn fill(&mut self, pc: u32, bus: &mut Bus) -> Result<(), Exception> {
        let word = bus.fetch(pc).map_err(|f| Exception {
            cause: cause::FETCH_ACCESS,
            tval: f.addr,
        })?;
        let inst = isa::decode(word).ok_or(Exception {
            cause: cause::ILLEGAL_INSTRUCTION,
            tval: word,
        })?;
        bus.mark_code(pc);
        bus.mark_code(pc.wrapping_add(inst.len as u32 - 1));
        let page = self.pages[(pc >> PAGE_SHIFT) as usize]
            .get_or_insert_with(|| Box::new([Inst::EMPTY; SLOTS]));
        page[((pc >> 1) as usize) & (SLOTS - 1)] = inst;
        Ok(())
    }

    /// Drop the cached instructions that a 1- to 4-byte store at `addr` overwrote: those starting
    /// at `addr - 2` (a 32-bit instruction reaching into the store) up to `addr + 3`.
    pub fn invalidate(&mut self, addr: u32) {
        let start = (addr & !1).wrapping_sub(2);
        for a in (0..4).map(|k| start.wrapping_add(2 * k)) {
            if let Some(p) = &mut self.pages[(a >> PAGE_SHIFT) as usize] {
                p[((a >> 1) as usize) & (SLOTS - 1)] = Inst::EMPTY;
            }
        }
    }
}
