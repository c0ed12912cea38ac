//! Re-reading a vessel file for what an export carries over unchanged.

use crate::input::InputError;
use std::path::Path;

/// The sections of the vessel file that WAMIT's files cannot hold, copied
/// as they are: tanks (their free surfaces), suspended loads, the ballast
/// system, given metacentric heights. `None` for standard input (nothing to
/// read again).
pub fn carried_sections(path: &Path) -> Result<Option<toml::Table>, InputError> {
    const CARRIED: [&str; 4] = ["tank", "load", "ballast", "metacentric"];
    let is_json = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"));
    if path.to_string_lossy().starts_with("<stdin>") {
        return Ok(None);
    }
    let text = crate::input::read_document_text(path)?;
    let whole: toml::Table = if is_json {
        let value: serde_json::Value = serde_json::from_str(&text)
            .map_err(|e| InputError::new(path, format!("reading it again: {e}")))?;
        toml::Table::try_from(value).map_err(|e| InputError::new(path, format!("as TOML: {e}")))?
    } else {
        text.parse::<toml::Table>()
            .map_err(|e| InputError::new(path, format!("reading it again: {e}")))?
    };
    Ok(Some(
        whole
            .into_iter()
            .filter(|(k, _)| CARRIED.contains(&k.as_str()))
            .collect(),
    ))
}
