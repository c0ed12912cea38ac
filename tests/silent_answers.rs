//! Issue 33, "Nothing silent, II": inputs that gave a plausible wrong answer
//! with exit 0 (a sea outside the grid, two commands that disagreed,
//! implausible values, unstable bodies, a VERES speed the run does not
//! have, a duration too short for a maximum, damage sinkage) now give the
//! right answer, a warning naming the cause, or a refusal naming the field.

mod common;

use common::hydro_run;

/// The rows of `key` in a JSON report.
fn rows<'a>(v: &'a serde_json::Value, key: &str) -> &'a Vec<serde_json::Value> {
    v[key]
        .as_array()
        .unwrap_or_else(|| panic!("no {key} in {v}"))
}

fn number(v: &serde_json::Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("no number {key} in {v}"))
}

/// Simpson's rule on samples of a uniform grid (an odd count).
fn simpson_samples(omega: &[f64], f: &[f64]) -> f64 {
    let n = omega.len();
    assert!(n % 2 == 1 && n >= 3, "{n} samples");
    let h = (omega[n - 1] - omega[0]) / (n - 1) as f64;
    for pair in omega.windows(2) {
        assert!(
            ((pair[1] - pair[0]) / h - 1.0).abs() < 1e-6,
            "not uniform: {pair:?}"
        );
    }
    let inner: f64 = (1..n - 1)
        .map(|k| if k % 2 == 1 { 4.0 } else { 2.0 } * f[k])
        .sum();
    h / 3.0 * (f[0] + inner + f[n - 1])
}

/// Simpson's rule on each interval between consecutive `nodes` (which the
/// grid `omega` holds), added up.
fn simpson_between_nodes(nodes: &[f64], omega: &[f64], f: &[f64]) -> f64 {
    let at = |w: f64| {
        omega
            .iter()
            .position(|&o| o == w)
            .unwrap_or_else(|| panic!("the grid does not hold the data's ω = {w}"))
    };
    nodes
        .windows(2)
        .map(|pair| {
            let (a, b) = (at(pair[0]), at(pair[1]));
            simpson_samples(&omega[a..=b], &f[a..=b])
        })
        .sum()
}

#[test]
fn motions_m0_is_simpsons_rule_over_rao_omegas_on_the_same_grid() {
    // The one method: motions solves the RAOs at each frequency of its grid
    // (A, B and X interpolated there), as `rao --omegas` does; its m0 is
    // then Simpson's rule over |ξ|² S on that grid (on each interval between
    // the data's frequencies, which are its nodes), S from `hydro spectrum`
    // on the same frequencies (1e-9 relative).
    for (vessel, heading, dofs) in [
        (
            "vessels/tanker.toml",
            "180",
            &["surge", "heave", "pitch"][..],
        ),
        ("vessels/tanker.toml", "90", &["sway", "heave", "roll"][..]),
        (
            "vessels/semisub.toml",
            "135",
            &["surge", "heave", "roll", "pitch"][..],
        ),
    ] {
        let sea = ["--type", "jonswap", "--hs", "4", "--tp", "10"];
        let mut args = vec!["motions", vessel];
        args.extend(sea);
        args.extend(["--heading", heading, "--format", "json"]);
        let (code, motions, err) = hydro_run(&args);
        assert_eq!(code, Some(0), "{err}");
        let omega: Vec<f64> = rows(&motions, "rows")
            .iter()
            .map(|r| number(r, "omega_rad_s"))
            .collect();
        let list: Vec<String> = omega.iter().map(|w| format!("{w:?}")).collect();
        let list = list.join(",");
        let (code, rao, err) = hydro_run(&[
            "rao",
            vessel,
            "--heading",
            heading,
            "--omegas",
            &list,
            "--format",
            "json",
        ]);
        assert_eq!(code, Some(0), "{err}");
        let mut spectrum_args = vec!["spectrum"];
        spectrum_args.extend(sea);
        spectrum_args.extend(["--omegas", &list, "--format", "json"]);
        let (code, spectrum, err) = hydro_run(&spectrum_args);
        assert_eq!(code, Some(0), "{err}");
        let s: Vec<f64> = rows(&spectrum, "rows")
            .iter()
            .map(|r| number(r, "S_m2_s_per_rad"))
            .collect();
        let rao_rows = rows(&rao, "rows");
        assert_eq!(rao_rows.len(), omega.len());
        // The data's own frequencies: `rao` without --omegas.
        let (code, own, err) =
            hydro_run(&["rao", vessel, "--heading", heading, "--format", "json"]);
        assert_eq!(code, Some(0), "{err}");
        let nodes: Vec<f64> = rows(&own, "rows")
            .iter()
            .map(|r| number(r, "omega_rad_s"))
            .collect();
        for dof in dofs {
            let unit = if ["roll", "pitch", "yaw"].contains(dof) {
                "deg"
            } else {
                "m"
            };
            let response: Vec<f64> = rao_rows
                .iter()
                .zip(&s)
                .map(|(r, s)| number(r, &format!("{dof}_{unit}_per_m")).powi(2) * s)
                .collect();
            let m0 = simpson_between_nodes(&nodes, &omega, &response);
            let rms = number(&motions["summary"], &format!("{dof}_rms_{unit}"));
            assert!(
                (rms * rms / m0 - 1.0).abs() < 1e-9,
                "{vessel} {heading}° {dof}: motions m0 {} against {m0}",
                rms * rms
            );
        }
    }
}

#[test]
fn a_sea_outside_the_default_grid_is_found_by_the_grid() {
    // JONSWAP Hs 4 m, Tp 0.6 s: its energy lies near 10 rad/s, far above
    // the old 3 rad/s end; the grid follows the spectrum, Hs comes back
    // (within 1e-4 relative), and the sea is steeper than breaking.
    let (code, v, err) = hydro_run(&[
        "spectrum", "--type", "jonswap", "--hs", "4", "--tp", "0.6", "--format", "json",
    ]);
    assert_eq!(code, Some(0), "{err}");
    assert!(
        (number(&v["summary"], "Hs_m") / 4.0 - 1.0).abs() < 1e-4,
        "{}",
        v["summary"]
    );
    assert!(
        err.contains("warning: the sea is steeper than breaking"),
        "{err}"
    );
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    // Modified PM, Hs 3 m, Tz 7 s: Tz within 0.1 % (7.199 s before).
    let (code, v, err) = hydro_run(&[
        "spectrum",
        "--type",
        "modified-pm",
        "--hs",
        "3",
        "--tz",
        "7",
        "--format",
        "json",
    ]);
    assert_eq!(code, Some(0), "{err}");
    assert!(
        (number(&v["summary"], "Tz_s") / 7.0 - 1.0).abs() < 1e-3,
        "{}",
        v["summary"]
    );
    assert!(err.is_empty(), "{err}");
    // A grid given that misses the sea is a warning with the share.
    let (code, v, err) = hydro_run(&[
        "spectrum",
        "--type",
        "jonswap",
        "--hs",
        "4",
        "--tp",
        "10",
        "--omegas",
        "0.02:0.01:0.6",
        "--format",
        "json",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let m0 = number(&v["summary"], "m0_m2");
    // The spectrum's own m0 within DNV's normalisation of Hs²/16 = 1 m².
    let share = format!("{:.2} %", 100.0 * m0 / 1.0);
    assert!(
        err.contains("warning: the frequencies (0.0200 to 0.6000 rad/s) hold"),
        "{err}"
    );
    assert!(err.contains(&share[..2]), "{share}: {err}");
}

#[test]
fn spectrum_options_are_refused_by_name_and_kind() {
    for (args, needles) in [
        (
            &[
                "spectrum", "--type", "jonswap", "--hs", "4", "--tp", "10", "--omegas", "0:0.01:3",
            ][..],
            &["--omegas", "above 0", "ω = 0"][..],
        ),
        (
            &[
                "spectrum", "--type", "jonswap", "--hs", "4", "--tp", "1e-308",
            ],
            &["--tp", "a wave period from 0.05 to 100 s"],
        ),
        (
            &[
                "motions",
                "vessels/tanker.toml",
                "--type",
                "jonswap",
                "--hs",
                "4",
                "--tp",
                "1e-308",
                "--heading",
                "180",
            ],
            &["--tp", "a wave period"],
        ),
        (
            &["spectrum", "--type", "pm", "--wind", "-inf"],
            &["--wind", "'-inf'"],
        ),
        (
            &[
                "spectrum",
                "--type",
                "jonswap",
                "--hs",
                "4",
                "--tp",
                "10",
                "--omegas",
                "-0.1:0.1:1",
            ],
            &["--omegas", "ω = -0.1"],
        ),
        (
            &[
                "motions",
                "vessels/tanker.toml",
                "--type",
                "jonswap",
                "--hs",
                "4",
                "--tp",
                "10",
                "--heading",
                "180",
                "--spreading",
                "-inf",
            ],
            &["--spreading"],
        ),
        (
            &[
                "spectrum", "--type", "jonswap", "--hs", "4", "--tp", "10", "--g", "-inf",
            ],
            &["--g"],
        ),
    ] {
        let (code, _, err) = hydro_run(args);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        for n in needles {
            assert!(err.contains(n), "{args:?}: '{n}' not in {err}");
        }
    }
}

#[test]
fn a_long_echoed_value_is_cut_and_the_option_kept() {
    let digits = "8".repeat(1000);
    let heel = format!("0:1:{digits}");
    let (code, _, err) = hydro_run(&[
        "stability",
        "vessels/coaster-stability.toml",
        "--heel",
        &heel,
    ]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("--heel"), "{err}");
    assert!(
        err.chars().count() < 400,
        "{} characters: {err}",
        err.chars().count()
    );
}

/// A copy of a shipped vessel and its data files into `dir`, its file's
/// text passed through `edit`: the path of the copy.
fn copied_vessel(
    dir: &std::path::Path,
    vessel: &str,
    data: &[&str],
    edit: impl Fn(String) -> String,
) -> std::path::PathBuf {
    for d in data {
        let from = std::path::Path::new("vessels").join(d);
        let to = dir.join(d);
        std::fs::create_dir_all(to.parent().unwrap()).unwrap();
        std::fs::copy(&from, &to).unwrap();
    }
    let text = std::fs::read_to_string(std::path::Path::new("vessels").join(vessel)).unwrap();
    let path = dir.join(vessel);
    std::fs::write(&path, edit(text)).unwrap();
    path
}

#[test]
fn a_body_on_a_negative_restoring_is_said_to_be_unstable_wherever_it_moves() {
    // WEC-Sim's WAMIT sphere with its .hst's C44 and C55 made negative (as
    // its cylinder's are): periods warned before; rao, motions, operability
    // and simulate say it too.
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let files = [
        "sphere.1",
        "sphere.3",
        "sphere.frc",
        "sphere.hst",
        "sphere.out",
        "sphere.pot",
    ];
    let data: Vec<String> = files
        .iter()
        .map(|f| format!("wecsim/sphere-wamit/{f}"))
        .collect();
    let data: Vec<&str> = data.iter().map(String::as_str).collect();
    let vessel = copied_vessel(d, "sphere-wamit.toml", &data, |t| t);
    let hst = d.join("wecsim/sphere-wamit/sphere.hst");
    let text = std::fs::read_to_string(&hst).unwrap();
    let flipped: String = text
        .lines()
        .map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            if f.len() == 3 && ((f[0] == "4" && f[1] == "4") || (f[0] == "5" && f[1] == "5")) {
                format!(
                    "     {}     {}  -{}\n",
                    f[0],
                    f[1],
                    f[2].trim_start_matches('-')
                )
            } else {
                format!("{l}\n")
            }
        })
        .collect();
    std::fs::write(&hst, flipped).unwrap();
    let v = vessel.to_str().unwrap();
    for args in [
        &["rao", v][..],
        &[
            "motions",
            v,
            "--type",
            "jonswap",
            "--hs",
            "2",
            "--tp",
            "8",
            "--heading",
            "0",
        ],
        &[
            "operability",
            v,
            "--scatter",
            "../../vessels/scatter-synthetic.csv",
            "--limit",
            "heave=1m",
        ],
        &[
            "simulate",
            v,
            "--z",
            "0.1",
            "--restoring",
            "linear",
            "--duration",
            "20",
        ],
    ] {
        let mut args = args.to_vec();
        let scatter = std::fs::canonicalize("vessels/scatter-synthetic.csv").unwrap();
        let scatter = scatter.to_str().unwrap().to_string();
        for a in &mut args {
            if a.ends_with("scatter-synthetic.csv") {
                *a = &scatter;
            }
        }
        let (code, _, err) = hydro_run(&args);
        assert!(matches!(code, Some(0 | 2)), "{args:?}: {err}");
        assert!(
            err.contains("warning: ")
                && err.contains("G44 = -")
                && err.contains("statically unstable in roll and pitch"),
            "{args:?}: {err}"
        );
    }
    // The shipped sphere: nothing of the kind.
    let (code, _, err) = hydro_run(&["rao", "vessels/sphere-wamit.toml"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(!err.contains("unstable"), "{err}");
}

#[test]
fn a_veres_speed_the_run_does_not_have_is_refused_naming_those_it_has() {
    let dir = tempfile::tempdir().unwrap();
    let data = [
        "mss/supply/input.re7",
        "mss/supply/input.hyd",
        "mss/supply/input.re8",
    ];
    let vessel = copied_vessel(dir.path(), "supply.toml", &data, |t| {
        t.replace("speed = 0.0", "speed = 5.0")
    });
    let (code, _, err) = hydro_run(&["rao", vessel.to_str().unwrap()]);
    assert_eq!(code, Some(2), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(
        err.contains("hydrodynamics.speed") && err.contains("no speed 5 m/s, only 0 m/s"),
        "{err}"
    );
    // Without a speed, the run's one speed is taken.
    let vessel = copied_vessel(dir.path(), "supply.toml", &data, |t| {
        t.replace("speed = 0.0", "")
    });
    let (code, _, err) = hydro_run(&["periods", vessel.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{err}");
}

#[test]
fn a_duration_shorter_than_a_crossing_says_why_it_has_no_maximum() {
    let (code, v, err) = hydro_run(&[
        "motions",
        "vessels/tanker.toml",
        "--type",
        "jonswap",
        "--hs",
        "4",
        "--tp",
        "10",
        "--heading",
        "180",
        "--duration",
        "3",
        "--format",
        "json",
    ]);
    assert_eq!(code, Some(0), "{err}");
    assert!(v["summary"]["heave_mpm_m"].is_null());
    assert!(
        err.contains("the duration (3 s) holds fewer than one zero up-crossing")
            && err.contains("heave (Tz"),
        "{err}"
    );
    let (_, _, err) = hydro_run(&[
        "motions",
        "vessels/tanker.toml",
        "--type",
        "jonswap",
        "--hs",
        "4",
        "--tp",
        "10",
        "--heading",
        "180",
    ]);
    assert!(!err.contains("zero up-crossing"), "{err}");
}

#[test]
fn damage_sinkage_is_from_the_intact_waterline_and_draughts_as_the_marks_read() {
    // The fore peak flooded: she sinks and trims by the head. Sinkage is
    // the mean draught's increase over the intact one (`hydro stability`'s
    // on the same condition), > 0; each draught is the keel point's depth
    // below the water over cos φ cos θ (formed here from the heel, trim and
    // mean draught: a box barge's keel is flat, so the mark at mid-length
    // reads T_mean).
    let (code, d, err) = hydro_run(&[
        "damage",
        "vessels/barge-damage.toml",
        "--format",
        "json",
        "-q",
    ]);
    assert!(matches!(code, Some(0 | 1)), "{err}");
    let (code, s, err) = hydro_run(&[
        "stability",
        "vessels/barge-damage.toml",
        "--format",
        "json",
        "-q",
    ]);
    assert!(matches!(code, Some(0 | 1)), "{err}");
    let intact = s["equilibrium"]["draught_mean_m"]
        .as_f64()
        .or_else(|| s["summary"]["draught_mean_m"].as_f64())
        .unwrap_or_else(|| panic!("intact mean draught in {s}"));
    let case = &d["cases"][0];
    assert_eq!(case["case"], "fore peak");
    let e = &case["equilibrium"];
    let sinkage = number(e, "sinkage_m");
    assert!(sinkage > 0.0, "{e}");
    assert!(
        (sinkage - (number(e, "draught_mean_m") - intact)).abs() < 1e-9,
        "{e}"
    );
    // Trim by the stern from the marks' own readings, and the marks 60 m
    // apart on the flat keel: tan θ = (T_aft − T_fore) cos θ / 60 … as the
    // mark readings along the ship's vertical: T_aft − T_fore = 60 tan θ.
    let theta = number(e, "trim_deg").to_radians();
    let by_stern = number(e, "draught_aft_m") - number(e, "draught_fore_m");
    assert!(
        (by_stern - 60.0 * theta.tan()).abs() < 1e-9,
        "{by_stern} vs {}",
        60.0 * theta.tan()
    );
    // The curve's upright row is measured the same way (her marks read the
    // same draught there as at the equilibrium, which is upright).
    assert!((number(&rows(case, "gz_curve")[0], "sinkage_m") - sinkage).abs() < 1e-6);
}

#[test]
fn implausible_values_in_the_loading_and_sweep_commands_are_said() {
    // --sweep mass in kg where tonnes were meant: refused, naming it.
    let (code, _, err) = hydro_run(&[
        "periods",
        "vessels/box-barge.toml",
        "--sweep",
        "mass=6000:1000:8000",
    ]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("--sweep mass") && err.contains("masses are in kg"),
        "{err}"
    );
    // A lightship of 1.1 t on a 4920 t barge hull: refused naming it.
    let dir = tempfile::tempdir().unwrap();
    let path = copied_vessel(
        dir.path(),
        "barge-damage.toml",
        &["meshes/box-barge.gdf"],
        |t| t.replacen("mass = 1100.0e3", "mass = 1100.0", 1),
    );
    let (code, _, err) = hydro_run(&["damage", path.to_str().unwrap()]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("lightship.mass") && err.contains("lightship"),
        "{err}"
    );
    // A permissible moment of 30 N·m (MN·m meant): a warning.
    let data = ["meshes/box-barge.gdf"];
    let path = copied_vessel(dir.path(), "barge-strength.toml", &data, |t| {
        t.replace("hogging = 3.0e7", "hogging = 30.0")
            .replace("sagging = 3.0e7", "sagging = 30.0")
    });
    let (code, _, err) = hydro_run(&["strength", path.to_str().unwrap()]);
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("warning: strength.limit[1]") && err.contains("N·m"),
        "{err}"
    );
    let (_, _, err) = hydro_run(&["strength", "vessels/barge-strength.toml"]);
    assert!(!err.contains("warning"), "{err}");
}

#[test]
fn work_past_its_bound_is_refused_up_front_naming_the_options() {
    // Each refused before any work, its message naming the options that
    // bound it; the CPU-time bound of the run shows no work was done.
    let headings: Vec<String> = (0..3600).map(|k| format!("{}", k as f64 * 0.1)).collect();
    let headings = headings.join(",");
    let points: Vec<String> = (0..1000).map(|k| format!("--point=p{k}=1,2,3")).collect();
    let limits: Vec<String> = (0..1000)
        .map(|k| format!("--limit=roll={}deg", 1.0 + k as f64 * 0.01))
        .collect();
    let mut motions = vec![
        "motions",
        "vessels/tanker.toml",
        "--type",
        "jonswap",
        "--hs",
        "4",
        "--tp",
        "10",
        "--heading",
        "180",
        "--spreading",
        "2",
    ];
    motions.extend(points.iter().map(String::as_str));
    let mut operability = vec![
        "operability",
        "vessels/tanker.toml",
        "--scatter",
        "vessels/scatter-synthetic.csv",
    ];
    operability.extend(limits.iter().map(String::as_str));
    let cases: Vec<(Vec<&str>, &[&str])> = vec![
        (
            vec!["tanks", "vessels/tank-shapes.toml", "--step", "1e-20"],
            &["sounding step", "at most 100000"],
        ),
        (
            vec!["rao", "vessels/tanker.toml", "--heading", &headings],
            &["--heading", "at most 360"],
        ),
        (motions, &["--point", "fewer points"]),
        (operability, &["--limit", "operability"]),
        (
            vec![
                "simulate",
                "vessels/tanker.toml",
                "--waves",
                "jonswap:4:10:180",
                "--components",
                "10000",
                "--duration",
                "3600",
            ],
            &["--components", "--duration"],
        ),
    ];
    for (args, needles) in cases {
        let (code, _, err) = common::hydro_bounded(&args, 20);
        assert_eq!(code, Some(2), "{:?}: {err}", &args[..3]);
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        for n in needles {
            assert!(err.contains(n), "{:?}: '{n}' not in {err}", &args[..3]);
        }
    }
}

#[test]
fn a_thousand_tanks_at_a_fine_step_are_refused_by_their_work_in_all() {
    // 1000 box tanks at 1e-4 m: 20 001 soundings each (within a tank's
    // bound), 2e7 × 6 faces in all: refused before any table is made.
    let dir = tempfile::tempdir().unwrap();
    let mut text = std::fs::read_to_string("vessels/tank-shapes.toml").unwrap();
    let cut = text.find("[[tank]]").unwrap();
    text.truncate(cut);
    for k in 0..1000 {
        text += &format!(
            "[[tank]]\nname = \"t{k}\"\nx = {}\ny = 0.0\nz = 3.0\nlength = 0.05\nbreadth = 2.0\nheight = 2.0\npercent = 50.0\n",
            -40.0 + 0.08 * k as f64
        );
    }
    let path = dir.path().join("tanks.toml");
    std::fs::write(&path, text).unwrap();
    let (code, _, err) =
        common::hydro_bounded(&["tanks", path.to_str().unwrap(), "--step", "1e-4"], 20);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("sounding step") && err.contains("over all 1000 tanks"),
        "{err}"
    );
    // At the default step, the tables are made.
    let (code, _, err) = common::hydro_bounded(&["tanks", path.to_str().unwrap(), "-q"], 60);
    assert_eq!(code, Some(0), "{err}");
}

#[test]
fn a_table_with_an_endless_line_is_refused_at_that_line() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // A loading table: a 100 MB line (under the data bound, over the
    // documents'); a 1 MB line (under both, over a row's).
    let data = [
        "meshes/box-barge.gdf",
        "loading/barge-items.csv",
        "loading/barge-fillings.csv",
    ];
    let path = copied_vessel(d, "barge-loading.toml", &data, |t| t);
    let items = d.join("loading/barge-items.csv");
    let mut text = std::fs::read_to_string(&items).unwrap();
    text += &"1".repeat(1 << 20);
    text += "\n";
    std::fs::write(&items, &text).unwrap();
    let (code, _, err) = common::hydro_bounded(&["stability", path.to_str().unwrap()], 20);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("barge-items.csv") && err.contains("not a table"),
        "{err}"
    );
    let huge = format!("{}\n", "x".repeat(100 << 20));
    std::fs::write(&items, &huge).unwrap();
    let (code, _, err) = common::hydro_bounded(&["stability", path.to_str().unwrap()], 20);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("barge-items.csv") && err.contains("MiB"),
        "{err}"
    );
    // An added-mass CSV whose header is 1 MB long.
    let table = d.join("a.csv");
    std::fs::write(&table, format!("omega{}\n0.5,1\n", ",a33".repeat(1 << 18))).unwrap();
    let vessel = d.join("v.toml");
    std::fs::write(
        &vessel,
        "name = \"v\"\nkind = \"surface\"\ntype = \"offshore\"\n[particulars]\nlpp = 50.0\nbeam = 10.0\ndraft = 2.0\nvolume = 900.0\n[gravity]\nz = -1.0\n[buoyancy]\nkb = 1.0\n[waterplane]\nc_wp = 0.9\nc_il = 0.7\n[hydrodynamics]\ntable = \"a.csv\"\n",
    )
    .unwrap();
    let (code, _, err) = common::hydro_bounded(&["periods", vessel.to_str().unwrap()], 20);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("a.csv:1:") && err.contains("not a table"),
        "{err}"
    );
}

#[test]
fn every_file_argument_takes_standard_input() {
    use std::io::Write;
    let run = |args: &[&str], input: &[u8]| {
        let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_hydro"))
            .args(args)
            .stdin(std::process::Stdio::piped())
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        // A run refused before it reads (two `-` arguments) closes its input: a
        // broken pipe is then the expected end of the write, not a failure.
        if let Err(e) = child.stdin.take().unwrap().write_all(input) {
            assert_eq!(e.kind(), std::io::ErrorKind::BrokenPipe, "{e}");
        }
        let out = child.wait_with_output().unwrap();
        (
            out.status.code(),
            out.stdout,
            String::from_utf8_lossy(&out.stderr).into_owned(),
        )
    };
    let file = |args: &[&str]| {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_hydro"))
            .args(args)
            .output()
            .unwrap();
        (out.status.code(), out.stdout)
    };
    let criteria = std::fs::read("vessels/criteria/coaster-crane.toml").unwrap();
    let scatter = std::fs::read("vessels/scatter-synthetic.csv").unwrap();
    for (with_stdin, with_file, input) in [
        (
            vec![
                "stability",
                "vessels/coaster-stability.toml",
                "--criteria",
                "-",
                "--format",
                "json",
            ],
            vec![
                "stability",
                "vessels/coaster-stability.toml",
                "--criteria",
                "vessels/criteria/coaster-crane.toml",
                "--format",
                "json",
            ],
            criteria.clone(),
        ),
        (
            vec![
                "operability",
                "vessels/tanker.toml",
                "--scatter",
                "-",
                "--limit",
                "roll=6deg",
                "--format",
                "json",
            ],
            vec![
                "operability",
                "vessels/tanker.toml",
                "--scatter",
                "vessels/scatter-synthetic.csv",
                "--limit",
                "roll=6deg",
                "--format",
                "json",
            ],
            scatter.clone(),
        ),
    ] {
        let (code, out, err) = run(&with_stdin, &input);
        let (code_file, out_file) = file(&with_file);
        assert_eq!(code, code_file, "{with_stdin:?}: {err}");
        // The same report, but for the name the table goes by.
        let json = |bytes: &[u8]| {
            let mut v: serde_json::Value = serde_json::from_slice(bytes).unwrap();
            v.as_object_mut().unwrap().remove("scatter");
            v
        };
        assert!(
            json(&out) == json(&out_file),
            "{with_stdin:?}: the reports differ"
        );
    }
    // Standard input is read once: two file arguments of `-` are refused.
    let (code, _, err) = run(&["stability", "-", "--criteria", "-"], &criteria);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("read once"), "{err}");
}

#[test]
fn damaged_data_files_are_named_with_the_entry_that_is_wrong() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let data = [
        "mss/tanker/tanker.1",
        "mss/tanker/tanker.3",
        "mss/tanker/tanker.frc",
        "mss/tanker/tanker.hst",
        "mss/tanker/tanker.out",
        "mss/tanker/tanker.pot",
    ];
    let vessel = copied_vessel(d, "tanker.toml", &data, |t| t);
    let frc = d.join("mss/tanker/tanker.frc");
    let original = std::fs::read_to_string(&frc).unwrap();
    // Every entry of the mass matrix and the external matrices in turn made
    // 3.4e38 (a float's largest): refused naming the .frc.
    let lines: Vec<&str> = original.lines().collect();
    let mut refused = 0;
    for (k, line) in lines.iter().enumerate().skip(5) {
        let fields: Vec<&str> = line.split_whitespace().collect();
        if fields.len() != 6 {
            continue;
        }
        for c in 0..6 {
            let mut changed: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
            let mut f = fields.clone();
            f[c] = "3.4e38";
            changed[k] = f.join(" ");
            std::fs::write(&frc, changed.join("\n") + "\n").unwrap();
            let (code, _, err) = hydro_run(&["periods", vessel.to_str().unwrap(), "-q"]);
            assert_eq!(code, Some(2), "line {} entry {c}: {err}", k + 1);
            assert!(
                err.contains("tanker.frc") || err.contains("hydrodynamics"),
                "line {} entry {c}: {err}",
                k + 1
            );
            refused += 1;
        }
    }
    assert!(refused >= 108, "{refused}");
    // A Capytaine dataset whose variables' types are wrong (doubles read as
    // floats): named by the file and the variable.
    let nc = d.join("sphere.nc");
    let mut bytes =
        std::fs::read("vessels/wecsim/sphere-capytaine/sphere_hydrodynamics.nc").unwrap();
    let at = netcdf_type_offset(&bytes, "added_mass");
    assert_eq!(bytes[at..at + 4], [0, 0, 0, 6], "a double");
    bytes[at + 3] = 5;
    std::fs::write(&nc, bytes).unwrap();
    std::fs::write(
        d.join("sphere.toml"),
        std::fs::read_to_string("vessels/sphere-capytaine.toml")
            .unwrap()
            .replace(
                "wecsim/sphere-capytaine/sphere_hydrodynamics.nc",
                "sphere.nc",
            ),
    )
    .unwrap();
    let (code, _, err) = hydro_run(&["periods", d.join("sphere.toml").to_str().unwrap()]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("sphere.nc") && err.contains("variable 'added_mass'"),
        "{err}"
    );
}

/// The offset of a variable's type field in a NetCDF-3 classic header,
/// walked here after the format's specification (Unidata's "NetCDF Classic
/// Format"): magic, numrecs, the dimension list, the global attributes,
/// then each variable's name, dimension ids, attributes, type, size, begin.
fn netcdf_type_offset(bytes: &[u8], wanted: &str) -> usize {
    let mut at = 8;
    let u32_at = |at: &mut usize| {
        let v = u32::from_be_bytes(bytes[*at..*at + 4].try_into().unwrap()) as usize;
        *at += 4;
        v
    };
    let name = |at: &mut usize| {
        let n = u32_at(at);
        let s = String::from_utf8_lossy(&bytes[*at..*at + n]).into_owned();
        *at += n.div_ceil(4) * 4;
        s
    };
    let attributes = |at: &mut usize| {
        let (_, n) = (u32_at(at), u32_at(at));
        for _ in 0..n {
            name(at);
            let (kind, count) = (u32_at(at), u32_at(at));
            let size = [0, 1, 1, 2, 4, 4, 8][kind];
            *at += (count * size).div_ceil(4) * 4;
        }
    };
    let (_, dims) = (u32_at(&mut at), u32_at(&mut at));
    for _ in 0..dims {
        name(&mut at);
        u32_at(&mut at);
    }
    attributes(&mut at);
    let (_, vars) = (u32_at(&mut at), u32_at(&mut at));
    let offset64 = bytes[3] == 2;
    for _ in 0..vars {
        let n = name(&mut at);
        let ndims = u32_at(&mut at);
        at += 4 * ndims;
        attributes(&mut at);
        if n == wanted {
            return at;
        }
        at += 8 + if offset64 { 8 } else { 4 };
    }
    panic!("no variable {wanted}")
}
