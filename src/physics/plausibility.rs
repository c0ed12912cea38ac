//! Whether a number can be what it claims, judged by the vessel's own
//! geometry: a mass given in tonnes where kilograms are expected, or a
//! density in t/m³, makes every later number 1000× off while each looks
//! reasonable alone. The bounds are wide: they catch unit mistakes, not
//! unusual ships.
//!
//! ```
//! use hydro::physics::plausibility::{Verdict, block_coefficient_verdict};
//! // 10 250 "kg" on a 92 × 21 × 6 m hull: C_B = 0.0009, a factor 1000 off.
//! let v = block_coefficient_verdict(10_250.0 / 1025.0, 92.0, 21.0, 6.0);
//! assert!(matches!(v, Verdict::Refuse(_)));
//! ```

/// What a check found.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict {
    Plausible,
    /// Possible but unusual: a warning naming both numbers.
    Unusual(String),
    /// Cannot be right (a factor ≥ ~30 from anything a hull can be).
    Refuse(String),
}

/// Block coefficients a hull can have: a SWATH or a semi-submersible's box
/// L·B·T is mostly empty (C_B ≈ 0.1–0.3), a barge nearly full (≈ 0.95);
/// L is between perpendiculars, so a bulb or overhang can take C_B past 1.
const BLOCK_USUAL: (f64, f64) = (0.05, 1.1);
const BLOCK_POSSIBLE: (f64, f64) = (0.005, 3.0);

/// The displaced volume against the hull's box, by the block coefficient
/// C_B = ∇ / (L B T) (Fossen §4.1's particulars; any naval-architecture
/// text's definition).
pub fn block_coefficient_verdict(volume: f64, length: f64, beam: f64, draft: f64) -> Verdict {
    let box_volume = length * beam * draft;
    if !(box_volume > 0.0 && volume.is_finite()) {
        return Verdict::Plausible;
    }
    let cb = volume / box_volume;
    let said = format!(
        "the displaced volume {volume:.6} m³ is C_B = {cb:.4} of L·B·T = {box_volume:.1} m³ (lpp {length} m, beam {beam} m, draft {draft} m)"
    );
    judge(cb, "C_B", BLOCK_USUAL, BLOCK_POSSIBLE, &said)
}

/// `what` names the ratio in the message (`C_B`, `m/ρ∇`).
fn judge(ratio: f64, what: &str, usual: (f64, f64), possible: (f64, f64), said: &str) -> Verdict {
    if ratio < possible.0 || ratio > possible.1 {
        Verdict::Refuse(format!(
            "{said}: no hull is so; masses are in kg (write `t` in a command-line value for tonnes), volumes in m³"
        ))
    } else if ratio < usual.0 || ratio > usual.1 {
        Verdict::Unusual(format!(
            "{said}: unusual (usual {what} {} to {}); masses are in kg",
            usual.0, usual.1
        ))
    } else {
        Verdict::Plausible
    }
}

/// A given mass against ρ∇ of the hydrodynamic run's (or the mesh's) own
/// displaced volume: a floating body's mass is ρ∇ (Archimedes).
pub fn mass_against_displacement(mass: f64, rho: f64, volume: f64, source: &str) -> Verdict {
    let displaced = rho * volume;
    if !(displaced > 0.0 && mass > 0.0) {
        return Verdict::Plausible;
    }
    let ratio = mass / displaced;
    let said = format!("mass {mass} kg is {ratio:.4} × ρ∇ = {displaced:.1} kg of {source}");
    judge(ratio, "m/ρ∇", (0.99, 1.01), (1.0 / 30.0, 30.0), &said)
}

/// A loading condition's displacement against the whole volume its closed
/// hull encloses, V_hull: she floats only while Δ < ρ V_hull, and a real
/// condition fills a few per cent of it or more (a light barge ≈ 10 %).
pub fn displacement_against_hull(mass: f64, rho: f64, enclosed_volume: f64) -> Verdict {
    let whole = rho * enclosed_volume;
    if !(whole > 0.0 && mass > 0.0) {
        return Verdict::Plausible;
    }
    let ratio = mass / whole;
    let said = format!(
        "the condition's mass {:.3} t is {ratio:.5} of ρ V_hull = {:.3} t, the hull mesh wholly submerged",
        mass / 1000.0,
        whole / 1000.0
    );
    if ratio >= 1.0 {
        return Verdict::Refuse(format!("{said}: she cannot float; masses are in kg"));
    }
    judge(ratio, "Δ/(ρ V_hull)", (0.02, 1.0), (0.002, 1.0), &said)
}

/// A lightship mass against ρ V_hull: her steel, machinery and outfit alone
/// weigh a few per cent of it or more (a barge's steel ≈ 5 %, a ship's
/// lightship 10–40 %); below a thousandth it is a unit slip.
pub fn lightship_against_hull(mass: f64, rho: f64, enclosed_volume: f64) -> Verdict {
    let whole = rho * enclosed_volume;
    if !(whole > 0.0 && mass > 0.0) {
        return Verdict::Plausible;
    }
    let ratio = mass / whole;
    let said = format!(
        "the lightship's {:.3} t is {ratio:.5} of ρ V_hull = {:.3} t, the hull mesh wholly submerged",
        mass / 1000.0,
        whole / 1000.0
    );
    judge(
        ratio,
        "lightship/(ρ V_hull)",
        (0.01, 1.0),
        (0.001, 1.0),
        &said,
    )
}

/// A mass a `--sweep mass` reloads the vessel to, against the file's own:
/// the wall-sided reloading holds near her draught (within half to twice
/// her mass, a note-worthy stretch beyond), and a factor of 30 is a unit
/// slip (kg for tonnes).
pub fn swept_mass_verdict(mass: f64, file_mass: f64, file_draft: Option<f64>) -> Verdict {
    if !(file_mass > 0.0 && mass > 0.0) {
        return Verdict::Plausible;
    }
    let ratio = mass / file_mass;
    let draft = file_draft.map_or_else(String::new, |t| {
        format!(", a draught of {:.4} m against her {t} m", t * ratio)
    });
    let said = format!("mass {mass} kg is {ratio:.5} of the vessel file's {file_mass} kg{draft}");
    judge(
        ratio,
        "m/m_file (the wall-sided reloading)",
        (0.5, 2.0),
        (1.0 / 30.0, 30.0),
        &said,
    )
}

/// A rigid-body mass matrix M_RB (about CO) against the size of the body,
/// ∛∇: each radius of gyration √(M_ii/m) (about CO, so the CG's lever is
/// in it) and the CG's distance |r_g| from M's coupling terms within
/// 20 ∛∇ (a spar's pitch radius is some 6 ∛∇), else a unit slip or a
/// damaged entry.
pub fn rigid_body_mass_verdict(m: &nalgebra::Matrix6<f64>, volume: f64) -> Verdict {
    let mass = m[(0, 0)];
    let size = volume.cbrt();
    if !(mass > 0.0 && size > 0.0 && size.is_finite()) {
        return Verdict::Plausible;
    }
    let bound = 20.0 * size;
    for (i, name) in [(3, "R44"), (4, "R55"), (5, "R66")] {
        let radius = (m[(i, i)] / mass).max(0.0).sqrt();
        if radius > bound {
            return Verdict::Refuse(format!(
                "the radius of gyration {name} = √(M{k}{k}/m) = {radius:.4e} m is {ratio:.1} × ∛∇ = {size:.3} m: no body is so; is M{k}{k} in kg·m²?",
                k = i + 1,
                ratio = radius / size,
            ));
        }
    }
    // m S(r_g) in the lower-left block: M62 = m x_g, M43 = m y_g, M51 = m z_g.
    let cg = nalgebra::Vector3::new(m[(5, 1)], m[(3, 2)], m[(4, 0)]) / mass;
    if cg.norm() > bound {
        return Verdict::Refuse(format!(
            "the mass matrix's coupling terms put the centre of gravity {:.4e} m from CO, {:.1} × ∛∇ = {size:.3} m: no body is so",
            cg.norm(),
            cg.norm() / size
        ));
    }
    Verdict::Plausible
}

/// Densities of liquids carried at sea (kg/m³): LNG ≈ 430, fuel and
/// lubricating oils 850–990, water 1000–1030, brines ≈ 1200, drilling muds
/// to ≈ 2400. Outside 100–25 000 no liquid (or solid) is: 1.025 is sea water
/// in t/m³.
pub fn density_verdict(density: f64, what: &str) -> Verdict {
    let said = format!("{what} = {density} kg/m³");
    if !(100.0..=25_000.0).contains(&density) {
        Verdict::Refuse(format!(
            "{said}: no liquid is so dense or so light; densities are in kg/m³ (sea water 1025)"
        ))
    } else if !(400.0..=2600.0).contains(&density) {
        Verdict::Unusual(format!(
            "{said}: unusual for a liquid carried at sea (400 to 2600 kg/m³)"
        ))
    } else {
        Verdict::Plausible
    }
}

/// The density of the water a vessel floats in (kg/m³): fresh 1000, sea
/// 1020–1030, the Dead Sea ≈ 1240.
pub fn water_density_verdict(rho: f64) -> Verdict {
    let said = format!("environment.rho = {rho} kg/m³");
    if !(500.0..=2000.0).contains(&rho) {
        Verdict::Refuse(format!(
            "{said}: no sea or lake is so; densities are in kg/m³ (sea water 1025)"
        ))
    } else if !(990.0..=1250.0).contains(&rho) {
        Verdict::Unusual(format!("{said}: unusual for water (fresh 1000, sea 1025)"))
    } else {
        Verdict::Plausible
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tonnes_for_kilograms_is_refused_and_real_hulls_pass() {
        // Fossen's ship of coefficients: C_B 0.75 by construction.
        let v = 0.75 * 92.0 * 21.0 * 6.0;
        assert_eq!(
            block_coefficient_verdict(v, 92.0, 21.0, 6.0),
            Verdict::Plausible
        );
        assert!(matches!(
            block_coefficient_verdict(v / 1000.0, 92.0, 21.0, 6.0),
            Verdict::Refuse(_)
        ));
        assert!(matches!(
            block_coefficient_verdict(v * 1000.0, 92.0, 21.0, 6.0),
            Verdict::Refuse(_)
        ));
        // A semi-submersible's box is a fifth full: plausible.
        assert_eq!(
            block_coefficient_verdict(0.2 * 115.0 * 90.0 * 20.0, 115.0, 90.0, 20.0),
            Verdict::Plausible
        );
        assert!(matches!(
            block_coefficient_verdict(0.02 * 100.0, 10.0, 10.0, 1.0),
            Verdict::Unusual(_)
        ));
    }

    #[test]
    fn a_condition_heavier_than_its_whole_hull_is_refused() {
        assert!(matches!(
            displacement_against_hull(2.1e6, 1025.0, 2000.0),
            Verdict::Refuse(_)
        ));
        assert_eq!(
            displacement_against_hull(1.0e6, 1025.0, 2000.0),
            Verdict::Plausible
        );
        assert!(matches!(
            displacement_against_hull(1.0e3, 1025.0, 2000.0),
            Verdict::Refuse(_)
        ));
        assert!(matches!(
            displacement_against_hull(2.0e4, 1025.0, 2000.0),
            Verdict::Unusual(_)
        ));
    }

    #[test]
    fn densities_in_tonnes_per_cubic_metre_are_refused() {
        assert!(matches!(density_verdict(1.025, "tank"), Verdict::Refuse(_)));
        assert!(matches!(density_verdict(1e308, "tank"), Verdict::Refuse(_)));
        assert_eq!(density_verdict(850.0, "tank"), Verdict::Plausible);
        assert!(matches!(
            density_verdict(300.0, "tank"),
            Verdict::Unusual(_)
        ));
        assert!(matches!(water_density_verdict(1.025), Verdict::Refuse(_)));
        assert_eq!(water_density_verdict(1000.0), Verdict::Plausible);
        assert!(matches!(water_density_verdict(1300.0), Verdict::Unusual(_)));
    }

    #[test]
    fn a_mass_far_from_the_runs_displacement_is_refused() {
        assert_eq!(
            mass_against_displacement(1.025e6, 1025.0, 1000.0, "the run"),
            Verdict::Plausible
        );
        assert!(matches!(
            mass_against_displacement(1.1e6, 1025.0, 1000.0, "the run"),
            Verdict::Unusual(_)
        ));
        assert!(matches!(
            mass_against_displacement(1025.0, 1025.0, 1000.0, "the run"),
            Verdict::Refuse(_)
        ));
    }
}
