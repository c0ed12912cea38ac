//! hydro's motion RAOs of the MSS supply vessel, from its ShipX/VERES `.re7`
//! (A, B, C with their additional parts and the viscous roll line) and `.re8`
//! (excitation), against VERES's own motions of the same run, `.re1`, read
//! here by a parser of the test's own and turned into hydro's conventions
//! independently: VERES axes (x aft, y starboard, z up) to BODY axes by
//! T = diag(−1, 1, −1, −1, 1, −1); its heading β_V (0° head seas) to
//! hydro's 180° − β_V; its reference point P (the motions' origin, on the
//! waterline above the CG, 5.386 m aft of midships) to CO by the rigid-body
//! displacement s_CO = s_P + θ × (CO − P) and the wave's crest from P to CO,
//! a factor e^{−i k·(P − CO)}, k = ω²/g.

mod common;

use assert_cmd::Command;
use hydro::input::vessel_file::load_vessel;
use hydro::physics::hydrostatics::restoring::restoring_matrix;
use hydro::physics::motion::added_mass::AddedMass;
use hydro::physics::motion::periods::OscillationProblem;
use hydro::physics::waves::{Complex, ComplexVector6, Excitation, motion_raos};
use std::path::Path;

const TO_BODY: [f64; 6] = [-1.0, 1.0, -1.0, -1.0, 1.0, -1.0];

/// One row of a transfer-function file: heading (deg), ω, the six values.
type Row = (f64, f64, [Complex<f64>; 6]);
/// A change made to a copied `.re8`.
type Change<'a> = Option<&'a dyn Fn(&str) -> String>;

/// A VERES transfer-function file (`.re1`, `.re8`) at its one speed:
/// (heading in degrees, ω, the six complex values as written) and the
/// reference point (XMTN aft of midships, ZMTN above the baseline).
fn read_transfer_functions(path: &str) -> (Vec<Row>, (f64, f64)) {
    let text = std::fs::read_to_string(path).unwrap();
    let lines: Vec<Vec<f64>> = text
        .lines()
        .skip(6)
        .map(|l| l.split_whitespace().map(|t| t.parse().unwrap()).collect())
        .collect();
    let counts = &lines[3];
    assert_eq!(counts[0], 1.0, "one speed");
    let (nhead, nfreq) = (counts[1] as usize, counts[2] as usize);
    let reference = (lines[4][3], lines[4][4]);
    let mut at = 5;
    let mut rows = Vec::new();
    for _ in 0..nhead {
        let heading = lines[at][0];
        at += 1;
        for _ in 0..nfreq {
            let omega = lines[at][0];
            let mut x = [Complex::new(0.0, 0.0); 6];
            for r in &lines[at + 1..at + 7] {
                x[r[0] as usize - 1] = Complex::new(r[1], r[2]);
            }
            rows.push((heading, omega, x));
            at += 7;
        }
    }
    (rows, reference)
}

/// VERES's motion at P, as written, in hydro's conventions at CO.
fn veres_motion_at_co(
    x: &[Complex<f64>; 6],
    heading_deg: f64,
    omega: f64,
    p: [f64; 3],
) -> ComplexVector6 {
    let body: Vec<Complex<f64>> = (0..6).map(|i| x[i] * TO_BODY[i]).collect();
    let (s, theta) = (&body[0..3], &body[3..6]);
    // CO − P, in BODY axes.
    let d = [-p[0], -p[1], -p[2]];
    let cross = [
        theta[1] * d[2] - theta[2] * d[1],
        theta[2] * d[0] - theta[0] * d[2],
        theta[0] * d[1] - theta[1] * d[0],
    ];
    let beta = (180.0 - heading_deg).to_radians();
    let k = omega * omega / 9.81;
    let shift = Complex::from_polar(1.0, -k * (p[0] * beta.cos() + p[1] * beta.sin()));
    ComplexVector6::new(
        (s[0] + cross[0]) * shift,
        (s[1] + cross[1]) * shift,
        (s[2] + cross[2]) * shift,
        theta[0] * shift,
        theta[1] * shift,
        theta[2] * shift,
    )
}

/// Per DOF: the largest relative amplitude error, phase error (deg) and
/// complex relative error where VERES's |ξ| exceeds 5 % of that DOF's
/// largest, and how many rows were compared.
/// `roll_damping_of(β_V)`: what to add to B44 at each frequency for VERES's
/// heading β_V (deg) before solving that heading.
fn agreement(roll_damping_of: &dyn Fn(f64) -> Vec<f64>) -> [(f64, f64, f64, usize); 6] {
    let loaded = load_vessel(Path::new("vessels/supply.toml")).unwrap();
    let dynamics = loaded.dynamics.as_ref().unwrap();
    let problem = OscillationProblem::new(&restoring_matrix(&loaded.vessel).unwrap(), dynamics);
    let excitation = loaded.excitation().unwrap();
    let solved: Vec<_> = excitation
        .headings
        .iter()
        .map(|beta| {
            let mut p = problem.clone();
            let AddedMass::Table(t) = &mut p.added_mass else {
                panic!("a table")
            };
            let veres_heading = (180.0 - beta.to_degrees()).rem_euclid(360.0);
            for (b, extra) in t.damping.iter_mut().zip(roll_damping_of(veres_heading)) {
                b[(3, 3)] += extra;
            }
            let (force, _) = excitation.at_heading(*beta).unwrap();
            let one = Excitation::new(excitation.omega.clone(), vec![*beta], vec![force]).unwrap();
            motion_raos(&p, &one).unwrap().motion.remove(0)
        })
        .collect();
    let raos = motion_raos(&problem, &excitation).unwrap();
    let (rows, (xmtn, zmtn)) = read_transfer_functions("tests/data/mss/supply.re1");
    // P from CO in BODY axes: XMTN aft, ZMTN above the baseline (T = 6 m).
    let p = [-xmtn, 0.0, 6.0 - zmtn];
    let veres: Vec<(usize, usize, ComplexVector6)> = rows
        .iter()
        .map(|(heading, omega, x)| {
            let beta = (180.0 - heading).to_radians();
            let h = raos
                .headings
                .iter()
                .position(|b| (b - beta).abs() < 1e-9)
                .unwrap();
            let k = raos
                .omega
                .iter()
                .position(|w| (w - omega).abs() < 1e-6)
                .unwrap();
            (h, k, veres_motion_at_co(x, *heading, *omega, p))
        })
        .collect();
    let mut largest = [0.0f64; 6];
    for (_, _, x) in &veres {
        for i in 0..6 {
            largest[i] = largest[i].max(x[i].norm());
        }
    }
    let mut result = [(0.0f64, 0.0f64, 0.0f64, 0usize); 6];
    for (h, k, reference) in &veres {
        let ours = solved[*h][*k];
        for i in 0..6 {
            let r = reference[i];
            if r.norm() > 0.05 * largest[i] {
                let amplitude = (ours[i].norm() - r.norm()).abs() / r.norm();
                let phase = (ours[i] / r).arg().to_degrees().abs();
                let complex = (ours[i] - r).norm() / r.norm();
                let e = &mut result[i];
                *e = (
                    e.0.max(amplitude),
                    e.1.max(phase),
                    e.2.max(complex),
                    e.3 + 1,
                );
            }
        }
    }
    result
}

fn print(label: &str, a: &[(f64, f64, f64, usize); 6]) {
    for (i, (amplitude, phase, complex, n)) in a.iter().enumerate() {
        eprintln!(
            "supply ({label}) DOF {}: {n} rows, amplitude {amplitude:.2e}, phase {phase:.4}°, complex {complex:.2e}",
            i + 1
        );
    }
}

/// The `.re7`'s viscous roll line's linearised quadratic part (its third
/// number) per frequency at VERES's heading `heading` (deg), read plainly:
/// version 2, 38 lines a frequency after the heading's line.
fn linearised_roll_damping(heading: f64) -> Vec<f64> {
    let text = std::fs::read_to_string("vessels/mss/supply/input.re7").unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let nfreq = 36;
    let first_heading = 6 + 4 + 1 + 6 + 1;
    let h = (heading / 10.0).round() as usize;
    let heading = heading.round();
    let start = first_heading + h * (1 + 38 * nfreq);
    assert_eq!(lines[start].trim().parse::<f64>().unwrap(), heading);
    (0..nfreq)
        .map(|f| {
            let roll = lines[start + 1 + 38 * f + 37];
            let v: Vec<f64> = roll
                .split_whitespace()
                .map(|t| t.parse().unwrap())
                .collect();
            v[2].max(0.0)
        })
        .collect()
}

#[test]
fn the_supply_vessels_raos_equal_veres_own() {
    let a = agreement(&|_| vec![0.0; 36]);
    print("as run", &a);
    // Surge, heave, pitch within 1e-4 in amplitude (the bound; 8.5e-6
    // measured). Sway, roll and yaw within 6 % (the issue's; roll 3.8 %,
    // sway and yaw 0.5 % measured): VERES linearises its quadratic roll
    // damping per heading, and hydro, like MSS, takes the 90° heading's
    // coefficients for every heading (the next test takes each its own).
    for (i, (amplitude, phase, _, n)) in a.iter().enumerate() {
        let (bound, degrees) = if i % 2 == 0 {
            (1e-4, 0.05)
        } else {
            (0.06, 3.0)
        };
        assert!(*n > 400, "DOF {}: only {n} rows compared", i + 1);
        assert!(
            *amplitude < bound,
            "DOF {}: amplitude off by {amplitude}",
            i + 1
        );
        assert!(*phase < degrees, "DOF {}: phase off by {phase}°", i + 1);
    }
}

#[test]
fn with_each_headings_own_roll_damping_every_dof_is_within_1e_3() {
    // What is left above is the heading dependence of the linearised
    // quadratic roll damping: adding each heading's own less the 90° one's
    // brings sway, roll and yaw to VERES's within 1e-3 (6e-4 measured).
    let at_90 = linearised_roll_damping(90.0);
    let a = agreement(&|heading| {
        linearised_roll_damping(heading)
            .iter()
            .zip(&at_90)
            .map(|(own, beam)| own - beam)
            .collect()
    });
    print("each heading's roll damping", &a);
    for (i, (amplitude, phase, _, _)) in a.iter().enumerate() {
        let bound = if i % 2 == 0 { 1e-4 } else { 1e-3 };
        assert!(
            *amplitude < bound,
            "DOF {}: amplitude off by {amplitude}",
            i + 1
        );
        assert!(*phase < 0.1, "DOF {}: phase off by {phase}°", i + 1);
    }
}

/// The `.re8`'s own phases say where its wave crest is at t = 0. For a long
/// wave the heave force is ρg∫e^{−ik x cos β}dA over the waterplane to first
/// order, so Im/Re = −k x_f cos β in head and following seas, x_f the centre of
/// flotation from the phase reference; the radiation-diffraction part is
/// the same in both. The `.re7`'s C gives x_f = −C35/C33 from VERES's origin.
/// Their agreement puts the crest at that origin, with deep water's k = ω²/g
/// (a crest at midships would move x_f by 5.4 m).
#[test]
fn the_re8_phases_are_referred_to_veres_origin_in_deep_water() {
    let (rows, _) = read_transfer_functions("vessels/mss/supply/input.re8");
    let heave = |heading: f64| rows.iter().find(|r| r.0 == heading).unwrap().2[2];
    let omega = rows[0].1;
    let k = omega * omega / 9.81;
    let (head, following) = (heave(0.0), heave(180.0));
    let from_phases = (head.im / head.re - following.im / following.re) / (-2.0 * k);
    // C33 and C35 (with their additional parts) at the first frequency.
    let text = std::fs::read_to_string("vessels/mss/supply/input.re7").unwrap();
    let lines: Vec<&str> = text.lines().collect();
    // 6 title lines, ρ g, L B T, LCG VCG, the version line, the counts, M (6),
    // speed, heading, ω, A, A_add, B, B_add (6 each): C's heave row is line 47,
    // C_add's line 53.
    let row = |n: usize| -> Vec<f64> {
        lines[n]
            .split_whitespace()
            .map(|t| t.parse().unwrap())
            .collect()
    };
    let c3: Vec<f64> = row(46).iter().zip(row(52)).map(|(a, b)| a + b).collect();
    let from_restoring = -c3[4] / c3[2];
    assert!(
        (from_phases - from_restoring).abs() < 0.01,
        "x_f {from_phases} m from the phases, {from_restoring} m from C"
    );
}

#[test]
fn heave_tends_to_the_wave_at_co_in_long_waves() {
    // At ω = 0.105 rad/s (a wave 5.6 km long) a free-floating hull heaves
    // with the water at CO: ξ3 → −1 (BODY z down) in every heading, to
    // O((k L)²). A crest left at P would be off by k·5.4 m = 0.006.
    let loaded = load_vessel(Path::new("vessels/supply.toml")).unwrap();
    let problem = OscillationProblem::new(
        &restoring_matrix(&loaded.vessel).unwrap(),
        loaded.dynamics.as_ref().unwrap(),
    );
    let raos = motion_raos(&problem, &loaded.excitation().unwrap()).unwrap();
    for (h, beta) in raos.headings.iter().enumerate() {
        let heave = raos.motion[h][0][2];
        assert!(
            (heave + 1.0).norm() < 1e-3,
            "β {:.0}°: heave {heave}",
            beta.to_degrees()
        );
    }
}

/// A copy of the supply vessel's run in a folder of its own, without its `.re8`
/// or with it changed.
fn supply_copy(re8: Change) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("mss/supply");
    std::fs::create_dir_all(&run).unwrap();
    for f in ["input.re7", "input.hyd"] {
        std::fs::copy(format!("vessels/mss/supply/{f}"), run.join(f)).unwrap();
    }
    if let Some(change) = re8 {
        let text = std::fs::read_to_string("vessels/mss/supply/input.re8").unwrap();
        std::fs::write(run.join("input.re8"), change(&text)).unwrap();
    }
    std::fs::copy("vessels/supply.toml", dir.path().join("supply.toml")).unwrap();
    dir
}

fn rao_in(dir: &Path) -> std::process::Output {
    Command::cargo_bin("hydro")
        .unwrap()
        .current_dir(dir)
        .args(["rao", "supply.toml", "--heading", "180"])
        .output()
        .unwrap()
}

#[test]
fn a_missing_or_damaged_re8_is_named_and_periods_still_run() {
    let cases: [(Change, &str); 3] = [
        (
            None,
            "it is read from mss/supply/input.re8, which does not exist",
        ),
        (
            Some(&|t: &str| t.lines().take(300).collect::<Vec<_>>().join("\n")),
            "input.re8: file ends early: 1 speeds × 19 headings × 36 frequencies",
        ),
        (
            Some(&|t: &str| {
                t.replacen(
                    "  0.53859196E+01  0.73000002E+01",
                    "  0.6E+01  0.73000002E+01",
                    1,
                )
            }),
            "input.re8: LCG 6 m, VCG 7.3000002 m, T 6 m, where the .re7 has 5.3859196, 7.3000002, 6",
        ),
    ];
    for (change, expected) in cases {
        let dir = supply_copy(change);
        let out = rao_in(dir.path());
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{stderr}");
        assert!(stderr.contains(expected), "{stderr}\n  expected {expected}");
        assert_eq!(
            stderr.lines().filter(|l| l.contains("error")).count(),
            1,
            "{stderr}"
        );
        let periods = Command::cargo_bin("hydro")
            .unwrap()
            .current_dir(dir.path())
            .args(["periods", "supply.toml"])
            .output()
            .unwrap();
        assert!(periods.status.success());
    }
}

#[test]
fn an_re8_on_another_frequency_than_the_re7_is_solved_with_a_note() {
    // One frequency moved (0.2094 → 0.2100 rad/s): A and B are interpolated
    // there, with a note; the RAOs at the others are the whole file's.
    let moved: Change = Some(&|t: &str| t.replace("  0.2094395", "  0.2100000"));
    let dir = supply_copy(moved);
    let out = rao_in(dir.path());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    assert!(
        stderr.contains("1 of the excitation's 36 frequencies are not"),
        "{stderr}"
    );
}
