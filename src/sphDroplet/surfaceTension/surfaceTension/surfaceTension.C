#include "surfaceTension.H"
#include "sphPairTerm.H"
#include "sphDictionaryCheck.H"

namespace Foam
{
    defineTypeNameAndDebug(surfaceTension, 0);
    defineRunTimeSelectionTable(surfaceTension, dictionary);
}

constexpr Foam::scalar Foam::surfaceTension::sigmaWater;


Foam::surfaceTension::surfaceTension(const dictionary& dict)
:
    sigma_(dict.getOrDefault<scalar>("sigma", 0)),
    spacing_(0),
    calibrated_(false),
    numberDensity_(false)
{
    if (sigma_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'sigma' in " << dict.name()
            << " must be >= 0, but is " << sigma_ << nl
            << exit(FatalIOError);
    }
}


Foam::scalar Foam::surfaceTension::readSigma(const dictionary& dict)
{
    return sphTools::getPositiveOrWater(dict, "sigma", sigmaWater, "N/m");
}


Foam::scalar Foam::surfaceTension::spacing
(
    const sphParticles& cloud,
    const scalarField& rho
) const
{
    if (spacing_ > 0)
    {
        return spacing_;
    }
    scalar V = 0;
    forAll(rho, i)
    {
        V += cloud.mass[i]/rho[i];
    }
    return std::cbrt(V/max(cloud.size(), 1));
}


bool Foam::surfaceTension::calibrated(const sphKernel& kernel) const
{
    if (!calibrated_ && spacing_ > 0)
    {
        calibrate(spacing_, kernel);
        calibrated_ = true;
    }
    return calibrated_;
}


void Foam::surfaceTension::prepare
(
    const sphParticles& cloud,
    const scalarField& rho,
    const sphKernel& kernel
) const
{
    if (!calibrated_ && cloud.size())
    {
        calibrate(spacing(cloud, rho), kernel);
        calibrated_ = true;
    }
}


Foam::autoPtr<Foam::surfaceTension> Foam::surfaceTension::New
(
    const dictionary& sphDict,
    const scalar dx
)
{
    const dictionary* dictPtr = sphDict.findDict("surfaceTension");
    const dictionary noneDict;
    const dictionary& dict = dictPtr ? *dictPtr : noneDict;
    const word modelType(dictPtr ? dict.get<word>("model") : word("none"));

    auto cstr = sphTools::lookupModel
    (
        *dictionaryConstructorTablePtr_,
        dict,
        "surfaceTension",
        "model",
        modelType
    );

    autoPtr<surfaceTension> modelPtr(cstr(dict));
    modelPtr->spacing_ = dx;
    Info<< "Surface tension: " << modelType;
    if (modelPtr->sigma() > 0)
    {
        Info<< ", sigma = " << modelPtr->sigma() << " N/m";
    }
    Info<< endl;
    return modelPtr;
}


void Foam::surfaceTension::addAcceleration
(
    const sphParticles& cloud,
    const scalarField& rho,
    const cellLinkedList& neighbours,
    const sphKernel& kernel,
    vectorField& dUdt
) const
{
    const sphPairTerm* term = pairTerm(cloud, rho, neighbours, kernel);
    if (!term)
    {
        FatalErrorInFunction
            << type() << " has neither a pair term nor its own acceleration"
            << exit(FatalError);
    }
    term->gatherIn(cloud.x, neighbours, kernel, rho, dUdt);
}
