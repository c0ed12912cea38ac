//! Meshes built from closed-form shapes, for tests and benchmarks (BODY axes,
//! z down, outward normals).
#![allow(dead_code)]

use hydro::physics::Vector3;
use hydro::physics::mesh::Mesh;

/// Vertices and faces before welding.
struct Parts {
    vertices: Vec<Vector3<f64>>,
    faces: Vec<Vec<usize>>,
}

/// A structured surface: a grid of points (u, v) ↦ p with quads between them,
/// oriented so that (∂p/∂u × ∂p/∂v) points outwards when `flip` is false.
fn grid(mesh: &mut Parts, nu: usize, nv: usize, flip: bool, p: impl Fn(f64, f64) -> Vector3<f64>) {
    let base = mesh.vertices.len();
    for i in 0..=nu {
        for j in 0..=nv {
            mesh.vertices
                .push(p(i as f64 / nu as f64, j as f64 / nv as f64));
        }
    }
    let id = |i: usize, j: usize| base + i * (nv + 1) + j;
    for i in 0..nu {
        for j in 0..nv {
            let mut f = vec![id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)];
            if flip {
                f.reverse();
            }
            mesh.faces.push(f);
        }
    }
}

/// Welds coincident vertices so the surface is closed for the edge checks.
fn weld(mesh: Parts) -> Mesh {
    let mut map = std::collections::HashMap::new();
    let mut vertices = Vec::new();
    let mut index = Vec::with_capacity(mesh.vertices.len());
    for v in &mesh.vertices {
        let key = (
            (v.x * 1e9).round() as i64,
            (v.y * 1e9).round() as i64,
            (v.z * 1e9).round() as i64,
        );
        let i = *map.entry(key).or_insert_with(|| {
            vertices.push(*v);
            vertices.len() - 1
        });
        index.push(i);
    }
    let faces = mesh
        .faces
        .iter()
        .filter_map(|f| {
            let mut g: Vec<usize> = Vec::new();
            for &k in f {
                let i = index[k];
                if g.last() != Some(&i) {
                    g.push(i);
                }
            }
            while g.len() > 1 && g.first() == g.last() {
                g.pop();
            }
            (g.len() >= 3).then_some(g)
        })
        .collect();
    Mesh::new(vertices, faces)
}

/// A closed box x ∈ [−L/2, L/2], y ∈ [−B/2, B/2], z ∈ [top, bottom] (z down).
pub fn closed_box(l: f64, b: f64, top: f64, bottom: f64, n: usize) -> Mesh {
    let mut m = Parts {
        vertices: vec![],
        faces: vec![],
    };
    let (x0, y0) = (-l / 2.0, -b / 2.0);
    let h = bottom - top;
    // Each side: outward normal by u × v.
    grid(&mut m, n, n, false, |u, v| {
        Vector3::new(x0 + l * u, y0 + b * v, bottom)
    }); // bottom, +z
    grid(&mut m, n, n, true, |u, v| {
        Vector3::new(x0 + l * u, y0 + b * v, top)
    }); // deck, −z
    grid(&mut m, n, n, false, |u, v| {
        Vector3::new(x0 + l * u, y0, top + h * v)
    }); // port side, −y
    grid(&mut m, n, n, true, |u, v| {
        Vector3::new(x0 + l * u, -y0, top + h * v)
    }); // starboard, +y
    grid(&mut m, n, n, true, |u, v| {
        Vector3::new(x0, y0 + b * u, top + h * v)
    }); // stern, −x
    grid(&mut m, n, n, false, |u, v| {
        Vector3::new(-x0, y0 + b * u, top + h * v)
    }); // bow, +x
    weld(m)
}

/// A closed vertical cylinder: a regular N-gon of circumradius R, z ∈ [top, bottom].
pub fn vertical_cylinder(r: f64, sides: usize, top: f64, bottom: f64, layers: usize) -> Mesh {
    let mut m = Parts {
        vertices: vec![],
        faces: vec![],
    };
    let angle = |u: f64| 2.0 * std::f64::consts::PI * u;
    let corner = |k: usize| {
        let a = angle(k as f64 / sides as f64);
        (r * a.cos(), r * a.sin())
    };
    for k in 0..sides {
        let (p, q) = (corner(k), corner(k + 1));
        grid(&mut m, 1, layers, false, |u, v| {
            Vector3::new(
                p.0 + (q.0 - p.0) * u,
                p.1 + (q.1 - p.1) * u,
                top + (bottom - top) * v,
            )
        });
    }
    let base = m.vertices.len();
    for k in 0..sides {
        let (x, y) = corner(k);
        m.vertices.push(Vector3::new(x, y, bottom));
        m.vertices.push(Vector3::new(x, y, top));
    }
    // Bottom cap faces +z (down), deck −z: counter-clockwise seen from below for +z.
    m.faces.push((0..sides).map(|k| base + 2 * k).collect());
    m.faces
        .push((0..sides).rev().map(|k| base + 2 * k + 1).collect());
    weld(m)
}

/// A closed horizontal cylinder along x, length L, a regular N-gon section of
/// circumradius R centred on the waterline, with vertices at y = ±R on it.
pub fn horizontal_cylinder(r: f64, l: f64, sides: usize, segments: usize) -> Mesh {
    let mut m = Parts {
        vertices: vec![],
        faces: vec![],
    };
    let corner = |k: usize| {
        let a = 2.0 * std::f64::consts::PI * k as f64 / sides as f64;
        (r * a.cos(), r * a.sin()) // (y, z)
    };
    for k in 0..sides {
        let (p, q) = (corner(k), corner(k + 1));
        grid(&mut m, segments, 1, true, |u, v| {
            Vector3::new(
                -l / 2.0 + l * u,
                p.0 + (q.0 - p.0) * v,
                p.1 + (q.1 - p.1) * v,
            )
        });
    }
    let base = m.vertices.len();
    for k in 0..sides {
        let (y, z) = corner(k);
        m.vertices.push(Vector3::new(l / 2.0, y, z));
        m.vertices.push(Vector3::new(-l / 2.0, y, z));
    }
    m.faces.push((0..sides).map(|k| base + 2 * k).collect());
    m.faces
        .push((0..sides).rev().map(|k| base + 2 * k + 1).collect());
    weld(m)
}

/// A closed Wigley hull y = ±B/2 (1 − (2x/L)²)(1 − (z/T)²) for z ∈ [0, T], with
/// vertical topsides of the waterline shape up to z = −freeboard and a flat deck.
pub fn wigley(l: f64, b: f64, t: f64, freeboard: f64, nx: usize, nz: usize) -> Mesh {
    let mut m = Parts {
        vertices: vec![],
        faces: vec![],
    };
    let half = |x: f64, z: f64| {
        let zz = z.max(0.0);
        b / 2.0 * (1.0 - (2.0 * x / l).powi(2)) * (1.0 - (zz / t).powi(2))
    };
    let x_at = |u: f64| -l / 2.0 + l * u;
    let z_at = |v: f64| -freeboard + (t + freeboard) * v;
    // Starboard (+y) and port (−y) sides.
    grid(&mut m, nx, nz, true, |u, v| {
        let (x, z) = (x_at(u), z_at(v));
        Vector3::new(x, half(x, z), z)
    });
    grid(&mut m, nx, nz, false, |u, v| {
        let (x, z) = (x_at(u), z_at(v));
        Vector3::new(x, -half(x, z), z)
    });
    // Deck at z = −freeboard between the two sides.
    grid(&mut m, nx, 2, true, |u, v| {
        let x = x_at(u);
        Vector3::new(
            x,
            -half(x, -freeboard) + 2.0 * half(x, -freeboard) * v,
            -freeboard,
        )
    });
    weld(m)
}

/// A face's points in the z-up file axes of GDF and STL (x, −y, −z).
pub fn file_points(m: &Mesh, f: &[u32]) -> Vec<[f64; 3]> {
    f.iter()
        .map(|&i| {
            let v = m.vertices[i as usize];
            [v.x, -v.y, -v.z]
        })
        .collect()
}

/// A mesh as GDF text: 4 vertices a panel (a triangle's last repeated), a
/// vertex a line with 9 decimals.
pub fn gdf_text(m: &Mesh) -> String {
    let mut s = format!("Wigley\n1.0 9.81\n0 0\n{}\n", m.face_count());
    for f in m.faces() {
        let mut p = file_points(m, f);
        while p.len() < 4 {
            p.push(p[p.len() - 1]);
        }
        for v in p {
            s += &format!("{:.9} {:.9} {:.9}\n", v[0], v[1], v[2]);
        }
    }
    s
}

/// A mesh as binary STL, each face fanned into triangles.
pub fn stl_bytes(m: &Mesh) -> Vec<u8> {
    let mut tris = Vec::new();
    for f in m.faces() {
        let p = file_points(m, f);
        for k in 1..p.len() - 1 {
            tris.push([p[0], p[k], p[k + 1]]);
        }
    }
    binary_stl(&tris)
}

/// A binary STL of triangles given in the file's z-up axes: 80-byte header,
/// count, 50 bytes a triangle (zero normal, f32 vertices, zero attribute).
pub fn binary_stl(triangles: &[[[f64; 3]; 3]]) -> Vec<u8> {
    let mut b = vec![0u8; 80];
    b.extend((triangles.len() as u32).to_le_bytes());
    for t in triangles {
        b.extend([0u8; 12]);
        for v in t {
            for c in v {
                b.extend((*c as f32).to_le_bytes());
            }
        }
        b.extend([0u8; 2]);
    }
    b
}

/// A closed prism x ∈ [−L/2, L/2] of a polygonal section (y, z) (BODY axes, z
/// down), the section listed counter-clockwise seen from ahead (+x towards the
/// viewer: y to the right... i.e. with positive signed area y_i z_{i+1} − z_i y_{i+1}),
/// `segments` quads along the length on each side, one polygon at each end.
pub fn prism(section: &[(f64, f64)], l: f64, segments: usize) -> Mesh {
    let mut m = Parts {
        vertices: vec![],
        faces: vec![],
    };
    let n = section.len();
    let signed: f64 = (0..n)
        .map(|i| {
            let (a, b) = (section[i], section[(i + 1) % n]);
            a.0 * b.1 - a.1 * b.0
        })
        .sum();
    let section: Vec<(f64, f64)> = if signed > 0.0 {
        section.to_vec()
    } else {
        section.iter().rev().copied().collect()
    };
    let x = |s: usize| -l / 2.0 + l * s as f64 / segments as f64;
    for s in 0..=segments {
        for &(y, z) in &section {
            m.vertices.push(Vector3::new(x(s), y, z));
        }
    }
    let id = |s: usize, k: usize| s * n + k % n;
    for s in 0..segments {
        for k in 0..n {
            m.faces
                .push(vec![id(s, k), id(s, k + 1), id(s + 1, k + 1), id(s + 1, k)]);
        }
    }
    // Ends: the bow cap's normal is +x with the section's positive area.
    m.faces.push((0..n).map(|k| id(segments, k)).collect());
    m.faces.push((0..n).rev().map(|k| id(0, k)).collect());
    weld(m)
}

/// About the sphere's centre (CO, on the waterline) every pressure force passes
/// through the centre: the rotational added mass and its couplings vanish (to
/// the mesh's faceting), which they do not about the CG 2 m below, where NEMOH,
/// and Capytaine, give them. The mass matrix about CO is Fossen's M_RB with
/// r_g = (0, 0, 2 m), written out here. Together these test the move from the
/// run's point of rotation to CO.
pub fn check_moved_to_the_sphere_centre(vessel: &str, inertia: [f64; 3]) {
    use hydro::physics::motion::periods::AddedMass;
    let l = hydro::input::vessel_file::load_vessel(std::path::Path::new(vessel)).unwrap();
    let d = l.dynamics.unwrap();
    let m = l.vessel.mass;
    let zg = 2.0;
    let mrb = d.rigid_body_mass;
    let expected = [
        (0, 0, m),
        (0, 4, m * zg),
        (1, 3, -m * zg),
        (3, 3, inertia[0] + m * zg * zg),
        (4, 4, inertia[1] + m * zg * zg),
        (5, 5, inertia[2]),
        (0, 3, 0.0),
        (2, 4, 0.0),
    ];
    for (i, j, v) in expected {
        assert!(
            (mrb[(i, j)] - v).abs() <= 1e-6 * m * 25.0,
            "{vessel}: M{}{} {} vs {v}",
            i + 1,
            j + 1,
            mrb[(i, j)]
        );
    }
    let AddedMass::Table(t) = &d.added_mass else {
        panic!("{vessel}: expected a table")
    };
    for a in &t.added_mass {
        let scale = a[(0, 0)].abs().max(1.0);
        assert!(
            a[(0, 4)].abs() < 2e-2 * scale * 5.0,
            "{vessel}: A15 {}",
            a[(0, 4)]
        );
        assert!(
            a[(4, 4)].abs() < 2e-2 * scale * 25.0,
            "{vessel}: A55 {}",
            a[(4, 4)]
        );
        assert!(
            a[(3, 3)].abs() < 2e-2 * scale * 25.0,
            "{vessel}: A44 {}",
            a[(3, 3)]
        );
    }
}

/// `hydro periods VESSEL --format json`: exit status, JSON (null if none), stderr.
pub fn periods_run(vessel: &str) -> (Option<i32>, serde_json::Value, String) {
    hydro_run(&["periods", vessel, "--format", "json"])
}

/// Runs `hydro ARGS`: exit status, stdout as JSON (null if it is not), stderr.
pub fn hydro_run(args: &[&str]) -> (Option<i32>, serde_json::Value, String) {
    let out = assert_cmd::Command::cargo_bin("hydro")
        .unwrap()
        .args(args)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    let json = serde_json::from_slice(&out.stdout).unwrap_or(serde_json::Value::Null);
    (out.status.code(), json, err)
}

/// Processor seconds a run of hydro may take in the tests: the work of the
/// slowest one here is a fraction of a second; a run past this is work
/// that would not end, killed by the kernel (RLIMIT_CPU), not timed.
pub const CPU_SECONDS: u64 = 60;

/// [`hydro_run`] with its work bounded: at most `cpu_seconds` of processor
/// time (RLIMIT_CPU), past which the kernel ends the run (SIGXCPU) and the
/// test fails naming it. A bound on the work done, which other load on the
/// machine does not change, where a wall-clock timeout would.
pub fn hydro_bounded(args: &[&str], cpu_seconds: u64) -> (Option<i32>, serde_json::Value, String) {
    let out = bounded_command(args, cpu_seconds).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_not_killed(&out.status, args);
    let json = serde_json::from_slice(&out.stdout).unwrap_or(serde_json::Value::Null);
    (out.status.code(), json, err)
}

/// A `hydro` command of `args` with at most `cpu_seconds` of processor time.
pub fn bounded_command(args: &[&str], cpu_seconds: u64) -> std::process::Command {
    use std::os::unix::process::CommandExt;
    let mut command = std::process::Command::new(env!("CARGO_BIN_EXE_hydro"));
    command.args(args);
    // SAFETY: only async-signal-safe calls between fork and exec.
    unsafe {
        command.pre_exec(move || {
            let limit = libc::rlimit {
                rlim_cur: cpu_seconds,
                rlim_max: cpu_seconds + 1,
            };
            if libc::setrlimit(libc::RLIMIT_CPU, &limit) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            Ok(())
        });
    }
    command
}

/// Fails when a run was ended by a signal (SIGXCPU past its work bound, an
/// abort, a crash).
pub fn assert_not_killed(status: &std::process::ExitStatus, args: &[&str]) {
    use std::os::unix::process::ExitStatusExt;
    if let Some(signal) = status.signal() {
        let why = if signal == libc::SIGXCPU || signal == libc::SIGKILL {
            "ran past its processor-time bound (work that would not end)"
        } else {
            "was ended by a signal"
        };
        panic!("hydro {args:?} {why}: signal {signal}");
    }
}

/// `key` of the summary row of DOF `dof` in a `simulate` JSON.
pub fn simulate_summary(v: &serde_json::Value, dof: &str, key: &str) -> f64 {
    v["summary"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["dof"] == dof)
        .unwrap_or_else(|| panic!("no summary row for {dof}"))[key]
        .as_f64()
        .unwrap()
}

/// Every number of a JSON report, in order, with the keys it sits under
/// (`.a[2].b`).
pub fn json_numbers(v: &serde_json::Value) -> Vec<(String, f64)> {
    fn walk(v: &serde_json::Value, path: &str, out: &mut Vec<(String, f64)>) {
        match v {
            serde_json::Value::Number(n) => out.push((path.to_string(), n.as_f64().unwrap())),
            serde_json::Value::Array(a) => {
                for (i, x) in a.iter().enumerate() {
                    walk(x, &format!("{path}[{i}]"), out);
                }
            }
            serde_json::Value::Object(o) => {
                for (k, x) in o {
                    walk(x, &format!("{path}.{k}"), out);
                }
            }
            _ => {}
        }
    }
    let mut out = Vec::new();
    walk(v, "", &mut out);
    out
}

/// The period (s) of the coupled mode named `mode` in a `periods` JSON.
pub fn coupled_period(v: &serde_json::Value, mode: &str) -> f64 {
    v["coupled"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["mode"] == mode)
        .unwrap()["T_s"]
        .as_f64()
        .unwrap()
}

/// The period of I φ̈ + V'(φ) = 0 let go from φ₀ (V even, V(0) = 0), by the
/// energy integral T = 4 ∫₀^φ₀ dφ / √(2 (V(φ₀) − V(φ)) / I) with φ = φ₀ sin u
/// (Simpson, 2000 intervals); at the turning point the integrand's limit
/// √(I φ₀ / V'(φ₀)), `moment_at_start` = V'(φ₀).
pub fn energy_integral_period(
    phi0: f64,
    inertia: f64,
    potential: impl Fn(f64) -> f64,
    moment_at_start: f64,
) -> f64 {
    use std::f64::consts::PI;
    let n = 2000;
    let h = (PI / 2.0) / n as f64;
    let v0 = potential(phi0);
    let integrand = |u: f64| {
        let gap = v0 - potential(phi0 * u.sin());
        if u >= PI / 2.0 - 1e-12 || gap <= 0.0 {
            (inertia * phi0 / moment_at_start).sqrt()
        } else {
            phi0 * u.cos() / (2.0 * gap / inertia).sqrt()
        }
    };
    let simpson: f64 = (0..=n)
        .map(|k| {
            let weight = if k == 0 || k == n {
                1.0
            } else if k % 2 == 1 {
                4.0
            } else {
                2.0
            };
            weight * integrand(k as f64 * h)
        })
        .sum::<f64>()
        * h
        / 3.0;
    4.0 * simpson
}

/// Every subcommand with arguments that exercise it, for a vessel file of
/// text `text`, and whether it makes sense there (read from the file's
/// sections): the matrix test's runs, and the output fixture's. `export`
/// writes under `out`.
pub fn subcommands_for<'a>(text: &str, out: &'a str) -> Vec<(Vec<&'a str>, bool)> {
    let has = |section: &str| text.contains(section);
    let condition = has("[lightship]");
    let tanks = text.matches("[[tank]]").count();
    // A tank with a shape: a box's three sizes, or `shape`.
    let shaped_tank = toml::from_str::<toml::Value>(text).is_ok_and(|v| {
        v.get("tank")
            .and_then(|t| t.as_array())
            .is_some_and(|tanks| {
                tanks.iter().any(|t| {
                    t.get("shape").is_some()
                        || ["length", "breadth", "height"]
                            .iter()
                            .all(|k| t.get(k).is_some())
                })
            })
    });
    // A closed hull (the WAMIT tanker's panels stop at the waterline).
    let closed_hull = has("[hull]") && !has("tanker.gdf");
    let dynamics = has("[hydrodynamics") && !condition;
    let mut commands = vec![
        (vec!["restoring"], !condition),
        (vec!["gm"], !condition),
        (vec!["periods"], dynamics),
        (
            vec!["response", "--dof", "roll", "--ratios", "0:0.3:3"],
            dynamics,
        ),
        (vec!["simulate", "--phi", "5", "--duration", "60"], dynamics),
        // The runs shipped with their excitation (WAMIT's `.3`, VERES's `.re8`).
        (vec!["rao"], dynamics && has_excitation(text)),
        (
            vec!["simulate", "--waves", "jonswap:3:9:0", "--duration", "60"],
            dynamics && has_excitation(text),
        ),
        (
            vec![
                "operability",
                "--scatter",
                "vessels/scatter-synthetic.csv",
                "--limit",
                "roll=4deg",
                "--limit",
                "heave=1m",
            ],
            dynamics && has_excitation(text),
        ),
        (
            vec![
                "motions",
                "--type",
                "jonswap",
                "--hs",
                "3",
                "--tp",
                "9",
                "--heading",
                "0",
                "--point",
                "crane=10,5,-8",
            ],
            dynamics && has_excitation(text),
        ),
        (
            vec!["trim", "--z", "0", "--phi", "1", "--theta", "0"],
            tanks >= 1 && !condition,
        ),
        (vec!["tanks", "--heel", "10"], shaped_tank),
        (
            vec![
                "pretrim",
                "--scenario",
                "vessels/scenarios/rocket-transfer.toml",
            ],
            has("[ballast]"),
        ),
        (vec!["hull"], has("[hull]") || condition),
        (vec!["stability", "--heel", "0:10:60"], condition),
        (vec!["damage"], condition && has("[[damage]]")),
        (
            vec!["strength"],
            condition && (has("[[lightship.block]]") || has("curve = [")),
        ),
        (
            vec![
                "cross-curves",
                "--displacements",
                "1000t",
                "--heel",
                "0:20:60",
            ],
            condition || closed_hull,
        ),
        (vec!["export", "--to", "wamit", "--out", out], !condition),
    ];
    // The panel solver on the hulls small enough to solve in a second (the
    // tanker's 2375 panels take 20 s a frequency: not run here).
    if !has("[hull]") || has("meshes/sphere.gdf") || has("barge-40x10.gdf") {
        commands.push((
            vec!["bem", "--out", out, "--omegas", "0.5", "--headings", "180"],
            has("[hull]") && !condition,
        ));
    }
    commands
}

/// Whether the run a vessel file names has its excitation file beside it:
/// the first WAMIT-format run's `.3` (`wamit = "…"`, relative to `vessels/`)
/// or a VERES run's `.re8` (`veres = "….re7"`).
fn has_excitation(text: &str) -> bool {
    let named = |key: &str| {
        text.lines()
            .filter_map(|l| l.trim().strip_prefix(key))
            .filter_map(|rest| rest.split('"').next().map(str::to_string))
            .next()
    };
    let exists = |p: String| std::path::Path::new(&format!("vessels/{p}")).exists();
    named("wamit = \"").is_some_and(|stem| exists(format!("{stem}.3")))
        || named("veres = \"").is_some_and(|re7| exists(re7.replace(".re7", ".re8")))
        // A Capytaine dataset with its diffraction problems solved.
        || named("capytaine = \"").is_some_and(|nc| {
            std::fs::read(format!("vessels/{nc}"))
                .is_ok_and(|b| b.windows(16).any(|w| w == b"excitation_force"))
        })
        || named("nemoh = \"").is_some_and(|dir| exists(format!("{dir}/Results/ExcitationForce.tec")))
}

/// The shipped vessel files (`vessels/*.toml`), sorted.
pub fn shipped_vessels() -> Vec<std::path::PathBuf> {
    let mut vessels: Vec<std::path::PathBuf> = std::fs::read_dir("vessels")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    vessels.sort();
    vessels
}

/// ∫ f over [a, b] by Simpson's rule on `n` (even) intervals.
pub fn simpson(n: usize, a: f64, b: f64, f: impl Fn(f64) -> f64) -> f64 {
    let h = (b - a) / n as f64;
    let mut sum = f(a) + f(b);
    for i in 1..n {
        sum += f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    sum * h / 3.0
}

/// The rows of a `hydro rao` JSON: (β deg, ω, ξ with rotations in rad).
pub fn rao_rows(
    rao: &serde_json::Value,
) -> Vec<(f64, f64, [hydro::physics::waves::Complex<f64>; 6])> {
    use hydro::physics::waves::Complex;
    let dof = |r: &serde_json::Value, n: &str, unit: &str, scale: f64| {
        let amp = r[format!("{n}_{unit}_per_m")].as_f64().unwrap() * scale;
        Complex::from_polar(
            amp,
            r[format!("{n}_phase_deg")].as_f64().unwrap().to_radians(),
        )
    };
    let rad = 1f64.to_radians();
    rao["rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            (
                r["heading_deg"].as_f64().unwrap(),
                r["omega_rad_s"].as_f64().unwrap(),
                [
                    dof(r, "surge", "m", 1.0),
                    dof(r, "sway", "m", 1.0),
                    dof(r, "heave", "m", 1.0),
                    dof(r, "roll", "deg", rad),
                    dof(r, "pitch", "deg", rad),
                    dof(r, "yaw", "deg", rad),
                ],
            )
        })
        .collect()
}

/// The centroid (y, z) and area of the part of the convex polygon `section`
/// (y, z; z down) below the level z = c of earth axes heeled by φ: the
/// polygon turned into earth axes (y' = y cos φ − z sin φ, z' = y sin φ +
/// z cos φ), clipped to z' ≥ c (Sutherland–Hodgman), its centroid turned
/// back.
pub fn clipped(section: &[(f64, f64)], phi: f64, c: f64) -> (f64, f64, f64) {
    let (s, k) = phi.sin_cos();
    let earth: Vec<(f64, f64)> = section
        .iter()
        .map(|&(y, z)| (y * k - z * s, y * s + z * k))
        .collect();
    let mut out = Vec::new();
    for i in 0..earth.len() {
        let (a, b) = (earth[i], earth[(i + 1) % earth.len()]);
        let (ina, inb) = (a.1 >= c, b.1 >= c);
        if ina {
            out.push(a);
        }
        if ina != inb {
            let t = (c - a.1) / (b.1 - a.1);
            out.push((a.0 + t * (b.0 - a.0), c));
        }
    }
    let (mut area, mut cy, mut cz) = (0.0, 0.0, 0.0);
    for i in 0..out.len() {
        let (p, q) = (out[i], out[(i + 1) % out.len()]);
        let cross = p.0 * q.1 - q.0 * p.1;
        area += cross / 2.0;
        cy += (p.0 + q.0) * cross / 6.0;
        cz += (p.1 + q.1) * cross / 6.0;
    }
    let (ey, ez) = (cy / area, cz / area);
    // Back to BODY axes.
    (ey * k + ez * s, -ey * s + ez * k, area.abs())
}

/// The level c whose clipped area is `area`, by bisection.
pub fn level_for(section: &[(f64, f64)], phi: f64, area: f64) -> f64 {
    let (mut lo, mut hi) = (-100.0, 100.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        // A higher level (smaller z') holds more.
        if clipped(section, phi, mid).2 > area {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// hydro's subcommands as its `--help` lists them (`help` left out).
pub fn subcommands() -> Vec<String> {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hydro"))
        .arg("--help")
        .env("COLUMNS", "200")
        .output()
        .unwrap();
    let help = String::from_utf8(out.stdout).unwrap();
    let commands: Vec<String> = help
        .split("Commands:")
        .nth(1)
        .unwrap()
        .lines()
        .skip(1)
        .take_while(|l| !l.trim().is_empty())
        // A command's line, not its wrapped description's next.
        .filter(|l| l.starts_with("  ") && !l.starts_with("   "))
        .filter_map(|l| l.split_whitespace().next().map(String::from))
        .filter(|c| c != "help")
        .collect();
    assert!(commands.len() >= 15, "{commands:?}");
    commands
}
