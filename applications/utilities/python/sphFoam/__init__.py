"""sphFoam: the Python side of sphDropletFoam's tools.

Modules:
    foamDict   entries of OpenFOAM dictionaries, read by foamDictionary
    fields     the ascii lists the solvers write (lagrangian clouds, volume
               fields, mesh lists), the function objects' .dat tables and
               the fields of sphModelFields
    collision  a collision case of collisionCase: its parameters, and the
               drop counts and extents of both methods
    laplace    the Laplace pressure of a static drop run
    render     ParaView pictures (pvbatch): view, label, time series,
               colouring, the SPH particles and the PNG of a view

etc/bashrc puts the folder above this package on PYTHONPATH, so scripts
simply `import sphFoam` (Debian's python3 with numpy).
"""
