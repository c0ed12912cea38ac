//! Opening input files so that every read ends: a size bound per kind of
//! file, special files (a FIFO with no writer, `/dev/zero`) refused or read
//! with that bound, and a record of every file a run has read, so that no
//! writer replaces one of them (see `output::file_write`).
//!
//! ```
//! use hydro::input::file_access::{read_text, SizeLimit};
//! let err = read_text(std::path::Path::new("/no/such/vessel.toml"), SizeLimit::Document)
//!     .unwrap_err();
//! assert!(err.to_string().contains("cannot read file"));
//! ```

use super::InputError;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// The environment variable that replaces every size limit below (in MiB).
pub const LIMIT_VARIABLE: &str = "HYDRO_MAX_INPUT_MIB";

/// How long a named pipe may keep its reader waiting for a first byte.
const FIFO_WAIT_MS: i32 = 5_000;

/// The kinds of input file, each with a size bound that fits its real files
/// with a wide margin (the README's table of limits states them).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SizeLimit {
    /// A vessel, scenario or loading-condition document (TOML, JSON): the
    /// shipped ones are under 20 KiB; the TOML parser needs some 50 bytes of
    /// memory per byte of input, so this bound also bounds its memory.
    Document,
    /// A hydrodynamic data file (WAMIT, VERES, NEMOH, CSV tables, NetCDF):
    /// a 36-heading, 100-period WAMIT `.3` is about 2 MiB.
    Data,
    /// A hull mesh (`.gdf`, `.stl`): a 10 M-triangle binary STL is 500 MB.
    Mesh,
}

impl SizeLimit {
    /// The bound in bytes: the variable [`LIMIT_VARIABLE`] when it is set to
    /// a positive number of MiB, else the kind's own.
    pub fn bytes(self) -> u64 {
        if let Some(mib) = std::env::var(LIMIT_VARIABLE)
            .ok()
            .and_then(|v| v.trim().parse::<u64>().ok())
            .filter(|&m| m > 0)
        {
            return mib.saturating_mul(1 << 20);
        }
        self.default_bytes()
    }

    /// The kind's own bound in bytes.
    pub const fn default_bytes(self) -> u64 {
        match self {
            SizeLimit::Document => 4 << 20,
            SizeLimit::Data => 256 << 20,
            SizeLimit::Mesh => 4 << 30,
        }
    }

    fn what(self) -> &'static str {
        match self {
            SizeLimit::Document => "a vessel or scenario document",
            SizeLimit::Data => "a hydrodynamic data file",
            SizeLimit::Mesh => "a mesh file",
        }
    }
}

/// The files this process has opened for reading, by device and inode (and
/// by name where the platform has no inodes).
static READ: Mutex<Vec<FileIdentity>> = Mutex::new(Vec::new());

#[derive(Clone, Debug, PartialEq, Eq)]
struct FileIdentity {
    #[cfg(unix)]
    device_inode: (u64, u64),
    path: PathBuf,
}

fn identity(path: &Path, metadata: &std::fs::Metadata) -> FileIdentity {
    #[cfg(unix)]
    let device_inode = {
        use std::os::unix::fs::MetadataExt;
        (metadata.dev(), metadata.ino())
    };
    #[cfg(not(unix))]
    let _ = metadata;
    FileIdentity {
        #[cfg(unix)]
        device_inode,
        path: std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf()),
    }
}

fn remember(path: &Path, metadata: &std::fs::Metadata) {
    let id = identity(path, metadata);
    let mut read = READ.lock().unwrap_or_else(|p| p.into_inner());
    if !read.contains(&id) {
        read.push(id);
    }
}

/// The name under which this run read the file at `path` (the same file by
/// device and inode, whatever the name it was reached by), if it did.
pub fn read_by_this_run(path: &Path) -> Option<PathBuf> {
    let metadata = std::fs::metadata(path).ok()?;
    let id = identity(path, &metadata);
    let read = READ.lock().unwrap_or_else(|p| p.into_inner());
    read.iter()
        .find(|r| {
            // The same inode, and the name it was read by still leads to
            // it (an inode is reused once its file is deleted).
            #[cfg(unix)]
            {
                r.device_inode == id.device_inode
                    && std::fs::metadata(&r.path)
                        .is_ok_and(|m| identity(&r.path, &m).device_inode == id.device_inode)
            }
            #[cfg(not(unix))]
            {
                r.path == id.path
            }
        })
        .map(|r| r.path.clone())
}

/// Marks a file as read by this run (for readers that open it themselves).
pub fn mark_read(path: &Path) {
    if let Ok(metadata) = std::fs::metadata(path) {
        remember(path, &metadata);
    }
}

/// A path named as Windows names it, found here: `relative` split at `/`
/// or `\\`, each part matched exactly or else, as Windows matches, ignoring
/// ASCII case (a NEMOH run made on Windows has `mesh/` and `results/`, and
/// its `Nemoh.cal` says `mesh\\cylinder.dat`). `None` when a part matches no
/// entry, or more than one ignoring case.
pub fn find_like_windows(base: &Path, relative: &str) -> Option<PathBuf> {
    let mut at = base.to_path_buf();
    for part in relative
        .split(['/', '\\'])
        .filter(|p| !p.is_empty() && *p != ".")
    {
        let exact = at.join(part);
        if exact.exists() {
            at = exact;
            continue;
        }
        let mut matches = std::fs::read_dir(&at)
            .ok()?
            .filter_map(|e| e.ok())
            .filter(|e| {
                e.file_name()
                    .to_str()
                    .is_some_and(|n| n.eq_ignore_ascii_case(part))
            });
        let found = matches.next()?;
        if matches.next().is_some() {
            return None;
        }
        at = found.path();
    }
    Some(at)
}

/// An opened input: the file, and its length when it is a regular file.
pub struct Opened {
    pub file: std::fs::File,
    /// `Some(length)` for a regular file; `None` for a pipe or a device.
    pub regular_length: Option<u64>,
}

fn cannot(path: &Path, e: std::io::Error) -> InputError {
    InputError::new(path, format!("cannot read file: {e}"))
}

fn too_large(path: &Path, limit: SizeLimit, size: &str) -> InputError {
    InputError::new(
        path,
        format!(
            "{size}, more than the {} MiB allowed for {}; set {LIMIT_VARIABLE} to a larger number of MiB if the file is real",
            limit.bytes() >> 20,
            limit.what()
        ),
    )
}

/// Opens `path` for reading without ever blocking for good: a directory is
/// refused, and a named pipe is given `FIFO_WAIT_MS` (5 s) to have a writer that
/// writes. The file is recorded as read by this run.
pub fn open(path: &Path) -> Result<Opened, InputError> {
    let metadata = std::fs::metadata(path).map_err(|e| cannot(path, e))?;
    if metadata.is_dir() {
        return Err(InputError::new(path, "is a directory: expected a file"));
    }
    let file = open_without_blocking(path, &metadata)?;
    remember(path, &metadata);
    Ok(Opened {
        file,
        regular_length: metadata.is_file().then_some(metadata.len()),
    })
}

#[cfg(unix)]
fn open_without_blocking(
    path: &Path,
    metadata: &std::fs::Metadata,
) -> Result<std::fs::File, InputError> {
    use std::os::unix::fs::{FileTypeExt, OpenOptionsExt};
    use std::os::unix::io::AsRawFd;
    if !metadata.file_type().is_fifo() {
        return std::fs::File::open(path).map_err(|e| cannot(path, e));
    }
    // A FIFO opened for reading blocks until a writer opens it; opened
    // non-blocking it does not, and poll then waits, for a bounded time, for
    // the first byte (or the writer's end).
    let file = std::fs::OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NONBLOCK)
        .open(path)
        .map_err(|e| cannot(path, e))?;
    let fd = file.as_raw_fd();
    let mut poll = libc::pollfd {
        fd,
        events: libc::POLLIN,
        revents: 0,
    };
    // SAFETY: one valid pollfd for the duration of the call.
    let ready = unsafe { libc::poll(&mut poll, 1, FIFO_WAIT_MS) };
    if ready <= 0 {
        return Err(InputError::new(
            path,
            format!(
                "a named pipe (FIFO) that nothing wrote to within {} s: expected a file, or a writer on the pipe",
                FIFO_WAIT_MS / 1000
            ),
        ));
    }
    // SAFETY: fcntl on a descriptor this function owns.
    let cleared = unsafe {
        let flags = libc::fcntl(fd, libc::F_GETFL);
        flags >= 0 && libc::fcntl(fd, libc::F_SETFL, flags & !libc::O_NONBLOCK) >= 0
    };
    if !cleared {
        return Err(cannot(path, std::io::Error::last_os_error()));
    }
    Ok(file)
}

#[cfg(not(unix))]
fn open_without_blocking(
    path: &Path,
    _metadata: &std::fs::Metadata,
) -> Result<std::fs::File, InputError> {
    std::fs::File::open(path).map_err(|e| cannot(path, e))
}

/// Opens a file that its reader reads at offsets of its choosing (a mesh):
/// only a regular file will do, of at most the kind's size.
pub fn open_regular(path: &Path, limit: SizeLimit) -> Result<(std::fs::File, u64), InputError> {
    let not_regular = || {
        InputError::new(
            path,
            "not a regular file (a pipe or a device): a mesh is read from a file; save it to one first",
        )
    };
    if std::fs::metadata(path).is_ok_and(|m| !m.is_file() && !m.is_dir()) {
        return Err(not_regular());
    }
    let opened = open(path)?;
    let Some(length) = opened.regular_length else {
        return Err(not_regular());
    };
    if length > limit.bytes() {
        return Err(too_large(path, limit, &format!("{length} bytes")));
    }
    Ok((opened.file, length))
}

/// Reads a whole regular file of at most the kind's size (a pipe or a
/// device refused as [`open_regular`] refuses it: a device such as
/// /dev/zero would give the kind's whole bound before it ended).
pub fn read_regular(path: &Path, limit: SizeLimit) -> Result<Vec<u8>, InputError> {
    let (file, length) = open_regular(path, limit)?;
    read_opened(path, file, Some(length), limit)
}

/// Reads a whole file (or a stream, a pipe, a device) of at most the kind's
/// size; its memory is reserved fallibly, so a file too large for this
/// machine is an error naming it, not an abort.
pub fn read_bytes(path: &Path, limit: SizeLimit) -> Result<Vec<u8>, InputError> {
    let opened = open(path)?;
    read_opened(path, opened.file, opened.regular_length, limit)
}

/// Reads a stream already open (standard input) under the same bound.
pub fn read_stream(
    name: &Path,
    stream: impl Read,
    limit: SizeLimit,
) -> Result<Vec<u8>, InputError> {
    read_opened(name, stream, None, limit)
}

fn read_opened(
    path: &Path,
    stream: impl Read,
    regular_length: Option<u64>,
    limit: SizeLimit,
) -> Result<Vec<u8>, InputError> {
    let bound = limit.bytes();
    if let Some(length) = regular_length
        && length > bound
    {
        return Err(too_large(path, limit, &format!("{length} bytes")));
    }
    let mut bytes = Vec::new();
    let reserve = regular_length.unwrap_or(64 << 10) as usize;
    bytes.try_reserve_exact(reserve).map_err(|_| {
        InputError::new(
            path,
            format!("{reserve} bytes do not fit in this machine's memory"),
        )
    })?;
    stream
        .take(bound.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(|e| cannot(path, e))?;
    if bytes.len() as u64 > bound {
        return Err(too_large(path, limit, "more bytes"));
    }
    Ok(bytes)
}

/// Reads a whole file as UTF-8 text under the kind's bound, naming the file
/// when it cannot.
pub fn read_text(path: &Path, limit: SizeLimit) -> Result<String, InputError> {
    text_of(path, read_bytes(path, limit)?)
}

/// The longest line a table (CSV) may have: a row of the widest table read
/// (an added-mass table's 73 columns) is under 2 KiB.
pub const TABLE_LINE_BYTES: usize = 64 << 10;

/// Reads a CSV table as text under the kind's bound, refusing it at its
/// first line longer than [`TABLE_LINE_BYTES`] (a 200 MB header line is not
/// a table's, and the CSV reader would take gigabytes to say so).
pub fn read_table_text(path: &Path, limit: SizeLimit) -> Result<String, InputError> {
    let bytes = read_bytes(path, limit)?;
    check_table_lines(path, &bytes)?;
    text_of(path, bytes)
}

/// [`read_table_text`]'s check of the line lengths.
pub fn check_table_lines(path: &Path, bytes: &[u8]) -> Result<(), InputError> {
    for (k, line) in bytes.split(|&b| b == b'\n').enumerate() {
        if line.len() > TABLE_LINE_BYTES {
            return Err(InputError::new(
                path,
                format!(
                    "a line of {} bytes, more than the {TABLE_LINE_BYTES} a table's row may have: not a table (is it the right file?)",
                    line.len()
                ),
            )
            .at_line(k + 1));
        }
    }
    Ok(())
}

/// Bytes as UTF-8 text, or an error naming where they stop being text.
pub fn text_of(path: &Path, bytes: Vec<u8>) -> Result<String, InputError> {
    String::from_utf8(bytes).map_err(|e| {
        InputError::new(
            path,
            format!(
                "not a text file (invalid UTF-8 at byte {})",
                e.utf8_error().valid_up_to()
            ),
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stream_over_the_bound_is_refused_and_one_at_it_is_read() {
        let bound = SizeLimit::Document.default_bytes() as usize;
        if std::env::var(LIMIT_VARIABLE).is_ok() {
            return;
        }
        let at = vec![b'a'; bound];
        let read = read_stream(Path::new("x"), at.as_slice(), SizeLimit::Document).unwrap();
        assert_eq!(read.len(), bound);
        let over = vec![b'a'; bound + 1];
        let err = read_stream(Path::new("x"), over.as_slice(), SizeLimit::Document).unwrap_err();
        assert!(err.to_string().contains("more than the 4 MiB"), "{err}");
    }

    #[test]
    fn windows_paths_are_found_ignoring_case_and_either_slash() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir_all(dir.path().join("mesh/sub")).unwrap();
        std::fs::write(dir.path().join("mesh/sub/Cyl.DAT"), "x").unwrap();
        let want = dir.path().join("mesh/sub/Cyl.DAT");
        assert_eq!(
            find_like_windows(dir.path(), "Mesh\\SUB\\cyl.dat"),
            Some(want.clone())
        );
        assert_eq!(
            find_like_windows(dir.path(), "mesh/sub/Cyl.DAT"),
            Some(want)
        );
        assert_eq!(find_like_windows(dir.path(), "Mesh/none.dat"), None);
    }

    #[test]
    fn a_file_read_is_known_by_another_name() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("a.toml");
        std::fs::write(&file, "x = 1").unwrap();
        read_bytes(&file, SizeLimit::Document).unwrap();
        let other = dir.path().join(".").join("a.toml");
        assert!(read_by_this_run(&other).is_some());
        let unread = dir.path().join("b.toml");
        std::fs::write(&unread, "x = 1").unwrap();
        assert!(read_by_this_run(&unread).is_none());
    }
}
