#include "pneuBendDEM/DEMSystem.hpp"

#include "pneuBendDEM/ContactFormulas.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace pneuBend {
namespace dem {

void DEMSettings::validate() const
{
    requireFinite("gravity", gravity);
    requirePositive("skin", skin);
    contactModel.validate();
    requireInRange("spatialSortInterval", spatialSortInterval, 0.0, 1e9, true, true);
    requirePositive("overlapRatioLimit", overlapRatioLimit);
    requirePositive("speedLimit", speedLimit);
    requirePositive("energyCreationLimit", energyCreationLimit);
    multiRate.validate();
}

DEMSystem::DEMSystem(DEMSettings settings)
    : settings_(std::move(settings)),
      neighbours_(settings_.skin),
      pairContacts_(settings_.contactModel),
      wallContacts_(settings_.contactModel)
{
    settings_.validate();
    materials_.setNormalDamping(settings_.contactModel.normalDamping);
    particles_.reserve(settings_.reserveParticles);
}

DEMSystem::~DEMSystem() = default;

void DEMSystem::setPatchWallMaterial(int patch, int wallMaterial)
{
    if (patch < 0) throw InvalidParameter("patch", patch, "[0, inf)");
    if (wallMaterial < 0 || wallMaterial >= materials_.wallMaterialCount()) {
        throw InvalidParameter("wallMaterial", wallMaterial,
                               "[0, " + std::to_string(materials_.wallMaterialCount()) + ")");
    }
    if (static_cast<std::size_t>(patch) >= patchWallMaterial_.size()) patchWallMaterial_.resize(patch + 1, 0);
    patchWallMaterial_[static_cast<std::size_t>(patch)] = wallMaterial;
    wallGridReach_ = 0.0;  // refresh facet materials
}

void DEMSystem::useBendPipeSurface(const BendPipeGeometry& geometry)
{
    bendPipe_ = std::make_unique<BendPipeSurface>(geometry);
    wallSurfaceKind_ = WallSurfaceKind::bendPipe;
    wallsChanged();
}

void DEMSystem::useTriangulatedSurface(double smoothingFeatureAngleDegrees)
{
    if (triangulatedSurface_.facetCount() == 0) {
        throw InvalidParameter("wallSurface", "the triangulated surface has no facets");
    }
    if (smoothingFeatureAngleDegrees != 0.0) {
        smoothedFacets_.build(triangulatedSurface_, smoothingFeatureAngleDegrees);
    } else {
        smoothedFacets_ = SmoothedFacets{};
    }
    bendPipe_.reset();
    wallSurfaceKind_ = WallSurfaceKind::triangulated;
    wallsChanged();
}

std::size_t DEMSystem::addOutlet(const Outlet& outlet)
{
    outlets_.push_back(outlet);
    return outlets_.size() - 1;
}

std::size_t DEMSystem::addInjector(const InjectorSettings& settings, const InjectionRegion& region,
                                   const SizeDistribution& sizes)
{
    if (settings.material < 0 || settings.material >= materials_.particleMaterialCount()) {
        throw InvalidParameter(settings.name + ".material", settings.material,
                               "[0, " + std::to_string(materials_.particleMaterialCount()) + ")");
    }
    injectors_.push_back(std::make_unique<Injector>(settings, region, sizes,
                                                    materials_.particleMaterial(settings.material).density));
    if (sizes.maxRadius() + settings_.skin > wallGridReach_) wallGridReach_ = 0.0;  // grid reach too small
    largestRadius_ = std::max(largestRadius_, sizes.maxRadius());
    return injectors_.size() - 1;
}

ParticleId DEMSystem::addParticle(const ParticleInit& init)
{
    return addParticleInternal(init, false);
}

ParticleId DEMSystem::addParticleInternal(const ParticleInit& init, bool duringStep)
{
    if (init.material < 0 || init.material >= materials_.particleMaterialCount()) {
        throw InvalidParameter("particle.material", init.material,
                               "[0, " + std::to_string(materials_.particleMaterialCount()) + ")");
    }
    if (init.radius + settings_.skin > wallGridReach_) wallGridReach_ = 0.0;
    // Append to the live lists when possible (no pending rebuild, indices unchanged).
    // (Decomposed: never; the new particle must reach the other processes as a ghost.)
    const bool canAppend = !needsRebuild_ && !historiesCaptured_ && particles_.ghostCount() == 0 && !decomposition_ &&
                           wallGridReach_ > 0.0 && wallContacts_.hasRowsFor(particles_.ownedCount());
    if (!canAppend) captureHistories();
    if (particles_.ghostCount() != 0) dropGhosts();
    const ParticleId id = nextId_++;
    const std::size_t index =
        particles_.addOwned(id, init, materials_.particleMaterial(init.material).density);
    account_.injectedCount += 1;
    account_.injectedMass += particles_.mass[index];
    largestRadius_ = std::max(largestRadius_, init.radius);
    if (multiRateActive_ && !activeListStale_) activeParticles_.push_back(static_cast<std::uint32_t>(index));
    if (canAppend && neighbours_.addParticle(particles_, index)) {
        wallContacts_.appendCandidates(contactFacets(), particles_, settings_.skin, index);
    } else {
        needsRebuild_ = true;
    }
    if (!duringStep) forcesValid_ = false;
    return id;
}

std::vector<ParticleId> DEMSystem::addParticles(const std::vector<ParticleInit>& inits)
{
    std::vector<ParticleId> ids;
    ids.reserve(inits.size());
    for (const ParticleInit& init : inits) ids.push_back(addParticle(init));
    return ids;
}

void DEMSystem::setExternalForceFunctor(ExternalForceFunctor functor)
{
    externalForce_ = [this, f = std::move(functor)](ParticleStore& particles, double time) {
        if (externalForceSkips()) {  // inner sub-step: the free particles need none
            for (const std::uint32_t i : activeParticles_) particles.externalForce[i] = f(particles, i, time);
            return;
        }
        const std::size_t n = particles.ownedCount();
        for (std::size_t i = 0; i < n; ++i) particles.externalForce[i] = f(particles, i, time);
    };
}

void DEMSystem::resetExternalImpulse()
{
    std::fill(particles_.externalImpulse.begin(), particles_.externalImpulse.end(), Vec3::Zero());
}

void DEMSystem::setContactRegionClassifier(int regionCount, ContactRegionClassifier classifier)
{
    recorder_.setClassifier(regionCount, std::move(classifier));
}

double DEMSystem::maxParticleRadius() const
{
    return largestRadius_;
}

void DEMSystem::ensureWallGrid(double maxRadius)
{
    // (smoothed facets: the candidate rows reach further by their margin)
    wallContacts_.setSmoothedFacets(
        wallSurfaceKind_ == WallSurfaceKind::triangulated && smoothedFacets_.built() ? &smoothedFacets_ : nullptr);
    const double reach = maxRadius + settings_.skin + wallContacts_.reachMargin();
    if (!hasContactWall() && walls_.facetCount() == 0) return;
    const bool gridsBuilt = (walls_.facetCount() == 0 || walls_.hasSearchGrid()) &&
                            (contactFacets().facetCount() == 0 || contactFacets().hasSearchGrid());
    if (wallGridReach_ > 0.0 && reach <= wallGridReach_ && gridsBuilt) return;
    if (walls_.facetCount() > 0) walls_.buildSearchGrid(reach);
    if (wallSurfaceKind_ == WallSurfaceKind::triangulated) triangulatedSurface_.buildSearchGrid(reach);
    wallGridReach_ = reach;
    if (settings_.multiRate.enabled && !bendPipe_) {
        // Multi-rate stepping asks for wall distances up to r + maxReach: a copy of the
        // walls with a coarser grid of that reach (the contact grid stays fine)
        freeFlightWalls_ = contactFacets();
        freeFlightWalls_.buildSearchGrid(reach + settings_.multiRate.maxReach);
    }
    const Vec3 lower = bendPipe_ ? bendPipe_->lowerCorner() : contactFacets().lowerCorner();
    const Vec3 upper = bendPipe_ ? bendPipe_->upperCorner() : contactFacets().upperCorner();
    wallBoxLower_ = lower - Vec3::Constant(reach);
    wallBoxUpper_ = upper + Vec3::Constant(reach);
    wallContacts_.setFacetMaterials(contactFacets(), patchWallMaterial_);
    wallContacts_.setSmoothSurface(bendPipe_.get());
    wallContacts_.setWearFaces(wallSurfaceKind_ != WallSurfaceKind::wallFaces && walls_.facetCount() > 0 ? &walls_
                                                                                                      : nullptr);
    needsRebuild_ = true;
}

bool DEMSystem::clearOfWalls(const Vec3& centre, double radius) const
{
    if (!hasContactWall()) return true;
    if (!((centre.array() >= wallBoxLower_.array()).all() && (centre.array() <= wallBoxUpper_.array()).all())) {
        return false;
    }
    if (bendPipe_) return bendPipe_->distanceToWall(centre) >= radius;
    const WallMesh& facets = contactFacets();
    if (!facets.hasSearchGrid()) return true;
    // (smoothed facets: their surface lies within its largest height of them)
    const double clearance = radius + (smoothedFacets_.built() ? smoothedFacets_.maxHeightBound() : 0.0);
    return facets.insideSearchBox(centre) && !(facets.distanceToNearestFacet(centre, clearance) < clearance);
}

void DEMSystem::prepare()
{
    if (!materials_.finalised()) materials_.finalise();
    if ((hasContactWall() || walls_.facetCount() > 0) && materials_.wallMaterialCount() == 0) {
        throw InvalidParameter("wallMaterial", "walls are present but no wall material is defined");
    }
    ensureWallGrid(maxParticleRadius());
}

void DEMSystem::captureHistories()
{
    if (historiesCaptured_) return;
    pendingHistories_ = neighbours_.contactHistories(particles_);
    historiesCaptured_ = true;
}

void DEMSystem::spatialSort()
{
    const std::size_t n = particles_.ownedCount();
    if (n < 2) return;
    const double cell = 2.0 * maxParticleRadius() + settings_.skin;
    Vec3 lower = particles_.position[0];
    for (std::size_t i = 1; i < n; ++i) lower = lower.cwiseMin(particles_.position[i]);
    std::vector<std::uint64_t> key(n);
    auto spread = [](std::uint64_t v) {  // interleave 21 bits (Morton order)
        v &= 0x1fffff;
        v = (v | v << 32) & 0x1f00000000ffffULL;
        v = (v | v << 16) & 0x1f0000ff0000ffULL;
        v = (v | v << 8) & 0x100f00f00f00f00fULL;
        v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
        v = (v | v << 2) & 0x1249249249249249ULL;
        return v;
    };
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3 c = (particles_.position[i] - lower) / cell;
        key[i] = spread(static_cast<std::uint64_t>(c.x())) | spread(static_cast<std::uint64_t>(c.y())) << 1 |
                 spread(static_cast<std::uint64_t>(c.z())) << 2;
    }
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&key](std::size_t a, std::size_t b) { return key[a] < key[b]; });
    particles_.permuteOwned(order);
    activeListStale_ = true;
}

void DEMSystem::countRebuildAndSort()
{
    ++rebuildCounter_;
    if (settings_.spatialSortInterval > 0 &&
        rebuildCounter_ % static_cast<std::uint64_t>(settings_.spatialSortInterval) == 0 &&
        particles_.ghostCount() == 0) {
        spatialSort();
    }
}

void DEMSystem::rebuildNeighbours(bool fromReferencePositions, std::size_t appendedCount)
{
    captureHistories();
    if (!fromReferencePositions) {
        // (Decomposed: counted and sorted before the ghosts were sent, beginDecomposedRebuild.)
        if (!decomposition_) countRebuildAndSort();
        std::copy(particles_.position.begin(), particles_.position.end(), particles_.referencePosition.begin());
        appendedCount = 0;
    }
    // (Restart: the last `appendedCount` particles were appended after the writing run's
    // last build; bin the others and append these in order to reproduce its lists.)
    const std::size_t n = particles_.ownedCount();
    const std::size_t binned = n - std::min(appendedCount, n);
    neighboursAmongActive_ = multiRateActive_ && appendedCount == 0;
    if (neighboursAmongActive_) {
        // Sub-steps of a multi-rate outer step: pairs and wall candidates of the active
        // particles only. Nothing is lost: a free particle i was, at the outer step's start,
        // farther than r_i + r_j + s_i + s_j from every other particle j and farther than
        // r_i + s_i from every wall facet, where s is the classifier's bound on the distance
        // a particle travels within the outer step (FreeFlight.hpp: its own path bound
        // without contact, 2 v_max T with one). So no pair with a free member and no wall
        // contact of a free particle forms before the outer step ends: the same guarantee
        // by which the pair and wall loops skipped free particles before. Every pair of
        // active particles (and ghosts) is found, as the cells hold all of them. The lists
        // lack the free particles, so endOuterStep asks for a full rebuild.
        const std::vector<std::uint32_t>& active = activeParticles();
        neighbours_.buildAmong(particles_, active, pendingHistories_);
        wallContacts_.buildCandidatesAmong(contactFacets(), particles_, settings_.skin, active, binned);
    } else {
        neighbours_.build(particles_, appendedCount ? std::vector<PairHistory>{} : pendingHistories_,
                          appendedCount ? binned : particles_.size());
        wallContacts_.buildCandidates(contactFacets(), particles_, settings_.skin, binned);
    }
    for (std::size_t i = binned; i < n; ++i) {
        neighbours_.addParticle(particles_, i);
        wallContacts_.appendCandidates(contactFacets(), particles_, settings_.skin, i);
    }
    if (appendedCount) neighbours_.applyHistories(particles_, pendingHistories_);
    pendingHistories_.clear();
    historiesCaptured_ = false;
    needsRebuild_ = false;
}

void DEMSystem::kick(double halfStep)
{
    withContactLaw(settings_.contactModel, [&](auto law) {
        using Rolling = typename decltype(law)::Rolling;
        if (multiRateActive_) {
            activeParticles();
            integrator_.kick<Rolling, true>(particles_, subStepped(), halfStep, settings_.gravity);
        } else {
            integrator_.kick<Rolling, false>(particles_, subStepped(), halfStep, settings_.gravity);
        }
    });
}

double DEMSystem::drift(double dt)
{
    if (multiRateActive_) {
        activeParticles();
        return integrator_.drift<true>(particles_, subStepped(), dt);
    }
    return integrator_.drift<false>(particles_, subStepped(), dt);
}

void DEMSystem::removeParticle(std::size_t index, int outlet, const std::string& reason)
{
    captureHistories();
    if (particles_.ghostCount() != 0) dropGhosts();
    RemovedParticle record;
    record.id = particles_.id[index];
    copyToArray(particles_.position[index], record.position);
    copyToArray(particles_.velocity[index], record.velocity);
    record.mass = particles_.mass[index];
    copyToArray(particles_.externalImpulse[index], record.externalImpulse);
    record.outlet = outlet;
    record.reason = reason;
    if (outlet >= 0) {
        outlets_[static_cast<std::size_t>(outlet)].exitedCount += 1;
        outlets_[static_cast<std::size_t>(outlet)].exitedMass += record.mass;
        account_.exitedCount += 1;
        account_.exitedMass += record.mass;
    } else if (outlet == RemovedParticle::inlet) {
        account_.inletCount += 1;
        account_.inletMass += record.mass;
    } else {
        account_.lostCount += 1;
        account_.lostMass += record.mass;
    }
    removed_.push_back(record);
    particles_.removeOwned(index);
    activeListStale_ = true;
    needsRebuild_ = true;
}

void DEMSystem::removeIfLeft(std::size_t index, bool checkBox)
{
    const Vec3& x = particles_.position[index];
    int leftThrough = -1;
    for (std::size_t o = 0; o < outlets_.size(); ++o) {
        if (outlets_[o].hasLeft(x)) {
            leftThrough = static_cast<int>(o);
            break;
        }
    }
    if (leftThrough >= 0) {
        removeParticle(index, leftThrough, "outlet " + outlets_[static_cast<std::size_t>(leftThrough)].name());
    } else if (checkBox && !((x.array() >= wallBoxLower_.array()).all() && (x.array() <= wallBoxUpper_.array()).all())) {
        removeParticle(index, -1, "left wall bounding box");
    }
}

void DEMSystem::removeLeavers()
{
    // Backwards: a removal moves the last owned particle into the freed index, one already
    // checked (or, in an outer step, a free one: endOuterStep checks those)
    const bool checkBox = hasContactWall() && wallGridReach_ > 0.0;
    if (multiRateActive_) {
        const std::vector<std::uint32_t>& active = activeParticles();  // not refreshed while removing
        for (std::size_t k = active.size(); k-- > 0;) removeIfLeft(active[k], checkBox);
        return;
    }
    for (std::size_t i = particles_.ownedCount(); i-- > 0;) removeIfLeft(i, checkBox);
}

const std::vector<std::uint32_t>& DEMSystem::activeParticles()
{
    if (activeListStale_) {
        const std::size_t n = particles_.ownedCount();
        activeParticles_.clear();
        for (std::size_t i = 0; i < n; ++i) {
            if (!particles_.freeFlight[i]) activeParticles_.push_back(static_cast<std::uint32_t>(i));
        }
        // Indexed by particle but not moved with the particles: zero (a free particle has no
        // wall contact), computeForces fills in the active ones
        wallContacts_.clearParticleSums(n);
        activeListStale_ = false;
    }
    return activeParticles_;
}

void DEMSystem::injectParticles(double dt)
{
    for (auto& injectorPointer : injectors_) {
        Injector& injector = *injectorPointer;
        if (!injector.particleDue(time_, dt)) {
            injector.inject(time_, dt, [](const Vec3&, double) { return false; }, createdBuffer_);
            continue;  // only accumulates mass
        }
        // Particles that could touch a new particle: near the injection plane and region.
        const InjectionRegion& region = injector.region();
        const double reach = injector.sizes().maxRadius() + maxParticleRadius();
        // (In a multi-rate outer step the free particles are clear of the injection zone by
        // construction, FreeFlight.hpp, and are not visited.)
        nearInjectorBuffer_.clear();
        forEachSubStepped([&](std::size_t i) {
            if (region.mayTouch(particles_.position[i], reach)) nearInjectorBuffer_.push_back(i);
        });
        createdBuffer_.clear();
        const std::size_t firstNew = 0;
        auto isFree = [&](const Vec3& centre, double radius) {
            for (std::size_t i : nearInjectorBuffer_) {
                const double contact = radius + particles_.radius[i];
                if ((particles_.position[i] - centre).squaredNorm() < contact * contact) return false;
            }
            for (std::size_t k = firstNew; k < createdBuffer_.size(); ++k) {
                const double contact = radius + createdBuffer_[k].radius;
                if ((createdBuffer_[k].position - centre).squaredNorm() < contact * contact) return false;
            }
            return clearOfWalls(centre, radius);
        };
        injector.inject(time_, dt, isFree, createdBuffer_);
        for (const ParticleInit& init : createdBuffer_) addParticleInternal(init, true);
        createdBuffer_.clear();
    }
}

double DEMSystem::openStep(double dt)
{
    prepare();
    ensureForces();
    double maxDisplacementSquared = 0.0;
    {
        ScopedPhaseTimer timer(profile_.integration);
        kick(0.5 * dt);
        maxDisplacementSquared = drift(dt);
    }
    time_ += dt;
    ++stepCount_;
    return maxDisplacementSquared;
}

void DEMSystem::closeStep(double dt)
{
    evaluateExternalForces();
    computeForces(dt, settings_.recordContactStatistics);
    {
        ScopedPhaseTimer timer(profile_.integration);
        kick(0.5 * dt);
    }
    // (decomposed: local; needsRebuild_ makes the next step rebuild everywhere)
    std::vector<std::size_t>& penetrated = wallContacts_.penetratedParticles();
    if (!penetrated.empty()) {
        std::sort(penetrated.begin(), penetrated.end());
        penetrated.erase(std::unique(penetrated.begin(), penetrated.end()), penetrated.end());
        for (std::size_t k = penetrated.size(); k-- > 0;) removeParticle(penetrated[k], -1, "penetrated wall");
        penetrated.clear();
    }
    ++profile_.steps;
    profile_.particleSteps += particles_.ownedCount();
}

void DEMSystem::step(double dt)
{
    requirePositive("timeStep", dt);
    if (decomposition_) {
        stepDecomposed(dt);
        return;
    }
    const double maxDisplacementSquared = openStep(dt);
    const double halfSkin = 0.5 * settings_.skin;
    const bool rebuildDue = needsRebuild_ || maxDisplacementSquared > halfSkin * halfSkin;
    if (rebuildDue) {
        ScopedPhaseTimer timer(profile_.neighbourSearch);
        removeLeavers();
    }
    {
        ScopedPhaseTimer timer(profile_.injection);
        injectParticles(dt);
    }
    {
        ScopedPhaseTimer timer(profile_.neighbourSearch);
        ensureWallGrid(maxParticleRadius());
        if (rebuildDue || needsRebuild_) rebuildNeighbours(false);
    }
    closeStep(dt);
    if (multiRateActive_) ++outerSubStep_;
}

void DEMSystem::ensureForces()
{
    if (forcesValid_) return;
    if (decomposition_) {
        // Collective: forcesValid_ is false on every process at once (the first step,
        // addParticle on one process and skipParticleId on the others, readState)
        ScopedPhaseTimer timer(profile_.neighbourSearch);
        decomposition_->departures.clear();
        beginDecomposedRebuild();
        ensureWallGrid(maxParticleRadius());
        rebuildNeighbours(false);
    } else {
        ScopedPhaseTimer timer(profile_.neighbourSearch);
        removeLeavers();
        if (needsRebuild_) rebuildNeighbours(false);
    }
    evaluateExternalForces();
    computeForces(0.0, false);
    forcesValid_ = true;
}

void DEMSystem::beginOuterStep(double dt, std::size_t subSteps)
{
    requirePositive("timeStep", dt);
    multiRateActive_ = false;
    freeFlightCount_ = 0;
    if (!settings_.multiRate.enabled || subSteps < 2) return;
    prepare();
    ensureForces();
    ScopedPhaseTimer timer(profile_.freeFlight);
    const std::size_t n = particles_.ownedCount();
    const double outerStep = dt * static_cast<double>(subSteps);

    // Particles in contact now: pairs in contact and active wall slots
    inContactBuffer_.assign(n, 0);
    PairContacts::markParticlesInContact(neighbours_, n, inContactBuffer_);
    WallContacts::markParticlesInContact(particles_, inContactBuffer_);
    injectionZones_.clear();
    for (const auto& injector : injectors_) {
        InjectionZone zone;
        zone.centre = injector->region().centre();
        zone.normal = injector->region().normal();
        zone.outerRadius = injector->region().outerRadius();
        zone.maxRadius = injector->sizes().maxRadius();
        zone.speed = injector->settings().velocity.norm();
        injectionZones_.push_back(zone);
    }
    // Decomposed: the bounds over all processes (collective) and the other domains
    RemoteParticles remote;
    if (decomposition_) remote = remoteParticles();
    // (smoothed facets: a free particle's clearance from the facets adds their surface's height)
    MultiRateSettings multiRate = settings_.multiRate;
    if (wallSurfaceKind_ == WallSurfaceKind::triangulated && smoothedFacets_.built()) {
        multiRate.margin += smoothedFacets_.maxHeightBound();
    }
    freeFlightCount_ = freeFlightClassifier_.classify(particles_, inContactBuffer_, freeFlightWalls_, injectionZones_,
                                                      settings_.gravity, outerStep, multiRate,
                                                      bendPipe_.get(), decomposition_ ? &remote : nullptr);
    if (freeFlightCount_ == 0) return;

    // The free particles' opening half kick and drift over the whole outer step
    integrator_.openFreeFlight(particles_, outerStep, settings_.gravity);
    // The sub-steps visit only the active particles: their index list, and pair and wall
    // lists without the free particles (rebuilt in the first sub-step, rebuildNeighbours)
    activeListStale_ = true;
    needsRebuild_ = true;
    multiRateActive_ = true;
    outerSubStep_ = 0;
    outerSubSteps_ = subSteps;
    outerStep_ = outerStep;
}

void DEMSystem::endOuterStep()
{
    if (!multiRateActive_) return;
    ScopedPhaseTimer timer(profile_.freeFlight);
    if (outerSubStep_ != outerSubSteps_) {
        throw std::logic_error("DEMSystem::endOuterStep: " + std::to_string(outerSubStep_) + " of " +
                               std::to_string(outerSubSteps_) + " sub-steps were taken");
    }
    // Closing half kick with the external force of the last sub-step (at the end position)
    integrator_.closeFreeFlight(particles_, outerStep_, settings_.gravity, freeParticles_);
    profile_.freeParticleSteps += freeFlightCount_ * outerSubSteps_;
    multiRateActive_ = false;
    activeListStale_ = true;
    // The sub-steps checked only the active particles for outlets and the wall box
    const bool checkBox = hasContactWall() && wallGridReach_ > 0.0;
    for (std::size_t k = freeParticles_.size(); k-- > 0;) removeIfLeft(freeParticles_[k], checkBox);
    // The pair and wall lists lack the free particles: the next step rebuilds them
    if (neighboursAmongActive_) needsRebuild_ = true;
}

void DEMSystem::advance(double dt, std::size_t subSteps)
{
    beginOuterStep(dt, subSteps);
    for (std::size_t k = 0; k < subSteps; ++k) step(dt);
    endOuterStep();
}

void DEMSystem::evaluateExternalForces()
{
    if (!externalForce_) return;
    ScopedPhaseTimer timer(profile_.externalForces);
    externalForce_(particles_, time_);
}

void DEMSystem::run(double dt, std::size_t steps)
{
    for (std::size_t k = 0; k < steps; ++k) step(dt);
}

void DEMSystem::computeForces(double tangentialIncrementTime, bool record)
{
    if (multiRateActive_) {
        // Only the active particles (and the ghosts) are zeroed: a free particle has no
        // contact, so its sums are zero already (they were when it was classified free)
        const std::size_t owned = particles_.ownedCount();
        const std::vector<std::uint32_t>& active = activeParticles();
        wallContacts_.resizeParticleSums(owned);
        for (const std::uint32_t i : active) {
            particles_.contactForce[i].setZero();
            particles_.contactTorque[i].setZero();
            particles_.rollingTorqueMagnitude[i] = 0.0;
            wallContacts_.clearParticleSum(i);
        }
        for (std::size_t g = owned; g < particles_.size(); ++g) {
            particles_.contactForce[g].setZero();
            particles_.contactTorque[g].setZero();
            particles_.rollingTorqueMagnitude[g] = 0.0;
        }
    } else {
        std::fill(particles_.contactForce.begin(), particles_.contactForce.end(), Vec3::Zero());
        std::fill(particles_.contactTorque.begin(), particles_.contactTorque.end(), Vec3::Zero());
        std::fill(particles_.rollingTorqueMagnitude.begin(), particles_.rollingTorqueMagnitude.end(), 0.0);
        wallContacts_.clearParticleSums(particles_.ownedCount());
    }
    elasticEnergy_ = 0.0;
    maxOverlapRatio_ = 0.0;
    if (record) recorder_.beginStep(time_);
    withContactLaw(settings_.contactModel, [&](auto law) {
        using Law = decltype(law);
        if (record) {
            contactForces<Law, true>(tangentialIncrementTime);
        } else {
            contactForces<Law, false>(tangentialIncrementTime);
        }
    });
}

template <class Law, bool record>
void DEMSystem::contactForces(double tangentialIncrementTime)
{
    {
        ScopedPhaseTimer timer(profile_.pairContacts);
        pairContacts_.computeForces<Law, record>(particles_, neighbours_, materials_, recorder_,
                                                     tangentialIncrementTime, elasticEnergy_, maxOverlapRatio_);
    }
    ScopedPhaseTimer timer(profile_.wallContacts);
    if (multiRateActive_) {
        activeParticles();
        wallContacts_.computeForces<Law, record, true>(particles_, subStepped(), contactFacets(), materials_, recorder_,
                                                           tangentialIncrementTime, elasticEnergy_, maxOverlapRatio_);
    } else {
        wallContacts_.computeForces<Law, record, false>(particles_, subStepped(), contactFacets(), materials_, recorder_,
                                                            tangentialIncrementTime, elasticEnergy_, maxOverlapRatio_);
    }
}

std::vector<RemovedParticle> DEMSystem::takeRemovedParticles()
{
    std::vector<RemovedParticle> taken;
    taken.swap(removed_);
    return taken;
}

bool DEMSystem::removeByCoupling(ParticleId id, bool inlet, const std::string& reason)
{
    const std::size_t n = particles_.ownedCount();
    for (std::size_t i = 0; i < n; ++i) {
        if (particles_.id[i] == id) {
            removeParticle(i, inlet ? RemovedParticle::inlet : -1, reason);
            return true;
        }
    }
    return false;
}

MassAccount DEMSystem::massAccount() const
{
    MassAccount account = account_;
    account.inDomainCount = particles_.ownedCount();
    account.inDomainMass = 0.0;
    for (std::size_t i = 0; i < particles_.ownedCount(); ++i) account.inDomainMass += particles_.mass[i];
    return account;
}

double DEMSystem::kineticEnergy() const
{
    double energy = 0.0;
    for (std::size_t i = 0; i < particles_.ownedCount(); ++i) {
        energy += 0.5 * particles_.mass[i] * particles_.velocity[i].squaredNorm() +
                  0.5 / particles_.inverseInertia[i] * particles_.angularVelocity[i].squaredNorm();
    }
    return energy;
}

double DEMSystem::potentialEnergy() const
{
    double energy = 0.0;
    for (std::size_t i = 0; i < particles_.ownedCount(); ++i) {
        energy -= particles_.mass[i] * settings_.gravity.dot(particles_.position[i]);
    }
    return energy;
}

TimeStepReport DEMSystem::checkTimeStep(double dt, double maxImpactSpeed) const
{
    MaterialPairTable table = materials_;
    if (!table.finalised()) table.finalise();
    // Keep the worst report: higher status first, then fewer steps per contact.
    TimeStepReport worst;
    bool first = true;
    auto consider = [&](double radius, int material) {
        const TimeStepReport report = dem::checkTimeStep(dt, radius, material, table, maxImpactSpeed);
        const bool worse = report.status != worst.status ? report.status > worst.status
                                                          : report.stepsPerContact < worst.stepsPerContact;
        if (first || worse) worst = report;
        first = false;
    };
    for (std::size_t i = 0; i < particles_.ownedCount(); ++i) consider(particles_.radius[i], particles_.material[i]);
    for (const auto& injector : injectors_) consider(injector->sizes().minRadius(), injector->settings().material);
    if (first) throw std::logic_error("DEMSystem::checkTimeStep: no particles and no injectors");
    return worst;
}

StateDiagnosis DEMSystem::checkState() const
{
    StateDiagnosis diagnosis;
    auto problem = [&diagnosis](const std::string& text) {
        diagnosis.healthy = false;
        diagnosis.problems.push_back(text);
    };
    std::size_t nonFinite = 0;
    double maxSpeed = 0.0;
    ParticleId fastest = 0;
    for (std::size_t i = 0; i < particles_.ownedCount(); ++i) {
        if (!particles_.position[i].allFinite() || !particles_.velocity[i].allFinite() ||
            !particles_.angularVelocity[i].allFinite()) {
            ++nonFinite;
            continue;
        }
        const double speed = particles_.velocity[i].norm();
        if (speed > maxSpeed) {
            maxSpeed = speed;
            fastest = particles_.id[i];
        }
    }
    if (nonFinite > 0) problem(std::to_string(nonFinite) + " particle(s) with NaN/inf position or velocity");
    if (maxSpeed > settings_.speedLimit) {
        problem("particle " + std::to_string(fastest) + " speed " + std::to_string(maxSpeed) +
                " m/s exceeds speedLimit " + std::to_string(settings_.speedLimit) + " m/s (runaway energy?)");
    }
    if (maxOverlapRatio_ > settings_.overlapRatioLimit) {
        problem("overlap/radius " + std::to_string(maxOverlapRatio_) + " exceeds overlapRatioLimit " +
                std::to_string(settings_.overlapRatioLimit) + " (time step too large or stiffness too low?)");
    }
    // Energy created by the contacts in the window since the last check
    const double kinetic = kineticEnergy();
    if (energyWindowStarted_) {
        const double created =
            (integrator_.contactWork() - windowContactWork_) + (elasticEnergy_ - windowElasticEnergy_);
        const double scale =
            kinetic + elasticEnergy_ + (integrator_.externalWorkMagnitude() - windowExternalWork_) + 1e-12;
        if (created > settings_.energyCreationLimit * scale) {
            problem("the contacts created " + std::to_string(created) + " J since the last check, " +
                    std::to_string(created / scale) + " of the energy scale " + std::to_string(scale) +
                    " J (energyCreationLimit " + std::to_string(settings_.energyCreationLimit) +
                    "; contacts only dissipate: the time step is too large for the contact stiffness)");
        }
    }
    energyWindowStarted_ = true;
    windowContactWork_ = integrator_.contactWork();
    windowElasticEnergy_ = elasticEnergy_;
    windowExternalWork_ = integrator_.externalWorkMagnitude();
    if (account_.lostCount > 0) {
        problem(std::to_string(account_.lostCount) + " particle(s) lost (penetrated a wall or left the walls' box)");
    }
    const MassAccount account = massAccount();
    const double balance = account.injectedMass + account.arrivedMass - account.inDomainMass - account.exitedMass -
                           account.inletMass - account.lostMass - account.departedMass;
    if (std::abs(balance) > 1e-9 * std::max(account.injectedMass + account.arrivedMass, 1e-30)) {
        problem("mass balance mismatch " + std::to_string(balance) + " kg");
    }
    return diagnosis;
}

} // namespace dem
} // namespace pneuBend
