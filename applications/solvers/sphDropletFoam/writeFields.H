// Write the cloud, its VTK file and the registered objects of a write time;
// the particles in the bounding box but in no cell have left the mesh
auto findCells = [&]()
{
    labelList cells(sph.cloud().size());
    forAll(cells, i)
    {
        cells[i] = mesh.findCell(sph.cloud().x[i]);
    }
    return cells;
};
labelList cells(findCells());
boolList inMesh(cells.size());
forAll(cells, i)
{
    inMesh[i] = (cells[i] >= 0);
}
// The check is collective: a parallel run's guard reduces over processors
if (returnReduce(sph.removeParticles(inMesh, "that left the mesh"), sumOp<label>()))
{
    // Removal reorders the cloud
    cells = findCells();
    guard.check(sph);
}

const scalarField p(sph.pressure());
cloudIO.write
(
    sph.cloud(),
    p,
    cells,
    sph.stepIndex(),
    runTime.deltaTValue()
);
decomposition.report(sph.cloud());
{
    // The master writes the cloud of all processors
    const sphParticles all(decomposition.gather(sph.cloud(), p));
    vtkWriter.write(all, all.p);
}

// What Time::write writes besides uniform/time (which the cloud
// writer staged), in place
runTime.objectRegistry::writeObject
(
    runTime.writeFormat(),
    IOstream::currentVersion,
    runTime.writeCompression(),
    true
);
