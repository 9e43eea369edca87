#include "ashgrizPoo.H"

Foam::scalar Foam::ashgrizPoo::reflexiveWeber
(
    const scalar B,
    const scalar sizeRatio
)
{
    const scalar D = sizeRatio;
    const scalar xi = 0.5*B*(1 + D);
    if (xi >= 1)
    {
        return VGREAT;
    }
    const scalar eta1 = 2*sqr(1 - xi)*Foam::sqrt(1 - sqr(xi)) - 1;
    const scalar eta2 =
        2*sqr(D - xi)*Foam::sqrt(max(sqr(D) - sqr(xi), 0)) - pow3(D);
    const scalar den = pow6(D)*eta1 + eta2;
    if (den <= 0)
    {
        return VGREAT;
    }
    return
        3*(7*Foam::pow(1 + pow3(D), 2.0/3.0) - 4*(1 + sqr(D)))*D
       *sqr(1 + pow3(D))/den;
}


Foam::scalar Foam::ashgrizPoo::stretchingWeber
(
    const scalar B,
    const scalar sizeRatio
)
{
    const scalar D = sizeRatio;
    const scalar tau = (1 - B)*(1 + D);
    const scalar phiS =
        tau > 1
      ? 1 - sqr(2 - tau)*(1 + tau)/4
      : sqr(tau)*(3 - tau)/4;
    const scalar phiL =
        tau > D
      ? 1 - sqr(2*D - tau)*(D + tau)/(4*pow3(D))
      : sqr(tau)*(3*D - tau)/(4*pow3(D));
    const scalar den =
        sqr(D)*((1 + pow3(D)) - (1 - sqr(B))*(phiS + pow3(D)*phiL));
    if (den <= 0)
    {
        return VGREAT;
    }
    return
        4*sqr(1 + pow3(D))
       *Foam::sqrt(3*(1 + D)*(1 - B)*(pow3(D)*phiS + phiL))/den;
}


Foam::collisionRegime::regime Foam::ashgrizPoo::expectedRegime
(
    const scalar We,
    const scalar B,
    const scalar sizeRatio
)
{
    if (B > 0 && We > stretchingWeber(B, sizeRatio))
    {
        return collisionRegime::regime::stretchingSeparation;
    }
    if (We > reflexiveWeber(B, sizeRatio))
    {
        return collisionRegime::regime::reflexiveSeparation;
    }
    return collisionRegime::regime::coalescence;
}
