//! The edges, inbound: readers that turn bytes into checked data. Every error names
//! the file, the field or line, and what was expected.
//!
//! An error names the file, the line and the field, on one line whatever the
//! parser below said; numbers in WAMIT's Fortran `D` exponent are read, NaN is not:
//!
//! ```
//! use hydro::input::{InputError, finite_number};
//! use std::path::Path;
//!
//! let e = InputError::new(Path::new("tanker.toml"), "expected a positive\n number")
//!     .at_line(12)
//!     .in_field("particulars.lpp");
//! assert_eq!(e.to_string(), "tanker.toml:12: particulars.lpp: expected a positive number");
//! assert_eq!(finite_number(b"1.5D+02"), Some(150.0));
//! assert_eq!(finite_number(b"NaN"), None);
//! ```

pub mod criteria_file;
pub mod file_access;
pub mod hydrodynamic;
pub mod mesh_file;
pub mod scatter;
pub mod scenario;
pub mod vessel_file;

use std::fmt;
use std::path::{Path, PathBuf};

/// The folder a file's relative paths (its mesh, its data, its tables) are
/// read from: the file's own, or the working directory for a file that has
/// none to speak of — standard input, or a pipe from the shell's process
/// substitution (`/dev/fd/63`, `/proc/self/fd/63`), whose folder holds no
/// files of the user's.
pub fn folder_of(path: &Path) -> &Path {
    let folder = path.parent().unwrap_or(Path::new("."));
    let pipes = [
        Path::new("/dev/fd"),
        Path::new("/proc/self/fd"),
        Path::new("/dev"),
    ];
    if pipes.contains(&folder) || folder.starts_with("/proc") {
        Path::new(".")
    } else {
        folder
    }
}

/// A reader's complaint about its input: one line, naming the place.
#[derive(Debug, Clone, PartialEq)]
pub struct InputError {
    pub file: PathBuf,
    /// 1-based line and column where the reader knows them.
    pub line: Option<usize>,
    pub column: Option<usize>,
    /// Dotted path of the field (`waterplane.area`, `tank[2].volume`).
    pub field: Option<String>,
    pub message: String,
}

impl InputError {
    pub fn new(file: &Path, message: impl Into<String>) -> Self {
        InputError {
            file: file.to_path_buf(),
            line: None,
            column: None,
            field: None,
            message: message.into(),
        }
    }
    pub fn at_line(mut self, line: usize) -> Self {
        self.line = Some(line);
        self
    }
    pub fn in_field(mut self, field: impl Into<String>) -> Self {
        self.field = Some(field.into());
        self
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file.display())?;
        if let Some(line) = self.line {
            write!(f, ":{line}")?;
            if let Some(col) = self.column {
                write!(f, ":{col}")?;
            }
        }
        if let Some(field) = &self.field {
            write!(f, ": {field}")?;
        }
        // Keep it one line whatever the underlying parser said.
        let message: String = self
            .message
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ");
        write!(f, ": {message}")
    }
}

impl std::error::Error for InputError {}

/// Reads a whole hydrodynamic data file as UTF-8 text under the data files'
/// size bound ([`file_access::SizeLimit::Data`]), naming the file when it cannot.
pub fn read_text(path: &Path) -> Result<String, InputError> {
    file_access::read_text(path, file_access::SizeLimit::Data)
}

/// Reads a vessel, scenario or loading-condition document under the
/// documents' size bound.
pub fn read_document_text(path: &Path) -> Result<String, InputError> {
    file_access::read_text(path, file_access::SizeLimit::Document)
}

/// A finite number token: decimal, or with a Fortran `D` exponent (WAMIT
/// writes both); `None` for anything else, NaN and inf included.
pub fn finite_number(token: &[u8]) -> Option<f64> {
    let v = fast_float2::parse::<f64, _>(token).ok().or_else(|| {
        let fixed: Vec<u8> = token
            .iter()
            .map(|&b| if b == b'D' || b == b'd' { b'E' } else { b })
            .collect();
        fast_float2::parse::<f64, _>(&fixed).ok()
    })?;
    v.is_finite().then_some(v)
}

/// 1-based line and column of a byte offset.
pub fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |s| s.chars().count()) + 1;
    (line, column)
}

/// Parses a TOML or JSON document (the file name's extension decides) into `T`,
/// naming the field path and line:column of the first problem.
pub fn parse_document<T: serde::de::DeserializeOwned>(
    path: &Path,
    text: &str,
    what: &str,
) -> Result<T, InputError> {
    if text.trim().is_empty() {
        return Err(InputError::new(
            path,
            format!("empty file: expected {what}"),
        ));
    }
    match document_format(path, text) {
        DocumentFormat::Toml => {
            let de =
                toml::de::Deserializer::parse(text).map_err(|e| toml_error(path, text, e, None))?;
            serde_path_to_error::deserialize(de).map_err(|e| {
                let field = e.path().to_string();
                toml_error(path, text, e.into_inner(), Some(field))
            })
        }
        DocumentFormat::Json => {
            let mut de = serde_json::Deserializer::from_str(text);
            serde_path_to_error::deserialize(&mut de).map_err(|e| {
                // serde_path_to_error marks a position it cannot name with `?`.
                let field = e.path().to_string().replace(".?", "");
                let inner = e.into_inner();
                let mut err =
                    InputError::new(path, with_suggestion(&strip_position(&inner.to_string())));
                err.line = Some(inner.line());
                err.column = Some(inner.column());
                if field != "." && field != "?" {
                    err.field = Some(field);
                }
                err
            })
        }
    }
}

/// The two document formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DocumentFormat {
    Toml,
    Json,
}

/// A document's format: its name's extension (`.toml`, `.json`, any case),
/// else its content (a process substitution `/dev/fd/63`, a file without
/// an extension): JSON when it starts with `{`, else TOML.
pub fn document_format(path: &Path, text: &str) -> DocumentFormat {
    let extension = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    match extension.as_str() {
        "toml" => DocumentFormat::Toml,
        "json" => DocumentFormat::Json,
        _ if text.trim_start().starts_with('{') => DocumentFormat::Json,
        _ => DocumentFormat::Toml,
    }
}

fn strip_position(message: &str) -> String {
    match message.rfind(" at line ") {
        Some(p) => message[..p].to_string(),
        None => message.to_string(),
    }
}

fn toml_error(path: &Path, text: &str, e: toml::de::Error, field: Option<String>) -> InputError {
    let mut err = InputError::new(path, with_suggestion(e.message()));
    if let Some(span) = e.span() {
        let (line, column) = line_column(text, span.start);
        err.line = Some(line);
        err.column = Some(column);
    }
    err.field = field.filter(|f| f != "." && !f.is_empty());
    err
}

/// The candidate nearest to `name` by edit distance, when it is near
/// enough to be a slip (at most half its length and one more).
pub fn nearest_name<'a>(name: &str, candidates: &[&'a str]) -> Option<&'a str> {
    candidates
        .iter()
        .map(|c| (strsim::levenshtein(name, c), *c))
        .min_by_key(|(d, _)| *d)
        .filter(|(d, _)| *d <= name.chars().count() / 2 + 1)
        .map(|(_, c)| c)
}

/// Adds "did you mean" to serde's "unknown field `x`, expected one of ..."
/// message: a field that differs only in case first (`KG` for `kg`), else
/// the nearest by edit distance when it is near enough.
fn with_suggestion(message: &str) -> String {
    let Some(rest) = message.strip_prefix("unknown field `") else {
        return message.to_string();
    };
    let Some((unknown, expected)) = rest.split_once('`') else {
        return message.to_string();
    };
    let candidates: Vec<&str> = expected.split('`').skip(1).step_by(2).collect();
    let same_but_case = candidates.iter().find(|c| c.eq_ignore_ascii_case(unknown));
    let nearest = candidates
        .iter()
        .map(|c| (strsim::levenshtein(&unknown.to_ascii_lowercase(), c), c))
        .min_by_key(|(d, _)| *d)
        .filter(|(d, _)| *d <= unknown.chars().count().max(2) / 2 + 1)
        .map(|(_, c)| c);
    match same_but_case.or(nearest) {
        Some(b) => format!("{message}; did you mean `{b}`?"),
        None => message.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggestion_for_misspelt_key() {
        let m = with_suggestion("unknown field `densty`, expected one of `rho`, `density`, `g`");
        assert!(m.ends_with("did you mean `density`?"), "{m}");
        let m = with_suggestion("unknown field `KG`, expected one of `x`, `y`, `z`, `kg`");
        assert!(m.ends_with("did you mean `kg`?"), "{m}");
        let m = with_suggestion("unknown field `LPP`, expected one of `lpp`, `beam`");
        assert!(m.ends_with("did you mean `lpp`?"), "{m}");
    }
}
