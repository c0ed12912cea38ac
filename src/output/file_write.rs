//! Writing files without ever losing one: each file goes to a temporary file
//! in its target's folder, flushed and synced, and is renamed over the target
//! only when complete; a set of files is renamed into place only when every
//! one of them is complete. A file this run read (the vessel file, its data
//! files, its mesh) is never a target.
//!
//! ```
//! use hydro::output::file_write::write_atomically;
//! let dir = tempfile::tempdir().unwrap();
//! let target = dir.path().join("plot.svg");
//! write_atomically(&target, b"<svg/>").unwrap();
//! assert_eq!(std::fs::read(&target).unwrap(), b"<svg/>");
//! ```

use crate::input::file_access::read_by_this_run;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Why a file was not written; the target is as it was.
#[derive(Debug, thiserror::Error)]
pub enum WriteError {
    #[error(
        "{}: this is {}, which this command reads; choose another name (nothing was written)",
        target.display(),
        input.display()
    )]
    WouldReplaceInput { target: PathBuf, input: PathBuf },
    #[error("{}: is a directory; expected a file name", target.display())]
    IsDirectory { target: PathBuf },
    #[error("{}: exists; pass --force to replace it (nothing was written)", target.display())]
    Exists { target: PathBuf },
    #[error("{}: cannot write: {error} (the file, if it existed, is unchanged)", target.display())]
    Io {
        target: PathBuf,
        error: std::io::Error,
    },
}

/// Whether an existing target may be replaced.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Existing {
    /// Replace it (atomically), as `sort -o` does: results a run makes again.
    Replace,
    /// Refuse unless asked, as `cargo new` does: starter files a user edits.
    Keep,
}

/// Refuses a target that this run read, or that is a directory, or (with
/// [`Existing::Keep`]) that exists.
pub fn check_target(target: &Path, existing: Existing) -> Result<(), WriteError> {
    if let Some(input) = read_by_this_run(target) {
        return Err(WriteError::WouldReplaceInput {
            target: target.to_path_buf(),
            input,
        });
    }
    if target.is_dir() {
        return Err(WriteError::IsDirectory {
            target: target.to_path_buf(),
        });
    }
    if existing == Existing::Keep && target.symlink_metadata().is_ok() {
        return Err(WriteError::Exists {
            target: target.to_path_buf(),
        });
    }
    Ok(())
}

/// Writes `bytes` to `target` through a temporary file renamed into place.
pub fn write_atomically(target: &Path, bytes: &[u8]) -> Result<(), WriteError> {
    write_all_or_none(&[(target.to_path_buf(), bytes)], Existing::Replace)
}

/// Writes every file of a set or none of them: each goes to a complete,
/// synced temporary file first, and only then are they renamed into place.
/// (A rename within one folder does not fail for want of space; should one
/// fail all the same, the files renamed before it are listed in the error.)
pub fn write_all_or_none(files: &[(PathBuf, &[u8])], existing: Existing) -> Result<(), WriteError> {
    for (target, _) in files {
        check_target(target, existing)?;
    }
    let mut staged = Vec::with_capacity(files.len());
    for (target, bytes) in files {
        staged.push((target, stage(target, bytes)?));
    }
    let mut renamed: Vec<&Path> = Vec::new();
    for (target, temp) in staged {
        temp.persist(target).map_err(|e| {
            let done = if renamed.is_empty() {
                String::new()
            } else {
                let names: Vec<String> = renamed.iter().map(|p| p.display().to_string()).collect();
                format!(" after writing {}", names.join(", "))
            };
            WriteError::Io {
                target: target.clone(),
                error: std::io::Error::new(e.error.kind(), format!("{}{done}", e.error)),
            }
        })?;
        renamed.push(target);
        sync_folder(target);
    }
    Ok(())
}

fn folder_of(target: &Path) -> &Path {
    match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// A complete, synced temporary file beside `target` holding `bytes`.
fn stage(target: &Path, bytes: &[u8]) -> Result<tempfile::NamedTempFile, WriteError> {
    let io = |error: std::io::Error| WriteError::Io {
        target: target.to_path_buf(),
        error,
    };
    let folder = folder_of(target);
    if !folder.is_dir() {
        return Err(io(std::io::Error::new(
            std::io::ErrorKind::NotFound,
            format!("the folder {} does not exist", folder.display()),
        )));
    }
    let mut temp = tempfile::Builder::new()
        .prefix(".hydro-")
        .suffix(".part")
        .tempfile_in(folder)
        .map_err(io)?;
    temp.write_all(bytes).map_err(io)?;
    temp.flush().map_err(io)?;
    temp.as_file().sync_all().map_err(io)?;
    // A temporary file is private (0600); a result is as readable as any
    // file the user makes.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let mode = existing_mode(target).unwrap_or(0o666 & !umask());
        temp.as_file()
            .set_permissions(std::fs::Permissions::from_mode(mode))
            .map_err(io)?;
    }
    Ok(temp)
}

#[cfg(unix)]
fn existing_mode(target: &Path) -> Option<u32> {
    use std::os::unix::fs::PermissionsExt;
    std::fs::metadata(target)
        .ok()
        .map(|m| m.permissions().mode() & 0o7777)
}

#[cfg(unix)]
fn umask() -> u32 {
    // SAFETY: umask only swaps the process's mask; it is set straight back.
    unsafe {
        let mask = libc::umask(0o022);
        libc::umask(mask);
        mask as u32
    }
}

/// Makes the rename itself durable (best effort: not every file system
/// lets a folder be synced).
fn sync_folder(target: &Path) {
    #[cfg(unix)]
    if let Ok(dir) = std::fs::File::open(folder_of(target)) {
        let _ = dir.sync_all();
    }
    #[cfg(not(unix))]
    let _ = target;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_set_lands_whole_and_keeps_refusals_nothing_written() {
        let dir = tempfile::tempdir().unwrap();
        let (a, b) = (dir.path().join("a.hst"), dir.path().join("b.frc"));
        std::fs::write(&b, "old").unwrap();
        write_all_or_none(
            &[(a.clone(), b"new a"), (b.clone(), b"new b")],
            Existing::Replace,
        )
        .unwrap();
        assert_eq!(std::fs::read(&a).unwrap(), b"new a");
        assert_eq!(std::fs::read(&b).unwrap(), b"new b");
        let c = dir.path().join("c.toml");
        let err =
            write_all_or_none(&[(c.clone(), b"c"), (b.clone(), b"b")], Existing::Keep).unwrap_err();
        assert!(matches!(err, WriteError::Exists { .. }), "{err}");
        assert!(!c.exists());
        let leftovers = std::fs::read_dir(dir.path())
            .unwrap()
            .filter(|e| {
                e.as_ref()
                    .unwrap()
                    .file_name()
                    .to_string_lossy()
                    .ends_with(".part")
            })
            .count();
        assert_eq!(leftovers, 0);
    }

    #[test]
    fn a_missing_folder_is_named() {
        let err = write_atomically(Path::new("/no/such/folder/x.svg"), b"x").unwrap_err();
        assert!(
            err.to_string().contains("/no/such/folder does not exist"),
            "{err}"
        );
    }
}
