//! Why a physics computation could not produce a result: one typed error for
//! the whole physics layer, which the edges give context (the file, the field).
//!
//! Each error says what was wrong in one line, ready for the user:
//!
//! ```
//! use hydro::physics::PhysicsError;
//!
//! let e = PhysicsError::InvalidValue {
//!     what: "mass".into(),
//!     expected: "a positive number".into(),
//!     got: "-1".into(),
//! };
//! assert_eq!(e.to_string(), "mass: expected a positive number, got -1");
//! ```

use thiserror::Error;

/// Why a physics computation could not produce a result.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum PhysicsError {
    #[error("{what}: expected {expected}, got {got}")]
    InvalidValue {
        what: String,
        expected: String,
        got: String,
    },
    #[error("waterplane outline crosses itself between edges {first} and {second}")]
    SelfIntersectingPolygon { first: usize, second: usize },
    #[error("{0}")]
    NoSolution(String),
    #[error("{0}")]
    Singular(String),
    #[error("{0} is not a finite number; check the input for extreme values")]
    NonFinite(String),
}
