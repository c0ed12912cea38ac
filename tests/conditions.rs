//! Several loading conditions (issue 11): `[[hydrodynamics.condition]]` entries
//! and `periods --sweep draft`, against closed forms for a box barge with
//! constant added mass, against each condition read as a vessel file of its own,
//! and against the root condition of the mixed data written out in the test.

mod common;

use hydro::input::vessel_file::load_vessel;
use hydro::physics::hydrostatics::restoring::restoring_matrix;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

const RHO: f64 = 1025.0;
const G: f64 = 9.81;
const L: f64 = 60.0;
const B: f64 = 12.0;
const KG: f64 = 3.5;
const R44: f64 = 4.2;

/// Added mass of the barge at draught t, made up for the test (constant in ω).
fn a33(t: f64) -> f64 {
    0.8 * RHO * L * B * t
}
fn a44(t: f64) -> f64 {
    0.15 * RHO * L * B * t * R44 * R44
}

/// One box-barge condition as TOML: particulars, gravity, waterplane, inertia
/// and constant added mass at draught t.
fn barge_condition(t: f64) -> String {
    format!(
        "particulars = {{ lpp = {L}, beam = {B}, draft = {t}, volume = {v} }}\n\
         gravity = {{ x = 0.0, kg = {KG} }}\n\
         buoyancy = {{ x = 0.0, kb = {kb} }}\n\
         waterplane = {{ rectangle = true }}\n\
         inertia = {{ r44 = {R44}, r55 = 15.0, r66 = 15.0 }}\n\
         added_mass = {{ a33 = {a33}, a44 = {a44} }}\n",
        v = L * B * t,
        kb = t / 2.0,
        a33 = a33(t),
        a44 = a44(t),
    )
}

fn barge_file(drafts: &[f64]) -> String {
    let mut s =
        format!("name = \"barge\"\nkind = \"surface\"\n[environment]\nrho = {RHO}\ng = {G}\n");
    for &t in drafts {
        s.push_str("\n[[hydrodynamics.condition]]\n");
        s.push_str(&format!("draft = {t}\n"));
        s.push_str(&barge_condition(t));
    }
    s
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

use common::hydro_run as hydro;

fn f(v: &serde_json::Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} missing in {v}"))
}

#[test]
fn box_barge_sweep_follows_the_interpolated_closed_form() {
    let dir = tempfile::tempdir().unwrap();
    let (t1, t2) = (2.0, 4.0);
    let file = write(dir.path(), "barge.toml", &barge_file(&[t1, t2]));
    let (code, json, err) = hydro(&[
        "periods",
        file.to_str().unwrap(),
        "--sweep",
        "draft=2:0.25:4",
        "--format",
        "json",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let rows = json["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 9);
    for row in rows {
        let t = f(row, "draft_m");
        let s = (t - t1) / (t2 - t1);
        let lin = |x1: f64, x2: f64| (1.0 - s) * x1 + s * x2;
        // Heave: m, A33 and C33 = ρ g L B linear in draught as stated.
        let m = |t: f64| RHO * L * B * t;
        let c33 = RHO * G * L * B;
        let expected = 2.0 * PI * ((lin(m(t1), m(t2)) + lin(a33(t1), a33(t2))) / c33).sqrt();
        let got = f(row, "T_heave_decoupled_s");
        assert!(
            (got / expected - 1.0).abs() < 1e-9,
            "heave at {t}: {got} vs {expected}"
        );
        assert!((f(row, "mass_t") * 1000.0 / lin(m(t1), m(t2)) - 1.0).abs() < 1e-12);
        // Roll about the CF (on the waterline above the CG): M44 = m (r44² + z_g²)
        // and C44 = ρ g ∇ GM_T with the box's KB = T/2, BM = B²/12T; each
        // condition's own, mixed linearly.
        let m44 = |t: f64| m(t) * (R44 * R44 + (t - KG).powi(2));
        let c44 = |t: f64| RHO * G * L * B * t * (t / 2.0 + B * B / (12.0 * t) - KG);
        let expected = 2.0
            * PI
            * ((lin(m44(t1), m44(t2)) + lin(a44(t1), a44(t2))) / lin(c44(t1), c44(t2))).sqrt();
        let got = f(row, "T_roll_decoupled_s");
        assert!(
            (got / expected - 1.0).abs() < 1e-9,
            "roll at {t}: {got} vs {expected}"
        );
    }
}

#[test]
fn each_condition_is_the_vessel_file_it_would_be_alone() {
    let dir = tempfile::tempdir().unwrap();
    let drafts = [2.0, 3.0, 4.5];
    let file = write(dir.path(), "barge.toml", &barge_file(&drafts));
    let (code, swept, err) = hydro(&[
        "periods",
        file.to_str().unwrap(),
        "--sweep",
        "draft=2:0.5:4.5",
        "--format",
        "json",
    ]);
    assert_eq!(code, Some(0), "{err}");
    for &t in &drafts {
        // The same condition written as an ordinary single-condition file.
        let single = format!(
            "name = \"barge\"\nkind = \"surface\"\n[environment]\nrho = {RHO}\ng = {G}\n{}",
            barge_condition(t)
                .replace("particulars = ", "[particulars]\n")
                .lines()
                .map(|l| match l.split_once(" = {") {
                    Some((k, rest)) if !l.starts_with('[') => format!(
                        "[{}]\n{}",
                        if k == "added_mass" {
                            "hydrodynamics.added_mass"
                        } else {
                            k
                        },
                        rest.trim_end_matches('}').replace(", ", "\n")
                    ),
                    _ => l.replace("{ ", "").replace(" }", "").replace(", ", "\n"),
                })
                .collect::<Vec<_>>()
                .join("\n")
        );
        let alone = write(dir.path(), &format!("alone-{t}.toml"), &single);
        let (code, one, err) = common::periods_run(alone.to_str().unwrap());
        assert_eq!(code, Some(0), "{err}\n{single}");
        let (code, at, err) = hydro(&[
            "periods",
            file.to_str().unwrap(),
            "--draft",
            &t.to_string(),
            "--format",
            "json",
        ]);
        assert_eq!(code, Some(0), "{err}");
        assert_eq!(f(&at, "draft_m"), t);
        let row = swept["rows"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| f(r, "draft_m") == t)
            .unwrap();
        for mode in ["heave", "roll", "pitch"] {
            let t_one = f(&one["decoupled"][mode], "T_s");
            assert_eq!(f(&at["decoupled"][mode], "T_s"), t_one, "{mode} at {t}");
            assert_eq!(
                common::coupled_period(&at, mode),
                common::coupled_period(&one, mode)
            );
            assert_eq!(
                f(row, &format!("T_{mode}_decoupled_s")),
                t_one,
                "{mode} at {t}"
            );
            assert_eq!(
                f(row, &format!("T_{mode}_coupled_s")),
                common::coupled_period(&one, mode)
            );
        }
    }
}

#[test]
fn capytaine_barge_conditions_state_the_box_closed_forms() {
    // vessels/barge-drafts.toml: Capytaine's .hst at each draught against the
    // box's ρ g A_wp, ρ g (I_T + ∇ (z_B − z_G)) and ρ g (I_L + ∇ (z_B − z_G))
    // (z up, z_B = −T/2, z_G = KG − T), to the 7 digits the export prints.
    // Capytaine, like WAMIT, integrates the waterplane moments one point a
    // panel: on its 1 m × 1 m waterline panels I_T = L Σ y_c² Δy (3300 m⁴, not
    // L B³/12 = 3333.3) and I_L = B Σ x_c² Δx, the sums written out here.
    let l = load_vessel(Path::new("vessels/barge-drafts.toml")).unwrap();
    assert_eq!(l.conditions.len(), 3);
    let (rho, g, l_, b, kg) = (1025.0, 9.81, 40.0, 10.0, 2.5);
    let centroid_moment = |n: usize, width: f64| -> f64 {
        (0..n)
            .map(|k| -width / 2.0 + (k as f64 + 0.5) * width / n as f64)
            .map(|c| c * c * width / n as f64)
            .sum()
    };
    let (i_t, i_l) = (l_ * centroid_moment(10, b), b * centroid_moment(40, l_));
    for c in &l.conditions {
        let t = c.draft;
        let gm = restoring_matrix(&c.vessel).unwrap();
        let volume = l_ * b * t;
        let lever = -t / 2.0 - (kg - t);
        let checks = [
            (2, rho * g * l_ * b),
            (3, rho * g * (i_t + volume * lever)),
            (4, rho * g * (i_l + volume * lever)),
        ];
        for (d, expected) in checks {
            let got = gm[(d, d)];
            assert!(
                (got / expected - 1.0).abs() < 1e-6,
                "T = {t}, C{0}{0}: {got} vs {expected}",
                d + 1
            );
        }
        assert!((c.vessel.mass / (rho * l_ * b * t) - 1.0).abs() < 1e-12);
    }
}

#[test]
fn capytaine_tables_mix_at_each_frequency_between_draughts() {
    // Between the 2 m and 3 m conditions, the decoupled heave root must satisfy
    // ω² (m̄ + Ā33(ω)) = C̄33 with each term linear in draught, A33(ω) of each
    // condition read here from that condition's own table (not the mixed one).
    let l = load_vessel(Path::new("vessels/barge-drafts.toml")).unwrap();
    for t in [2.25, 2.5, 2.9] {
        let (code, json, err) = hydro(&[
            "periods",
            "vessels/barge-drafts.toml",
            "--draft",
            &t.to_string(),
            "--format",
            "json",
        ]);
        assert_eq!(code, Some(0), "{err}");
        let omega = f(&json["decoupled"]["heave"], "omega_rad_s");
        let s = t - 2.0;
        let term = |k: usize| {
            let c = &l.conditions[k];
            let a33 = c.dynamics.added_mass.added_mass_at(omega).unwrap()[(2, 2)];
            let c33 = restoring_matrix(&c.vessel).unwrap()[(2, 2)];
            (c.vessel.mass + a33, c33)
        };
        let (lo, hi) = (term(0), term(1));
        let mass = (1.0 - s) * lo.0 + s * hi.0;
        let stiffness = (1.0 - s) * lo.1 + s * hi.1;
        let residual = omega * omega * mass - stiffness;
        assert!(
            residual.abs() < 1e-9 * stiffness,
            "T = {t}: ω = {omega}, residual {residual}"
        );
    }
}

#[test]
fn bad_conditions_are_named() {
    let dir = tempfile::tempdir().unwrap();
    let good = barge_file(&[2.0, 4.0]);
    let cases: Vec<(&str, String, Vec<&str>, &str)> = vec![
        (
            "no-draft",
            good.replacen("draft = 2\n", "", 1),
            vec![],
            "hydrodynamics.condition[0].draft: missing",
        ),
        (
            "twice",
            good.replace("draft = 4\n", "draft = 2\n")
                .replace("draft = 4,", "draft = 2,"),
            vec![],
            "hydrodynamics.condition[1].draft: 2 m is also the draught of condition 0",
        ),
        (
            "beside",
            good.replacen(
                "[[hydrodynamics.condition]]",
                "[hydrodynamics]\ntable = \"x.csv\"\n\n[[hydrodynamics.condition]]",
                1,
            ),
            vec![],
            "hydrodynamics.table: with [[hydrodynamics.condition]] entries",
        ),
        (
            "bad-volume",
            good.replacen("volume = 1440", "volume = -1", 1),
            vec![],
            "hydrodynamics.condition[0]: particulars.volume: expected a positive number",
        ),
        (
            "outside",
            good.clone(),
            vec!["--draft", "5"],
            "draught 5 m lies outside the loading conditions (2 to 4 m)",
        ),
        (
            "sweep-outside",
            good.clone(),
            vec!["--sweep", "draft=1:1:3"],
            "draught 1 m lies outside",
        ),
    ];
    for (name, text, extra, expected) in cases {
        let file = write(dir.path(), &format!("{name}.toml"), &text);
        let mut args = vec!["periods", file.to_str().unwrap()];
        args.extend(extra);
        let (code, _, err) = hydro(&args);
        assert_eq!(code, Some(2), "{name}: {err}");
        assert!(err.contains(expected), "{name}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{name}: {err}");
        // Said once: the message is not repeated by its error's cause.
        assert_eq!(err.matches(expected).count(), 1, "{name}: {err}");
    }
    // A condition-only field in a file of one condition; --draft without conditions.
    let (code, _, err) = hydro(&["periods", "vessels/tanker.toml", "--draft", "10"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("--draft"), "{err}");
    let text = std::fs::read_to_string("vessels/ship.toml").unwrap()
        + "\n[hydrodynamics]\ndraft = 3.0\nadded_mass = { a33 = 1.0 }\n";
    let file = write(dir.path(), "top-draft.toml", &text);
    let (code, _, err) = hydro(&["gm", file.to_str().unwrap()]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("hydrodynamics.draft: belongs inside a [[hydrodynamics.condition]]"),
        "{err}"
    );
}
