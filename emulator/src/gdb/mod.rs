//! A debugger on the emulated cores: a server of the GDB Remote Serial Protocol (the GDB
//! manual's appendix "Remote Protocol") in which every core of the cluster is a thread, with the
//! register set of a target description (the manual's appendix "Target Descriptions").
//!
//! - [`packet`]: the framing (checksums, acknowledgments, escapes, bounded reads).
//! - [`target`]: registers, memory and the target description.
//! - [`control`]: breakpoints, watchpoints, and continuing or stepping one core (all-stop).
//! - [`server`]: the protocol's packets and the session, as an [`crate::Observer`] of the run.
//!
//! The session changes no timing: a run debugged without register or memory writes ends with
//! the same cycles and counters as the same run observed without gdb.

pub mod control;
pub mod packet;
pub mod server;
pub mod target;

pub use server::Server;

use std::net::{SocketAddr, TcpListener, TcpStream};

/// Listen on `addr` (port 0: a free port); the address actually bound.
pub fn listen(addr: SocketAddr) -> std::io::Result<(TcpListener, SocketAddr)> {
    let l = TcpListener::bind(addr)?;
    let local = l.local_addr()?;
    Ok((l, local))
}

/// Wait for gdb's one connection on `listener`.
pub fn accept(listener: &TcpListener) -> std::io::Result<TcpStream> {
    let (s, _) = listener.accept()?;
    s.set_nodelay(true)?;
    Ok(s)
}

#[cfg(test)]
mod tests;
