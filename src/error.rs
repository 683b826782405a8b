//! The one error type of the crate.
//!
//! Every constructor and entry point validates its input and returns
//! [`Result<T>`](Result). Each variant names *what* failed (the field or
//! argument), the offending value, and the rule it broke, so that a message
//! read by a user, from Rust or from Python, says how to fix the input.

use thiserror::Error as ThisError;

/// Errors of hydrobody.
///
/// The enum is `#[non_exhaustive]`: new variants may be added without a
/// breaking change, so match with a wildcard arm.
#[derive(Debug, Clone, PartialEq, ThisError)]
#[non_exhaustive]
pub enum Error {
    /// A scalar parameter broke its rule (for example `mass = -1: must be finite and > 0`).
    #[error("{field} = {value}: {rule}")]
    InvalidParameter {
        /// The parameter, as the user spelled it (for example `"mass"`, `"atol[3]"`).
        field: String,
        /// The offending value.
        value: f64,
        /// The rule it broke, in words.
        rule: &'static str,
    },
    /// A matrix that must be symmetric is not: entry `(i, j)` differs from `(j, i)`.
    #[error(
        "{matrix} must be symmetric: {upper} = {upper_value} but {lower} = {lower_value} \
         (they are not silently averaged; fix the input)"
    )]
    NotSymmetric {
        /// Which matrix (for example `"added mass"`).
        matrix: &'static str,
        /// Name of the upper-triangle entry (for example `"Y_rdot"` or `"m[1][2]"`).
        upper: String,
        /// Its value.
        upper_value: f64,
        /// Name of the mirrored lower-triangle entry.
        lower: String,
        /// Its value.
        lower_value: f64,
    },
    /// A matrix that must be positive (semi-)definite is not.
    #[error("{matrix} must be {rule}: its smallest eigenvalue is {min_eigenvalue}")]
    NotPositiveDefinite {
        /// Which matrix (for example `"added mass M_A"`, `"total mass matrix M = M_RB + M_A"`).
        matrix: &'static str,
        /// `"positive semi-definite"` or `"positive definite"`.
        rule: &'static str,
        /// The smallest eigenvalue found.
        min_eigenvalue: f64,
    },
    /// An argument has the wrong length or shape.
    #[error("{field}: expected {expected}, got {got}")]
    WrongLength {
        /// The argument.
        field: String,
        /// What was expected, in words (for example `"6 components"`).
        expected: String,
        /// What was given.
        got: usize,
    },
    /// An argument is inconsistent with another one (for example `t_eval` outside `t_span`).
    #[error("{field}: {reason}")]
    InvalidArgument {
        /// The argument.
        field: String,
        /// Why it is rejected.
        reason: String,
    },
    /// A scenario file could not be read: a syntax error, an unknown key, a
    /// value of the wrong type, or a value that breaks its rule.
    #[error("scenario: {}", scenario_message(path, reason, source.as_deref()))]
    Scenario {
        /// The key path in the file (for example `"forces[2]"`,
        /// `"initial"`); empty for the file as a whole.
        path: String,
        /// What is wrong, when no inner error says it (syntax, types, keys).
        reason: String,
        /// The validation error of the value at `path`, kept whole.
        #[source]
        source: Option<Box<Error>>,
    },
}

impl Error {
    /// A scenario error at `path` from the validation error `inner`.
    pub(crate) fn at(path: &str, inner: Error) -> Self {
        Self::Scenario {
            path: path.to_string(),
            reason: String::new(),
            source: Some(Box::new(inner)),
        }
    }

    /// The same error with the field it names renamed by `rename` (a
    /// record's own field as the key of the table that holds it, say): the
    /// kind of error is kept, so that an error of the Python API stays one.
    #[must_use]
    pub(crate) fn renamed(self, rename: impl Fn(&str) -> String) -> Self {
        match self {
            Self::InvalidParameter { field, value, rule } => Self::InvalidParameter {
                field: rename(&field),
                value,
                rule,
            },
            Self::WrongLength {
                field,
                expected,
                got,
            } => Self::WrongLength {
                field: rename(&field),
                expected,
                got,
            },
            Self::InvalidArgument { field, reason } => Self::InvalidArgument {
                field: rename(&field),
                reason,
            },
            other => other,
        }
    }

    /// A scenario error at `path` (`.`, serde's name for the top, is the
    /// empty path) described by `reason`.
    pub(crate) fn scenario(path: &str, reason: impl Into<String>) -> Self {
        Self::Scenario {
            path: if path == "." { "" } else { path }.to_string(),
            reason: reason.into(),
            source: None,
        }
    }

    /// The field or key path the error names, if it names one.
    #[must_use]
    pub fn field(&self) -> Option<&str> {
        match self {
            Self::InvalidParameter { field, .. }
            | Self::WrongLength { field, .. }
            | Self::InvalidArgument { field, .. } => Some(field),
            Self::NotSymmetric { upper, .. } => Some(upper),
            Self::NotPositiveDefinite { matrix, .. } => Some(matrix),
            Self::Scenario { path, .. } => Some(path),
        }
    }
}

/// `path: what`, or `what` alone at the top of the file.
fn scenario_message(path: &str, reason: &str, source: Option<&Error>) -> String {
    let what = source.map_or_else(|| reason.to_string(), ToString::to_string);
    if path.is_empty() {
        what
    } else {
        format!("{path}: {what}")
    }
}

/// Shorthand for `std::result::Result<T, hydrobody::Error>`.
pub type Result<T> = std::result::Result<T, Error>;

/// Checks that `value` is finite and strictly positive (NaN-aware: NaN fails).
pub(crate) fn positive(field: &str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(Error::InvalidParameter {
            field: field.to_string(),
            value,
            rule: "must be finite and > 0",
        })
    }
}

/// Checks that `value` is finite and `>= 0` (NaN-aware: NaN fails).
pub(crate) fn non_negative(field: &str, value: f64) -> Result<f64> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(Error::InvalidParameter {
            field: field.to_string(),
            value,
            rule: "must be finite and >= 0",
        })
    }
}

/// Checks that `value` is finite.
pub(crate) fn finite(field: &str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::InvalidParameter {
            field: field.to_string(),
            value,
            rule: "must be finite",
        })
    }
}

/// An angle given in radians (`field`) or in degrees (`field_deg`), at most
/// one of them: the value in radians, if any.
pub(crate) fn radians(field: &str, rad: Option<f64>, deg: Option<f64>) -> Result<Option<f64>> {
    match (rad, deg) {
        (Some(_), Some(_)) => Err(Error::InvalidArgument {
            field: field.to_string(),
            reason: format!("give either {field} or {field}_deg, not both"),
        }),
        (Some(r), None) => Ok(Some(r)),
        (None, d) => Ok(d.map(f64::to_radians)),
    }
}

/// Checks every entry of a slice with [`finite`], naming the entry as `field[i]`.
pub(crate) fn finite_entries(field: &str, values: &[f64]) -> Result<()> {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(i) => finite(&format!("{field}[{i}]"), values[i]).map(|_| ()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checks_reject_nan_and_name_the_field() {
        let e = positive("mass", f64::NAN).unwrap_err();
        assert!(e.to_string().starts_with("mass = NaN"));
        assert!(positive("mass", 0.0).is_err());
        assert!(positive("mass", f64::INFINITY).is_err());
        assert_eq!(positive("mass", 2.0), Ok(2.0));
        assert!(non_negative("k", -1e-300).is_err());
        assert_eq!(non_negative("k", 0.0), Ok(0.0));
        assert_eq!(non_negative("k", 2.5), Ok(2.5));
        for bad in [f64::INFINITY, f64::NAN] {
            let e = non_negative("k", bad).unwrap_err();
            assert!(e.to_string().contains("must be finite and >= 0"), "{e}");
        }
        let e = finite_entries("state", &[0.0, f64::NEG_INFINITY]).unwrap_err();
        assert!(e.to_string().contains("state[1]"), "{e}");
    }
}
