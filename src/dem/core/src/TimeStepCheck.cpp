#include "pneuBendDEM/TimeStepCheck.hpp"

#include "pneuBendDEM/ContactFormulas.hpp"

#include <algorithm>
#include <sstream>

namespace pneuBend {
namespace dem {

TimeStepReport checkTimeStep(double dt, double minRadius, int material, const MaterialPairTable& table,
                             double maxImpactSpeed)
{
    requirePositive("timeStep", dt);
    requirePositive("minRadius", minRadius);
    requirePositive("maxImpactSpeed", maxImpactSpeed);
    if (!table.finalised()) throw std::logic_error("checkTimeStep: material table not finalised");
    const ParticleMaterial& particle = table.particleMaterial(material);
    TimeStepReport report;
    report.rayleighTime = formulas::rayleighTime(minRadius, particle.density, particle.elastic.shearModulus,
                                                 particle.elastic.poissonRatio);
    report.rayleighRatio = dt / report.rayleighTime;
    const double mass = formulas::sphereMass(minRadius, particle.density);
    // Particle-particle (equal smallest spheres): m* = m/2, R* = R/2.
    double contactTime = formulas::hertzContactTime(0.5 * mass, 0.5 * minRadius,
                                                    table.particleParticle(material, material).effectiveYoungsModulus,
                                                    maxImpactSpeed);
    for (int w = 0; w < table.wallMaterialCount(); ++w) {
        contactTime = std::min(contactTime,
                               formulas::hertzContactTime(mass, minRadius,
                                                          table.particleWall(material, w).effectiveYoungsModulus,
                                                          maxImpactSpeed));
    }
    report.contactTime = contactTime;
    report.stepsPerContact = contactTime / dt;
    if (report.rayleighRatio > 0.3 || report.stepsPerContact < 10.0) {
        report.status = TimeStepReport::Status::error;
    } else if (report.rayleighRatio > 0.2 || report.stepsPerContact < 20.0) {
        report.status = TimeStepReport::Status::warning;
    }
    std::ostringstream message;
    message << "dt = " << dt << " s: dt/T_R = " << report.rayleighRatio << " (T_R = " << report.rayleighTime
            << " s, limit 0.2 warning / 0.3 error), " << report.stepsPerContact
            << " steps per Hertz contact at " << maxImpactSpeed << " m/s (t_c = " << report.contactTime
            << " s, limit 20 warning / 10 error)";
    report.message = (report.status == TimeStepReport::Status::ok        ? "ok: "
                      : report.status == TimeStepReport::Status::warning ? "warning: "
                                                                          : "error: ") +
                     message.str();
    return report;
}

} // namespace dem
} // namespace pneuBend
