#include "sphKernel.H"
#include "sphDictionaryCheck.H"

Foam::autoPtr<Foam::sphKernel> Foam::sphKernel::New
(
    const word& kernelType,
    const scalar h,
    const dictionary& dict
)
{
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(kernelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "kernel",
            kernelType,
            *dictionaryConstructorTablePtr_
        ) << "in entry 'kernel' of " << dict.name() << nl
          << exit(FatalIOError);
    }

    autoPtr<sphKernel> kernelPtr(cstrIter()(h));
    kernelPtr->buildTable();
    return kernelPtr;
}


Foam::autoPtr<Foam::sphKernel> Foam::sphKernel::New
(
    const dictionary& dict,
    const scalar dx
)
{
    const word kernelType(dict.get<word>("kernel"));
    const scalar hByDx = sphTools::getPositive(dict, "hByDx");

    Info<< "Kernel: " << kernelType << ", h/dx = " << hByDx
        << ", h = " << hByDx*dx << " m" << endl;

    return New(kernelType, hByDx*dx, dict);
}
