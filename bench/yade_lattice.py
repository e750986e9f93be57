# The benchmark lattice of granlab (bench/lattice.cc) in YADE: a square lattice of disks
# (R = 1 mm, surface gap 0.1 mm, 2650 kg/m3) bonded to its four neighbours by cohesive
# CohFrictMat contacts with moments (bending and twisting), moving in the plane, undamped,
# from small random velocities. Run by bench/yade_side_by_side.sh:
#     yade -j THREADS -n -x bench/yade_lattice.py SIDE STEPS
# prints one line "yade particles=N bonds=B steps=S seconds=T".
import random
import sys
import time

from yade import O, utils
from yade.wrapper import (CohFrictMat, ForceResetter, InsertionSortCollider, Bo1_Sphere_Aabb, InteractionLoop,
                          Ig2_Sphere_Sphere_ScGeom6D, Ip2_CohFrictMat_CohFrictMat_CohFrictPhys,
                          Law2_ScGeom6D_CohFrictPhys_CohesionMoment, NewtonIntegrator)

side, steps = int(sys.argv[1]), int(sys.argv[2])
R, gap, rho = 1e-3, 1e-4, 2650.0
s = 2 * R + gap
# Unbreakable bonds (cohesion 1e100) with rolling and twisting stiffness: the bonded-disk model.
mat = O.materials.append(CohFrictMat(young=2e10, poisson=0.18, density=rho, frictionAngle=0.5, isCohesive=True,
                                     normalCohesion=1e100, shearCohesion=1e100, momentRotationLaw=True,
                                     alphaKr=0.5, alphaKtw=0.5))
random.seed(1)
for r in range(side):
    for c in range(side):
        b = utils.sphere((R + c * s, R + r * s, 0), R, material=mat)
        b.state.blockedDOFs = 'zXY'  # in the plane: x, y and the rotation about z
        b.state.vel = (1e-4 * random.gauss(0, 1), 1e-4 * random.gauss(0, 1), 0)
        O.bodies.append(b)

# Bonds between neighbours across the gap (1.2 R reach finds them, not the diagonals), made
# cohesive on the first step; afterwards no new contacts are searched for far.
detect = 1.2
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(aabbEnlargeFactor=detect)], label='collider'),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom6D(interactionDetectionFactor=detect, label='geom')],
                    [Ip2_CohFrictMat_CohFrictMat_CohFrictPhys(setCohesionNow=True, setCohesionOnNewContacts=False)],
                    [Law2_ScGeom6D_CohFrictPhys_CohesionMoment(always_use_moment_law=True)]),
    NewtonIntegrator(damping=0.0),
]
O.dt = 0.5 * utils.PWaveTimeStep()
O.step()
collider.aabbEnlargeFactor = -1
geom.interactionDetectionFactor = -1
O.run(20, True)  # warm-up: the collider settles its bounds
bonds = O.interactions.countReal()
t0 = time.perf_counter()
O.run(steps, True)
seconds = time.perf_counter() - t0
print("yade particles=%d bonds=%d steps=%d seconds=%.6f" % (len(O.bodies), bonds, steps, seconds), flush=True)
