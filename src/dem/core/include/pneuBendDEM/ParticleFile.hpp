#pragma once
// Reads particles for manual injection from a simple text file.
//
// One particle a line: x y z vx vy vz wx wy wz radius [material]
// (SI units; '#' starts a comment; blank lines ignored). Bad lines throw
// InvalidParameter naming the line number.

#include "pneuBendDEM/ParticleStore.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace pneuBend {
namespace dem {

std::vector<ParticleInit> readParticleFile(std::istream& in, const std::string& sourceName = "particles");
std::vector<ParticleInit> readParticleFile(const std::string& path);

} // namespace dem
} // namespace pneuBend
