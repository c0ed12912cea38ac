//! The mutation harness (issue 8): every shipped input is damaged in many ways
//! (bits flipped, cut short, lines deleted or repeated, numbers replaced by 0,
//! −0, ±1e308, 1e-308, NaN, inf, nothing or a huge count, garbage inserted) and
//! run in-process through loading and every computation that applies to it.
//! No case may panic, and every input error must name a file. How long the
//! cases take is printed (and the slow ones kept with
//! `HYDRO_MUTATION_KEEP_SLOW`), never asserted: a busy machine would fail
//! it; the work each computation may do is bounded in the library and
//! refused up front past its bound.
//!
//! CI runs a slice (1000 cases a parser); `HYDRO_MUTATION_CASES=100000 cargo
//! test --release --test mutation -- --nocapture` runs that many per parser
//! (shared among its files), `HYDRO_MUTATION_SEED` picks another sequence,
//! `HYDRO_MUTATION_KEEP_SLOW=DIR` keeps the inputs of cases over 1 s there.
//! Each file prints its counts.

mod common;

use hydro::input::mesh_file::{parse_gdf, parse_nemoh_dat, parse_stl};
use hydro::input::scenario::load_scenario;
use hydro::input::vessel_file::{LoadedVessel, load_vessel, load_vessel_text};
use hydro::physics::Vector3;
use hydro::physics::hydrostatics::restoring::restoring_matrix;
use hydro::physics::hydrostatics::stability::stability;
use hydro::physics::loading::ballast::{ballast_matrix, heave_roll_pitch_block, trim_volumes};
use hydro::physics::mesh::{Mesh, Position, Quadrature, hydrostatics, mesh_restoring_forces};
use hydro::physics::motion::periods::{
    AddedMass, OSCILLATING_DOFS, OscillationProblem, coupled_modes, decoupled_mode,
    decoupling_point,
};
use hydro::physics::motion::retardation::retardation;
use nalgebra::DVector;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn cases() -> usize {
    std::env::var("HYDRO_MUTATION_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1000)
}

/// xorshift64*: a small, seeded, reproducible sequence.
struct Rng(u64);
impl Rng {
    fn new(salt: u64) -> Self {
        let seed: u64 = std::env::var("HYDRO_MUTATION_SEED")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(0x9E37_79B9_7F4A_7C15);
        Rng((seed ^ salt.wrapping_mul(0x2545_F491_4F6C_DD1D)).max(1))
    }
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            0
        } else {
            (self.next() % n as u64) as usize
        }
    }
}

const SPECIALS: [&str; 18] = [
    "3.4e38",
    "1e40",
    "340282366920938463463374607431768211455",
    "18446744073709551615",
    "0",
    "-0",
    "1e308",
    "-1e308",
    "1e-308",
    "NaN",
    "nan",
    "inf",
    "-inf",
    "",
    "99999999",
    "1e30",
    "-1",
    "4294967295",
];

/// Spans of the number-like tokens of a text.
fn number_spans(bytes: &[u8]) -> Vec<(usize, usize)> {
    let mut spans = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i];
        if c.is_ascii_digit()
            || ((c == b'-' || c == b'.') && bytes.get(i + 1).is_some_and(|d| d.is_ascii_digit()))
        {
            let start = i;
            while i < bytes.len()
                && matches!(
                    bytes[i],
                    b'0'..=b'9' | b'.' | b'-' | b'+' | b'e' | b'E' | b'D'
                )
            {
                i += 1;
            }
            spans.push((start, i));
        } else {
            i += 1;
        }
    }
    spans
}

fn line_spans(bytes: &[u8]) -> Vec<(usize, usize)> {
    let mut spans = Vec::new();
    let mut start = 0;
    for (i, &b) in bytes.iter().enumerate() {
        if b == b'\n' {
            spans.push((start, i + 1));
            start = i + 1;
        }
    }
    if start < bytes.len() {
        spans.push((start, bytes.len()));
    }
    spans
}

/// One damaged copy of `input`.
fn mutate(rng: &mut Rng, input: &[u8]) -> Vec<u8> {
    let mut b = input.to_vec();
    // Several numbers at once now and then, so that damage combines.
    let rounds = 1 + (rng.below(4) == 0) as usize * 2;
    for _ in 0..rounds {
        match rng.below(9) {
            // A long line (issue 20: a 200 MB header line was echoed whole).
            7 => {
                let i = rng.below(b.len() + 1);
                let fill = [b'9', b'x', b' ', b','][rng.below(4)];
                let long = vec![fill; 1000 + rng.below(200_000)];
                b.splice(i..i, long);
            }
            // One line repeated many times: a count claimed far past the data.
            8 => {
                let lines = line_spans(&b);
                if !lines.is_empty() {
                    let (s, e) = lines[rng.below(lines.len())];
                    let copy = b[s..e].repeat(200 + rng.below(2000));
                    b.splice(s..s, copy);
                }
            }
            0 if !b.is_empty() => {
                let i = rng.below(b.len());
                b[i] ^= 1 << rng.below(8);
            }
            1 => {
                let i = rng.below(b.len() + 1);
                b.truncate(i);
            }
            2 => {
                let lines = line_spans(&b);
                if !lines.is_empty() {
                    let (s, e) = lines[rng.below(lines.len())];
                    b.drain(s..e);
                }
            }
            3 => {
                let lines = line_spans(&b);
                if !lines.is_empty() {
                    let (s, e) = lines[rng.below(lines.len())];
                    let copy = b[s..e].to_vec();
                    b.splice(s..s, copy);
                }
            }
            4 | 5 => {
                let spans = number_spans(&b);
                if !spans.is_empty() {
                    let (s, e) = spans[rng.below(spans.len())];
                    let with = SPECIALS[rng.below(SPECIALS.len())].as_bytes().to_vec();
                    b.splice(s..e, with);
                }
            }
            _ => {
                let i = rng.below(b.len() + 1);
                let junk: Vec<u8> = (0..1 + rng.below(8)).map(|_| rng.next() as u8).collect();
                b.splice(i..i, junk);
            }
        }
    }
    b
}

/// Everything the command line would compute from a vessel, in-process.
fn exercise_vessel(loaded: &LoadedVessel) {
    let v = &loaded.vessel;
    let _ = stability(v);
    let Ok(g) = restoring_matrix(v) else { return };
    if let Some(d) = &loaded.dynamics {
        let p = OscillationProblem::new(&g, d);
        let (_, point) = decoupling_point(&p);
        let at = p.about_point(&point);
        for dof in OSCILLATING_DOFS {
            let _ = decoupled_mode(&at, dof, 0.5);
        }
        let _ = coupled_modes(&p);
        if let AddedMass::Table(t) = &d.added_mass {
            let _ = retardation(t, 0.05, 10.0);
        }
        if let Ok(x) = loaded.excitation() {
            let _ = hydro::physics::waves::motion_raos(&p, &x);
            exercise_waves(&p, &x);
        }
    }
    if v.tanks.len() >= 3 {
        let centres: Vec<Vector3<f64>> = v.tanks.iter().map(|t| t.centre).collect();
        let h = ballast_matrix(v.rho_g(), &centres);
        let y = heave_roll_pitch_block(&g) * Vector3::new(0.5, 0.05, 0.02);
        let lower = DVector::from_vec(v.tanks.iter().map(|t| -t.volume).collect());
        let upper = DVector::from_vec(v.tanks.iter().map(|t| t.capacity - t.volume).collect());
        let _ = trim_volumes(&h, &y, &lower, &upper);
    }
    if let Some(hull) = &loaded.hull {
        for (z, phi, theta) in [(0.0, 0.0, 0.0), (0.5, 0.6, 0.1), (-1.0, -1.2, 0.3)] {
            let _ = mesh_restoring_forces(
                &hull.mesh,
                v.rho_g(),
                v.weight(),
                &v.centre_of_gravity,
                &Position { z, phi, theta },
            );
        }
    }
}

/// The motions of a vessel with wave excitation: in a long-crested JONSWAP
/// sea at its first heading, with a point (a short-crested sea is the same
/// solve at more headings).
fn exercise_waves(p: &OscillationProblem, x: &hydro::physics::waves::Excitation) {
    use hydro::physics::waves::spectrum::Spectrum;
    use hydro::physics::waves::statistics::{MotionsRequest, motions};
    let Some(&heading) = x.headings.first() else {
        return;
    };
    let _ = motions(&MotionsRequest {
        problem: p,
        excitation: x,
        heading,
        spectrum: Spectrum::Jonswap {
            hs: 3.0,
            tp: 9.0,
            gamma: None,
        },
        g: 9.81,
        duration: 10_800.0,
        points: &[Vector3::new(10.0, 2.0, -5.0)],
        spreading: None,
    });
}

/// Loads a vessel file and, when it loads, runs everything that applies to
/// it; a run's wave excitation that does not read is its error (read on
/// demand, it must name its file too).
fn load_and_exercise(path: &Path) -> Result<(), String> {
    let l = load_vessel(path).map_err(|e| e.to_string())?;
    exercise_vessel(&l);
    match &l.excitation_source {
        Some(_) => l.excitation().map(|_| ()).map_err(|e| e.to_string()),
        None => Ok(()),
    }
}

fn exercise_mesh(m: &Mesh) {
    let _ = m.check();
    for position in [
        Position::default(),
        Position {
            z: 0.5,
            phi: 0.2,
            theta: 0.05,
        },
    ] {
        let _ = hydrostatics(m, &position, Quadrature::Exact);
        let _ = hydrostatics(m, &position, Quadrature::Centroid);
    }
}

#[derive(Default, Debug)]
struct Counts {
    runs: usize,
    ok: usize,
    input_errors: usize,
    panics: usize,
    slow: usize,
    unnamed: Vec<String>,
}

/// Runs `cases()` mutations of `original` through `case`, which returns
/// Err(message) for an input error; checks every message names one of `names`.
fn campaign(
    target: &str,
    salt: u64,
    share: usize,
    original: &[u8],
    names: &[&str],
    case: &dyn Fn(&[u8]) -> Result<(), String>,
) {
    let mut rng = Rng::new(salt);
    let mut c = Counts::default();
    let mut slowest = Duration::ZERO;
    std::panic::set_hook(Box::new(|_| {}));
    for _ in 0..cases().div_ceil(share) {
        let damaged = mutate(&mut rng, original);
        let started = Instant::now();
        let outcome = catch_unwind(AssertUnwindSafe(|| case(&damaged)));
        let took = started.elapsed();
        slowest = slowest.max(took);
        c.runs += 1;
        if took > Duration::from_secs(1) {
            if let Ok(dir) = std::env::var("HYDRO_MUTATION_KEEP_SLOW") {
                let _ = std::fs::write(
                    Path::new(&dir).join(format!("slow-{target}-{}", c.slow)),
                    &damaged,
                );
            }
            c.slow += 1;
        }
        match outcome {
            Err(_) => c.panics += 1,
            Ok(Ok(())) => c.ok += 1,
            Ok(Err(message)) => {
                c.input_errors += 1;
                if !names.iter().any(|n| message.contains(n)) && c.unnamed.len() < 5 {
                    c.unnamed.push(message);
                }
            }
        }
    }
    let _ = std::panic::take_hook();
    println!(
        "mutation {target}: {} runs, {} ok (exit 0/1), {} input errors (exit 2), {} panics, {} over 1 s (slowest {:.1} ms)",
        c.runs,
        c.ok,
        c.input_errors,
        c.panics,
        c.slow,
        slowest.as_secs_f64() * 1e3
    );
    assert_eq!(c.panics, 0, "{target}: panics");
    assert!(
        c.unnamed.is_empty(),
        "{target}: errors that name no file: {:?}",
        c.unnamed
    );
}

fn read(rel: &str) -> Vec<u8> {
    std::fs::read(root().join(rel)).unwrap()
}

#[test]
fn mutated_added_mass_table() {
    // No CSV table is shipped: the tanker's WAMIT table written as one.
    let tanker = load_vessel(&root().join("vessels/tanker.toml")).unwrap();
    let dynamics = tanker.dynamics.clone().unwrap();
    let hydro::physics::motion::periods::AddedMass::Table(t) = &dynamics.added_mass else {
        panic!("the tanker has a table")
    };
    let pairs = [(2, 2), (3, 3), (4, 4), (2, 4), (4, 2)];
    let mut csv = String::from("omega");
    for (i, j) in pairs {
        csv += &format!(",a{}{},b{}{}", i + 1, j + 1, i + 1, j + 1);
    }
    csv.push('\n');
    for (k, w) in t.omega.iter().enumerate() {
        csv += &format!("{w}");
        for (i, j) in pairs {
            csv += &format!(",{},{}", t.added_mass[k][(i, j)], t.damping[k][(i, j)]);
        }
        csv.push('\n');
    }
    let g = restoring_matrix(&tanker.vessel).unwrap();
    let path = root().join("tanker-table.csv");
    campaign(
        "tanker-table.csv",
        7,
        1,
        csv.as_bytes(),
        &["tanker-table.csv"],
        &|bytes| match hydro::input::hydrodynamic::added_mass_table::parse_csv(
            &path,
            &String::from_utf8_lossy(bytes),
        ) {
            Ok(table) => {
                let mut d = dynamics.clone();
                d.added_mass = hydro::physics::motion::periods::AddedMass::Table(table);
                let p = OscillationProblem::new(&g, &d);
                for dof in OSCILLATING_DOFS {
                    let _ = decoupled_mode(&p, dof, 0.5);
                }
                let _ = coupled_modes(&p);
                Ok(())
            }
            Err(e) => Err(e.to_string()),
        },
    );
}

#[test]
fn mutated_vessel_json() {
    // No JSON vessel is shipped: the box barge's TOML written as JSON.
    let text = std::fs::read_to_string(root().join("vessels/box-barge.toml")).unwrap();
    let value: toml::Value = toml::from_str(&text).unwrap();
    let json = serde_json::to_string_pretty(&value).unwrap();
    let path = root().join("vessels/box-barge.json");
    campaign(
        "box-barge.json",
        6,
        1,
        json.as_bytes(),
        &["box-barge.json"],
        &|bytes| match load_vessel_text(&path, &String::from_utf8_lossy(bytes)) {
            Ok(l) => {
                exercise_vessel(&l);
                Ok(())
            }
            Err(e) => Err(e.to_string()),
        },
    );
}

#[test]
fn mutated_vessel_files() {
    for (k, name) in [
        "box-barge.toml",
        "ship.toml",
        "semisub-ballast.toml",
        "rov.toml",
        "asymmetric.toml",
        "moored-barge.toml",
        "barge-mesh.toml",
    ]
    .iter()
    .enumerate()
    {
        let path = root().join("vessels").join(name);
        campaign(
            name,
            1 + k as u64,
            5,
            &read(&format!("vessels/{name}")),
            &[name],
            &|bytes| {
                let text = String::from_utf8_lossy(bytes);
                match load_vessel_text(&path, &text) {
                    Ok(l) => {
                        exercise_vessel(&l);
                        Ok(())
                    }
                    Err(e) => Err(e.to_string()),
                }
            },
        );
    }
}

/// The supply vessel's ShipX/VERES run: each case rewrites the `.re7` (or the
/// `.hyd`, or the `.re8`) and loads the vessel, its RAOs solved.
#[test]
fn mutated_veres_run() {
    for (k, name) in ["input.re7", "input.hyd", "input.re8"].iter().enumerate() {
        let dir = tempfile::tempdir().unwrap();
        for f in ["input.re7", "input.hyd", "input.re8"] {
            std::fs::copy(
                root().join("vessels/mss/supply").join(f),
                dir.path().join(f),
            )
            .unwrap();
        }
        let vessel_text = std::fs::read_to_string(root().join("vessels/supply.toml"))
            .unwrap()
            .replace("mss/supply/input.re7", "input.re7");
        let vessel_path = dir.path().join("supply.toml");
        std::fs::write(&vessel_path, vessel_text).unwrap();
        let target = dir.path().join(name);
        let original = std::fs::read(&target).unwrap();
        campaign(
            name,
            60 + k as u64,
            4,
            &original,
            &[name, "supply.toml"],
            &|bytes| {
                std::fs::write(&target, bytes).unwrap();
                load_and_exercise(&vessel_path)?;
                // The `.re8` is read on demand: its errors come from here.
                let l = load_vessel(&vessel_path).map_err(|e| e.to_string())?;
                l.excitation().map(|_| ()).map_err(|e| e.to_string())
            },
        );
    }
}

/// WEC-Sim's sphere from NEMOH: each case rewrites one file of the result
/// folder and loads the vessel.
#[test]
fn mutated_nemoh_run() {
    let source = root().join("vessels/wecsim/sphere-nemoh");
    for (k, name) in [
        "Nemoh.cal",
        "Results/RadiationCoefficients.tec",
        "Results/ExcitationForce.tec",
        "Mechanics/Kh.dat",
        "Mechanics/Inertia.dat",
        "Mesh/Hydrostatics.dat",
    ]
    .iter()
    .enumerate()
    {
        let dir = tempfile::tempdir().unwrap();
        let run = dir.path().join("run");
        for sub in ["", "Mechanics", "Mesh", "Results"] {
            std::fs::create_dir_all(run.join(sub)).unwrap();
            for e in std::fs::read_dir(source.join(sub)).unwrap() {
                let e = e.unwrap();
                if e.file_type().unwrap().is_file() {
                    std::fs::copy(e.path(), run.join(sub).join(e.file_name())).unwrap();
                }
            }
        }
        let vessel_path = dir.path().join("sphere.toml");
        std::fs::write(
            &vessel_path,
            "name = \"sphere\"\nkind = \"surface\"\n[hydrodynamics]\nnemoh = \"run\"\n",
        )
        .unwrap();
        let target = run.join(name);
        let original = std::fs::read(&target).unwrap();
        let file_name = Path::new(name)
            .file_name()
            .unwrap()
            .to_str()
            .unwrap()
            .to_string();
        campaign(
            name,
            80 + k as u64,
            8,
            &original,
            &[&file_name, "sphere.toml", "run"],
            &|bytes| {
                std::fs::write(&target, bytes).unwrap();
                load_and_exercise(&vessel_path)
            },
        );
    }
}

/// WEC-Sim's sphere from Capytaine's NetCDF-3 dataset: each case rewrites the
/// dataset's bytes and loads the vessel.
#[test]
fn mutated_capytaine_dataset() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir_all(dir.path().join("run")).unwrap();
    let target = dir.path().join("run/sphere_hydrodynamics.nc");
    std::fs::copy(
        root().join("vessels/wecsim/sphere-capytaine/sphere_hydrodynamics.nc"),
        &target,
    )
    .unwrap();
    let vessel_path = dir.path().join("sphere.toml");
    let vessel = std::fs::read_to_string(root().join("vessels/sphere-capytaine.toml"))
        .unwrap()
        .replace("wecsim/sphere-capytaine/", "run/");
    std::fs::write(&vessel_path, vessel).unwrap();
    let original = std::fs::read(&target).unwrap();
    campaign(
        "sphere_hydrodynamics.nc",
        90,
        2,
        &original,
        &["sphere_hydrodynamics.nc"],
        &|bytes| {
            std::fs::write(&target, bytes).unwrap();
            load_and_exercise(&vessel_path)
        },
    );
}

/// WEC-Sim's two-body RM3 run, body 1: each case rewrites the `.1`, `.hst`
/// or `.3`.
#[test]
fn mutated_multi_body_run() {
    for (k, ext) in ["1", "hst", "3"].iter().enumerate() {
        let dir = tempfile::tempdir().unwrap();
        for e in ["1", "hst", "3"] {
            std::fs::copy(
                root().join(format!("vessels/wecsim/rm3/rm3.{e}")),
                dir.path().join(format!("rm3.{e}")),
            )
            .unwrap();
        }
        let vessel_path = dir.path().join("rm3.toml");
        let vessel = std::fs::read_to_string(root().join("vessels/rm3-body1.toml"))
            .unwrap()
            .replace("wecsim/rm3/rm3", "rm3");
        std::fs::write(&vessel_path, vessel).unwrap();
        let target = dir.path().join(format!("rm3.{ext}"));
        let original = std::fs::read(&target).unwrap();
        let name = format!("rm3.{ext}");
        campaign(
            &name,
            100 + k as u64,
            8,
            &original,
            &[&name, "rm3.toml"],
            &|bytes| {
                std::fs::write(&target, bytes).unwrap();
                load_and_exercise(&vessel_path)
            },
        );
    }
}

/// The loading conditions of `hydro stability`: each damaged file is loaded and,
/// when it loads, assessed end to end (GZ at 0–80° by 10°, refined angles,
/// the IS Code criteria, and its damage cases).
#[test]
fn mutated_loading_conditions() {
    use hydro::input::vessel_file::loading_condition::load_condition_text;
    use hydro::physics::loading::large_angle::{StabilityRequest, analyse};
    let heels: Vec<f64> = (0..=8).map(|k| (10.0 * k as f64).to_radians()).collect();
    for (k, name) in [
        "coaster-stability.toml",
        "wigley-stability.toml",
        "box-barge-stability.toml",
        "barge-damage.toml",
    ]
    .iter()
    .enumerate()
    {
        let path = root().join("vessels").join(name);
        campaign(
            name,
            40 + k as u64,
            9,
            &read(&format!("vessels/{name}")),
            &[name, ".gdf"],
            &|bytes| {
                let text = String::from_utf8_lossy(bytes);
                let c = load_condition_text(&path, &text).map_err(|e| e.to_string())?;
                let openings = c.opening_points();
                let request = StabilityRequest {
                    mesh: &c.hull.mesh,
                    rho: c.hull.rho,
                    g: c.hull.g,
                    datum: c.hull.datum,
                    items: &c.items,
                    liquids: &c.liquids,
                    free_surface: c.free_surface,
                    openings: &openings,
                    wind: c.wind.as_ref(),
                    heels: &heels,
                    criteria: &hydro::physics::loading::large_angle::is_code_2008(),
                };
                analyse(&request).map_err(|e| format!("{}: {e}", path.display()))?;
                // And its damage cases, where it has them.
                let totals = hydro::physics::loading::large_angle::condition_totals(&c.items);
                let damage = hydro::physics::loading::damage::DamageRequest {
                    mesh: &c.hull.mesh,
                    rho: c.hull.rho,
                    datum: c.hull.datum,
                    mass: totals.mass,
                    cg: totals.centre_of_gravity,
                    free_surface_moment: totals.free_surface_moment,
                    liquids: &c.liquids,
                    openings: &openings,
                    ship: c.ship,
                    lost: &[],
                };
                let flooded: Vec<_> = c.damages.iter().map(|d| d.flooded.clone()).collect();
                hydro::physics::loading::damage::assess_all(&damage, &flooded)
                    .map(|_| ())
                    .map_err(|e| format!("{}: {e}", path.display()))
            },
        );
    }
}

/// The strength barge's vessel file and its items table, damaged: each that
/// loads is floated and its shear force and bending moment computed.
#[test]
fn mutated_strength_conditions() {
    use hydro::input::vessel_file::loading_tables::parse_items;
    use hydro::input::vessel_file::strength::load_strength_text;
    use hydro::physics::loading::strength::{StrengthRequest, strength};
    let path = root().join("vessels/barge-strength.toml");
    campaign(
        "barge-strength.toml",
        47,
        9,
        &read("vessels/barge-strength.toml"),
        &["barge-strength.toml", ".gdf"],
        &|bytes| {
            let text = String::from_utf8_lossy(bytes);
            let s = load_strength_text(&path, &text).map_err(|e| e.to_string())?;
            let c = &s.condition;
            strength(&StrengthRequest {
                mesh: &c.hull.mesh,
                rho: c.hull.rho,
                g: c.hull.g,
                datum: c.hull.datum,
                loads: &s.loads,
                stations: &s.stations,
                limits: &s.limits,
            })
            .map(|_| ())
            .map_err(|e| format!("{}: {e}", path.display()))
        },
    );
    let table = root().join("vessels/loading/barge-items.csv");
    campaign(
        "barge-items.csv",
        48,
        9,
        &read("vessels/loading/barge-items.csv"),
        &["barge-items.csv"],
        &|bytes| {
            let text = String::from_utf8_lossy(bytes);
            parse_items(&table, &text)
                .map(|_| ())
                .map_err(|e| e.to_string())
        },
    );
}

/// The shipped criteria file, damaged: each that reads is judged on the
/// coaster's curve.
#[test]
fn mutated_criteria_files() {
    use hydro::input::criteria_file::parse_criteria;
    use hydro::physics::loading::large_angle::criteria::{Assessment, ShipData};
    use hydro::physics::loading::large_angle::{GzCurve, apply};
    let angles: Vec<f64> = (0..=80).map(|d| (d as f64).to_radians()).collect();
    let levers: Vec<f64> = angles.iter().map(|a| 0.6 * (2.0 * a).sin()).collect();
    let mut a = Assessment::of_curve(&GzCurve::new(angles, levers).unwrap(), 1.2, None, None);
    a.ship = Some(ShipData {
        mass: 4.6e6,
        g: 9.81,
        kg: 5.9,
        draught: 4.2,
        waterline_length: 90.0,
    });
    let path = root().join("vessels/criteria/coaster-crane.toml");
    campaign(
        "coaster-crane.toml",
        49,
        9,
        &read("vessels/criteria/coaster-crane.toml"),
        &["coaster-crane.toml"],
        &|bytes| {
            let text = String::from_utf8_lossy(bytes);
            let set = parse_criteria(&path, &text).map_err(|e| e.to_string())?;
            for r in apply(&set.intact, &a) {
                if r.attained.is_some_and(|v| !v.is_finite()) {
                    panic!("{}: not finite", r.id);
                }
            }
            Ok(())
        },
    );
}

/// A vessel file of several loading conditions (Capytaine's barge at three
/// draughts): each damaged file is loaded and, when it loads, its problem
/// interpolated halfway between each pair of conditions and solved.
#[test]
fn mutated_hydrodynamic_conditions() {
    use hydro::physics::motion::conditions::{LoadingCondition, problem_at_draft};
    use hydro::physics::motion::periods::{OscillationProblem, coupled_modes};
    let dir = tempfile::tempdir().unwrap();
    copy_dir(
        &root().join("vessels/capytaine-barge"),
        &dir.path().join("capytaine-barge"),
    );
    let path = dir.path().join("barge-drafts.toml");
    campaign(
        "barge-drafts.toml",
        60,
        4,
        &read("vessels/barge-drafts.toml"),
        &["barge-drafts.toml", "barge-T"],
        &|bytes| {
            let text = String::from_utf8_lossy(bytes);
            let l = load_vessel_text(&path, &text).map_err(|e| e.to_string())?;
            exercise_vessel(&l);
            let set: Vec<LoadingCondition> = l
                .conditions
                .iter()
                .map(|c| {
                    let g = restoring_matrix(&c.vessel)
                        .map_err(|e| format!("{}: {e}", path.display()))?;
                    Ok(LoadingCondition {
                        draft: c.draft,
                        problem: OscillationProblem::new(&g, &c.dynamics),
                    })
                })
                .collect::<Result<_, String>>()?;
            for pair in set.windows(2) {
                let p = problem_at_draft(&set, 0.5 * (pair[0].draft + pair[1].draft))
                    .map_err(|e| format!("{}: {e}", path.display()))?;
                let _ = coupled_modes(&p);
            }
            Ok(())
        },
    );
}

/// `hydro export`'s WAMIT files of the tanker (a `.frc` of alternative 2 and
/// the `.out` run log it writes) and the vessel file written beside them:
/// each case damages one.
#[test]
fn mutated_exported_run() {
    let dir = tempfile::tempdir().unwrap();
    let prefix = dir.path().join("tanker");
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_hydro"))
        .args(["export", "vessels/tanker.toml", "--to", "wamit", "--out"])
        .arg(&prefix)
        .current_dir(root())
        .output()
        .unwrap();
    assert!(status.status.success());
    let vessel_path = dir.path().join("tanker.toml");
    for (k, ext) in ["frc", "toml", "out", "3"].iter().enumerate() {
        let target = dir.path().join(format!("tanker.{ext}"));
        let original = std::fs::read(&target).unwrap();
        let name = format!("tanker.{ext}");
        campaign(
            &format!("exported {name}"),
            70 + k as u64,
            8,
            &original,
            // The companion's count of the .3's rows is checked when the
            // .3 is read: the message names the .3.
            &[&name, "tanker.toml", "tanker.3"],
            &|bytes| {
                std::fs::write(&target, bytes).unwrap();
                load_and_exercise(&vessel_path)
            },
        );
        std::fs::write(&target, &original).unwrap();
    }
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        std::fs::copy(e.path(), to.join(e.file_name())).unwrap();
    }
}

/// The tanker's and semi-submersible's WAMIT runs, copied into a temporary
/// folder; each case rewrites one file and loads the vessel.
fn wamit_campaign(ext: &str, salt: u64) {
    for (vessel, stem) in [("tanker", "tanker"), ("semisub", "semisub")] {
        let dir = tempfile::tempdir().unwrap();
        for e in ["1", "hst", "frc", "out", "3"] {
            std::fs::copy(
                root().join(format!("vessels/mss/{stem}/{stem}.{e}")),
                dir.path().join(format!("{stem}.{e}")),
            )
            .unwrap();
        }
        let vessel_text = std::fs::read_to_string(root().join(format!("vessels/{vessel}.toml")))
            .unwrap()
            .replace(&format!("mss/{stem}/{stem}"), stem);
        let vessel_path = dir.path().join(format!("{vessel}.toml"));
        std::fs::write(&vessel_path, vessel_text).unwrap();
        let target = dir.path().join(format!("{stem}.{ext}"));
        let original = std::fs::read(&target).unwrap();
        let file_name = format!("{stem}.{ext}");
        let vessel_name = format!("{vessel}.toml");
        campaign(
            &file_name,
            salt,
            2,
            &original,
            &[&file_name, &vessel_name],
            &|bytes| {
                std::fs::write(&target, bytes).unwrap();
                load_and_exercise(&vessel_path)
            },
        );
    }
}

#[test]
fn mutated_wamit_added_mass() {
    wamit_campaign("1", 11);
}

#[test]
fn mutated_wamit_hst() {
    wamit_campaign("hst", 12);
}

#[test]
fn mutated_wamit_frc() {
    wamit_campaign("frc", 13);
}

#[test]
fn mutated_wamit_out() {
    wamit_campaign("out", 14);
}

#[test]
fn mutated_wamit_excitation() {
    wamit_campaign("3", 15);
}

#[test]
fn mutated_gdf_meshes() {
    for (k, rel) in [
        "vessels/mss/semisub/semisub_low.gdf",
        "vessels/mss/tanker/tanker.gdf",
    ]
    .iter()
    .enumerate()
    {
        let path = root().join(rel);
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        campaign(
            &name,
            20 + k as u64,
            2,
            &read(rel),
            &[&name],
            &|bytes| match parse_gdf(&path, &String::from_utf8_lossy(bytes)) {
                Ok(m) => {
                    exercise_mesh(&m);
                    Ok(())
                }
                Err(e) => Err(e.to_string()),
            },
        );
    }
}

#[test]
fn mutated_nemoh_meshes() {
    // NEMOH's mesh of WEC-Sim's sphere (half given, mirrored): read, then
    // its wetted panels, lid and run estimate as `hydro bem` takes them.
    let rel = "tests/data/wecsim-sphere/sphere.dat";
    let path = root().join(rel);
    campaign(
        "sphere.dat",
        23,
        4,
        &read(rel),
        &["sphere.dat"],
        &|bytes| match parse_nemoh_dat(&path, bytes) {
            Ok(m) => {
                exercise_mesh(&m);
                if let Ok(wetted) = hydro::physics::bem::wetted::wetted_panels(&m) {
                    let body = hydro::physics::bem::plan::run_body(&wetted.panels, true, None)
                        .expect("the largest symmetry is always found");
                    let t = hydro::physics::bem::plan::run_seconds(&body, 1, None, 2);
                    assert!(t.is_finite() && t >= 0.0);
                }
                Ok(())
            }
            Err(e) => Err(e.to_string()),
        },
    );
}

#[test]
fn mutated_meshes_read_in_two_halves() {
    // Large enough for two halves (a GDF of 2.3 MB, a binary STL of 206 000
    // triangles, 10 MB): the split, the second half's guessed start, the join
    // and the weld check all meet the damage. Fewer cases: each is large.
    let mesh = common::wigley(100.0, 10.0, 6.25, 3.0, 120, 60);
    let gdf = common::gdf_text(&mesh);
    assert!(gdf.len() > 2 << 20);
    let path = PathBuf::from("two-halves.gdf");
    campaign(
        "two-halves.gdf",
        40,
        5,
        gdf.as_bytes(),
        &["two-halves.gdf"],
        &|bytes| match parse_gdf(&path, &String::from_utf8_lossy(bytes)) {
            Ok(m) => {
                exercise_mesh(&m);
                Ok(())
            }
            Err(e) => Err(e.to_string()),
        },
    );
    let big = common::wigley(100.0, 10.0, 6.25, 3.0, 400, 128);
    let stl = common::stl_bytes(&big);
    assert!(stl.len() > 8 << 20); // 160 000 triangles: two halves
    let path = PathBuf::from("two-halves.stl");
    campaign(
        "two-halves.stl",
        41,
        10,
        &stl,
        &["two-halves.stl"],
        &|bytes| match parse_stl(&path, bytes) {
            Ok(m) => {
                exercise_mesh(&m);
                Ok(())
            }
            Err(e) => Err(e.to_string()),
        },
    );
}

/// The semi-submersible's mesh as STL, ASCII and binary (no STL is shipped).
fn stl_of(gdf: &str, binary: bool) -> Vec<u8> {
    let m = parse_gdf(Path::new("x.gdf"), gdf).unwrap();
    let mut tris = Vec::new();
    for f in m.faces() {
        for k in 1..f.len() - 1 {
            // Back to the z-up convention of the file (x, −y, −z).
            let p = |i: u32| {
                let v = m.vertices[i as usize];
                [v.x as f32, -v.y as f32, -v.z as f32]
            };
            tris.push([p(f[0]), p(f[k]), p(f[k + 1])]);
        }
    }
    if binary {
        let wide: Vec<[[f64; 3]; 3]> = tris.iter().map(|t| t.map(|v| v.map(f64::from))).collect();
        common::binary_stl(&wide)
    } else {
        let mut s = String::from("solid semisub\n");
        for t in &tris {
            s += "facet normal 0 0 0\nouter loop\n";
            for v in t {
                s += &format!("vertex {} {} {}\n", v[0], v[1], v[2]);
            }
            s += "endloop\nendfacet\n";
        }
        s += "endsolid semisub\n";
        s.into_bytes()
    }
}

#[test]
fn mutated_stl_meshes() {
    let gdf = std::fs::read_to_string(root().join("vessels/mss/semisub/semisub_low.gdf")).unwrap();
    for (k, binary) in [false, true].into_iter().enumerate() {
        let path = PathBuf::from(if binary {
            "semisub-binary.stl"
        } else {
            "semisub-ascii.stl"
        });
        let name = path.to_string_lossy().into_owned();
        campaign(
            &name,
            30 + k as u64,
            2,
            &stl_of(&gdf, binary),
            &[&name],
            &|bytes| match parse_stl(&path, bytes) {
                Ok(m) => {
                    exercise_mesh(&m);
                    Ok(())
                }
                Err(e) => Err(e.to_string()),
            },
        );
    }
}

#[test]
fn mutated_scenarios() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("rocket-transfer.toml");
    campaign(
        "rocket-transfer.toml",
        40,
        1,
        &read("vessels/scenarios/rocket-transfer.toml"),
        &["rocket-transfer.toml"],
        &|bytes| {
            std::fs::write(&path, bytes).unwrap();
            load_scenario(&path).map(|_| ()).map_err(|e| e.to_string())
        },
    );
}

/// Issue 33: the readers and computations of waves and loading. The
/// synthetic scatter diagram, damaged: each that reads is an operability
/// study of the tanker with a roll and a heave limit.
#[test]
fn mutated_scatter_diagrams() {
    use hydro::input::scatter::{PeriodKind, parse_scatter};
    use hydro::physics::waves::operability::{
        Family, Limit, OperabilityRequest, Quantity, SeaStateCell, Statistic, operability,
    };
    use hydro::physics::waves::spectrum::Period;
    let loaded = load_vessel(&root().join("vessels/tanker.toml")).unwrap();
    let g = restoring_matrix(&loaded.vessel).unwrap();
    let problem = OscillationProblem::new(&g, loaded.dynamics.as_ref().unwrap());
    let excitation = loaded.excitation().unwrap();
    let limits = [
        Limit {
            name: "roll".into(),
            quantity: Quantity::Dof(3),
            statistic: Statistic::Significant,
            value: 0.1,
        },
        Limit {
            name: "heave".into(),
            quantity: Quantity::Dof(2),
            statistic: Statistic::MostProbableMaximum,
            value: 1.0,
        },
    ];
    let path = root().join("vessels/scatter-synthetic.csv");
    campaign(
        "scatter-synthetic.csv",
        120,
        4,
        &read("vessels/scatter-synthetic.csv"),
        &["scatter-synthetic.csv"],
        &|bytes| {
            let text = String::from_utf8_lossy(bytes);
            let s = parse_scatter(&path, &text).map_err(|e| e.to_string())?;
            let seas: Vec<SeaStateCell> = s
                .cells()
                .into_iter()
                .filter_map(|(hs, t, p)| {
                    let period = match s.kind {
                        PeriodKind::Peak => Period::Modal(t),
                        PeriodKind::ZeroCrossing => Period::ZeroCrossing(t),
                    };
                    let family = match s.kind {
                        PeriodKind::Peak => Family::Jonswap { gamma: None },
                        PeriodKind::ZeroCrossing => Family::ModifiedPm,
                    };
                    family
                        .spectrum(hs, period)
                        .ok()
                        .map(|spectrum| SeaStateCell {
                            spectrum,
                            probability: p,
                        })
                })
                .collect();
            let headings = [std::f64::consts::PI, 0.5 * std::f64::consts::PI];
            operability(&OperabilityRequest {
                problem: &problem,
                excitation: &excitation,
                headings: Some(&headings),
                points: &[],
                limits: &limits,
                seas: &seas,
                g: 9.81,
                duration: 10_800.0,
            })
            .map(|_| ())
            .map_err(|e| format!("{}: {e}", path.display()))
        },
    );
}

/// The loading barge's fillings table, damaged: each that reads is merged
/// into the condition and the condition loaded (its tanks cut to the hull).
#[test]
fn mutated_filling_tables() {
    use hydro::input::vessel_file::loading_condition::load_condition;
    let dir = tempfile::tempdir().unwrap();
    for f in [
        "barge-loading.toml",
        "meshes/box-barge.gdf",
        "loading/barge-items.csv",
        "loading/barge-fillings.csv",
    ] {
        let to = dir.path().join(f);
        std::fs::create_dir_all(to.parent().unwrap()).unwrap();
        std::fs::copy(root().join("vessels").join(f), to).unwrap();
    }
    let target = dir.path().join("loading/barge-fillings.csv");
    let vessel = dir.path().join("barge-loading.toml");
    let original = std::fs::read(&target).unwrap();
    campaign(
        "barge-fillings.csv",
        121,
        4,
        &original,
        &["barge-fillings.csv", "barge-loading.toml"],
        &|bytes| {
            std::fs::write(&target, bytes).unwrap();
            load_condition(&vessel)
                .map(|_| ())
                .map_err(|e| e.to_string())
        },
    );
}

/// The forepeak tank's mesh of tank-shapes.toml, damaged: each that reads
/// is tabulated at a heel; and the same mesh as a compartment of the
/// damage barge, cut to its hull and flooded.
#[test]
fn mutated_tank_and_compartment_meshes() {
    use hydro::input::vessel_file::loading_condition::load_condition;
    use hydro::physics::loading::tanks::{TanksRequest, tank_tables};
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::create_dir_all(d.join("meshes")).unwrap();
    for f in [
        "tank-shapes.toml",
        "meshes/tank-forepeak.gdf",
        "meshes/box-barge.gdf",
    ] {
        std::fs::copy(root().join("vessels").join(f), d.join(f)).unwrap();
    }
    let target = d.join("meshes/tank-forepeak.gdf");
    let original = std::fs::read(&target).unwrap();
    let tanks = d.join("tank-shapes.toml");
    campaign(
        "tank-forepeak.gdf",
        122,
        8,
        &original,
        &["tank-forepeak.gdf", "tank-shapes.toml"],
        &|bytes| {
            std::fs::write(&target, bytes).unwrap();
            let l = load_vessel(&tanks).map_err(|e| e.to_string())?;
            let shaped: Vec<_> = l
                .vessel
                .tanks
                .iter()
                .filter_map(|t| t.geometry.as_ref().map(|g| (g, t.centre)))
                .collect();
            tank_tables(&TanksRequest {
                tanks: &shaped,
                heel: 0.3,
                trim: 0.02,
                step: None,
            })
            .map(|_| ())
            .map_err(|e| format!("{}: {e}", tanks.display()))
        },
    );
    // The damage barge with a mesh compartment (a 10 × 4 × 2 m box at its
    // side, half outside, as a GDF), the compartment's file damaged.
    let box_mesh = Mesh::cuboid(Vector3::new(-5.0, 6.0, -1.0), Vector3::new(5.0, 10.0, 1.0));
    let compartment = d.join("meshes/side.gdf");
    let text = std::fs::read_to_string(root().join("vessels/barge-damage.toml"))
        .unwrap()
        .replace(
            "[[damage]]\nname = \"fore peak\"",
            "[[compartment]]\nname = \"side\"\nshape = \"mesh\"\nmesh = \"meshes/side.gdf\"\nuse = \"void\"\n\n[[damage]]\nname = \"side\"\ncompartments = [\"side\"]\n\n[[damage]]\nname = \"fore peak\"",
        );
    let vessel = d.join("barge-damage.toml");
    std::fs::write(&vessel, text).unwrap();
    let original = common::gdf_text(&box_mesh).into_bytes();
    campaign(
        "side.gdf",
        123,
        8,
        &original,
        &["side.gdf", "barge-damage.toml"],
        &|bytes| {
            std::fs::write(&compartment, bytes).unwrap();
            let c = load_condition(&vessel).map_err(|e| e.to_string())?;
            let damage = hydro::physics::loading::damage::DamageRequest {
                mesh: &c.hull.mesh,
                rho: c.hull.rho,
                datum: c.hull.datum,
                mass: c.items.iter().map(|i| i.mass).sum(),
                cg: Vector3::new(0.0, 0.0, 0.0),
                free_surface_moment: 0.0,
                liquids: &[],
                openings: &[],
                ship: hydro::physics::loading::damage::ShipType::Cargo,
                lost: &[],
            };
            let flooded: Vec<_> = c
                .damages
                .iter()
                .take(1)
                .map(|d| d.flooded.clone())
                .collect();
            hydro::physics::loading::damage::assess_all(&damage, &flooded)
                .map(|_| ())
                .map_err(|e| format!("{}: {e}", vessel.display()))
        },
    );
}
