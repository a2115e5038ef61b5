/*---------------------------------------------------------------------------*\
  pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Description
    Checked reading of the cloud's dictionary entries: every error names the
    dictionary, the keyword and the allowed values or range.

\*---------------------------------------------------------------------------*/

#ifndef dictionaryChecks_H
#define dictionaryChecks_H

#include "dictionary.H"

#include <cmath>

namespace Foam
{
namespace dictionaryChecks
{

// Stops on any keyword of dict not in allowed (typos must not pass silently)
inline void checkKeywords(const dictionary& dict, const wordList& allowed)
{
    for (const entry& e : dict)
    {
        const word& key = e.keyword();
        if (key == "FoamFile" || allowed.found(key))
        {
            continue;
        }
        FatalIOErrorInFunction(dict)
            << "Unknown keyword '" << key << "' in " << dict.name() << nl
            << "    allowed keywords: " << allowed
            << exit(FatalIOError);
    }
}


// Scalar entry with lo < value (or lo <= value) and value <= hi
inline scalar readScalarInRange
(
    const dictionary& dict,
    const word& key,
    const scalar lo,
    const scalar hi,
    const bool loIncluded = false
)
{
    const scalar value = dict.get<scalar>(key);
    const bool ok =
        std::isfinite(value)
     && (loIncluded ? value >= lo : value > lo)
     && value <= hi;
    if (!ok)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in " << dict.name() << " = " << value
            << " is outside the allowed range "
            << (loIncluded ? "[" : "(") << lo << ", " << hi << "]"
            << exit(FatalIOError);
    }
    return value;
}


inline scalar readPositive(const dictionary& dict, const word& key)
{
    return readScalarInRange(dict, key, 0, GREAT);
}


// Word entry that must be one of allowed
inline word readChoice(const dictionary& dict, const word& key, const wordList& allowed)
{
    const word value = dict.get<word>(key);
    if (!allowed.found(value))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in " << dict.name() << " = " << value
            << " is not one of the allowed values " << allowed
            << exit(FatalIOError);
    }
    return value;
}

} // End namespace dictionaryChecks
} // End namespace Foam

#endif

// ************************************************************************* //
