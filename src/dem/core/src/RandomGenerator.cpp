#include "pneuBendDEM/RandomGenerator.hpp"

#include <cmath>
#include <istream>
#include <ostream>
#include <stdexcept>

namespace pneuBend {
namespace dem {

double RandomGenerator::standardNormal()
{
    // Box-Muller: sqrt(-2 ln u1) cos(2 pi u2), u1 in (0, 1].
    const double u1 = 1.0 - uniform01();
    const double u2 = uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
}

void RandomGenerator::write(std::ostream& out) const
{
    out << engine_;
}

void RandomGenerator::read(std::istream& in)
{
    in >> engine_;
    if (!in) {
        throw std::runtime_error("RandomGenerator::read: bad generator state");
    }
}

} // namespace dem
} // namespace pneuBend
