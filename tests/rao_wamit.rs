//! hydro's motion RAOs of the MSS WAMIT runs, from their `.1`, `.hst`,
//! `.frc`, `.out` and `.3`, against WAMIT's own RAOs of the same runs (`.4`,
//! read here by a parser of the test's own). hydro's RAOs are in BODY axes and
//! its headings; WAMIT's are turned into them by T = diag(1, −1, −1, 1, −1, −1)
//! and β = −BETA (docs/waves.md).

mod common;

use hydro::input::vessel_file::load_vessel;
use hydro::physics::hydrostatics::restoring::restoring_matrix;
use hydro::physics::motion::periods::OscillationProblem;
use hydro::physics::waves::{Complex, motion_raos};
use std::collections::HashMap;
use std::path::Path;

const TO_BODY: [f64; 6] = [1.0, -1.0, -1.0, 1.0, -1.0, -1.0];

/// WAMIT's `.4`: (period, BETA in degrees, DOF 0..6) → ξ̄ (Re, Im).
fn read_wamit_raos(path: &str) -> HashMap<(u64, u64, usize), Complex<f64>> {
    let text = std::fs::read_to_string(path).unwrap();
    text.lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|t| t.parse().unwrap()).collect();
            assert_eq!(v.len(), 7, "{l}");
            (
                (v[0].to_bits(), v[1].to_bits(), v[2] as usize - 1),
                Complex::new(v[5], v[6]),
            )
        })
        .collect()
}

/// Per DOF: the largest relative amplitude error and phase error (deg) over
/// the rows where WAMIT's |ξ| exceeds 5 % of that DOF's largest, and how many
/// rows were compared.
fn agreement(vessel: &str, reference: &str) -> [(f64, f64, usize); 6] {
    let loaded = load_vessel(Path::new(vessel)).unwrap();
    let dynamics = loaded.dynamics.as_ref().unwrap();
    let problem = OscillationProblem::new(&restoring_matrix(&loaded.vessel).unwrap(), dynamics);
    let raos = motion_raos(&problem, &loaded.excitation().unwrap()).unwrap();
    let wamit = read_wamit_raos(reference);
    let mut largest = [0.0f64; 6];
    for (&(_, _, i), x) in &wamit {
        largest[i] = largest[i].max(x.norm());
    }
    let full_turn = 2.0 * std::f64::consts::PI;
    let mut result = [(0.0f64, 0.0f64, 0usize); 6];
    for (&(period, beta, i), reference) in &wamit {
        let (period, beta) = (f64::from_bits(period), f64::from_bits(beta));
        let omega = full_turn / period;
        let k = raos
            .omega
            .iter()
            .position(|w| (w - omega).abs() < 1e-9 * omega)
            .unwrap();
        let ours_beta = (-beta.to_radians()).rem_euclid(full_turn);
        let h = raos
            .headings
            .iter()
            .position(|b| (b - ours_beta).abs() < 1e-9)
            .unwrap();
        let ours = raos.motion[h][k][i] * TO_BODY[i];
        if reference.norm() > 0.05 * largest[i] {
            let amplitude = (ours.norm() - reference.norm()).abs() / reference.norm();
            let phase =
                ((ours.arg() - reference.arg()).to_degrees() + 540.0).rem_euclid(360.0) - 180.0;
            let r = &mut result[i];
            *r = (r.0.max(amplitude), r.1.max(phase.abs()), r.2 + 1);
        }
    }
    result
}

#[test]
fn the_tankers_raos_equal_wamits_own_within_one_percent_and_three_degrees() {
    let a = agreement("vessels/tanker.toml", "tests/data/mss/tanker.4");
    for (i, (amplitude, phase, n)) in a.iter().enumerate() {
        eprintln!(
            "tanker DOF {}: {n} rows, amplitude {:.3e}, phase {:.3}°",
            i + 1,
            amplitude,
            phase
        );
    }
    for (i, (amplitude, phase, n)) in a.iter().enumerate() {
        // Sway, roll and yaw vanish in head and following seas only; the
        // other headings give every DOF rows to compare.
        assert!(*n > 100, "DOF {}: only {n} rows compared", i + 1);
        assert!(
            *amplitude < 0.01,
            "DOF {}: amplitude off by {amplitude}",
            i + 1
        );
        assert!(*phase < 3.0, "DOF {}: phase off by {phase}°", i + 1);
    }
}

#[test]
fn the_semisubmersibles_raos_against_wamits_own() {
    let a = agreement("vessels/semisub.toml", "tests/data/mss/semisub.4");
    for (i, (amplitude, phase, n)) in a.iter().enumerate() {
        eprintln!(
            "semisub DOF {}: {n} rows, amplitude {:.3e}, phase {:.3}°",
            i + 1,
            amplitude,
            phase
        );
    }
}

/// A copy of the tanker's run in a folder of its own, with its `.3` as
/// `excitation` makes it (`None`: no `.3`).
fn tanker_copy(excitation: Option<&dyn Fn(&str) -> String>) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("mss/tanker");
    std::fs::create_dir_all(&run).unwrap();
    for ext in ["1", "hst", "frc", "out", "pot"] {
        let name = format!("tanker.{ext}");
        std::fs::copy(format!("vessels/mss/tanker/{name}"), run.join(&name)).unwrap();
    }
    if let Some(change) = excitation {
        let text = std::fs::read_to_string("vessels/mss/tanker/tanker.3").unwrap();
        std::fs::write(run.join("tanker.3"), change(&text)).unwrap();
    }
    std::fs::copy("vessels/tanker.toml", dir.path().join("tanker.toml")).unwrap();
    dir
}

#[test]
fn a_damaged_excitation_file_stops_rao_only() {
    // Cut in the middle of a row: `rao` says so, naming the file and the
    // line; the commands that do not need the excitation do not read it.
    let in_row: &dyn Fn(&str) -> String = &|t: &str| t[..t.len() / 2 + 40].to_string();
    let dir = tanker_copy(Some(in_row));
    let vessel = dir.path().join("tanker.toml");
    let vessel = vessel.to_str().unwrap();
    let (code, _, err) = common::hydro_run(&["rao", vessel]);
    assert_eq!(code, Some(2), "{err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(
        err.contains("tanker.3") && err.contains("expected 7 columns"),
        "{err}"
    );
    let (code, _, err) = common::hydro_run(&["periods", vessel, "-q"]);
    assert_eq!(code, Some(0), "{err}");
}

/// `rao` of a tanker copy at head seas as (ω, JSON row), and its stderr.
fn head_sea_raos(vessel: &str) -> (Vec<(f64, serde_json::Value)>, String) {
    let (code, json, err) =
        common::hydro_run(&["rao", vessel, "--heading", "180", "--format", "json"]);
    assert_eq!(code, Some(0), "{err}");
    let rows = json["rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| (r["omega_rad_s"].as_f64().unwrap(), r.clone()))
        .collect();
    (rows, err)
}

#[test]
fn an_excitation_on_other_frequencies_than_a_and_b_is_met_inside_their_range() {
    // The tanker's .3 (58 periods, as its .1): (1) cut to its first 29
    // periods, (2) every other period and the first period's rows again at 0.5 s,
    // outside the .1's 1.05–164 s, (3) every period 1 % shorter. Each is
    // solved where A and B are known, with a note; at the .1's own
    // frequencies the RAOs are the whole file's exactly; outside, left out.
    let full = head_sea_raos("vessels/tanker.toml").0;
    let periods: Vec<String> = {
        let text = std::fs::read_to_string("vessels/mss/tanker/tanker.3").unwrap();
        let mut p: Vec<String> = Vec::new();
        for l in text.lines() {
            let first = l.split_whitespace().next().unwrap().to_string();
            if p.last() != Some(&first) {
                p.push(first);
            }
        }
        p
    };
    assert_eq!(periods.len(), 58);
    let keep_periods = |keep: &dyn Fn(usize) -> bool, t: &str| -> String {
        t.lines()
            .filter(|l| {
                let first = l.split_whitespace().next().unwrap();
                keep(periods.iter().position(|p| p == first).unwrap())
            })
            .map(|l| format!("{l}\n"))
            .collect()
    };
    let first_half: &dyn Fn(&str) -> String = &|t| keep_periods(&|k| k < 29, t);
    let every_other: &dyn Fn(&str) -> String = &|t| {
        let mut s = keep_periods(&|k| k % 2 == 0, t);
        // The first period's rows again at 0.5 s: shorter than any the .1
        // holds.
        for l in t
            .lines()
            .filter(|l| l.trim_start().starts_with("0.105000E+01"))
        {
            s += &l.replacen("0.105000E+01", "0.500000E+00", 1);
            s += "\n";
        }
        s
    };
    for (change, rows, says) in [
        (
            first_half,
            29,
            "holds 29 of the added mass and damping's 58",
        ),
        (every_other, 29, "lie outside the added mass and damping's"),
    ] {
        let dir = tanker_copy(Some(change));
        let vessel = dir.path().join("tanker.toml");
        let (ours, err) = head_sea_raos(vessel.to_str().unwrap());
        assert!(err.contains(says), "{err}");
        assert_eq!(ours.len(), rows, "{err}");
        for (w, row) in &ours {
            let (_, whole) = full.iter().find(|(v, _)| v == w).expect("a .1 frequency");
            assert_eq!(row, whole, "ω {w}");
        }
    }
    let shorter: &dyn Fn(&str) -> String = &|t| {
        t.lines()
            .map(|l| {
                let (p, rest) = l.trim_start().split_once(' ').unwrap();
                format!("{:E} {rest}\n", p.parse::<f64>().unwrap() * 0.99)
            })
            .collect()
    };
    let dir = tanker_copy(Some(shorter));
    let vessel = dir.path().join("tanker.toml");
    let (ours, err) = head_sea_raos(vessel.to_str().unwrap());
    assert!(err.contains("A and B are interpolated there"), "{err}");
    // The shortest period, 1 % beyond the .1's 1.05 s, is left out (the
    // longest stays inside: the .1 holds A at ω = 0).
    assert!(
        err.contains("1 of the excitation's 58 frequencies lie outside"),
        "{err}"
    );
    assert_eq!(ours.len(), 57);
}

#[test]
fn a_run_without_its_excitation_says_so() {
    let dir = tanker_copy(None);
    let vessel = dir.path().join("tanker.toml");
    let (code, _, err) = common::hydro_run(&["rao", vessel.to_str().unwrap()]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("no wave excitation") && err.contains(".3"),
        "{err}"
    );
}

#[test]
fn the_printed_raos_are_the_librarys_in_degrees() {
    // The JSON of `hydro rao` against the library's numbers at head seas.
    let (code, json, err) = common::hydro_run(&[
        "rao",
        "vessels/tanker.toml",
        "--heading",
        "180",
        "--format",
        "json",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let loaded = load_vessel(Path::new("vessels/tanker.toml")).unwrap();
    let problem = OscillationProblem::new(
        &restoring_matrix(&loaded.vessel).unwrap(),
        loaded.dynamics.as_ref().unwrap(),
    );
    let excitation = loaded.excitation().unwrap();
    let h = excitation
        .headings
        .iter()
        .position(|b| (b - std::f64::consts::PI).abs() < 1e-12)
        .unwrap();
    let rows = json["rows"].as_array().unwrap();
    assert_eq!(rows.len(), excitation.omega.len());
    for (row, (omega, x)) in rows
        .iter()
        .zip(excitation.omega.iter().zip(&excitation.force[h]))
    {
        let xi = hydro::physics::waves::motion_rao(&problem, *omega, x).unwrap();
        assert_eq!(row["omega_rad_s"], *omega);
        assert!(
            (row["pitch_deg_per_m"].as_f64().unwrap() - xi[4].norm().to_degrees()).abs() < 1e-12
        );
        assert!((row["heave_phase_deg"].as_f64().unwrap() - xi[2].arg().to_degrees()).abs() < 1e-9);
    }
}

#[test]
fn a_points_motion_is_heave_and_pitch_and_roll_combined() {
    // At r = (100, 10, −20) m (forward, starboard, above CO): s_z = ξ₃ + ξ₄ r_y
    // − ξ₅ r_x (θ × r, small rotations), rebuilt here from the printed CO rows.
    let (code, json, err) = common::hydro_run(&[
        "rao",
        "vessels/tanker.toml",
        "--heading",
        "150",
        "--point",
        "100,10,-20",
        "--format",
        "json",
        "-q",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let co = json["rows"].as_array().unwrap();
    let point = &json["points"][0];
    assert_eq!(
        (point["x_m"].as_f64(), point["z_m"].as_f64()),
        (Some(100.0), Some(-20.0))
    );
    let rows = point["rows"].as_array().unwrap();
    assert_eq!(rows.len(), co.len());
    let c = |r: &serde_json::Value, amplitude: &str, phase: &str, scale: f64| {
        Complex::from_polar(
            r[amplitude].as_f64().unwrap() * scale,
            r[phase].as_f64().unwrap().to_radians(),
        )
    };
    let rad = 1f64.to_radians();
    for (p, r) in rows.iter().zip(co) {
        let sz = c(r, "heave_m_per_m", "heave_phase_deg", 1.0)
            + c(r, "roll_deg_per_m", "roll_phase_deg", rad) * 10.0
            - c(r, "pitch_deg_per_m", "pitch_phase_deg", rad) * 100.0;
        let printed = p["z_m_per_m"].as_f64().unwrap();
        assert!(
            (printed - sz.norm()).abs() < 1e-9 * sz.norm().max(1e-6),
            "T = {}",
            p["T_s"]
        );
        let omega = p["omega_rad_s"].as_f64().unwrap();
        assert!(
            (p["z_acceleration_m_s2_per_m"].as_f64().unwrap() - omega * omega * printed).abs()
                < 1e-12 * (1.0 + printed)
        );
    }
}

#[test]
fn a_heading_between_the_datas_is_the_mean_of_its_neighbours_raos() {
    // The excitation is linear in Re and Im between 40° and 50°, and the
    // equation of motion is linear: ξ(45°) = (ξ(40°) + ξ(50°))/2 exactly.
    let loaded = load_vessel(Path::new("vessels/tanker.toml")).unwrap();
    let problem = OscillationProblem::new(
        &restoring_matrix(&loaded.vessel).unwrap(),
        loaded.dynamics.as_ref().unwrap(),
    );
    let excitation = loaded.excitation().unwrap();
    let headings = [40f64.to_radians(), 45f64.to_radians(), 50f64.to_radians()];
    let study = hydro::physics::waves::rao_study(&hydro::physics::waves::RaoRequest {
        problem: &problem,
        excitation: &excitation,
        headings: Some(&headings),
        omegas: None,
    })
    .unwrap();
    assert_eq!(study.interpolated, [45f64.to_radians()]);
    let m = &study.raos.motion;
    for (k, ((a, between), b)) in m[0].iter().zip(&m[1]).zip(&m[2]).enumerate() {
        for i in 0..6 {
            let mean = (a[i] + b[i]) * 0.5;
            assert!(
                (between[i] - mean).norm() <= 1e-9 * mean.norm().max(1e-12),
                "ω {k}, DOF {i}"
            );
        }
    }
}

#[test]
#[cfg(unix)]
fn an_endless_excitation_file_is_refused_in_one_line() {
    // `.3` as /dev/zero: the size bound stops the read; `periods` never reads it.
    let dir = tanker_copy(None);
    std::os::unix::fs::symlink("/dev/zero", dir.path().join("mss/tanker/tanker.3")).unwrap();
    let vessel = dir.path().join("tanker.toml");
    let vessel = vessel.to_str().unwrap();
    let (code, _, err) = common::hydro_run(&["rao", vessel, "-q"]);
    assert_eq!(code, Some(2), "{err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains("tanker.3") && err.contains("MiB"), "{err}");
    let (code, _, err) = common::hydro_run(&["periods", vessel, "-q"]);
    assert_eq!(code, Some(0), "{err}");
}

#[test]
fn rao_omegas_outside_the_data_are_refused_in_one_line() {
    for (omegas, expected) in [
        ("0.01:0.1:1.0", "within the excitation's"),
        ("0.3:0:1.0", "--omegas"),
        ("0.3:1e-7:1.0", "--omegas"),
    ] {
        let (code, _, err) = common::hydro_run(&[
            "rao",
            "vessels/tanker.toml",
            "--heading",
            "180",
            "--omegas",
            omegas,
        ]);
        assert_eq!(code, Some(2), "{omegas}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert!(err.contains(expected), "{omegas}: {err}");
    }
    // Inside them: one row a frequency asked for.
    let (code, json, err) = common::hydro_run(&[
        "rao",
        "vessels/tanker.toml",
        "--heading",
        "180",
        "--omegas",
        "0.3:0.05:1.0",
        "--format",
        "json",
        "-q",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let rows = json["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 15);
    assert!((rows[3]["omega_rad_s"].as_f64().unwrap() - 0.45).abs() < 1e-12);
}

#[test]
fn headings_asked_in_any_order_give_the_same_rows_in_increasing_heading() {
    // A user's `--heading 180,90,135,90` with `--omegas`: each heading once,
    // in increasing order, the same numbers as asked in order.
    let run = |headings: &str| {
        let (code, json, err) = common::hydro_run(&[
            "rao",
            "vessels/tanker.toml",
            "--heading",
            headings,
            "--omegas",
            "0.3:0.1:0.9",
            "--format",
            "json",
            "-q",
        ]);
        assert_eq!(code, Some(0), "{headings}: {err}");
        json["rows"].clone()
    };
    let sorted = run("90,135,180");
    assert_eq!(run("180,90,135,90"), sorted);
    let headings: Vec<f64> = sorted
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["heading_deg"].as_f64().unwrap())
        .collect();
    assert_eq!(headings.len(), 21);
    assert!(headings.windows(2).all(|w| w[0] <= w[1]), "{headings:?}");
}

#[test]
fn in_long_waves_a_free_ship_heaves_with_the_water_and_pitches_with_its_slope() {
    // ω → 0: the hull follows the surface, heave → ζ (BODY z down: amplitude
    // 1, phase 180°) and pitch → the wave slope k ζ, k = ω²/g, leading the
    // crest at CO by 90° in head seas (the bow rises ahead of the crest). At
    // the tanker's longest period (164 s, k L = 0.045): heave within 1e-3,
    // pitch within 1 % and 2°; the semi-submersible's heave at 100 s too.
    let lowest = |vessel: &str| {
        let (code, json, err) =
            common::hydro_run(&["rao", vessel, "--heading", "180", "--format", "json", "-q"]);
        assert_eq!(code, Some(0), "{err}");
        json["rows"][0].clone()
    };
    let r = lowest("vessels/tanker.toml");
    let w = r["omega_rad_s"].as_f64().unwrap();
    let f = |k: &str| r[k].as_f64().unwrap();
    assert!((f("heave_m_per_m") - 1.0).abs() < 1e-3, "{r}");
    assert!((f("heave_phase_deg").abs() - 180.0).abs() < 0.1, "{r}");
    let slope = (w * w / 9.81).to_degrees();
    assert!(
        (f("pitch_deg_per_m") / slope - 1.0).abs() < 0.01,
        "{} vs {slope}",
        f("pitch_deg_per_m")
    );
    assert!((f("pitch_phase_deg") - 90.0).abs() < 2.0, "{r}");
    let s = lowest("vessels/semisub.toml");
    assert!(
        (s["heave_m_per_m"].as_f64().unwrap() - 1.0).abs() < 1e-3,
        "{s}"
    );
}
