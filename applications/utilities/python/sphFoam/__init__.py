"""sphFoam: the Python side of sphDropletFoam's tools.

Modules:
    foamDict    entries of OpenFOAM dictionaries, read by foamDictionary
    fields      the ascii lists and .dat tables the solvers write, and the
                fields of sphModelFields
    collision   a collision case of collisionCase: its parameters, the drop
                counts and extents of both methods, the regimes compared
    energy      the energy budgets of a collision's VOF and SPH runs
    validation  what the validation cases' check scripts share
    plot        matplotlib without a display
    render      ParaView pictures (pvbatch)

etc/bashrc puts the folder above this package on PYTHONPATH, so scripts
simply `import sphFoam` (Debian's python3 with numpy).
"""
