#include "sphVTKWriter.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "SortableList.H"
#include "sphAtomicWrite.H"

#include <vtkSmartPointer.h>
#include <vtkPoints.h>
#include <vtkCellArray.h>
#include <vtkPolyData.h>
#include <vtkPointData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkXMLPolyDataWriter.h>

namespace
{

vtkSmartPointer<vtkDoubleArray> makeArray
(
    const char* name,
    const Foam::scalarField& values
)
{
    auto arr = vtkSmartPointer<vtkDoubleArray>::New();
    arr->SetName(name);
    arr->SetNumberOfComponents(1);
    arr->SetNumberOfTuples(values.size());
    forAll(values, i)
    {
        arr->SetValue(i, values[i]);
    }
    return arr;
}


vtkSmartPointer<vtkDoubleArray> makeArray
(
    const char* name,
    const Foam::vectorField& values
)
{
    auto arr = vtkSmartPointer<vtkDoubleArray>::New();
    arr->SetName(name);
    arr->SetNumberOfComponents(3);
    arr->SetNumberOfTuples(values.size());
    forAll(values, i)
    {
        const double v[3] = {values[i].x(), values[i].y(), values[i].z()};
        arr->SetTypedTuple(i, v);
    }
    return arr;
}


vtkSmartPointer<vtkIntArray> makeArray
(
    const char* name,
    const Foam::labelList& values
)
{
    auto arr = vtkSmartPointer<vtkIntArray>::New();
    arr->SetName(name);
    arr->SetNumberOfComponents(1);
    arr->SetNumberOfTuples(values.size());
    forAll(values, i)
    {
        arr->SetValue(i, values[i]);
    }
    return arr;
}

} // End anonymous namespace


Foam::sphVTKWriter::sphVTKWriter(const Time& runTime, const word& cloudName)
:
    runTime_(runTime),
    cloudName_(cloudName)
{}


Foam::fileName Foam::sphVTKWriter::dir() const
{
    // A parallel run's master writes the gathered cloud in the case itself
    return runTime_.globalPath()/"VTK";
}


void Foam::sphVTKWriter::write
(
    const sphParticles& cloud,
    const scalarField& p
) const
{
    if (!Pstream::master())
    {
        return;
    }
    mkDir(dir());

    const label n = cloud.size();

    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(n);
    auto verts = vtkSmartPointer<vtkCellArray>::New();
    for (label i = 0; i < n; ++i)
    {
        points->SetPoint(i, cloud.x[i].x(), cloud.x[i].y(), cloud.x[i].z());
        const vtkIdType id = i;
        verts->InsertNextCell(1, &id);
    }

    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetVerts(verts);

    vtkPointData* pd = poly->GetPointData();
    pd->AddArray(makeArray("U", cloud.U));
    pd->AddArray(makeArray("rho", cloud.rho));
    pd->AddArray(makeArray("p", p));
    pd->AddArray(makeArray("e", cloud.e));
    pd->AddArray(makeArray("mass", cloud.mass));
    pd->AddArray(makeArray("n", cloud.n));
    pd->AddArray(makeArray("dropId", cloud.dropId));
    pd->AddArray(makeArray("origId", cloud.origId));

    const fileName file
    (
        dir()/(cloudName_ + "_" + runTime_.timeName() + ".vtp")
    );

    // Under a hidden name, renamed when complete: a kill leaves no partial
    // file (and the .pvd lists only complete ones)
    auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
    writer->SetFileName(sphTools::stagingFile(file).c_str());
    writer->SetInputData(poly);
    writer->SetDataModeToBinary();
    if (writer->Write() != 1)
    {
        FatalErrorInFunction
            << "VTK could not write " << file << nl
            << exit(FatalError);
    }
    sphTools::commitFile(file);

    writeCollection();
}


void Foam::sphVTKWriter::writeCollection() const
{
    const word prefix(cloudName_ + "_");
    const fileNameList files(readDir(dir(), fileName::FILE));

    DynamicList<scalar> times;
    DynamicList<fileName> names;
    for (const fileName& f : files)
    {
        if (f.hasExt("vtp") && f.startsWith(prefix))
        {
            const word t(f.lessExt().substr(prefix.size()));
            scalar value;
            if (readScalar(t, value))
            {
                times.append(value);
                names.append(f);
            }
        }
    }

    labelList order;
    sortedOrder(times, order);

    const fileName pvd(dir()/(cloudName_ + ".pvd"));
    {
        OFstream os(sphTools::stagingFile(pvd));
        os.precision(17);
        os  << "<?xml version=\"1.0\"?>" << nl
            << "<VTKFile type=\"Collection\" version=\"0.1\""
            << " byte_order=\"LittleEndian\">" << nl
            << "  <Collection>" << nl;
        for (const label k : order)
        {
            os  << "    <DataSet timestep=\"" << times[k]
                << "\" group=\"\" part=\"0\" file=\"" << names[k].c_str()
                << "\"/>" << nl;
        }
        os  << "  </Collection>" << nl
            << "</VTKFile>" << nl;
        if (!os.good())
        {
            FatalErrorInFunction
                << "Cannot write " << pvd << nl << exit(FatalError);
        }
    }
    sphTools::commitFile(pvd);
}
