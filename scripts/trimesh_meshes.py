"""Writes closed bodies with trimesh (PyPI `trimesh`, MIT), as binary and
ASCII STL, and trimesh's own hydrostatics of each file as JSON: the file read
back (so both tools see the same f32 vertices), cut at z = 0 with the cut
capped (`slice_plane(cap=True)`), its volume and centre of mass, and the area
of the cross-section at z = 0. z up, as the STL files hydro reads.

    python3 scripts/trimesh_meshes.py OUT_DIR [--large]

Used by scripts/compare-trimesh.sh; the small set is shipped in
tests/data/trimesh/ for tests/trimesh.rs.
"""
import json
import os
import sys

import numpy as np
import trimesh


def bodies(large):
    """(name, mesh): shapes with their own vertex and face order, placed
    across the waterline, some heeled."""
    rot = trimesh.transformations.rotation_matrix
    out = []
    s = trimesh.creation.icosphere(subdivisions=4, radius=3.0)
    s.apply_translation([1.0, -0.5, 0.8])
    out.append(("icosphere", s))
    c = trimesh.creation.capsule(height=12.0, radius=2.0, count=[48, 48])
    c.apply_transform(rot(np.pi / 2, [0, 1, 0]))  # axis along x: a hull-like spar
    c.apply_transform(rot(np.radians(7.0), [1, 0, 0]))  # heeled 7°
    c.apply_translation([0.0, 0.0, 0.6])
    out.append(("capsule-heeled", c))
    t = trimesh.creation.torus(major_radius=5.0, minor_radius=1.2, major_sections=96, minor_sections=48)
    t.apply_transform(rot(np.radians(20.0), [1, 1, 0]))
    t.apply_translation([0.0, 0.0, 0.4])
    out.append(("torus-tilted", t))
    b = trimesh.creation.box(extents=[20.0, 8.0, 5.0])
    b = b.subdivide().subdivide().subdivide()
    b.apply_transform(rot(np.radians(3.0), [0, 1, 0]))  # trimmed 3°
    b.apply_translation([0.0, 0.0, 1.0])
    out.append(("box-trimmed", b))
    if large:
        big = trimesh.creation.icosphere(subdivisions=9, radius=10.0)  # 5 242 880 faces
        big.apply_translation([0.0, 0.0, 2.0])
        out.append(("icosphere-5M", big))
    return out


def hydrostatics(path):
    m = trimesh.load(path, file_type="stl", process=False)
    # trimesh merges coincident vertices on load only when processing; weld
    # exactly so the cut is of one closed surface.
    m.merge_vertices(digits_vertex=None)
    assert m.is_watertight, path
    below = m.slice_plane(plane_origin=[0, 0, 0], plane_normal=[0, 0, -1], cap=True)
    section = m.section(plane_origin=[0, 0, 0], plane_normal=[0, 0, 1])
    planar, _ = section.to_2D(to_2D=np.eye(4))
    return {
        "volume_m3": float(below.volume),
        "center_of_buoyancy_m": [float(v) for v in below.center_mass],
        "A_wp_m2": float(planar.area),
        "faces": int(len(m.faces)),
    }


def main():
    out_dir = sys.argv[1]
    large = "--large" in sys.argv[2:]
    os.makedirs(out_dir, exist_ok=True)
    stated = {}
    for name, mesh in bodies(large):
        for kind, file_type in (("binary", "stl"), ("ascii", "stl_ascii")):
            # ASCII for the small box only: the text is 7 times the size.
            if kind == "ascii" and name != "box-trimmed":
                continue
            file = f"{name}-{kind}.stl"
            path = os.path.join(out_dir, file)
            mesh.export(path, file_type=file_type)
            stated[file] = hydrostatics(path)
    stated["_source"] = f"trimesh {trimesh.__version__}, scripts/trimesh_meshes.py"
    with open(os.path.join(out_dir, "trimesh.json"), "w") as f:
        json.dump(stated, f, indent=1)


if __name__ == "__main__":
    main()
