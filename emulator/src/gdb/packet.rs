//! The framing of the GDB Remote Serial Protocol (GDB manual, appendix "Remote Protocol",
//! sections "Overview" and "Packet Acknowledgment"): a packet is `$` data `#` and two hex digits
//! of the data's checksum (the sum of its bytes modulo 256); the receiver answers `+` (good) or
//! `-` (resend) until both sides agree on no-ack mode (`QStartNoAckMode`). Inside the data `}`
//! escapes the next byte (XOR 0x20), which is how `$`, `#`, `}` and `*` travel in binary data; a
//! byte 0x03 outside a packet is an interrupt request (gdb's Ctrl-C).
//!
//! Reads are bounded: a packet longer than [`MAX_PACKET`] bytes is consumed and refused
//! ([`Incoming::TooLong`]), never stored whole.

use std::io::{self, Read, Write};

/// The longest packet data accepted from gdb, bytes (64 KiB).
pub const MAX_PACKET: usize = 64 * 1024;

/// The packet size the server advertises in `qSupported` (`PacketSize`, bytes): replies are at
/// most this long, and so are the packets gdb sends.
pub const PACKET_SIZE: usize = 16 * 1024;

/// Times a packet is resent after `-` before the session gives up.
const RESENDS: u32 = 8;

/// A byte stream to gdb that can also be polled for an interrupt without blocking.
pub trait Link: Read + Write {
    /// A byte if one is waiting, without blocking (`None`: nothing yet).
    fn poll_byte(&mut self) -> io::Result<Option<u8>>;
}

impl Link for std::net::TcpStream {
    fn poll_byte(&mut self) -> io::Result<Option<u8>> {
        self.set_nonblocking(true)?;
        let mut b = [0u8];
        let r = self.read(&mut b);
        self.set_nonblocking(false)?;
        match r {
            Ok(0) => Err(io::ErrorKind::UnexpectedEof.into()),
            Ok(_) => Ok(Some(b[0])),
            Err(e) if e.kind() == io::ErrorKind::WouldBlock => Ok(None),
            Err(e) => Err(e),
        }
    }
}

/// What came in from gdb.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Incoming {
    /// A packet's data, unescaped, its checksum good.
    Packet(Vec<u8>),
    /// The interrupt byte 0x03.
    Interrupt,
    /// A packet longer than [`MAX_PACKET`] (consumed, not kept).
    TooLong,
}

/// The checksum of packet data: the sum of its bytes modulo 256.
pub fn checksum(data: &[u8]) -> u8 {
    data.iter().fold(0u8, |s, &b| s.wrapping_add(b))
}

/// Escape data for a packet: `$`, `#`, `}` and `*` become `}` and the byte XOR 0x20.
pub fn escape(data: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(data.len() + 8);
    for &b in data {
        if matches!(b, b'$' | b'#' | b'}' | b'*') {
            out.push(b'}');
            out.push(b ^ 0x20);
        } else {
            out.push(b);
        }
    }
    out
}

/// A whole packet as it goes on the wire: `$` escaped data `#` checksum.
pub fn frame(data: &[u8]) -> Vec<u8> {
    let body = escape(data);
    let mut out = Vec::with_capacity(body.len() + 4);
    out.push(b'$');
    out.extend_from_slice(&body);
    out.push(b'#');
    out.extend_from_slice(format!("{:02x}", checksum(&body)).as_bytes());
    out
}

fn hex_digit(b: u8) -> Option<u8> {
    (b as char).to_digit(16).map(|d| d as u8)
}

/// One connection to gdb: reads packets, sends them, and keeps the acknowledgment mode.
pub struct Packets<L: Link> {
    link: L,
    buf: [u8; 4096],
    pos: usize,
    len: usize,
    /// Acknowledgments are on (until `QStartNoAckMode` is accepted).
    pub ack: bool,
}

impl<L: Link> Packets<L> {
    pub fn new(link: L) -> Packets<L> {
        Packets {
            link,
            buf: [0; 4096],
            pos: 0,
            len: 0,
            ack: true,
        }
    }

    /// The link (tests look at what was written).
    pub fn link(&self) -> &L {
        &self.link
    }

    fn byte(&mut self) -> io::Result<u8> {
        if self.pos == self.len {
            let n = loop {
                match self.link.read(&mut self.buf) {
                    Ok(n) => break n,
                    Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
                    Err(e) => return Err(e),
                }
            };
            if n == 0 {
                return Err(io::Error::new(
                    io::ErrorKind::UnexpectedEof,
                    "gdb closed the connection",
                ));
            }
            self.pos = 0;
            self.len = n;
        }
        self.pos += 1;
        Ok(self.buf[self.pos - 1])
    }

    /// An interrupt request waiting, without blocking (other bytes that arrived are kept).
    pub fn poll_interrupt(&mut self) -> io::Result<bool> {
        if self.pos < self.len {
            return Ok(self.buf[self.pos] == 0x03);
        }
        match self.link.poll_byte()? {
            Some(b) => {
                self.buf[0] = b;
                self.pos = 0;
                self.len = 1;
                Ok(b == 0x03)
            }
            None => Ok(false),
        }
    }

    /// The next packet or interrupt (acks `+`/`-` to our packets in between are skipped; a
    /// packet with a bad checksum is answered `-` in ack mode and skipped).
    pub fn read(&mut self) -> io::Result<Incoming> {
        loop {
            match self.byte()? {
                0x03 => return Ok(Incoming::Interrupt),
                b'$' => {}
                _ => continue,
            }
            let mut data = Vec::new();
            let mut too_long = false;
            let mut sum = 0u8;
            let mut escaped = false;
            loop {
                let b = self.byte()?;
                if b == b'#' {
                    break;
                }
                sum = sum.wrapping_add(b);
                let v = if escaped {
                    escaped = false;
                    b ^ 0x20
                } else if b == b'}' {
                    escaped = true;
                    continue;
                } else {
                    b
                };
                if data.len() < MAX_PACKET {
                    data.push(v);
                } else {
                    too_long = true;
                }
            }
            let (h, l) = (self.byte()?, self.byte()?);
            let good =
                matches!((hex_digit(h), hex_digit(l)), (Some(h), Some(l)) if h << 4 | l == sum);
            if self.ack {
                self.link.write_all(if good { b"+" } else { b"-" })?;
                self.link.flush()?;
            }
            if !good {
                if self.ack {
                    continue;
                }
                // No-ack mode: the transport is reliable, so a bad checksum is a broken peer.
                return Err(io::Error::new(
                    io::ErrorKind::InvalidData,
                    "a packet from gdb had a bad checksum",
                ));
            }
            return Ok(if too_long {
                Incoming::TooLong
            } else {
                Incoming::Packet(data)
            });
        }
    }

    /// Send a packet (in ack mode: until gdb acknowledges it).
    pub fn send(&mut self, data: &[u8]) -> io::Result<()> {
        let framed = frame(data);
        for _ in 0..=RESENDS {
            self.link.write_all(&framed)?;
            self.link.flush()?;
            if !self.ack {
                return Ok(());
            }
            loop {
                match self.byte()? {
                    b'+' => return Ok(()),
                    b'-' => break,
                    _ => {} // noise before the ack
                }
            }
        }
        Err(io::Error::new(
            io::ErrorKind::InvalidData,
            "gdb refused a packet repeatedly",
        ))
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use std::cell::RefCell;
    use std::collections::VecDeque;
    use std::rc::Rc;

    /// A link over buffers: `input` is what gdb sent, `output` what the server wrote (shared,
    /// so that it can be read after the server is gone).
    #[derive(Default)]
    pub struct Pipe {
        pub input: VecDeque<u8>,
        pub output: Rc<RefCell<Vec<u8>>>,
    }

    impl Pipe {
        pub fn with(input: &[u8]) -> Pipe {
            Pipe {
                input: input.iter().copied().collect(),
                output: Rc::default(),
            }
        }
    }

    impl Read for Pipe {
        fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
            let n = buf.len().min(self.input.len());
            for b in buf.iter_mut().take(n) {
                *b = self.input.pop_front().unwrap_or(0);
            }
            Ok(n)
        }
    }

    impl Write for Pipe {
        fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
            self.output.borrow_mut().extend_from_slice(buf);
            Ok(buf.len())
        }
        fn flush(&mut self) -> io::Result<()> {
            Ok(())
        }
    }

    impl Link for Pipe {
        fn poll_byte(&mut self) -> io::Result<Option<u8>> {
            Ok(self.input.pop_front())
        }
    }

    #[test]
    fn checksums_and_frames_as_the_manual_shows() {
        assert_eq!(checksum(b"g"), 0x67);
        assert_eq!(frame(b"OK"), b"$OK#9a".to_vec());
        let mut escaped = b"$a}\x03b#".to_vec();
        escaped.extend_from_slice(format!("{:02x}", checksum(b"a}\x03b")).as_bytes());
        assert_eq!(frame(b"a#b"), escaped);
        assert_eq!(escape(b"$}*#x"), b"}\x04}]}\x0a}\x03x".to_vec());
    }

    #[test]
    fn reads_packets_acks_them_and_unescapes() {
        let mut p = Packets::new(Pipe::with(b"+$m0,4#fd$X0,1:}]#00\x03"));
        assert_eq!(p.read().unwrap(), Incoming::Packet(b"m0,4".to_vec()));
        // A wrong checksum is refused with '-', the resent packet accepted with '+'.
        let good = checksum(b"X0,1:}]");
        assert_ne!(good, 0);
        let mut input = b"$X0,1:}]#00".to_vec();
        input.extend_from_slice(format!("$X0,1:}}]#{good:02x}").as_bytes());
        let mut q = Packets::new(Pipe::with(&input));
        assert_eq!(q.read().unwrap(), Incoming::Packet(b"X0,1:}".to_vec()));
        assert_eq!(*q.link().output.borrow(), b"-+".to_vec());
        assert_eq!(*p.link().output.borrow(), b"+".to_vec());
    }

    #[test]
    fn an_interrupt_between_packets_and_the_end_of_the_stream() {
        let mut p = Packets::new(Pipe::with(b"\x03"));
        assert_eq!(p.read().unwrap(), Incoming::Interrupt);
        assert!(p.read().is_err());
        let mut q = Packets::new(Pipe::with(b"junk\x03"));
        assert!(q.poll_interrupt().is_ok_and(|i| !i));
    }

    #[test]
    fn a_packet_over_the_cap_is_refused_not_stored() {
        let body = vec![b'a'; MAX_PACKET + 10];
        let mut input = b"$".to_vec();
        input.extend_from_slice(&body);
        input.extend_from_slice(format!("#{:02x}", checksum(&body)).as_bytes());
        input.extend_from_slice(&frame(b"?"));
        let mut p = Packets::new(Pipe::with(&input));
        assert_eq!(p.read().unwrap(), Incoming::TooLong);
        assert_eq!(p.read().unwrap(), Incoming::Packet(b"?".to_vec()));
    }

    #[test]
    fn send_waits_for_the_ack_and_resends_on_nak() {
        let mut p = Packets::new(Pipe::with(b"-+"));
        p.send(b"OK").unwrap();
        assert_eq!(*p.link().output.borrow(), b"$OK#9a$OK#9a".to_vec());
        let mut q = Packets::new(Pipe::with(b""));
        q.ack = false;
        q.send(b"S05").unwrap();
        assert_eq!(*q.link().output.borrow(), frame(b"S05"));
        let mut r = Packets::new(Pipe::with(b"-------------"));
        assert!(r.send(b"OK").is_err());
    }
}
