"""Writes the decimated Panda meshes of this directory, once, from the visual meshes of
example-robot-data 6.0.0 (PyPI; robots/panda_description/meshes/visual/*.dae, from Franka Emika's
franka_description, Apache-2.0: see LICENSE here).

    python -m venv /tmp/meshes && /tmp/meshes/bin/pip install example-robot-data==6.0.0 \
        trimesh==4.12.2 pycollada==0.9.3 fast-simplification==0.2.0
    /tmp/meshes/bin/python core/robots/meshes/panda/decimate.py

Each mesh keeps its link's frame (the URDF's visuals have no origin but the right finger's turn);
coincident vertices are merged, then quadric decimation brings it to about TRIANGLES[name]
triangles: enough for the links' silhouettes, small enough that a page with two or three arms
stays well under its 2 MB."""

import os
import sysconfig

import fast_simplification
import numpy as np
import trimesh

TRIANGLES = {"link0": 1200, "link1": 900, "link2": 900, "link3": 900, "link4": 900, "link5": 1000,
             "link6": 1000, "link7": 800, "hand": 800, "finger": 160}


def source_dir():
    """example-robot-data's files, installed under the environment's cmeel prefix."""
    return os.path.join(sysconfig.get_paths()["purelib"], "cmeel.prefix", "share", "example-robot-data", "robots",
                        "panda_description", "meshes", "visual")


def main():
    out = os.path.dirname(os.path.abspath(__file__))
    for name, target in TRIANGLES.items():
        mesh = trimesh.load(os.path.join(source_dir(), f"{name}.dae"), force="mesh")
        mesh.merge_vertices(digits_vertex=6)
        ratio = 1.0 - min(1.0, target / len(mesh.faces))
        points, faces = fast_simplification.simplify(np.asarray(mesh.vertices, dtype=np.float32),
                                                     np.asarray(mesh.faces), target_reduction=ratio)
        small = trimesh.Trimesh(points, faces, process=True)
        small.export(os.path.join(out, f"{name}.stl"))
        print(f"{name}: {len(mesh.faces)} -> {len(small.faces)} triangles")


if __name__ == "__main__":
    main()
