//! STL files written by another tool (trimesh, tests/data/trimesh/) read by
//! `hydro hull` end to end, against trimesh's own hydrostatics of the same
//! files: the body below z = 0 cut and capped by trimesh, its volume and centre
//! of mass, and the area of its section at z = 0 (trimesh.json).

mod common;

use serde_json::Value;

#[test]
fn hull_of_trimesh_bodies_equals_trimesh_on_the_same_files() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/trimesh");
    let stated: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("trimesh.json")).unwrap()).unwrap();
    let mut checked = 0;
    for (file, t) in stated.as_object().unwrap() {
        if file.starts_with('_') {
            continue;
        }
        let path = dir.join(file);
        let (code, json, err) =
            common::hydro_run(&["hull", path.to_str().unwrap(), "--format", "json"]);
        assert_eq!(code, Some(0), "{file}: {err}");
        let h = &json["hydrostatics"];
        let num = |v: &Value| v.as_f64().unwrap();
        let volume = num(&t["volume_m3"]);
        let area = num(&t["A_wp_m2"]);
        assert!(
            (num(&h["volume_m3"]) - volume).abs() <= 1e-12 * volume,
            "{file}: volume {} vs trimesh {volume}",
            h["volume_m3"]
        );
        assert!(
            (num(&h["A_wp_m2"]) - area).abs() <= 1e-12 * area,
            "{file}: A_wp {} vs trimesh {area}",
            h["A_wp_m2"]
        );
        // trimesh's z up, y to port; hydro's BODY axes (x, −y, −z).
        let cb = t["center_of_buoyancy_m"].as_array().unwrap();
        let ours = [num(&h["x_b_m"]), -num(&h["y_b_m"]), -num(&h["z_b_m"])];
        for (k, (a, b)) in ours.iter().zip(cb).enumerate() {
            assert!(
                (a - num(b)).abs() <= 1e-9,
                "{file}: CB[{k}] {a} vs trimesh {b}"
            );
        }
        checked += 1;
    }
    assert_eq!(checked, 5);
}
