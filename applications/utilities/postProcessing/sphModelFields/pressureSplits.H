/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Description
    sphModelFields' splits of the surface forces that carry a pressure:
    pairwiseForce's virial pressures, and colourVariation's grid force, the
    SPH gradient of its surface pressure P and that of the equation of
    state's pressure, each alone.

\*---------------------------------------------------------------------------*/

#ifndef sphModelFieldsPressureSplits_H
#define sphModelFieldsPressureSplits_H

#include "modelFieldsWrite.H"
#include "pairwiseForce.H"
#include "colourVariation.H"

namespace Foam
{

//- The equation of state's pressure of each particle, plus offset
inline scalarField eosPressures(const sphSystem& sph, const scalar offset)
{
    const sphParticles& cloud = sph.cloud();
    scalarField p(cloud.size());
    forAll(p, i)
    {
        p[i] = sph.eos().p(cloud.rho[i], cloud.e[i]) + offset;
    }
    return p;
}


inline void writePairPressure(const Time& runTime, const sphSystem& sph)
{
    const auto* model = modelOf<surfaceTensions::pairwiseForce>(sph);
    if (!model)
    {
        return;
    }
    const sphParticles& cloud = sph.cloud();
    const sphKernel& kernel = sph.kernel();
    const scalarField& rho = cloud.rho;
    const scalarField& m = cloud.mass;

    scalarField pPair(cloud.size(), Zero);
    model->addPressure(cloud, rho, sph.neighbours(), kernel, pPair);
    Info<< "    pairwiseForce: strength " << model->strength() << " N, offset "
        << model->pressureOffset() << " Pa" << endl;

    // p_v = rho/(6 m) sum_j r_ij . F_ij
    const scalarField virialPair(3*m*pPair/rho);

    const scalarField pEos(eosPressures(sph, model->pressureOffset()));
    const bool continuity =
        sph.treatment() == sphSystem::densityTreatment::continuity;
    scalarField virialPressure(cloud.size(), Zero);
    sph.neighbours().forEachNeighbour
    (
        cloud.x,
        kernel.rSupport2(),
        [&](const label i, const label j, const vector&, const scalar r2)
        {
            scalar W, F;
            kernel.WF(r2, W, F);
            // The pair term of sphSystem's pressure gradient
            const scalar Pij =
                pressurePair(continuity, pEos[i], pEos[j], rho[i], rho[j]);
            virialPressure[i] -= 0.5*m[i]*m[j]*Pij*F*r2;
        }
    );

    const labelList& written = cloud.origId;
    writeField(runTime, "pPair", written, pPair);
    writeField(runTime, "virialPair", written, virialPair);
    writeField(runTime, "virialPressure", written, virialPressure);
}


inline void writeColourForces(const Time& runTime, const sphSystem& sph)
{
    const auto* model = modelOf<surfaceTensions::colourVariation>(sph);
    if (!model)
    {
        return;
    }
    const sphParticles& cloud = sph.cloud();
    const sphKernel& kernel = sph.kernel();
    const scalarField& rho = cloud.rho;
    const scalarField& m = cloud.mass;

    // The grid's force -dE/dx with the uniform part that keeps the centre
    // of mass (as colourVariation's pair term applies it), and P
    vectorField Dx;
    scalarField P;
    model->gradients(cloud, rho, kernel, Dx, P);
    const vector aBar(sum(Dx)/sum(m));
    const vectorField colourForce(m*aBar - Dx);

    const scalarField pEos(eosPressures(sph, 0));

    // The SPH pressure gradient's forces of P and of the equation of
    // state's p, each alone, in the solver's pair form
    const bool continuity =
        sph.treatment() == sphSystem::densityTreatment::continuity;
    vectorField colourPressureForce(cloud.size(), Zero);
    vectorField pressureForce(cloud.size(), Zero);
    sph.neighbours().forEachNeighbour
    (
        cloud.x,
        kernel.rSupport2(),
        [&](const label i, const label j, const vector& rij, const scalar r2)
        {
            scalar W, F;
            kernel.WF(r2, W, F);
            const scalar mmF = m[i]*m[j]*F;
            const scalar PP =
                pressurePair(continuity, P[i], P[j], rho[i], rho[j]);
            const scalar pp =
                pressurePair(continuity, pEos[i], pEos[j], rho[i], rho[j]);
            colourPressureForce[i] -= (mmF*PP)*rij;
            pressureForce[i] -= (mmF*pp)*rij;
        }
    );

    const labelList& written = cloud.origId;
    writeField(runTime, "colourForce", written, colourForce);
    writeField(runTime, "colourPressure", written, P);
    writeField(runTime, "colourPressureForce", written, colourPressureForce);
    writeField(runTime, "pressureEos", written, pEos);
    writeField(runTime, "pressureForce", written, pressureForce);
}

} // End namespace Foam

#endif
