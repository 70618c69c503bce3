#!/usr/bin/env python3
"""Writes hostile seed inputs for the fuzz harnesses (scripts/fuzz): one file per class of input
that once crashed, hung or silently misled rnsplan (tests/hostile/ holds the tests of each), so
that the fuzzers mutate from the edges of the input limits and not only from valid missions.

Usage: hostile_seeds.py MISSION_SEED_DIR URDF_SEED_DIR   (standard library only)
"""
import json
import pathlib
import sys

MISSION = {
    "rnsplan": 1,
    "name": "seed",
    "robot": {"urdf": "../robots/servicer7/servicer7.urdf", "reaction_wheels": ["rw1", "rw2", "rw3"],
              "padding_m": 0.01},
    "start": {"joints": {"arm_j2": 0.2}},
    "environment": [{"name": "box", "box": [1, 1, 1], "pose": {"xyz": [3, 0, 1]}}],
    "tasks": [{"name": "t", "goal": {"joints": {"arm_j1": 0.3}}}],
    "output": {"dt": 0.01},
}


def mission(**edits):
    m = json.loads(json.dumps(MISSION))
    for path, value in edits.items():
        node = m
        keys = path.split("__")
        for k in keys[:-1]:
            node = node[int(k)] if isinstance(node, list) else node.setdefault(k, {})
        node[keys[-1]] = value
    return json.dumps(m)


def missions():
    base = json.dumps(MISSION)
    yield "deep-nesting", '{"rnsplan": 1, "x": ' + "[" * 70000 + "]" * 70000 + "}"
    yield "number-1e400", base.replace('"dt": 0.01', '"dt": 1e400')
    yield "nan-literal", base.replace('"padding_m": 0.01', '"padding_m": NaN')
    yield "bom", "\ufeff" + base
    yield "trailing-nul", base + "\0"
    yield "duplicate-key", base.replace('"name": "seed"', '"name": "seed", "name": "again"')
    yield "padding-1e-300", mission(robot__padding_m=1e-300)
    yield "dt-1e-300", mission(output__dt=1e-300)
    yield "acceleration-1e-300", mission(limits__joint_acceleration_rad_s2=1e-300)
    yield "velocity-scale-1e-300", mission(limits__joint_velocity_scale=1e-300)
    yield "box-1e160", mission(environment__0__box=[1e160, 1, 1])
    yield "time-limit-huge", mission(planner__time_limit_s=1e300, planner__max_propagations=10**15)
    tasks = [{"name": f"t{i}", "goal": {"joints": {"arm_j1": 0.05 * (i % 2)}}} for i in range(1000)]
    yield "thousand-tasks", mission(tasks=tasks)
    obstacles = [{"name": f"o{i}", "sphere": 0.01, "pose": {"xyz": [5 + i, 0, 0]}} for i in range(2000)]
    yield "many-obstacles", mission(environment=obstacles)


def link(name, inertial="", collision=""):
    return f'<link name="{name}">{inertial}{collision}</link>'


def inertial(mass="1"):
    return (f'<inertial><mass value="{mass}"/>'
            '<inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>')


def joint(name, parent, child, origin="0 0 0.1", kind="revolute"):
    return (f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="{origin}"/><axis xyz="0 0 1"/>'
            '<limit lower="-1" upper="1" effort="10" velocity="1"/></joint>')


def robot(*parts):
    return '<?xml version="1.0"?>\n<robot name="seed">' + "".join(parts) + "</robot>\n"


def two_links(child_inertial=inertial(), child_collision="", origin="0 0 0.1"):
    return robot(link("base", inertial("100")), link("arm", child_inertial, child_collision),
                 joint("j", "base", "arm", origin))


def urdfs():
    yield "mass-nan", two_links(child_inertial=inertial("nan"))
    yield "mass-word", two_links(child_inertial=inertial("heavy"))
    yield "box-nan", two_links(child_collision='<collision><geometry><box size="nan 1 1"/></geometry></collision>')
    yield "cylinder-inf", two_links(
        child_collision='<collision><geometry><cylinder radius="inf" length="1"/></geometry></collision>')
    yield "empty-geometry", two_links(child_collision="<collision><geometry/></collision>")
    yield "mesh-scale-zero", two_links(
        child_collision='<collision><geometry><mesh filename="x.stl" scale="0 0 0"/></geometry></collision>')
    yield "origin-1e300", two_links(origin="1e300 0 0")
    chain = [link("base", inertial("100"))]
    for i in range(1100):
        chain += [link(f"l{i}", inertial()), joint(f"j{i}", "base" if i == 0 else f"l{i - 1}", f"l{i}")]
    yield "long-chain", robot(*chain)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    for folder, seeds, suffix in ((sys.argv[1], missions(), ".json"), (sys.argv[2], urdfs(), ".urdf")):
        out = pathlib.Path(folder)
        out.mkdir(parents=True, exist_ok=True)
        for name, text in seeds:
            (out / f"hostile-{name}{suffix}").write_bytes(text.encode("utf-8", "surrogatepass"))


if __name__ == "__main__":
    main()
