#!/usr/bin/env python3
"""Issue 18's speed target, measured: `wishbone simulate --model multibody`
of a 2 s bump event (the whole process) against the same 2 s in Exudyn with
the tyre's road input as a Python force callback (tests/exudyn/quarter_car.py,
the whole process and the solve alone), on the corner of
tests/multibody_exudyn.rs (scenes/passenger_car.toml with explicit arms and
upright, a 2500 N·s/m damper, a 100 N·s/m tyre damping). Not a test: timings
depend on the machine. docs/multibody.md §10.1 records one run.

    python3 tests/exudyn/bench.py [WISHBONE_BINARY] [--repeat N]

WISHBONE_BINARY defaults to target/release/wishbone; run it with the Python
that has exudyn and scipy (e.g. .ci/run's venv). Exudyn runs at steps of
0.2, 0.1 and 0.05 ms (its bump response within 6e-5, 1.5e-5 and 4e-6 of the peaks of
wishbone's, which integrates to rtol 1e-9); each timing is the least of
--repeat runs (default 5).
"""

import json
import os
import subprocess
import sys
import tempfile
import time
import tomllib

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(ROOT, "scenes", "passenger_car.toml")
PARTS = {
    "lower_arm": "{mass_kg=3.2,com_m=[0.01,0.58,0.145],inertia_kg_m2=[0.05,0.03,0.07,0.004,-0.002,0.001]}",
    "upper_arm": "{mass_kg=2.1,com_m=[-0.02,0.57,0.495],inertia_kg_m2=[0.03,0.015,0.04,-0.003,0.001,0.002]}",
    "upright": "{mass_kg=40.0,com_m=[0.0,0.76,0.316],inertia_kg_m2=[1.2,2.0,1.2,0.05,0.02,-0.03]}",
}
DAMPER, TYRE_DAMPING = 2500.0, 100.0
BUMP = {"speed_kmh": 30.0, "start_m": 2.0, "length_m": 0.5, "height_m": 0.04, "duration_s": 2.0}


def sets():
    s = [f"multibody.{k}={v}" for k, v in PARTS.items()]
    s += [
        f'damping={{model="damper",coefficient_n_s_per_m={DAMPER}}}',
        f"quarter_car.tire_damping_n_s_per_m={TYRE_DAMPING}",
        'simulation.integrator="auto"',
    ]
    return [a for x in s for a in ("--set", x)]


def part(inline):
    return tomllib.loads("p = " + inline)["p"]


def engine_input(wishbone):
    def run(*args):
        out = subprocess.run([wishbone, *args, *sets()], check=True, capture_output=True)
        return json.loads(out.stdout)

    loads = run("loads", SCENE, "--json")
    modes = run("modes", SCENE, "--json", "--model", "multibody")
    with open(SCENE, "rb") as f:
        t = tomllib.load(f)
    hp = {k[:-2]: v for k, v in t["hardpoints"].items() if k.endswith("_m") and isinstance(v, list)}
    eq = loads["multibody"]["static_equilibrium"]
    b = BUMP
    return {
        "hardpoints": hp,
        "spring_arm": t["hardpoints"].get("spring_arm", "lower"),
        "body_mass_kg": t["multibody"]["body_mass_kg"],
        "parts": {k: part(v) for k, v in PARTS.items()},
        "spring": {
            "rate_n_per_m": modes["suspension"]["spring_rate_n_per_m"],
            "free_length_m": eq["spring_free_length_m"],
        },
        "damper_n_s_per_m": DAMPER,
        "tire_rate_n_per_m": modes["suspension"]["tire_rate_n_per_m"],
        "tire_damping_n_s_per_m": TYRE_DAMPING,
        "gravity_m_s2": t["vehicle"].get("gravity_m_s2", 9.81),
        "bump": {
            "speed_m_s": b["speed_kmh"] / 3.6,
            "start_m": b["start_m"],
            "length_m": b["length_m"],
            "height_m": b["height_m"],
            "duration_s": b["duration_s"],
            "step_s": 2e-4,
            "output_dt_s": 1e-3,
        },
    }


def timed(cmd, repeat):
    best, out = float("inf"), None
    for _ in range(repeat):
        started = time.perf_counter()
        out = subprocess.run(cmd, check=True, capture_output=True)
        best = min(best, time.perf_counter() - started)
    return best, out.stdout


def main():
    args = sys.argv[1:]
    repeat = 5
    if "--repeat" in args:
        i = args.index("--repeat")
        repeat = int(args[i + 1])
        del args[i : i + 2]
    wishbone = args[0] if args else os.path.join(ROOT, "target", "release", "wishbone")
    b = BUMP
    road = f'road={{profile="bump",length_m={b["length_m"]},height_m={b["height_m"]},start_m={b["start_m"]}}}'
    with tempfile.TemporaryDirectory() as d:
        csv = os.path.join(d, "bump.csv")
        ours, _ = timed(
            [wishbone, "simulate", SCENE, "--model", "multibody", "--speed-kmh", str(b["speed_kmh"]),
             "--duration-s", str(b["duration_s"]), "--set", road, "--set", "simulation.output_hz=1000.0",
             *sets(), "--csv", csv],
            repeat,
        )
        with open(csv) as f:
            lines = [line.strip() for line in f if not line.startswith("#")]
        header = lines[0].split(",")
        rows = [line.split(",") for line in lines[1:]]
        col = header.index("wheel_displacement_m")
        wheel = [float(r[col]) for r in rows]
        data = engine_input(wishbone)
        script = os.path.join(ROOT, "tests", "exudyn", "quarter_car.py")
        report = {"wishbone_process_s": ours, "exudyn": []}
        for step in (2e-4, 1e-4, 5e-5):
            data["bump"]["step_s"] = step
            path = os.path.join(d, f"in_{step}.json")
            with open(path, "w") as f:
                json.dump(data, f)
            whole, stdout = timed([sys.executable, "-W", "ignore", script, path, "--bump"], repeat)
            # the process also solves the statics and the eigenvalues: a few ms
            res = json.loads(stdout)["bump"]
            peak = max(abs(x) for x in wheel)
            diff = max(abs(x - y) for x, y in zip(wheel, res["wheel_displacement_m"]))
            report["exudyn"].append(
                {
                    "step_s": step,
                    "process_s": whole,
                    "solve_s": res["wall_s"],
                    "wheel_difference_of_peak": diff / peak,
                    "process_ratio": whole / ours,
                    "solve_ratio": res["wall_s"] / ours,
                }
            )
    json.dump(report, sys.stdout, indent=1)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
