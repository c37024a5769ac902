# The dem-bench packing in YADE 2023.02a (Debian "yade"), timed the same way:
#   yade -j<threads> -n -x bench/solver/yade_bench.py <packing.json>
# The packing file is written by dem-bench: clumps (member centres and radii), their velocities and
# angular momenta, the box walls, materials, time step, steps to time. Hertz-Mindlin as in
# research/contact-laws.md section 1 (Ip2_FrictMat_FrictMat_MindlinPhys, Law2_ScGeom_MindlinPhys_Mindlin,
# walls with hertzian=True), no contact damping, NewtonIntegrator without numerical damping.
# Prints one line "YADE_RESULT steps seconds spheres contacts".
# With "chunks" in the packing file (dem-bench --paired) it times the steps in that many chunks
# instead, each when a line "run" arrives on its standard input, and answers each with
# "YADE_CHUNK steps seconds spheres contacts"; "YADE_READY spheres" says the warm-up is done.
import json
import math
import sys
import time

from yade import *
from yade import utils

data = json.load(open(sys.argv[1]))


def material(m):
    return O.materials.append(FrictMat(young=m["young"], poisson=m["poisson"], density=m["density"],
                                       frictionAngle=math.atan(m["friction"])))


ballast = material(data["ballast"])
steel = material(data["steel"])
box = data["box"]
for axis, at, sense in ((0, 0.0, 1), (0, box[0], -1), (1, 0.0, 1), (1, box[1], -1), (2, 0.0, 1)):
    centre = [0.0, 0.0, 0.0]
    centre[axis] = at
    O.bodies.append(utils.wall(centre, axis=axis, sense=sense, material=steel))
spheres = 0
for clump, v, l in zip(data["clumps"], data["velocity"], data["angular_momentum"]):
    members = [utils.sphere(m[:3], m[3], material=ballast) for m in clump]
    spheres += len(members)
    cid, _ = O.bodies.appendClumped(members)
    s = O.bodies[cid].state
    s.vel = Vector3(*v)
    s.angMom = Vector3(*l)

O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom(hertzian=True)],
                    [Ip2_FrictMat_FrictMat_MindlinPhys()], [Law2_ScGeom_MindlinPhys_Mindlin()]),
    NewtonIntegrator(gravity=tuple(data["gravity"]), damping=0.0),
]
O.dt = data["dt"]
O.run(data["warmup"], True)
chunks = data.get("chunks", 0)
if chunks:
    print("YADE_READY", spheres, flush=True)
    chunk = data["steps"] // chunks
    while sys.stdin.readline().strip() == "run":
        t0 = time.perf_counter()
        O.run(chunk, True)
        elapsed = time.perf_counter() - t0
        print("YADE_CHUNK", chunk, elapsed, spheres, O.interactions.countReal(), flush=True)
else:
    t0 = time.time()
    O.run(data["steps"], True)
    elapsed = time.time() - t0
    print("YADE_RESULT", data["steps"], elapsed, spheres, O.interactions.countReal(), flush=True)
