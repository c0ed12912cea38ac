//! Criteria as data (issue 23): each rule kind and heeling lever on
//! hand-computed curves; a user file restating IS Code 2.2 gives the
//! built-in rows exactly on every shipped condition; criteria files chosen
//! by `--criteria` in `stability` and `damage`; bad files refused naming the
//! field.

mod common;

use hydro::physics::loading::large_angle::GzCurve;
use hydro::physics::loading::large_angle::criteria::{Assessment, Bound, ShipData};
use hydro::physics::loading::large_angle::rules::{
    Criterion, Heeling, Measure, apply, is_code_3_1_crowding, is_code_3_1_turning,
};

const A: f64 = 0.8;

/// GZ = A sin 2φ from 0 to 100° by 0.1° (its piecewise cubic is then
/// within 1e-7° of the sine's heels), with a ship of 5 000 t.
fn assessment() -> Assessment {
    let angles: Vec<f64> = (0..=1000).map(|d| (0.1 * d as f64).to_radians()).collect();
    let levers: Vec<f64> = angles.iter().map(|a| A * (2.0 * a).sin()).collect();
    let mut a = Assessment::of_curve(
        &GzCurve::new(angles, levers).unwrap(),
        2.0 * A,
        None,
        Some(20f64.to_radians()),
    );
    a.ship = Some(SHIP);
    a
}

const SHIP: ShipData = ShipData {
    mass: 5.0e6,
    g: 9.81,
    kg: 7.0,
    draught: 5.0,
    waterline_length: 100.0,
};

fn one(measure: Measure, bound: Bound, value: f64) -> (Option<f64>, Option<f64>, Option<bool>) {
    let r = &apply(
        &[Criterion::new("t", "test", measure, bound, value)],
        &assessment(),
    )[0];
    (r.required, r.attained, r.pass)
}

/// The heel under a lever l cos φ on A sin 2φ: sin φ = l/(2A); under a
/// constant l: sin 2φ = l/A.
fn heel_cos(l: f64) -> f64 {
    (l / (2.0 * A)).asin().to_degrees()
}

#[test]
fn each_kind_on_a_sine_curve() {
    let d = f64::to_radians;
    let area = |a: f64, b: f64| A / 2.0 * ((2.0 * d(a)).cos() - (2.0 * d(b)).cos());
    let (_, got, pass) = one(
        Measure::Area {
            from: d(10.0),
            to: d(35.0),
            or_flooding: false,
        },
        Bound::AtLeast,
        0.1,
    );
    assert!((got.unwrap() - area(10.0, 35.0)).abs() < 1e-6, "{got:?}");
    assert_eq!(pass, Some(got.unwrap() >= 0.1));
    // To the flooding angle when it comes first; to the curve's end beyond it.
    let mut a = assessment();
    a.flooding_angle = Some(d(25.0));
    let c = Criterion::new(
        "t",
        "t",
        Measure::Area {
            from: 0.0,
            to: d(40.0),
            or_flooding: true,
        },
        Bound::AtLeast,
        0.0,
    );
    assert!((apply(&[c], &a)[0].attained.unwrap() - area(0.0, 25.0)).abs() < 1e-6);
    let (_, got, _) = one(
        Measure::Area {
            from: d(80.0),
            to: d(150.0),
            or_flooding: false,
        },
        Bound::AtLeast,
        0.0,
    );
    assert!((got.unwrap() - area(80.0, 100.0)).abs() < 1e-6);
    let (_, got, _) = one(Measure::GzAt { angle: d(22.5) }, Bound::AtLeast, 0.5);
    assert!((got.unwrap() - A * d(45.0).sin()).abs() < 1e-6);
    assert_eq!(
        one(Measure::GzAt { angle: d(120.0) }, Bound::AtLeast, 0.5).2,
        None
    );
    let (_, got, _) = one(Measure::GzMax { from: 0.0 }, Bound::AtLeast, 0.5);
    assert!((got.unwrap() - A).abs() < 1e-9);
    let (_, got, _) = one(Measure::GzMax { from: d(60.0) }, Bound::AtLeast, 0.5);
    assert!((got.unwrap() - A * d(120.0).sin()).abs() < 1e-6);
    let (_, got, _) = one(Measure::AngleOfGzMax, Bound::AtLeast, 25.0);
    assert!((got.unwrap() - 45.0).abs() < 1e-4);
    let (_, got, _) = one(Measure::Range, Bound::AtLeast, 60.0);
    assert!((got.unwrap() - 90.0).abs() < 1e-6, "{got:?}");
    let (_, got, pass) = one(Measure::Gm, Bound::AtLeast, 0.15);
    assert_eq!((got, pass), (Some(2.0 * A), Some(true)));
}

#[test]
fn each_heeling_lever_holds_her_where_the_closed_form_says() {
    let heel = |heeling: Heeling| {
        one(
            Measure::Heel {
                heeling,
                deck_edge_fraction: None,
            },
            Bound::AtMost,
            10.0,
        )
        .1
        .unwrap()
    };
    let (m, g) = (SHIP.mass, SHIP.g);
    // A lever given, cosine and constant.
    assert!(
        (heel(Heeling::Lever {
            upright: 0.2,
            cosine: true
        }) - heel_cos(0.2))
        .abs()
            < 1e-6
    );
    let constant = (0.2 / A).asin().to_degrees() / 2.0;
    assert!(
        (heel(Heeling::Lever {
            upright: 0.2,
            cosine: false
        }) - constant)
            .abs()
            < 1e-6
    );
    // A moment M: l = M/(g Δ).
    assert!((heel(Heeling::Moment(4.0e6)) - heel_cos(4.0e6 / (g * m))).abs() < 1e-6);
    // A crane's 30 t at 12 m, or 400 passengers of 75 kg 4 m off: l = m y/Δ.
    assert!(
        (heel(Heeling::Weight {
            mass: 30e3,
            lever: 12.0
        }) - heel_cos(30e3 * 12.0 / m))
        .abs()
            < 1e-6
    );
    // A tow line's 80 kN pull 5 m up: l = F h/(g Δ).
    assert!(
        (heel(Heeling::Force {
            force: 80e3,
            height: 5.0
        }) - heel_cos(80e3 * 5.0 / (g * m)))
        .abs()
            < 1e-6
    );
    // The wind: P A Z/(g Δ), constant.
    let wind = 504.0 * 800.0 * 6.0 / (g * m);
    assert!(
        (heel(Heeling::Wind {
            pressure: 504.0,
            area: 800.0,
            height: 6.0
        }) - (wind / A).asin().to_degrees() / 2.0)
            .abs()
            < 1e-6
    );
    // IS Code 3.1: M_R = 0.200 v²/L_WL Δ (KG − d/2) at 8 m/s.
    let turning = 0.2 * 64.0 / 100.0 * m * (7.0 - 2.5) / (g * m);
    let r = &apply(&[is_code_3_1_turning(8.0)], &assessment())[0];
    assert!((r.attained.unwrap() - heel_cos(turning)).abs() < 1e-6);
    assert_eq!((r.id.as_str(), r.required), ("3.1", Some(10.0)));
    let r = &apply(
        &[is_code_3_1_crowding(Heeling::Weight {
            mass: 400.0 * 75.0,
            lever: 4.0,
        })],
        &assessment(),
    )[0];
    assert!((r.attained.unwrap() - heel_cos(400.0 * 75.0 * 4.0 / m)).abs() < 1e-6);
    // Past what she can right: no equilibrium, a failure without a value.
    let (_, got, pass) = one(
        Measure::Heel {
            heeling: Heeling::Lever {
                upright: A + 0.1,
                cosine: false,
            },
            deck_edge_fraction: None,
        },
        Bound::AtMost,
        30.0,
    );
    assert_eq!((got, pass), (None, Some(false)));
    // Half the deck-edge angle (20°) is the tighter bound.
    let (required, _, _) = one(
        Measure::Heel {
            heeling: Heeling::Lever {
                upright: 0.1,
                cosine: true,
            },
            deck_edge_fraction: Some(0.5),
        },
        Bound::AtMost,
        12.0,
    );
    assert_eq!(required, Some(10.0));
    // Without the ship's data a moment cannot be a lever: not assessed.
    let mut a = assessment();
    a.ship = None;
    let c = Criterion::new(
        "t",
        "t",
        Measure::Heel {
            heeling: Heeling::Moment(1e6),
            deck_edge_fraction: None,
        },
        Bound::AtMost,
        10.0,
    );
    assert_eq!(apply(&[c], &a)[0].pass, None);
}

fn json(args: &[&str]) -> (Option<i32>, serde_json::Value, String) {
    let mut all = args.to_vec();
    all.extend(["--format", "json"]);
    common::hydro_run(&all)
}

#[test]
fn a_restated_is_code_2_2_gives_the_built_in_rows_exactly() {
    for vessel in [
        "vessels/coaster-stability.toml",
        "vessels/box-barge-stability.toml",
        "vessels/wigley-stability.toml",
        "vessels/barge-strength.toml",
    ] {
        let (_, built_in, err) = json(&["stability", vessel]);
        assert!(built_in.is_object(), "{err}");
        let (_, restated, err) = json(&[
            "stability",
            vessel,
            "--criteria",
            "vessels/criteria/is-code-2-2.toml",
        ]);
        assert!(restated.is_object(), "{err}");
        let rows = restated["criteria"].as_array().unwrap();
        assert_eq!(rows.len(), 6);
        assert_eq!(
            rows[..],
            built_in["criteria"].as_array().unwrap()[..6],
            "{vessel}"
        );
        assert_eq!(restated["criteria_set"], "IS Code 2.2, restated");
        // And `use = "IS 2.2"` is the same six rows.
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("c.toml");
        std::fs::write(&file, "[[rule]]\nuse = \"IS 2.2\"\n").unwrap();
        let (_, used, _) = json(&["stability", vessel, "--criteria", file.to_str().unwrap()]);
        assert_eq!(used["criteria"], restated["criteria"]);
    }
}

#[test]
fn the_shipped_rule_set_judges_the_coaster_and_its_damage_rules_the_barge() {
    let (code, v, err) = json(&[
        "stability",
        "vessels/coaster-stability.toml",
        "--criteria",
        "vessels/criteria/coaster-crane.toml",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let rows = v["criteria"].as_array().unwrap();
    let ids: Vec<&str> = rows.iter().map(|r| r["rule"].as_str().unwrap()).collect();
    assert_eq!(
        ids,
        [
            "2.2.1", "2.2.1", "2.2.1", "2.2.2", "2.2.3", "2.2.4", "2.3", "2.3", "crane", "towing",
            "range"
        ]
    );
    // The crane's heel is 18 t × 14 m/Δ as a lever × cos φ on her own curve:
    // below 5° a little above GM's small-angle tan φ = l/GM.
    let mass = v["summary"]["displacement_t"].as_f64().unwrap() * 1e3;
    let gm = v["summary"]["GM_corrected_m"].as_f64().unwrap();
    let small = (18e3 * 14.0 / mass / gm).atan().to_degrees();
    let crane = rows[8]["attained_deg"].as_f64().unwrap();
    assert!((crane / small - 1.0).abs() < 0.05, "{crane} {small}");
    // Her lift at 22 t fails it: exit 1.
    let text = std::fs::read_to_string("vessels/criteria/coaster-crane.toml").unwrap();
    let dir = tempfile::tempdir().unwrap();
    let heavy = dir.path().join("heavy.toml");
    std::fs::write(&heavy, text.replace("mass = 18.0e3", "mass = 22.0e3")).unwrap();
    let (code, v, _) = json(&[
        "stability",
        "vessels/coaster-stability.toml",
        "--criteria",
        heavy.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(1));
    assert_eq!(v["criteria"][8]["pass"], false);
    // `hydro damage` takes the file's MARPOL 28(6) alone: the barge's
    // failing case fails by it, and no SOLAS row is left.
    let (code, v, err) = json(&[
        "damage",
        "vessels/barge-damage.toml",
        "--criteria",
        "vessels/criteria/coaster-crane.toml",
    ]);
    assert_eq!(code, Some(1), "{err}");
    assert_eq!(v["criteria_set"], "MARPOL Annex I Reg. 28(6)");
    for case in v["cases"].as_array().unwrap() {
        for row in case["criteria"].as_array().unwrap() {
            assert!(row["rule"].as_str().unwrap().starts_with("MARPOL"), "{row}");
        }
    }
    let (_, all, _) = json(&["damage", "vessels/barge-damage.toml"]);
    assert_eq!(
        all["criteria_set"],
        "MARPOL Annex I Reg. 28(6), SOLAS II-1 Reg. 7-2"
    );
    // The restated IS 2.2 has nothing for damage; MARPOL alone nothing for stability.
    let (code, _, err) = json(&[
        "damage",
        "vessels/barge-damage.toml",
        "--criteria",
        "vessels/criteria/is-code-2-2.toml",
    ]);
    assert_eq!(code, Some(2));
    assert!(
        err.contains("is-code-2-2.toml: rule: missing: no damage criteria"),
        "{err}"
    );
    let only_marpol = dir.path().join("marpol.toml");
    std::fs::write(&only_marpol, "[[rule]]\nuse = \"MARPOL 28(6)\"\n").unwrap();
    let (code, _, err) = json(&[
        "stability",
        "vessels/coaster-stability.toml",
        "--criteria",
        only_marpol.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(2));
    assert!(err.contains("no intact criteria"), "{err}");
    // The file's schema is printed for editors.
    let (code, schema, _) = common::hydro_run(&["schema", "criteria"]);
    assert_eq!(code, Some(0));
    assert!(schema["properties"]["rule"].is_object());
}

#[test]
fn bad_criteria_files_are_refused_naming_the_field() {
    let dir = tempfile::tempdir().unwrap();
    for (text, expected) in [
        (
            "[[rule]]\nuse = \"IS 2.22\"\n",
            "rule[0].use: unknown rule set 'IS 2.22'",
        ),
        ("[[rule]]\nuse = \"IS 2.22\"\n", "did you mean 'IS 2.2'"),
        (
            "[[rule]]\nuse = \"IS 2.2\"\n[[rule]]\nkind = \"areaa\"\n",
            "rule[1].kind: unknown kind 'areaa'",
        ),
        (
            "[[rule]]\nkind = \"area\"\nfrom = 0.0\nto = 30.0\nangle = 5.0\nat_least = 0.05\n",
            "rule[0].angle: not a key of a `area` rule",
        ),
        (
            "[[rule]]\nkind = \"area\"\nfrom = 0.0\nto = 30.0\n",
            "rule[0].at_least: missing",
        ),
        (
            "[[rule]]\nkind = \"gm\"\nat_least = 0.1\nat_most = 2.0\n",
            "rule[0].at_most: give `at_least` or `at_most`, not both",
        ),
        (
            "[[rule]]\nkind = \"area\"\nfrom = 30.0\nto = 10.0\nat_least = 0.05\n",
            "rule[0].to",
        ),
        (
            "[[rule]]\nkind = \"gz-at\"\nangle = 200.0\nat_least = 0.05\n",
            "rule[0].angle: 200°",
        ),
        (
            "[[rule]]\nkind = \"heel\"\nat_most = 10.0\n",
            "rule[0].heeling: missing",
        ),
        (
            "[[rule]]\nkind = \"heel\"\nheeling = \"crane\"\nmass = 1e4\nat_most = 10.0\n",
            "rule[0].outreach: missing",
        ),
        (
            "[[rule]]\nkind = \"heel\"\nheeling = \"crane\"\nmass = -1e4\noutreach = 3.0\nat_most = 10.0\n",
            "rule[0].mass",
        ),
        (
            "[[rule]]\nkind = \"heel\"\nheeling = \"wnd\"\nat_most = 10.0\n",
            "did you mean 'wind'",
        ),
        (
            "[[rule]]\nkind = \"heel\"\nheeling = \"lever\"\nlever = 0.1\ndeck_edge_fraction = 2.0\nat_most = 10.0\n",
            "rule[0].deck_edge_fraction",
        ),
        (
            "[[rule]]\nuse = \"IS 2.2\"\nat_least = 1.0\n",
            "rule[0].at_least: not a key of `use = \"IS 2.2\"`, which takes none",
        ),
        (
            "[[rule]]\nuse = \"IS 3.1 turning\"\n",
            "rule[0].speed: missing",
        ),
        (
            "[[rule]]\nuse = \"IS 3.1 crowding\"\nmoment = 1e6\nlever = 3.0\n",
            "rule[0].lever: give the moment",
        ),
        (
            "[[rule]]\nuse = \"IS 2.2\"\nkind = \"gm\"\n",
            "rule[0].kind: give `use`",
        ),
        ("[[rule]]\nid = \"x\"\n", "rule[0].kind: missing"),
        ("name = \"empty\"\n", "rule: missing"),
        (
            "[[rule]]\nuse = \"IS 2.2\"\nweight = 3\n",
            "unknown field `weight`",
        ),
        ("[[rule]\n", "c.toml"),
    ] {
        let file = dir.path().join("c.toml");
        std::fs::write(&file, text).unwrap();
        let (code, _, err) = common::hydro_run(&[
            "stability",
            "vessels/coaster-stability.toml",
            "--criteria",
            file.to_str().unwrap(),
        ]);
        assert_eq!(code, Some(2), "{text}: {err}");
        assert!(err.contains(expected), "{expected}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
    }
    let (code, _, err) = common::hydro_run(&[
        "stability",
        "vessels/coaster-stability.toml",
        "--criteria",
        "/dev/zero",
    ]);
    assert_eq!(code, Some(2), "{err}");
    let (code, _, _) = common::hydro_run(&[
        "stability",
        "vessels/coaster-stability.toml",
        "--criteria",
        "missing.toml",
    ]);
    assert_eq!(code, Some(2));
}

#[test]
fn a_json_file_reads_alike_and_its_defaults_name_the_rule() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("c.json");
    std::fs::write(
        &file,
        r#"{"rule": [{"kind": "gz-at", "angle": 30, "at_least": 0.2}, {"kind": "area", "from": 0, "to": 12.5, "or_flooding": true, "at_least": 0.01}]}"#,
    )
    .unwrap();
    let (code, v, err) = json(&[
        "stability",
        "vessels/coaster-stability.toml",
        "--criteria",
        file.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{err}");
    let rows = v["criteria"].as_array().unwrap();
    assert_eq!(rows[0]["rule"], "rule[0]");
    assert_eq!(rows[0]["criterion"], "GZ at 30 deg");
    assert_eq!(
        rows[1]["criterion"],
        "area under GZ 0-12.5 deg (or to flooding)"
    );
    // Without a name the file's path titles the set.
    assert_eq!(v["criteria_set"], file.to_str().unwrap());
    // GZ at 30° is the curve's own row there (the curve has a sample at 30°).
    let at_30 = v["gz_curve"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| (r["heel_deg"].as_f64().unwrap() - 30.0).abs() < 1e-9)
        .unwrap();
    assert!(
        (rows[0]["attained_m"].as_f64().unwrap() - at_30["GZ_corrected_m"].as_f64().unwrap()).abs()
            < 1e-12
    );
}
