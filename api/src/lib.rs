//! # cdts-api: the batch request API
//!
//! What `cdts eval` and `cdts dynamics` take and give, as a library: the request and response
//! types ([`eval`], [`dynamics`]), their validation and evaluation, the streaming writer and size
//! limits they share ([`batch`]), the JSON Schemas of each request and response ([`schema`]), and
//! the program's one list of algebras ([`registry`]) and its one task catalogue and
//! expressiveness table ([`tasks`]). The `cdts` program, the Python package and
//! the fuzz targets depend on this crate, none of them on the program.

pub mod batch;
pub mod dynamics;
pub mod eval;
pub mod registry;
pub mod schema;
pub mod tasks;
