//! `hydro spectrum` and `hydro motions` end to end, against second
//! computations written here: the spectra's formulas, and the response
//! statistics integrated from `hydro rao`'s printed RAOs.

mod common;

use hydro::physics::waves::Complex;
use std::f64::consts::PI;

/// DNV-RP-C205's JONSWAP, written out here (§3.5.5).
fn jonswap(hs: f64, tp: f64, gamma: f64, w: f64) -> f64 {
    let wp = 2.0 * PI / tp;
    let pm = 5.0 / 16.0 * hs * hs * wp.powi(4) * w.powi(-5) * (-1.25 * (wp / w).powi(4)).exp();
    let sigma = if w <= wp { 0.07 } else { 0.09 };
    (1.0 - 0.287 * gamma.ln())
        * pm
        * gamma.powf((-(w - wp).powi(2) / (2.0 * sigma * sigma * wp * wp)).exp())
}

/// Frequencies of the second computation's grid (odd, for Simpson's rule).
const SECOND_GRID: usize = 4001;

/// The tanker's RAOs at head seas from `hydro rao --omegas` on 4001
/// frequencies across the data's: ω (rad/s) and ξ (rotations in rad).
fn tanker_head_sea_raos() -> (Vec<f64>, Vec<[Complex<f64>; 6]>) {
    let rao = |more: &[&str]| {
        let mut args = vec!["rao", "vessels/tanker.toml", "--heading", "180"];
        args.extend(more);
        args.extend(["--format", "json", "-q"]);
        let (code, rao, err) = common::hydro_run(&args);
        assert_eq!(code, Some(0), "{err}");
        common::rao_rows(&rao)
    };
    let own = rao(&[]);
    let (lo, hi) = (own[0].1, own[own.len() - 1].1);
    let omegas: Vec<String> = (0..SECOND_GRID)
        .map(|k| {
            let w = if k == SECOND_GRID - 1 {
                hi
            } else {
                lo + (hi - lo) * k as f64 / (SECOND_GRID - 1) as f64
            };
            format!("{w:?}")
        })
        .collect();
    rao(&["--omegas", &omegas.join(",")])
        .into_iter()
        .map(|(_, w, x)| (w, x))
        .unzip()
}

/// 2√(∫ |q(ω)|² ωⁿ S(ω) dω), S JONSWAP of Hs 4 m, Tp 10 s and `gamma`, q
/// sampled on the uniform grid `omega`: Simpson's rule on its samples.
fn significant(omega: &[f64], q: &[Complex<f64>], power: i32, gamma: f64) -> f64 {
    let n = omega.len();
    let h = (omega[n - 1] - omega[0]) / (n - 1) as f64;
    let f = |k: usize| q[k].norm_sqr() * omega[k].powi(power) * jonswap(4.0, 10.0, gamma, omega[k]);
    let inner: f64 = (1..n - 1)
        .map(|k| if k % 2 == 1 { 4.0 } else { 2.0 } * f(k))
        .sum();
    2.0 * (h / 3.0 * (f(0) + inner + f(n - 1))).sqrt()
}

#[test]
fn the_printed_spectrum_is_dnvs_jonswap() {
    let (code, json, err) = common::hydro_run(&[
        "spectrum", "--type", "jonswap", "--hs", "4", "--tp", "10", "--gamma", "3.3", "--format",
        "json",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let rows = json["rows"].as_array().unwrap();
    // The default grid: round steps holding all but 1e-4 of m0.
    assert!(rows.len() > 500, "{}", rows.len());
    let peak = rows
        .iter()
        .map(|r| r["S_m2_s_per_rad"].as_f64().unwrap())
        .fold(0.0, f64::max);
    for row in rows {
        let w = row["omega_rad_s"].as_f64().unwrap();
        let s = row["S_m2_s_per_rad"].as_f64().unwrap();
        // 1e-12 of the peak (the output prints round-off below it as 0).
        assert!(
            (s - jonswap(4.0, 10.0, 3.3, w)).abs() <= 1e-12 * peak,
            "ω = {w}"
        );
    }
    // DNV's normalisation keeps Hs within a few per cent (0.04 % here).
    let hs = json["summary"]["Hs_m"].as_f64().unwrap();
    assert!((hs - 4.0).abs() < 0.01, "{hs}");
}

#[test]
fn spectrum_arguments_are_checked_in_one_line() {
    for (args, says) in [
        (
            &["spectrum", "--type", "jonswap", "--hs", "4"][..],
            "needs --tp",
        ),
        (
            &[
                "spectrum",
                "--type",
                "modified-pm",
                "--hs",
                "3",
                "--tp",
                "9",
                "--tz",
                "7",
            ][..],
            "one of --tp, --t1 and --tz",
        ),
        (
            &[
                "spectrum", "--type", "jonswap", "--hs", "4", "--tp", "10", "--gamma", "0.5",
            ][..],
            "γ",
        ),
        (
            &["spectrum", "--type", "pm", "--wind", "-3"][..],
            "a wind speed from 0.1 to 100 m/s",
        ),
        (
            &[
                "spectrum", "--type", "pm", "--wind", "15", "--omegas", "0:1:2",
            ][..],
            "every frequency must be above 0",
        ),
    ] {
        let (code, _, err) = common::hydro_run(args);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert!(err.contains(says), "{args:?}: {err}");
    }
}

#[test]
fn the_motions_are_the_rao_squared_times_the_spectrum_integrated() {
    // A second computation from `hydro rao --omegas`'s printed amplitudes
    // and phases at head seas on 4001 frequencies (motions solves on 1001),
    // |ξ|² S(ω) integrated by Simpson's rule.
    let (omega, xi) = tanker_head_sea_raos();
    let heave: Vec<Complex<f64>> = xi.iter().map(|x| x[2]).collect();
    // In degrees, as the summary prints it.
    let pitch: Vec<Complex<f64>> = xi.iter().map(|x| x[4] * 1f64.to_degrees()).collect();
    let (code, m, err) = common::hydro_run(&[
        "motions",
        "vessels/tanker.toml",
        "--type",
        "jonswap",
        "--hs",
        "4",
        "--tp",
        "10",
        "--gamma",
        "2",
        "--heading",
        "180",
        "--format",
        "json",
        "-q",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let s = &m["summary"];
    for (key, table) in [
        ("heave_significant_m", &heave),
        ("pitch_significant_deg", &pitch),
    ] {
        let ours = s[key].as_f64().unwrap();
        let second = significant(&omega, table, 0, 2.0);
        // Simpson's rule on 1001 points against 4001.
        assert!(
            (ours - second).abs() < 1e-4 * second,
            "{key}: {ours} vs {second}"
        );
    }
    // The most probable maximum in 3 h from the printed m₀ and T_z.
    let (sig, tz, mpm) = (
        s["heave_significant_m"].as_f64().unwrap(),
        s["heave_Tz_s"].as_f64().unwrap(),
        s["heave_mpm_m"].as_f64().unwrap(),
    );
    let m0 = (sig / 2.0).powi(2);
    assert!((mpm - (2.0 * m0 * (10_800.0 / tz).ln()).sqrt()).abs() < 1e-12);
}

#[test]
fn motions_need_the_excitation_and_a_known_heading() {
    let sea = ["--type", "pm", "--wind", "10"];
    for (vessel, more, says) in [
        (
            "vessels/box-barge.toml",
            &["--heading", "180"][..],
            "no wave excitation",
        ),
        // The Capytaine barge was run in waves along +x only.
        (
            "vessels/barge-drafts.toml",
            &["--heading", "45"][..],
            "a heading within the data's (0°)",
        ),
        (
            "vessels/tanker.toml",
            &["--heading", "180", "--duration", "3 days"][..],
            "expected a duration",
        ),
    ] {
        let mut args = vec!["motions", vessel];
        args.extend(sea);
        args.extend(more);
        args.push("-q");
        let (code, _, err) = common::hydro_run(&args);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert!(err.contains(says), "{args:?}: {err}");
    }
}

#[test]
fn a_points_motions_are_its_rao_squared_times_the_spectrum_integrated() {
    // A second computation from `hydro rao --omegas`'s printed DOF RAOs at
    // head seas on 4001 frequencies: the point's vertical and longitudinal
    // displacement s + θ × r formed here (z_P = ξ₃ + φ y − θ x, x_P = ξ₁ +
    // θ z − ψ y), |·|² ωⁿ S(ω) integrated by Simpson's rule: displacement,
    // velocity (ω²) and acceleration (ω⁴), within 1e-4. A point at CO has the DOFs' own statistics (1e-12).
    let (omega, xi) = tanker_head_sea_raos();
    let (x, y, z) = (150.0, 10.0, -20.0);
    // [x_P, z_P] at each frequency.
    let point: Vec<[Complex<f64>; 2]> = xi
        .iter()
        .map(|q| [q[0] + q[4] * z - q[5] * y, q[2] + q[3] * y - q[4] * x])
        .collect();
    let along = |axis: usize| -> Vec<Complex<f64>> { point.iter().map(|p| p[axis]).collect() };
    let (code, m, err) = common::hydro_run(&[
        "motions",
        "vessels/tanker.toml",
        "--type",
        "jonswap",
        "--hs",
        "4",
        "--tp",
        "10",
        "--gamma",
        "3.3",
        "--heading",
        "180",
        "--point",
        "bow=150,10,-20",
        "--point",
        "co=0,0,0",
        "--format",
        "json",
        "-q",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let bow = &m["points"][0];
    assert_eq!(bow["name"], "bow");
    for (key, axis, power) in [
        ("x.significant_m", 0, 0),
        ("z.significant_m", 1, 0),
        ("vz.significant_m_s", 1, 2),
        ("ax.significant_m_s2", 0, 4),
        ("az.significant_m_s2", 1, 4),
    ] {
        let (group, field) = key.split_once('.').unwrap();
        let ours = bow[group][field].as_f64().unwrap();
        let second = significant(&omega, &along(axis), power, 3.3);
        assert!(
            (ours - second).abs() < 1e-4 * second,
            "{key}: {ours} vs {second}"
        );
    }
    // The velocity's m₀ is the displacement's m₂: rms_v = 2π rms_s / T_z.
    let (rms, tz, rms_v) = (
        bow["z"]["rms_m"].as_f64().unwrap(),
        bow["z"]["Tz_s"].as_f64().unwrap(),
        bow["vz"]["rms_m_s"].as_f64().unwrap(),
    );
    assert!((rms_v - 2.0 * PI * rms / tz).abs() < 1e-9 * rms_v);
    let co = &m["points"][1];
    for (group, dof) in [("x", "surge"), ("y", "sway"), ("z", "heave")] {
        let (a, b) = (
            co[group]["significant_m"].as_f64().unwrap(),
            m["summary"][format!("{dof}_significant_m")]
                .as_f64()
                .unwrap(),
        );
        assert!(
            (a - b).abs() <= 1e-12 * b.max(1e-300),
            "{group}: {a} vs {b}"
        );
    }
}

#[test]
fn torsethaugens_spectrum_is_msss_own() {
    // MSS's torsetSpectrum under Octave (scripts/mss-torsethaugen.sh,
    // tests/data/mss/torsethaugen.csv) at six sea states, wind- and
    // swell-dominated: within 1e-12 of each spectrum's peak at every ω.
    let text = std::fs::read_to_string("tests/data/mss/torsethaugen.csv").unwrap();
    // (Hs, Tp) as the file writes them, and MSS's (ω, S) at each.
    type Case = ((String, String), Vec<(f64, f64)>);
    let mut cases: Vec<Case> = Vec::new();
    for line in text.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let key = (f[0].to_string(), f[1].to_string());
        let value = (f[2].parse().unwrap(), f[3].parse().unwrap());
        match cases.iter_mut().find(|c| c.0 == key) {
            Some(c) => c.1.push(value),
            None => cases.push((key, vec![value])),
        }
    }
    assert_eq!(cases.len(), 6);
    for ((hs, tp), theirs) in &cases {
        let (code, json, err) = common::hydro_run(&[
            "spectrum",
            "--type",
            "torsethaugen",
            "--hs",
            hs,
            "--tp",
            tp,
            "--omegas",
            "0.05:0.05:3",
            "--format",
            "json",
        ]);
        assert_eq!(code, Some(0), "{err}");
        let ours = json["rows"].as_array().unwrap();
        assert_eq!(ours.len(), theirs.len());
        let peak = theirs.iter().map(|t| t.1).fold(0.0, f64::max);
        for (o, (w, s)) in ours.iter().zip(theirs) {
            assert!((o["omega_rad_s"].as_f64().unwrap() - w).abs() < 1e-12);
            let d = (o["S_m2_s_per_rad"].as_f64().unwrap() - s).abs();
            assert!(d < 1e-12 * peak, "Hs {hs}, Tp {tp}, ω {w}: {d:e}");
        }
    }
}

#[test]
fn torsethaugens_energy_is_hs_squared_over_16_and_peaks_at_tp() {
    // The model splits H_s² between its parts exactly; the peak enhancement's
    // normalisation A_γ is a fit, so m₀ is H_s²/16 within its accuracy (4 %
    // here; measured +0.2 to +3.2 %, as MSS's, which hydro's equals); the
    // spectrum peaks at 2π/T_p within the grid and the other part's slope
    // (1 %).
    for (hs, tp) in [
        (2.0, 5.0),
        (4.0, 8.0),
        (4.0, 16.0),
        (8.0, 12.0),
        (12.0, 20.0),
    ] {
        let (code, json, err) = common::hydro_run(&[
            "spectrum",
            "--type",
            "torsethaugen",
            "--hs",
            &hs.to_string(),
            "--tp",
            &tp.to_string(),
            "--omegas",
            "0.01:0.0005:8",
            "--format",
            "json",
        ]);
        assert_eq!(code, Some(0), "{err}");
        let s = &json["summary"];
        let m0 = s["m0_m2"].as_f64().unwrap();
        println!(
            "Hs {hs} Tp {tp}: m0 {:.4} of Hs²/16, Tp {}",
            m0 / (hs * hs / 16.0),
            s["Tp_s"]
        );
        assert!(
            (m0 / (hs * hs / 16.0) - 1.0).abs() < 0.04,
            "{hs} {tp}: {m0}"
        );
        assert!(
            (s["Tp_s"].as_f64().unwrap() / tp - 1.0).abs() < 0.01,
            "{hs} {tp}"
        );
    }
}

#[test]
fn a_narrow_spreading_tends_to_the_long_crested_sea_and_a_broad_one_rolls_her() {
    // Head seas on the tanker: with s = 300 (the narrowest taken, its
    // spread σ ≈ √(2/(s + 1)) = 4.7°) heave and pitch within 2 % of the
    // long-crested sea's (measured 0.3 and 0.8 %); with s = 1
    // the waves from the beam roll her, where head seas do not (their
    // roll is the data's round-off).
    let run = |extra: &[&str]| {
        let mut args = vec![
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
            "--format",
            "json",
            "-q",
        ];
        args.extend_from_slice(extra);
        let (code, json, err) = common::hydro_run(&args);
        assert_eq!(code, Some(0), "{err}");
        json
    };
    let long = run(&[]);
    let narrow = run(&["--spreading", "300"]);
    let broad = run(&["--spreading", "1"]);
    assert_eq!(long["spreading_s"], serde_json::Value::Null);
    assert_eq!(narrow["spreading_s"], 300.0);
    for key in ["heave_significant_m", "pitch_significant_deg"] {
        let (a, b) = (
            narrow["summary"][key].as_f64().unwrap(),
            long["summary"][key].as_f64().unwrap(),
        );
        assert!((a / b - 1.0).abs() < 0.02, "{key}: {a} vs {b}");
    }
    let roll = |j: &serde_json::Value| j["summary"]["roll_significant_deg"].as_f64().unwrap();
    assert!(
        roll(&long) < 1e-6 && roll(&broad) > 0.5,
        "{} {}",
        roll(&long),
        roll(&broad)
    );
    // Data that do not go round the circle, and exponents out of range.
    for (args, expected) in [
        (
            vec![
                "motions",
                "vessels/sphere-nemoh.toml",
                "--heading",
                "0",
                "--spreading",
                "2",
            ],
            "whole circle",
        ),
        (
            vec![
                "motions",
                "vessels/tanker.toml",
                "--heading",
                "0",
                "--spreading",
                "0",
            ],
            "--spreading",
        ),
        (
            vec![
                "motions",
                "vessels/tanker.toml",
                "--heading",
                "0",
                "--spreading",
                "400",
            ],
            "--spreading",
        ),
    ] {
        let mut args = args;
        args.extend_from_slice(&["--type", "jonswap", "--hs", "4", "--tp", "10"]);
        let (code, _, err) = common::hydro_run(&args);
        assert_eq!(code, Some(2), "{err}");
        assert!(
            err.contains(expected) && err.trim().lines().count() == 1,
            "{err}"
        );
    }
}
