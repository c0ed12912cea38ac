//! A loading condition: lightship, deadweight items and the liquid in tanks,
//! summed into the displacement, the centre of gravity and the free-surface
//! moments.
//!
//! Lightship and a half-full box tank: the totals, the tank's liquid centre a
//! quarter of its height below the tank's centre, and FSM/Δ:
//!
//! ```
//! use hydro::physics::loading::large_angle::{LoadItem, box_liquid_centre, condition_totals};
//! use hydro::physics::Vector3;
//!
//! let tank_centre = Vector3::new(10.0, 0.0, 2.0);
//! let liquid = box_liquid_centre(&tank_centre, 4.0, 50.0, 100.0);
//! assert_eq!(liquid, Vector3::new(10.0, 0.0, 3.0));
//! let item = |name: &str, mass: f64, centre: Vector3<f64>, fsm: f64| LoadItem {
//!     name: name.into(),
//!     mass,
//!     centre,
//!     free_surface_moments: [fsm, 0.0],
//! };
//! let totals = condition_totals(&[
//!     item("lightship", 900.0e3, Vector3::new(0.0, 0.0, -1.0), 0.0),
//!     item("ballast", 100.0e3, liquid, 2.0e5),
//! ]);
//! assert_eq!(totals.mass, 1.0e6);
//! assert!((totals.centre_of_gravity - Vector3::new(1.0, 0.0, -0.6)).norm() < 1e-12);
//! assert!((totals.free_surface_correction() - 0.2).abs() < 1e-12);
//! ```

use nalgebra::Vector3;

/// A mass at a point: the lightship, a deadweight item or a tank's liquid.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadItem {
    pub name: String,
    /// kg.
    pub mass: f64,
    /// Its centre (BODY axes from CO, m).
    pub centre: Vector3<f64>,
    /// A liquid's free-surface moments ρ_t i_T and ρ_t i_L (kg·m); zero for a
    /// solid item or a full or empty tank.
    pub free_surface_moments: [f64; 2],
}

/// A loading condition's totals.
#[derive(Debug, Clone, PartialEq)]
pub struct ConditionTotals {
    /// Δ (kg).
    pub mass: f64,
    /// The centre of gravity (BODY axes from CO, m).
    pub centre_of_gravity: Vector3<f64>,
    /// Σ ρ_t i_T over the slack tanks (kg·m): the transverse free-surface moment.
    pub free_surface_moment: f64,
    /// Σ ρ_t i_L over the slack tanks (kg·m).
    pub longitudinal_free_surface_moment: f64,
}

impl ConditionTotals {
    /// The free-surface correction to GM, FSM/Δ (m): the Code's virtual rise of
    /// G (IS Code Part A 2.1.4, Part B 3.3; Fossen §4 in mass form).
    pub fn free_surface_correction(&self) -> f64 {
        self.free_surface_moment / self.mass
    }
}

/// Δ = Σ m_i, r_G = Σ m_i r_i / Δ, FSM = Σ ρ_t i_T.
pub fn condition_totals(items: &[LoadItem]) -> ConditionTotals {
    let mass: f64 = items.iter().map(|i| i.mass).sum();
    let moment: Vector3<f64> = items.iter().map(|i| i.centre * i.mass).sum();
    ConditionTotals {
        mass,
        centre_of_gravity: if mass > 0.0 {
            moment / mass
        } else {
            Vector3::zeros()
        },
        free_surface_moment: items.iter().map(|i| i.free_surface_moments[0]).sum(),
        longitudinal_free_surface_moment: items.iter().map(|i| i.free_surface_moments[1]).sum(),
    }
}

/// The liquid in a box-shaped tank of the given height whose centre is at
/// `centre` (BODY axes, z down), filled to `volume` of `capacity`: its centre
/// is the tank's in x and y and half the filling's depth above the tank's
/// bottom, z = z_c + h/2 − (V/C) h/2.
pub fn box_liquid_centre(
    centre: &Vector3<f64>,
    height: f64,
    volume: f64,
    capacity: f64,
) -> Vector3<f64> {
    let fill = if capacity > 0.0 {
        volume / capacity
    } else {
        0.0
    };
    Vector3::new(centre.x, centre.y, centre.z + 0.5 * height * (1.0 - fill))
}

/// How the GZ curve takes the liquids' free surfaces.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FreeSurface {
    /// Each slack tank's liquid re-levelled at every heel and trim, its free
    /// surface parallel to the sea and its volume kept (the loading
    /// computers' "true shift"; IS Code Part B 3.3 allows it); a tank known
    /// only by its free-surface moment is still corrected by FSM sin φ/Δ.
    #[default]
    Shift,
    /// Every slack tank by its upright moment: GZ − FSM sin φ/Δ (IS Code
    /// Part A 2.1.4, Part B 3.3).
    Code,
}

impl FreeSurface {
    /// The liquids that move under this method: all of them with
    /// [`FreeSurface::Shift`], none with [`FreeSurface::Code`].
    pub fn moving(self, liquids: &[ShiftingLiquid]) -> &[ShiftingLiquid] {
        match self {
            FreeSurface::Shift => liquids,
            FreeSurface::Code => &[],
        }
    }
}

/// A slack tank's liquid that moves as she heels and trims: the tank's
/// closed mesh (BODY axes), the volume of its shape the liquid fills (its
/// own volume over the permeability), its mass and density, its centroid
/// upright and its free surface's moment ρ_t i_T upright (kg·m).
#[derive(Debug, Clone, PartialEq)]
pub struct ShiftingLiquid {
    pub name: String,
    pub mesh: crate::physics::mesh::Mesh,
    pub volume: f64,
    pub mass: f64,
    /// ρ_t (kg/m³): the free surface's moments are ρ_t i, whatever the
    /// permeability.
    pub density: f64,
    pub upright: Vector3<f64>,
    pub free_surface_moment: f64,
}

impl ShiftingLiquid {
    /// The liquid filling `volume` m³ of the tank's shape `mesh` (not
    /// reduced by permeability), of `mass` kg and density ρ_t, with its
    /// upright centroid and free-surface moment from the shape itself.
    pub fn new(
        name: &str,
        mesh: crate::physics::mesh::Mesh,
        volume: f64,
        (mass, density): (f64, f64),
    ) -> Result<ShiftingLiquid, crate::physics::PhysicsError> {
        let upright = crate::physics::loading::tanks::liquid_at(&mesh, volume, 0.0, 0.0)?;
        Ok(ShiftingLiquid {
            name: name.to_string(),
            mesh,
            volume,
            mass,
            density,
            upright: upright.centroid,
            free_surface_moment: density * upright.i_t,
        })
    }
}

/// The centre of gravity of a condition whose liquids move: the CG with
/// every liquid at its upright centroid, and the liquids themselves.
#[derive(Debug, Clone, Copy)]
pub struct Gravity<'a> {
    /// Δ (kg).
    pub mass: f64,
    /// BODY axes from CO, the liquids upright (m).
    pub upright: Vector3<f64>,
    pub liquids: &'a [ShiftingLiquid],
}

/// The CG at one attitude and the longitudinal free-surface moment of the
/// moving liquids there, Σ ρ_t i_L (kg·m), which a trim step's Jacobian
/// takes as a virtual rise of G.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CentreAt {
    pub cg: Vector3<f64>,
    pub longitudinal_free_surface_moment: f64,
}

impl Gravity<'_> {
    /// A condition whose weights do not move.
    pub fn fixed(mass: f64, cg: Vector3<f64>) -> Gravity<'static> {
        Gravity {
            mass,
            upright: cg,
            liquids: &[],
        }
    }

    /// r_G(φ, θ) = r_G⁰ + Σ m_k (c_k(φ, θ) − c_k⁰)/Δ: each liquid's centroid
    /// c_k below a free surface parallel to the sea at heel φ and trim θ
    /// (rad) with its volume kept ([`crate::physics::loading::tanks::liquid_at`]).
    pub fn at(&self, phi: f64, theta: f64) -> Result<CentreAt, crate::physics::PhysicsError> {
        let mut cg = self.upright;
        let mut fsm_l = 0.0;
        for l in self.liquids {
            let moved = crate::physics::loading::tanks::liquid_at(&l.mesh, l.volume, phi, theta)?;
            cg += (moved.centroid - l.upright) * (l.mass / self.mass);
            fsm_l += l.density * moved.i_l;
        }
        Ok(CentreAt {
            cg,
            longitudinal_free_surface_moment: fsm_l,
        })
    }
}
