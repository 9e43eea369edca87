/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Application
    collisionCase

Description
    One collision, two methods: from a collisionDict (the liquid, the gas
    that stands in for vacuum, the drops' sizes, the Weber number or the
    relative velocity, the impact parameter, times and the resolution of
    each method; see collisionSetup.H) writes

      - <outDir>/sph: an sphDropletFoam case (drops in vacuum), with Allrun;
      - <outDir>/vof: an interFoam case of the same liquid in a gas: a wedge
        (axisymmetric) for a head-on collision, a half domain with the
        symmetry plane z = 0 for an off-centre one; with Allrun;
      - <outDir>/collisionDict: the dictionary as read (#include and
        variables expanded; unless it is the input itself), and
        <outDir>/collisionParameters: We, Re, Oh,
        Ashgriz & Poo's boundaries and expected regime and the resolution of
        both cases, which sphVofCompare reads.

    The cases are the template case folders templates/sph and templates/vof
    (or -templates <dir>) with the entries that depend on the collision set;
    the SPH models are those of templates/sph/constant/sphProperties, with
    the collisionDict's sph/properties merged into them.

    A bad collisionDict stops it with a FatalIOError naming the file and the
    entry before anything is written; an existing case is replaced only
    with -force.

Usage
    collisionCase [-force] [-sph-only|-vof-only] <collisionDict> <outDir>

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "ashgrizPoo.H"
#include "caseTemplate.H"
#include "collisionSetup.H"
#include "writeCases.H"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Write an sphDropletFoam and an interFoam case of one binary drop"
        " collision from a collisionDict"
    );
    argList::noBanner();
    argList::noParallel();
    argList::noFunctionObjects();
    argList::noJobInfo();
    argList::noCheckProcessorDirectories();
    argList::removeOption("case");
    argList::addArgument("collisionDict");
    argList::addArgument("outDir");
    argList::addBoolOption("force", "replace existing cases in <outDir>");
    argList::addBoolOption("sph-only", "write the sphDropletFoam case only");
    argList::addBoolOption("vof-only", "write the interFoam case only");
    argList::addOption
    (
        "templates", "dir",
        "the template case folders (default: the project's own)"
    );
    argList args(argc, argv);

    const fileName dictPath(args.get<fileName>(1));
    const fileName out(args.get<fileName>(2));
    const bool sph = !args.found("vof-only");
    const bool vof = !args.found("sph-only");
    if (!sph && !vof)
    {
        FatalErrorInFunction
            << "-sph-only and -vof-only exclude each other" << exit(FatalError);
    }
    const fileName templates
    (
        args.getOrDefault<fileName>
        (
            "templates",
            fileName(getEnv("SPH_PROJECT_DIR"))
           /"applications/utilities/preProcessing/collisionCase/templates"
        )
    );

    // Everything is read and checked before anything is written
    IFstream is(dictPath);
    if (!is.good())
    {
        FatalErrorInFunction
            << "cannot read the collisionDict " << dictPath << exit(FatalError);
    }
    const dictionary dict(is, true);
    const collisionSetup c(dict);

    wordList parts;
    if (sph) parts.append("sph");
    if (vof) parts.append("vof");
    wordList existing;
    for (const word& p : parts)
    {
        if (exists(out/p)) existing.append(out/p);
    }
    if (existing.size() && !args.found("force"))
    {
        FatalErrorInFunction
            << flatOutput(existing) << " exist; not overwritten (use -force"
            << " to replace)" << exit(FatalError);
    }

    // Written into a temporary folder, then moved into place: a failure
    // leaves the existing cases as they were
    mkDir(out);
    const fileName tmp(out/(".collisionCase." + Foam::name(pid())));
    FatalError.throwExceptions();
    FatalIOError.throwExceptions();
    label nCells = 0;
    try
    {
        if (sph) writeSphCase(c, templates, tmp/"sph", dictPath);
        if (vof) nCells = writeVofCase(c, templates, tmp/"vof", dictPath);
        caseTemplate::write(tmp/"collisionDict", dict, dictPath);
        dictionary params(c.parametersDict());
        params.add("FoamFile", dict.subOrEmptyDict("FoamFile"));
        params.subDict("FoamFile").set("object", word("collisionParameters"));
        caseTemplate::write(tmp/"collisionParameters", params, dictPath);
    }
    catch (const Foam::error& err)
    {
        rmDir(tmp, true);
        Perr<< nl << err << nl << "\nFOAM exiting\n" << endl;
        return 1;
    }
    for (const word& p : parts)
    {
        rmDir(out/p, true);
        mv(tmp/p, out/p);
    }
    // The input itself, when it is <outDir>/collisionDict, keeps its own
    // form and comments
    fileName in(dictPath), copy(out/"collisionDict");
    in.toAbsolute().clean();
    copy.toAbsolute().clean();
    if (in != copy)
    {
        mv(tmp/"collisionDict", out/"collisionDict");
    }
    mv(tmp/"collisionParameters", out/"collisionParameters");
    rmDir(tmp, true);

    Sout.precision(4);
    Info<< "collisionCase: " << (c.headOn ? "head-on" : "off-centre")
        << " collision, We = " << c.We << ", V = " << c.V << " m/s, B = "
        << c.B << ", D = " << c.D << " m, size ratio " << c.sizeRatio
        << ", Oh = " << c.ohnesorge() << ", Re = " << c.reynolds() << nl
        << "    expected (Ashgriz & Poo 1990): "
        << ashgrizPoo::expectedRegimeName(c.We, c.B, c.sizeRatio) << nl;
    if (sph)
    {
        Info<< "    " << (out/"sph").c_str() << ": spacing " << c.sphSpacing << " m ("
            << c.particlesPerDrop << " particles in the larger drop), c0 = "
            << c.c0 << " m/s" << nl;
    }
    if (vof)
    {
        Info<< "    " << (out/"vof").c_str() << ": "
            << (c.headOn ? "wedge" : "3D half domain") << ", " << nCells
            << " cells, " << c.cellsPerRadius << " cells per radius, gas"
            << " density ratio " << c.densityRatio << ", capillary dt limit "
            << c.capillaryDeltaT() << " s" << nl;
    }
    return 0;
}
