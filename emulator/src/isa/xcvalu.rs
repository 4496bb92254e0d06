//! xcvalu (not yet implemented).

use super::Encoding;

pub static ENCODINGS: &[Encoding] = &[];
