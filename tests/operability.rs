//! `hydro operability` against second computations written here: a body
//! whose heave RAO is 1 at every frequency (the significant heave amplitude
//! is then 2√m₀ = Hs/2), a point's vertical acceleration −x θ̈ from a pitch RAO of 1
//! with the moments of the modified PM spectrum by Simpson's rule, and, on the
//! tanker, every cell of the synthetic scatter diagram judged by `hydro
//! motions` run on its own.

mod common;

use common::hydro_run;
use hydro::physics::motion::added_mass::AddedMass;
use hydro::physics::motion::periods::OscillationProblem;
use hydro::physics::waves::operability::{
    Family, Limit, OperabilityRequest, Quantity, SeaStateCell, Statistic, operability,
};
use hydro::physics::waves::spectrum::Period;
use hydro::physics::waves::{Complex, ComplexVector6, Excitation};
use hydro::physics::{Matrix6, Vector3};

/// M = 0, B = 0, G = diag(1e6 …) and X = G e: the RAO is e exactly.
fn unit_rao(dof: usize) -> (OscillationProblem, Excitation) {
    let g = Matrix6::identity() * 1e6;
    let problem = OscillationProblem {
        restoring: g,
        rigid_body_mass: Matrix6::zeros(),
        added_mass: AddedMass::Constant {
            added_mass: Matrix6::zeros(),
            damping: Matrix6::zeros(),
        },
        external_damping: Matrix6::zeros(),
    };
    let mut x = ComplexVector6::zeros();
    x[dof] = Complex::new(1e6, 0.0);
    let omega = vec![0.01, 40.0];
    let excitation = Excitation::new(omega, vec![std::f64::consts::PI], vec![vec![x, x]]).unwrap();
    (problem, excitation)
}

/// A 4 × 3 diagram of modified PM seas with T0 = 8, 10, 12 s.
fn scatter() -> Vec<(f64, f64, f64)> {
    let mut cells = Vec::new();
    for (i, hs) in [1.0, 2.0, 3.0, 4.0].iter().enumerate() {
        for (j, t0) in [8.0, 10.0, 12.0].iter().enumerate() {
            cells.push((*hs, *t0, (1 + i + 2 * j) as f64));
        }
    }
    cells
}

fn cells(family: Family) -> Vec<SeaStateCell> {
    scatter()
        .iter()
        .map(|&(hs, t0, p)| SeaStateCell {
            spectrum: family.spectrum(hs, Period::Modal(t0)).unwrap(),
            probability: p,
        })
        .collect()
}

#[test]
fn a_unit_heave_rao_is_operable_exactly_where_hs_is_within_the_limit() {
    let (problem, excitation) = unit_rao(2);
    let seas = cells(Family::ModifiedPm);
    let total: f64 = seas.iter().map(|c| c.probability).sum();
    for limit in [0.75, 1.25, 1.95, 2.05] {
        let limits = [Limit {
            name: "heave".into(),
            quantity: Quantity::Dof(2),
            statistic: Statistic::Significant,
            value: limit,
        }];
        let study = operability(&OperabilityRequest {
            problem: &problem,
            excitation: &excitation,
            headings: Some(&[std::f64::consts::PI]),
            points: &[],
            limits: &limits,
            seas: &seas,
            g: 9.81,
            duration: 10_800.0,
        })
        .unwrap();
        // 2√m₀ = Hs/2 (the data's 0.01 … 40 rad/s hold all but 1e-7 of m₀).
        let expected: f64 = scatter()
            .iter()
            .filter(|c| c.0 / 2.0 <= limit)
            .map(|c| c.2)
            .sum::<f64>()
            / total;
        let h = &study.headings[0];
        assert!(
            (h.operable_share - expected).abs() < 1e-12,
            "{limit}: {} {expected}",
            h.operable_share
        );
        assert!((h.excluded[0] - (1.0 - expected)).abs() < 1e-12);
    }
}

#[test]
fn a_points_vertical_acceleration_is_x_omega_squared_times_pitch() {
    // Pitch RAO 1 rad/m: a point 2 m ahead of CO has a_z = −ω²(−2θ), its
    // RMS √(4 ∫ω⁴ S dω) over the data's frequencies.
    let (problem, excitation) = unit_rao(4);
    let (hs, t0) = (3.0, 10.0);
    let w0 = 2.0 * std::f64::consts::PI / t0;
    let s =
        |w: f64| 5.0 / 16.0 * hs * hs * w0.powi(4) * w.powi(-5) * (-1.25 * (w0 / w).powi(4)).exp();
    let rms = (4.0 * common::simpson(200_000, 0.01, 40.0, |w| w.powi(4) * s(w))).sqrt();
    let seas = [SeaStateCell {
        spectrum: Family::ModifiedPm.spectrum(hs, Period::Modal(t0)).unwrap(),
        probability: 1.0,
    }];
    for (limit, operable) in [(rms * 1.003, 1.0), (rms * 0.997, 0.0)] {
        let limits = [Limit {
            name: "p.az".into(),
            quantity: Quantity::Point {
                point: 0,
                order: 2,
                axis: 2,
            },
            statistic: Statistic::Rms,
            value: limit,
        }];
        let study = operability(&OperabilityRequest {
            problem: &problem,
            excitation: &excitation,
            headings: Some(&[std::f64::consts::PI]),
            points: &[Vector3::new(2.0, 0.0, 0.0)],
            limits: &limits,
            seas: &seas,
            g: 9.81,
            duration: 10_800.0,
        })
        .unwrap();
        assert_eq!(
            study.headings[0].operable_share, operable,
            "{limit} against {rms}"
        );
    }
}

#[test]
fn each_cell_of_the_tanker_is_judged_as_motions_judges_it() {
    judged_as_motions_judges("jonswap");
}

#[test]
fn each_cell_of_a_torsethaugen_diagram_is_judged_as_motions_judges_it() {
    judged_as_motions_judges("torsethaugen");
}

/// Roll and pitch significant limits in beam seas (90°) on the tanker in
/// seas of `family`: each cell's statistics from `hydro motions` on its own
/// (4000 frequencies against operability's 1000: cells within 0.5 % of a
/// limit may go either way).
fn judged_as_motions_judges(family: &str) {
    let root = env!("CARGO_MANIFEST_DIR");
    let vessel = format!("{root}/vessels/tanker.toml");
    let scatter = format!("{root}/vessels/scatter-synthetic.csv");
    let (roll, pitch) = (4.0, 1.0);
    let (code, json, err) = hydro_run(&[
        "operability",
        &vessel,
        "--scatter",
        &scatter,
        "--headings",
        "90:30:90",
        "--limit",
        "roll=4deg",
        "--limit",
        "pitch=1deg",
        "--type",
        family,
        "--format",
        "json",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let share = json["headings"][0]["operable_share"].as_f64().unwrap();
    let text = std::fs::read_to_string(&scatter).unwrap();
    let d = hydro::input::scatter::parse_scatter(std::path::Path::new("s"), &text).unwrap();
    let (mut sure, mut maybe, mut total) = (0.0, 0.0, 0.0);
    for (hs, tp, p) in d.cells() {
        total += p;
        if p == 0.0 {
            // It moves neither share.
            continue;
        }
        let (hs, tp) = (hs.to_string(), tp.to_string());
        let (code, m, err) = hydro_run(&[
            "motions",
            &vessel,
            "--type",
            family,
            "--hs",
            &hs,
            "--tp",
            &tp,
            "--heading",
            "90",
            "--format",
            "json",
            "-q",
        ]);
        assert_eq!(code, Some(0), "{err}");
        let r = m["summary"]["roll_significant_deg"].as_f64().unwrap();
        let q = m["summary"]["pitch_significant_deg"].as_f64().unwrap();
        if r <= roll * 0.995 && q <= pitch * 0.995 {
            sure += p;
        }
        if r <= roll * 1.005 && q <= pitch * 1.005 {
            maybe += p;
        }
    }
    assert!(
        sure / total - 1e-12 <= share && share <= maybe / total + 1e-12,
        "{family}: {} ≤ {share} ≤ {}",
        sure / total,
        maybe / total
    );
    assert!(
        share > 0.1 && share < 0.99,
        "{family}: {share}: the limits should bite"
    );
}

#[test]
fn bad_limits_and_diagrams_are_refused_in_one_line() {
    let root = env!("CARGO_MANIFEST_DIR");
    let vessel = format!("{root}/vessels/tanker.toml");
    let scatter = format!("{root}/vessels/scatter-synthetic.csv");
    let dir = tempfile::tempdir().unwrap();
    let tz = dir.path().join("tz.csv");
    std::fs::write(&tz, "Hs_m/Tz_s,6,8\n2,0.5,0.5\n").unwrap();
    let broken = dir.path().join("broken.csv");
    std::fs::write(&broken, "Hs_m/Tp_s,6,8\n2,0.5\n").unwrap();
    let tz = tz.to_str().unwrap();
    let broken = broken.to_str().unwrap();
    for (args, expected) in [
        (
            vec!["--scatter", &scatter, "--limit", "roll=6m"],
            "an angle",
        ),
        (
            vec!["--scatter", &scatter, "--limit", "roll=6"],
            "with its unit",
        ),
        (
            vec!["--scatter", &scatter, "--limit", "roll=6deg:max"],
            "STATISTIC",
        ),
        (
            vec!["--scatter", &scatter, "--limit", "bridge.az=0.1g"],
            "no --point named",
        ),
        (
            vec![
                "--scatter",
                &scatter,
                "--point",
                "bridge=1,2",
                "--limit",
                "heave=1m",
            ],
            "X,Y,Z",
        ),
        (
            vec![
                "--scatter",
                &scatter,
                "--point",
                "b=1,0,0",
                "--limit",
                "b.q=1m",
            ],
            "POINT.x",
        ),
        (
            vec!["--scatter", &scatter, "--limit", "swell=1m"],
            "expected a DOF",
        ),
        (
            vec!["--scatter", tz, "--limit", "heave=1m"],
            "--type modified-pm",
        ),
        (vec!["--scatter", broken, "--limit", "heave=1m"], ":2"),
        (vec!["--scatter", "/dev/zero", "--limit", "heave=1m"], "MiB"),
        (
            vec!["--scatter", &vessel, "--limit", "heave=1m"],
            "expected Hs_m/Tp_s",
        ),
        (
            vec![
                "--scatter",
                &scatter,
                "--limit",
                "heave=1m",
                "--headings",
                "0:0.001:359",
            ],
            "--headings",
        ),
    ] {
        let mut all = vec!["operability", vessel.as_str()];
        all.extend(args.iter().copied());
        let (code, _, err) = hydro_run(&all);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(expected), "{args:?}: {err}");
    }
    // A Tz diagram with the modified PM spectrum runs.
    let (code, _, err) = hydro_run(&[
        "operability",
        &vessel,
        "--scatter",
        tz,
        "--type",
        "modified-pm",
        "--limit",
        "heave=1m",
        "-q",
    ]);
    assert_eq!(code, Some(0), "{err}");
}
