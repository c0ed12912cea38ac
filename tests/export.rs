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

/// The same about a point (`--about`), replacing an earlier export.
fn export_wamit_about(
    vessel: &str,
    prefix: &str,
    about: &str,
) -> (Option<i32>, serde_json::Value, String) {
    hydro(&[
        "export", vessel, "--to", "wamit", "--out", prefix, "--about", about, "--force",
    ])
}

/// Every number of two reports equal to `rel` relative, or within `rel`/100
/// of the report's largest (at 1e-12: the writer's zeroing of round-off
/// below 1e-14 of a matrix's largest entry; a mode's share of a DOF that
/// round-off alone moves is itself round-off).
fn assert_within(
    what: &str,
    a: &serde_json::Value,
    b: &serde_json::Value,
    skip: &[&str],
    rel: f64,
) {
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
        let ok =
            (u - w).abs() <= rel * u.abs().max(w.abs()) || (u - w).abs() <= rel / 100.0 * scale;
        assert!(ok, "{what}{p}: {u} vs {w}");
    }
}

#[test]
fn read_export_read_is_the_identity_on_every_shipped_vessel() {
    // Written about CO, and about a point off every plane (`--about`: the
    // files about it, read back to CO): the same numbers (1e-12 about CO;
    // 1e-9 about the point, whose transport's round-off is larger).
    let dir = tempfile::tempdir().unwrap();
    // [about CO, about the point]
    let (mut exported, mut with_excitation) = ([0, 0], [0, 0]);
    for entry in std::fs::read_dir("vessels").unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let name = path.file_stem().unwrap().to_str().unwrap().to_string();
        let vessel = path.to_str().unwrap();
        for (about, rel) in [("co", 1e-12), ("12.5,-3,4", 1e-9)] {
            let prefix = dir.path().join(format!("{name}-{}", about.len()));
            match round_trip(&name, vessel, &prefix, about, rel) {
                RoundTrip::Refused => break,
                RoundTrip::NoRunLog => {}
                RoundTrip::NoExcitation => exported[(about != "co") as usize] += 1,
                RoundTrip::WithExcitation => {
                    exported[(about != "co") as usize] += 1;
                    with_excitation[(about != "co") as usize] += 1;
                }
            }
        }
    }
    assert!(exported[0] >= 14, "{exported:?}");
    assert!(exported[1] >= 9, "{exported:?}");
    assert!(with_excitation[0] >= 8, "{with_excitation:?}");
    assert!(with_excitation[1] >= 8, "{with_excitation:?}");
}

enum RoundTrip {
    /// A loading condition for `hydro stability`: not exported.
    Refused,
    /// About a point off CO without A(ω) to log: refused, nothing written.
    NoRunLog,
    NoExcitation,
    WithExcitation,
}

/// `vessel` exported about `about` to `prefix` and read back: every number
/// of `restoring`, `gm`, `periods`, `rao` and `motions` the original's to
/// `rel`.
fn round_trip(name: &str, vessel: &str, prefix: &Path, about: &str, rel: f64) -> RoundTrip {
    let (code, _, err) = export_wamit_about(vessel, prefix.to_str().unwrap(), about);
    let name = &format!("{name} --about {about}");
    let text = std::fs::read_to_string(vessel).unwrap();
    if text.contains("[lightship]") {
        // A loading condition for `hydro stability` has no [gravity].
        assert_eq!(code, Some(2), "{name}: {err}");
        assert!(err.contains("hydro stability"), "{name}: {err}");
        return RoundTrip::Refused;
    }
    if about != "co" && code == Some(2) {
        assert!(
            err.contains("--about: only the run log (.out) states the point"),
            "{name}: {err}"
        );
        assert!(!prefix.with_extension("toml").exists(), "{name}: written");
        return RoundTrip::NoRunLog;
    }
    assert_eq!(code, Some(0), "{name}: {err}");
    let back = format!("{}.toml", prefix.display());
    // Nothing is skipped (issue 20): the tanks, loads, ballast and a
    // constant added mass travel in the companion file. A file of several
    // loading conditions exports its first: the report of one condition
    // has no `draft_m` (the condition chosen) to print.
    // About the point, the shares of DOFs in a mode are skipped: where two
    // periods coincide (a sphere's roll and pitch) the pair's mode shapes
    // are any in their plane, and the transport's round-off turns them.
    let skip: &[&str] = if about == "co" {
        &["draft_m"]
    } else {
        &["draft_m", "_share"]
    };
    for command in ["restoring", "gm", "periods"] {
        let (ca, a, ea) = hydro(&[command, vessel, "--format", "json"]);
        let (cb, b, eb) = hydro(&[command, &back, "--format", "json"]);
        if ca == Some(0) || ca == Some(1) {
            assert!(cb == Some(0) || cb == Some(1), "{name} {command}: {eb}");
            assert_within(&format!("{name} {command}"), &a, &b, skip, rel);
        } else {
            // What the original cannot do, the export cannot either.
            assert_eq!(cb, ca, "{name} {command}: {ea} / {eb}");
        }
    }
    // Issue 33: the excitation travels too (the .3), so RAOs and motions
    // on the export equal the original's (1e-9 relative; a phase of a
    // DOF whose amplitude is round-off is skipped).
    let (ca, a, ea) = hydro(&["rao", vessel, "--format", "json", "-q"]);
    let (cb, b, eb) = hydro(&["rao", &back, "--format", "json", "-q"]);
    assert_eq!(ca, cb, "{name} rao: {ea} / {eb}");
    if ca != Some(0) {
        return RoundTrip::NoExcitation;
    }
    assert_same_raos(&format!("{name} rao"), &a, &b);
    let heading = format!("{}", a["rows"][0]["heading_deg"].as_f64().unwrap());
    let motions = |v: &str| {
        hydro(&[
            "motions",
            v,
            "--type",
            "jonswap",
            "--hs",
            "3",
            "--tp",
            "9",
            "--heading",
            &heading,
            "--format",
            "json",
            "-q",
        ])
    };
    let ((ca, a, ea), (cb, b, eb)) = (motions(vessel), motions(&back));
    assert_eq!(ca, Some(0), "{name} motions: {ea}");
    assert_eq!(cb, Some(0), "{name} motions: {eb}");
    // The zero-crossing period and most probable maximum of a DOF that
    // does not move (a sphere's sway in head seas: round-off; about a point
    // off the centre plane, a round-off that is not exactly 0, so that they
    // are printed) are ratios of round-off.
    let still: Vec<String> = ["surge", "sway", "heave", "roll", "pitch", "yaw"]
        .iter()
        .filter(|dof| {
            let unit = if ["roll", "pitch", "yaw"].contains(dof) {
                "deg"
            } else {
                "m"
            };
            let rms = |d: &str| a["summary"][format!("{d}_rms_{unit}")].as_f64().unwrap();
            let largest = ["surge", "sway", "heave", "roll", "pitch", "yaw"]
                .iter()
                .filter(|d| (["roll", "pitch", "yaw"].contains(d)) == (unit == "deg"))
                .map(|d| rms(d))
                .fold(0.0, f64::max);
            rms(dof) <= 1e-6 * largest
        })
        .flat_map(|dof| [format!("{dof}_Tz_s"), format!("{dof}_mpm_")])
        .collect();
    let mut skip: Vec<&str> = still.iter().map(String::as_str).collect();
    skip.push("draft_m");
    assert_within(&format!("{name} motions"), &a, &b, &skip, 1e-9);
    RoundTrip::WithExcitation
}

/// Two `rao` reports equal: every amplitude to 1e-9 relative (or 1e-12 of
/// the largest of its unit: a sphere's sway in head seas is round-off),
/// every phase of an amplitude above 1e-6 of that largest to 1e-6°.
fn assert_same_raos(what: &str, a: &serde_json::Value, b: &serde_json::Value) {
    let (ra, rb) = (a["rows"].as_array().unwrap(), b["rows"].as_array().unwrap());
    assert_eq!(ra.len(), rb.len(), "{what}: rows");
    let keys: Vec<String> = ra[0].as_object().unwrap().keys().cloned().collect();
    let largest_of = |unit: &str| {
        keys.iter()
            .filter(|k| k.ends_with(unit))
            .flat_map(|k| ra.iter().map(move |r| r[k].as_f64().unwrap().abs()))
            .fold(0.0, f64::max)
    };
    for key in keys.iter().filter(|k| !k.ends_with("_phase_deg")) {
        let unit = if key.ends_with("_m_per_m") {
            "_m_per_m"
        } else {
            "_deg_per_m"
        };
        let largest = largest_of(unit);
        let phase = key.split('_').next().unwrap().to_string() + "_phase_deg";
        for (x, y) in ra.iter().zip(rb) {
            let (u, w) = (x[key].as_f64().unwrap(), y[key].as_f64().unwrap());
            assert!(
                (u - w).abs() <= 1e-9 * u.abs().max(w.abs()) || (u - w).abs() <= 1e-12 * largest,
                "{what} {key}: {u} vs {w}"
            );
            if x.get(&phase).is_some() && u.abs() > 1e-6 * largest {
                let (p, q) = (x[&phase].as_f64().unwrap(), y[&phase].as_f64().unwrap());
                let d = (p - q + 540.0).rem_euclid(360.0) - 180.0;
                assert!(d.abs() < 1e-6, "{what} {phase}: {p} vs {q}");
            }
        }
    }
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

/// (I, J) → (A, B) of one period.
type PeriodCoefficients = std::collections::HashMap<(usize, usize), (f64, f64)>;

/// A WAMIT `.out` read the way WEC-Sim's BEMIO `readWAMIT` reads one, written
/// here from its description: blank lines dropped; values found by their
/// labels; after each `Wave period` line, three lines (rule, block title,
/// column heads), then rows `I J A [B]` until a line of asterisks.
#[derive(Debug, Default)]
struct BemioRun {
    g: f64,
    /// XBODY, YBODY, ZBODY.
    origin: [f64; 3],
    volumes: Vec<f64>,
    /// Relative to the body origin, WAMIT axes.
    centre_of_buoyancy: Vec<f64>,
    c33: f64,
    c44: f64,
    c55: f64,
    a_zero_frequency: std::collections::HashMap<(usize, usize), f64>,
    a_infinite_frequency: std::collections::HashMap<(usize, usize), f64>,
    /// (period, (I, J) → (A, B)).
    periods: Vec<(f64, PeriodCoefficients)>,
}

fn numbers_after(line: &str, label: &str) -> Vec<f64> {
    let rest = &line[line.find(label).unwrap() + label.len()..];
    rest.split_whitespace()
        .map_while(|t| t.parse().ok())
        .collect()
}

fn read_like_bemio(path: &Path) -> BemioRun {
    let text = std::fs::read_to_string(path).unwrap();
    let raw: Vec<&str> = text.lines().filter(|l| !l.trim().is_empty()).collect();
    let mut run = BemioRun::default();
    for (n, line) in raw.iter().enumerate() {
        if line.contains("Gravity:") {
            run.g = numbers_after(line, "Gravity:")[0];
        }
        if line.contains("XBODY =") {
            let t: Vec<&str> = line.split_whitespace().collect();
            run.origin = [
                t[2].parse().unwrap(),
                t[5].parse().unwrap(),
                t[8].parse().unwrap(),
            ];
        }
        if line.contains("Volumes (VOLX,VOLY,VOLZ):") {
            run.volumes = numbers_after(line, ":");
        }
        if line.contains("Center of Buoyancy (Xb,Yb,Zb):") {
            run.centre_of_buoyancy = numbers_after(line, "(Xb,Yb,Zb):");
        }
        if line.contains("Hydrostatic and gravitational") {
            run.c33 = numbers_after(raw[n + 1], "C(3,5):")[0];
            run.c44 = numbers_after(raw[n + 2], "C(4,6):")[0];
            run.c55 = numbers_after(raw[n + 3], "C(5,6):")[0];
        }
        if line.contains("Wave period") {
            let mut rows = std::collections::HashMap::new();
            let mut i = n + 4;
            while !raw[i].contains("*****") && !raw[i].contains("EXCITING FORCES") {
                let t: Vec<f64> = raw[i]
                    .split_whitespace()
                    .map(|s| s.parse().unwrap())
                    .collect();
                rows.insert(
                    (t[0] as usize, t[1] as usize),
                    (t[2], t.get(3).copied().unwrap_or(0.0)),
                );
                i += 1;
            }
            let a_only = || rows.iter().map(|(&k, &(a, _))| (k, a)).collect();
            if line.contains("Wave period = infinite") {
                run.a_zero_frequency = a_only();
            } else if line.contains("Wave period = zero") {
                run.a_infinite_frequency = a_only();
            } else {
                let period = numbers_after(line, "Wave period (sec) =")[0];
                run.periods.push((period, rows));
            }
        }
    }
    run
}

fn close(what: &str, ours: f64, theirs: f64, rel: f64, abs: f64) {
    assert!(
        (ours - theirs).abs() <= rel * theirs.abs() + abs,
        "{what}: exported {ours}, WAMIT's {theirs}"
    );
}

#[test]
fn exported_run_log_reads_as_bemio_reads_wamits_own() {
    // The semi-submersible (body origin at CO) and the WEC-Sim sphere (body
    // origin 2 m under CO, moved to CO by the reader): the `.out` hydro
    // writes, read BEMIO's way, states what WAMIT's own `.out` of the run
    // states, to the digits WAMIT printed (5 to 7: rel 1e-4 on the header,
    // 2e-6 on the coefficients, which the `.1` holds to 7 digits). The
    // sphere is exported about CO (the translations compare) and with
    // `--about 0,0,2` about WAMIT's own origin, where every coefficient and
    // C44, C55 compare too.
    let dir = tempfile::tempdir().unwrap();
    for (vessel, own, body_origin_z, about) in [
        (
            "vessels/semisub.toml",
            "vessels/mss/semisub/semisub.out",
            0.0,
            "co",
        ),
        (
            "vessels/sphere-wamit.toml",
            "vessels/wecsim/sphere-wamit/sphere.out",
            -2.0,
            "co",
        ),
        (
            "vessels/sphere-wamit.toml",
            "vessels/wecsim/sphere-wamit/sphere.out",
            -2.0,
            "0,0,2",
        ),
    ] {
        let prefix = dir.path().join("run");
        let (code, _, err) = export_wamit_about(vessel, prefix.to_str().unwrap(), about);
        assert_eq!(code, Some(0), "{vessel}: {err}");
        let ours = read_like_bemio(&dir.path().join("run.out"));
        let theirs = read_like_bemio(Path::new(own));
        assert_eq!(theirs.origin[2], body_origin_z, "{own}");
        let same_origin = about != "co" || body_origin_z == 0.0;
        let ours_origin_z = if about == "co" { 0.0 } else { body_origin_z };
        assert_eq!(
            ours.origin,
            [0.0, 0.0, ours_origin_z],
            "{vessel} --about {about}: the .out's XBODY"
        );
        let vessel = &format!("{vessel} --about {about}");
        close(vessel, ours.g, theirs.g, 1e-12, 0.0);
        let mean = theirs.volumes.iter().sum::<f64>() / 3.0;
        for v in &ours.volumes {
            close(&format!("{vessel} volume"), *v, mean, 1e-6, 0.0);
        }
        // Global z of B: the origin's z plus B's z from it (as BEMIO
        // takes it: cb = XBODY + the .out's CB).
        close(
            &format!("{vessel} z_B"),
            ours.origin[2] + ours.centre_of_buoyancy[2],
            theirs.origin[2] + theirs.centre_of_buoyancy[2],
            1e-5,
            1e-5,
        );
        close(&format!("{vessel} C33"), ours.c33, theirs.c33, 1e-4, 0.0);
        if same_origin {
            close(&format!("{vessel} C44"), ours.c44, theirs.c44, 1e-4, 0.0);
            close(&format!("{vessel} C55"), ours.c55, theirs.c55, 1e-4, 0.0);
        }
        // The same periods and, per period, the same coefficients: all 36
        // about the same origin, the translations' else.
        assert!(!theirs.periods.is_empty(), "{own}");
        assert_eq!(ours.periods.len(), theirs.periods.len(), "{vessel}");
        let compared = |i: usize, j: usize| same_origin || (i <= 3 && j <= 3);
        let scale = |m: &std::collections::HashMap<(usize, usize), f64>| {
            m.values().fold(0.0_f64, |s, v| s.max(v.abs()))
        };
        for (a, b) in [
            (&ours.a_zero_frequency, &theirs.a_zero_frequency),
            (&ours.a_infinite_frequency, &theirs.a_infinite_frequency),
        ] {
            assert!(!b.is_empty(), "{own}");
            for (&(i, j), &v) in b.iter().filter(|((i, j), _)| compared(*i, *j)) {
                let got = a.get(&(i, j)).copied().unwrap_or(0.0);
                close(&format!("{vessel} A{i}{j}"), got, v, 2e-6, 1e-9 * scale(b));
            }
        }
        for (period, rows) in &theirs.periods {
            let (_, mine) = ours
                .periods
                .iter()
                .find(|(p, _)| (p / period - 1.0).abs() < 1e-6)
                .unwrap_or_else(|| panic!("{vessel}: period {period} s not exported"));
            let biggest = rows
                .values()
                .fold(0.0_f64, |s, v| s.max(v.0.abs()).max(v.1.abs()));
            for (&(i, j), &(a, b)) in rows.iter().filter(|((i, j), _)| compared(*i, *j)) {
                let (ga, gb) = mine.get(&(i, j)).copied().unwrap_or((0.0, 0.0));
                close(
                    &format!("{vessel} T {period} A{i}{j}"),
                    ga,
                    a,
                    2e-6,
                    1e-9 * biggest,
                );
                close(
                    &format!("{vessel} T {period} B{i}{j}"),
                    gb,
                    b,
                    2e-6,
                    1e-9 * biggest,
                );
            }
        }
    }
}

#[test]
fn exported_coefficient_file_is_the_runs_own_row_for_row() {
    // The tanker's .1 read, exported and written again: every (PER, I, J) of
    // WAMIT's file, the ω = 0 (PER = −1) and ω = ∞ (PER = 0) rows included,
    // has the same Ā and B̄ in the exported file, read here with a plain split
    // (to 1e-12: the dimensional scaling undone; zeros may be left out).
    let dir = tempfile::tempdir().unwrap();
    let prefix = dir.path().join("tanker");
    let (code, _, err) = export_wamit("vessels/tanker.toml", prefix.to_str().unwrap());
    assert_eq!(code, Some(0), "{err}");
    let rows = |path: &Path| -> std::collections::HashMap<(i64, usize, usize), (f64, f64)> {
        std::fs::read_to_string(path)
            .unwrap()
            .lines()
            .filter_map(|l| {
                let t: Vec<f64> = l
                    .split_whitespace()
                    .map(|s| s.parse().ok())
                    .collect::<Option<_>>()?;
                let key = ((t[0] * 1e6).round() as i64, t[1] as usize, t[2] as usize);
                Some((key, (t[3], t.get(4).copied().unwrap_or(0.0))))
            })
            .collect()
    };
    let (ours, theirs) = (
        rows(&dir.path().join("tanker.1")),
        rows(Path::new("vessels/mss/tanker/tanker.1")),
    );
    assert!(theirs.keys().any(|k| k.0 == 0) && theirs.keys().any(|k| k.0 == -1_000_000));
    for (key, &(a, b)) in &theirs {
        let (ga, gb) = ours.get(key).copied().unwrap_or((0.0, 0.0));
        assert!((ga - a).abs() <= 1e-12 * a.abs(), "{key:?}: A {ga} vs {a}");
        assert!((gb - b).abs() <= 1e-12 * b.abs(), "{key:?}: B {gb} vs {b}");
    }
    assert!(
        ours.keys().all(|k| theirs.contains_key(k)),
        "no rows of our own"
    );
}

#[test]
fn an_export_reads_only_the_files_it_wrote() {
    // Issue 33: a stale .3 of another vessel beside an export is never
    // picked up. The box barge has added mass but no excitation: exported
    // over an earlier export of the tanker (whose .3 stays in the folder),
    // `rao` on it says there is no excitation instead of using the
    // tanker's.
    let dir = tempfile::tempdir().unwrap();
    let prefix = dir.path().join("t");
    let prefix = prefix.to_str().unwrap();
    let (code, _, err) = export_wamit("vessels/tanker.toml", prefix);
    assert_eq!(code, Some(0), "{err}");
    let three = format!("{prefix}.3");
    assert!(Path::new(&three).exists());
    let (code, _, err) = export_wamit("vessels/barge-drafts.toml", prefix);
    assert_eq!(code, Some(0), "{err}");
    let companion = format!("{prefix}.toml");
    let (code, _, err) = hydro(&["rao", &companion]);
    if Path::new(&three).exists()
        && !std::fs::read_to_string(&companion)
            .unwrap()
            .contains("\"t.3\"")
    {
        assert_eq!(code, Some(2), "{err}");
        assert!(err.contains("no wave excitation"), "{err}");
    } else {
        // The barge's own excitation was exported: its RAOs, not the tanker's.
        assert_eq!(code, Some(0), "{err}");
        let (_, own, _) = hydro(&["rao", "vessels/barge-drafts.toml", "--format", "json", "-q"]);
        let (_, back, _) = hydro(&["rao", &companion, "--format", "json", "-q"]);
        assert_same_raos("barge-drafts", &own, &back);
    }
    // A box barge without excitation, over the tanker's export: no .3
    // listed, the tanker's one left unread.
    let (code, _, err) = export_wamit("vessels/box-barge.toml", prefix);
    assert_eq!(code, Some(0), "{err}");
    assert!(Path::new(&three).exists());
    let (code, _, err) = hydro(&["rao", &companion]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("no wave excitation") && err.contains("not among the files"),
        "{err}"
    );
}

#[test]
fn an_export_replaces_only_what_an_export_wrote() {
    // Issue 33: `--out tanker` beside the user's own tanker.toml refuses,
    // naming it, and writes nothing; --force replaces it; an earlier
    // export's files are replaced without a word.
    let dir = tempfile::tempdir().unwrap();
    let own = dir.path().join("tanker.toml");
    std::fs::write(&own, "name = \"my notes\"\n").unwrap();
    let prefix = dir.path().join("tanker");
    let prefix = prefix.to_str().unwrap();
    let (code, _, err) = export_wamit("vessels/tanker.toml", prefix);
    assert_eq!(code, Some(2), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(
        err.contains("tanker.toml exists") && err.contains("--force"),
        "{err}"
    );
    assert_eq!(
        std::fs::read_to_string(&own).unwrap(),
        "name = \"my notes\"\n"
    );
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        1,
        "nothing written"
    );
    let (code, _, err) = hydro(&[
        "export",
        "vessels/tanker.toml",
        "--to",
        "wamit",
        "--out",
        prefix,
        "--force",
    ]);
    assert_eq!(code, Some(0), "{err}");
    assert!(
        std::fs::read_to_string(&own)
            .unwrap()
            .starts_with("# Written by `hydro export")
    );
    // Its own export again, and another vessel's over it: replaced.
    for vessel in ["vessels/tanker.toml", "vessels/semisub.toml"] {
        let (code, _, err) = export_wamit(vessel, prefix);
        assert_eq!(code, Some(0), "{vessel}: {err}");
    }
    // A file of the export's names the earlier export did not write (a .3
    // when the earlier had none) is the user's: refused.
    let dir = tempfile::tempdir().unwrap();
    let prefix = dir.path().join("b");
    let prefix = prefix.to_str().unwrap();
    let (code, _, err) = export_wamit("vessels/box-barge.toml", prefix);
    assert_eq!(code, Some(0), "{err}");
    std::fs::write(format!("{prefix}.3"), "mine\n").unwrap();
    let (code, _, err) = export_wamit("vessels/tanker.toml", prefix);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("b.3 exists"), "{err}");
    assert_eq!(
        std::fs::read_to_string(format!("{prefix}.3")).unwrap(),
        "mine\n"
    );
}
