#include "bendGeometry.H"
#include "IOdictionary.H"
#include "Time.H"
#include "mathematicalConstants.H"

#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

// Entry in (lo, hi] with a default; the error names the dictionary, the
// entry and the range (the ranges of bendGeometry.py)
scalar entryIn
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const scalar lo,
    const scalar hi,
    const char* why
)
{
    const scalar value = dict.getOrDefault<scalar>(key, deflt);
    if (!std::isfinite(value) || value <= lo || value > hi)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in " << dict.name() << " = " << value
            << " is outside the allowed range (" << lo << ", " << hi << "]"
            << (why[0] ? ": " : "") << why << exit(FatalIOError);
    }
    return value;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bendGeometry::bendGeometry(const objectRegistry& obr)
{
    IOdictionary dict
    (
        IOobject
        (
            "bendGeometryDict",
            obr.time().system(),
            obr,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    source = dict.objectPath();
    D = entryIn(dict, "D", 0.05, 0, GREAT, "the pipe diameter [m]");
    const scalar RbyD = dict.getOrDefault<scalar>("RbyD", 1);
    if (RbyD != 0)
    {
        entryIn
        (
            dict, "RbyD", 1, 0.5, GREAT,
            "R/D = 0 is the mitre, a smooth bend needs R > D/2"
        );
    }
    Lh = entryIn(dict, "LhByD", 10, 0, GREAT, "")*D;
    Lv = entryIn(dict, "LvByD", 20, 0, GREAT, "")*D;
    Lc = entryIn(dict, "cornerLengthByD", 1, 0, GREAT, "")*D;
    r = 0.5*D;
    R = RbyD*D;
    mitre = RbyD == 0;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::bendGeometry::axialDistance(const point& p) const
{
    if (mitre)
    {
        return p.x() + p.y() < 0 ? Lh + p.x() : Lh + p.y();
    }
    if (p.x() < 0)
    {
        return Lh + p.x();
    }
    if (p.y() < R)
    {
        return Lh + R*std::atan2(p.x(), R - p.y());
    }
    return Lh + R*constant::mathematical::piByTwo + p.y() - R;
}


Foam::scalar Foam::bendGeometry::axialLength() const
{
    return Lh + R*constant::mathematical::piByTwo + Lv;
}


// ************************************************************************* //
