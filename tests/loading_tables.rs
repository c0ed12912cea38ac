//! Loading conditions from CSV tables (issue 23): the shipped barge read from
//! its tables gives the report the same condition gives in TOML, in every
//! command that reads a condition; spreadsheet layouts (semicolons, CRLF, a
//! byte-order mark, tonnes) read alike; bad tables are refused naming the
//! file, the line and the column.

mod common;

/// A command's JSON without the vessel's name (the two files name
/// themselves).
fn report(args: &[&str]) -> (Option<i32>, serde_json::Value) {
    let (code, mut v, err) = common::hydro_run(args);
    assert!(matches!(code, Some(0) | Some(1)), "{args:?}: {err}");
    v.as_object_mut().unwrap().remove("vessel");
    (code, v)
}

#[test]
fn the_tables_give_the_condition_the_toml_gives() {
    for command in [
        vec!["strength"],
        vec!["stability", "--heel", "0:5:60"],
        vec!["tanks", "--heel", "5"],
        vec!["hull"],
    ] {
        let run = |vessel: &str| {
            let mut args = vec![command[0], vessel];
            args.extend(&command[1..]);
            args.extend(["--format", "json"]);
            report(&args)
        };
        let csv = run("vessels/barge-loading.toml");
        let toml = run("vessels/barge-strength.toml");
        assert_eq!(csv, toml, "{}", command[0]);
    }
}

/// The shipped barge-loading.toml in a folder of its own, its tables
/// replaced by `items` and `fillings`, run by `hydro strength`.
fn strength_with(items: &str, fillings: &str) -> (Option<i32>, serde_json::Value, String) {
    let dir = tempfile::tempdir().unwrap();
    let mesh = std::fs::canonicalize("vessels/meshes/box-barge.gdf").unwrap();
    let text = std::fs::read_to_string("vessels/barge-loading.toml")
        .unwrap()
        .replace("meshes/box-barge.gdf", mesh.to_str().unwrap());
    std::fs::create_dir(dir.path().join("loading")).unwrap();
    std::fs::write(dir.path().join("loading/barge-items.csv"), items).unwrap();
    std::fs::write(dir.path().join("loading/barge-fillings.csv"), fillings).unwrap();
    let vessel = dir.path().join("v.toml");
    std::fs::write(&vessel, text).unwrap();
    common::hydro_run(&["strength", vessel.to_str().unwrap(), "--format", "json"])
}

const ITEMS: &str = "name,mass_t,x_m,y_m,kg_m,length_m\ndeck cargo,900,2,,6,30\ncrane,50,20,0,7,\n";
const FILLINGS: &str = "tank,percent,density_kg_m3\nballast aft,50,1025\nforepeak,100,1025\n";

#[test]
fn spreadsheet_layouts_read_alike() {
    let (code, reference, err) = strength_with(ITEMS, FILLINGS);
    assert_eq!(code, Some(0), "{err}");
    let semicolons = ITEMS.replace(',', ";");
    let crlf_bom = format!("\u{feff}{}", ITEMS.replace('\n', "\r\n"));
    let kilograms = "NAME,Mass_kg,x_m,kg_m,y_m,length_m\n# cargo first\n\ndeck cargo,900e3,2,6,,30\ncrane,50000,20,7,0\n";
    // The fillings by volume and by mass give the same liquid.
    let by_volume = "tank,volume_m3\nballast aft,84\nforepeak,192\n";
    let by_mass = "tank,mass_t,density_kg_m3\nballast aft,86.1,1025\nforepeak,196.8,1025\n";
    for (items, fillings) in [
        (semicolons.as_str(), FILLINGS),
        (crlf_bom.as_str(), FILLINGS),
        (kilograms, FILLINGS),
        (ITEMS, by_volume),
        (ITEMS, by_mass),
    ] {
        let (code, v, err) = strength_with(items, fillings);
        assert_eq!(code, Some(0), "{items}: {err}");
        let (a, b) = (&v["stations"], &reference["stations"]);
        for (p, q) in a.as_array().unwrap().iter().zip(b.as_array().unwrap()) {
            for key in ["SF_kN", "BM_kN_m"] {
                let (p, q) = (p[key].as_f64().unwrap(), q[key].as_f64().unwrap());
                assert!(
                    (p - q).abs() <= 1e-9 * 3e4,
                    "{items} {fillings}: {key} {p} {q}"
                );
            }
        }
    }
}

#[test]
fn bad_tables_are_refused_naming_the_file_line_and_column() {
    for (items, fillings, expected) in [
        (
            "name,mass_t,x_m,weight\n",
            FILLINGS,
            "barge-items.csv: line 1: column 'weight'",
        ),
        (
            "mass_t,x_m,kg_m\n1,2,3\n",
            FILLINGS,
            "missing the column 'name'",
        ),
        (
            "name,mass_t,x_m,kg_m,mass_t\n",
            FILLINGS,
            "column 'mass_t' twice",
        ),
        (
            "name,mass_t,mass_kg,x_m,kg_m\na,1,1000,0,1\n",
            FILLINGS,
            "line 2: mass_kg and mass_t given",
        ),
        (
            "name,mass_t,x_m,kg_m\na,-5,0,1\n",
            FILLINGS,
            "line 2, column mass_t: '-5': expected a number above 0",
        ),
        (
            "name,mass_t,x_m,kg_m\na,NaN,0,1\n",
            FILLINGS,
            "line 2, column mass_t: 'NaN'",
        ),
        (
            "name,mass_t,x_m,kg_m\na,5,zero,1\n",
            FILLINGS,
            "line 2, column x_m: 'zero'",
        ),
        (
            "name,mass_t,x_m,kg_m\na,5,0\n",
            FILLINGS,
            "line 2: missing the height",
        ),
        (
            "name,mass_t,x_m,kg_m\na,5,0,1,9\n",
            FILLINGS,
            "line 2: 5 cells",
        ),
        (
            "name,mass_t,x_m,kg_m\n,5,0,1\n",
            FILLINGS,
            "line 2: missing the name",
        ),
        (
            "name,mass_t,x_m,kg_m\na,5,0,1\nb,5,900,1\n",
            FILLINGS,
            "barge-items.csv line 3: item[1].x",
        ),
        (
            "name,mass_t,x_m,kg_m,length_m\na,5,25,1,20\n",
            FILLINGS,
            "barge-items.csv line 2: item[0].length",
        ),
        ("# nothing\n", FILLINGS, "no header row"),
        (
            ITEMS,
            "tank,percent\nballast aft,50\nforpeak,100\n",
            "line 3: no [[tank]] named 'forpeak' (did you mean 'forepeak'?)",
        ),
        (
            ITEMS,
            "tank,percent\nforepeak,50\nforepeak,100\n",
            "line 3: tank 'forepeak' filled twice",
        ),
        (
            ITEMS,
            "tank,percent,ullage_m\nforepeak,50,\nballast aft,,0.2\nforepeak,,\n",
            "filled twice",
        ),
        (
            ITEMS,
            "tank,percent\nforepeak,\n",
            "line 2: missing the filling",
        ),
        (ITEMS, "tank,percent\nforepeak,150\n", "tank[1]"),
        (
            ITEMS,
            "tank,percent\nforepeak,-1\n",
            "expected a number not below 0",
        ),
    ] {
        let (code, _, err) = strength_with(items, fillings);
        assert_eq!(code, Some(2), "{expected}: {err}");
        assert!(err.contains(expected), "{expected}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
    }
}

#[test]
fn special_and_missing_tables_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let mesh = std::fs::canonicalize("vessels/meshes/box-barge.gdf").unwrap();
    let base = std::fs::read_to_string("vessels/barge-loading.toml")
        .unwrap()
        .replace("meshes/box-barge.gdf", mesh.to_str().unwrap());
    for (table, expected) in [
        ("/dev/zero", "/dev/zero"),
        ("missing.csv", "missing.csv"),
        (dir.path().to_str().unwrap(), ""),
    ] {
        let vessel = dir.path().join("v.toml");
        std::fs::write(&vessel, base.replace("loading/barge-items.csv", table)).unwrap();
        let (code, _, err) = common::hydro_run(&["stability", vessel.to_str().unwrap()]);
        assert_eq!(code, Some(2), "{table}: {err}");
        assert!(err.contains(expected), "{table}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
    }
    // A FIFO nobody writes to does not hang the run.
    let fifo = dir.path().join("fifo.csv");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    if made.is_ok_and(|s| s.success()) {
        let vessel = dir.path().join("v.toml");
        std::fs::write(
            &vessel,
            base.replace("loading/barge-items.csv", fifo.to_str().unwrap()),
        )
        .unwrap();
        let (code, _, err) = common::hydro_run(&["stability", vessel.to_str().unwrap()]);
        assert_eq!(code, Some(2), "{err}");
    }
    // A table and the file's own filling: the table's, with a note.
    let with_filling = base.replace("height = 2.0\n", "height = 2.0\npercent = 10.0\n");
    let vessel = dir.path().join("v.toml");
    std::fs::write(&vessel, with_filling).unwrap();
    std::fs::create_dir_all(dir.path().join("loading")).unwrap();
    std::fs::write(dir.path().join("loading/barge-items.csv"), ITEMS).unwrap();
    std::fs::write(dir.path().join("loading/barge-fillings.csv"), FILLINGS).unwrap();
    let (code, v, err) =
        common::hydro_run(&["strength", vessel.to_str().unwrap(), "--format", "json"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(err.contains("tank 'forepeak': its filling from"), "{err}");
    let (_, shipped, _) =
        common::hydro_run(&["strength", "vessels/barge-loading.toml", "--format", "json"]);
    assert_eq!(v["stations"], shipped["stations"]);
}
