#include "pneuBendDEM/Types.hpp"

#include <cmath>
#include <sstream>

namespace pneuBend {
namespace dem {

namespace {
std::string formatOutOfRange(const std::string& parameter, double value, const std::string& range)
{
    std::ostringstream message;
    message.precision(17);
    message << parameter << " = " << value << " is outside the allowed range " << range;
    return message.str();
}

std::string formatRange(double lo, double hi, bool loIncluded, bool hiIncluded)
{
    std::ostringstream range;
    range << (loIncluded ? "[" : "(") << lo << ", " << hi << (hiIncluded ? "]" : ")");
    return range.str();
}
} // namespace

InvalidParameter::InvalidParameter(const std::string& parameter, double value,
                                   const std::string& allowedRange)
    : std::invalid_argument(formatOutOfRange(parameter, value, allowedRange)), parameter_(parameter)
{
}

InvalidParameter::InvalidParameter(const std::string& parameter, const std::string& message)
    : std::invalid_argument(parameter + ": " + message), parameter_(parameter)
{
}

void requireInRange(const std::string& parameter, double value, double lo, double hi,
                    bool loIncluded, bool hiIncluded)
{
    const bool aboveLo = loIncluded ? value >= lo : value > lo;
    const bool belowHi = hiIncluded ? value <= hi : value < hi;
    if (!(aboveLo && belowHi) || std::isnan(value)) {
        throw InvalidParameter(parameter, value, formatRange(lo, hi, loIncluded, hiIncluded));
    }
}

void requirePositive(const std::string& parameter, double value)
{
    if (!(value > 0.0) || !std::isfinite(value)) {
        throw InvalidParameter(parameter, value, "(0, inf)");
    }
}

void requireNonNegative(const std::string& parameter, double value)
{
    if (!(value >= 0.0) || !std::isfinite(value)) {
        throw InvalidParameter(parameter, value, "[0, inf)");
    }
}

void requireFinite(const std::string& parameter, const Vec3& value)
{
    if (!value.allFinite()) {
        throw InvalidParameter(parameter, "must have finite components");
    }
}

} // namespace dem
} // namespace pneuBend
