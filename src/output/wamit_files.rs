//! WAMIT input and output files written from a vessel (`hydro export --to
//! wamit`): the `.hst` hydrostatic matrix, the `.frc` force control file
//! (alternative 2), the `.1` added-mass and damping file and the `.out` run
//! log (its header and coefficient blocks, as WEC-Sim's BEMIO reads it), in WAMIT's axes
//! (z up, y to port) and non-dimensional form at length scale ULEN = 1 (WAMIT
//! manual §4), the inverse of what `input::wamit` reads. Numbers are written in
//! Rust's shortest round-trip form, so reading them back gives the same
//! doubles before the non-dimensional scaling is undone.
//!
//! Written and read back, a frequency table survives WAMIT's non-dimensional
//! form (ρ and L = 1 m):
//!
//! ```
//! use hydro::input::hydrodynamic::wamit::{dimensional_table, parse_added_mass_export};
//! use hydro::output::wamit_files::added_mass_text;
//! use hydro::physics::motion::added_mass::FrequencyTable;
//! use hydro::physics::Matrix6;
//! use std::path::Path;
//!
//! let rho = 1025.0;
//! let table = FrequencyTable {
//!     omega: vec![0.4, 0.8],
//!     added_mass: vec![Matrix6::identity() * 3.0e6, Matrix6::identity() * 2.5e6],
//!     damping: vec![Matrix6::identity() * 1.0e5, Matrix6::identity() * 4.0e5],
//!     infinite_frequency: None,
//! };
//! let text = added_mass_text(&table, rho);
//! let file = parse_added_mass_export(Path::new("barge.1"), &text, None).unwrap();
//! let back = dimensional_table(&file, rho, 1.0);
//! for k in 0..2 {
//!     assert!((back.omega[k] - table.omega[k]).abs() < 1e-9 * table.omega[k]);
//!     assert!((back.added_mass[k] - table.added_mass[k]).norm() < 1e-6 * table.added_mass[k].norm());
//!     assert!((back.damping[k] - table.damping[k]).norm() < 1e-6 * table.damping[k].norm());
//! }
//! ```

use crate::physics::frames::{wamit_axes_signs, wamit_to_body};
use crate::physics::motion::periods::FrequencyTable;
use crate::physics::waves::{ComplexVector6, Excitation};
use nalgebra::{Matrix6, Vector3};
use std::f64::consts::PI;
use std::fmt::Write;

/// A BODY point in WAMIT's axes (y to port, z up; −0 written as 0).
fn wamit_point(p: &Vector3<f64>) -> Vector3<f64> {
    let signs = wamit_axes_signs();
    Vector3::new(
        p.x * signs[0] + 0.0,
        p.y * signs[1] + 0.0,
        p.z * signs[2] + 0.0,
    )
}

/// Entries below this fraction of a matrix's largest are written as 0: they are
/// the round-off of exactly decoupled DOFs, not data.
const NOISE: f64 = 1e-14;

fn tidy(m: &Matrix6<f64>) -> Matrix6<f64> {
    let scale = m.amax();
    // + 0.0 turns −0 (a sign flip of an exact zero) into 0.
    m.map(|v| {
        if v.abs() <= NOISE * scale {
            0.0
        } else {
            v + 0.0
        }
    })
}

/// `.hst`: rows `I J C̄_ij` for every non-zero entry of the restoring matrix G
/// (BODY axes, about CO), C̄ = C / (ρ g L^k) with k = 2 for (3,3), 3 for (3,4),
/// (3,5), 4 for two rotations; at ULEN = 1 the power drops out.
pub fn hst_text(restoring: &Matrix6<f64>, rho: f64, g: f64) -> String {
    let c = tidy(&wamit_to_body(restoring)) / (rho * g);
    let mut s = String::new();
    for i in 0..6 {
        for j in 0..6 {
            if c[(i, j)] != 0.0 {
                writeln!(s, "{:5} {:5} {:e}", i + 1, j + 1, c[(i, j)]).unwrap();
            }
        }
    }
    if s.is_empty() {
        // A body without restoring still needs one row for the file to parse.
        s.push_str("    3     3 0e0\n");
    }
    s
}

/// `.frc`, alternative 2: title, the nine IOPTN flags (added mass and damping,
/// hydrostatics), RHO, the CG (WAMIT axes), then the dimensional 6×6 mass,
/// external damping and external stiffness matrices, each after its flag (0
/// when absent), NBETAH = 0 and NFIELD = 0.
pub fn frc_text(
    title: &str,
    rho: f64,
    centre_of_gravity: &Vector3<f64>,
    mass: Option<&Matrix6<f64>>,
    damping: &Matrix6<f64>,
    stiffness: &Matrix6<f64>,
) -> String {
    let cg = wamit_point(centre_of_gravity);
    let mut s = String::new();
    writeln!(s, "{} (hydro export, .frc alternative 2)", title.trim()).unwrap();
    writeln!(s, "1 0 1 0 0 0 0 0 0   IOPTN(1-9)").unwrap();
    writeln!(s, "{rho:e}   RHO").unwrap();
    writeln!(s, "{:e} {:e} {:e}   XCG YCG ZCG", cg.x, cg.y, cg.z).unwrap();
    let mut matrix = |m: Option<&Matrix6<f64>>, what: &str| {
        let m = m.filter(|m| m.iter().any(|&v| v != 0.0));
        writeln!(s, "{}   {what}", m.is_some() as u8).unwrap();
        if let Some(m) = m {
            let w = tidy(&wamit_to_body(m));
            for r in 0..6 {
                let row: Vec<String> = (0..6).map(|c| format!("{:e}", w[(r, c)])).collect();
                writeln!(s, "{}", row.join(" ")).unwrap();
            }
        }
    };
    matrix(mass, "IMASS");
    matrix(Some(damping), "IDAMP");
    matrix(Some(stiffness), "ISTIF");
    s.push_str("0   NBETAH\n0   NFIELD\n");
    s
}

/// One period of a coefficient table in WAMIT's non-dimensional form at
/// ULEN = 1: Ā = A / ρ, B̄ = B / (ρ ω), WAMIT axes.
struct PeriodRows {
    /// WAMIT's PER: −1 for ω = 0, 0 for ω = ∞, else 2π/ω (s).
    period: f64,
    added_mass: Matrix6<f64>,
    /// `None` at ω = 0 and ω = ∞, where WAMIT writes no damping.
    damping: Option<Matrix6<f64>>,
}

/// The table's periods as WAMIT orders them: ω = 0 (PER = −1), ω = ∞ (PER =
/// 0), then the wave periods, increasing.
fn period_rows(table: &FrequencyTable, rho: f64) -> Vec<PeriodRows> {
    let scaled = |m: &Matrix6<f64>, by: f64| tidy(&wamit_to_body(m)) / by;
    let mut rows = Vec::new();
    let zero = table.omega.iter().position(|&w| w == 0.0);
    if let Some(k) = zero {
        rows.push(PeriodRows {
            period: -1.0,
            added_mass: scaled(&table.added_mass[k], rho),
            damping: None,
        });
    }
    if let Some(a) = &table.infinite_frequency {
        rows.push(PeriodRows {
            period: 0.0,
            added_mass: scaled(a, rho),
            damping: None,
        });
    }
    for k in (0..table.omega.len()).rev().filter(|&k| Some(k) != zero) {
        let omega = table.omega[k];
        rows.push(PeriodRows {
            period: 2.0 * PI / omega,
            added_mass: scaled(&table.added_mass[k], rho),
            damping: Some(
                table
                    .damping
                    .get(k)
                    .map_or_else(Matrix6::zeros, |b| scaled(b, rho * omega)),
            ),
        });
    }
    rows
}

/// `.1`: rows `PER I J Ā_ij B̄_ij` (B̄ not written at PER = −1, ω = 0, and PER
/// = 0, ω = ∞), periods in WAMIT's order (`period_rows`); the same pairs at
/// every period (those not zero at some period), as WAMIT writes them, so
/// that a reader can tell a cut period from a sparse one.
pub fn added_mass_text(table: &FrequencyTable, rho: f64) -> String {
    let periods = period_rows(table, rho);
    let used = |i: usize, j: usize| {
        periods
            .iter()
            .any(|p| p.added_mass[(i, j)] != 0.0 || p.damping.is_some_and(|b| b[(i, j)] != 0.0))
    };
    let pairs: Vec<(usize, usize)> = (0..6)
        .flat_map(|i| (0..6).map(move |j| (i, j)))
        .filter(|&(i, j)| used(i, j))
        .collect();
    let mut s = String::new();
    for p in &periods {
        for &(i, j) in &pairs {
            write!(
                s,
                "{:e} {:5} {:5} {:e}",
                p.period,
                i + 1,
                j + 1,
                p.added_mass[(i, j)]
            )
            .unwrap();
            if let Some(b) = p.damping {
                write!(s, " {:e}", b[(i, j)]).unwrap();
            }
            s.push('\n');
        }
    }
    s
}

/// What a `.out` run log states of the body besides its coefficients.
pub struct RunLog<'a> {
    pub title: &'a str,
    /// The geometry file named in the log (BEMIO takes the body's name from it).
    pub geometry_file: Option<&'a str>,
    pub rho: f64,
    pub g: f64,
    /// m; `f64::INFINITY` is written as WAMIT writes deep water.
    pub depth: f64,
    /// ∇ (m³).
    pub volume: f64,
    /// The body origin the log's centres and coefficients are about, from
    /// CO (BODY axes, m): WAMIT's XBODY (WEC-Sim's BEMIO takes it as the CG).
    pub body_origin: Vector3<f64>,
    /// r_b and r_g from the body origin, BODY axes (m).
    pub centre_of_buoyancy: Vector3<f64>,
    pub centre_of_gravity: Vector3<f64>,
    /// G about the body origin, BODY axes.
    pub restoring: &'a Matrix6<f64>,
    pub table: &'a FrequencyTable,
    /// The excitation by Haskind's relation and by diffraction, logged at
    /// each period of `table` they hold (WEC-Sim's BEMIO takes its
    /// excitation from these blocks).
    pub haskind: Option<&'a Excitation>,
    pub diffraction: Option<&'a Excitation>,
}

/// `.out`: the run log's header as WAMIT writes it (gravity, length scale,
/// water depth and density, body origin, volumes, centre of buoyancy,
/// the hydrostatic and gravitational restoring coefficients C̄ of the `.hst`,
/// centre of gravity; WAMIT axes, ULEN = 1), then one block per period of the
/// `.1`'s coefficients (WAMIT manual §4.2) and, where given, the Haskind and
/// diffraction excitation at that period, each after a line of asterisks,
/// and a closing line of them.
///
/// Its length is its format: the `.out`'s header lines one after another.
pub fn run_log_text(log: &RunLog) -> String {
    let (cb, cg) = (
        wamit_point(&log.centre_of_buoyancy),
        wamit_point(&log.centre_of_gravity),
    );
    let c = tidy(&wamit_to_body(log.restoring)) / (log.rho * log.g);
    let stars = format!(" {}\n", "*".repeat(72));
    let mut s = String::new();
    writeln!(
        s,
        " {} (hydro export: a WAMIT-format run log, ULEN = 1)",
        log.title.trim()
    )
    .unwrap();
    s.push('\n');
    if let Some(g) = log.geometry_file {
        writeln!(s, " Input from Geometric Data File:         {g}").unwrap();
    }
    writeln!(
        s,
        " Gravity:     {:e}                Length scale:        1",
        log.g
    )
    .unwrap();
    let depth = if log.depth.is_finite() {
        format!("{:e}", log.depth)
    } else {
        "infinite".to_string()
    };
    writeln!(
        s,
        " Water depth:        {depth}       Water density:     {:e}",
        log.rho
    )
    .unwrap();
    s.push('\n');
    let origin = wamit_point(&log.body_origin);
    writeln!(
        s,
        " XBODY = {} YBODY = {} ZBODY = {} PHIBODY =   0.0",
        origin_coordinate(origin.x),
        origin_coordinate(origin.y),
        origin_coordinate(origin.z)
    )
    .unwrap();
    let v = log.volume;
    writeln!(s, " Volumes (VOLX,VOLY,VOLZ):     {v:e}  {v:e}  {v:e}").unwrap();
    writeln!(
        s,
        " Center of Buoyancy (Xb,Yb,Zb):     {:e}  {:e}  {:e}",
        cb.x, cb.y, cb.z
    )
    .unwrap();
    s += " Hydrostatic and gravitational restoring coefficients: \n";
    writeln!(
        s,
        " C(3,3),C(3,4),C(3,5):   {:e}  {:e}  {:e}",
        c[(2, 2)],
        c[(2, 3)],
        c[(2, 4)]
    )
    .unwrap();
    writeln!(
        s,
        " C(4,4),C(4,5),C(4,6):   {:e}  {:e}  {:e}",
        c[(3, 3)],
        c[(3, 4)],
        c[(3, 5)]
    )
    .unwrap();
    writeln!(
        s,
        "        C(5,5),C(5,6):   {:e}  {:e}",
        c[(4, 4)],
        c[(4, 5)]
    )
    .unwrap();
    writeln!(
        s,
        " Center of Gravity  (Xg,Yg,Zg):     {:e}  {:e}  {:e}",
        cg.x, cg.y, cg.z
    )
    .unwrap();
    s.push('\n');
    for p in period_rows(log.table, log.rho) {
        s += "\n";
        s += &stars;
        s += &period_block(&p, log);
    }
    s += "\n";
    s += &stars;
    s
}

/// A coordinate of XBODY as WAMIT prints it (four decimals) when that is
/// the number, else in full, so that reading it back gives the same double.
fn origin_coordinate(v: f64) -> String {
    let fixed = format!("{v:9.4}");
    if fixed.trim().parse::<f64>() == Ok(v) {
        fixed
    } else {
        format!("{v:e}")
    }
}

/// One period's block of the `.out` after its line of asterisks: the period
/// and wavenumber, A (and B) for all 36 (I, J), and at a finite period the
/// Haskind and diffraction excitation the log holds.
fn period_block(p: &PeriodRows, log: &RunLog) -> String {
    let mut s = String::new();
    s += "\n";
    match p.period {
        -1.0 => s += " Wave period = infinite                                 Wavenumber = zero \n",
        0.0 => s += " Wave period = zero                                 Wavenumber = infinite \n",
        t => {
            // Deep water: k = ω²/g, kL at L = ULEN = 1.
            let omega = 2.0 * PI / t;
            writeln!(
                s,
                " Wave period (sec) =  {t:e}        Wavenumber (kL) =  {:e}",
                omega * omega / log.g
            )
            .unwrap();
        }
    }
    s += " ------------------------------------------------------------------------\n\n\n";
    match p.damping {
        None => s += "    ADDED-MASS COEFFICIENTS\n     I     J         A(I,J)\n\n",
        Some(_) => {
            s += "    ADDED-MASS AND DAMPING COEFFICIENTS\n     I     J         A(I,J)         B(I,J)\n\n"
        }
    }
    for i in 0..6 {
        for j in 0..6 {
            write!(s, " {:5} {:5}   {:e}", i + 1, j + 1, p.added_mass[(i, j)]).unwrap();
            if let Some(b) = p.damping {
                write!(s, "   {:e}", b[(i, j)]).unwrap();
            }
            s.push('\n');
        }
    }
    if p.period > 0.0 {
        for (name, symbol, excitation) in [
            ("HASKIND", "Xh", log.haskind),
            ("DIFFRACTION", "Xd", log.diffraction),
        ] {
            if let Some(x) = excitation {
                s += &excitation_block(name, symbol, x, 2.0 * PI / p.period, log.rho, log.g);
            }
        }
    }
    s
}

/// One period's `NAME EXCITING FORCES AND MOMENTS` block of the `.out`:
/// per heading (WAMIT's BETA), `I mod phase` of X̄ as the `.3` writes them
/// (WAMIT manual §4.2); empty when the excitation has no frequency within
/// 1e-9 of `omega`.
fn excitation_block(
    name: &str,
    symbol: &str,
    excitation: &Excitation,
    omega: f64,
    rho: f64,
    g: f64,
) -> String {
    let Some(k) = excitation
        .omega
        .iter()
        .position(|w| (w - omega).abs() <= 1e-9 * omega)
    else {
        return String::new();
    };
    let mut s = format!("\n\n    {name} EXCITING FORCES AND MOMENTS\n\n");
    for (h, &beta) in excitation.headings.iter().enumerate() {
        writeln!(s, "  Wave Heading (deg) :      {:e}\n", wamit_heading(beta)).unwrap();
        writeln!(s, "     I     Mod[{symbol}(I)]     Pha[{symbol}(I)]\n").unwrap();
        for (i, x) in wamit_excitation(&excitation.force[h][k], rho, g)
            .iter()
            .enumerate()
        {
            writeln!(s, " {:5}   {:e}   {:e}", i + 1, x.modulus, x.phase_deg).unwrap();
        }
        s.push('\n');
    }
    s
}

/// WAMIT's BETA (degrees, towards port) of hydro's β (rad): −β, −0 as 0.
fn wamit_heading(beta: f64) -> f64 {
    -beta.to_degrees() + 0.0
}

/// One DOF of X̄ = T X/(ρ g) at ULEN = 1 (T the axes' signs), as the `.3`
/// and the `.out` write it.
struct WamitExcitation {
    modulus: f64,
    phase_deg: f64,
    re: f64,
    im: f64,
}

fn wamit_excitation(x: &ComplexVector6, rho: f64, g: f64) -> Vec<WamitExcitation> {
    wamit_axes_signs()
        .iter()
        .enumerate()
        .map(|(i, sign)| {
            let v = x[i] * (sign / (rho * g));
            let (re, im) = (v.re + 0.0, v.im + 0.0);
            WamitExcitation {
                modulus: v.norm(),
                phase_deg: im.atan2(re).to_degrees() + 0.0,
                re,
                im,
            }
        })
        .collect()
}

/// `.3` (diffraction excitation): rows `PER BETA I mod(X̄) phase Re(X̄)
/// Im(X̄)` for every period, heading and DOF, X̄ = T X/(ρ g) at ULEN = 1
/// (WAMIT manual §4.3; T the axes' signs) and BETA = −β in degrees (WAMIT
/// measures it towards port): the inverse of what
/// `input::hydrodynamic::wamit_excitation` reads. Periods in decreasing
/// order (increasing ω), as the `.1`.
pub fn excitation_text(excitation: &Excitation, rho: f64, g: f64) -> String {
    let mut s = String::new();
    for (k, &omega) in excitation.omega.iter().enumerate() {
        let period = 2.0 * PI / omega;
        for (h, &beta) in excitation.headings.iter().enumerate() {
            // −β in (−360°, 0].
            let wamit_beta = wamit_heading(beta);
            for (i, x) in wamit_excitation(&excitation.force[h][k], rho, g)
                .iter()
                .enumerate()
            {
                writeln!(
                    s,
                    "{period:e} {wamit_beta:e} {:5} {:e} {:e} {:e} {:e}",
                    i + 1,
                    x.modulus,
                    x.phase_deg,
                    x.re,
                    x.im
                )
                .unwrap();
            }
        }
    }
    s
}
