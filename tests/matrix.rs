//! Every subcommand on every shipped vessel (issue 12): it runs where it makes
//! sense (exit 0 or 1), and elsewhere says why in one line naming the file
//! (exit 2). What "makes sense" is read from the file's sections here.

mod common;

#[test]
fn every_subcommand_on_every_shipped_vessel() {
    let dir = tempfile::tempdir().unwrap();
    let vessels = common::shipped_vessels();
    assert!(vessels.len() >= 18);
    let mut ran = 0;
    for path in &vessels {
        let text = std::fs::read_to_string(path).unwrap();
        let vessel = path.to_str().unwrap();
        let out = dir.path().join("export");
        let commands = common::subcommands_for(&text, out.to_str().unwrap());
        for (args, makes_sense) in commands {
            let mut all = vec![args[0], vessel];
            all.extend(args[1..].iter().copied());
            all.push("-q");
            let (code, _, err) = common::hydro_run(&all);
            let what = format!("hydro {}", all.join(" "));
            if makes_sense {
                assert!(matches!(code, Some(0) | Some(1)), "{what}: {err}");
            } else {
                assert_eq!(code, Some(2), "{what} should be refused: {err}");
                assert_eq!(err.trim().lines().count(), 1, "{what}: {err}");
                assert!(
                    err.starts_with("hydro: error: vessels/"),
                    "{what}: names no file: {err}"
                );
                // The reason names what is missing or what the file is for.
                let reasons = [
                    "missing",
                    "no tanks",
                    "fewer than 3",
                    "hydro stability",
                    "no added-mass",
                    "no wave excitation",
                    "open",
                    "has a shape",
                ];
                assert!(
                    reasons.iter().any(|r| err.contains(r)),
                    "{what}: says no reason: {err}"
                );
            }
            ran += 1;
        }
    }
    assert!(ran >= 198, "{ran}");
}

#[test]
fn an_underwater_vehicles_metacentric_height_is_bg() {
    // No waterplane: BM = 0 and GM_T = GM_L = BG_z (reference §2: G44 = G55
    // = BG_z W for a neutrally buoyant body), 0.05 m for the shipped ROV.
    let (code, gm, err) = common::hydro_run(&["gm", "vessels/rov.toml", "--format", "json"]);
    assert!(matches!(code, Some(0) | Some(1)), "{err}");
    let (_, g, _) = common::hydro_run(&["restoring", "vessels/rov.toml", "--format", "json"]);
    let weight = 150.0 * 9.81;
    for (key, d) in [("GM_T_m", 3), ("GM_L_m", 4)] {
        let gm = gm[key].as_f64().unwrap();
        assert!((gm - 0.05).abs() < 1e-12, "{key} {gm}");
        let from_g = g["G_SI"][d][d].as_f64().unwrap() / weight;
        assert!((from_g - gm).abs() < 1e-9, "{key}: {from_g} vs {gm}");
    }
    assert_eq!(gm["BM_T_m"], 0.0);
}
