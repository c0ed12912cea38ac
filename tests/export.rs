//! `hydro export --to wamit` (issue 11): read → export → read is the identity
//! on every shipped vessel (to the printed round-trip digits), and the `.hst`
//! written from the tanker's hull mesh is the tanker's own WAMIT `.hst` within
//! the mesh tolerances.

mod common;

use std::path::Path;

use common::hydro_run as hydro;

/// `hydro export VESSEL --to wamit --out PREFIX`: exit code, JSON, stderr.
fn export_wamit(vessel: &str, prefix: &str) -> (Option<i32>, serde_json::Value, String) {
    hydro(&["export", vessel, "--to", "wamit", "--out", prefix])
}

/// Every number of two reports equal to `rel` relative, or within `abs` (the
/// writer's zeroing of round-off below 1e-14 of a matrix's largest entry).
fn assert_same(what: &str, a: &serde_json::Value, b: &serde_json::Value, skip: &[&str]) {
    let (x, y) = (common::json_numbers(a), common::json_numbers(b));
    let keep = |v: Vec<(String, f64)>| -> Vec<(String, f64)> {
        v.into_iter()
            .filter(|(p, _)| !skip.iter().any(|s| p.contains(s)))
            .collect()
    };
    let (x, y) = (keep(x), keep(y));
    assert_eq!(
        x.iter().map(|p| &p.0).collect::<Vec<_>>(),
        y.iter().map(|p| &p.0).collect::<Vec<_>>(),
        "{what}: different fields"
    );
    let scale = x.iter().map(|p| p.1.abs()).fold(0.0, f64::max);
    for ((p, u), (_, w)) in x.iter().zip(&y) {
        let ok = (u - w).abs() <= 1e-12 * u.abs().max(w.abs()) || (u - w).abs() <= 1e-14 * scale;
        assert!(ok, "{what}{p}: {u} vs {w}");
    }
}

#[test]
fn read_export_read_is_the_identity_on_every_shipped_vessel() {
    let dir = tempfile::tempdir().unwrap();
    let mut exported = 0;
    for entry in std::fs::read_dir("vessels").unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let name = path.file_stem().unwrap().to_str().unwrap().to_string();
        let vessel = path.to_str().unwrap();
        let prefix = dir.path().join(&name);
        let (code, _, err) = export_wamit(vessel, prefix.to_str().unwrap());
        let text = std::fs::read_to_string(&path).unwrap();
        if text.contains("[lightship]") {
            // A loading condition for `hydro stability` has no [gravity].
            assert_eq!(code, Some(2), "{name}: {err}");
            assert!(err.contains("hydro stability"), "{name}: {err}");
            continue;
        }
        assert_eq!(code, Some(0), "{name}: {err}");
        exported += 1;
        let back = format!("{}.toml", prefix.display());
        // Nothing is skipped (issue 20): the tanks, loads, ballast and a
        // constant added mass travel in the companion file. A file of several
        // loading conditions exports its first: the report of one condition
        // has no `draft_m` (the condition chosen) to print.
        let skip: &[&str] = &["draft_m"];
        for command in ["restoring", "gm", "periods"] {
            let (ca, a, ea) = hydro(&[command, vessel, "--format", "json"]);
            let (cb, b, eb) = hydro(&[command, &back, "--format", "json"]);
            if ca == Some(0) || ca == Some(1) {
                assert!(cb == Some(0) || cb == Some(1), "{name} {command}: {eb}");
                assert_same(&format!("{name} {command}"), &a, &b, skip);
            } else {
                // What the original cannot do, the export cannot either.
                assert_eq!(cb, ca, "{name} {command}: {ea} / {eb}");
            }
        }
    }
    assert!(exported >= 14, "{exported}");
}

/// Non-dimensional (I, J) → C̄ of a `.hst`, read here with a plain split.
fn hst(path: &Path) -> std::collections::HashMap<(usize, usize), f64> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .filter_map(|l| {
            let t: Vec<&str> = l.split_whitespace().collect();
            Some((
                (t.first()?.parse().ok()?, t.get(1)?.parse().ok()?),
                t.get(2)?.parse().ok()?,
            ))
        })
        .collect()
}

#[test]
fn tanker_mesh_hst_is_the_wamit_runs_hst() {
    // The tanker's panels integrated one point a panel, as WAMIT does, with the
    // run's CG: C̄33, C̄35, C̄44, C̄55 of WAMIT's own .hst to 1e-4 (the mesh
    // tolerance of issue 5, where GM_T agreed to 1e-4). WAMIT's .hst also holds
    // C̄46 = 374.6 (the −ρ g ∇ x_b + m g x_g term of a body not quite in
    // equilibrium), 4e-4 of C̄44, which Fossen's G leaves out.
    let dir = tempfile::tempdir().unwrap();
    let mesh = std::fs::canonicalize("vessels/mss/tanker/tanker.gdf").unwrap();
    let text = std::fs::read_to_string("vessels/tanker-mesh.toml")
        .unwrap()
        .replace("mss/tanker/tanker.gdf", mesh.to_str().unwrap())
        .replace("quadrature = \"exact\"", "quadrature = \"wamit\"");
    let vessel = dir.path().join("tanker-mesh.toml");
    std::fs::write(&vessel, text).unwrap();
    let prefix = dir.path().join("tanker");
    let (code, _, err) = export_wamit(vessel.to_str().unwrap(), prefix.to_str().unwrap());
    assert_eq!(code, Some(0), "{err}");
    let ours = hst(&dir.path().join("tanker.hst"));
    let wamit = hst(Path::new("vessels/mss/tanker/tanker.hst"));
    for pair in [(3, 3), (3, 5), (5, 3), (4, 4), (5, 5)] {
        let (a, b) = (ours[&pair], wamit[&pair]);
        assert!((a / b - 1.0).abs() < 1e-4, "{pair:?}: {a} vs {b}");
    }
    // Every other entry small against the diagonal it couples.
    for (&(i, j), &v) in &ours {
        if [(3, 3), (3, 5), (5, 3), (4, 4), (5, 5)].contains(&(i, j)) {
            continue;
        }
        let scale = (ours[&(i, i)] * ours[&(j, j)]).abs().sqrt();
        assert!(v.abs() < 2e-4 * scale, "({i}, {j}) = {v}");
    }
}

#[test]
fn export_errors_name_the_place() {
    let (code, _, err) = export_wamit("vessels/tanker.toml", "/nonexistent-dir/t");
    assert_eq!(code, Some(2));
    assert!(
        err.contains(
            "/nonexistent-dir/t.hst: cannot write: the folder /nonexistent-dir does not exist"
        ),
        "{err}"
    );
    let (code, _, err) = hydro(&[
        "export",
        "vessels/tanker.toml",
        "--to",
        "aqwa",
        "--out",
        "x",
    ]);
    assert_eq!(code, Some(2));
    assert!(err.contains("wamit"), "{err}");
}

#[test]
fn an_exported_run_cut_short_is_refused() {
    // Issue 20: a `.1` cut at a period boundary (30 of its periods) read
    // back with exit 0; the companion's counts now show it is incomplete.
    let dir = tempfile::tempdir().unwrap();
    let prefix = dir.path().join("t");
    let (code, _, err) = export_wamit("vessels/tanker.toml", prefix.to_str().unwrap());
    assert_eq!(code, Some(0), "{err}");
    let one = dir.path().join("t.1");
    let text = std::fs::read_to_string(&one).unwrap();
    // Periods as WAMIT writes them: a run of rows with one first number.
    let mut periods: Vec<&str> = text
        .lines()
        .map(|l| l.split_whitespace().next().unwrap())
        .collect();
    periods.dedup();
    let companion = std::fs::read_to_string(dir.path().join("t.toml")).unwrap();
    assert!(
        companion.contains(&format!("periods_in_1 = {}", periods.len())),
        "{companion}"
    );
    assert!(
        companion.contains(&format!("rows_in_1 = {}", text.lines().count())),
        "{companion}"
    );
    let back = dir.path().join("t.toml");
    let (code, _, err) = hydro(&["periods", back.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{err}");
    let kept: Vec<&str> = text
        .lines()
        .filter(|l| periods[..30].contains(&l.split_whitespace().next().unwrap()))
        .collect();
    std::fs::write(&one, kept.join("\n") + "\n").unwrap();
    let (code, _, err) = hydro(&["periods", back.to_str().unwrap()]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("t.1 has")
            && err.contains("incomplete")
            && err.contains("t.toml: hydrodynamics.exported.rows_in_1"),
        "{err}"
    );
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
}
