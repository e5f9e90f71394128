#!/usr/bin/env python3
"""The multibody corner of wishbone (issue 18, docs/multibody.md) built again
in Exudyn (https://github.com/jgerstmayr/EXUDYN, redundant coordinates with
Lagrange multipliers: a different formulation from wishbone's minimal
coordinates), as an independent engine for tests/multibody_exudyn.rs.

    python3 quarter_car.py INPUT.json [--bump] > OUTPUT.json

The corner, every number from INPUT.json (vehicle frame, SI):

- the sprung body on a vertical guide: a rigid body on a prismatic joint
  along z to the ground (heave only, no rotation);
- the lower and the upper arm: rigid bodies (mass, centre of mass, inertia
  about it in the vehicle frame at design, the products Ixy = ∫xy dm), each on
  a revolute joint to the body about its pivot axis front → rear;
- the upright (upright + spindle + wheel + tyre): a rigid body on spherical
  joints to the arms at the ball joints, and a distance constraint to the
  body for the tie rod (rack fixed);
- the spring: a spring-damper connector between its two 3-D points (body,
  arm) of the coil rate and free length; the damper: one of zero stiffness
  and the damper's coefficient between its two points;
- the tyre: a Cartesian spring-damper acting in z only at the wheel centre,
  k_t·(u − Δz_W) + c_t·(u̇ − Δż_W), through a Python force callback that gives
  the road height u(t) (a raised-cosine bump) — the "Python force
  callbacks" of issue 18's speed target;
- gravity on every part.

It computes the static equilibrium (Exudyn's static solver, Newton), the
undamped eigenfrequencies of Exudyn's linearisation there
(ComputeODE2Eigenvalues, projected onto the constraints' null space; it
agrees with wishbone without preload and not with it, 0.4 % low on the
passenger car's body mode: evidently it leaves out the geometric stiffness of
the preloaded constraints' forces), with a `free_vibration` entry in
the input the undamped frequencies of a small free vibration about the
equilibrium (Exudyn's time integration, which carries the constraint forces
in full: the finite-amplitude linearisation), and with --bump a time
response over the bump from rest (generalized-α at ρ∞ = 1, fixed step
`bump.step_s`), and prints JSON:

    {"exudyn_version",
     "static": {"body_displacement_m", "wheel_travel_m", "spring_length_m",
                "spring_force_n", "tire_force_n", "upright_balance_n",
                "arm_balance_n_nm": {"lca": [N, N·m], "uca": [...]},
                "joint_forces_n": {"lca_outer", "uca_outer", "lca_front",
                                   "lca_rear", "uca_front", "uca_rear",
                                   "tierod_n"}},
     "eigenvalues_hz": [...],
     "free_vibration": {"frequencies_hz", "uncorrected_hz", "fit_rms",
                        "step_s", "duration_s"},
     "bump": {"t_s", "body_displacement_m", "wheel_displacement_m",
              "tire_force_n", "step_s", "wall_s"}}

Input keys: "hardpoints" {name: [x, y, z]} (the scene's names less `_m`),
"spring_arm", "body_mass_kg", "parts" {"lower_arm", "upper_arm",
"upright": {"mass_kg", "com_m", "inertia_kg_m2": [Ixx, Iyy, Izz, Ixy, Ixz,
Iyz]}}, "spring" {"rate_n_per_m", "free_length_m"}, "damper_n_s_per_m",
"tire_rate_n_per_m", "tire_damping_n_s_per_m", "gravity_m_s2", optional
"free_vibration" {"load_n": [body, wheel], "duration_s", "step_s"} and
"bump" {"speed_m_s", "start_m", "length_m", "height_m", "duration_s",
"step_s", "output_dt_s"}.

Joint forces as wishbone gives them: the ball joints' force of the arm on
the upright, the revolute joint's force and moment (body on arm) split onto
the two pivots, the axial share halved, and the tie rod's tension.
"""

import json
import sys
import time

import numpy as np
import exudyn as exu
from exudyn.utilities import (
    LoadForceVector,
    MarkerBodyPosition,
    ObjectGround,
    RigidBodyInertia,
    SensorBody,
)


class Corner:
    """The Exudyn system and the indices of its parts."""

    def __init__(self, mbs, items, refs, joints, connectors, hp, sensors, loads, sc):
        self.mbs, self.items, self.refs, self.joints = mbs, items, refs, joints
        self.connectors, self.hp, self.sensors, self.loads, self.sc = connectors, hp, sensors, loads, sc


def tensor(six):
    """[Ixx, Iyy, Izz, Ixy, Ixz, Iyz] with Ixy = ∫xy dm → the inertia tensor."""
    ixx, iyy, izz, ixy, ixz, iyz = six
    return np.array([[ixx, -ixy, -ixz], [-ixy, iyy, -iyz], [-ixz, -iyz, izz]])


def build(data, bump):
    hp = {k: np.array(v, dtype=float) for k, v in data["hardpoints"].items()}
    g = data["gravity_m_s2"]
    gravity = [0.0, 0.0, -g]
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    ground = mbs.AddObject(ObjectGround())

    def body(part, name):
        com = np.array(part["com_m"], dtype=float)
        inertia = RigidBodyInertia(
            mass=part["mass_kg"],
            inertiaTensor=tensor(part["inertia_kg_m2"]),
            com=[0.0, 0.0, 0.0],
            inertiaTensorAtCOM=True,
        )
        return mbs.CreateRigidBody(
            name=name,
            referencePosition=com,
            inertia=inertia,
            gravity=gravity,
            nodeType=exu.NodeType.RotationEulerParameters,
        ), com

    # the sprung body: its inertia is immaterial (it cannot turn)
    sprung, sprung_ref = body(
        {
            "mass_kg": data["body_mass_kg"],
            "com_m": hp["spring_upper"].tolist(),
            "inertia_kg_m2": [1.0, 1.0, 1.0, 0.0, 0.0, 0.0],
        },
        "body",
    )
    mbs.CreatePrismaticJoint(
        itemNumbers=[ground, sprung],
        position=sprung_ref,
        axis=[0.0, 0.0, 1.0],
        useGlobalFrame=True,
    )
    parts = data["parts"]
    lower, lower_ref = body(parts["lower_arm"], "lower_arm")
    upper, upper_ref = body(parts["upper_arm"], "upper_arm")
    upright, upright_ref = body(parts["upright"], "upright")
    joints = {}
    for arm, item in [("lca", lower), ("uca", upper)]:
        front, rear = hp[arm + "_front"], hp[arm + "_rear"]
        joints[arm + "_pivot"] = mbs.CreateRevoluteJoint(
            itemNumbers=[sprung, item],
            position=front,
            axis=rear - front,
            useGlobalFrame=True,
        )
        joints[arm + "_outer"] = mbs.CreateSphericalJoint(
            itemNumbers=[item, upright],
            position=hp[arm + "_outer"],
            useGlobalFrame=True,
        )
    refs = {"body": sprung_ref, "lower": lower_ref, "upper": upper_ref, "upright": upright_ref}
    items = {"body": sprung, "lower": lower, "upper": upper, "upright": upright}

    def local(which, point):
        return (np.array(point) - refs[which]).tolist()

    joints["tierod"] = mbs.CreateDistanceConstraint(
        itemNumbers=[sprung, upright],
        localPosition0=local("body", hp["tierod_inner"]),
        localPosition1=local("upright", hp["tierod_outer"]),
    )
    arm = "lower" if data["spring_arm"] == "lower" else "upper"
    spring = data["spring"]
    connectors = {
        "spring": mbs.CreateSpringDamper(
            itemNumbers=[sprung, items[arm]],
            localPosition0=local("body", hp["spring_upper"]),
            localPosition1=local(arm, hp["spring_lower"]),
            referenceLength=spring["free_length_m"],
            stiffness=spring["rate_n_per_m"],
            damping=0.0,
        )
    }
    if data["damper_n_s_per_m"] > 0.0:
        connectors["damper"] = mbs.CreateSpringDamper(
            itemNumbers=[sprung, items[arm]],
            localPosition0=local("body", hp["damper_upper"]),
            localPosition1=local(arm, hp["damper_lower"]),
            stiffness=0.0,
            damping=data["damper_n_s_per_m"],
        )
    kt, ct = data["tire_rate_n_per_m"], data["tire_damping_n_s_per_m"]

    def road(t):
        """Height and rate of the raised-cosine bump under the wheel at t."""
        if bump is None:
            return 0.0, 0.0
        x = bump["speed_m_s"] * t
        s = (x - bump["start_m"]) / bump["length_m"]
        if s < 0.0 or s > 1.0:
            return 0.0, 0.0
        w = 2.0 * np.pi / bump["length_m"]
        return (
            0.5 * bump["height_m"] * (1.0 - np.cos(2.0 * np.pi * s)),
            0.5 * bump["height_m"] * w * bump["speed_m_s"] * np.sin(2.0 * np.pi * s),
        )

    def tyre(mbs, t, item, displacement, velocity, stiffness, damping, offset):
        u, ud = road(t)
        # the connector pulls marker 1 (the upright) by −f
        return [0.0, 0.0, kt * (displacement[2] - u) + ct * (velocity[2] - ud)]

    connectors["tyre"] = mbs.CreateCartesianSpringDamper(
        itemNumbers=[ground, upright],
        localPosition0=hp["wheel_center"].tolist(),
        localPosition1=local("upright", hp["wheel_center"]),
        stiffness=[0.0, 0.0, kt],
        damping=[0.0, 0.0, ct],
        # on a flat road Exudyn's own force law, the same k_t·Δz + c_t·Δż
        springForceUserFunction=tyre if bump is not None else 0,
    )
    # heave of the body and the wheel centre, recorded by Exudyn
    sensors = {
        "body": mbs.AddSensor(
            SensorBody(
                bodyNumber=sprung,
                localPosition=[0.0, 0.0, 0.0],
                outputVariableType=exu.OutputVariableType.Position,
                storeInternal=True,
            )
        ),
        "wheel": mbs.AddSensor(
            SensorBody(
                bodyNumber=upright,
                localPosition=local("upright", hp["wheel_center"]),
                outputVariableType=exu.OutputVariableType.Position,
                storeInternal=True,
            )
        ),
        "wheel_rate": mbs.AddSensor(
            SensorBody(
                bodyNumber=upright,
                localPosition=local("upright", hp["wheel_center"]),
                outputVariableType=exu.OutputVariableType.Velocity,
                storeInternal=True,
            )
        ),
    }
    # extra loads on the body and at the wheel centre, zero but to start
    # the free vibration
    loads = {
        "body": mbs.AddLoad(
            LoadForceVector(
                markerNumber=mbs.AddMarker(MarkerBodyPosition(bodyNumber=sprung, localPosition=[0.0, 0.0, 0.0])),
                loadVector=[0.0, 0.0, 0.0],
            )
        ),
        "wheel": mbs.AddLoad(
            LoadForceVector(
                markerNumber=mbs.AddMarker(
                    MarkerBodyPosition(bodyNumber=upright, localPosition=local("upright", hp["wheel_center"]))
                ),
                loadVector=[0.0, 0.0, 0.0],
            )
        ),
    }
    mbs.Assemble()
    corner = Corner(mbs, items, refs, joints, connectors, hp, sensors, loads, sc)
    corner.road = road
    return corner


def position(mbs, item, ref, point, configuration=exu.ConfigurationType.Current):
    """The current global position of the body point that was `point` at design."""
    return np.array(
        mbs.GetObjectOutputBody(
            item,
            exu.OutputVariableType.Position,
            localPosition=(np.array(point) - ref).tolist(),
            configuration=configuration,
        )
    )


def joint_forces(mbs, items, refs, joints, hp):
    def out(j, v):
        return np.array(mbs.GetObjectOutput(j, v))

    forces = {}
    for arm, item in [("lca", items["lower"]), ("uca", items["upper"])]:
        # spherical joint: Exudyn's Force, global, is the force on marker 1
        # (the upright) from marker 0 (the arm)
        forces[arm + "_outer"] = out(joints[arm + "_outer"], exu.OutputVariableType.Force)
        # revolute joint: force and moment on marker 1 (the arm, from the
        # body) in the joint frame J0 of marker 0, which is fixed in the body
        # (the body does not turn): J0's axes are the marker's local rotation
        j = mbs.GetObject(joints[arm + "_pivot"])
        rot = np.array(mbs.GetMarker(j["markerNumbers"][0])["localHT"])[:3, :3]
        f = rot @ out(joints[arm + "_pivot"], exu.OutputVariableType.ForceLocal)
        # TorqueLocal holds the multipliers (λ₁, λ₂) of the two rotation
        # constraints e_z1·e_x0 = 0, e_z1·e_y0 = 0: the moment on the arm is
        # λ₂·e_x0 − λ₁·e_y0 (checked by each arm's balance in main())
        lam = out(joints[arm + "_pivot"], exu.OutputVariableType.TorqueLocal)
        m = rot @ np.array([lam[1], -lam[0], 0.0])
        forces[arm + "_moment"] = m
        # split onto the pivots (the joint sits at the front pivot, which the
        # body translates with it): d × F_rear = M, axial share halved
        front = position(mbs, items["body"], refs["body"], hp[arm + "_front"])
        rear = position(mbs, items["body"], refs["body"], hp[arm + "_rear"])
        d = rear - front
        u = d / np.linalg.norm(d)
        f_rear = np.cross(m, d) / d.dot(d) + 0.5 * f.dot(u) * u
        forces[arm + "_front"] = f - f_rear
        forces[arm + "_rear"] = f_rear
    # the distance constraint's Force: the scalar multiplier, the force along
    # the rod; its sign is fixed against the upright's balance in main()
    forces["tierod_raw"] = out(joints["tierod"], exu.OutputVariableType.Force)
    return forces


def static_settings():
    settings = exu.SimulationSettings()
    settings.staticSolver.newton.relativeTolerance = 1e-12
    settings.staticSolver.newton.absoluteTolerance = 1e-10
    settings.staticSolver.newton.maxIterations = 100
    settings.staticSolver.numberOfLoadSteps = 1
    settings.staticSolver.verboseMode = 0
    settings.linearSolver.solverType = exu.LinearSolverType.EXUdense
    settings.solution.file.write = False
    return settings


def dynamic_settings(duration_s, step_s):
    """Generalized-α with ρ∞ = 1 (no numerical damping), fixed step."""
    settings = exu.SimulationSettings()
    settings.timeIntegration.endTime = duration_s
    settings.timeIntegration.numberOfSteps = int(round(duration_s / step_s))
    settings.timeIntegration.newton.relativeTolerance = 1e-10
    settings.timeIntegration.newton.absoluteTolerance = 1e-8
    settings.timeIntegration.generalizedAlpha.spectralRadius = 1.0
    settings.timeIntegration.verboseMode = 0
    settings.solution.file.write = False
    settings.solution.sensors.writePeriod = step_s
    settings.linearSolver.solverType = exu.LinearSolverType.EXUdense
    return settings


def statics(c, data):
    """The static equilibrium: displacements, spring, tyre, joint forces,
    and the balance of the upright and of each arm with them."""
    mbs, items, refs, hp = c.mbs, c.items, c.refs, c.hp
    if not mbs.SolveStatic(static_settings(), updateInitialValues=True):
        raise SystemExit("exudyn: the static solve did not converge")
    w0 = hp["wheel_center"]
    wc = position(mbs, items["upright"], refs["upright"], w0)
    su = position(mbs, items["body"], refs["body"], hp["spring_upper"])
    body_z = su[2] - hp["spring_upper"][2]
    arm = "lower" if data["spring_arm"] == "lower" else "upper"
    sl = position(mbs, items[arm], refs[arm], hp["spring_lower"])
    spring_len = float(np.linalg.norm(su - sl))
    spring = data["spring"]
    spring_force = spring["rate_n_per_m"] * (spring["free_length_m"] - spring_len)
    tire_force = data["tire_rate_n_per_m"] * (-(wc[2] - w0[2]))
    forces = joint_forces(mbs, items, refs, c.joints, hp)
    g = data["gravity_m_s2"]
    # the tie rod's tension: Exudyn's multiplier is ±τ; the sign is the one
    # that balances the upright (ball joints + tyre + weight − τ·ê = 0)
    ti = position(mbs, items["body"], refs["body"], hp["tierod_inner"])
    to = position(mbs, items["upright"], refs["upright"], hp["tierod_outer"])
    e = (to - ti) / np.linalg.norm(to - ti)
    rest = (
        forces["lca_outer"]
        + forces["uca_outer"]
        + np.array([0.0, 0.0, tire_force - data["parts"]["upright"]["mass_kg"] * g])
    )
    raw = float(np.atleast_1d(forces.pop("tierod_raw"))[0])
    tension = raw if abs(rest.dot(e) - raw) < abs(rest.dot(e) + raw) else -raw
    balance = float(np.linalg.norm(rest - tension * e))
    # each arm: the body's force and moment (about the front pivot), the
    # upright's (−ball joint), the spring's on its seat, the weight
    arm_balance = {}
    for name, key, part in [("lca", "lower", "lower_arm"), ("uca", "upper", "upper_arm")]:
        p = position(mbs, items["body"], refs["body"], hp[name + "_front"])
        b = position(mbs, items[key], refs[key], hp[name + "_outer"])
        com = position(mbs, items[key], refs[key], data["parts"][part]["com_m"])
        weight = np.array([0.0, 0.0, -data["parts"][part]["mass_kg"] * g])
        f = forces[name + "_front"] + forces[name + "_rear"] - forces[name + "_outer"] + weight
        m = forces.pop(name + "_moment") + np.cross(b - p, -forces[name + "_outer"]) + np.cross(com - p, weight)
        if key == arm:
            push = -spring_force * (su - sl) / spring_len
            f = f + push
            m = m + np.cross(sl - p, push)
        arm_balance[name] = [float(np.linalg.norm(f)), float(np.linalg.norm(m))]
    return {
        "body_displacement_m": float(body_z),
        "wheel_travel_m": float(wc[2] - w0[2] - body_z),
        "spring_length_m": spring_len,
        "spring_force_n": float(spring_force),
        "tire_force_n": float(tire_force),
        "upright_balance_n": balance,
        "arm_balance_n_nm": arm_balance,
        "joint_forces_n": dict({k: v.tolist() for k, v in forces.items()}, tierod_n=float(tension)),
    }


def heave(c, which, start):
    """A sensor's z record from `start` (the equilibrium's z): (t, Δz)."""
    d = np.array(c.mbs.GetSensorStoredData(c.sensors[which]))
    return d[:, 0], d[:, 3] - start


def eigenvalues_hz(c):
    """Exudyn's linearisation at the current (static) state projected onto
    the constraints' null space: the undamped frequencies, Hz."""
    eig = c.mbs.ComputeODE2Eigenvalues(
        static_settings(),
        useSparseSolver=False,
        ignoreAlgebraicEquations=False,
        convert2Frequencies=False,
        useAbsoluteValues=True,
    )
    values = np.sort(np.abs(np.array(eig[0], dtype=float)))
    return [float(np.sqrt(v) / (2.0 * np.pi)) for v in values if v > 1e-3]


def free_vibration_hz(data, guess_hz, settings):
    """The undamped frequencies of small free vibrations about the static
    equilibrium, Exudyn's time integration of the constrained equations
    (constraint forces and their geometric stiffness included): the corner
    without damping is held by extra loads on the body and the wheel
    centre, released, and the two frequencies fitted to its heave and the
    wheel's (a sum of two harmonics and a constant, least squares, the
    frequencies by scipy's least_squares from Exudyn's own eigenvalues)."""
    from scipy.optimize import least_squares

    undamped = dict(data, damper_n_s_per_m=0.0, tire_damping_n_s_per_m=0.0)
    c = build(undamped, None)
    mbs = c.mbs
    if not mbs.SolveStatic(static_settings(), updateInitialValues=False):
        raise SystemExit("exudyn: the static solve did not converge")
    z0 = {
        k: position(mbs, c.items[i], c.refs[i], p)[2]
        for k, i, p in [("body", "body", [*c.refs["body"]]), ("wheel", "upright", c.hp["wheel_center"])]
    }
    f = settings["load_n"]
    mbs.SetLoadParameter(c.loads["body"], "loadVector", [0.0, 0.0, f[0]])
    mbs.SetLoadParameter(c.loads["wheel"], "loadVector", [0.0, 0.0, f[1]])
    if not mbs.SolveStatic(static_settings(), updateInitialValues=True):
        raise SystemExit("exudyn: the static solve did not converge")
    mbs.SetLoadParameter(c.loads["body"], "loadVector", [0.0, 0.0, 0.0])
    mbs.SetLoadParameter(c.loads["wheel"], "loadVector", [0.0, 0.0, 0.0])
    if not mbs.SolveDynamic(dynamic_settings(settings["duration_s"], settings["step_s"])):
        raise SystemExit("exudyn: the free vibration run failed")
    t, zb = heave(c, "body", z0["body"])
    _, zw = heave(c, "wheel", z0["wheel"])

    def basis(w):
        cols = [np.ones_like(t)]
        for wk in w:
            cols += [np.cos(wk * t), np.sin(wk * t)]
        return np.stack(cols, axis=1)

    def residual(w):
        a = basis(w)
        r = []
        for y in (zb, zw):
            coef, *_ = np.linalg.lstsq(a, y, rcond=None)
            r.append((a @ coef - y) / np.max(np.abs(y)))
        return np.concatenate(r)

    w0 = 2.0 * np.pi * np.array(guess_hz[:2])
    fit = least_squares(residual, w0, x_scale=w0, xtol=1e-15, ftol=1e-15, gtol=1e-15)
    # the trapezoidal rule (generalized-α at ρ∞ = 1) lengthens the period:
    # a linear oscillator of ω runs at ω_h with tan(ω_h·h/2) = ω·h/2
    h = settings["step_s"]
    hz = sorted(float(2.0 / h * np.tan(w * h / 2.0) / (2.0 * np.pi)) for w in fit.x)
    return {
        "frequencies_hz": hz,
        "uncorrected_hz": sorted(float(w / (2.0 * np.pi)) for w in fit.x),
        "fit_rms": float(np.sqrt(np.mean(fit.fun**2))),
        "step_s": settings["step_s"],
        "duration_s": settings["duration_s"],
    }


def run_bump(data, bump):
    """The response over the bump from the static equilibrium, the tyre's
    road input through the Python callback; wall time of the solve."""
    c = build(data, bump)
    mbs = c.mbs
    if not mbs.SolveStatic(static_settings(), updateInitialValues=True):
        raise SystemExit("exudyn: the static solve did not converge")
    z0 = {
        "body": position(mbs, c.items["body"], c.refs["body"], c.refs["body"])[2],
        "wheel": position(mbs, c.items["upright"], c.refs["upright"], c.hp["wheel_center"])[2],
    }
    settings = dynamic_settings(bump["duration_s"], bump["step_s"])
    settings.solution.sensors.writePeriod = bump["output_dt_s"]
    started = time.perf_counter()
    ok = mbs.SolveDynamic(settings)
    wall = time.perf_counter() - started
    if not ok:
        raise SystemExit("exudyn: the bump run failed")
    t, zb = heave(c, "body", z0["body"])
    _, zw = heave(c, "wheel", z0["wheel"])
    _, vw = heave(c, "wheel_rate", 0.0)
    road = np.array([c.road(ti) for ti in t])
    u, ud = road[:, 0], road[:, 1]
    return {
        "t_s": t.tolist(),
        "body_displacement_m": zb.tolist(),
        "wheel_displacement_m": zw.tolist(),
        # the tyre force less its static load, compression +
        "tire_force_n": (data["tire_rate_n_per_m"] * (u - zw) + data["tire_damping_n_s_per_m"] * (ud - vw)).tolist(),
        "step_s": bump["step_s"],
        "wall_s": wall,
    }


def main():
    args = sys.argv[1:]
    with open(args[0]) as f:
        data = json.load(f)
    c = build(data, None)
    doc = {"exudyn_version": exu.__version__, "static": statics(c, data)}
    doc["eigenvalues_hz"] = eigenvalues_hz(c)
    if "free_vibration" in data:
        doc["free_vibration"] = free_vibration_hz(data, doc["eigenvalues_hz"], data["free_vibration"])
    if "--bump" in args:
        doc["bump"] = run_bump(data, data["bump"])
    json.dump(doc, sys.stdout, indent=1)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
