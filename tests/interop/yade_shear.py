# A periodic cell of 600 spheres sheared by O.cell.velGrad (simple shear, gdot 0.5: the cell's
# tilt passes Lx/2 near iteration 500), recorded by VTKRecorder (spheres, velocity, id and the
# cell: pericell) every 100 iterations, and the same iterations exported as text (the cell's
# hSize, each sphere's position and velocity as YADE holds them) for kin's tests.
# Run: yade -n -x yade_shear.py ITERATIONS
import sys

from yade import pack

gdot = 0.5
O.periodic = True
O.cell.setBox(12, 12, 12)
cloud = pack.SpherePack()
cloud.makeCloud((0, 0, 0), (12, 12, 12), rMean=0.5, rRelFuzz=0.2, periodic=True, num=600, seed=1)
cloud.toSimulation()


def export():
    with open('export.%d.txt' % O.iter, 'w') as f:
        h = O.cell.hSize
        f.write('%d %.17g %.17g\n' % (O.iter, O.dt, gdot))
        f.write(' '.join('%.17g' % h[i, j] for i in range(3) for j in range(3)) + '\n')
        for b in O.bodies:
            p, v = b.state.pos, b.state.vel
            f.write('%d %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n' %
                    (b.id, p[0], p[1], p[2], v[0], v[1], v[2], b.shape.radius))


O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb()]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                    [Law2_ScGeom_FrictPhys_CundallStrack()]),
    NewtonIntegrator(damping=0),
    VTKRecorder(iterPeriod=100, recorders=['spheres', 'velocity', 'id', 'pericell'], fileName='yade-'),
    PyRunner(iterPeriod=100, initRun=True, command='export()'),
]
O.dt = 0.5 * PWaveTimeStep()
O.cell.velGrad = Matrix3(0, gdot, 0, 0, 0, 0, 0, 0, 0)
O.run(int(sys.argv[1]), True)
