//! `hydro`: hydrostatics of marine craft after Fossen, *Guidance and Control of
//! Vehicles*, Chapter 4 (restated in `shared/reference/hydrostatics.md`).
//!
//! Three layers, kept apart:
//! - [`physics`]: pure functions over plain data, one module per topic;
//! - [`input`] and [`output`]: readers that turn bytes into checked data and writers
//!   that turn reports into table, CSV or JSON text;
//! - the command line (`src/cmd/`, in the binary), one file per subcommand.

pub mod input;
pub mod output;
pub mod physics;
