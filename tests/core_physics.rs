//! The core calculator against independent references: closed forms, the
//! reference page's direct integral formulas, and finite differences.

use hydro::input::vessel_file::load_vessel;
use hydro::physics::frames::{matrix_about_origin, matrix_about_point};
use hydro::physics::hydrostatics::restoring::{
    restoring_forces, restoring_matrix, surface_hydrostatics, surface_restoring_matrix_at_cf,
};
use hydro::physics::hydrostatics::stability::stability;
use hydro::physics::vessel::Vessel;
use hydro::physics::{Matrix6, Vector3, Vector6};
use std::path::Path;

fn vessel(name: &str) -> Vessel {
    load_vessel(
        &Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("vessels")
            .join(name),
    )
    .unwrap()
    .vessel
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

#[test]
fn box_barge_closed_forms() {
    // L × B × T = 100 × 20 × 5: ∇ = LBT, KB = T/2, BM_T = B²/12T, BM_L = L²/12T, G33 = ρgLB.
    let v = vessel("box-barge.toml");
    let (l, b, t) = (100.0, 20.0, 5.0);
    let s = stability(&v).unwrap();
    assert!(rel(v.volume, l * b * t) < 1e-12);
    assert!(rel(s.heights.kb.unwrap(), t / 2.0) < 1e-12);
    assert!(rel(s.heights.bm_t.unwrap(), b * b / (12.0 * t)) < 1e-12);
    assert!(rel(s.heights.bm_l.unwrap(), l * l / (12.0 * t)) < 1e-12);
    let g = restoring_matrix(&v).unwrap();
    assert!(rel(g[(2, 2)], 1025.0 * 9.81 * l * b) < 1e-12);
    // The slack 20 m × 10 m tank: FSC = (20·10³/12)/∇ = 0.1667 m (core issue).
    assert!((s.fsc_t - 0.1667).abs() < 5e-5);
}

#[test]
fn ship_by_coefficients_matches_the_issue() {
    // Values of the core-calculator issue, 1e-6 relative.
    let v = vessel("ship.toml");
    let s = stability(&v).unwrap();
    assert!(rel(s.heights.bm_t.unwrap(), 6.024449) < 1e-6);
    assert!(rel(s.heights.gm_t, 2.259744) < 1e-6);
    assert!(rel(s.heights.gm_l, 105.953813) < 1e-6);
    let g = restoring_matrix(&v).unwrap();
    assert!(rel(g[(2, 2)], 1.651273e7) < 1e-6);
    assert!(rel(g[(2, 4)], 8.256366e6) < 1e-6);
    assert!(rel(g[(4, 2)], 8.256366e6) < 1e-6);
    assert!(rel(g[(3, 3)], 1.975476e8) < 1e-6);
    assert!(rel(g[(4, 4)], 9.266647e9) < 1e-6);
}

/// G about CO straight from the reference's integral formulas (§3), written out
/// independently of the CF-and-transport route the library takes.
fn direct_integral_g(v: &Vessel) -> Matrix6<f64> {
    let wp = v.waterplane.unwrap();
    let rg = v.rho_g();
    let dz = v.centre_of_gravity.z - v.centre_of_buoyancy.unwrap().z;
    let mut g = Matrix6::zeros();
    g[(2, 2)] = rg * wp.area;
    g[(2, 3)] = rg * wp.first_moment_y();
    g[(3, 2)] = g[(2, 3)];
    g[(2, 4)] = -rg * wp.first_moment_x();
    g[(4, 2)] = g[(2, 4)];
    g[(3, 3)] = rg * wp.transverse_inertia_about_co() + rg * v.volume * dz;
    g[(4, 4)] = rg * wp.longitudinal_inertia_about_co() + rg * v.volume * dz;
    g[(3, 4)] = -rg * wp.product_inertia_about_co();
    g[(4, 3)] = g[(3, 4)];
    g
}

#[test]
fn g_about_co_equals_the_direct_integrals() {
    for name in ["box-barge.toml", "asymmetric.toml", "semisub-ballast.toml"] {
        let v = vessel(name);
        let g = restoring_matrix(&v).unwrap();
        let d = direct_integral_g(&v);
        assert!((g - d).norm() < 1e-9 * d.norm(), "{name}: {g} vs {d}");
    }
    // The asymmetric outline really exercises the coupling terms.
    let g = restoring_matrix(&vessel("asymmetric.toml")).unwrap();
    assert!(g[(2, 3)].abs() > 1e5 && g[(2, 4)].abs() > 1e5 && g[(3, 4)].abs() > 1e5);
}

#[test]
fn jacobian_of_g_eta_equals_g() {
    // Central differences with step 1e-6 (m or rad); tolerance 1e-6 of ‖G‖.
    for name in [
        "box-barge.toml",
        "ship.toml",
        "asymmetric.toml",
        "semisub-ballast.toml",
        "rov.toml",
    ] {
        let v = vessel(name);
        let g = restoring_matrix(&v).unwrap();
        let h = 1e-6;
        let mut jac = Matrix6::zeros();
        for j in [2usize, 3, 4] {
            let mut e = Vector6::zeros();
            e[j] = h;
            let d = (restoring_forces(&v, &e).unwrap() - restoring_forces(&v, &(-e)).unwrap())
                / (2.0 * h);
            jac.set_column(j, &d);
        }
        let mut g345 = Matrix6::zeros();
        for j in [2usize, 3, 4] {
            g345.set_column(j, &g.column(j));
        }
        let scale = g.norm().max(1.0);
        assert!(
            (jac - g345).norm() < 1e-6 * scale,
            "{name}:\n{jac}\nvs\n{g345}"
        );
    }
}

#[test]
fn g_about_cf_is_diagonal_for_symmetric_waterplanes_and_moves_back() {
    for name in ["ship.toml", "box-barge.toml", "semisub-ballast.toml"] {
        let v = vessel(name);
        let g = restoring_matrix(&v).unwrap();
        let wp = v.waterplane.unwrap();
        let cf = Vector3::new(wp.lcf, wp.tcf, 0.0);
        let at_cf = matrix_about_point(&g, &cf);
        let off_diagonal: f64 = (0..6)
            .flat_map(|i| (0..6).map(move |j| (i, j)))
            .filter(|(i, j)| i != j)
            .map(|(i, j)| at_cf[(i, j)].abs())
            .sum();
        assert!(off_diagonal < 1e-9 * g.norm(), "{name}: {at_cf}");
        assert!((matrix_about_origin(&at_cf, &cf) - g).norm() < 1e-12 * g.norm());
    }
    // With a product of inertia the CF matrix keeps only G45, and no heave coupling.
    let v = vessel("asymmetric.toml");
    let h = surface_hydrostatics(&v).unwrap();
    let at_cf = matrix_about_point(&restoring_matrix(&v).unwrap(), &h.centre_of_flotation());
    assert!((at_cf - surface_restoring_matrix_at_cf(&h)).norm() < 1e-9 * at_cf.norm());
    assert!(at_cf[(2, 3)].abs() < 1e-6 && at_cf[(2, 4)].abs() < 1e-6);
}

#[test]
fn neutrally_buoyant_rov_has_diagonal_g() {
    // Reference §2: G = diag(0, 0, 0, BG_z W, BG_z W, 0), here with BG_z = 0.05 m.
    let v = vessel("rov.toml");
    let g = restoring_matrix(&v).unwrap();
    let w = v.weight();
    assert!((g[(3, 3)] - 0.05 * w).abs() < 1e-9 * w);
    assert!((g[(4, 4)] - 0.05 * w).abs() < 1e-9 * w);
    assert!((g.norm() - (2.0f64).sqrt() * 0.05 * w).abs() < 1e-6);
}

#[test]
fn suspended_load_and_wall_sided_heave() {
    let v = vessel("asymmetric.toml");
    let s = stability(&v).unwrap();
    // h m_p / m = 15 · 20 000 / (1025 · 3600).
    assert!(rel(s.load_loss, 15.0 * 20_000.0 / (1025.0 * 3600.0)) < 1e-12);
    // Wall-sided heave force at CF is ρ g A_wp z exactly, whatever z.
    let b = vessel("box-barge.toml");
    let f = restoring_forces(&b, &Vector6::new(0.0, 0.0, 0.7, 0.0, 0.0, 0.0)).unwrap();
    assert!(rel(f[2], 1025.0 * 9.81 * 2000.0 * 0.7) < 1e-12);
}

#[test]
fn waterplane_is_recovered_from_a_restoring_matrix() {
    // The asymmetric outline's exact polygon integrals come back from its G.
    let v = vessel("asymmetric.toml");
    let g = restoring_matrix(&v).unwrap();
    let wp = hydro::physics::hydrostatics::restoring::waterplane_from_restoring_matrix(
        &g,
        v.rho_g(),
        v.volume,
        v.weight(),
        &v.centre_of_gravity,
        &v.centre_of_buoyancy.unwrap(),
    );
    let exact = v.waterplane.unwrap();
    for (got, want) in [
        (wp.area, exact.area),
        (wp.lcf, exact.lcf),
        (wp.tcf, exact.tcf),
        (wp.transverse_inertia, exact.transverse_inertia),
        (wp.longitudinal_inertia, exact.longitudinal_inertia),
        (wp.product_inertia, exact.product_inertia),
    ] {
        assert!(
            (got - want).abs() < 1e-9 * want.abs().max(1.0),
            "{got} vs {want}"
        );
    }
}
