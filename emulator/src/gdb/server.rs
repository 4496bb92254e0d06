//! The GDB Remote Serial Protocol server as an [`Observer`] of the run: every core is a thread
//! (thread id = core + 1), the packets of the GDB manual's "Remote Protocol" appendix that an
//! all-stop bare-metal target needs, and the session's life: the first instruction stops for
//! gdb, a stop blocks the run loop while gdb is served, `D` lets the run finish without gdb, `k`
//! ends it ([`Flow::Stop`]), and the run's end goes to gdb as `W` with the exit status.
//!
//! A socket error ends the run (as `k` does) and is kept for the caller ([`Server::error`]).

use super::control::{Control, Mode, Stop, WatchKind};
use super::packet::{Incoming, Link, Packets, MAX_PACKET, PACKET_SIZE};
use super::target;
use crate::isa::profile::Isa;
use crate::observe::{Flow, Observer, Retired, View};
use crate::outcome::{Exit, Outcome};
use std::io;

/// How often (in instructions) a running session looks for gdb's interrupt byte.
const POLL_EVERY: u32 = 4096;

/// What a packet asks of the run.
enum Action {
    Reply(Vec<u8>),
    Resume(Mode),
    Detach,
    /// End the run (`reply`: answer `OK` first, as `vKill` wants; `k` has no reply).
    Kill {
        reply: bool,
    },
}

fn reply(s: impl Into<String>) -> Action {
    Action::Reply(s.into().into_bytes())
}

/// The server of one gdb connection over `L`.
pub struct Server<L: Link> {
    conn: Option<Packets<L>>,
    ctl: Control,
    started: bool,
    last: Stop,
    /// The thread `g`/`p`/`m` act on (a core).
    g_core: usize,
    /// The thread `s`/`c` act on (`None`: the one that stopped).
    c_core: Option<usize>,
    /// The exit status `W` reports for a run's end.
    status: fn(&Exit) -> i32,
    /// Set when the run must end (kill, socket error).
    end_run: bool,
    error: Option<String>,
    polls: u32,
}

impl<L: Link> Server<L> {
    /// A server on a connection gdb opened; `status` maps the run's end to its exit status.
    pub fn new(link: L, status: fn(&Exit) -> i32) -> Server<L> {
        Server {
            conn: Some(Packets::new(link)),
            ctl: Control::default(),
            started: false,
            last: Stop::Initial { core: 0 },
            g_core: 0,
            c_core: None,
            status,
            end_run: false,
            error: None,
            polls: 0,
        }
    }

    /// The socket error that ended the session, if one did.
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }

    /// The connection (tests look at what was sent).
    pub fn packets(&self) -> Option<&Packets<L>> {
        self.conn.as_ref()
    }

    fn fail(&mut self, e: io::Error) -> Flow {
        self.error = Some(format!("the connection to gdb failed: {e}"));
        self.conn = None;
        self.end_run = true;
        Flow::Stop
    }

    /// The machine stopped: tell gdb (unless it is the initial stop, which gdb asks for with
    /// `?`) and serve it until it resumes the run.
    fn stop(&mut self, view: &mut View<'_>, s: Stop) -> Flow {
        self.last = s;
        self.g_core = s.core();
        self.c_core = None;
        if !matches!(s, Stop::Initial { .. }) {
            let pc = view.harts[s.core()].pc;
            if let Err(e) = self.send(s.reply(pc).as_bytes()) {
                return self.fail(e);
            }
        }
        match self.serve(view) {
            Ok(f) => f,
            Err(e) => self.fail(e),
        }
    }

    fn send(&mut self, data: &[u8]) -> io::Result<()> {
        match self.conn.as_mut() {
            Some(c) => c.send(data),
            None => Ok(()),
        }
    }

    fn serve(&mut self, view: &mut View<'_>) -> io::Result<Flow> {
        loop {
            let Some(conn) = self.conn.as_mut() else {
                return Ok(Flow::Go);
            };
            let p = match conn.read()? {
                Incoming::Interrupt => continue, // already stopped
                Incoming::TooLong => {
                    conn.send(b"E01")?;
                    continue;
                }
                Incoming::Packet(p) => p,
            };
            if p == b"QStartNoAckMode" {
                conn.send(b"OK")?;
                conn.ack = false;
                continue;
            }
            match self.handle(view, &p) {
                Action::Reply(r) => self.send(&r)?,
                Action::Resume(mode) => {
                    self.ctl.mode = mode;
                    return Ok(Flow::Go);
                }
                Action::Detach => {
                    self.send(b"OK")?;
                    self.conn = None;
                    return Ok(Flow::Go);
                }
                Action::Kill { reply } => {
                    if reply {
                        self.send(b"OK")?;
                    }
                    self.conn = None;
                    self.end_run = true;
                    return Ok(Flow::Stop);
                }
            }
        }
    }

    /// The thread a packet names (hex; `-1` all, `0` any): `Ok(None)` for all/any, `Err` for one
    /// that does not exist.
    fn thread(view: &View<'_>, s: &str) -> Result<Option<usize>, ()> {
        if s == "-1" || s == "0" {
            return Ok(None);
        }
        match usize::from_str_radix(s, 16) {
            Ok(t) if (1..=view.harts.len()).contains(&t) => Ok(Some(t - 1)),
            _ => Err(()),
        }
    }

    fn step_core(&self) -> usize {
        self.c_core.unwrap_or(self.last.core())
    }

    fn handle(&mut self, view: &mut View<'_>, p: &[u8]) -> Action {
        let isa = view.isa;
        // Binary data only follows `X addr,len:`; everything else is text.
        let (head, bin) = match p.first() {
            Some(b'X') => match p.iter().position(|&b| b == b':') {
                Some(k) => (&p[..k], &p[k + 1..]),
                None => return reply("E01"),
            },
            _ => (p, &[][..]),
        };
        let Ok(s) = std::str::from_utf8(head) else {
            return reply("E01");
        };
        let core = self.g_core.min(view.harts.len() - 1);
        match s {
            "?" => {
                let pc = view.harts[self.last.core()].pc;
                reply(self.last.reply(pc))
            }
            "vMustReplyEmpty" => reply(""),
            "qAttached" => reply("1"),
            "qSymbol::" => reply("OK"),
            "qfThreadInfo" => {
                let ids: Vec<String> = (1..=view.harts.len()).map(|t| format!("{t:x}")).collect();
                reply(format!("m{}", ids.join(",")))
            }
            "qsThreadInfo" => reply("l"),
            "qC" => reply(format!("QC{:x}", self.last.core() + 1)),
            "vCont?" => reply("vCont;c;C;s;S"),
            "g" => {
                let h = &view.harts[core];
                let regs: String = (0..target::G_REGS)
                    .map(|n| target::hex_reg(target::read_reg(isa, h, n).unwrap_or(0)))
                    .collect();
                reply(regs)
            }
            "D" => Action::Detach,
            "k" => Action::Kill { reply: false },
            _ if s.starts_with("vKill;") => Action::Kill { reply: true },
            _ if s.starts_with("qSupported") => reply(format!(
                "PacketSize={PACKET_SIZE:x};qXfer:features:read+;swbreak+;hwbreak+;\
                 vContSupported+;QStartNoAckMode+"
            )),
            _ if s.starts_with("qXfer:features:read:") => {
                Self::xfer(isa, &s["qXfer:features:read:".len()..])
            }
            _ if s.starts_with("qThreadExtraInfo,") => {
                match Self::thread(view, &s["qThreadExtraInfo,".len()..]) {
                    Ok(Some(c)) => {
                        let state = if view.asleep[c] { "asleep" } else { "running" };
                        let info = format!("core {c}, cycle {}, {state}", view.clock[c]);
                        reply(info.bytes().map(|b| format!("{b:02x}")).collect::<String>())
                    }
                    _ => reply("E01"),
                }
            }
            _ if s.starts_with('H') && s.len() >= 2 => match Self::thread(view, &s[2..]) {
                Ok(t) => {
                    match &s[1..2] {
                        "g" => self.g_core = t.unwrap_or(self.last.core()),
                        _ => self.c_core = t,
                    }
                    reply("OK")
                }
                Err(()) => reply("E01"),
            },
            _ if s.starts_with('T') => match Self::thread(view, &s[1..]) {
                Ok(Some(_)) => reply("OK"),
                _ => reply("E01"),
            },
            _ if s.starts_with('G') => {
                let d = &s.as_bytes()[1..];
                if d.len() < 8 * target::G_REGS {
                    return reply("E01");
                }
                for n in 0..target::G_REGS {
                    if let Some(v) = target::parse_reg(&d[8 * n..8 * n + 8]) {
                        target::write_reg(isa, &mut view.harts[core], n, v);
                    }
                }
                reply("OK")
            }
            _ if s.starts_with('p') => match usize::from_str_radix(&s[1..], 16) {
                Ok(n) => match target::read_reg(isa, &view.harts[core], n) {
                    Some(v) => reply(target::hex_reg(v)),
                    None if target::described(isa, n) => reply("xxxxxxxx"),
                    None => reply("E01"),
                },
                Err(_) => reply("E01"),
            },
            _ if s.starts_with('P') => {
                let ok = s[1..].split_once('=').is_some_and(|(n, v)| {
                    match (
                        usize::from_str_radix(n, 16),
                        target::parse_reg(v.as_bytes()),
                    ) {
                        (Ok(n), Some(v)) => target::write_reg(isa, &mut view.harts[core], n, v),
                        _ => false,
                    }
                });
                reply(if ok { "OK" } else { "E01" })
            }
            _ if s.starts_with('m') => match parse_addr_len(&s[1..]) {
                Some((a, n)) => {
                    let n = n.min(PACKET_SIZE as u32 / 2 - 16);
                    match target::read_memory(view.bus, a, n) {
                        Some(b) => reply(b.iter().map(|b| format!("{b:02x}")).collect::<String>()),
                        None => reply("E14"),
                    }
                }
                None => reply("E01"),
            },
            _ if s.starts_with('M') => {
                let Some((al, data)) = s[1..].split_once(':') else {
                    return reply("E01");
                };
                match (parse_addr_len(al), unhex(data)) {
                    (Some((a, n)), Some(b)) if b.len() == n as usize => {
                        reply(if target::write_memory(view.bus, a, &b) {
                            "OK"
                        } else {
                            "E14"
                        })
                    }
                    _ => reply("E01"),
                }
            }
            _ if s.starts_with('X') => match parse_addr_len(&s[1..]) {
                Some((a, n)) if bin.len() == n as usize => {
                    reply(if target::write_memory(view.bus, a, bin) {
                        "OK"
                    } else {
                        "E14"
                    })
                }
                _ => reply("E01"),
            },
            _ if s.starts_with('Z') || s.starts_with('z') => self.point(s),
            _ if s.starts_with("vCont;") => self.vcont(view, &s["vCont;".len()..]),
            _ if s.starts_with('c') || s.starts_with('C') => Action::Resume(Mode::Continue),
            _ if s.starts_with('s') || s.starts_with('S') => {
                Action::Resume(Mode::Step(self.step_core()))
            }
            _ => reply(""),
        }
    }

    /// `qXfer:features:read:ANNEX:OFFSET,LENGTH`.
    fn xfer(isa: Isa, rest: &str) -> Action {
        let Some((annex, range)) = rest.split_once(':') else {
            return reply("E01");
        };
        if annex != "target.xml" {
            return reply("E00");
        }
        let Some((off, len)) = parse_addr_len(range) else {
            return reply("E01");
        };
        let xml = target::target_xml(isa).into_bytes();
        let off = (off as usize).min(xml.len());
        let len = (len as usize).min(PACKET_SIZE / 2);
        let end = (off + len).min(xml.len());
        let mut r = vec![if end == xml.len() { b'l' } else { b'm' }];
        r.extend_from_slice(&xml[off..end]);
        Action::Reply(r)
    }

    /// `Z`/`z` TYPE,ADDR,KIND: breakpoints (0 software, 1 hardware) and watchpoints (2 write,
    /// 3 read, 4 access).
    fn point(&mut self, s: &str) -> Action {
        let on = s.starts_with('Z');
        let mut f = s[1..].splitn(3, ',');
        let (Some(t), Some(a), Some(k)) = (f.next(), f.next(), f.next()) else {
            return reply("E01");
        };
        // KIND may be followed by conditions (`;X...`), which gdb sends only when told we
        // evaluate them: we do not, so it does not.
        let k = k.split(';').next().unwrap_or("");
        let (Ok(a), Ok(k)) = (u32::from_str_radix(a, 16), u32::from_str_radix(k, 16)) else {
            return reply("E01");
        };
        let ok = match t {
            "0" | "1" => self.ctl.breakpoint(t == "1", a, on),
            "2" | "3" | "4" => {
                let kind = match t {
                    "2" => WatchKind::Write,
                    "3" => WatchKind::Read,
                    _ => WatchKind::Access,
                };
                self.ctl.watchpoint(kind, a, k, on)
            }
            _ => return reply(""),
        };
        reply(if ok { "OK" } else { "E01" })
    }

    /// `vCont;ACTION[:TID];...`: a step action for a thread steps that core (the others run on
    /// as the schedule has them); otherwise every core continues.
    fn vcont(&self, view: &View<'_>, actions: &str) -> Action {
        for a in actions.split(';') {
            let (act, tid) = match a.split_once(':') {
                Some((act, tid)) => (act, Some(tid)),
                None => (a, None),
            };
            if act.starts_with('s') || act.starts_with('S') {
                let core = match tid.map(|t| Self::thread(view, t)) {
                    Some(Ok(Some(c))) => c,
                    Some(Err(())) => return reply("E01"),
                    _ => self.step_core(),
                };
                return Action::Resume(Mode::Step(core));
            }
            if !(act.starts_with('c') || act.starts_with('C')) {
                return reply("E01");
            }
        }
        Action::Resume(Mode::Continue)
    }
}

/// `ADDR,LEN` in hex.
fn parse_addr_len(s: &str) -> Option<(u32, u32)> {
    let (a, n) = s.split_once(',')?;
    Some((
        u32::from_str_radix(a, 16).ok()?,
        u32::from_str_radix(n, 16).ok()?,
    ))
}

/// Hex text to bytes (bounded by the packet cap).
fn unhex(s: &str) -> Option<Vec<u8>> {
    if !s.len().is_multiple_of(2) || s.len() > 2 * MAX_PACKET {
        return None;
    }
    (0..s.len() / 2)
        .map(|k| u8::from_str_radix(s.get(2 * k..2 * k + 2)?, 16).ok())
        .collect()
}

impl<L: Link> Observer for Server<L> {
    fn before(&mut self, view: &mut View<'_>, core: usize) -> Flow {
        if self.end_run {
            return Flow::Stop;
        }
        if self.conn.is_none() {
            return Flow::Go;
        }
        if !self.started {
            self.started = true;
            return self.stop(view, Stop::Initial { core });
        }
        self.polls = self.polls.wrapping_add(1);
        if self.polls.is_multiple_of(POLL_EVERY) {
            let interrupted = match self.conn.as_mut().map(|c| c.poll_interrupt()) {
                Some(Ok(i)) => i,
                Some(Err(e)) => return self.fail(e),
                None => false,
            };
            if interrupted {
                // Take the interrupt byte off the stream.
                if let Some(Err(e)) = self.conn.as_mut().map(|c| c.read()) {
                    return self.fail(e);
                }
                return self.stop(view, Stop::Interrupt { core });
            }
        }
        match self.ctl.before(core, view.harts[core].pc) {
            Some(s) => self.stop(view, s),
            None => Flow::Go,
        }
    }

    fn retired(&mut self, view: &mut View<'_>, r: &Retired<'_>) {
        if self.conn.is_none() {
            return;
        }
        if let Some(s) = self.ctl.retired(r.core, r.class(), r.access) {
            if self.stop(view, s) == Flow::Stop {
                self.end_run = true;
            }
        }
    }

    fn finish(&mut self, _view: &mut View<'_>, outcome: &Outcome) {
        if self.conn.is_some() {
            let status = (self.status)(&outcome.exit).clamp(0, 255);
            if let Err(e) = self.send(format!("W{status:02x}").as_bytes()) {
                self.fail(e);
            }
            self.conn = None;
        }
    }
}
