//! `hydro schema` (issue 12): the JSON Schemas generated from the readers' types
//! accept every shipped vessel and scenario and reject the structurally bad
//! files of tests/bad, as a JSON Schema validator (the `jsonschema` crate)
//! judges them.

mod common;

fn schema(document: &str) -> jsonschema::Validator {
    let (code, json, err) = common::hydro_run(&["schema", document]);
    assert_eq!(code, Some(0), "{err}");
    assert!(jsonschema::meta::is_valid(&json), "not a valid JSON Schema");
    jsonschema::validator_for(&json).unwrap()
}

/// A TOML or JSON file as the JSON value a validator sees.
fn document(path: &std::path::Path) -> serde_json::Value {
    let text = std::fs::read_to_string(path).unwrap();
    if path.extension().is_some_and(|e| e == "json") {
        serde_json::from_str(&text).unwrap()
    } else {
        let value: toml::Value = toml::from_str(&text).unwrap();
        serde_json::to_value(value).unwrap()
    }
}

#[test]
fn every_shipped_vessel_and_scenario_is_valid() {
    let vessel = schema("vessel");
    let mut checked = 0;
    for entry in std::fs::read_dir("vessels").unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "toml") {
            let doc = document(&path);
            let errors: Vec<String> = vessel.iter_errors(&doc).map(|e| e.to_string()).collect();
            assert!(errors.is_empty(), "{}: {errors:?}", path.display());
            checked += 1;
        }
    }
    assert!(checked >= 18, "{checked}");
    // The box barge as JSON, with the "$schema" key editors use.
    let mut barge = document(std::path::Path::new("vessels/box-barge.toml"));
    barge["$schema"] = "https://example.org/hydro-vessel.schema.json".into();
    assert!(vessel.is_valid(&barge));
    let scenario = schema("scenario");
    for entry in std::fs::read_dir("vessels/scenarios").unwrap() {
        let path = entry.unwrap().path();
        assert!(scenario.is_valid(&document(&path)), "{}", path.display());
    }
}

#[test]
fn structurally_bad_files_are_rejected() {
    // The bad inputs whose fault is their structure (a misspelt key, a string
    // for a number, an unknown kind); the others (NaN, a mass that disagrees
    // with the volume, a self-crossing outline) are the reader's to catch.
    let vessel = schema("vessel");
    for name in ["unknown-key.toml", "wrong-type.toml", "unknown-kind.toml"] {
        let doc = document(&std::path::Path::new("tests/bad").join(name));
        assert!(!vessel.is_valid(&doc), "{name} passed the schema");
        // ... and the reader refuses it too (exit 2).
        let (code, _, _) = common::hydro_run(&["gm", &format!("tests/bad/{name}")]);
        assert_eq!(code, Some(2), "{name}");
    }
    let mut unknown = document(std::path::Path::new("vessels/ship.toml"));
    unknown["particulars"]["lenght"] = 3.0.into();
    assert!(!vessel.is_valid(&unknown));
}

#[test]
fn descriptions_carry_units_and_defaults() {
    let (_, json, _) = common::hydro_run(&["schema", "vessel"]);
    let text = json.to_string();
    for expected in [
        "(kg/m³; default 1025)",
        "Draught T (m)",
        "(m⁴)",
        "Heave added mass A33 (kg)",
    ] {
        assert!(text.contains(expected), "{expected}");
    }
}

/// `hydro schema output COMMAND` (issue 21: an output's schema from its
/// typed result) is a valid JSON Schema that every run's JSON meets, with
/// every key of the output among its properties in the output's order; a
/// key the schema does not know, or one missing, fails it.
fn output_meets_its_schema(command: &str, runs: &[Vec<&str>]) {
    let (code, json, err) = common::hydro_run(&["schema", "output", command]);
    assert_eq!(code, Some(0), "{err}");
    assert!(jsonschema::meta::is_valid(&json), "not a valid JSON Schema");
    let validator = jsonschema::validator_for(&json).unwrap();
    let properties: Vec<&String> = json["properties"].as_object().unwrap().keys().collect();
    for args in runs {
        let mut all = args.clone();
        all.extend(["--format", "json", "-q"]);
        let (code, v, err) = common::hydro_run(&all);
        assert!(matches!(code, Some(0) | Some(1)), "{args:?}: {err}");
        assert!(
            validator.is_valid(&v),
            "{args:?}: {:?}",
            validator.validate(&v).err()
        );
        // The keys in the schema's order; those the schema does not require
        // may be absent.
        let keys: Vec<&String> = v.as_object().unwrap().keys().collect();
        let present: Vec<&String> = properties
            .iter()
            .copied()
            .filter(|p| keys.contains(p))
            .collect();
        assert_eq!(keys, present, "{args:?}");
        let mut extra = v.clone();
        extra["unknown_m"] = 1.0.into();
        assert!(
            !validator.is_valid(&extra),
            "{args:?}: an unknown key passes"
        );
        // The first key after the version keys (`vessel`, or `mesh`).
        let first = json["required"][2].as_str().unwrap();
        let mut missing = v.clone();
        missing.as_object_mut().unwrap().remove(first);
        assert!(
            !validator.is_valid(&missing),
            "{args:?}: a missing key passes"
        );
    }
}

#[test]
fn trims_json_output_is_its_schema() {
    // An exact trim, a limited one, tanks out of reach, from empty, with a
    // disturbance.
    output_meets_its_schema(
        "trim",
        &[
            vec!["trim", "--phi", "2"],
            vec!["trim", "--z", "3", "--phi", "8", "--theta", "2"],
            vec!["trim", "vessels/moored-barge.toml", "--theta", "1"],
            vec!["trim", "--from-empty", "--z", "0.5"],
            vec![
                "trim",
                "--deck-load",
                "100t,10,5",
                "--disturbance",
                "1e5,0,0",
            ],
        ],
    );
}

#[test]
fn gms_json_output_is_its_schema() {
    // Every shipped vessel `gm` runs on (tanks, suspended loads, GM given,
    // an upper bound, an underwater vehicle among them).
    let vessels: Vec<String> = common::shipped_vessels()
        .iter()
        .filter(|p| !std::fs::read_to_string(p).unwrap().contains("[lightship]"))
        .map(|p| p.to_str().unwrap().to_string())
        .collect();
    assert!(vessels.len() >= 15);
    let runs: Vec<Vec<&str>> = vessels.iter().map(|v| vec!["gm", v.as_str()]).collect();
    output_meets_its_schema("gm", &runs);
}

/// Every typed command's JSON on every shipped vessel it runs on (the output
/// fixture's matrix) meets its schema.
#[test]
fn every_typed_output_of_the_matrix_meets_its_schema() {
    let out = std::env::temp_dir().join(format!("hydro-schema-{}", std::process::id()));
    let out = out.to_str().unwrap().to_string();
    let mut by_command: std::collections::BTreeMap<String, Vec<Vec<String>>> = Default::default();
    for vessel in common::shipped_vessels() {
        let text = std::fs::read_to_string(&vessel).unwrap();
        for (args, applies) in common::subcommands_for(&text, &out) {
            if !applies || !hydro::output::results::TYPED_COMMANDS.contains(&args[0]) {
                continue;
            }
            let mut run: Vec<String> = args.iter().map(|a| a.to_string()).collect();
            run.insert(1, vessel.to_str().unwrap().to_string());
            by_command.entry(args[0].to_string()).or_default().push(run);
        }
    }
    // Every typed command but the second forms of two (`hull --drafts`,
    // `periods --sweep`) and `spectrum`, which reads no vessel (all three
    // checked on their own below), is in the matrix.
    assert_eq!(
        by_command.len(),
        hydro::output::results::TYPED_COMMANDS.len() - 3,
        "{:?}",
        by_command.keys()
    );
    for (command, runs) in &by_command {
        let runs: Vec<Vec<&str>> = runs
            .iter()
            .map(|r| r.iter().map(String::as_str).collect())
            .collect();
        output_meets_its_schema(command, &runs);
    }
}

#[test]
fn hull_tables_json_output_is_its_schema() {
    output_meets_its_schema(
        "hull-drafts",
        &[
            vec!["hull", "vessels/meshes/box-barge.gdf", "--drafts", "1:1:4"],
            vec!["hull", "vessels/tanker-mesh.toml", "--drafts", "2:2:10"],
        ],
    );
}

#[test]
fn sweeps_json_output_is_its_schema() {
    output_meets_its_schema(
        "periods-sweep",
        &[
            vec!["periods", "vessels/tanker.toml", "--sweep", "gm_t=1:1:3"],
            vec!["periods", "vessels/tanker.toml", "--sweep", "r44=10:5:20"],
            vec![
                "periods",
                "vessels/box-barge.toml",
                "--sweep",
                "mass=6000t:3000t:12000t",
            ],
            vec![
                "periods",
                "vessels/barge-drafts.toml",
                "--sweep",
                "draft=2:0.5:3",
            ],
        ],
    );
}

#[test]
fn spectrums_json_output_is_its_schema() {
    output_meets_its_schema(
        "spectrum",
        &[
            vec!["spectrum", "--type", "jonswap", "--hs", "4", "--tp", "10"],
            vec![
                "spectrum",
                "--type",
                "modified-pm",
                "--hs",
                "3",
                "--tz",
                "7",
            ],
            vec!["spectrum", "--type", "pm", "--wind", "15"],
            vec![
                "spectrum",
                "--type",
                "jonswap-fetch",
                "--wind",
                "20",
                "--fetch",
                "1e5",
            ],
            vec![
                "spectrum",
                "--type",
                "two-parameter",
                "--a",
                "0.8",
                "--b",
                "3",
            ],
        ],
    );
}
