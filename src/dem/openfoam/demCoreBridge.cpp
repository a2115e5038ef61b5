// pneuBend: implementation of the plain C++ facade over the DEM core.
// Compiled at -std=c++17 (see Make/options); includes no OpenFOAM header.

#include "demCoreBridge.H"

#include "pneuBendDEM/DEMSystem.hpp"
#include "pneuBendDEM/DomainExchange.hpp"
#include "pneuBendDEM/DecomposedState.hpp"
#include "pneuBendDEM/ParticleFile.hpp"
#include "pneuBendDEM/ContactFormulas.hpp"
#include "pneuBendDEM/StlFile.hpp"

#include <algorithm>
#include <cmath>

#include <map>
#include <sstream>

namespace pneuBend
{
namespace coupling
{

namespace
{

using dem::Vec3;

static_assert(sizeof(Vec3) == 3*sizeof(double), "Vec3 must be three packed doubles");

// Flat view of a vector of Vec3 (nullptr when empty)
double* flat(std::vector<Vec3>& v)
{
    return v.empty() ? nullptr : v.front().data();
}

std::vector<Vec3> toPoints(const FaceSet& faces)
{
    std::vector<Vec3> points(faces.points.size()/3);
    for (std::size_t i = 0; i < points.size(); ++i)
    {
        points[i] = Vec3(faces.points[3*i], faces.points[3*i + 1], faces.points[3*i + 2]);
    }
    return points;
}

// Runs f, translating the core's InvalidParameter into CoreError
template<class F>
auto guarded(F&& f) -> decltype(f())
{
    try
    {
        return f();
    }
    catch (const dem::InvalidParameter& e)
    {
        throw CoreError(e.parameter(), e.what());
    }
}

dem::InteractionProperties toInteraction(const PairData& d)
{
    dem::InteractionProperties p;
    p.restitution = d.restitution;
    p.slidingFriction = d.slidingFriction;
    p.rollingFriction = d.rollingFriction;
    return p;
}

dem::ElasticMaterial toElastic(const ElasticData& d)
{
    dem::ElasticMaterial m;
    m.shearModulus = d.shearModulus;
    m.poissonRatio = d.poissonRatio;
    return m;
}

// The core's view of the adapter's process exchange
class ExchangeAdapter
:
    public dem::DomainExchange
{
    ProcessExchange& exchange_;

public:
    explicit ExchangeAdapter(ProcessExchange& exchange) : exchange_(exchange) {}

    int rank() const override { return exchange_.rank(); }
    int processCount() const override { return exchange_.processCount(); }
    bool anyOf(bool flag) override { return exchange_.anyOf(flag); }
    double maxOf(double value) override { return exchange_.maxOf(value); }
    void exchangeBytes
    (
        const std::vector<std::vector<char>>& send,
        std::vector<std::vector<char>>& received
    ) override
    {
        exchange_.exchangeBytes(send, received);
    }
};

} // namespace


struct DEMCore::Impl
{
    dem::DEMSystem system;
    std::unique_ptr<ExchangeAdapter> exchange;
    std::vector<ParticleDeparture> departures;
    int particleMaterial = 0;
    int wallMaterial = 0;
    bool finalised = false;

    explicit Impl(const dem::DEMSettings& s) : system(s) {}

    void finalise()
    {
        if (!finalised)
        {
            system.materials().finalise();
            finalised = true;
        }
    }
};


std::string mergeDecomposedStates(const std::vector<std::string>& states)
{
    return guarded([&]() { return dem::mergeDecomposedStates(states); });
}


std::vector<std::string> splitSerialState
(
    const std::string& state,
    int processCount,
    const std::function<int(std::uint64_t id, const double* position)>&
        ownerRank,
    const std::vector<double>& particleDensity
)
{
    return guarded([&]() {
        return dem::splitSerialState
        (
            state, processCount,
            [&ownerRank](dem::ParticleId id, const Vec3& x)
            {
                return ownerRank(std::uint64_t(id), x.data());
            },
            particleDensity
        );
    });
}


DEMCore::DEMCore(const CoreSettings& s)
{
    guarded([&]() {
        dem::DEMSettings settings;
        settings.gravity = Vec3(s.gravity[0], s.gravity[1], s.gravity[2]);
        settings.skin = s.skin;
        settings.contactModel.normalTangential = dem::normalTangentialModelByName(s.normalTangentialModel);
        settings.contactModel.rolling = dem::rollingModelByName(s.rollingModel);
        settings.contactModel.normalDamping = dem::normalDampingByName(s.normalDamping);
        settings.contactModel.particleParticleContacts = s.particleParticleContacts;
        settings.multiRate.enabled = s.multiRate;
        settings.multiRate.maxReach = s.multiRateMaxReach;
        settings.multiRate.accelerationSafety = s.multiRateAccelerationSafety;
        settings.multiRate.margin = s.multiRateMargin;
        settings.validate();
        impl_.reset(new Impl(settings));

        dem::ParticleMaterial particle;
        particle.name = "particle";
        particle.density = s.particleDensity;
        particle.elastic = toElastic(s.particleElastic);
        particle.validate("particle");
        dem::ElasticMaterial wall = toElastic(s.wallElastic);
        wall.validate("wall");

        auto& table = impl_->system.materials();
        impl_->particleMaterial = table.addParticleMaterial(particle);
        impl_->wallMaterial = table.addWallMaterial("wall", wall);
        const dem::InteractionProperties pp = toInteraction(s.particleParticle);
        const dem::InteractionProperties pw = toInteraction(s.particleWall);
        pp.validate("particleParticle");
        pw.validate("particleWall");
        table.setParticleParticle(impl_->particleMaterial, impl_->particleMaterial, pp);
        table.setParticleWall(impl_->particleMaterial, impl_->wallMaterial, pw);
        return 0;
    });
}


DEMCore::~DEMCore() = default;


void DEMCore::addWalls(const FaceSet& faces)
{
    guarded([&]() {
        impl_->system.walls().addSurface(toPoints(faces), faces.faces, faces.facePatch, true);
        for (int patch : faces.facePatch)
        {
            impl_->system.setPatchWallMaterial(patch, impl_->wallMaterial);
        }
        impl_->system.wallsChanged();
        return 0;
    });
}


double DEMCore::useBendPipeSurface
(
    double pipeRadius,
    double bendRadius,
    double inletLength,
    double outletLength
)
{
    return guarded([&]() {
        dem::BendPipeGeometry geometry;
        geometry.pipeRadius = pipeRadius;
        geometry.bendRadius = bendRadius;
        geometry.inletLength = inletLength;
        geometry.outletLength = outletLength;
        impl_->system.useBendPipeSurface(geometry);
        const dem::BendPipeSurface& surface = *impl_->system.bendPipeSurface();
        double deviation = 0.0;
        for (const dem::WallFacet& facet : impl_->system.walls().facets())
        {
            for (const Vec3* v : {&facet.vertexA, &facet.vertexB, &facet.vertexC})
            {
                deviation = std::max(deviation, std::abs(surface.distanceToWall(*v)));
            }
        }
        return deviation;
    });
}


std::size_t DEMCore::useTriangulatedSurface
(
    const std::string& stlFile,
    bool normalsPointOutOfFluid,
    double smoothingFeatureAngle
)
{
    return guarded([&]() {
        const dem::SurfaceMesh surface = dem::readStl(stlFile, "triSurfaceCoeffs.file");
        impl_->system.triangulatedSurface().addSurface
        (
            surface.points, surface.faces, surface.facePatch, normalsPointOutOfFluid
        );
        impl_->system.useTriangulatedSurface(smoothingFeatureAngle);
        return surface.faces.size();
    });
}


DEMCore::SmoothedSurfaceReport DEMCore::smoothedSurfaceReport() const
{
    const dem::SmoothedFacets& smoothed = impl_->system.smoothedFacets();
    SmoothedSurfaceReport report;
    report.vertices = smoothed.vertexCount();
    report.openEdges = smoothed.openEdgeCount();
    report.featureEdges = smoothed.featureEdgeCount();
    report.nonManifoldEdges = smoothed.nonManifoldEdgeCount();
    report.maxHeight = smoothed.maxHeightBound();
    return report;
}


std::uint64_t DEMCore::unmappedWearContacts() const
{
    return impl_->system.unmappedWearContacts();
}


void DEMCore::addOutlet(const std::string& name, const FaceSet& faces)
{
    guarded([&]() {
        impl_->system.addOutlet(dem::Outlet::fromFaces(name, toPoints(faces), faces.faces, true));
        return 0;
    });
}


void DEMCore::addInjector(const std::string& name, const InjectionData& d, const FaceSet& faces)
{
    guarded([&]() {
        impl_->finalise();
        std::map<std::string, double> parameters;
        if (d.sizeType == "fixed")
        {
            parameters["radius"] = d.radius;
        }
        else if (d.sizeType == "uniform")
        {
            parameters["minRadius"] = d.minRadius;
            parameters["maxRadius"] = d.maxRadius;
        }
        else
        {
            parameters["meanRadius"] = d.meanRadius;
            parameters["standardDeviation"] = d.standardDeviation;
            parameters["minRadius"] = d.minRadius;
            parameters["maxRadius"] = d.maxRadius;
        }
        const dem::SizeDistribution sizes = dem::SizeDistribution::byName(d.sizeType, parameters);

        dem::InjectorSettings settings;
        settings.name = name;
        settings.massFlowRate = d.massFlowRate;
        settings.velocity = Vec3(d.velocity[0], d.velocity[1], d.velocity[2]);
        settings.material = impl_->particleMaterial;
        settings.startTime = d.startTime;
        settings.seed = d.seed;
        settings.validate();
        impl_->system.addInjector
        (
            settings,
            dem::InjectionRegion::fromFaces(toPoints(faces), faces.faces, true),
            sizes
        );
        return 0;
    });
}


void DEMCore::setForceCallback(const std::function<void(double)>& callback)
{
    std::function<void(double)> cb = callback;
    impl_->system.setExternalForceCallback
    (
        [cb](dem::ParticleStore&, double t) { cb(t); }
    );
}


std::size_t DEMCore::addParticlesFromFile(const std::string& path)
{
    impl_->finalise();
    return guarded([&]() {
        std::vector<dem::ParticleInit> inits = dem::readParticleFile(path);
        for (dem::ParticleInit& p : inits)
        {
            p.material = impl_->particleMaterial;
        }
        impl_->system.addParticles(inits);
        return inits.size();
    });
}


std::size_t DEMCore::addParticlesFromFile
(
    const std::string& path,
    const std::function<bool(const double* point)>& held
)
{
    impl_->finalise();
    return guarded([&]() {
        std::vector<dem::ParticleInit> inits = dem::readParticleFile(path);
        std::size_t added = 0;
        for (dem::ParticleInit& p : inits)
        {
            p.material = impl_->particleMaterial;
            if (held(p.position.data()))
            {
                impl_->system.addParticle(p);
                ++added;
            }
            else
            {
                impl_->system.skipParticleId();
            }
        }
        return added;
    });
}


void DEMCore::setDecomposition(const DecompositionData& data)
{
    if (!data.exchange || !data.departures || !data.departing || !data.arrived
     || !data.ghostRanks || !data.injectionRank)
    {
        throw std::logic_error("DEMCore::setDecomposition: incomplete data");
    }
    impl_->finalise();
    impl_->exchange.reset(new ExchangeAdapter(*data.exchange));
    dem::DecompositionCallbacks callbacks;
    callbacks.exchange = impl_->exchange.get();
    Impl* impl = impl_.get();
    const auto departures = data.departures;
    callbacks.departures =
        [impl, departures]
        (const dem::ParticleStore&, std::vector<dem::Departure>& out)
        {
            impl->departures.clear();
            departures(impl->departures);
            for (const ParticleDeparture& d : impl->departures)
            {
                dem::Departure departure;
                departure.index = d.index;
                departure.rank = d.rank;
                out.push_back(departure);
            }
        };
    const auto departing = data.departing;
    callbacks.departing =
        [departing]
        (
            const dem::ParticleStore&, std::size_t index, int toRank,
            std::vector<char>& payload
        )
        {
            departing(index, toRank, payload);
        };
    const auto arrived = data.arrived;
    callbacks.arrived =
        [arrived]
        (
            const dem::ParticleStore&, std::size_t index, int fromRank,
            const char* payload, std::size_t size
        )
        {
            arrived(index, fromRank, payload, size);
        };
    const auto ghostRanks = data.ghostRanks;
    callbacks.ghostRanks =
        [ghostRanks](const Vec3& x, double reach, std::vector<int>& ranks)
        {
            ghostRanks(x.data(), reach, ranks);
        };
    const auto injectionRank = data.injectionRank;
    callbacks.injectionRank =
        [injectionRank](const Vec3& x) { return injectionRank(x.data()); };
    guarded([&]() { impl_->system.setDecomposition(callbacks); return 0; });
}


bool DEMCore::decomposed() const
{
    return impl_->system.decomposed();
}


void DEMCore::step(double dt)
{
    impl_->finalise();
    guarded([&]() { impl_->system.step(dt); return 0; });
}


void DEMCore::beginOuterStep(double dt, std::size_t subSteps)
{
    impl_->finalise();
    guarded([&]() { impl_->system.beginOuterStep(dt, subSteps); return 0; });
}


void DEMCore::endOuterStep()
{
    guarded([&]() { impl_->system.endOuterStep(); return 0; });
}


const std::uint8_t* DEMCore::externalForceSkips() const
{
    return impl_->system.externalForceSkips();
}


std::size_t DEMCore::freeFlightCount() const
{
    return impl_->system.freeFlightCount();
}


double DEMCore::time() const
{
    return impl_->system.time();
}


std::uint64_t DEMCore::stepCount() const
{
    return impl_->system.stepCount();
}


std::size_t DEMCore::ghostCount() const
{
    return impl_->system.particles().ghostCount();
}


std::size_t DEMCore::size() const
{
    return impl_->system.particles().ownedCount();
}


const std::uint64_t* DEMCore::ids() const
{
    return impl_->system.particles().id.data();
}


const double* DEMCore::positions() const
{
    return flat(impl_->system.particles().position);
}


const double* DEMCore::velocities() const
{
    return flat(impl_->system.particles().velocity);
}


const double* DEMCore::angularVelocities() const
{
    return flat(impl_->system.particles().angularVelocity);
}


const double* DEMCore::radii() const
{
    return impl_->system.particles().radius.data();
}


const double* DEMCore::masses() const
{
    return impl_->system.particles().mass.data();
}


const double* DEMCore::externalImpulses() const
{
    return flat(impl_->system.particles().externalImpulse);
}


double* DEMCore::externalForces()
{
    return flat(impl_->system.particles().externalForce);
}


void DEMCore::resetExternalImpulse()
{
    impl_->system.resetExternalImpulse();
}


std::vector<dem::RemovedParticle> DEMCore::takeRemoved()
{
    return impl_->system.takeRemovedParticles();
}


bool DEMCore::removeOutside
(
    std::uint64_t id,
    bool inlet,
    const std::string& reason
)
{
    return impl_->system.removeByCoupling(id, inlet, reason);
}


void DEMCore::addImpulses(const double* J)
{
    dem::ParticleStore& p = impl_->system.particles();
    const std::size_t n = p.ownedCount();
    for (std::size_t i = 0; i < n; ++i)
    {
        p.velocity[i] += p.inverseMass[i]*dem::Vec3(J[3*i], J[3*i + 1], J[3*i + 2]);
    }
}


dem::MassAccount DEMCore::account() const
{
    return impl_->system.massAccount();
}


dem::StateDiagnosis DEMCore::checkState() const
{
    return impl_->system.checkState();
}


dem::TimeStepReport DEMCore::checkTimeStep(double dt, double maxImpactSpeed) const
{
    impl_->finalise();
    return guarded([&]() { return impl_->system.checkTimeStep(dt, maxImpactSpeed); });
}


std::vector<dem::WallFaceWear> DEMCore::takeWallWear()
{
    std::vector<dem::WallFaceWear> wear = impl_->system.wallWear();
    impl_->system.resetWallWear();
    return wear;
}


const dem::StepProfile& DEMCore::profile() const
{
    return impl_->system.profile();
}


std::size_t DEMCore::wallFacetCount() const
{
    return impl_->system.walls().facetCount();
}


void DEMCore::setContactRegions
(
    int regionCount,
    const ContactClassifier& classifier,
    bool logOnsets
)
{
    ContactClassifier c = classifier;
    guarded([&]() {
        impl_->system.setContactRegionClassifier
        (
            regionCount,
            [c](const dem::ContactPointInfo& info)
            {
                return c(info.point.data(), info.isWall);
            }
        );
        impl_->system.contactStatistics().logOnsets = logOnsets;
        return 0;
    });
}


const dem::ContactStatistics& DEMCore::contactStatistics() const
{
    return impl_->system.contactStatistics();
}


std::vector<dem::ContactOnsetEvent> DEMCore::takeContactOnsets()
{
    std::vector<dem::ContactOnsetEvent> events;
    events.swap(impl_->system.contactStatistics().onsets);
    return events;
}


void DEMCore::resetContactStatistics()
{
    impl_->system.resetContactStatistics();
}


InjectionStatus DEMCore::injectionStatus() const
{
    InjectionStatus status{0, 0, 0, 0, 0, 0};
    if (impl_->system.injectorCount())
    {
        const dem::Injector& injector = impl_->system.injector(0);
        status.injectedMass = injector.injectedMass();
        status.backlogMass = injector.massAccumulator();
        status.requestedMass = status.injectedMass + status.backlogMass;
        status.nextParticleMass =
            dem::formulas::sphereMass(injector.nextRadius(), injector.particleDensity());
        status.injectedCount = injector.injectedCount();
        status.failedAttempts = injector.failedAttempts();
    }
    return status;
}


double DEMCore::minInjectableRadius() const
{
    return impl_->system.injectorCount() ? impl_->system.injector(0).sizes().minRadius() : 0.0;
}


double DEMCore::maxInjectableRadius() const
{
    return impl_->system.injectorCount() ? impl_->system.injector(0).sizes().maxRadius() : 0.0;
}


double DEMCore::skin() const
{
    return impl_->system.settings().skin;
}


std::string DEMCore::writeState() const
{
    std::ostringstream os;
    impl_->system.writeState(os);
    return os.str();
}


void DEMCore::readState(const std::string& state)
{
    impl_->finalise();
    std::istringstream is(state);
    try
    {
        impl_->system.readState(is);
    }
    catch (const std::exception& e)
    {
        throw CoreError("demState", e.what());
    }
}

} // namespace coupling
} // namespace pneuBend
