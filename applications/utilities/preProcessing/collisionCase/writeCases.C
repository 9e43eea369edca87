#include "writeCases.H"
#include "caseTemplate.H"
#include "unitConversion.H"

// The template editing of caseTemplate.H
namespace tmpl = Foam::caseTemplate;

namespace Foam
{

// Patch types that need no field values, only their type
static bool isConstraint(const word& type)
{
    return
        type == "wedge" || type == "empty" || type == "symmetryPlane"
     || type == "symmetry";
}


// The field's boundaryField for the patches of the mesh, in their order:
// a constraint patch gets its type, any other patch the template's entry
static void matchPatches(dictionary& field, const dictionary& blockMeshDict)
{
    const PtrList<entry> patches(blockMeshDict.lookup("boundary"));
    const dictionary& given = field.subDict("boundaryField");
    dictionary bf;
    for (const entry& p : patches)
    {
        const word type(p.dict().get<word>("type"));
        if (isConstraint(type))
        {
            dictionary d;
            d.add("type", type);
            bf.add(p.keyword(), d);
        }
        else
        {
            bf.add(p.keyword(), given.subDict(p.keyword()));
        }
    }
    field.set("boundaryField", bf);
}

} // End namespace Foam


void Foam::writeSphCase
(
    const collisionSetup& c,
    const fileName& templates,
    const fileName& dir,
    const fileName& source
)
{
    const fileName t(templates/"sph");
    FixedList<point, 2> centres;
    FixedList<vector, 2> U;
    c.params.layout(centres, U);

    dictionary drops(tmpl::read(t/"constant/dropletProperties"));
    tmpl::set(drops, "spacing", tmpl::tokens(c.sphSpacing));
    const word names[2] = {"left", "right"};
    const scalar diameters[2] = {c.D, c.Ds};
    for (label k = 0; k < 2; ++k)
    {
        const word d("drops/" + names[k] + "/");
        tmpl::set(drops, d + "centre", tmpl::tokens(centres[k]));
        tmpl::set(drops, d + "diameter", tmpl::tokens(diameters[k]));
        tmpl::set(drops, d + "velocity", tmpl::tokens(U[k]));
    }
    tmpl::write(dir/"constant/dropletProperties", drops, source);

    // The models themselves are the template's: only the liquid's values
    dictionary props(tmpl::read(t/"constant/sphProperties"));
    tmpl::set(props, "artificialViscosity/alpha", tmpl::tokens(c.sphAlpha));
    tmpl::set(props, "equationOfState/rho0", tmpl::tokens(c.rho));
    tmpl::set(props, "equationOfState/c0", tmpl::tokens(c.c0));
    tmpl::set(props, "surfaceTension/sigma", tmpl::tokens(c.sigma));
    if (!c.sphSurfaceTension.empty())
    {
        tmpl::set
        (
            props, "surfaceTension/model",
            List<token>(1, token(c.sphSurfaceTension))
        );
    }
    tmpl::set(props, "viscosity/mu", tmpl::tokens(c.mu));
    props.merge(c.sphProperties);
    tmpl::write(dir/"constant/sphProperties", props, source);

    // A box that holds the drops until the end whatever the outcome
    // (collisionSetup::sphBound): the outcome does not depend on it
    const point hi(c.sphDomain*(c.D/2));
    const point lo(-hi);
    const List<point> box
    ({
        point(lo.x(), lo.y(), lo.z()), point(hi.x(), lo.y(), lo.z()),
        point(hi.x(), hi.y(), lo.z()), point(lo.x(), hi.y(), lo.z()),
        point(lo.x(), lo.y(), hi.z()), point(hi.x(), lo.y(), hi.z()),
        point(hi.x(), hi.y(), hi.z()), point(lo.x(), hi.y(), hi.z())
    });
    dictionary mesh(tmpl::read(t/"system/blockMeshDict"));
    tmpl::set(mesh, "vertices", tmpl::tokens(box));
    tmpl::write(dir/"system/blockMeshDict", mesh, source);

    dictionary control(tmpl::read(t/"system/controlDict"));
    tmpl::set(control, "endTime", tmpl::tokens(c.endTime));
    tmpl::set(control, "writeInterval", tmpl::tokens(c.writeInterval));
    tmpl::set(control, "maxCo", tmpl::tokens(c.sphMaxCo));
    tmpl::write(dir/"system/controlDict", control, source);

    tmpl::copy(t/"Allrun", dir/"Allrun");
}


Foam::label Foam::writeVofCase
(
    const collisionSetup& c,
    const fileName& templates,
    const fileName& dir,
    const fileName& source
)
{
    const fileName t(templates/"vof");
    const scalar R = c.D/2, dx = c.dx;
    const scalar hx = c.domain.x(), hy = c.domain.y(), hz = c.domain.z();
    const label nx = std::ceil(2*hx*R/dx);
    label nCells = 0;

    // Constructed in place: a copy would turn #remove into a plain entry
    dictionary mesh
    (
        tmpl::read
        (
            t/"system"
           /(c.headOn ? "blockMeshDict.wedge" : "blockMeshDict.halfDomain")
        )
    );
    if (c.headOn)
    {
        // A wedge of the whole cells that cover the domain
        const label nr = std::ceil(hy*R/dx);
        const scalar Lx = nx*dx/2, Lr = nr*dx;
        const scalar th = degToRad(c.wedgeAngle/2);
        const scalar yr = Lr*std::cos(th), zr = Lr*std::sin(th);
        const List<point> wedge
        ({
            point(-Lx, 0, 0), point(Lx, 0, 0), point(Lx, yr, -zr),
            point(-Lx, yr, -zr), point(Lx, yr, zr), point(-Lx, yr, zr)
        });
        tmpl::set(mesh, "vertices", tmpl::tokens(wedge));
        tmpl::set(mesh, "cells", tmpl::tokens(nx, nr, 1));
        nCells = nx*nr;
    }
    else
    {
        const label ny = std::ceil(2*hy*R/dx);
        const label nz = std::ceil(hz*R/dx);
        const scalar Lx = nx*dx/2, Ly = ny*dx/2, Lz = nz*dx;
        const List<point> box
        ({
            point(-Lx, -Ly, 0), point(Lx, -Ly, 0), point(Lx, Ly, 0),
            point(-Lx, Ly, 0), point(-Lx, -Ly, Lz), point(Lx, -Ly, Lz),
            point(Lx, Ly, Lz), point(-Lx, Ly, Lz)
        });
        tmpl::set(mesh, "vertices", tmpl::tokens(box));
        tmpl::set(mesh, "cells", tmpl::tokens(nx, ny, nz));
        nCells = nx*ny*nz;
    }
    tmpl::write(dir/"system/blockMeshDict", mesh, source);

    for (const word f : {"alpha.water", "U", "p_rgh"})
    {
        dictionary field(tmpl::read(t/"0"/f));
        matchPatches(field, mesh);
        tmpl::write(dir/"0"/f, field, source);
    }

    // The gas that stands in for the vacuum of the SPH case
    const scalar rhoG = c.rho*c.densityRatio, muG = c.mu*c.viscosityRatio;
    dictionary transport(tmpl::read(t/"constant/transportProperties"));
    tmpl::set(transport, "water/nu", tmpl::tokens(c.mu/c.rho));
    tmpl::set(transport, "water/rho", tmpl::tokens(c.rho));
    tmpl::set(transport, "gas/nu", tmpl::tokens(muG/rhoG));
    tmpl::set(transport, "gas/rho", tmpl::tokens(rhoG));
    tmpl::set(transport, "sigma", tmpl::tokens(c.sigma));
    tmpl::write(dir/"constant/transportProperties", transport, source);

    FixedList<point, 2> centres;
    FixedList<vector, 2> U;
    c.params.layout(centres, U);
    dictionary setFields(tmpl::read(t/"system/setFieldsDict"));
    const word names[2] = {"left", "right"};
    const scalar radii[2] = {c.D/2, c.Ds/2};
    for (label k = 0; k < 2; ++k)
    {
        const word d("drops/" + names[k] + "/");
        tmpl::set(setFields, d + "origin", tmpl::tokens(centres[k]));
        tmpl::set(setFields, d + "radius", tmpl::tokens(radii[k]));
        tmpl::set(setFields, d + "U", tmpl::tokens(U[k]));
    }
    tmpl::write(dir/"system/setFieldsDict", setFields, source);

    const scalar dtCap = c.capillaryDeltaT();
    dictionary control(tmpl::read(t/"system/controlDict"));
    tmpl::set(control, "endTime", tmpl::tokens(c.endTime));
    tmpl::set(control, "deltaT", tmpl::tokens(dtCap/10));
    tmpl::set(control, "writeInterval", tmpl::tokens(c.writeInterval));
    tmpl::set(control, "maxCo", tmpl::tokens(c.vofMaxCo));
    tmpl::set(control, "maxAlphaCo", tmpl::tokens(c.vofMaxCo));
    tmpl::set(control, "maxDeltaT", tmpl::tokens(dtCap));
    tmpl::set(control, "functions/dropSizes/maxDiameter", tmpl::tokens(2*c.D));
    tmpl::write(dir/"system/controlDict", control, source);

    // The drop count that sphVofCompare runs with postProcess
    dictionary regions(tmpl::read(t/"system/liquidRegions"));
    const word fo("functions/liquidRegions/");
    tmpl::set(regions, fo + "smallDiameter", tmpl::tokens(c.Ds));
    tmpl::set(regions, fo + "volumeScale", tmpl::tokens(c.volumeScale()));
    tmpl::set
    (
        regions, fo + "mirror",
        List<token>(1, token(word(c.headOn ? "false" : "true")))
    );
    tmpl::set(regions, fo + "cellSize", tmpl::tokens(c.dx));
    tmpl::write(dir/"system/liquidRegions", regions, source);

    for
    (
        const word f
      : {
            "system/fvSchemes", "system/fvSolution", "constant/g",
            "constant/turbulenceProperties", "Allrun"
        }
    )
    {
        tmpl::copy(t/f, dir/f);
    }
    return nCells;
}
