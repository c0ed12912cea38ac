//! The wave excitation in Capytaine's dataset: `excitation_force` (else
//! `diffraction_force` + `Froude_Krylov_force`) over omega, wave_direction,
//! influenced_dof and complex (re, im), in any order of those dimensions,
//! per unit wave amplitude (N/m, N·m/m) about the body's rotation centre.
//! Capytaine's time dependence is e^{−iωt} with the incident wave's crest at
//! its origin at t = 0, so its X is the complex conjugate of hydro's (Re{X
//! e^{−iωt}} = Re{X̄ e^{iωt}}); its axes are WAMIT's (y to port, z up) and so
//! is its heading (from +x towards its +y): X_body = T X̄ with T = diag(1,
//! −1, −1, 1, −1, −1), β = −β_capytaine (docs/waves.md). The moments move
//! from the rotation centre to CO; the phase reference, Capytaine's origin,
//! is CO already.

use super::netcdf_classic::NetcdfFile;
use crate::input::InputError;
use crate::physics::waves::{Complex, ComplexVector6, Excitation};
use nalgebra::Vector3;
use std::path::Path;

/// T = diag(1, −1, −1, 1, −1, −1): Capytaine's (WAMIT's) axes to BODY axes.
const TO_BODY: [f64; 6] = [1.0, -1.0, -1.0, 1.0, -1.0, -1.0];

/// The four dimensions an excitation variable has.
const DIMENSIONS: [&str; 4] = ["omega", "wave_direction", "influenced_dof", "complex"];

/// One excitation variable's values and the strides of its dimensions in
/// [`DIMENSIONS`]' order, their lengths checked against `lengths`.
fn variable(
    nc: &NetcdfFile,
    path: &Path,
    name: &str,
    lengths: [usize; 4],
) -> Result<(Vec<f64>, [usize; 4]), InputError> {
    let bad = |what: String| InputError::new(path, what);
    let (strides, found) = nc.strides(name, DIMENSIONS).map_err(&bad)?;
    if let Some(k) = (0..4).find(|&k| found[k] != lengths[k]) {
        return Err(bad(format!(
            "variable '{name}': dimension '{}' of {}, expected {}",
            DIMENSIONS[k], found[k], lengths[k]
        )));
    }
    Ok((nc.f64s(name).map_err(&bad)?, strides))
}

/// The dataset's excitation in BODY axes about CO, at the frequencies
/// `keep` (those of the dataset's `omega`, in its order, whose A and B are
/// numbers) with the rotation centre at `centre` from CO (BODY axes);
/// `None` when the dataset holds none.
pub fn read_excitation(
    nc: &NetcdfFile,
    path: &Path,
    omega: &[f64],
    keep: &[bool],
    centre: &Vector3<f64>,
) -> Result<Option<Excitation>, InputError> {
    let bad = |what: String| InputError::new(path, what);
    let names: &[&str] = if nc.has("excitation_force") {
        &["excitation_force"]
    } else if nc.has("diffraction_force") && nc.has("Froude_Krylov_force") {
        &["diffraction_force", "Froude_Krylov_force"]
    } else {
        return Ok(None);
    };
    let nd = nc
        .dim("wave_direction")
        .ok_or_else(|| bad("no dimension 'wave_direction' beside the excitation".into()))?;
    let directions = nc.f64s("wave_direction").map_err(&bad)?;
    if directions.len() != nd || nd == 0 {
        return Err(bad(format!(
            "variable 'wave_direction': {} values for a dimension of {nd}",
            directions.len()
        )));
    }
    let lengths = [omega.len(), nd, 6, 2];
    let parts = names
        .iter()
        .map(|n| variable(nc, path, n, lengths))
        .collect::<Result<Vec<_>, _>>()?;
    let value = |k: usize, d: usize, i: usize| -> Complex<f64> {
        let mut x = Complex::new(0.0, 0.0);
        for (v, s) in &parts {
            let at = k * s[0] + d * s[1] + i * s[2];
            x += Complex::new(v[at], v[at + s[3]]);
        }
        x
    };
    let full_turn = 2.0 * std::f64::consts::PI;
    let mut by_heading: Vec<(f64, Vec<(f64, ComplexVector6)>)> = Vec::with_capacity(nd);
    for (d, &beta) in directions.iter().enumerate() {
        if !(beta.is_finite() && beta.abs() <= full_turn + 1e-9) {
            return Err(bad(format!(
                "wave_direction {beta}: expected radians within ±2π"
            )));
        }
        let mut rows = Vec::with_capacity(omega.len());
        for (k, &w) in omega.iter().enumerate().filter(|(k, _)| keep[*k]) {
            let x = ComplexVector6::from_fn(|i, _| value(k, d, i).conj() * TO_BODY[i]);
            if x.iter().any(|c| !(c.re.is_finite() && c.im.is_finite())) {
                return Err(bad(format!(
                    "the excitation at ω = {w} rad/s, wave_direction {beta}: not a number, where A and B are"
                )));
            }
            rows.push((w, x));
        }
        rows.sort_by(|a, b| a.0.total_cmp(&b.0));
        by_heading.push(((-beta).rem_euclid(full_turn) + 0.0, rows));
    }
    by_heading.sort_by(|a, b| a.0.total_cmp(&b.0));
    if by_heading
        .windows(2)
        .any(|w| (w[1].0 - w[0].0).abs() < 1e-9)
    {
        return Err(bad("wave_direction: the same heading twice".into()));
    }
    let frequencies: Vec<f64> = by_heading[0].1.iter().map(|r| r.0).collect();
    let headings = by_heading.iter().map(|h| h.0).collect();
    let force = by_heading
        .into_iter()
        .map(|h| h.1.into_iter().map(|r| r.1).collect())
        .collect();
    let about_centre =
        Excitation::new(frequencies, headings, force).map_err(|e| bad(e.to_string()))?;
    // The phase reference is Capytaine's origin, CO: only the moments move.
    about_centre
        .moved_to_co(centre, |_| Ok(0.0))
        .map(Some)
        .map_err(|e| bad(e.to_string()))
}
