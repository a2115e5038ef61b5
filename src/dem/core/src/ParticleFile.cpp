#include "pneuBendDEM/ParticleFile.hpp"

#include <fstream>
#include <sstream>

namespace pneuBend {
namespace dem {

std::vector<ParticleInit> readParticleFile(std::istream& in, const std::string& sourceName)
{
    std::vector<ParticleInit> particles;
    std::string line;
    int lineNumber = 0;
    while (std::getline(in, line)) {
        ++lineNumber;
        const std::size_t comment = line.find('#');
        if (comment != std::string::npos) line.erase(comment);
        std::istringstream fields(line);
        std::string probe;
        if (!(fields >> probe)) continue;
        fields.seekg(0);
        fields.clear();
        ParticleInit p;
        double v[10];
        for (double& value : v) {
            if (!(fields >> value)) {
                throw InvalidParameter(sourceName + ":" + std::to_string(lineNumber),
                                       "expected 'x y z vx vy vz wx wy wz radius [material]'");
            }
        }
        p.position = Vec3(v[0], v[1], v[2]);
        p.velocity = Vec3(v[3], v[4], v[5]);
        p.angularVelocity = Vec3(v[6], v[7], v[8]);
        p.radius = v[9];
        int material = 0;
        if (fields >> material) p.material = material;
        requirePositive(sourceName + ":" + std::to_string(lineNumber) + ".radius", p.radius);
        particles.push_back(p);
    }
    return particles;
}

std::vector<ParticleInit> readParticleFile(const std::string& path)
{
    std::ifstream in(path);
    if (!in) throw InvalidParameter("particleFile", "cannot open '" + path + "'");
    return readParticleFile(in, path);
}

} // namespace dem
} // namespace pneuBend
