#include "liquidRegions.H"
#include "volFields.H"
#include "regionSplit.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(liquidRegions, 0);
    addToRunTimeSelectionTable(functionObject, liquidRegions, dictionary);
}
}


Foam::functionObjects::liquidRegions::liquidRegions
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict)
{
    read(dict);
    writeHeader(file(), "Drops of the liquid (alpha >= threshold)");
    writeCommented
    (
        file(),
        "Time nMajor nSatellites liquidVolume axialExtent radialExtent"
    );
    file() << endl;
}


bool Foam::functionObjects::liquidRegions::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);
    fieldName_ = dict.getOrDefault<word>("field", "alpha.water");
    threshold_ = dict.getOrDefault<scalar>("threshold", 0.5);
    smallDiameter_ = dict.get<scalar>("smallDiameter");
    majorFraction_ = dict.getOrDefault<scalar>("majorFraction", 0.1);
    volumeScale_ = dict.get<scalar>("volumeScale");
    mirror_ = dict.get<bool>("mirror");
    cellSize_ = dict.get<scalar>("cellSize");
    if (smallDiameter_ <= 0 || volumeScale_ <= 0 || cellSize_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "entries 'smallDiameter', 'volumeScale' and 'cellSize' in "
            << dict.name() << " must be positive" << exit(FatalIOError);
    }
    return true;
}


bool Foam::functionObjects::liquidRegions::write()
{
    const volScalarField& alpha = lookupObject<volScalarField>(fieldName_);
    const scalarField& V = mesh_.V();
    const vectorField& C = mesh_.C();
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    // 1 for a liquid cell (alpha >= threshold), else 0
    const scalarField liquid(pos0(alpha.primitiveField() - threshold_));

    // Liquid connects across a face whose two cells are both liquid
    boolList blocked(mesh_.nFaces(), true);
    forAll(nei, f)
    {
        blocked[f] = !(liquid[own[f]] && liquid[nei[f]]);
    }
    const regionSplit regions(mesh_, blocked);

    const label nR = regions.nRegions();
    scalarField vol(nR, 0), zMin(nR, GREAT);
    labelList nCells(nR, 0);
    scalar total = 0;
    forAll(liquid, i)
    {
        total += alpha[i]*V[i];
        if (liquid[i])
        {
            const label r = regions[i];
            vol[r] += alpha[i]*V[i];
            ++nCells[r];
            zMin[r] = min(zMin[r], C[i].z());
        }
    }

    // A region off the symmetry plane has a mirror image
    const scalar majorVolume =
        majorFraction_*constant::mathematical::pi/6*pow3(smallDiameter_);
    labelList weight(nR, 1);
    labelList major(nR, 0);
    label nMajor = 0, nSatellites = 0;
    forAll(vol, r)
    {
        vol[r] *= volumeScale_;
        if (mirror_ && zMin[r] >= cellSize_)
        {
            vol[r] /= 2;
            weight[r] = 2;
        }
        if (vol[r] >= majorVolume)
        {
            major[r] = 1;
            nMajor += weight[r];
        }
        else if (nCells[r] >= 2)
        {
            nSatellites += weight[r];
        }
    }

    // The liquid of the major drops (all the liquid when there is none)
    const bool anyMajor = nMajor > 0;
    auto kept = [&](const label i)
    {
        return liquid[i] && (!anyMajor || major[regions[i]]);
    };
    scalar yc = 0, w = 0, lo = GREAT, hi = -GREAT, r2 = 0;
    if (mirror_)
    {
        forAll(liquid, i)
        {
            if (kept(i))
            {
                yc += alpha[i]*V[i]*C[i].y();
                w += alpha[i]*V[i];
            }
        }
        yc = w > 0 ? yc/w : 0;
    }
    bool found = false;
    forAll(liquid, i)
    {
        if (kept(i))
        {
            found = true;
            lo = min(lo, C[i].x());
            hi = max(hi, C[i].x());
            r2 = max(r2, sqr(C[i].y() - yc) + sqr(C[i].z()));
        }
    }
    const scalar axial = found ? hi - lo + cellSize_ : 0;
    const scalar radial = found ? 2*Foam::sqrt(r2) + cellSize_ : 0;

    file()
        << time_.value() << tab << nMajor << tab << nSatellites << tab
        << total*volumeScale_ << tab << axial << tab << radial << endl;
    Log << type() << " " << name() << ": " << nMajor << " major drops, "
        << nSatellites << " satellites" << endl;
    return true;
}
