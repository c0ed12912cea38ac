//! `hydro stability` and `hydro cross-curves` as a user meets them: the shipped
//! closed hulls, exit codes as a CI gate, the output forms, and bad input
//! refused with one line naming the field (exit 2).

mod common;

use assert_cmd::Command;
use std::path::Path;

fn hydro() -> Command {
    Command::cargo_bin("hydro").unwrap()
}

fn run(args: &[&str]) -> (Option<i32>, String, String) {
    let out = hydro().args(args).output().unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn shipped_conditions_run_and_gate_ci_on_the_criteria() {
    // The coaster and the Wigley hull pass every criterion. The deck-cargo
    // barge's wide, shallow slack tank is where the Code's FSM sin φ/Δ
    // overstates the liquid's shift: by it her largest GZ lies below 25°
    // (2.2.3) and she fails (exit 1); with the liquid re-levelled (the
    // default) she passes.
    for (vessel, fsm, code) in [
        ("vessels/coaster-stability.toml", "shift", 0),
        ("vessels/wigley-stability.toml", "shift", 0),
        ("vessels/box-barge-stability.toml", "shift", 0),
        ("vessels/box-barge-stability.toml", "code", 1),
    ] {
        let (status, out, err) = run(&["stability", vessel, "--fsm", fsm, "--format", "json"]);
        assert_eq!(status, Some(code), "{vessel}: {err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        assert_eq!(v["passed"].as_bool(), Some(code == 0));
        let criteria = v["criteria"].as_array().unwrap();
        assert_eq!(criteria.len(), 8);
        let failed: Vec<&str> = criteria
            .iter()
            .filter(|c| c["pass"] == serde_json::Value::Bool(false))
            .map(|c| c["rule"].as_str().unwrap())
            .collect();
        if code == 1 {
            assert_eq!(failed, ["2.2.3"], "{vessel}");
        } else {
            assert!(failed.is_empty(), "{vessel}: {failed:?}");
        }
        // Keys carry units; the displacement is the sum of the condition's items.
        let s = &v["summary"];
        let items: f64 = v["condition"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|i| i["item"] != "total")
            .map(|i| i["mass_t"].as_f64().unwrap())
            .sum();
        assert!((s["displacement_t"].as_f64().unwrap() - items).abs() < 1e-9 * items);
        assert!(s["GM_corrected_m"].as_f64().unwrap() > 0.0);
        let curve = v["gz_curve"].as_array().unwrap();
        // 0–80° by 1°, and to windward for the weather criterion.
        assert!(curve.iter().any(|p| p["heel_deg"].as_f64().unwrap() < 0.0));
        assert_eq!(
            curve
                .iter()
                .filter(|p| p["heel_deg"].as_f64().unwrap() >= 0.0)
                .count(),
            81
        );
        // KN = GZ + KG sin φ, from the columns themselves.
        let kg = s["KG_m"].as_f64().unwrap();
        for p in curve {
            let (phi, gz, kn) = (
                p["heel_deg"].as_f64().unwrap().to_radians(),
                p["GZ_m"].as_f64().unwrap(),
                p["KN_m"].as_f64().unwrap(),
            );
            assert!((kn - gz - kg * phi.sin()).abs() < 1e-12);
        }
    }
}

#[test]
fn csv_is_the_gz_curve_and_the_plot_is_drawn() {
    let dir = tempfile::tempdir().unwrap();
    let plot = dir.path().join("gz.svg");
    let (status, out, err) = run(&[
        "stability",
        "vessels/coaster-stability.toml",
        "--heel",
        "0:5:60",
        "--format",
        "csv",
        "--plot",
        plot.to_str().unwrap(),
    ]);
    assert_eq!(status, Some(0), "{err}");
    let mut lines = out.lines();
    assert_eq!(
        lines.next(),
        Some("heel_deg,GZ_m,GZ_corrected_m,GZ_fsm_m,KN_m,sinkage_m,trim_deg")
    );
    assert!(lines.count() >= 13);
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(
        svg.contains("<svg") && svg.contains("area b"),
        "weather panel drawn"
    );
    // Only SVG.
    let (status, _, err) = run(&[
        "stability",
        "vessels/coaster-stability.toml",
        "--plot",
        "gz.png",
    ]);
    assert_eq!(status, Some(2));
    assert!(err.contains(".svg"), "{err}");
}

#[test]
fn cross_curves_of_the_box_follow_the_wall_sided_formula() {
    // 2000 t on the 60 × 16 m box: T = 2.0325 m, bilge emerges at 14.3°; with G
    // at the keel KN = sin φ (KB + BM (1 + ½ tan²φ)) up to there.
    let (status, out, err) = run(&[
        "cross-curves",
        "vessels/box-barge-stability.toml",
        "--displacements",
        "2000t",
        "--heel",
        "0:2:14",
        "--format",
        "json",
    ]);
    assert_eq!(status, Some(0), "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let t = 2000e3 / (1025.0 * 60.0 * 16.0);
    let (kb, bm) = (t / 2.0, 16.0f64.powi(2) / (12.0 * t));
    let heels = v["heel_deg"].as_array().unwrap();
    let kn = v["curves"][0]["KN_m"].as_array().unwrap();
    for (h, k) in heels.iter().zip(kn) {
        let phi = h.as_f64().unwrap().to_radians();
        let expected = phi.sin() * (kb + bm * (1.0 + 0.5 * phi.tan().powi(2)));
        assert!(
            (k.as_f64().unwrap() - expected).abs() < 1e-9,
            "{h}: {k} vs {expected}"
        );
    }
}

/// A copy of a shipped condition with one text replacement, next to its mesh.
fn mutated(replace: &str, with: &str) -> (tempfile::TempDir, std::path::PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("meshes")).unwrap();
    std::fs::copy(
        Path::new("vessels/meshes/coaster.gdf"),
        dir.path().join("meshes/coaster.gdf"),
    )
    .unwrap();
    let text = std::fs::read_to_string("vessels/coaster-stability.toml").unwrap();
    assert!(text.contains(replace), "{replace}");
    let path = dir.path().join("v.toml");
    std::fs::write(&path, text.replacen(replace, with, 1)).unwrap();
    (dir, path)
}

#[test]
fn bad_conditions_are_refused_naming_the_field() {
    for (replace, with, expect) in [
        ("mass = 2600.0e3", "mass = nan", "item[0].mass"),
        ("percent = 45.0", "percent = 120.0", "tank[0].percent"),
        ("x = 15.0", "x = 150.0", "opening[0].x"),
        ("kg = 9.3", "kg = -30.0", "opening[0].kg"),
        ("y = -6.5", "y = -60.5", "opening[0].y"),
        (
            "lateral_area = 690.0",
            "lateral_area = -1",
            "weather.lateral_area",
        ),
        ("[lightship]", "[lightshipp]", "lightship"),
        // Found by the mutation harness: each took 15 s before they were refused.
        ("x = -1.5", "x = 99999999", "item[0].x"),
        ("rho = 1025.0", "rho = 4294967295", "environment.rho"),
        (
            "mesh = \"meshes/coaster.gdf\"",
            "mesh = \"meshes/none.gdf\"",
            "hull.mesh",
        ),
    ] {
        let (_dir, path) = mutated(replace, with);
        let (status, out, err) = run(&["stability", path.to_str().unwrap()]);
        assert_eq!(status, Some(2), "{with}: {err}");
        assert!(out.is_empty());
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(
            err.contains(expect) && err.contains("v.toml"),
            "{with}: {err}"
        );
    }
}

#[test]
fn a_mesh_open_where_the_deck_should_be_is_refused_saying_where() {
    // The MSS tanker's WAMIT mesh is the wetted hull only, open at the waterline.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("open.toml");
    let mesh = std::fs::canonicalize("vessels/mss/tanker/tanker.gdf").unwrap();
    std::fs::write(
        &path,
        format!(
            "name = \"open\"\nkind = \"surface\"\n[hull]\nmesh = \"{}\"\n[lightship]\nmass = 1e8\nx = 0\nz = 0\n",
            mesh.display()
        ),
    )
    .unwrap();
    let (status, _, err) = run(&["stability", path.to_str().unwrap()]);
    assert_eq!(status, Some(2), "{err}");
    assert!(
        err.contains("the mesh is open") && err.contains("near x ="),
        "{err}"
    );
}

#[test]
fn other_commands_on_a_loading_condition_say_which_command_takes_it() {
    for cmd in ["gm", "periods", "restoring"] {
        let (status, _, err) = run(&[cmd, "vessels/coaster-stability.toml"]);
        assert_eq!(status, Some(2), "{cmd}: {err}");
        assert!(err.contains("hydro stability"), "{cmd}: {err}");
    }
}

#[test]
fn the_criteria_do_not_move_with_the_printed_heels() {
    // Issue 20: `--heel 0:1:30` reported area 30–40 = 0 and GZ_max at 30°
    // (exit 1), and `--heel 0:5:80` moved area 0–30 by 2e-5 m·rad: the
    // criteria are now judged on one grid whatever is printed.
    let judged = |heel: &str| {
        let (status, out, err) = run(&[
            "stability",
            "vessels/coaster-stability.toml",
            "--heel",
            heel,
            "--format",
            "json",
            "-q",
        ]);
        assert!(status == Some(0) || status == Some(1), "{heel}: {err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        let scalars: Vec<(String, serde_json::Value)> = v["summary"]
            .as_object()
            .unwrap()
            .iter()
            .filter(|(_, x)| !x.is_object() && !x.is_array())
            .map(|(k, x)| (k.clone(), x.clone()))
            .collect();
        (
            status,
            v["criteria"].clone(),
            scalars,
            v["gz_curve"].as_array().unwrap().len(),
        )
    };
    let (status, criteria, summary, rows) = judged("0:1:80");
    for heel in ["0:1:30", "0:5:80", "0:0.5:60", "0:2:40"] {
        let (s, c, m, r) = judged(heel);
        assert_eq!((s, &c, &m), (status, &criteria, &summary), "{heel}");
        assert_ne!(r, rows, "{heel}: the printed curve follows --heel");
    }
}

/// A 60 × 10 m prism hull, deck at z = −4, moulded baseline at z = 4 (BODY,
/// down), with a 1 m wide fin (a sonar dome's stand-in) hanging 3 m below it.
fn finned_condition(dir: &std::path::Path, baseline: Option<f64>) -> std::path::PathBuf {
    let baseline = baseline.map_or(String::new(), |z| format!("baseline_z = {z:?}\n"));
    finned_condition_with(dir, &baseline, 0.0)
}

/// [`finned_condition`] with more `[hull]` lines and the lightship's LCG.
fn finned_condition_with(dir: &std::path::Path, hull: &str, lcg: f64) -> std::path::PathBuf {
    let section = [
        (-5.0, -4.0),
        (5.0, -4.0),
        (5.0, 4.0),
        (0.5, 4.0),
        (0.5, 7.0),
        (-0.5, 7.0),
        (-0.5, 4.0),
        (-5.0, 4.0),
    ];
    let mesh = common::prism(&section, 60.0, 12);
    // STL: the ends are one eight-sided polygon each, fanned into
    // triangles (a GDF panel has four corners); every coordinate is exact in f32.
    std::fs::write(dir.join("finned.stl"), common::stl_bytes(&mesh)).unwrap();
    let text = format!(
        "name = \"finned prism\"\nkind = \"surface\"\n[hull]\nmesh = \"finned.stl\"\n{hull}\n[lightship]\nmass = {:?}\nx = {lcg:?}\nkg = 3.0\n",
        1025.0 * 33.0 * 60.0
    );
    let path = dir.join("finned.toml");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn heights_and_draughts_are_measured_from_the_moulded_baseline_given() {
    // Issue 20: KG and draughts were measured from the mesh's lowest point
    // (DTMB 5415's dome: GM 4.954 m instead of 1.930 m). The section at a
    // 3 m moulded draught: the box 10 × 3 m² (centroid 1.5 m under the
    // waterline) and the fin 1 × 3 m² (4.5 m under): A = 33 m²,
    // z_B = (30·2.5 + 3·5.5)/33, KB = 4 − z_B, BM = B³/(12 A), GM = KB + BM − KG.
    let dir = tempfile::tempdir().unwrap();
    let (kb, bm) = (
        4.0 - (30.0 * 2.5 + 3.0 * 5.5) / 33.0,
        1000.0 / (12.0 * 33.0),
    );
    let gm = kb + bm - 3.0;
    let path = finned_condition(dir.path(), Some(4.0));
    let (status, out, err) = run(&["stability", path.to_str().unwrap(), "--format", "json"]);
    assert!(status == Some(0) || status == Some(1), "{err}");
    assert!(err.contains("moulded baseline at z = 4"), "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let s = &v["summary"];
    let (gm_solid, draught) = (
        s["GM_solid_m"].as_f64().unwrap(),
        s["draught_mean_m"].as_f64().unwrap(),
    );
    assert!((gm_solid - gm).abs() < 1e-9, "GM {gm_solid} vs {gm}");
    assert!((draught - 3.0).abs() < 1e-9, "draught {draught}");
    assert!((s["KG_m"].as_f64().unwrap() - 3.0).abs() < 1e-12);
    // Without it, from the fin's bottom 3 m lower, as a note says.
    let path = finned_condition(dir.path(), None);
    let (_, out, err) = run(&["stability", path.to_str().unwrap(), "--format", "json"]);
    assert!(err.contains("lowest point, z = 7"), "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let draught = v["summary"]["draught_mean_m"].as_f64().unwrap();
    assert!((draught - 6.0).abs() < 1e-9, "{draught}");
    // A baseline outside the hull is refused naming the field.
    let path = finned_condition(dir.path(), Some(9.0));
    let (status, _, err) = run(&["stability", path.to_str().unwrap()]);
    assert_eq!(status, Some(2), "{err}");
    assert!(err.contains("hull.baseline_z"), "{err}");
}

#[test]
fn hull_tables_measure_from_the_baseline_too() {
    // `hull --drafts` and its KB, KM from the vessel file's [hull] baseline_z
    // (or --baseline-z on the bare mesh): at a 3 m moulded draught the finned
    // prism displaces 33 m² × 60 m with KB = 4 − z_B and KM_T = KB + B³/(12 A)
    // (the section by hand, as above); from the mesh's lowest point the same
    // waterline is the 6 m draught, KB 3 m more.
    let dir = tempfile::tempdir().unwrap();
    let (kb, bm) = (
        4.0 - (30.0 * 2.5 + 3.0 * 5.5) / 33.0,
        1000.0 / (12.0 * 33.0),
    );
    let path = finned_condition(dir.path(), Some(4.0));
    let stl = dir.path().join("finned.stl");
    let row = |args: &[&str]| {
        let (status, out, err) = run(args);
        assert_eq!(status, Some(0), "{args:?}: {err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        (v["rows"][0].clone(), v["baseline_z_m"].as_f64().unwrap())
    };
    for (args, baseline, draught) in [
        (
            vec!["hull", path.to_str().unwrap(), "--drafts", "3:1:3"],
            4.0,
            3.0,
        ),
        (
            vec![
                "hull",
                stl.to_str().unwrap(),
                "--baseline-z",
                "4",
                "--drafts",
                "3:1:3",
            ],
            4.0,
            3.0,
        ),
        (
            vec!["hull", stl.to_str().unwrap(), "--drafts", "6:1:6"],
            7.0,
            6.0,
        ),
    ] {
        let mut all = args.clone();
        all.extend(["--format", "json"]);
        let (r, z) = row(&all);
        assert_eq!(z, baseline, "{args:?}");
        let lift = baseline - 4.0;
        let number = |k: &str| r[k].as_f64().unwrap();
        assert!((number("draft_m") - draught).abs() < 1e-12, "{args:?}");
        assert!(
            (number("volume_m3") / 1980.0 - 1.0).abs() < 1e-9,
            "{args:?}: {r}"
        );
        assert!((number("KB_m") - (kb + lift)).abs() < 1e-9, "{args:?}: {r}");
        assert!(
            (number("KM_T_m") - (kb + lift + bm)).abs() < 1e-9,
            "{args:?}: {r}"
        );
    }
    let (status, _, err) = run(&[
        "hull",
        stl.to_str().unwrap(),
        "--baseline-z",
        "-9",
        "--drafts",
        "3:1:3",
    ]);
    assert_eq!(status, Some(2), "{err}");
    assert!(
        err.contains("--baseline-z") && err.contains("within the hull mesh"),
        "{err}"
    );
}

#[test]
fn draughts_are_read_at_the_perpendiculars_given() {
    // A trim by the head (LCG 3 m forward): the hull's floating position does
    // not depend on where draughts are read, and on a prism the keel is a
    // straight line, so T(x) = T_mid + (x − x_mid) (T_fore − T_aft)/60 from
    // the draughts at the mesh's ends (x = ∓30). At perpendiculars x = −20
    // and +28 the draughts are that line's values there (1e-9 m).
    let dir = tempfile::tempdir().unwrap();
    let summary = |hull: &str| {
        let path = finned_condition_with(dir.path(), hull, 3.0);
        let (status, out, err) = run(&["stability", path.to_str().unwrap(), "--format", "json"]);
        assert!(status == Some(0) || status == Some(1), "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        let s = &v["summary"];
        let t = |k: &str| s[k].as_f64().unwrap();
        (
            t("draught_aft_m"),
            t("draught_mean_m"),
            t("draught_fore_m"),
            t("trim_by_stern_m"),
            err,
        )
    };
    let (aft, mean, fore, trim, err) = summary("baseline_z = 4.0\n");
    assert!(
        err.contains("draughts at the mesh's ends, x = -30 and 30 m"),
        "{err}"
    );
    assert!(trim < -0.01, "trimmed by the head: {trim}");
    let line = |x: f64| mean + x * (fore - aft) / 60.0;
    let (pa, pm, pf, pt, err) =
        summary("baseline_z = 4.0\naft_perpendicular_x = -20.0\nfore_perpendicular_x = 28.0\n");
    // Both given: the datum is the file's, and nothing is said of it.
    assert!(!err.contains("draughts at"), "{err}");
    for (what, got, want) in [
        ("aft", pa, line(-20.0)),
        ("mean", pm, line(4.0)),
        ("fore", pf, line(28.0)),
        ("trim", pt, line(-20.0) - line(28.0)),
    ] {
        assert!((got - want).abs() < 1e-9, "{what}: {got} vs {want}");
    }
    // Perpendiculars out of order, outside the hull, or one alone: refused.
    for (hull, field) in [
        (
            "aft_perpendicular_x = 20.0\nfore_perpendicular_x = -20.0\n",
            "hull.aft_perpendicular_x",
        ),
        (
            "aft_perpendicular_x = -31.0\nfore_perpendicular_x = 20.0\n",
            "hull.aft_perpendicular_x",
        ),
        ("aft_perpendicular_x = -20.0\n", "hull.fore_perpendicular_x"),
    ] {
        let path = finned_condition_with(dir.path(), hull, 3.0);
        let (status, _, err) = run(&["stability", path.to_str().unwrap()]);
        assert_eq!(status, Some(2), "{hull}: {err}");
        assert!(
            err.contains(field) && err.trim().lines().count() == 1,
            "{hull}: {err}"
        );
    }
}
