"""Read an sphDropletFoam case back with ParaView (pvpython):
   readOutputs.py <case> <nParticles> <nWriteTimes>"""
import os
import sys

from paraview.simple import OpenFOAMReader, PVDReader, XMLPolyDataReader
from paraview import servermanager

case, nExpected, nTimes = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
fields = ["U", "rho", "p", "e", "mass", "dropId", "n", "origId"]


def check(cond, msg):
    if not cond:
        print("readOutputs: FAILED: " + msg)
        sys.exit(1)


# 1. ParaView's built-in OpenFOAM reader
reader = OpenFOAMReader(FileName=os.path.join(case, "case.foam"))
reader.UpdatePipelineInformation()
regions = reader.GetProperty("MeshRegions").Available
check("lagrangian/sphCloud" in regions, "cloud not listed: %s" % regions)
times = list(reader.TimestepValues)
check(len(times) == nTimes, "write times %s, expected %d" % (times, nTimes))
reader.MeshRegions = ["lagrangian/sphCloud"]
reader.LagrangianArrays = fields
for t in times:
    reader.UpdatePipeline(t)
    data, cloud = servermanager.Fetch(reader), []
    it = data.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        if it.GetCurrentMetaData().Get(data.NAME()) == "sphCloud":
            cloud.append(it.GetCurrentDataObject())
        it.GoToNextItem()
    check(len(cloud) == 1, "no sphCloud block at t = %g" % t)
    pts = cloud[0]
    check(pts.GetNumberOfPoints() == nExpected,
          "%d particles at t = %g" % (pts.GetNumberOfPoints(), t))
    pd = pts.GetPointData()
    for f in fields:
        arr = pd.GetArray(f)
        check(arr is not None and arr.GetNumberOfTuples() == nExpected,
              "field %s missing or of the wrong size at t = %g" % (f, t))
    check(pd.GetArray("U").GetNumberOfComponents() == 3, "U is not a vector")
    rng = pd.GetArray("dropId").GetRange()
    check(rng == (0.0, 1.0), "dropId range %s" % (rng,))
    rho = pd.GetArray("rho").GetRange()
    check(900 < rho[0] <= rho[1] < 1100, "rho range %s" % (rho,))
print("OpenFOAM reader: %d times, %d particles, fields %s" %
      (len(times), nExpected, fields))

# 2. The .pvd collection and the last .vtp through VTK's XML readers
pvd = PVDReader(FileName=os.path.join(case, "VTK", "sphCloud.pvd"))
pvd.UpdatePipelineInformation()
pvdTimes = list(pvd.TimestepValues)
check(len(pvdTimes) == nTimes + 1 and pvdTimes[0] == 0.0,
      "pvd times %s" % pvdTimes)
for a, b in zip(pvdTimes[1:], times):
    check(abs(a - b) <= 1e-12*abs(b), "pvd time %g vs %g" % (a, b))

vtpName = "sphCloud_%s.vtp" % ("%g" % times[-1])
vtp = XMLPolyDataReader(FileName=os.path.join(case, "VTK", vtpName))
vtp.UpdatePipeline()
poly = servermanager.Fetch(vtp)
check(poly.GetNumberOfPoints() == nExpected, "vtp points")
check(poly.GetNumberOfVerts() == nExpected, "vtp vertex cells")
for f in fields:
    check(poly.GetPointData().GetArray(f) is not None, "vtp field %s" % f)
print("VTK: %s with %d points and %d vertex cells; pvd with %d times" %
      (vtpName, poly.GetNumberOfPoints(), poly.GetNumberOfVerts(),
       len(pvdTimes)))
