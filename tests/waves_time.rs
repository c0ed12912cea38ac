//! Irregular seas in time (`simulate --waves`) against their frequency-domain
//! statistics computed here: for a body with constant A and B and linear
//! restoring, each DOF's response spectrum is |X_i(ω)|² S(ω) / |G_ii −
//! ω²(M_ii + A_ii) + iω B_ii|², with X and S the closed forms written in this
//! file and the moments by Simpson's rule. Over three hours the record's
//! sample variance is within 3 % of m₀ and its mean zero up-crossing period
//! within 2 % of 2π √(m₀/m₂); the same seed gives the same record bit for
//! bit.

mod common;

use common::{hydro_run, simulate_summary};
use hydro::physics::motion::added_mass::AddedMass;
use hydro::physics::motion::periods::OscillationProblem;
use hydro::physics::motion::time_domain::{Forcing, Radiation, RestoringModel, RunRequest, run};
use hydro::physics::waves::irregular::{SeaRequest, irregular_sea};
use hydro::physics::waves::spectrum::Spectrum;
use hydro::physics::waves::{Complex, ComplexVector6, Excitation};
use hydro::physics::{Matrix6, Vector6};
use std::f64::consts::PI;

const G: f64 = 9.81;

/// DNV-RP-C205's JONSWAP (eq. 3.5.5.1 with A_γ = 1 − 0.287 ln γ), written
/// out here.
fn jonswap(hs: f64, tp: f64, gamma: f64, w: f64) -> f64 {
    let wp = 2.0 * PI / tp;
    let sigma = if w <= wp { 0.07 } else { 0.09 };
    let pm = 5.0 / 16.0 * hs * hs * wp.powi(4) * w.powi(-5) * (-1.25 * (wp / w).powi(4)).exp();
    (1.0 - 0.287 * gamma.ln())
        * pm
        * gamma.powf((-(w - wp).powi(2) / (2.0 * (sigma * wp).powi(2))).exp())
}

/// A ship-like body: heave, roll and pitch restored, the others free with
/// damping only; everything diagonal.
struct Body {
    mass: [f64; 6],
    added: [f64; 6],
    damping: [f64; 6],
    restoring: [f64; 6],
}

const BODY: Body = Body {
    mass: [2.0e7, 2.0e7, 2.0e7, 2.0e9, 4.0e11, 4.0e11],
    added: [1.0e6, 1.5e7, 2.0e7, 4.0e8, 4.0e11, 2.0e11],
    // Heave ζ ≈ 0.17, roll 0.06, pitch 0.12 at their natural frequencies.
    damping: [2.0e5, 2.0e6, 2.0e7, 3.0e8, 1.2e11, 1.0e10],
    restoring: [0.0, 0.0, 7.0e7, 4.0e8, 1.8e11, 0.0],
};

/// X(ω) per metre of wave: heave ρ g A_wp e^{−kT}, roll and pitch moments with
/// their own decay and a quarter-period lead (k = ω²/g, T = 8 m).
fn excitation(w: f64) -> ComplexVector6 {
    let k = w * w / G;
    let mut x = ComplexVector6::zeros();
    x[2] = Complex::new(7.0e7 * (-k * 8.0).exp(), 0.0);
    x[3] = Complex::new(0.0, 4.0e7 * k * 10.0 * (-k * 8.0).exp());
    x[4] = Complex::new(0.0, -1.8e11 * k * (-k * 12.0).exp());
    x
}

/// m₀ and m₂ of DOF `i`'s response (of the wave itself for `None`) over
/// [lo, hi].
fn moments(i: Option<usize>, lo: f64, hi: f64, hs: f64, tp: f64, gamma: f64) -> (f64, f64) {
    let b = &BODY;
    let response = |w: f64| {
        let s = jonswap(hs, tp, gamma, w);
        match i {
            None => s,
            Some(i) => {
                let h = Complex::new(
                    b.restoring[i] - w * w * (b.mass[i] + b.added[i]),
                    w * b.damping[i],
                );
                (excitation(w)[i] / h).norm_sqr() * s
            }
        }
    };
    (
        common::simpson(20_000, lo, hi, response),
        common::simpson(20_000, lo, hi, |w| w * w * response(w)),
    )
}

fn problem() -> OscillationProblem {
    let b = &BODY;
    OscillationProblem {
        restoring: Matrix6::from_diagonal(&Vector6::from(b.restoring)),
        rigid_body_mass: Matrix6::from_diagonal(&Vector6::from(b.mass)),
        added_mass: AddedMass::Constant {
            added_mass: Matrix6::from_diagonal(&Vector6::from(b.added)),
            damping: Matrix6::from_diagonal(&Vector6::from(b.damping)),
        },
        external_damping: Matrix6::zeros(),
    }
}

#[test]
fn three_hours_of_sea_have_the_spectral_variance_and_zero_crossing_period() {
    let (hs, tp, gamma) = (4.0, 10.0, 3.3);
    let problem = problem();
    // The table hydro interpolates: X every 0.01 rad/s.
    let omega: Vec<f64> = (1..=400).map(|k| k as f64 * 0.01).collect();
    let force = vec![omega.iter().map(|&w| excitation(w)).collect()];
    let data = Excitation::new(omega, vec![PI], force).unwrap();
    let g = problem.restoring;
    let linear = |eta: &Vector6<f64>| Ok(g * eta);
    for (components, seed) in [(200, 1), (200, 2), (1000, 3)] {
        let sea = irregular_sea(&SeaRequest {
            problem: &problem,
            excitation: &data,
            spectrum: Spectrum::Jonswap {
                hs,
                tp,
                gamma: Some(gamma),
            },
            g: G,
            heading: PI,
            components,
            seed,
        })
        .unwrap();
        let result = run(&RunRequest {
            problem: &problem,
            linear_restoring: g,
            restoring: (RestoringModel::Linear, &linear),
            start: Vector6::zeros(),
            forcing: Some(Forcing::Waves(&sea)),
            quadratic_roll_damping: 0.0,
            omega: None,
            duration: Some(10_800.0),
            output_step: Some(0.1),
            radiation: Radiation::Constant,
            rtol: 1e-9,
        })
        .unwrap();
        let (lo, hi) = sea.range;
        let check = |what: &str, i: Option<usize>, sd: f64, tz: f64| {
            let (m0, m2) = moments(i, lo, hi, hs, tp, gamma);
            let tz_spectral = 2.0 * PI * (m0 / m2).sqrt();
            let variance_error = sd * sd / m0 - 1.0;
            let tz_error = tz / tz_spectral - 1.0;
            println!(
                "{components} components, seed {seed}, {what}: variance {:+.2} %, Tz {tz:.3} s against {tz_spectral:.3} s ({:+.2} %)",
                100.0 * variance_error,
                100.0 * tz_error
            );
            assert!(variance_error.abs() < 0.03, "{what}: {variance_error}");
            assert!(tz_error.abs() < 0.02, "{what}: {tz_error}");
        };
        let wave = result.wave.as_ref().unwrap();
        check(
            "wave",
            None,
            wave.standard_deviation,
            wave.zero_crossing_period.unwrap(),
        );
        for (i, name) in [(2, "heave"), (3, "roll"), (4, "pitch")] {
            let s = result.summary.iter().find(|s| s.dof == i).unwrap();
            check(
                name,
                Some(i),
                s.standard_deviation.unwrap(),
                s.period.unwrap(),
            );
        }
    }
}

/// Runs `hydro simulate` on the tanker in a sea, linear restoring, as CSV.
fn tanker_sea_of(sea: &str, duration: &str) -> (Option<i32>, String, String) {
    tanker_sea_with(&[
        "--waves",
        sea,
        "--duration",
        duration,
        "--restoring",
        "linear",
    ])
}

fn tanker_sea_with(args: &[&str]) -> (Option<i32>, String, String) {
    let root = env!("CARGO_MANIFEST_DIR");
    let vessel = format!("{root}/vessels/tanker.toml");
    let out = assert_cmd::Command::cargo_bin("hydro")
        .unwrap()
        .args(["simulate", vessel.as_str(), "--format", "csv"])
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// The tanker in a JONSWAP sea from 165° for ten minutes.
fn tanker_sea(extra: &[&str]) -> (Option<i32>, String, String) {
    let mut args = vec!["--waves", "jonswap:4:10:165", "--duration", "600"];
    args.extend_from_slice(extra);
    tanker_sea_with(&args)
}

#[test]
fn the_same_seed_gives_the_same_sea_bit_for_bit() {
    let (code, first, err) = tanker_sea(&["--seed", "42"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(
        first.lines().next().unwrap().ends_with(",zeta_m"),
        "{first:.200}"
    );
    let (_, again, _) = tanker_sea(&["--seed", "42"]);
    assert_eq!(first, again);
    let (_, other, _) = tanker_sea(&["--seed", "43"]);
    assert_ne!(first, other);
    // The heading between the data's is interpolated, and said so.
    assert!(err.contains("between the data's"), "{err}");
}

#[test]
fn the_tanker_sea_has_its_significant_wave_height_and_says_where_it_lies() {
    let root = env!("CARGO_MANIFEST_DIR");
    let vessel = format!("{root}/vessels/tanker.toml");
    let (code, json, err) = hydro_run(&[
        "simulate",
        &vessel,
        "--waves",
        "modified-pm:3:9:180",
        "--duration",
        "3h",
        "--restoring",
        "linear",
        "--format",
        "json",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let sea = &json["sea"];
    let (lo, hi) = (
        sea["omega_min_rad_s"].as_f64().unwrap(),
        sea["omega_max_rad_s"].as_f64().unwrap(),
    );
    // The modified PM spectrum's m₀ over the range, from its closed form:
    // ∫ A ω⁻⁵ e^{−Bω⁻⁴} = (A/4B) e^{−Bω⁻⁴}, A = (5/16) Hs² ω₀⁴, B = (5/4) ω₀⁴.
    let w0: f64 = 2.0 * PI / 9.0;
    let (a, b) = (5.0 / 16.0 * 9.0 * w0.powi(4), 1.25 * w0.powi(4));
    let cumulative = |w: f64| a / (4.0 * b) * (-b / w.powi(4)).exp();
    let m0 = cumulative(hi) - cumulative(lo);
    assert!((sea["energy_share"].as_f64().unwrap() - m0 / (9.0 / 16.0)).abs() < 1e-3);
    let sd = simulate_summary(&json, "wave", "std_dev_m");
    assert!(
        (sd * sd / m0 - 1.0).abs() < 0.03,
        "{} against {m0}",
        sd * sd
    );
    // Head seas on a symmetric hull: no sway, roll or yaw beyond the data's digits.
    let moving: Vec<&str> = json["summary"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["dof"].as_str().unwrap())
        .collect();
    assert_eq!(moving, ["wave", "surge", "heave", "pitch"]);
}

#[test]
fn every_family_of_waves_has_its_spectrums_variance() {
    // Three hours of the tanker's sea in each family `--waves` takes beside
    // JONSWAP and modified PM: the sample variance of ζ within 3 % of the
    // spectrum's m₀ over the components' range, that m₀ from `hydro
    // spectrum` on a fine grid over the same range (whose Torsethaugen is
    // MSS's to 1e-12, tests/waves_cli.rs).
    let root = env!("CARGO_MANIFEST_DIR");
    let vessel = format!("{root}/vessels/tanker.toml");
    for (waves, family) in [
        (
            "torsethaugen:4:12:180",
            ["--type", "torsethaugen", "--hs", "4", "--tp", "12"].as_slice(),
        ),
        ("pm:15:180", &["--type", "pm", "--wind", "15"]),
        (
            "jonswap-fetch:15:100000:180",
            &[
                "--type",
                "jonswap-fetch",
                "--wind",
                "15",
                "--fetch",
                "100000",
            ],
        ),
    ] {
        let (code, json, err) = hydro_run(&[
            "simulate",
            &vessel,
            "--waves",
            waves,
            "--duration",
            "3h",
            "--restoring",
            "linear",
            "--format",
            "json",
        ]);
        assert_eq!(code, Some(0), "{waves}: {err}");
        let sea = &json["sea"];
        let (lo, hi) = (
            sea["omega_min_rad_s"].as_f64().unwrap(),
            sea["omega_max_rad_s"].as_f64().unwrap(),
        );
        let grid = format!("{lo}:{}:{hi}", (hi - lo) / 20_000.0);
        let mut args = vec!["spectrum", "--omegas", &grid, "--format", "json"];
        args.extend_from_slice(family);
        let (code, spectrum, err) = hydro_run(&args);
        assert_eq!(code, Some(0), "{waves}: {err}");
        let m0 = spectrum["summary"]["m0_m2"].as_f64().unwrap();
        let sd = simulate_summary(&json, "wave", "std_dev_m");
        println!("{waves}: variance {:.4} of m0", sd * sd / m0);
        assert!(
            (sd * sd / m0 - 1.0).abs() < 0.03,
            "{waves}: {} against {m0}",
            sd * sd
        );
    }
}

#[test]
fn bad_seas_are_refused_in_one_line() {
    let root = env!("CARGO_MANIFEST_DIR");
    let tanker = format!("{root}/vessels/tanker.toml");
    let barge = format!("{root}/vessels/box-barge.toml");
    for (args, expected) in [
        (vec!["--waves", "jonswap:4:10"], "jonswap:HS:TP:HEADING"),
        (
            vec!["--waves", "bretschneider:4:10:180"],
            "FAMILY: expected jonswap, modified-pm, torsethaugen, pm or jonswap-fetch",
        ),
        (vec!["--waves", "pm:15"], "pm:WIND:HEADING"),
        (vec!["--waves", "jonswap-fetch:15:-3:180"], "FETCH:"),
        (vec!["--waves", "torsethaugen:4:0:180"], "TP:"),
        (vec!["--waves", "jonswap:-4:10:180"], "HS:"),
        (vec!["--waves", "jonswap:4:10:180:30"], "GAMMA:"),
        (
            vec!["--waves", "modified-pm:4:10:180:3"],
            "modified-pm:HS:TP:HEADING",
        ),
        (
            vec!["--waves", "jonswap:4:10:180", "--components", "0"],
            "--components",
        ),
        (
            vec!["--waves", "jonswap:4:10:180", "--components", "20000"],
            "--components",
        ),
        (vec!["--seed", "3"], "--waves"),
        (
            vec!["--waves", "jonswap:4:10:180", "--force", "heave:1:1"],
            "--force",
        ),
        (
            vec![
                "--waves",
                "jonswap:4:10:180",
                "--duration",
                "1e7",
                "--output-step",
                "100",
            ],
            "component-samples",
        ),
    ] {
        let mut all = vec!["simulate", tanker.as_str()];
        all.extend(args.iter());
        let (code, _, err) = hydro_run(&all);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(expected), "{args:?}: {err}");
    }
    // A vessel without hydrodynamic data has no excitation: named, exit 2.
    let (code, _, err) = hydro_run(&["simulate", &barge, "--waves", "jonswap:4:10:180"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("no wave excitation"), "{err}");
}

#[test]
fn in_long_waves_the_tanker_heaves_with_the_sea_surface() {
    // Waves of 40 s (1 km wavelength) on a 300 m ship: she rides them, z
    // (down) = −ζ (up), the phase convention end to end.
    let (code, csv, err) = tanker_sea_of("modified-pm:2:40:180", "3h");
    assert_eq!(code, Some(0), "{err}");
    let mut rows = csv::Reader::from_reader(csv.as_bytes());
    let header = rows.headers().unwrap().clone();
    let column = |name: &str| header.iter().position(|h| h == name).unwrap();
    let (zc, ec) = (column("z_m"), column("zeta_m"));
    let (mut z, mut e) = (vec![], vec![]);
    for row in rows.records() {
        let row = row.unwrap();
        z.push(row[zc].parse::<f64>().unwrap());
        e.push(row[ec].parse::<f64>().unwrap());
    }
    let mean = |x: &[f64]| x.iter().sum::<f64>() / x.len() as f64;
    let (mz, me) = (mean(&z), mean(&e));
    let cov = |a: &[f64], ma: f64, b: &[f64], mb: f64| {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - ma) * (y - mb))
            .sum::<f64>()
            / a.len() as f64
    };
    let correlation = cov(&z, mz, &e, me) / (cov(&z, mz, &z, mz) * cov(&e, me, &e, me)).sqrt();
    let ratio = (cov(&z, mz, &z, mz) / cov(&e, me, &e, me)).sqrt();
    assert!(correlation < -0.95, "{correlation}");
    assert!((ratio - 1.0).abs() < 0.05, "{ratio}");
}
