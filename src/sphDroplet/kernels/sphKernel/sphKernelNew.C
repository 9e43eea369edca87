#include "sphKernel.H"
#include "sphDictionaryCheck.H"

Foam::autoPtr<Foam::sphKernel> Foam::sphKernel::New
(
    const word& kernelType,
    const scalar h,
    const dictionary& dict
)
{
    auto cstr = sphTools::lookupModel
    (
        *dictionaryConstructorTablePtr_,
        dict,
        "kernel",
        "kernel",
        kernelType
    );

    autoPtr<sphKernel> kernelPtr(cstr(h));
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
