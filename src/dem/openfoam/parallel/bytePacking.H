/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Description
    Plain values into and out of the byte buffers that go with a particle
    moving to another processor (DEMCore's departing/arrived payload):
    appendBytes(buffer, value) appends the bytes of a trivially copyable
    value, readBytes(cursor, end, value) reads them back in the same order
    and advances the cursor (FatalError on a short buffer).

\*---------------------------------------------------------------------------*/

#ifndef bytePacking_H
#define bytePacking_H

#include "error.H"

#include <cstring>
#include <type_traits>
#include <vector>

namespace Foam
{
namespace bytePacking
{

template<class T>
inline void appendBytes(std::vector<char>& buffer, const T& value)
{
    static_assert(std::is_trivially_copyable<T>::value, "plain values only");
    const char* p = reinterpret_cast<const char*>(&value);
    buffer.insert(buffer.end(), p, p + sizeof(T));
}

template<class T>
inline void readBytes(const char*& cursor, const char* end, T& value)
{
    static_assert(std::is_trivially_copyable<T>::value, "plain values only");
    if (end - cursor < std::ptrdiff_t(sizeof(T)))
    {
        FatalErrorInFunction
            << "Internal: a particle's transfer payload is "
            << sizeof(T) - (end - cursor) << " bytes short"
            << abort(FatalError);
    }
    std::memcpy(&value, cursor, sizeof(T));
    cursor += sizeof(T);
}

} // End namespace bytePacking
} // End namespace Foam

#endif

// ************************************************************************* //
