#include "pneuBendDEM/Material.hpp"

#include "pneuBendDEM/ContactFormulas.hpp"

namespace pneuBend {
namespace dem {

double ElasticMaterial::youngsModulus() const
{
    return formulas::youngsModulus(shearModulus, poissonRatio);
}

void ElasticMaterial::validate(const std::string& context) const
{
    requirePositive(context + ".shearModulus", shearModulus);
    requireInRange(context + ".poissonRatio", poissonRatio, -1.0, 0.5, false, false);
}

void ParticleMaterial::validate(const std::string& context) const
{
    requirePositive(context + ".density", density);
    elastic.validate(context);
}

void InteractionProperties::validate(const std::string& context) const
{
    requireInRange(context + ".restitution", restitution, 0.0, 1.0, false, true);
    requireNonNegative(context + ".slidingFriction", slidingFriction);
    requireNonNegative(context + ".rollingFriction", rollingFriction);
}

namespace baseCase {
ParticleMaterial particleMaterial()
{
    ParticleMaterial material;
    material.name = "baseCaseParticle";
    material.density = 1123.0;
    material.elastic.shearModulus = 1.0e7;
    material.elastic.poissonRatio = 0.3;
    return material;
}

InteractionProperties particleParticle()
{
    InteractionProperties properties;
    properties.restitution = 0.4;
    properties.slidingFriction = 0.3;
    properties.rollingFriction = 0.005;
    return properties;
}

ElasticMaterial steelWall()
{
    ElasticMaterial steel;
    steel.shearModulus = 79.3e9;
    steel.poissonRatio = 0.3;
    return steel;
}

InteractionProperties particleWall()
{
    return particleParticle();
}
} // namespace baseCase

} // namespace dem
} // namespace pneuBend
