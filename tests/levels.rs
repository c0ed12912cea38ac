//! Tanks given by level (issue 13): V = l b h for a box tank, a sounding table
//! otherwise; trim by levels equals trim by volumes; g_o of the filling.

mod common;

fn semisub_by_levels() -> (tempfile::TempDir, std::path::PathBuf) {
    // vessels/semisub-ballast.toml's four 20 × 10 × 10 m tanks, each holding
    // 1000 m³, written as level = 1000 / (20 × 10) = 5 m.
    let text = std::fs::read_to_string("vessels/semisub-ballast.toml")
        .unwrap()
        .replace("volume = 1000.0", "level = 5.0");
    assert_eq!(text.matches("level = 5.0").count(), 4);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("by-levels.toml");
    std::fs::write(&path, text).unwrap();
    (dir, path)
}

#[test]
fn a_box_tank_at_level_h_holds_l_b_h() {
    let (_dir, path) = semisub_by_levels();
    let l = hydro::input::vessel_file::load_vessel(&path).unwrap();
    for t in &l.vessel.tanks {
        assert!((t.volume - 20.0 * 10.0 * 5.0).abs() < 1e-12, "{}", t.volume);
        let s = t.sounding.as_ref().unwrap();
        assert!((s.level_at(t.volume).unwrap() - 5.0).abs() < 1e-12);
    }
}

#[test]
fn trim_by_levels_equals_trim_by_volumes() {
    let (_dir, path) = semisub_by_levels();
    let args = [
        "--z", "-0.3", "--phi", "1.5", "--theta", "-0.5", "--format", "json",
    ];
    let by = |vessel: &str| {
        let mut all = vec!["trim", vessel];
        all.extend(args);
        let (code, json, err) = common::hydro_run(&all);
        assert!(matches!(code, Some(0) | Some(1)), "{err}");
        json
    };
    let (levels, volumes) = (
        by(path.to_str().unwrap()),
        by("vessels/semisub-ballast.toml"),
    );
    let tanks = |j: &serde_json::Value| j["tanks"].as_array().unwrap().clone();
    for (a, b) in tanks(&levels).iter().zip(tanks(&volumes).iter()) {
        let (va, vb) = (
            a["new_volume_m3"].as_f64().unwrap(),
            b["new_volume_m3"].as_f64().unwrap(),
        );
        assert!((va - vb).abs() < 1e-9 * vb.abs().max(1.0), "{va} vs {vb}");
        // The level reported is the new volume over the plan area.
        let level = a["new_level_m"].as_f64().unwrap();
        assert!((level - va / 200.0).abs() < 1e-12, "{level}");
    }
    assert_eq!(levels["feasible"], volumes["feasible"]);
}

#[test]
fn sounding_tables_interpolate_and_bad_levels_are_named() {
    let base = std::fs::read_to_string("vessels/box-barge.toml").unwrap();
    // The box barge's tank replaced by one with a sounding table (a tank
    // wider at the top): level 2 m lies between rows (1, 10) and (3, 50).
    let i = base.find("[[tank]]").unwrap();
    let j = base[i..].find("\n\n").map_or(base.len(), |k| i + k);
    let tank = |filling: &str| {
        format!(
            "[[tank]]\nname = \"wing\"\nx = 0.0\ny = 0.0\nz = 3.0\ncapacity = 50.0\ni_t = 10.0\nlevel_table = [[0, 0], [1, 10], [3, 50]]\n{filling}\n"
        )
    };
    let dir = tempfile::tempdir().unwrap();
    let write = |filling: &str| {
        let p = dir.path().join("t.toml");
        std::fs::write(&p, format!("{}{}{}", &base[..i], tank(filling), &base[j..])).unwrap();
        p
    };
    let l = hydro::input::vessel_file::load_vessel(&write("level = 2.0")).unwrap();
    let t = l.vessel.tanks.iter().find(|t| t.name == "wing").unwrap();
    assert!((t.volume - 30.0).abs() < 1e-12, "{}", t.volume);
    for (filling, expected) in [
        ("level = 3.5", "above the tank's top (3 m)"),
        (
            "level = 1.0\nvolume = 10.0",
            "one of volume, percent, level, ullage and mass",
        ),
    ] {
        let p = write(filling);
        let (code, _, err) = common::hydro_run(&["gm", p.to_str().unwrap()]);
        assert_eq!(code, Some(2), "{filling}: {err}");
        assert!(
            err.contains("tank[0]") && err.contains(expected),
            "{filling}: {err}"
        );
    }
}

#[test]
fn restoring_prints_g_o_of_the_filling() {
    // g_o = ρ g [0, 0, ΣV, Σ y V, −Σ x V, 0] written out for the four tanks.
    let l = hydro::input::vessel_file::load_vessel(std::path::Path::new(
        "vessels/semisub-ballast.toml",
    ))
    .unwrap();
    let g = l.vessel.environment.g;
    let mut expected = [0.0; 6];
    for t in &l.vessel.tanks {
        let w = t.density * g * t.volume;
        expected[2] += w;
        expected[3] += w * t.centre.y;
        expected[4] -= w * t.centre.x;
    }
    let (code, json, err) = common::hydro_run(&[
        "restoring",
        "vessels/semisub-ballast.toml",
        "--format",
        "json",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let got: Vec<f64> = json["g_o_SI"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    for k in 0..6 {
        assert!(
            (got[k] - expected[k]).abs() <= 1e-9 * expected[2],
            "{k}: {got:?} vs {expected:?}"
        );
    }
}

#[test]
fn a_loading_condition_by_level_is_the_same_condition_by_percent() {
    // box-barge-stability.toml's slack tank (10 × 14 × 1.2 m, 50 % full)
    // written as level = 0.6 m: `hydro stability` gives every number again
    // (GZ curve, criteria, free-surface moment) to 1e-12.
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string("vessels/box-barge-stability.toml")
        .unwrap()
        .replace("percent = 50.0", "level = 0.6");
    assert!(text.contains("level = 0.6"));
    let by_level = dir.path().join("by-level.toml");
    std::fs::write(&by_level, text).unwrap();
    std::fs::create_dir(dir.path().join("meshes")).unwrap();
    std::fs::copy(
        "vessels/meshes/box-barge.gdf",
        dir.path().join("meshes/box-barge.gdf"),
    )
    .unwrap();
    let run = |path: &str| {
        let (code, json, err) = common::hydro_run(&["stability", path, "--format", "json"]);
        assert!(matches!(code, Some(0) | Some(1)), "{err}");
        common::json_numbers(&json)
    };
    let (a, b) = (
        run("vessels/box-barge-stability.toml"),
        run(by_level.to_str().unwrap()),
    );
    assert!(a.len() > 100, "{} numbers", a.len());
    assert_eq!(a.len(), b.len());
    for ((p, x), (q, y)) in a.iter().zip(&b) {
        assert_eq!(p, q);
        assert!(
            (x - y).abs() <= 1e-12 * x.abs().max(y.abs()).max(1.0),
            "{p}: {x} vs {y}"
        );
    }
}
