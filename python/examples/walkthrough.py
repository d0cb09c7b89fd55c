"""A researcher's walk-through of the package, as the book shows it: each step's code, run, with
its printed output beneath (the book's page is this script's output: ``python
python/examples/walkthrough.py --markdown docs/src/results/walkthrough.md``, by docs/regenerate;
``python/tests/test_walkthrough.py`` runs it and compares).

Needs example-robot-data (for the UR5 of step 3). Numbers are printed to 6 digits, differences
as orders of magnitude, so the page is the same on every machine."""

import argparse
import contextlib
import io
import textwrap

STEPS = [
    (
        "One motion in three algebras",
        "The same pose as a dual quaternion, a CGA motor and a PGA motor, each in its own "
        "coefficients; the isomorphism maps them onto each other.",
        """
import numpy as np
import cdts
from cdts import cga, dq, pga

pose = np.eye(4)
pose[:3, :3] = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]      # 90° about z
pose[:3, 3] = [0.3, -0.1, 0.5]
x, m, p = dq.DQ.from_pose(pose), cga.Motor.from_pose(pose), pga.Motor.from_pose(pose)
show = lambda v: (v.round(6) + 0.0).tolist()               # 6 digits, no -0
print("DQ  ", show(dq.vec8(x)))
print("CGA ", show(m.coefficients), cga.Motor.basis())
print("PGA ", show(p.coefficients), pga.Motor.basis())
print("CGA -> DQ equal:", np.abs(m.to_dq().vec8() - x.vec8()).max() < 1e-15)
""",
    ),
    (
        "Products and logs, compared",
        "Compose two motions in each algebra's own product and take each algebra's log: the "
        "products agree through the isomorphism to rounding; the logs are one generator in two "
        "conventions: CGA's bivector `B` of `M = exp(-½B)` is twice DQ Robotics' log, its blades "
        "`e12 e13 e23` the quaternion units `k -j i` (the book's conventions).",
        """
rng = np.random.default_rng(7)
g, h = rng.uniform(-1, 1, 6), rng.uniform(-1, 1, 6)
a, b = cga.Motor.exp(g), cga.Motor.exp(h)
products = {
    "dq": (a.to_dq() * b.to_dq()).vec8(),
    "cga": (a * b).to_dq().vec8(),
    "pga": (a.to_pga() * b.to_pga()).to_dq().vec8(),
}
for name, v in products.items():
    print(f"{name}: |product - DQ's| = {np.abs(v - products['dq']).max():.0e}")
l = dq.vec6(dq.log(a.to_dq()))
print("DQ log                   ", show(l), "[i, j, k, Ei, Ej, Ek]")
print("CGA log                  ", show(a.log()), cga.Motor.generator_basis())
print("2 DQ log, in CGA's blades", show(2 * l[[2, 1, 0, 3, 4, 5]] * [1, -1, 1, 1, 1, 1]))
""",
    ),
    (
        "Two different arms",
        "A Panda and a UR5 (example-robot-data's URDF), each at its own base: one cooperative "
        "dual-task space over their 13 joints, with the twist Jacobians in Pinocchio's frames.",
        """
import site
robots = site.getsitepackages()[0] + "/cmeel.prefix/share/example-robot-data/robots"
panda = cdts.Chain.panda(algebra="dq", base=(np.array([0.0, 0.4, 0.0]), np.array([1.0, 0, 0, 0])))
ur5 = cdts.Chain.from_urdf(robots + "/ur_description/urdf/ur5_robot.urdf", "tool0", algebra="dq",
                           base=(np.array([0.0, -0.4, 0.0]), np.array([0.0, 0, 0, 1])))   # facing the Panda
arm = cdts.DualArm(panda, ur5)
print(arm, arm.joint_names[6:9])
s = arm.evaluate(np.r_[0, -0.5, 0, -2.0, 0, 1.6, 0.8, 0, -1.2, 1.4, -1.8, -1.6, 0], frame="LOCAL_WORLD_ALIGNED")
print("Jr", s.Jr.shape, "Ja_twist", s.Ja_twist.shape)
print("distance between the hands:", round(float(np.linalg.norm(s.Tr[:3, 3])), 6), "m")
""",
    ),
    (
        "A task, solved",
        "The absolute frame at a point and the hands 10 cm apart (eq. 21 in DQ's own terms: the "
        "end effectors' translations), by Levenberg-Marquardt from that configuration.",
        """
q0 = np.r_[0, -0.5, 0, -2.0, 0, 1.6, 0.8, 0, -1.2, 1.4, -1.8, -1.6, 0]
tasks = [cdts.Task.position("Ma", [0.1, 0.0, 0.45]), cdts.Task.distance(0.1)]
r = cdts.solve(arm, tasks, q0, method="levenberg_marquardt")
t = arm.evaluate(r["q"])
print(r["status"], "after", r["iterations"], "iterations; residual", f"{r['residual_norm']:.0e}")
print("absolute frame at", t.Ta[:3, 3].round(6), "; hands", round(float(np.linalg.norm(t.Tr[:3, 3])), 6), "m apart")
""",
    ),
]


def run():
    """Each step's title, text, code and printed output, in one namespace."""
    namespace, out = {}, []
    for title, text, code in STEPS:
        code = textwrap.dedent(code).strip()
        printed = io.StringIO()
        with contextlib.redirect_stdout(printed):
            exec(compile(code, title, "exec"), namespace)
        out.append((title, text, code, printed.getvalue().rstrip()))
    return out


def markdown(steps):
    lines = ["<!-- Written by python/examples/walkthrough.py (docs/regenerate): edit the script, not this page. -->", ""]
    for title, text, code, printed in steps:
        lines += [f"### {title}", "", text, "", "```python", code, "```", "", "```text", printed, "```", ""]
    return "\n".join(lines)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--markdown", help="write the book's page here (default: print it)")
    args = parser.parse_args()
    page = markdown(run())
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(page)
    else:
        print(page)
