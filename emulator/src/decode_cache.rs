//! The predecoded-instruction cache: each instruction is decoded the first time its address is
//! executed and kept, per 4 KiB page, as an [`Inst`] ready to execute. A store into a page that holds
//! cached code drops the page (the bus reports it), so self-modifying code stays correct.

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
    pub fn get(&mut self, pc: u32, bus: &mut Bus) -> Result<Inst, Exception> {
        if let Some(p) = &self.pages[(pc >> PAGE_SHIFT) as usize] {
            let inst = p[((pc >> 1) as usize) & (SLOTS - 1)];
            if inst.len != 0 {
                return Ok(inst);
            }
        }
        self.fill(pc, bus)
    }

    #[cold]
    fn fill(&mut self, pc: u32, bus: &mut Bus) -> Result<Inst, Exception> {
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
        Ok(inst)
    }

    /// Drop the cached page at `base` (and the one before it, whose last instruction may straddle
    /// into this page).
    pub fn invalidate(&mut self, base: u32) {
        let p = (base >> PAGE_SHIFT) as usize;
        self.pages[p] = None;
        if p > 0 {
            self.pages[p - 1] = None;
        }
    }
}
