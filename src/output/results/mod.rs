//! The typed result of a command as it is printed: every output column and
//! JSON key named once, with its unit, on a serde type (which also gives the
//! output's JSON Schema, `hydro schema output COMMAND`); the tables are
//! rendered from the same values. One module a command (so far `trim`; the
//! others still build their report in `cmd/`, issue 21).

pub mod trim;
