#!/usr/bin/env python3
"""MuJoCo peer of egress's default multibody run, for a side-by-side stepping-speed benchmark.

Reads the settled egress assembly (``assembly.json``, written by
``cargo run --release --example export_assembly``), builds an MJCF model of it, and times
``mujoco.mj_step`` for 0.5 s of simulated time at dt = 1e-4 s (5000 steps), best of 5 runs.
Model compilation and reset are outside the timed region. Prints one JSON object on stdout.

Model (see README.md for what is and is not comparable):
  * world frame = egress's seat frame (ATB: x forward, y right, z down); gravity as exported;
  * 15 bodies in egress's joint tree, each body frame at its C.G. in its settled pose; the root (LT)
    has a free joint, the others ball or hinge joints at egress's joint points, with egress's linear
    viscous joint damping (its springs' linear terms are zero; stops and cubic terms are not modelled);
  * mass and principal inertias via ``<inertial diaginertia quat>`` (principal-axes frame);
  * egress's contact ellipsoids as ellipsoid geoms; egress's seat planes as plane geoms in the world
    body (the seat does NOT move: stationary seat under 1 g; egress's benchmark runs the ejection pulse);
  * contacts only for egress's allocations, as explicit ``<pair>``s (31 plane-ellipsoid, 25
    ellipsoid-ellipsoid) with egress's friction coefficients; all other MuJoCo contact defaults;
  * the three belts as spatial tendons through sites, tension-only: ``spring`` (default) is a
    deadband spring (``springlength="0 L"``, L = reference length + slack, stiffness = egress's
    secant stiffness at 5 % strain); ``limit`` is a tendon length limit ``range="0 L"`` (a
    unilateral soft constraint with MuJoCo's default solref/solimp);
  * ``timestep=1e-4``, every other option (integrator, solver, iterations, tolerance) MuJoCo's default.
"""

import argparse
import json
import math
import os
import platform
import sys
import time

import mujoco
import numpy as np


def qmul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array([
        w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
        w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
        w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
    ])


def qconj(q):
    return np.array([q[0], -q[1], -q[2], -q[3]])


def qrot(q, v):
    p = np.array([0.0, *v])
    return qmul(qmul(q, p), qconj(q))[1:]


def q_z_to(n):
    """Unit quaternion rotating +z onto the unit vector n."""
    z = np.array([0.0, 0.0, 1.0])
    n = np.asarray(n, float) / np.linalg.norm(n)
    c = float(np.dot(z, n))
    if c < -1.0 + 1e-12:
        return np.array([0.0, 1.0, 0.0, 0.0])
    axis = np.cross(z, n)
    q = np.array([1.0 + c, *axis])
    return q / np.linalg.norm(q)


def f(v):
    return " ".join(repr(float(x)) for x in v)


def safe(name):
    return "".join(ch if ch.isalnum() else "_" for ch in name)


def build_mjcf(a, belt_mode):
    bodies = {b["name"]: b for b in a["bodies"]}
    root = a["bodies"][0]["name"]
    joint_of_child = {j["child"]: j for j in a["joints"]}
    children = {}
    for j in a["joints"]:
        children.setdefault(j["parent"], []).append(j["child"])
    # Belt sites grouped by body.
    body_sites = {}
    world_sites = []
    tendons = []
    for bi, belt in enumerate(a["belts"]):
        names = []
        for pi, p in enumerate(belt["points"]):
            sname = f"belt{bi}_p{pi}"
            names.append(sname)
            if "seat_anchor" in p:
                world_sites.append((sname, p["point"]))
            else:
                body_sites.setdefault(p["body"], []).append((sname, p["point"]))
        tendons.append((belt, names))

    out = []
    w = out.append
    w(f'<mujoco model="egress_{safe(a["occupant"])}_{safe(a["seat"])}">')
    w(f'  <option timestep="{a["dt_s"]!r}" gravity="{f(a["gravity"])}"/>')
    w('  <worldbody>')
    for i, p in enumerate(a["seat_planes"]):
        w(f'    <geom name="plane{i}" type="plane" size="1 1 0.05" pos="{f(p["point"])}" '
          f'quat="{f(q_z_to(p["normal"]))}" contype="0" conaffinity="0"/>')
    for sname, pt in world_sites:
        w(f'    <site name="{sname}" pos="{f(pt)}" size="0.005"/>')

    def emit(name, parent, depth):
        b = bodies[name]
        ind = "  " * depth
        pos = np.array(b["position"], float)
        quat = np.array(b["orientation"], float)
        if parent is None:
            rel_pos, rel_quat = pos, quat
        else:
            pb = bodies[parent]
            pq = np.array(pb["orientation"], float)
            rel_pos = qrot(qconj(pq), pos - np.array(pb["position"], float))
            rel_quat = qmul(qconj(pq), quat)
        w(f'{ind}<body name="{name}" pos="{f(rel_pos)}" quat="{f(rel_quat)}">')
        w(f'{ind}  <inertial pos="0 0 0" quat="{f(b["principal_axes"])}" mass="{b["mass"]!r}" '
          f'diaginertia="{f(b["principal_inertia"])}"/>')
        if parent is None:
            w(f'{ind}  <freejoint name="root"/>')
        else:
            j = joint_of_child[name]
            damping = (j.get("resistance") or {}).get("viscous", 0.0)
            if j["kind"]["type"] == "Ball":
                w(f'{ind}  <joint name="{safe(j["name"])}" type="ball" pos="{f(j["point_in_child"])}" '
                  f'damping="{damping!r}"/>')
            else:
                # Hinge axis: joint frame -> parent frame -> world -> child frame (the joint frames
                # coincide in the exported, settled posture).
                pq = np.array(bodies[parent]["orientation"], float)
                ax_world = qrot(pq, qrot(np.array(j["frame_in_parent"], float), j["kind"]["axis"]))
                ax_child = qrot(qconj(quat), ax_world)
                w(f'{ind}  <joint name="{safe(j["name"])}" type="hinge" pos="{f(j["point_in_child"])}" '
                  f'axis="{f(ax_child)}" damping="{damping!r}"/>')
        for k, e in enumerate(b["ellipsoids"]):
            w(f'{ind}  <geom name="{name}_e{k}" type="ellipsoid" size="{f(e["semi_axes"])}" '
              f'pos="{f(e["centre"])}" quat="{f(e["rotation"])}" contype="0" conaffinity="0" mass="0"/>')
        for sname, pt in body_sites.get(name, []):
            w(f'{ind}  <site name="{sname}" pos="{f(pt)}" size="0.005"/>')
        for c in children.get(name, []):
            emit(c, name, depth + 1)
        w(f'{ind}</body>')

    emit(root, None, 2)
    w('  </worldbody>')

    plane_idx = {p["name"]: i for i, p in enumerate(a["seat_planes"])}
    w('  <contact>')
    for c in a["plane_contacts"]:
        mu = c["mu"]
        w(f'    <pair geom1="plane{plane_idx[c["plane"]]}" geom2="{c["body"]}_e{c["ellipsoid"]}" '
          f'friction="{mu!r} {mu!r} 0.005 0.0001 0.0001"/>')
    for c in a["ellipsoid_contacts"]:
        mu = c["mu"]
        w(f'    <pair geom1="{c["body_a"]}_e{c["ellipsoid_a"]}" geom2="{c["body_b"]}_e{c["ellipsoid_b"]}" '
          f'friction="{mu!r} {mu!r} 0.005 0.0001 0.0001"/>')
    w('  </contact>')

    w('  <tendon>')
    for belt, names in tendons:
        L = belt["reference_length"] + belt["slack"]
        if belt_mode == "spring":
            k = belt["secant_stiffness_n_per_m_at_5pct"]
            attrs = f'stiffness="{k!r}" springlength="0 {L!r}"'
        else:
            attrs = f'limited="true" range="0 {L!r}"'
        w(f'    <spatial name="{safe(belt["name"])}" {attrs} width="0.005">')
        for s in names:
            w(f'      <site site="{s}"/>')
        w('    </spatial>')
    w('  </tendon>')
    w('</mujoco>')
    return "\n".join(out)


def run_once(m, d, steps, stats=False):
    mujoco.mj_resetData(m, d)
    mujoco.mj_forward(m, d)
    step = mujoco.mj_step
    ncon = 0
    if stats:
        for _ in range(steps):
            step(m, d)
            ncon += d.ncon
        return ncon / steps
    t0 = time.perf_counter()
    for _ in range(steps):
        step(m, d)
    return time.perf_counter() - t0


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--assembly", default=os.path.join(here, "assembly.json"))
    ap.add_argument("--belt", choices=["spring", "limit"], default="spring")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--write-xml", default=None, help="also write the MJCF here")
    args = ap.parse_args()

    with open(args.assembly) as fh:
        a = json.load(fh)
    xml = build_mjcf(a, args.belt)
    if args.write_xml:
        with open(args.write_xml, "w") as fh:
            fh.write(xml + "\n")
    m = mujoco.MjModel.from_xml_string(xml)
    d = mujoco.MjData(m)
    steps = int(round(a["duration_s"] / m.opt.timestep))

    # Untimed run: sanity (finite state, contact count, belt lengths) and warm-up.
    mean_ncon = run_once(m, d, steps, stats=True)
    finite = bool(np.all(np.isfinite(d.qpos)))
    root_disp = float(np.linalg.norm(d.qpos[:3] - m.qpos0[:3]))
    mujoco.mj_resetData(m, d)
    mujoco.mj_forward(m, d)
    ten0 = [float(x) for x in d.ten_length]

    times = [run_once(m, d, steps) for _ in range(args.runs)]
    best = min(times)
    res = {
        "engine": "MuJoCo",
        "mujoco_version": mujoco.__version__,
        "python": platform.python_version(),
        "belt_mode": args.belt,
        "nbody": m.nbody - 1,
        "njnt": m.njnt,
        "nv": m.nv,
        "ngeom": m.ngeom,
        "npair": m.npair,
        "ntendon": m.ntendon,
        "timestep_s": m.opt.timestep,
        "integrator": mujoco.mjtIntegrator(m.opt.integrator).name,
        "solver": mujoco.mjtSolver(m.opt.solver).name,
        "cone": mujoco.mjtCone(m.opt.cone).name,
        "steps": steps,
        "runs": args.runs,
        "run_times_s": times,
        "best_total_s": best,
        "best_us_per_step": best / steps * 1e6,
        "mean_active_contacts": mean_ncon,
        "state_finite_after_run": finite,
        "root_displacement_m": root_disp,
        "initial_tendon_lengths_m": ten0,
        "belt_lengths_L_m": [b["reference_length"] + b["slack"] for b in a["belts"]],
    }
    print(json.dumps(res, indent=2))
    return 0 if finite else 1


if __name__ == "__main__":
    sys.exit(main())
