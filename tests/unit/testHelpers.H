// Shared helpers of the unit tests: particle sets and model dictionaries
#ifndef testHelpers_H
#define testHelpers_H

#include "sphParticles.H"
#include "dictionary.H"
#include "IStringStream.H"
#include "Random.H"
#include "error.H"

#include <gtest/gtest.h>
#include <ostream>
#include <string>
#include <vector>

namespace Foam
{

//- Print vectors in GoogleTest messages
inline std::ostream& operator<<(std::ostream& os, const vector& v)
{
    return os << '(' << v.x() << ' ' << v.y() << ' ' << v.z() << ')';
}

} // End namespace Foam


namespace sphTest
{

using namespace Foam;

//- The message of the FatalIOError (Foam::IOerror) that f throws; a test
//  failure if f throws another error or none
template<class F>
std::string ioErrorOf(const F& f)
{
    try
    {
        f();
    }
    catch (const IOerror& err)
    {
        return err.message();
    }
    catch (const error& err)
    {
        ADD_FAILURE() << "a FatalError, not a FatalIOError: " << err.message();
        return "";
    }
    ADD_FAILURE() << "no error";
    return "";
}

//- Expect f to stop with a FatalIOError whose message holds every word
template<class F>
void expectIOError(const F& f, const std::vector<std::string>& words)
{
    const std::string msg(ioErrorOf(f));
    for (const std::string& w : words)
    {
        EXPECT_NE(msg.find(w), std::string::npos)
            << "'" << w << "' is not in: " << msg;
    }
}

//- Dictionary from text
inline dictionary dictFromString(const std::string& text)
{
    IStringStream is(text);
    return dictionary(is);
}

//- Cubic lattice of n^3 particles of spacing dx, density rho0
inline sphParticles lattice(const label n, const scalar dx, const scalar rho0)
{
    return sphParticles::cube(n, dx, rho0);
}

//- Particles of water at rest density 1000 at the points, each of the
//  mass of a lattice cell dx^3, with velocity U, in drop dropId, numbered
//  from firstId
inline sphParticles cloudAt
(
    const UList<vector>& pts,
    const scalar dx,
    const vector& U = Zero,
    const label dropId = 0,
    const label firstId = 0
)
{
    sphParticles cloud;
    cloud.setSize(pts.size());
    forAll(pts, k)
    {
        cloud.x[k] = pts[k];
        cloud.U[k] = U;
        cloud.rho[k] = 1000;
        cloud.mass[k] = 1000*pow3(dx);
        cloud.dropId[k] = dropId;
        cloud.origId[k] = firstId + k;
    }
    return cloud;
}

//- Particles at random positions in a cube of side L
inline sphParticles randomCloud(const label n, const scalar L, const label seed)
{
    Random rnd(seed);
    sphParticles cloud;
    cloud.setSize(n);
    for (label i = 0; i < n; ++i)
    {
        cloud.x[i] = L*rnd.sample01<vector>();
        cloud.U[i] = rnd.sample01<vector>() - vector::uniform(0.5);
        cloud.rho[i] = 1000*(1 + 0.01*(rnd.sample01<scalar>() - 0.5));
        cloud.mass[i] = 1e-15*(1 + 0.2*rnd.sample01<scalar>());
        cloud.dropId[i] = i % 2;
        cloud.origId[i] = i;
    }
    return cloud;
}

//- sphProperties text with the given density treatment and options
inline std::string sphPropertiesText
(
    const std::string& treatment,
    const std::string& reinit = "none",
    const std::string& kernel = "cubicBSpline"
)
{
    return
        "kernel " + kernel + "; hByDx 1.3; densityTreatment " + treatment + ";"
        " densityReinitialisation { model " + reinit + "; interval 0; }"
        " XSPH { epsilon 0.5; } artificialViscosity { alpha 0.1; beta 0.1; }"
        " internalEnergy true;"
        " equationOfState { model MieGruneisen; rho0 1000; A1 2.2e9;"
        " A2 9.54e9; A3 1.46e10; C1 2.2e9; C2 0; }";
}

//- Index in the (reordered) cloud of the particle of original index id,
//  -1 if it is not there
inline label byOrigId(const sphParticles& c, const label id)
{
    forAll(c.origId, i)
    {
        if (c.origId[i] == id) return i;
    }
    return -1;
}

//- Sums over a cloud of its rates: net force and torque (about the origin),
//  the kinetic and internal power, and the sums of their magnitudes
struct rateSums
{
    vector force = Zero, torque = Zero;
    scalar forceScale = 0, torqueScale = 0;
    scalar kineticPower = 0, internalPower = 0, powerScale = 0;
};

inline rateSums sumRates(const sphParticles& c)
{
    rateSums s;
    forAll(c.x, i)
    {
        const vector f(c.mass[i]*c.dUdt[i]);
        s.force += f;
        s.forceScale += mag(f);
        s.torque += c.x[i] ^ f;
        s.torqueScale += mag(c.x[i])*mag(f);
        s.kineticPower += c.U[i] & f;
        s.internalPower += c.mass[i]*c.dedt[i];
        s.powerScale += mag(c.U[i] & f);
    }
    return s;
}

} // End namespace sphTest

#endif
