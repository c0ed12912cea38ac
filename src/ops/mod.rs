//! Requests and results: one function a command, from a loaded vessel and
//! the command's typed options to the typed result it prints and the notes
//! and warnings that go with it. The command line (`src/cmd/`) and the
//! Python package (`python/`) are two fronts over these; neither computes.
//!
//! The tanker's natural periods, as `hydro periods vessels/tanker.toml`
//! prints them:
//!
//! ```
//! use hydro::input::vessel_file::load_vessel;
//! use hydro::ops::periods::{PeriodsRequest, periods};
//! use std::path::Path;
//!
//! let loaded = load_vessel(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/vessels/tanker.toml"))).unwrap();
//! let reply = periods(&loaded, &PeriodsRequest::default()).unwrap();
//! let json = serde_json::to_value(&reply.output).unwrap();
//! assert!(json["decoupled"]["heave"]["T_s"].as_f64().unwrap() > 5.0);
//! ```

pub mod gm;
pub mod periods;
pub mod restoring;

use crate::input::InputError;
use crate::physics::{Notice, PhysicsError};

/// A command's result with what it has to say about it.
#[derive(Debug, Clone)]
pub struct Reply<T> {
    pub output: T,
    /// Notes and warnings, in the order the command prints them.
    pub notices: Vec<Notice>,
    /// A check the request asked for failed (the CLI's exit status 1).
    pub check_failed: bool,
}

impl<T> Reply<T> {
    fn done(output: T, notices: Vec<Notice>) -> Reply<T> {
        Reply {
            output,
            notices,
            check_failed: false,
        }
    }
}

/// Why a request has no result, each with the CLI's one-line message.
#[derive(Debug, thiserror::Error)]
pub enum RequestError {
    /// An option out of its range or one that does not fit the vessel
    /// (the CLI's bad usage).
    #[error("{0}")]
    Options(String),
    /// A file, or what it holds, that cannot give the answer.
    #[error(transparent)]
    Input(#[from] InputError),
    /// The vessel's data cannot give a physical answer. The message holds
    /// the physics' own, so it is not also a `source` (which `{:#}` would
    /// print twice).
    #[error("{context}: {error}")]
    Physics {
        /// The file the data came from.
        context: String,
        error: PhysicsError,
    },
}

impl RequestError {
    /// The physics' error about the vessel file at `path`.
    pub(crate) fn physics(path: &std::path::Path, error: PhysicsError) -> RequestError {
        RequestError::Physics {
            context: path.display().to_string(),
            error,
        }
    }
}
