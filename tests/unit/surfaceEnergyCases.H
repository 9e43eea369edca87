// Clouds and systems shared by the tests of the surface-energy models
// (areaEnergy, colourVariation): lattice balls, jittered and moving
#ifndef surfaceEnergyCases_H
#define surfaceEnergyCases_H

#include "sphSystem.H"
#include "sphKernel.H"
#include "cellLinkedList.H"
#include "testHelpers.H"
#include <utility>

namespace sphTest
{

using namespace Foam;

const scalar energyDx = 1e-6;

inline autoPtr<sphKernel> makeEnergyKernel(const word& type = "cubicBSpline")
{
    return sphKernel::New
    (
        dictFromString("kernel " + type + "; hByDx 1.3;"), energyDx
    );
}

//- The model of a surfaceTension dictionary's text
inline autoPtr<surfaceTension> makeEnergyModel(const std::string& text)
{
    return surfaceTension::New(dictFromString(text), energyDx);
}

//- The surfaceTension dictionary of model with sigma
inline std::string modelText(const std::string& model, const scalar sigma)
{
    return
        "surfaceTension { model " + model + "; sigma "
      + std::to_string(sigma) + "; }";
}

//- sphProperties of an inviscid run of model (Tait with the given extra
//  entries) with the given density treatment
inline std::string inviscidText
(
    const std::string& model,
    const std::string& treatment,
    const std::string& eos
)
{
    return
        "kernel cubicBSpline; hByDx 1.3; densityTreatment " + treatment + ";"
        " densityReinitialisation { model none; interval 0; }"
        " XSPH { epsilon 0; } viscosity { model none; }"
        " internalEnergy true;"
        " equationOfState { model Tait; rho0 1000; c0 20; gamma 7;" + eos + " }"
        + modelText(model, 0.0728);
}

//- The inviscid system of the cloud with random velocities (and, with
//  jitterRho, densities within 1% of rho0), its rates evaluated
inline autoPtr<sphSystem> startedInviscid
(
    const std::string& model,
    sphParticles&& cloud,
    const label seed,
    const bool jitterRho,
    const std::string& treatment,
    const std::string& eos
)
{
    Random rnd(seed);
    forAll(cloud.x, i)
    {
        cloud.U[i] = rnd.sample01<vector>() - vector::uniform(0.5);
        if (jitterRho)
        {
            cloud.rho[i] = 1000*(1 + 0.02*(rnd.sample01<scalar>() - 0.5));
        }
    }
    autoPtr<sphSystem> sph
    (
        new sphSystem
        (
            dictFromString(inviscidText(model, treatment, eos)),
            std::move(cloud),
            energyDx,
            boundBox(point::uniform(-1), point::uniform(1))
        )
    );
    sph->start();
    return sph;
}

//- A ball of lattice sites of radius R/dx, each moved at random by up to
//  jitter dx
inline sphParticles jitteredBall(const scalar RbyDx, const scalar jitter)
{
    Random rnd(3);
    const label n = label(RbyDx) + 1;
    DynamicList<point> pts;
    for (label a = -n; a <= n; ++a)
        for (label b = -n; b <= n; ++b)
            for (label c = -n; c <= n; ++c)
                if (a*a + b*b + c*c <= sqr(RbyDx))
                {
                    pts.append
                    (
                        energyDx*(vector(a, b, c)
                      + jitter*(rnd.sample01<vector>() - vector::uniform(0.5)))
                    );
                }
    return cloudAt(pts, energyDx);
}

//- A jittered ball binned for its neighbours, with a surface model
struct ballCase
{
    autoPtr<sphKernel> kernel;
    cellLinkedList neighbours;
    sphParticles cloud;
    autoPtr<surfaceTension> model;

    ballCase(const std::string& modelName, const scalar RbyDx, const scalar jitter)
    :
        kernel(makeEnergyKernel()),
        neighbours(kernel->rSupport()),
        model(makeEnergyModel(modelText(modelName, 0.0728)))
    {
        cloud = jitteredBall(RbyDx, jitter);
        rebin();
    }

    //- Re-bin after a move of the particles
    void rebin()
    {
        labelList newToOld;
        neighbours.build(cloud.x, newToOld);
        cloud.reorder(newToOld);
    }

    vectorField forces()
    {
        vectorField a(cloud.size(), Zero);
        model->addAcceleration(cloud, cloud.rho, neighbours, kernel(), a);
        return cloud.mass*a;
    }

    scalar energy() const
    {
        return model->surfaceEnergy(cloud, neighbours, kernel());
    }

    //- |total force|/sum |f| and |total torque|/sum |x||f|
    std::pair<scalar, scalar> momentumResiduals()
    {
        const vectorField f(forces());
        vector F(Zero), T(Zero);
        scalar fScale = 0, tScale = 0;
        forAll(f, i)
        {
            F += f[i];
            T += cloud.x[i] ^ f[i];
            fScale += mag(f[i]);
            tScale += mag(cloud.x[i])*mag(f[i]);
        }
        return {mag(F)/fScale, mag(T)/tScale};
    }
};

//- The powers into kinetic and internal energy of the started system's
//  rates against the rate of change of its surface energy along the motion
//  (positions by U, densities by drhodt): |sum| over its scale
inline scalar surfacePowerImbalance(const sphSystem& sph)
{
    const sphParticles& c = sph.cloud();
    const rateSums r(sumRates(c));
    const scalar eps = 1e-7*energyDx;
    auto energyAt = [&](const scalar t)
    {
        sphParticles moved(c);
        moved.x += t*c.U;
        moved.rho += t*c.drhodt;
        return sph.surfaceTensionModel().surfaceEnergy
        (
            moved, sph.neighbours(), sph.kernel()
        );
    };
    const scalar dEdt = (energyAt(eps) - energyAt(-eps))/(2*eps);
    if (!(mag(dEdt) > 0)) return GREAT;
    return
        mag(r.kineticPower + r.internalPower + dEdt)
       /(r.powerScale + mag(dEdt));
}

} // End namespace sphTest

#endif
