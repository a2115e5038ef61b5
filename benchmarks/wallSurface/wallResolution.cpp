// Wall-resolution comparison (issue 13): the DEM core alone on base case A's pipe (D = 50 mm,
// Lh = 10 D, R/D = 1, Lv = 20 D, system/bendGeometryDict's frame), plug gas flow 11.9 m/s
// along the pipe axis with the Schiller-Naumann drag, base-case particles injected at
// 7 m/s with Gs = 31.1 kg/m^2 s, gravity -y, dt = 1e-6 s, multi-rate outer steps of 100
// sub-steps (the gas step 1e-4 s). No gas solve: the gas is prescribed, so the comparison
// isolates the wall. The wall the particles collide with:
//   --surface exact             the exact pipe (BendPipeSurface.hpp)
//   --surface stl FILE          an STL (pneuBendMesh -stl), flat facets; with --smoothing A
//                               their smooth interpolation (feature angle A deg, SmoothedFacets.hpp)
//   --surface polyMesh DIR      the wall patch of an ascii polyMesh (constant/polyMesh)
// Output (one line per bend half, lower 0-45 deg and upper 45-90 deg by the contact point's
// bend angle, over the measuring window): pw and pp onsets per second, mean simultaneous pw
// and pp contacts, mean |Fn| per pw and pp contact, and the lost particles.
// Options: --seed S (injector seed, 12345), --warmup T (0.15 s), --measure T (0.15 s).

#include "FoamPolyMeshReader.hpp"
#include "pneuBendDEM/DEMSystem.hpp"
#include "pneuBendDEM/DragLaw.hpp"
#include "pneuBendDEM/StlFile.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace pneuBend::dem;

namespace {
constexpr double diameter = 0.05;
constexpr double pipeRadius = 0.5 * diameter;
constexpr double bendRadius = diameter;
constexpr double inletLength = 10 * diameter;
constexpr double outletLength = 20 * diameter;
constexpr double gasSpeed = 11.9;
constexpr double gasDensity = 1.225;
constexpr double gasViscosity = 1.8e-5;

/// Bend angle of a point [rad]: atan2(x, R - y) (bendGeometry.py).
double bendAngle(const Vec3& x) { return std::atan2(x.x(), bendRadius - x.y()); }

/// Plug flow along the local pipe axis.
Vec3 gasVelocity(const Vec3& x)
{
    const double theta = bendAngle(x);
    if (theta < 0.0) return Vec3(gasSpeed, 0, 0);
    if (theta > 0.5 * pi) return Vec3(0, gasSpeed, 0);
    return gasSpeed * Vec3(std::cos(theta), std::sin(theta), 0);
}

std::string option(int argc, char** argv, const std::string& name, const std::string& fallback, int after = 1)
{
    for (int k = 1; k + after < argc; ++k) {
        if (name == argv[k]) return argv[k + after];
    }
    return fallback;
}
} // namespace

int main(int argc, char** argv)
{
    const std::string surface = option(argc, argv, "--surface", "exact");
    const unsigned long seed = std::stoul(option(argc, argv, "--seed", "12345"));
    const double warmup = std::stod(option(argc, argv, "--warmup", "0.15"));
    const double measure = std::stod(option(argc, argv, "--measure", "0.15"));
    const double dt = 1e-6;
    const std::size_t subSteps = 100;

    DEMSettings settings;
    settings.gravity = Vec3(0, -9.81, 0);
    settings.reserveParticles = 20000;
    settings.multiRate.enabled = true;
    DEMSystem dem(settings);
    dem.materials().addParticleMaterial(baseCase::particleMaterial());
    dem.materials().addWallMaterial("steel", baseCase::steelWall());
    dem.materials().setParticleParticle(0, 0, baseCase::particleParticle());
    dem.materials().setParticleWall(0, 0, baseCase::particleWall());
    dem.materials().finalise();
    std::string description;
    try {
        if (surface == "exact") {
            dem.useBendPipeSurface({pipeRadius, bendRadius, inletLength, outletLength});
            description = "exact bend pipe";
        } else if (surface == "stl") {
            const std::string file = option(argc, argv, "--surface", "", 2);
            const SurfaceMesh stl = readStl(file, "--surface stl");
            dem.triangulatedSurface().addSurface(stl.points, stl.faces, stl.facePatch, true);
            const double smoothing = std::stod(option(argc, argv, "--smoothing", "0"));
            dem.useTriangulatedSurface(smoothing);
            description = file + ": " + std::to_string(stl.faces.size()) + " triangles" +
                          (smoothing > 0.0 ? ", smoothed (feature angle " + std::to_string(smoothing) + " deg)" : "");
        } else if (surface == "polyMesh") {
            const std::string dir = option(argc, argv, "--surface", "", 2);
            const pneuBendTest::FoamPatchSurface wall = pneuBendTest::readFoamPatch(dir, "wall");
            dem.walls().addSurface(wall.points, wall.faces, std::vector<int>(wall.faces.size(), 0), true);
            description = dir + ": " + std::to_string(wall.faces.size()) + " wall faces";
        } else {
            std::fprintf(stderr, "wallResolution: --surface %s is not one of exact, stl FILE, polyMesh DIR\n",
                         surface.c_str());
            return 1;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "wallResolution: %s\n", e.what());
        return 1;
    }
    dem.addOutlet(Outlet::plane("outlet", Vec3(bendRadius, bendRadius + outletLength, 0), Vec3::UnitY(), pipeRadius));
    dem.addOutlet(Outlet::plane("inletBackflow", Vec3(-inletLength, 0, 0), -Vec3::UnitX(), pipeRadius));
    InjectorSettings injector;
    injector.name = "inlet";
    injector.massFlowRate = InjectorSettings::massFlowFromFlux(31.1, pi * pipeRadius * pipeRadius);
    injector.velocity = Vec3(7.0, 0, 0);
    injector.seed = seed;
    dem.addInjector(injector, InjectionRegion::disc(Vec3(-inletLength + 1e-4, 0, 0), Vec3::UnitX(), pipeRadius),
                    SizeDistribution::baseCaseUniform());
    dem.setExternalForceCallback([&dem](ParticleStore& p, double) {
        const std::uint8_t* skip = dem.externalForceSkips();
        for (std::size_t i = 0; i < p.ownedCount(); ++i) {
            if (skip && skip[i]) continue;
            const Vec3 u = gasVelocity(p.position[i]);
            double force[3];
            drag::dragForce(u.data(), p.velocity[i].data(), p.radius[i], gasDensity, gasViscosity, force);
            p.externalForce[i] = Vec3(force[0], force[1], force[2]);
        }
    });
    dem.setContactRegionClassifier(2, [](const ContactPointInfo& info) {
        const double theta = bendAngle(info.point);
        if (theta < 0.0 || theta > 0.5 * pi) return -1;
        return theta < 0.25 * pi ? 0 : 1;
    });
    auto run = [&](double duration) {
        const std::size_t outer = static_cast<std::size_t>(duration / (dt * subSteps) + 0.5);
        for (std::size_t k = 0; k < outer; ++k) dem.advance(dt, subSteps);
    };
    run(warmup);
    dem.resetContactStatistics();
    run(measure);
    const ContactStatistics& statistics = dem.contactStatistics();
    const double steps = static_cast<double>(statistics.steps);
    std::printf("# wall: %s; seed %lu; window %.3g s after %.3g s; %zu particles at the end, lost %llu\n",
                description.c_str(), seed, measure, warmup, dem.particles().ownedCount(),
                static_cast<unsigned long long>(dem.massAccount().lostCount));
    std::printf("# half  pwOnsets/s  ppOnsets/s  meanPwContacts  meanPpContacts  meanPwFn[N]  meanPpFn[N]\n");
    for (std::size_t r = 0; r < statistics.regions.size(); ++r) {
        const RegionContactTotals& t = statistics.regions[r];
        std::printf("%s %.6g %.6g %.6g %.6g %.6g %.6g\n", r == 0 ? "lower" : "upper", t.pwOnsets / measure,
                    t.ppOnsets / measure, t.pwContacts / steps, t.ppContacts / steps,
                    t.pwContacts ? t.pwNormalForceSum / t.pwContacts : 0.0,
                    t.ppContacts ? t.ppNormalForceSum / t.ppContacts : 0.0);
    }
    return 0;
}
