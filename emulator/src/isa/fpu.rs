//! Floating-point arithmetic (not yet implemented).
