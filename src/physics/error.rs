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
