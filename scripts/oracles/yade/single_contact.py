# Single-contact reference histories from YADE 2023.02a (Debian package "yade") for the contact-law
# oracle tests in tests/solver/laws/. Each case moves one or two bodies through a prescribed or
# free (leap-frog) motion and records, every step, what YADE's geometry saw and what its law returned.
#
#   yade -n -x scripts/oracles/yade/single_contact.py tests/solver/laws/data
#
# writes <out>/<case>.csv (one row per step) and <out>/cases.json (set-up and YADE's pair constants).
# The recorder runs after InteractionLoop, so a row holds the geometry and forces of that step; the
# velocities for the next step are set before NewtonIntegrator moves the bodies (x += v dt).
import json
import math
import os
import sys

import yade
import yade.config

OUT = sys.argv[1] if len(sys.argv) > 1 else "."
DT = 2.5e-6  # s, kinematic cases; the regression cases use YADE's own 0.8 PWaveTimeStep
R = 0.007  # m, the paper's clump spheres are of this order
VN = 0.1   # m/s, normal approach speed: 0.25 um per step


def alpha_of_beta(beta):
    # Suhr's material takes the cone angle; the paper quotes beta = (1 - sin a)/sin a.
    return math.asin(1.0 / (1.0 + beta))


# Materials of the paper's Table 1 (CDM sets), its HM comparison set and two stress-dependent variants.
MATERIALS = {
    "calcite": dict(cdm=True, young=60e9, poisson=0.2, density=2822.2, mu=0.45, sigma_max=600e6, beta=0.0154, c1=0.0, c2=0.0),
    "calcite_sdf": dict(cdm=True, young=60e9, poisson=0.2, density=2822.2, mu=0.45, sigma_max=600e6, beta=0.0154, c1=0.5, c2=5e-9),
    "kieselkalk_sdf": dict(cdm=True, young=30e9, poisson=0.2, density=2660.0, mu=0.45, sigma_max=280e6, beta=0.0098, c1=0.8, c2=2e-8),
    "steel": dict(cdm=False, young=200e9, poisson=0.28, density=7833.34, mu=0.2),
    "calcite_hm": dict(cdm=False, young=150e9, poisson=0.2, density=2822.2, mu=0.45),
    # YADE's regression check (scripts/checks-and-tests/checks/checkHertzExtended.py)
    "check": dict(cdm=True, young=1e10, poisson=0.2, density=3000.0, mu=0.1, sigma_max=6e7, alpha_deg=85.0, c1=0.0, c2=0.0),
}


def yade_material(name):
    m = MATERIALS[name]
    common = dict(young=m["young"], poisson=m["poisson"], density=m["density"], frictionAngle=math.atan(m["mu"]), label=name)
    if not m["cdm"]:
        return yade.FrictMat(**common)
    alpha = math.radians(m["alpha_deg"]) if "alpha_deg" in m else alpha_of_beta(m["beta"])
    return yade.FrictMatCDM(sigmaMax=m["sigma_max"], alpha=alpha, c1=m["c1"], c2=m["c2"], **common)


def seg(n, v2=(0, 0, 0), w2=(0, 0, 0), w1=(0, 0, 0)):
    return dict(n=n, v2=v2, w2=w2, w1=w1)


GAP = 0.5e-6  # m, initial gap so that contact creation happens during the run

# Loading past yield, unloading into the zero-force range, reloading past the old peak,
# separation (history lost) and a fresh contact.
NORMAL = [seg(102, v2=(0, 0, -VN)), seg(80, v2=(0, 0, VN)), seg(120, v2=(0, 0, -VN)),
          seg(160, v2=(0, 0, VN)), seg(40, v2=(0, 0, -VN))]
# Load, then shear with spins (tilt, twist and rolling terms), reverse, and unload while shearing.
SLIDE = [seg(82, v2=(0, 0, -VN)),
         seg(60, v2=(VN, 0, 0), w2=(0, 20, 10), w1=(5, 0, -10)),
         seg(120, v2=(-VN, 0.5 * VN, 0), w2=(0, -20, 5), w1=(0, 3, 0)),
         seg(120, v2=(0.5 * VN, 0, VN))]
# Same, for a wall partner (a wall has no spin).
SLIDE_WALL = [dict(s, w1=(0, 0, 0)) for s in SLIDE]

CASES = [
    # name, law, partner, material of body 1 (fixed), material of body 2 (moving), schedule, extras
    ("hm_sphere_normal", "hm", "sphere", "calcite_hm", "calcite_hm", NORMAL, {}),
    ("hm_sphere_slide", "hm", "sphere", "calcite_hm", "calcite_hm", SLIDE, {}),
    ("hm_sphere_slide_damped", "hm", "sphere", "calcite_hm", "calcite_hm", SLIDE, {"betan": 0.3}),
    ("hm_wall_normal", "hm", "wall", "steel", "calcite_hm", NORMAL, {}),
    ("hm_wall_slide", "hm", "wall", "steel", "calcite_hm", SLIDE_WALL, {}),
    ("cdm_sphere_normal", "cdm", "sphere", "calcite", "calcite", NORMAL, {}),
    ("cdm_sphere_slide", "cdm", "sphere", "calcite", "calcite", SLIDE, {}),
    ("cdm_sphere_slide_sdf", "cdm", "sphere", "calcite_sdf", "calcite_sdf", SLIDE, {}),
    ("cdm_sphere_mixed_sdf", "cdm", "sphere", "kieselkalk_sdf", "calcite_sdf", SLIDE, {}),
    ("cdm_wall_normal", "cdm", "wall", "steel", "calcite", NORMAL, {}),
    ("cdm_wall_slide", "cdm", "wall", "steel", "calcite_sdf", SLIDE_WALL, {}),
    ("cdm_wall_slide_sdf", "cdm", "wall", "calcite_sdf", "calcite_sdf", SLIDE_WALL, {}),
    ("cdm_wall_default_normal", "cdm", "wall", "steel", "calcite", NORMAL, {"hertzian": False}),
]

COLUMNS = (["step", "real"]
           + [f"{q}{i}{c}" for i in (1, 2) for q in ("x", "v", "w") for c in "xyz"]
           + ["overlap", "nx", "ny", "nz", "dusx", "dusy", "dusz", "fnx", "fny", "fnz",
              "fsx", "fsy", "fsz", "sex", "sey", "sez", "kn", "ks", "R", "yielding", "sliding", "mu",
              "nvx", "nvy", "nvz"])


def vec(v):
    return [v[0], v[1], v[2]]


class Recorder:
    def __init__(self, ids):
        self.ids = ids
        self.rows = []
        self.phys = None

    def record(self):
        b1, b2 = (yade.O.bodies[i] for i in self.ids)
        row = [yade.O.iter]
        kin = []
        for b in (b1, b2):
            kin += vec(b.state.pos) + vec(b.state.vel) + vec(b.state.angVel)
        i = yade.O.interactions[self.ids[0], self.ids[1]] if yade.O.interactions.has(*self.ids) else None
        if i is None or not i.isReal:
            self.rows.append(row + [0] + kin + [0.0] * (len(COLUMNS) - 2 - len(kin)))
            return
        if (i.id1, i.id2) != tuple(self.ids):
            raise RuntimeError(f"interaction order {(i.id1, i.id2)} differs from {self.ids}")
        g, p = i.geom, i.phys
        cdm = isinstance(p, yade.MindlinPhysCDM)
        if self.phys is None:
            self.phys = dict(refR1=g.refR1, refR2=g.refR2, kno=p.kno, kso=p.kso, mu=p.tangensOfFrictionAngle, betan=p.betan, betas=p.betas)
            if cdm:
                self.phys.update(E=p.E, G=p.G, R0=p.radius, sigmaMax=p.sigmaMax, alphaFac=p.alphaFac, mu0=p.mu0, c1=p.c1, c2=p.c2)
        row += [1] + kin + [g.penetrationDepth] + vec(g.normal) + vec(g.shearInc)
        row += vec(p.normalForce) + vec(p.shearForce) + vec(p.shearElastic) + [p.kn, p.ks]
        row += [p.R if cdm else 0.0, int(p.isYielding) if cdm else 0, int(p.isSliding), p.tangensOfFrictionAngle]
        row += vec(p.normalViscous)
        self.rows.append(row)


def functors(law, hertzian, betan):
    ig2 = [yade.Ig2_Sphere_Sphere_ScGeom(), yade.Ig2_Wall_Sphere_ScGeom(hertzian=hertzian)]
    if law == "cdm":
        ip2 = [yade.Ip2_FrictMatCDM_FrictMatCDM_MindlinPhysCDM(), yade.Ip2_FrictMat_FrictMatCDM_MindlinPhysCDM()]
        law2 = [yade.Law2_ScGeom_MindlinPhysCDM_HertzMindlinCDM()]
    else:
        ip2 = [yade.Ip2_FrictMat_FrictMat_MindlinPhys(betan=betan) if betan else yade.Ip2_FrictMat_FrictMat_MindlinPhys()]
        law2 = [yade.Law2_ScGeom_MindlinPhys_Mindlin()]
    return ig2, ip2, law2


def run(name, law, partner, mat1, mat2, schedule, extras, bodies_fn=None, steps=None, dt=DT):
    O = yade.O
    O.reset()
    hertzian = extras.get("hertzian", True)
    ig2, ip2, law2 = functors(law, hertzian, extras.get("betan"))
    rec_holder = {}
    O.engines = [
        yade.ForceResetter(),
        yade.InsertionSortCollider([yade.Bo1_Sphere_Aabb(), yade.Bo1_Wall_Aabb()]),
        yade.InteractionLoop(ig2, ip2, law2),
        yade.PyRunner(iterPeriod=1, initRun=True, command="rec.record()"),
        yade.PyRunner(iterPeriod=1, initRun=True, command="drive()"),
        yade.NewtonIntegrator(gravity=(0, 0, 0), damping=0.0),
    ]
    m1 = O.materials.append(yade_material(mat1))
    m2 = m1 if mat2 == mat1 else O.materials.append(yade_material(mat2))
    if bodies_fn:
        ids = bodies_fn(m1, m2)
    elif partner == "sphere":
        # body 1 fixed at the origin, body 2 above it, a small gap apart; normal +z
        ids = [O.bodies.append(yade.utils.sphere((0, 0, 0), R, material=m1, fixed=True)),
               O.bodies.append(yade.utils.sphere((0, 0, 2 * R + GAP), R, material=m2, fixed=True))]
    else:
        ids = [O.bodies.append(yade.utils.wall((0, 0, 0), axis=2, sense=0, material=m1)),
               O.bodies.append(yade.utils.sphere((0, 0, R + GAP), R, material=m2, fixed=True))]
    bodies = []
    for i in ids:
        b = O.bodies[i]
        d = dict(id=i, shape="sphere" if isinstance(b.shape, yade.Sphere) else "wall", pos0=vec(b.state.pos),
                 mass=b.state.mass, dynamic=b.dynamic, material=MATERIALS_NAME[b.material.id])
        if d["shape"] == "sphere":
            d["radius"] = b.shape.radius
        else:
            d.update(axis=b.shape.axis, sense=b.shape.sense)
        bodies.append(d)
    rec = Recorder(ids)
    # the schedule gives the velocities of each step; step 0 uses the first segment's
    plan = []
    for s in schedule or []:
        plan += [s] * s["n"]

    def apply(k):
        if k < len(plan):
            O.bodies[ids[1]].state.vel = yade.Vector3(*plan[k]["v2"])
            O.bodies[ids[1]].state.angVel = yade.Vector3(*plan[k]["w2"])
            O.bodies[ids[0]].state.angVel = yade.Vector3(*plan[k]["w1"])

    def drive():
        apply(O.iter + 1)

    import builtins
    builtins.rec = rec
    builtins.drive = drive
    apply(0)
    O.dt = dt if dt else 0.8 * yade.utils.PWaveTimeStep()
    n = steps if steps else len(plan)
    O.run(n, True)
    write_csv(os.path.join(OUT, name + ".csv"), rec.rows)
    return dict(name=name, law=law, partner=partner, hertzian=hertzian, dt=O.dt, steps=n,
                betan=extras.get("betan", 0.0), bodies=bodies, yade_phys=rec.phys, prescribed=bool(plan))


def fmt(x):
    return "%.17g" % x if isinstance(x, float) else str(x)


def write_csv(path, rows):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(",".join(COLUMNS) + "\n")
        for r in rows:
            f.write(",".join(fmt(x) for x in r) + "\n")
    os.replace(tmp, path)


MATERIALS_NAME = {}


def main():
    os.makedirs(OUT, exist_ok=True)
    cases = []
    for name, law, partner, mat1, mat2, schedule, extras in CASES:
        MATERIALS_NAME.clear()
        MATERIALS_NAME.update({0: mat1, 1: mat2 if mat2 != mat1 else mat1})
        cases.append(run(name, law, partner, mat1, mat2, schedule, extras))

    # YADE's regression check: a free sphere (no gravity, no damping) starts touching a fixed sphere
    # or a wall and moves towards it at 0.05 m/s; dt = 0.8 PWaveTimeStep; 300 steps cover the
    # whole collision (the check itself reads step 39).
    def check_pair(partner):
        def bodies(m1, m2):
            O = yade.O
            moving = O.bodies.append(yade.utils.sphere((0, 0, -0.1), 0.1, material=m1))
            if partner == "sphere":
                other = O.bodies.append(yade.utils.sphere((0, 0, 0.1), 0.1, material=m1, fixed=True))
                ids = [moving, other]
            else:
                other = O.bodies.append(yade.utils.wall((0, 0, 0), axis=2, sense=0, material=m1))
                ids = [other, moving]
            O.bodies[moving].state.vel = yade.Vector3(0, 0, 0.05)
            return ids
        return bodies

    for partner in ("sphere", "wall"):
        MATERIALS_NAME.clear()
        MATERIALS_NAME.update({0: "check"})
        cases.append(run(f"cdm_check_{partner}", "cdm", partner, "check", "check", None, {},
                         bodies_fn=check_pair(partner), steps=300, dt=None))

    meta = dict(yade_version=yade.config.version, materials=MATERIALS,
                columns=COLUMNS, cases=cases)
    path = os.path.join(OUT, "cases.json")
    with open(path + ".tmp", "w") as f:
        json.dump(meta, f, indent=1)
    os.replace(path + ".tmp", path)
    print("wrote", len(cases), "cases to", OUT)


main()
sys.exit(0)
