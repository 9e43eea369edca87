/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Application
    ashgrizPooBoundaries

Description
    Prints Ashgriz & Poo's (1990) regime boundaries of binary water-drop
    collisions, the reflexive-separation Weber number We_R(B) and the
    stretching-separation one We_S(B) for one size ratio, as a table

        # B We_R We_S
        0 18.66... inf
        ...

    over a grid of impact parameters B. The numbers are those of
    src/sphDroplet/analysis/ashgrizPoo.H, the formulas' one home, so that a
    plot (collisionMapPlot) draws the boundaries that collisionCase's
    expectedRegime uses. Where a boundary does not exist (the functions
    return VGREAT, which collisionParameters writes as 1e+300) the table
    says inf, which numpy and matplotlib read as no value.

Usage
    ashgrizPooBoundaries [-sizeRatio <d_s/d_l>] [-B '(0 0.25 0.5)']
    (default: size ratio 1, B = 0, 0.01, ..., 1)

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "ashgrizPoo.H"

using namespace Foam;

// A boundary's value, or inf where it does not exist
static void writeWeber(Ostream& os, const scalar We)
{
    if (We < VGREAT)
    {
        os  << We;
    }
    else
    {
        os  << "inf";
    }
}


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Print Ashgriz & Poo's reflexive and stretching boundaries"
        " We_R(B), We_S(B) for one size ratio"
    );
    argList::noBanner();
    argList::noParallel();
    argList::noFunctionObjects();
    argList::noJobInfo();
    argList::noCheckProcessorDirectories();
    argList::removeOption("case");
    argList::addOption
    (
        "sizeRatio", "value", "d_small/d_large, in (0, 1] (default 1)"
    );
    argList::addOption
    (
        "B", "list", "the impact parameters (default 0, 0.01, ..., 1)"
    );
    argList args(argc, argv);

    const scalar sizeRatio = args.getOrDefault<scalar>("sizeRatio", 1);
    if (!(sizeRatio > 0 && sizeRatio <= 1))
    {
        FatalErrorInFunction
            << "option -sizeRatio: " << sizeRatio << " is not in (0, 1]"
            << exit(FatalError);
    }

    scalarList Bs;
    if (!args.readListIfPresent<scalar>("B", Bs))
    {
        Bs.setSize(101);
        forAll(Bs, i)
        {
            Bs[i] = 0.01*i;
        }
    }
    for (const scalar B : Bs)
    {
        if (!(B >= 0 && B <= 1))
        {
            FatalErrorInFunction
                << "option -B: " << B << " is not in [0, 1]"
                << exit(FatalError);
        }
    }

    Sout.precision(8);
    Info<< "# Ashgriz & Poo (1990) boundaries, size ratio " << sizeRatio
        << " (inf: no boundary)" << nl
        << "# B We_R We_S" << nl;
    for (const scalar B : Bs)
    {
        Info<< B << ' ';
        writeWeber(Info, ashgrizPoo::reflexiveWeber(B, sizeRatio));
        Info<< ' ';
        writeWeber(Info, ashgrizPoo::stretchingWeber(B, sizeRatio));
        Info<< nl;
    }
    return 0;
}
