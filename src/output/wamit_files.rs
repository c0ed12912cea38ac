//! WAMIT input and output files written from a vessel (`hydro export --to
//! wamit`): the `.hst` hydrostatic matrix, the `.frc` force control file
//! (alternative 2) and the `.1` added-mass and damping file, in WAMIT's axes
//! (z up, y to port) and non-dimensional form at length scale ULEN = 1 (WAMIT
//! manual §4), the inverse of what `input::wamit` reads. Numbers are written in
//! Rust's shortest round-trip form, so reading them back gives the same
//! doubles before the non-dimensional scaling is undone.

use crate::physics::frames::{wamit_axes_signs, wamit_to_body};
use crate::physics::periods::FrequencyTable;
use nalgebra::{Matrix6, Vector3};
use std::f64::consts::PI;
use std::fmt::Write;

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
    let signs = wamit_axes_signs();
    let cg = Vector3::new(
        centre_of_gravity.x * signs[0] + 0.0,
        centre_of_gravity.y * signs[1] + 0.0,
        centre_of_gravity.z * signs[2] + 0.0,
    );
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

/// `.1`: rows `PER I J Ā_ij B̄_ij` at each frequency of the table, PER = 2π/ω
/// (−1 for ω = 0, where B is not written), Ā = A / (ρ L^k), B̄ = B / (ρ ω L^k)
/// at ULEN = 1; rows in order of increasing period, as WAMIT writes them.
pub fn added_mass_text(table: &FrequencyTable, rho: f64) -> String {
    let mut s = String::new();
    for k in (0..table.omega.len()).rev() {
        let omega = table.omega[k];
        let a = tidy(&wamit_to_body(&table.added_mass[k])) / rho;
        let b = table
            .damping
            .get(k)
            .map(|b| tidy(&wamit_to_body(b)) / (rho * omega));
        for i in 0..6 {
            for j in 0..6 {
                let damping = b.map_or(0.0, |b| b[(i, j)]);
                if a[(i, j)] == 0.0 && damping == 0.0 {
                    continue;
                }
                if omega == 0.0 {
                    writeln!(s, "{:e} {:5} {:5} {:e}", -1.0, i + 1, j + 1, a[(i, j)]).unwrap();
                } else {
                    let period = 2.0 * PI / omega;
                    writeln!(
                        s,
                        "{period:e} {:5} {:5} {:e} {damping:e}",
                        i + 1,
                        j + 1,
                        a[(i, j)]
                    )
                    .unwrap();
                }
            }
        }
    }
    s
}
