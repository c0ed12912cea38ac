//! The checked, plain description of a vessel that every physics module works on.
//! Readers in `input` build it; nothing here reads files.
//!
//! M_RB about CO of 1000 kg with its CG 2 m below CO and I_xx = 500 kg·m²
//! about the CG: the parallel-axis term adds m z_g² to roll, and a surge
//! acceleration pitches it by m z_g.
//!
//! ```
//! use hydro::physics::vessel::rigid_body_mass;
//! use hydro::physics::Vector3;
//!
//! let m = rigid_body_mass(1000.0, &Vector3::new(0.0, 0.0, 2.0), [500.0, 500.0, 800.0]);
//! assert!((m[(3, 3)] - (500.0 + 1000.0 * 4.0)).abs() < 1e-9);
//! assert!((m[(0, 4)] - 1000.0 * 2.0).abs() < 1e-9);
//! assert_eq!(m[(5, 5)], 800.0);
//! ```

use crate::physics::hydrostatics::waterplane::{AreaTable, Waterplane};
use nalgebra::{Matrix6, Vector3};

/// Surface vessel or underwater vehicle (reference §2 or §3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Surface,
    Underwater,
}

/// Vessel type, for the estimates that depend on it (radii of gyration, §5).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VesselType {
    Tanker,
    Offshore,
    Semisub,
    Other,
}

/// Water density and gravity: inputs, never hidden constants (reference §1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Environment {
    /// ρ (kg/m³).
    pub rho: f64,
    /// g (m/s²).
    pub g: f64,
}

impl Default for Environment {
    fn default() -> Self {
        Environment {
            rho: 1025.0,
            g: 9.81,
        }
    }
}

/// A slack tank's free surface.
#[derive(Debug, Clone, PartialEq)]
pub struct Tank {
    pub name: String,
    /// Centre of the tank from CO (m), BODY axes.
    pub centre: Vector3<f64>,
    /// Capacity (m³).
    pub capacity: f64,
    /// Current liquid volume (m³).
    pub volume: f64,
    /// Liquid density ρ_r (kg/m³).
    pub density: f64,
    /// i_r about the tank's own longitudinal axis (m⁴), for the transverse FSC.
    pub transverse_surface_inertia: f64,
    /// i_r about the tank's own transverse axis (m⁴), for the longitudinal FSC.
    pub longitudinal_surface_inertia: f64,
    /// How the liquid's level above the tank's bottom gives its volume, where
    /// known (a box tank, or a level–volume table).
    pub sounding: Option<Sounding>,
    /// The tank's shape, when the file gives it ([`crate::physics::loading::tanks`]).
    pub geometry: Option<crate::physics::loading::tanks::TankGeometry>,
}

impl Tank {
    /// A tank is slack (has a free surface) when neither empty nor full.
    pub fn is_slack(&self) -> bool {
        self.volume > 0.0 && self.volume < self.capacity
    }
}

/// A tank's sounding table: volume against the level above its bottom, linear
/// between rows (a box tank is the two rows (0, 0), (h, l b h): V = l b h_l,
/// reference §6's V_i(h_i) = A_i h_i). Levels strictly increasing from 0,
/// volumes non-decreasing from 0.
#[derive(Debug, Clone, PartialEq)]
pub struct Sounding {
    /// (level m, volume m³) rows.
    pub rows: Vec<(f64, f64)>,
}

impl Sounding {
    /// V(h), or `None` outside the table.
    pub fn volume_at(&self, level: f64) -> Option<f64> {
        interpolate(&self.rows, level, |r| r.0, |r| r.1)
    }
    /// h(V): the lowest level holding `volume`, or `None` outside the table.
    pub fn level_at(&self, volume: f64) -> Option<f64> {
        interpolate(&self.rows, volume, |r| r.1, |r| r.0)
    }
}

fn interpolate(
    rows: &[(f64, f64)],
    x: f64,
    key: impl Fn(&(f64, f64)) -> f64,
    value: impl Fn(&(f64, f64)) -> f64,
) -> Option<f64> {
    let (first, last) = (rows.first()?, rows.last()?);
    if !(x >= key(first) && x <= key(last)) {
        return None;
    }
    let k = rows.partition_point(|r| key(r) < x);
    if k == 0 {
        return Some(value(first));
    }
    let (a, b) = (&rows[k - 1], &rows[k]);
    let span = key(b) - key(a);
    Some(if span > 0.0 {
        value(a) + (value(b) - value(a)) * (x - key(a)) / span
    } else {
        value(a)
    })
}

/// A payload hanging from a rope (reference §4).
#[derive(Debug, Clone, PartialEq)]
pub struct SuspendedLoad {
    pub name: String,
    /// m_p (kg).
    pub mass: f64,
    /// h, rope length from the suspension point (m).
    pub rope_length: f64,
    /// Suspension point from CO (m).
    pub suspension_point: Vector3<f64>,
}

/// Heights above the keel (m) of the centres, where the draft is known.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Particulars {
    /// Lpp (m).
    pub length: f64,
    /// B (m).
    pub beam: f64,
    /// T (m).
    pub draft: f64,
}

/// A checked vessel description, SI units, BODY axes, positions from CO.
#[derive(Debug, Clone, PartialEq)]
pub struct Vessel {
    pub name: String,
    pub kind: Kind,
    pub vessel_type: VesselType,
    pub environment: Environment,
    pub particulars: Option<Particulars>,
    /// m (kg).
    pub mass: f64,
    /// ∇ (m³).
    pub volume: f64,
    /// r_g from CO (m).
    pub centre_of_gravity: Vector3<f64>,
    /// r_b from CO (m); `None` when only GM is known.
    pub centre_of_buoyancy: Option<Vector3<f64>>,
    pub waterplane: Option<Waterplane>,
    pub area_table: Option<AreaTable>,
    /// GM_T and GM_L given directly, overriding the ones from the geometry.
    pub given_gm_t: Option<f64>,
    pub given_gm_l: Option<f64>,
    pub tanks: Vec<Tank>,
    pub loads: Vec<SuspendedLoad>,
    /// A full restoring matrix about CO in BODY axes from a hydrodynamic code
    /// (WAMIT's, gravity terms included), used in place of the one built here.
    pub restoring_matrix: Option<Matrix6<f64>>,
}

impl Vessel {
    /// W = m g (N).
    pub fn weight(&self) -> f64 {
        self.mass * self.environment.g
    }
    /// B = ρ g ∇ (N).
    pub fn buoyancy(&self) -> f64 {
        self.environment.rho * self.environment.g * self.volume
    }
    /// ρ g, the weight of a cubic metre of the surrounding water (N/m³).
    pub fn rho_g(&self) -> f64 {
        self.environment.rho * self.environment.g
    }
}

impl Vessel {
    /// The same wall-sided vessel loaded to mass `mass` (kg), the load placed
    /// at the CG (KG kept): ∇ = m/ρ, sinkage δ = (∇ − ∇₀)/A_wp (the waterplane
    /// kept), T = T₀ + δ, and the centre of buoyancy of the added slice,
    /// KB = (∇₀ KB₀ + (∇ − ∇₀)(T₀ + δ/2)) / ∇, so that BM = I/∇ follows
    /// (reference §3 and §5: "what happens if you increase the mass?"). CO
    /// stays on the waterline, so every z from CO moves down by δ. A vessel
    /// given by GM alone or by a hydrodynamic code's restoring matrix has no
    /// geometry to reload, and is refused.
    pub fn at_mass(&self, mass: f64) -> Result<Vessel, super::PhysicsError> {
        let refuse = |why: &str| super::PhysicsError::InvalidValue {
            what: "mass sweep".into(),
            expected: "a surface vessel given by its waterplane and centre of buoyancy".into(),
            got: why.into(),
        };
        if !(mass.is_finite() && mass > 0.0) {
            return Err(refuse(&format!("mass {mass} kg")));
        }
        if self.kind != Kind::Surface {
            return Err(refuse("an underwater vehicle"));
        }
        if self.restoring_matrix.is_some() {
            return Err(refuse(
                "a hydrodynamic code's restoring matrix (its data belong to one draught; give [[hydrodynamics.condition]] entries and sweep the draft)",
            ));
        }
        if self.given_gm_t.is_some() || self.given_gm_l.is_some() {
            return Err(refuse("GM given directly"));
        }
        let wp = self.waterplane.ok_or_else(|| refuse("no waterplane"))?;
        let cb = self
            .centre_of_buoyancy
            .ok_or_else(|| refuse("no centre of buoyancy"))?;
        let volume = mass / self.environment.rho;
        let added = volume - self.volume;
        let sinkage = added / wp.area;
        // The added slice's centroid, from the old CO: at depth δ/2 above
        // nothing (z = −δ/2, z down), over the waterplane's centroid.
        let slice = Vector3::new(wp.lcf, wp.tcf, -sinkage / 2.0);
        let down = Vector3::new(0.0, 0.0, sinkage);
        let mut v = self.clone();
        v.mass = mass;
        v.volume = volume;
        v.centre_of_buoyancy = Some((cb * self.volume + slice * added) / volume + down);
        v.centre_of_gravity = self.centre_of_gravity + down;
        if let Some(p) = &mut v.particulars {
            p.draft += sinkage;
        }
        for t in &mut v.tanks {
            t.centre += down;
        }
        for l in &mut v.loads {
            l.suspension_point += down;
        }
        Ok(v)
    }
}

/// What the natural-period problem needs beyond hydrostatics.
#[derive(Debug, Clone, PartialEq)]
pub struct Dynamics {
    /// M_RB about CO, BODY axes.
    pub rigid_body_mass: Matrix6<f64>,
    /// True when the inertia came from radii of gyration by vessel type (§5).
    pub inertia_is_estimate: bool,
    pub added_mass: crate::physics::motion::added_mass::AddedMass,
    /// External linear damping (e.g. a WAMIT `.frc`'s), about CO.
    pub external_damping: Matrix6<f64>,
    /// External linear stiffness (moorings, a WAMIT `.frc`'s), about CO.
    pub external_stiffness: Matrix6<f64>,
}

/// Radii of gyration when none are given (reference §5): tankers R44 ≈ 0.37 B,
/// R55 = R66 ≈ 0.27 Lpp; offshore vessels and semi-submersibles R44 ≈ 0.35 B,
/// R55 = R66 ≈ 0.25 Lpp. `None` for other types, which must give their inertia.
pub fn estimated_radii_of_gyration(
    vessel_type: VesselType,
    length: f64,
    beam: f64,
) -> Option<[f64; 3]> {
    match vessel_type {
        VesselType::Tanker => Some([0.37 * beam, 0.27 * length, 0.27 * length]),
        VesselType::Offshore | VesselType::Semisub => {
            Some([0.35 * beam, 0.25 * length, 0.25 * length])
        }
        VesselType::Other => None,
    }
}

/// M_RB about CO: `given`, else [`rigid_body_mass`] with the radii of
/// gyration [`estimated_radii_of_gyration`] by vessel type (returned beside
/// it, R44, R55, R66 in m); `None` when neither is possible.
pub fn rigid_body_mass_or_estimate(
    v: &Vessel,
    given: Option<Matrix6<f64>>,
) -> Option<(Matrix6<f64>, Option<[f64; 3]>)> {
    if let Some(m) = given {
        return Some((m, None));
    }
    let pp = v.particulars?;
    let r = estimated_radii_of_gyration(v.vessel_type, pp.length, pp.beam)?;
    let m = v.mass;
    Some((
        rigid_body_mass(
            m,
            &v.centre_of_gravity,
            [m * r[0] * r[0], m * r[1] * r[1], m * r[2] * r[2]],
        ),
        Some(r),
    ))
}

/// M_RB about CO of a body of mass m with CG at r_g and principal moments of
/// inertia I_x, I_y, I_z about the CG: diag(m, m, m, I_x, I_y, I_z) moved from the
/// CG by X_CO = H(r_g)ᵀ X_CG H(r_g) (reference §3, §5 with I = m R²).
pub fn rigid_body_mass(mass: f64, r_g: &Vector3<f64>, inertia_at_cg: [f64; 3]) -> Matrix6<f64> {
    let m_cg = Matrix6::from_diagonal(&nalgebra::Vector6::new(
        mass,
        mass,
        mass,
        inertia_at_cg[0],
        inertia_at_cg[1],
        inertia_at_cg[2],
    ));
    super::frames::matrix_about_origin(&m_cg, r_g)
}

/// Whether a 6 × 6 matrix can be a rigid body's mass matrix M_RB about a
/// point (Fossen 2021, eq. 3.44): symmetric (to 10⁻⁶ of its largest entry),
/// the same mass m in the three translations (to 10⁻⁶ m), and positive
/// definite (the inertia about the CG positive); else why not.
pub fn check_rigid_body_mass(m: &Matrix6<f64>) -> Result<(), String> {
    let scale = m.amax();
    if !(scale.is_finite() && scale > 0.0) {
        return Err("expected finite entries, not all zero".into());
    }
    for i in 0..6 {
        for j in i + 1..6 {
            if (m[(i, j)] - m[(j, i)]).abs() > 1e-6 * scale {
                return Err(format!(
                    "M({}, {}) = {:e} but M({}, {}) = {:e}: a mass matrix is symmetric",
                    i + 1,
                    j + 1,
                    m[(i, j)],
                    j + 1,
                    i + 1,
                    m[(j, i)]
                ));
            }
        }
    }
    let mass = m[(0, 0)];
    if (m[(1, 1)] - mass).abs() > 1e-6 * mass || (m[(2, 2)] - mass).abs() > 1e-6 * mass {
        return Err(format!(
            "M11 = {mass:e}, M22 = {:e}, M33 = {:e}: a rigid body has one mass in every translation",
            m[(1, 1)],
            m[(2, 2)]
        ));
    }
    if m.symmetric_part().cholesky().is_none() {
        return Err(
            "not positive definite: its inertia about the centre of gravity is not that of a body"
                .into(),
        );
    }
    Ok(())
}
