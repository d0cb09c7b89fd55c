//! CDTS (in progress).
