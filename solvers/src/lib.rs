//! Solvers on plain vectors and matrices (filled by the solvers issue).
