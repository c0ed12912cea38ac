//! Field checks for the vessel file's builders: each error names the file and
//! the field.

use crate::input::InputError;
use std::path::Path;

/// Field checks that name the field.
pub(super) struct Check<'a> {
    pub(super) path: &'a Path,
}

impl Check<'_> {
    pub(super) fn fail(&self, field: &str, message: impl Into<String>) -> InputError {
        InputError::new(self.path, message).in_field(field)
    }
    /// A plausibility verdict on `field`: refused as an error naming it, or
    /// an unusual value added to `warnings` (file and field named).
    pub(super) fn judge(
        &self,
        field: &str,
        verdict: crate::physics::plausibility::Verdict,
        warnings: &mut Vec<String>,
    ) -> Result<(), InputError> {
        use crate::physics::plausibility::Verdict;
        match verdict {
            Verdict::Plausible => Ok(()),
            Verdict::Unusual(why) => {
                warnings.push(format!("{}: {field}: {why}", self.path.display()));
                Ok(())
            }
            Verdict::Refuse(why) => Err(self.fail(field, why)),
        }
    }
    pub(super) fn finite(&self, field: &str, v: f64) -> Result<f64, InputError> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.fail(field, format!("expected a finite number, got {v}")))
        }
    }
    pub(super) fn positive(&self, field: &str, v: f64) -> Result<f64, InputError> {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(self.fail(field, format!("expected a positive number, got {v}")))
        }
    }
    pub(super) fn non_negative(&self, field: &str, v: f64) -> Result<f64, InputError> {
        if v.is_finite() && v >= 0.0 {
            Ok(v)
        } else {
            Err(self.fail(field, format!("expected a number ≥ 0, got {v}")))
        }
    }
    pub(super) fn opt<F: Fn(&Self, &str, f64) -> Result<f64, InputError>>(
        &self,
        field: &str,
        v: Option<f64>,
        f: F,
    ) -> Result<Option<f64>, InputError> {
        v.map(|v| f(self, field, v)).transpose()
    }
}
