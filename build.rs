//! Embeds the shipped vessels, scenarios and their data files (vessels/) so
//! that `hydro example NAME --write DIR` can write a runnable copy from an
//! installed binary, without the repository; and the commit and date the
//! binary is built from, for `hydro --version` (as cargo's own says them).

use std::fmt::Write;
use std::path::{Path, PathBuf};

fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .expect("vessels/ is readable")
        .map(|e| e.expect("a directory entry").path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            walk(&p, out);
        } else {
            out.push(p);
        }
    }
}

/// `git` run in the source tree, its output trimmed; `None` where there is
/// no git or no repository (a source archive).
fn git(args: &[&str]) -> Option<String> {
    let out = std::process::Command::new("git")
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .ok()?;
    let text = String::from_utf8(out.stdout).ok()?.trim().to_string();
    (out.status.success() && !text.is_empty()).then_some(text)
}

/// HYDRO_BUILD_COMMIT and HYDRO_BUILD_DATE: the commit's short hash and
/// its date, rebuilt when HEAD moves.
fn build_commit() {
    for watched in [".git/HEAD", ".git/refs/heads", ".git/packed-refs"] {
        println!("cargo:rerun-if-changed={watched}");
    }
    let commit =
        git(&["rev-parse", "--short=9", "HEAD"]).unwrap_or_else(|| "unknown commit".into());
    let date = git(&["log", "-1", "--format=%cs"]).unwrap_or_else(|| "unknown date".into());
    println!("cargo:rustc-env=HYDRO_BUILD_COMMIT={commit}");
    println!("cargo:rustc-env=HYDRO_BUILD_DATE={date}");
}

fn main() {
    build_commit();
    println!("cargo:rerun-if-changed=vessels");
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("vessels");
    let mut files = Vec::new();
    walk(&root, &mut files);
    let mut code = String::from(
        "/// Every file under vessels/, by its path there.\npub static SHIPPED: &[(&str, &[u8])] = &[\n",
    );
    for f in &files {
        let rel = f.strip_prefix(&root).expect("under vessels/");
        let rel = rel.to_str().expect("UTF-8 path").replace('\\', "/");
        writeln!(
            code,
            "    ({rel:?}, include_bytes!({:?})),",
            f.to_str().expect("UTF-8 path")
        )
        .unwrap();
    }
    code.push_str("];\n");
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR")).join("shipped.rs");
    std::fs::write(out, code).expect("OUT_DIR is writable");
}
