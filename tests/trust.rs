//! Issue 8: every run ends, nothing panics, real WAMIT runs are read by the
//! format, every coupled root is found. One test (or more) per defect of the
//! issue, each against an independent reference.

mod common;

use hydro::input::vessel_file::load_vessel;
use hydro::physics::hydrostatics::restoring::restoring_matrix;
use hydro::physics::mesh::{Position, Quadrature, find_equilibrium, hydrostatics};
use hydro::physics::motion::periods::{
    AddedMass, OscillationProblem, coupled_modes, decoupled_mode, mode_nearest,
};
use hydro::physics::{Matrix3, Vector3};
use std::path::{Path, PathBuf};

const RHO: f64 = 1025.0;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Runs hydro, its work bounded ([`common::bounded_command`]); returns
/// (exit code, stdout, stderr).
fn run(args: &[&str]) -> (Option<i32>, String, String) {
    let mut command = common::bounded_command(args, common::CPU_SECONDS);
    let out = command.current_dir(root()).output().unwrap();
    common::assert_not_killed(&out.status, args);
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn problem_of(path: &Path) -> OscillationProblem {
    let loaded = load_vessel(path).unwrap();
    let g = restoring_matrix(&loaded.vessel).unwrap();
    OscillationProblem::new(&g, loaded.dynamics.as_ref().unwrap())
}

// ---- 2. underwater vehicles ------------------------------------------------

#[test]
fn neutrally_buoyant_vehicle_rolls_and_pitches_with_the_closed_form() {
    // vessels/rov.toml: W = B, BG_z = 0.05 m, I_x = 10, I_y = 20 kg m², A44 = 5,
    // A55 = 8 kg m²: T = 2π √((I + A)/(W BG_z)), reference §2 and §5.
    let p = problem_of(&root().join("vessels/rov.toml"));
    let w: f64 = 150.0 * 9.81;
    let bg: f64 = 0.05;
    let roll = 2.0 * std::f64::consts::PI * ((10.0 + 5.0) / (w * bg)).sqrt();
    let pitch = 2.0 * std::f64::consts::PI * ((20.0 + 8.0) / (w * bg)).sqrt();
    let modes = coupled_modes(&p).unwrap();
    assert_eq!(modes.len(), 2, "{modes:?}");
    let r = mode_nearest(&modes, 3, 1.0).unwrap();
    let q = mode_nearest(&modes, 4, 1.0).unwrap();
    assert!(
        (r.period - roll).abs() < 1e-9 * roll,
        "{} vs {roll}",
        r.period
    );
    assert!(
        (q.period - pitch).abs() < 1e-9 * pitch,
        "{} vs {pitch}",
        q.period
    );
    // Decoupled about the CG (the default without a waterplane), the same.
    let cg = Vector3::new(0.0, 0.0, 0.05);
    let at_cg = p.about_point(&cg);
    assert!((decoupled_mode(&at_cg, 3, 1.0).unwrap().period - roll).abs() < 1e-9 * roll);
    assert!((decoupled_mode(&at_cg, 4, 1.0).unwrap().period - pitch).abs() < 1e-9 * pitch);
    assert!(decoupled_mode(&at_cg, 2, 1.0).is_err());
    // The command line says which DOFs have no restoring.
    let (code, out, err) = run(&["periods", "vessels/rov.toml", "--format", "json"]);
    assert_eq!(code, Some(0), "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let free: Vec<&str> = v["without_restoring"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s.as_str().unwrap())
        .collect();
    assert_eq!(free, ["surge", "sway", "heave", "yaw"]);
    assert!(
        v["decoupled"]["heave"]["error"]
            .as_str()
            .unwrap()
            .contains("no restoring")
    );
    assert_eq!(v["coupled"].as_array().unwrap().len(), 2);
}

#[test]
fn response_without_restoring_is_refused() {
    let (code, _, err) = run(&["response", "vessels/rov.toml", "--dof", "heave"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("no restoring"), "{err}");
    assert!(!err.contains("inf"), "{err}");
}

/// A vessel file with the given body in a temporary folder.
fn write_vessel(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn the_rov_with_inertia_and_added_mass_ends_at_once() {
    // The hang: rov.toml plus [inertia] and [hydrodynamics.added_mass].
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(root().join("vessels/rov.toml")).unwrap();
    let v = write_vessel(dir.path(), "rov.toml", &text);
    let (code, _, err) = run(&["periods", v.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{err}");
}

// ---- 3. coupled roots from continuous branches ----------------------------

/// The condensed K − ω²M (surge, sway, yaw eliminated exactly) written out here.
fn condensed(p: &OscillationProblem, omega: f64) -> Matrix3<f64> {
    let m = p.rigid_body_mass + p.added_mass.added_mass_at(omega).unwrap();
    let (s, f) = ([2usize, 3, 4], [0usize, 1, 5]);
    let pick = |x: &hydro::physics::Matrix6<f64>, r: &[usize; 3], c: &[usize; 3]| {
        Matrix3::from_fn(|i, j| x[(r[i], c[j])])
    };
    let t = -pick(&m, &f, &f).try_inverse().unwrap() * pick(&m, &f, &s);
    let k = pick(&p.restoring, &s, &s) + pick(&p.restoring, &s, &f) * t;
    let mm = pick(&m, &s, &s) + pick(&m, &s, &f) * t;
    k - mm * omega * omega
}

#[test]
fn strongly_coupled_heave_and_pitch_every_root_and_no_spurious_one() {
    // The tanker with R55 swept across the crossing of its uncoupled heave and
    // pitch periods: each reported ω is a root of det(G − ω²M(ω)) (smallest
    // |eigenvalue| below 1e-9 of the largest) and the number of modes equals the
    // number of sign changes of the determinant sampled finely over the table.
    let loaded = load_vessel(&root().join("vessels/tanker.toml")).unwrap();
    let base = problem_of(&root().join("vessels/tanker.toml"));
    let v = &loaded.vessel;
    let AddedMass::Table(table) = &base.added_mass else {
        panic!("the tanker has a WAMIT table")
    };
    let r55 = 0.25 * 246.0;
    for k in 0..=24 {
        let radius = r55 * (0.95 + 0.01 * k as f64);
        let p = base.with_radius_of_gyration(&v.centre_of_gravity, v.mass, 4, radius);
        let modes = coupled_modes(&p).unwrap();
        for m in &modes {
            let e = condensed(&p, m.omega).complex_eigenvalues();
            let mags: Vec<f64> = e.iter().map(|c| c.norm()).collect();
            let (lo, hi) = mags
                .iter()
                .fold((f64::INFINITY, 0.0f64), |(l, h), &x| (l.min(x), h.max(x)));
            assert!(
                lo <= 1e-9 * hi,
                "R55 = {radius}: ω = {} is not a root ({lo} vs {hi})",
                m.omega
            );
        }
        let (w0, w1) = (table.omega[0], *table.omega.last().unwrap());
        let n = 4_000;
        let mut changes = 0;
        let mut previous = condensed(&p, w0).determinant();
        for i in 1..=n {
            let d = condensed(&p, w0 + (w1 - w0) * i as f64 / n as f64).determinant();
            if d != 0.0 && previous != 0.0 && (d > 0.0) != (previous > 0.0) {
                changes += 1;
            }
            if d != 0.0 {
                previous = d;
            }
        }
        assert_eq!(modes.len(), changes, "R55 = {radius}: {modes:?}");
    }
}

// ---- 4. WAMIT readers follow the format -----------------------------------

/// Copies the tanker's WAMIT run, letting `edit` change the text of one file.
/// A file extension and an edit of that file's text.
type Edit<'a> = (&'a str, &'a dyn Fn(&str) -> String);

fn tanker_copy(dir: &Path, edits: &[Edit]) -> PathBuf {
    let src = root().join("vessels/mss/tanker");
    for e in ["1", "hst", "frc", "out"] {
        let mut text = std::fs::read_to_string(src.join(format!("tanker.{e}"))).unwrap();
        for (ext, edit) in edits {
            if *ext == e {
                text = edit(&text);
            }
        }
        std::fs::write(dir.join(format!("tanker.{e}")), text).unwrap();
    }
    write_vessel(
        dir,
        "t.toml",
        "name = \"t\"\nkind = \"surface\"\ntype = \"tanker\"\n[particulars]\nlpp = 246.0\nbeam = 46.0\ndraft = 10.0\n[hydrodynamics]\nwamit = \"tanker\"\n",
    )
}

fn replace_matching(text: &str, label: &str, with: &str) -> String {
    text.lines()
        .map(|l| {
            if l.contains(label) {
                with.to_string()
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The `.frc` of alternative 1 (WAMIT manual: title, IOPTN, VCG, three rows of
/// radii of gyration, NBETAH, NFIELD) for the tanker's CG and radii.
const FRC_ALT1: &str = "tanker alternative 1\n 1 0 1 0 0 0 0 0 0\n 2.5\n 16.0 0.0 0.0\n 0.0 61.0 0.0\n 0.0 0.0 62.0\n 0\n 0\n";

fn periods_json(vessel: &Path) -> serde_json::Value {
    let (code, out, err) = run(&["periods", vessel.to_str().unwrap(), "--format", "json"]);
    assert_eq!(code, Some(0), "{err}");
    serde_json::from_str(&out).unwrap()
}

#[test]
fn out_with_a_one_number_vcg_and_no_density_reads_like_the_full_one() {
    let full = tempfile::tempdir().unwrap();
    let short = tempfile::tempdir().unwrap();
    let frc = |_: &str| FRC_ALT1.to_string();
    let cg3 = |t: &str| {
        replace_matching(
            t,
            "(Xg,Yg,Zg):",
            " Center of Gravity  (Xg,Yg,Zg):     0.000000     0.000000     2.500000",
        )
    };
    let cg1 = |t: &str| {
        replace_matching(
            t,
            "(Xg,Yg,Zg):",
            " Center of Gravity  (Xg,Yg,Zg):     2.500000",
        )
    };
    let no_density =
        |t: &str| replace_matching(t, "Water density:", " Water depth:        infinite");
    let a = tanker_copy(full.path(), &[("frc", &frc), ("out", &cg3)]);
    let b = tanker_copy(
        short.path(),
        &[("frc", &frc), ("out", &cg1), ("out", &no_density)],
    );
    let (va, vb) = (periods_json(&a), periods_json(&b));
    assert_eq!(va["decoupled"], vb["decoupled"]);
    assert_eq!(va["coupled"], vb["coupled"]);
    // The note says which density was taken.
    let (_, _, err) = run(&["periods", b.to_str().unwrap()]);
    assert!(
        err.contains("no water density") && err.contains("1025"),
        "{err}"
    );
}

#[test]
fn out_values_must_be_positive_and_name_their_line() {
    for (label, line) in [
        (
            "Gravity:",
            " Gravity:     0.00000                Length scale:        1.00000",
        ),
        (
            "Gravity:",
            " Gravity:    -9.80665                Length scale:        1.00000",
        ),
        (
            "Gravity:",
            " Gravity:     9.80665                Length scale:        0.00000",
        ),
        (
            "Gravity:",
            " Gravity:     9.80665                Length scale:       -1.00000",
        ),
        (
            "Water density:",
            " Water depth:        infinite       Water density:     0.0",
        ),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let edit = |t: &str| replace_matching(t, label, line);
        let v = tanker_copy(dir.path(), &[("out", &edit)]);
        let (code, _, err) = run(&["periods", v.to_str().unwrap()]);
        assert_eq!(code, Some(2), "{line}: {err}");
        assert!(err.contains("tanker.out:9"), "{line}: {err}");
        assert!(err.contains("expected a positive number"), "{err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    }
}

#[test]
fn degenerate_wamit_data_end_with_an_answer_or_an_error() {
    // The hangs and panics: C33 = 0 in the .hst, a .frc entry of 1e30,
    // M35 = 1e15. Each run ends within seconds with exit 0 or 2 and no NaN.
    let c33 = |t: &str| {
        t.lines()
            .map(|l| {
                let f: Vec<&str> = l.split_whitespace().collect();
                if f.len() == 3 && f[0] == "3" && f[1] == "3" {
                    "     3     3   0.000000E+00".into()
                } else {
                    l.to_string()
                }
            })
            .collect::<Vec<_>>()
            .join("\n")
    };
    let frc_row = |t: &str, row: usize, col: usize, value: &str| {
        // Row `row` (1-based) of the mass matrix: the lines after the IMASS flag.
        let lines: Vec<String> = t.lines().map(String::from).collect();
        let flag = lines
            .iter()
            .position(|l| l.split_whitespace().count() == 1 && l.trim() == "1")
            .unwrap();
        let mut out = lines.clone();
        let mut f: Vec<String> = lines[flag + row]
            .split_whitespace()
            .map(String::from)
            .collect();
        f[col - 1] = value.into();
        out[flag + row] = f.join(" ");
        out.join("\n")
    };
    let huge = |t: &str| frc_row(t, 1, 1, "1e30");
    let m35 = |t: &str| frc_row(t, 3, 5, "1e15");
    let cases: Vec<Edit> = vec![("hst", &c33), ("frc", &huge), ("frc", &m35)];
    for (ext, edit) in cases {
        let dir = tempfile::tempdir().unwrap();
        let v = tanker_copy(dir.path(), &[(ext, edit)]);
        let (code, out, err) = run(&["periods", v.to_str().unwrap(), "--format", "csv"]);
        assert!(matches!(code, Some(0) | Some(2)), "{ext}: {code:?} {err}");
        assert!(!err.contains("panicked"), "{err}");
        assert!(!out.contains("NaN") && !out.contains("inf"), "{out}");
    }
}

#[test]
fn a_one_period_table_is_warned_of() {
    // Keep the ω = 0 and ω = ∞ rows and one positive period: the heave root is
    // interpolated over a gap far wider than 20 % of ω, with 2 frequencies.
    let dir = tempfile::tempdir().unwrap();
    let one = |t: &str| {
        let keep = |l: &str| {
            let p: f64 = l
                .split_whitespace()
                .next()
                .and_then(|v| v.parse().ok())
                .unwrap_or(f64::NAN);
            p == -1.0 || p == 0.0 || (p - 9.0).abs() < 0.6
        };
        t.lines().filter(|l| keep(l)).collect::<Vec<_>>().join("\n")
    };
    let v = tanker_copy(dir.path(), &[("1", &one)]);
    let (code, _, err) = run(&["periods", v.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{err}");
    assert!(
        err.contains("the added-mass data have only 3 frequencies"),
        "{err}"
    );
    assert!(err.contains("more than 20 % of ω apart"), "{err}");
}

#[test]
fn a_huge_added_mass_table_entry_ends() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("a.csv"),
        "omega,a33,a44,a55\n0.2,1e308,1e9,1e10\n0.8,1e308,1e9,1e10\n",
    )
    .unwrap();
    let v = write_vessel(
        dir.path(),
        "v.toml",
        "name = \"v\"\nkind = \"surface\"\ntype = \"tanker\"\n[particulars]\nlpp = 100.0\nbeam = 20.0\ndraft = 5.0\nblock_coefficient = 1.0\n[gravity]\nkg = 4.0\n[buoyancy]\nkb = 2.5\n[waterplane]\nrectangle = true\n[hydrodynamics]\ntable = \"a.csv\"\n",
    );
    let (code, out, err) = run(&["periods", v.to_str().unwrap()]);
    assert!(matches!(code, Some(0) | Some(2)), "{err}");
    assert!(
        !out.contains("NaN") && !err.contains("panicked"),
        "{out}{err}"
    );
}

// ---- 4. GDF coordinates are dimensional ------------------------------------

fn box_gdf(ulen: f64) -> String {
    // A closed 10 × 4 × 3 m box, z up, waterline 2 m above the keel.
    let (l, b, lo, hi) = (5.0, 2.0, -2.0, 1.0);
    let quads = [
        [[-l, -b, lo], [-l, b, lo], [l, b, lo], [l, -b, lo]],
        [[-l, -b, hi], [l, -b, hi], [l, b, hi], [-l, b, hi]],
        [[-l, -b, lo], [l, -b, lo], [l, -b, hi], [-l, -b, hi]],
        [[-l, b, lo], [-l, b, hi], [l, b, hi], [l, b, lo]],
        [[-l, -b, lo], [-l, -b, hi], [-l, b, hi], [-l, b, lo]],
        [[l, -b, lo], [l, b, lo], [l, b, hi], [l, -b, hi]],
    ];
    let mut s = format!("box\n{ulen} 9.81 ULEN GRAV\n0 0 ISX ISY\n6\n");
    for q in quads {
        for p in q {
            s += &format!("{} {} {}\n", p[0], p[1], p[2]);
        }
    }
    s
}

#[test]
fn gdf_length_scale_does_not_scale_the_geometry() {
    let dir = tempfile::tempdir().unwrap();
    let mut volumes = Vec::new();
    for ulen in [1.0, 10.0] {
        let p = dir.path().join(format!("box{ulen}.gdf"));
        std::fs::write(&p, box_gdf(ulen)).unwrap();
        let m = hydro::input::mesh_file::read_mesh(&p).unwrap();
        volumes.push(
            hydrostatics(&m, &Position::default(), Quadrature::Exact)
                .unwrap()
                .volume,
        );
    }
    assert_eq!(volumes[0], volumes[1]);
    assert!((volumes[0] - 10.0 * 4.0 * 2.0).abs() < 1e-12);
}

#[test]
fn gdf_header_claiming_a_hundred_million_panels_is_refused_without_allocating() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("lie.gdf");
    let mut text = "lie\n1 9.81\n0 0\n99999999\n".to_string();
    text += &"1 0 0 0 1 0 0 0 1 1 1 1\n".repeat(10);
    std::fs::write(&p, &text).unwrap();
    let (code, _, err) = run(&["hull", p.to_str().unwrap()]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("file ends early"), "{err}");
}

// ---- 5. non-planar quadrilaterals and loll ---------------------------------

/// ∬1, ∬x, ∬x², ∬y² of the waterline cut of a mesh at heave z, by the
/// shoelace formulas over the segments where the fan triangles of each panel
/// (first vertex to the others) cross z = 0, oriented by the panel's normal.
fn cut_polygon_moments(m: &hydro::physics::mesh::Mesh, z: f64) -> [f64; 4] {
    let mut s = [0.0; 4];
    for f in m.faces() {
        let p: Vec<Vector3<f64>> = f
            .iter()
            .map(|&i| m.vertices[i as usize] + Vector3::new(0.0, 0.0, z))
            .collect();
        for k in 1..p.len() - 1 {
            let t = [p[0], p[k], p[k + 1]];
            if !t.iter().any(|v| v.z > 0.0) {
                continue; // dry: its edges on the plane belong to the wet panel below
            }
            let mut cut: Vec<Vector3<f64>> = Vec::new();
            for i in 0..3 {
                let (a, b) = (t[i], t[(i + 1) % 3]);
                if a.z == 0.0 {
                    cut.push(a);
                }
                if (a.z > 0.0 && b.z < 0.0) || (a.z < 0.0 && b.z > 0.0) {
                    cut.push(a + (b - a) * (a.z / (a.z - b.z)));
                }
            }
            if cut.len() != 2 {
                continue;
            }
            let n = (t[1] - t[0]).cross(&(t[2] - t[0]));
            // Tangent n × e_z: the same turn of the outward normal all round.
            let d = Vector3::new(n.y, -n.x, 0.0);
            let (mut a, mut b) = (cut[0], cut[1]);
            if (b - a).dot(&d) < 0.0 {
                std::mem::swap(&mut a, &mut b);
            }
            let c = a.x * b.y - b.x * a.y;
            s[0] += c / 2.0;
            s[1] += (a.x + b.x) * c / 6.0;
            s[2] += (a.x * a.x + a.x * b.x + b.x * b.x) * c / 12.0;
            s[3] += (a.y * a.y + a.y * b.y + b.y * b.y) * c / 12.0;
        }
    }
    let sign = s[0].signum();
    s.map(|v| v * sign)
}

#[test]
fn curved_quads_integrate_like_their_waterline_polygon() {
    let (l, b, t, freeboard, nx, nz) = (100.0, 10.0, 6.25, 4.0, 40, 20);
    let m = common::wigley(l, b, t, freeboard, nx, nz);
    let row = (t + freeboard) / nz as f64;
    // Waterline on vertex row 12 (z = −4 + 12 row = 2.15 m below the design
    // waterline), and half way between rows 12 and 13.
    for shift in [0.0, 0.5] {
        let z_body = -freeboard + (12.0 + shift) * row;
        let heave = -z_body;
        let h = hydrostatics(
            &m,
            &Position {
                z: heave,
                phi: 0.0,
                theta: 0.0,
            },
            Quadrature::Exact,
        )
        .unwrap();
        let [a, sx, sxx, syy] = cut_polygon_moments(&m, heave);
        let w = &h.waterplane;
        let rel = |x: f64, y: f64| (x - y).abs() / y.abs().max(1e-300);
        assert!(rel(w.area, a) < 1e-9, "A {} vs {a}", w.area);
        assert!(
            (w.lcf - sx / a).abs() < 1e-9 * l,
            "LCF {} vs {}",
            w.lcf,
            sx / a
        );
        assert!(
            rel(w.longitudinal_inertia, sxx - a * (sx / a).powi(2)) < 1e-9,
            "I_L"
        );
        assert!(
            rel(w.transverse_inertia, syy) < 1e-9,
            "I_T {} vs {syy}",
            w.transverse_inertia
        );
    }
}

#[test]
fn unstable_box_finds_its_angle_of_loll_from_upright() {
    // KG above the metacentre and no heeling moment: wall-sided loll angle
    // tan φ = √(−2 GM / BM), reached from an upright start.
    let (l, b, t, kg) = (40.0, 10.0, 4.0, 4.2);
    let m = common::closed_box(l, b, -6.0, t, 3);
    let bm = b * b / (12.0 * t);
    let gm = t / 2.0 + bm - kg;
    assert!(gm < 0.0);
    let expected = (-2.0 * gm / bm).sqrt().atan();
    let mass = RHO * l * b * t;
    let eq = find_equilibrium(
        &m,
        mass,
        RHO,
        &Vector3::new(0.0, 0.0, t - kg),
        Position::default(),
    )
    .unwrap();
    assert!(eq.loll && eq.roll_stable, "{eq:?}");
    assert!(
        (eq.position.phi.abs() - expected).abs() < 1e-6,
        "{} vs {}",
        eq.position.phi.to_degrees(),
        expected.to_degrees()
    );
    // With a small offset to port it lolls to port.
    let eq = find_equilibrium(
        &m,
        mass,
        RHO,
        &Vector3::new(0.0, -0.01, t - kg),
        Position::default(),
    )
    .unwrap();
    assert!(eq.position.phi < 0.0 && eq.roll_stable, "{eq:?}");
}

// ---- 6. ballast -------------------------------------------------------------

fn trim_json(args: &[&str]) -> (Option<i32>, serde_json::Value) {
    let mut all = vec!["trim"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--format", "json"]);
    let (code, out, err) = run(&all);
    (
        code,
        serde_json::from_str(&out).unwrap_or_else(|_| panic!("{err}")),
    )
}

#[test]
fn a_trim_met_exactly_with_tanks_at_a_limit_is_feasible() {
    // Ask first for a heel the tanks can only just give, then reuse its
    // achieved attitude: met exactly, some tanks at a limit, exit 0.
    let (code, v) = trim_json(&["--z", "0", "--phi", "40"]);
    assert_eq!(code, Some(1));
    let a = &v["achieved"];
    let (z, phi, theta) = (
        a["z_m"].as_f64().unwrap(),
        a["phi_deg"].as_f64().unwrap(),
        a["theta_deg"].as_f64().unwrap(),
    );
    let (code, w) = trim_json(&[
        "--z",
        &z.to_string(),
        "--phi",
        &phi.to_string(),
        "--theta",
        &theta.to_string(),
    ]);
    assert_eq!(code, Some(0), "{w}");
    assert_eq!(w["feasible"], true);
    let limited = w["tanks"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|t| !t["at_limit"].is_null())
        .count();
    assert!(limited > 0, "{w}");
}

// ---- 7. input limits --------------------------------------------------------

#[test]
fn tanks_must_lie_inside_the_hull() {
    let base = "name = \"b\"\nkind = \"surface\"\n[particulars]\nlpp = 100.0\nbeam = 20.0\ndraft = 5.0\nblock_coefficient = 1.0\n[gravity]\nkg = 4.0\n[buoyancy]\nkb = 2.5\n[waterplane]\nrectangle = true\n";
    for (tank, field) in [
        (
            "x = 0.0\ny = 0.0\nz = 2.0\nlength = 500.0\nbreadth = 5.0\nheight = 2.0",
            "tank[0].x",
        ),
        (
            "x = 0.0\ny = 0.0\nz = 500.0\nlength = 5.0\nbreadth = 5.0\nheight = 2.0",
            "tank[0].z",
        ),
        (
            "x = 0.0\ny = 8.0\nz = 2.0\nlength = 5.0\nbreadth = 5.0\nheight = 2.0",
            "tank[0].y",
        ),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let v = write_vessel(
            dir.path(),
            "b.toml",
            &format!("{base}[[tank]]\nname = \"t\"\n{tank}\n"),
        );
        let (code, _, err) = run(&["gm", v.to_str().unwrap()]);
        assert_eq!(code, Some(2), "{tank}: {err}");
        assert!(err.contains(field), "{field}: {err}");
    }
}

// ---- 8. the shell -------------------------------------------------------------

#[test]
fn negative_numbers_are_option_values() {
    for args in [
        vec![
            "restoring",
            "vessels/ship.toml",
            "--z",
            "-1.5",
            "--phi",
            "-2",
        ],
        vec!["restoring", "vessels/ship.toml", "--about", "-5,0,0"],
        vec!["trim", "--z", "-0.5", "--phi", "-1", "--theta", "-0.5"],
        vec!["hull", "vessels/mss/tanker/tanker.gdf", "--z", "-0.5"],
    ] {
        let (code, _, err) = run(&args);
        assert!(matches!(code, Some(0) | Some(1)), "{args:?}: {err}");
    }
}

#[test]
fn a_closed_pipe_ends_quietly_in_every_format() {
    for format in ["table", "csv", "json"] {
        let mut child = std::process::Command::new(assert_cmd::cargo::cargo_bin("hydro"))
            .current_dir(root())
            .args([
                "hull",
                "vessels/mss/tanker/tanker.gdf",
                "--drafts",
                "1:0.01:10",
                "--format",
                format,
            ])
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        drop(child.stdout.take()); // the reader goes away at once
        let out = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(0), "{format}: {err}");
        assert!(
            !err.contains("Broken pipe") && !err.contains("error"),
            "{format}: {err}"
        );
    }
}

#[test]
fn plot_names_its_format() {
    let (code, _, err) = run(&[
        "pretrim",
        "vessels/semisub-ballast.toml",
        "--scenario",
        "vessels/scenarios/rocket-transfer.toml",
        "--plot",
        "x.png",
    ]);
    assert_eq!(code, Some(2));
    assert!(err.contains(".svg"), "{err}");
}

/// The weighted bounded least-squares optimum by exhaustive enumeration: every
/// tank empty-limited, full-limited or free, the free ones solved by the
/// normal equations of the weighted problem (least water among them).
fn enumerated_optimum(
    h: &nalgebra::DMatrix<f64>,
    w: &nalgebra::DMatrix<f64>,
    y: &nalgebra::DVector<f64>,
    lower: &[f64],
    upper: &[f64],
) -> f64 {
    let n = lower.len();
    let mut best = f64::INFINITY;
    for code in 0..3usize.pow(n as u32) {
        let mut x = nalgebra::DVector::zeros(n);
        let mut free = Vec::new();
        let mut c = code;
        for i in 0..n {
            match c % 3 {
                0 => x[i] = lower[i],
                1 => x[i] = upper[i],
                _ => free.push(i),
            }
            c /= 3;
        }
        if !free.is_empty() {
            let a = nalgebra::DMatrix::from_fn(3, free.len(), |r, k| h[(r, free[k])]);
            let rhs = w * (y - h * &x);
            let wa = w * &a;
            // Minimum-norm least squares through the SVD.
            let sol = wa
                .clone()
                .svd(true, true)
                .solve(&rhs, 1e-12 * wa.norm())
                .unwrap();
            let mut inside = true;
            for (k, &i) in free.iter().enumerate() {
                if sol[k] < lower[i] - 1e-12 || sol[k] > upper[i] + 1e-12 {
                    inside = false;
                }
                x[i] = sol[k];
            }
            if !inside {
                continue;
            }
        }
        best = best.min((w * (h * &x - y)).norm());
    }
    best
}

#[test]
fn trim_matches_an_exhaustive_bounded_least_squares_on_random_layouts() {
    use hydro::physics::loading::ballast::{ballast_matrix, trim_volumes};
    let mut state = 0x1234_5678_9abc_def1u64;
    let mut uniform = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let rho_g = 1025.0 * 9.81;
    let mut met = 0;
    for case in 0..60 {
        let n = 4 + case % 5;
        let centres: Vec<Vector3<f64>> = (0..n)
            .map(|_| Vector3::new(100.0 * uniform() - 50.0, 60.0 * uniform() - 30.0, 10.0))
            .collect();
        let capacity: Vec<f64> = (0..n).map(|_| 200.0 + 1800.0 * uniform()).collect();
        let filled: Vec<f64> = capacity.iter().map(|c| c * uniform()).collect();
        let lower: Vec<f64> = filled.iter().map(|v| -v).collect();
        let upper: Vec<f64> = (0..n).map(|i| capacity[i] - filled[i]).collect();
        let h = ballast_matrix(rho_g, &centres);
        // Requests from gentle to far beyond the tanks' reach.
        let scale = [0.1, 0.5, 2.0][case % 3];
        let volumes =
            nalgebra::DVector::from_fn(n, |i, _| scale * (upper[i] - lower[i]) * (uniform() - 0.5));
        let target = &h * volumes;
        let y = Vector3::new(target[0], target[1], target[2]);
        let sol = trim_volumes(
            &h,
            &y,
            &nalgebra::DVector::from_vec(lower.clone()),
            &nalgebra::DVector::from_vec(upper.clone()),
        )
        .unwrap();
        let w = nalgebra::DMatrix::from_diagonal(&nalgebra::DVector::from_fn(3, |r, _| {
            1.0 / h.row(r).norm()
        }));
        let yv = nalgebra::DVector::from_column_slice(y.as_slice());
        let got = (&w * (&h * &sol.change - &yv)).norm();
        let best = enumerated_optimum(&h, &w, &yv, &lower, &upper);
        let scale_y = (&w * &yv).norm();
        assert!(
            got <= best + 1e-9 * scale_y,
            "case {case}: residual {got} above the optimum {best}"
        );
        for i in 0..n {
            // A tank is at a limit exactly, or clearly away from it (no 0.015 m³
            // left in an "empty" tank).
            let gap = (sol.change[i] - lower[i]).min(upper[i] - sol.change[i]);
            assert!(
                gap == 0.0 || gap > 1e-9 * (upper[i] - lower[i]),
                "case {case}: tank {i} a hair ({gap} m³) from its limit"
            );
            assert!(
                sol.change[i] >= lower[i] && sol.change[i] <= upper[i],
                "case {case}: tank {i} outside its limits"
            );
        }
        let reachable = best <= 1e-9 * scale_y;
        let clear = best <= 1e-10 * scale_y || best >= 1e-8 * scale_y;
        if clear {
            assert_eq!(
                sol.feasible, reachable,
                "case {case}: feasible {} but optimum {best} (|Wy| {scale_y})",
                sol.feasible
            );
        }
        met += reachable as usize;
    }
    // Both kinds of request occurred.
    assert!(met > 5 && met < 55, "{met} of 60 reachable");
}

#[test]
fn frc_labels_after_values_and_an_hst_header_read_like_the_bare_files() {
    // WAMIT lets a label follow the values on each .frc line (`... IOPTN(1-9)`,
    // as WEC-Sim's sphere run has) and writes a header line on the .hst when
    // NUMHDR = 1: the same run with both reads as the bare one.
    let bare = tempfile::tempdir().unwrap();
    let labelled = tempfile::tempdir().unwrap();
    let label = |t: &str| {
        t.lines()
            .enumerate()
            .map(|(i, l)| {
                if i == 0 || l.trim().is_empty() {
                    l.to_string()
                } else {
                    format!("{l}    LABEL({i})")
                }
            })
            .collect::<Vec<_>>()
            .join("\n")
    };
    let header = |t: &str| format!(" WAMIT -- Force Output File -- tanker.hst   05-Dec-2016\n{t}");
    let a = tanker_copy(bare.path(), &[]);
    let b = tanker_copy(labelled.path(), &[("frc", &label), ("hst", &header)]);
    let (va, vb) = (periods_json(&a), periods_json(&b));
    assert_eq!(va["decoupled"], vb["decoupled"]);
    assert_eq!(va["coupled"], vb["coupled"]);
    // A bad value before the label is still named.
    let bad = tempfile::tempdir().unwrap();
    let broken = |t: &str| {
        let mut lines: Vec<String> = t.lines().map(String::from).collect();
        lines[2] = "abc    RHO".into();
        lines.join("\n")
    };
    let v = tanker_copy(bad.path(), &[("frc", &broken)]);
    let (code, _, err) = run(&["periods", v.to_str().unwrap()]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("tanker.frc:3: field 1") && err.contains("'abc'"),
        "{err}"
    );
}
