#pragma once
// Material descriptions: elastic constants of a solid, particle materials (with density)
// and the interaction properties of a material pair (restitution, friction).
//
// The elastic solid is given by shear modulus G and Poisson ratio nu (E = 2 G (1 + nu)),
// as in the reference study. Each struct has validate(context), which throws
// InvalidParameter naming "<context>.<parameter>" and the allowed range.

#include "pneuBendDEM/Types.hpp"

#include <string>

namespace pneuBend {
namespace dem {

/// Elastic constants of a solid (particle or wall).
struct ElasticMaterial {
    double shearModulus = 1.0e7;  ///< G [Pa], > 0
    double poissonRatio = 0.3;    ///< nu, in (-1, 0.5)

    /// E = 2 G (1 + nu) [Pa].
    double youngsModulus() const;
    /// Throws InvalidParameter for G <= 0 or nu outside (-1, 0.5).
    void validate(const std::string& context) const;
};

/// A particle material: elastic constants and density.
struct ParticleMaterial {
    std::string name = "particle";
    double density = 1123.0;  ///< rho [kg/m^3], > 0
    ElasticMaterial elastic;

    void validate(const std::string& context) const;
};

/// Properties of one material pair (particle-particle or particle-wall).
struct InteractionProperties {
    double restitution = 0.4;       ///< e, in (0, 1]
    double slidingFriction = 0.3;   ///< mu_s >= 0
    double rollingFriction = 0.005; ///< mu_r >= 0 (dimensionless, CDT model)

    void validate(const std::string& context) const;
};

/// Base case of the reference study and the documented wall assumption.
namespace baseCase {
/// rho = 1123 kg/m^3, G = 1e7 Pa, nu = 0.3 (reference study).
ParticleMaterial particleMaterial();
/// e = 0.4, mu_s = 0.3, mu_r = 0.005 (reference study).
InteractionProperties particleParticle();
/// ASSUMPTION (the study gives no wall data): a steel pipe, G = 79.3 GPa, nu = 0.3
/// (E = 206 GPa). Against the soft particles this wall is practically rigid: E* differs
/// from the rigid-wall value E/(1-nu^2) by 0.01 %.
ElasticMaterial steelWall();
/// ASSUMPTION: the particle-wall pair uses the particle-particle values e = 0.4,
/// mu_s = 0.3, mu_r = 0.005.
InteractionProperties particleWall();
/// Particle radius bounds of "1.4 +- 0.25 mm" [m].
constexpr double meanRadius = 1.4e-3;
constexpr double radiusSpread = 0.25e-3;
} // namespace baseCase

} // namespace dem
} // namespace pneuBend
