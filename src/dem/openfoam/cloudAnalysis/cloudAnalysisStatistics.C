/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

// cloudAnalysis: the cross-section statistics (the exact area of a strip of
// the pipe's circle, the rope dispersion over the strips).

#include "cloudAnalysis.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::cloudAnalysis::stripArea
(
    const scalar r,
    const scalar a,
    const scalar b
)
{
    auto F = [](scalar u)
    {
        u = std::min(scalar(1), std::max(scalar(-1), u));
        return u*std::sqrt(1 - u*u) + std::asin(u);
    };
    return r*r*(F(b/r) - F(a/r));
}


Foam::scalar Foam::cloudAnalysis::dispersion
(
    const std::vector<double>& count,
    const std::vector<double>& area
)
{
    double N = 0, A = 0;
    for (std::size_t i = 0; i < count.size(); ++i)
    {
        N += count[i];
        A += area[i];
    }
    if (N <= 0 || A <= 0)
    {
        return 0;
    }
    const double mean = N/A;
    double var = 0;
    for (std::size_t i = 0; i < count.size(); ++i)
    {
        const double c = count[i]/area[i] - mean;
        var += area[i]*c*c;
    }
    return std::sqrt(var/A)/mean;
}


// ************************************************************************* //
