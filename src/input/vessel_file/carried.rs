//! Re-reading a vessel file for what an export carries over unchanged.

use crate::input::InputError;
use std::path::Path;

/// A mesh tank's file to copy with the carried sections: the tank's index
/// in `[[tank]]`, the file's bytes and its extension (lower case).
pub type TankMeshFile = (usize, Vec<u8>, String);

/// The sections of the vessel file that WAMIT's files cannot hold, copied
/// as they are: tanks (their free surfaces), suspended loads, the ballast
/// system, given metacentric heights; and the files of its mesh tanks,
/// read relative to it. `None` for standard input (nothing to read again).
pub fn carried_sections(
    path: &Path,
) -> Result<Option<(toml::Table, Vec<TankMeshFile>)>, InputError> {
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
    let carried: toml::Table = whole
        .into_iter()
        .filter(|(k, _)| CARRIED.contains(&k.as_str()))
        .collect();
    let mut meshes = Vec::new();
    if let Some(tanks) = carried.get("tank").and_then(|t| t.as_array()) {
        for (k, tank) in tanks.iter().enumerate() {
            if let Some(name) = tank.get("mesh").and_then(|m| m.as_str()) {
                let file = crate::input::folder_of(path).join(name);
                let bytes = crate::input::file_access::read_bytes(
                    &file,
                    crate::input::file_access::SizeLimit::Mesh,
                )?;
                let ext = file
                    .extension()
                    .and_then(|e| e.to_str())
                    .unwrap_or("stl")
                    .to_ascii_lowercase();
                meshes.push((k, bytes, ext));
            }
        }
    }
    Ok(Some((carried, meshes)))
}
