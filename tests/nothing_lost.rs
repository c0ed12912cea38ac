//! Issue 20, "nothing lost": writers never replace an input and never leave a
//! partial file; reads are bounded and end on special files. Each case is
//! built from its description in the issue.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

fn hydro() -> Command {
    Command::new(assert_cmd::cargo::cargo_bin!("hydro"))
}

/// Runs hydro in `dir`, returning (exit code, stderr).
fn run_in(dir: &Path, args: &[&str]) -> (Option<i32>, String) {
    let out = hydro().current_dir(dir).args(args).output().unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// A copy of the shipped vessels in a fresh folder, so a run may write there.
fn vessels_copy() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let status = Command::new("cp")
        .args(["-r", "vessels"])
        .arg(dir.path())
        .status()
        .unwrap();
    assert!(status.success());
    dir
}

fn leftovers(dir: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            found.extend(leftovers(&path));
        } else if path.to_string_lossy().ends_with(".part") {
            found.push(path);
        }
    }
    found
}

fn one_line(err: &str) {
    assert_eq!(err.trim_end().lines().count(), 1, "not one line: {err}");
}

#[test]
fn export_refuses_every_input_file_as_its_target() {
    let dir = vessels_copy();
    let d = dir.path();
    let vessel = d.join("vessels/tanker.toml");
    let data = d.join("vessels/mss/tanker/tanker.1");
    let (vessel_before, data_before) = (
        std::fs::read(&vessel).unwrap(),
        std::fs::read(&data).unwrap(),
    );
    // Exporting the tanker to a prefix that names a file the run reads is
    // refused in one line naming it, whatever name reaches it.
    let refused = |out: &str, needle: &str| {
        let (code, err) = run_in(
            d,
            &[
                "export",
                "vessels/tanker.toml",
                "--to",
                "wamit",
                "--out",
                out,
            ],
        );
        assert_eq!(code, Some(2), "{out}: {err}");
        assert!(
            err.contains(needle) && err.contains("which this command reads"),
            "{out}: {err}"
        );
        one_line(&err);
    };
    // Beside the vessel file: PREFIX.toml is the vessel file itself.
    refused("vessels/tanker", "tanker.toml: this is");
    // Over the run it reads: PREFIX.1 is the vessel's own added-mass file.
    refused("vessels/mss/tanker/tanker", "tanker/tanker.");
    // By another name of the same file (a hard link) too.
    std::fs::hard_link(&data, d.join("linked.1")).unwrap();
    refused("linked", "linked.1: this is");
    assert_eq!(std::fs::read(&vessel).unwrap(), vessel_before);
    assert_eq!(std::fs::read(&data).unwrap(), data_before);
    // Nothing of the set was written either.
    assert!(!d.join("vessels/mss/tanker/tanker.hst.part").exists());
    assert!(!d.join("linked.hst").exists() && !d.join("vessels/tanker.hst").exists());
    assert!(leftovers(d).is_empty());
    // The run still reads as before.
    let (code, err) = run_in(d, &["periods", "vessels/tanker.toml"]);
    assert_eq!(code, Some(0), "{err}");
}

#[test]
fn export_to_a_folder_names_the_files_after_the_vessel() {
    let dir = vessels_copy();
    let d = dir.path();
    std::fs::create_dir(d.join("out")).unwrap();
    let (code, err) = run_in(
        d,
        &[
            "export",
            "vessels/tanker.toml",
            "--to",
            "wamit",
            "--out",
            "out/",
        ],
    );
    assert_eq!(code, Some(0), "{err}");
    let mut names: Vec<String> = std::fs::read_dir(d.join("out"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            "tanker.1",
            "tanker.3",
            "tanker.frc",
            "tanker.hst",
            "tanker.out",
            "tanker.toml"
        ]
    );
    let (code, err) = run_in(d, &["periods", "out/tanker.toml"]);
    assert_eq!(code, Some(0), "{err}");
}

/// Runs hydro in `dir` under a resource limit (`setrlimit(resource, bytes)`
/// in the child; SIGXFSZ ignored, so that a write past RLIMIT_FSIZE returns
/// EFBIG: a sink that fails after N bytes).
fn run_with_limit(
    dir: &Path,
    resource: libc::__rlimit_resource_t,
    bytes: u64,
    args: &[&str],
) -> (Option<i32>, String) {
    use std::os::unix::process::CommandExt;
    let mut command = hydro();
    command.current_dir(dir).args(args);
    // SAFETY: only async-signal-safe calls between fork and exec.
    unsafe {
        command.pre_exec(move || {
            libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
            let limit = libc::rlimit {
                rlim_cur: bytes,
                rlim_max: bytes,
            };
            if libc::setrlimit(resource, &limit) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            Ok(())
        });
    }
    let out = command.output().unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Runs hydro with writes past `bytes` failing.
fn run_with_file_size_limit(dir: &Path, bytes: u64, args: &[&str]) -> (Option<i32>, String) {
    run_with_limit(dir, libc::RLIMIT_FSIZE, bytes, args)
}

/// A sparse binary STL of `n` triangles, its length matching its count (all
/// zeros past the header: nothing on the disk).
fn sparse_binary_stl(path: &Path, n: u64) {
    let file = std::fs::File::create(path).unwrap();
    let mut head = vec![0u8; 84];
    head[80..84].copy_from_slice(&(n as u32).to_le_bytes());
    std::io::Write::write_all(&mut &file, &head).unwrap();
    file.set_len(84 + 50 * n).unwrap();
}

#[test]
fn a_failed_plot_write_leaves_the_old_plot_as_it_was() {
    let dir = vessels_copy();
    let d = dir.path();
    let args = [
        "stability",
        "vessels/coaster-stability.toml",
        "--plot",
        "gz.svg",
    ];
    let (code, err) = run_in(d, &args);
    assert!(code == Some(0) || code == Some(1), "{err}");
    let old = std::fs::read(d.join("gz.svg")).unwrap();
    assert!(old.len() > 4000);
    // A different plot (other heels) that cannot be written whole.
    let (code, err) = run_with_file_size_limit(
        d,
        2000,
        &[
            "stability",
            "vessels/coaster-stability.toml",
            "--heel",
            "0:2:60",
            "--plot",
            "gz.svg",
        ],
    );
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("gz.svg: cannot write") && err.contains("unchanged"),
        "{err}"
    );
    one_line(&err);
    assert_eq!(
        std::fs::read(d.join("gz.svg")).unwrap(),
        old,
        "the old plot changed"
    );
    assert!(leftovers(d).is_empty(), "{:?}", leftovers(d));
}

#[test]
fn a_failed_export_writes_none_of_its_files() {
    let dir = vessels_copy();
    let d = dir.path();
    std::fs::create_dir(d.join("out")).unwrap();
    // The .hst and .frc fit under 10 kB; the tanker's .1 (47 kB) does not.
    let (code, err) = run_with_file_size_limit(
        d,
        10_000,
        &[
            "export",
            "vessels/tanker.toml",
            "--to",
            "wamit",
            "--out",
            "out/t",
        ],
    );
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("out/t.1: cannot write"), "{err}");
    assert_eq!(
        std::fs::read_dir(d.join("out")).unwrap().count(),
        0,
        "a partial set was left"
    );
}

#[test]
fn example_write_keeps_a_users_files_unless_forced_and_writes_all_or_none() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let (code, err) = run_in(d, &["example", "tanker", "--write", "ex"]);
    assert_eq!(code, Some(0), "{err}");
    let vessel = d.join("ex/tanker.toml");
    std::fs::write(&vessel, "# my edits\n").unwrap();
    let (code, err) = run_in(d, &["example", "tanker", "--write", "ex"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("exists; pass --force"), "{err}");
    one_line(&err);
    assert_eq!(std::fs::read_to_string(&vessel).unwrap(), "# my edits\n");
    let (code, err) = run_in(d, &["example", "tanker", "--write", "ex", "--force"]);
    assert_eq!(code, Some(0), "{err}");
    assert_ne!(std::fs::read_to_string(&vessel).unwrap(), "# my edits\n");
    // Into a file system that fills: no data file cut short beside whole ones.
    let (code, err) = run_with_file_size_limit(d, 10_000, &["example", "tanker", "--write", "cut"]);
    assert_eq!(code, Some(2), "{err}");
    let written: Vec<PathBuf> = walk(&d.join("cut"));
    assert!(written.is_empty(), "partial files: {written:?}");
}

fn walk(dir: &Path) -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut files = Vec::new();
    for e in entries {
        let p = e.unwrap().path();
        if p.is_dir() {
            files.extend(walk(&p));
        } else {
            files.push(p);
        }
    }
    files
}

/// A real full disk where this test may mount one (root, as CI runs): the
/// plot over an old one fails with ENOSPC and the old plot is kept.
#[test]
fn on_a_full_tmpfs_the_old_plot_is_kept() {
    let dir = vessels_copy();
    let d = dir.path();
    let mount = d.join("small");
    std::fs::create_dir(&mount).unwrap();
    let mounted = Command::new("mount")
        .args(["-t", "tmpfs", "-o", "size=1m", "tmpfs"])
        .arg(&mount)
        .output()
        .is_ok_and(|o| o.status.success());
    if !mounted {
        eprintln!("not root: the RLIMIT_FSIZE tests above stand for the full disk");
        return;
    }
    let result = std::panic::catch_unwind(|| {
        let plot = mount.join("gz.svg");
        let (code, err) = run_in(
            d,
            &[
                "stability",
                "vessels/coaster-stability.toml",
                "--plot",
                plot.to_str().unwrap(),
            ],
        );
        assert!(code == Some(0) || code == Some(1), "{err}");
        let old = std::fs::read(&plot).unwrap();
        // Fill what is left.
        let filler = vec![7u8; 1 << 20];
        let _ = std::fs::write(mount.join("filler"), &filler);
        let (code, err) = run_in(
            d,
            &[
                "stability",
                "vessels/coaster-stability.toml",
                "--heel",
                "0:2:60",
                "--plot",
                plot.to_str().unwrap(),
            ],
        );
        assert_eq!(code, Some(2), "{err}");
        assert!(err.contains("No space left"), "{err}");
        assert_eq!(std::fs::read(&plot).unwrap(), old);
        assert!(leftovers(&mount).is_empty());
    });
    let _ = Command::new("umount").arg(&mount).status();
    if let Err(e) = result {
        std::panic::resume_unwind(e);
    }
}

/// Runs hydro with its work bounded by processor time (RLIMIT_CPU, as
/// every bounded run in the tests) and a hang guard: a run blocked on a
/// FIFO takes no processor time for that limit to stop, so a run still
/// going after `seconds` is killed and fails the test instead of hanging
/// it. The guard is a bound on waiting, far above any run here, not a
/// measure of speed: no test asserts how long a run took.
fn run_bounded(dir: &Path, args: &[&std::ffi::OsStr], seconds: u64) -> (Option<i32>, String) {
    let start = Instant::now();
    let mut child = common::bounded_command(&[], common::CPU_SECONDS)
        .current_dir(dir)
        .args(args)
        .stdin(std::process::Stdio::null())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let mut err = String::new();
            std::io::Read::read_to_string(child.stderr.as_mut().unwrap(), &mut err).unwrap();
            return (status.code(), err);
        }
        if start.elapsed() > Duration::from_secs(seconds) {
            child.kill().unwrap();
            panic!("hydro {args:?} still waiting after {seconds} s: a read that never ends");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn os(args: &[&str]) -> Vec<std::ffi::OsString> {
    args.iter().map(|a| a.into()).collect()
}

fn run_refs(dir: &Path, args: &[std::ffi::OsString], seconds: u64) -> (Option<i32>, String) {
    let refs: Vec<&std::ffi::OsStr> = args.iter().map(|a| a.as_os_str()).collect();
    run_bounded(dir, &refs, seconds)
}

#[test]
fn devices_as_inputs_are_refused_or_read_with_a_bound() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for (name, device) in [("zero.toml", "/dev/zero"), ("random.toml", "/dev/urandom")] {
        std::os::unix::fs::symlink(device, d.join(name)).unwrap();
        let (code, err) = run_refs(d, &os(&["periods", name]), 600);
        assert_eq!(code, Some(2), "{name}: {err}");
        assert!(
            err.contains(name) && err.contains("more than the 4 MiB"),
            "{err}"
        );
        one_line(&err);
    }
    // A mesh is read at offsets: a device is refused at once.
    for name in ["zero.gdf", "zero.stl"] {
        std::os::unix::fs::symlink("/dev/zero", d.join(name)).unwrap();
        let (code, err) = run_refs(d, &os(&["hull", name]), 600);
        assert_eq!(code, Some(2), "{err}");
        assert!(err.contains("not a regular file"), "{err}");
    }
    // Standard input endless: bounded too.
    let out = hydro()
        .args(["periods", "-"])
        .stdin(std::fs::File::open("/dev/zero").unwrap())
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("<stdin>") && err.contains("more than the 4 MiB"),
        "{err}"
    );
}

#[test]
fn a_fifo_with_no_writer_ends_the_run() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for name in ["vessel.toml", "hull.gdf", "hull.stl"] {
        let status = Command::new("mkfifo").arg(d.join(name)).status().unwrap();
        assert!(status.success());
    }
    let (code, err) = run_refs(d, &os(&["periods", "vessel.toml"]), 600);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("vessel.toml") && err.contains("named pipe"),
        "{err}"
    );
    for mesh in ["hull.gdf", "hull.stl"] {
        let (code, err) = run_refs(d, &os(&["hull", mesh]), 600);
        assert_eq!(code, Some(2), "{err}");
        assert!(err.contains("not a regular file"), "{err}");
    }
    // With a writer, a vessel file through a FIFO reads as the file does.
    let fifo = d.join("vessel.toml");
    let text = std::fs::read("vessels/box-barge.toml").unwrap();
    let writer = std::thread::spawn(move || std::fs::write(fifo, text).unwrap());
    let out = hydro()
        .current_dir(d)
        .args(["gm", "vessel.toml", "--format", "json"])
        .output()
        .unwrap();
    writer.join().unwrap();
    let direct = hydro()
        .args(["gm", "vessels/box-barge.toml", "--format", "json"])
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(out.stdout, direct.stdout);
}

#[test]
fn huge_size_claims_are_refused_before_anything_is_allocated() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // A sparse binary STL whose count of 10⁸ triangles matches its length.
    sparse_binary_stl(&d.join("sparse.stl"), 100_000_000);
    let (code, err) = run_refs(d, &os(&["hull", "sparse.stl"]), 600);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("sparse.stl") && err.contains("MiB allowed for a mesh file"),
        "{err}"
    );
    one_line(&err);
    // A one-line TOML vessel of 5 MB: refused before the parser sees it.
    let line = format!("name = \"{}\"\n", "x".repeat(5 << 20));
    std::fs::write(d.join("long.toml"), line).unwrap();
    let (code, err) = run_refs(d, &os(&["periods", "long.toml"]), 600);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("long.toml") && err.contains("HYDRO_MAX_INPUT_MIB"),
        "{err}"
    );
    // The variable lowers (and raises) every bound.
    let small = std::fs::read("vessels/box-barge.toml").unwrap();
    let mut padded = small.clone();
    padded.extend(std::iter::repeat_n(b'#', 1 << 20));
    std::fs::write(d.join("padded.toml"), &padded).unwrap();
    let out = hydro()
        .current_dir(d)
        .env("HYDRO_MAX_INPUT_MIB", "1")
        .args(["gm", "padded.toml"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("more than the 1 MiB"), "{err}");
}

#[test]
fn a_mesh_the_machine_cannot_hold_is_refused_up_front() {
    // A sparse binary STL of 4·10⁷ triangles (2 GB, within the mesh size
    // limit) read with 1.5 GB of address space (RLIMIT_AS): the memory a
    // mesh of 1.2·10⁸ points takes is asked for before any is used, and
    // refused: exit 2 naming the file, not an abort halfway.
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    sparse_binary_stl(&d.join("sparse.stl"), 40_000_000);
    let (code, err) = run_with_limit(d, libc::RLIMIT_AS, 1_500_000_000, &["hull", "sparse.stl"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("sparse.stl") && err.contains("120000000 corner points needs about 7.7 GB"),
        "{err}"
    );
    one_line(&err);
}
