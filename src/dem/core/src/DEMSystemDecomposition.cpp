// DEMSystem in a decomposed run (DomainExchange.hpp): the decomposed step, migration of
// the particles that left the domain, the ghosts (sent at a rebuild, refreshed every
// step), injection with a global free-space answer, and the ghost part of the state.
// The order of the collective calls is the same on every process: each function below
// makes its calls unconditionally or under a condition every process evaluates alike.

#include "pneuBendDEM/DEMSystem.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <istream>
#include <ostream>
#include <stdexcept>

namespace pneuBend {
namespace dem {

namespace {

// Plain byte packing (the processes of one run share the binary layout)
template <typename T>
void put(std::vector<char>& buffer, const T& value)
{
    const std::size_t at = buffer.size();
    buffer.resize(at + sizeof(T));
    std::memcpy(buffer.data() + at, &value, sizeof(T));
}

void putVec(std::vector<char>& buffer, const Vec3& v)
{
    put(buffer, v.x());
    put(buffer, v.y());
    put(buffer, v.z());
}

class ByteReader {
public:
    explicit ByteReader(const std::vector<char>& buffer) : data_(buffer.data()), size_(buffer.size()) {}
    template <typename T>
    T get()
    {
        require(sizeof(T));
        T value;
        std::memcpy(&value, data_ + at_, sizeof(T));
        at_ += sizeof(T);
        return value;
    }
    Vec3 getVec()
    {
        const double x = get<double>();
        const double y = get<double>();
        const double z = get<double>();
        return Vec3(x, y, z);
    }
    const char* skip(std::size_t bytes)
    {
        require(bytes);
        const char* begin = data_ + at_;
        at_ += bytes;
        return begin;
    }
    bool atEnd() const { return at_ == size_; }

private:
    void require(std::size_t bytes) const
    {
        if (at_ + bytes > size_) throw std::logic_error("DEMSystem (decomposed): truncated message");
    }
    const char* data_;
    std::size_t size_;
    std::size_t at_ = 0;
};

std::pair<ParticleId, ParticleId> pairKey(const PairHistory& h)
{
    return {std::min(h.firstId, h.secondId), std::max(h.firstId, h.secondId)};
}

// A ghost record: what the contacts read of a remote particle
void putGhost(std::vector<char>& buffer, const ParticleStore& p, std::size_t i)
{
    put(buffer, p.id[i]);
    putVec(buffer, p.position[i]);
    putVec(buffer, p.velocity[i]);
    putVec(buffer, p.angularVelocity[i]);
    putVec(buffer, p.kickVelocityChange[i]);
    putVec(buffer, p.referencePosition[i]);
    put(buffer, p.radius[i]);
    put(buffer, p.material[i]);
}

// The per-step refresh of a ghost (what moves)
void putGhostMotion(std::vector<char>& buffer, const ParticleStore& p, std::size_t i)
{
    putVec(buffer, p.position[i]);
    putVec(buffer, p.velocity[i]);
    putVec(buffer, p.angularVelocity[i]);
    putVec(buffer, p.kickVelocityChange[i]);
}
constexpr std::size_t ghostMotionBytes = 12 * sizeof(double);

} // namespace

void DEMSystem::setDecomposition(DecompositionCallbacks callbacks)
{
    if (stepCount_ != 0) throw std::logic_error("DEMSystem::setDecomposition: call it before the first step");
    if (!callbacks.exchange) throw InvalidParameter("decomposition.exchange", "no DomainExchange given");
    if (!callbacks.departures || !callbacks.departing || !callbacks.arrived || !callbacks.ghostRanks ||
        !callbacks.injectionRank) {
        throw InvalidParameter("decomposition", "every callback (departures, departing, arrived, ghostRanks, "
                                                "injectionRank) must be set");
    }
    const int count = callbacks.exchange->processCount();
    const int rank = callbacks.exchange->rank();
    if (count < 1 || rank < 0 || rank >= count) {
        throw InvalidParameter("decomposition.rank", rank, "[0, processCount " + std::to_string(count) + ")");
    }
    auto d = std::make_unique<Decomposition>();
    d->callbacks = std::move(callbacks);
    d->rank = rank;
    d->processCount = count;
    const std::size_t n = static_cast<std::size_t>(count);
    d->send.resize(n);
    d->received.resize(n);
    d->historiesTo.resize(n);
    d->ghostSends.resize(n);
    d->ghostStart.assign(n, 0);
    d->ghostCount.assign(n, 0);
    decomposition_ = std::move(d);
    needsRebuild_ = true;
    forcesValid_ = false;
}

ParticleId DEMSystem::skipParticleId()
{
    // As addParticle: the forces are recomputed and the lists rebuilt at the next step,
    // which keeps that step's collective calls the same on every process
    forcesValid_ = false;
    needsRebuild_ = true;
    return nextId_++;
}

RemoteParticles DEMSystem::remoteParticles()
{
    // (collective: three MAXOFs, in beginOuterStep on every process alike)
    Decomposition& d = *decomposition_;
    const std::size_t n = particles_.ownedCount();
    double speed = 0.0, acceleration = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        speed = std::max(speed, particles_.velocity[i].norm());
        acceleration = std::max(acceleration, settings_.multiRate.accelerationSafety *
                                                  particles_.externalForce[i].norm() * particles_.inverseMass[i]);
    }
    RemoteParticles remote;
    remote.maxSpeed = d.callbacks.exchange->maxOf(speed);
    remote.maxAcceleration = d.callbacks.exchange->maxOf(acceleration) + settings_.gravity.norm();
    remote.maxRadius = d.callbacks.exchange->maxOf(maxParticleRadius());
    remote.otherDomainWithin = [&d](const Vec3& x, double reach) {
        d.ranks.clear();
        d.callbacks.ghostRanks(x, reach, d.ranks);
        for (const int r : d.ranks) {
            if (r != d.rank) return true;
        }
        return false;
    };
    return remote;
}

void DEMSystem::dropGhosts()
{
    captureHistories();
    particles_.clearGhosts();
    if (decomposition_) decomposition_->ghostListsValid = false;
    needsRebuild_ = true;
}

void DEMSystem::stepDecomposed(double dt)
{
    Decomposition& d = *decomposition_;
    const double maxDisplacementSquared = openStep(dt);
    bool rebuild = false;
    {
        ScopedPhaseTimer timer(profile_.neighbourSearch);
        d.departures.clear();
        d.callbacks.departures(particles_, d.departures);
        const double halfSkin = 0.5 * settings_.skin;
        const bool localDue = needsRebuild_ || maxDisplacementSquared > halfSkin * halfSkin;
        // One exchange: the rebuild flag and the ghosts' motion together (the
        // motion is used only when no process asks for a rebuild)
        rebuild = refreshGhosts(localDue || !d.departures.empty());
        if (rebuild) beginDecomposedRebuild();
    }
    {
        ScopedPhaseTimer timer(profile_.injection);
        if (injectDecomposed(dt)) {
            // A new particle must appear as a ghost where needed: a rebuild everywhere
            // (the injectors' state is replicated, so every process knows)
            dropGhosts();
            addCreatedParticles();
            if (!rebuild) countRebuildAndSort();
            sendGhosts();
            rebuild = true;
        }
    }
    {
        ScopedPhaseTimer timer(profile_.neighbourSearch);
        ensureWallGrid(maxParticleRadius());
        if (rebuild) rebuildNeighbours(false);
    }
    closeStep(dt);
    if (multiRateActive_) ++outerSubStep_;
}

void DEMSystem::beginDecomposedRebuild()
{
    Decomposition& d = *decomposition_;
    // The departures by id: the removals below move indices
    d.departingIds.clear();
    const std::size_t owned = particles_.ownedCount();
    for (const Departure& departure : d.departures) {
        if (departure.index >= owned || departure.rank < 0 || departure.rank >= d.processCount ||
            departure.rank == d.rank) {
            throw std::logic_error("DEMSystem (decomposed): departure of index " + std::to_string(departure.index) +
                                   " to rank " + std::to_string(departure.rank) + " is invalid (rank " +
                                   std::to_string(d.rank) + ", " + std::to_string(owned) + " owned)");
        }
        d.departingIds.emplace_back(particles_.id[departure.index], departure.rank);
    }
    std::sort(d.departingIds.begin(), d.departingIds.end());
    d.departingIds.erase(std::unique(d.departingIds.begin(), d.departingIds.end(),
                                     [](const auto& a, const auto& b) { return a.first == b.first; }),
                         d.departingIds.end());
    dropGhosts();
    removeLeavers();
    migrateDepartures();
    // r_max of the ghost reach and the cells: the largest radius on any process
    largestRadius_ = std::max(largestRadius_, d.callbacks.exchange->maxOf(largestRadius_));
    countRebuildAndSort();
    sendGhosts();
}

void DEMSystem::migrateDepartures()
{
    Decomposition& d = *decomposition_;
    const std::size_t ranks = static_cast<std::size_t>(d.processCount);
    for (std::size_t p = 0; p < ranks; ++p) {
        d.send[p].clear();
        d.historiesTo[p].clear();
        put(d.send[p], std::uint64_t(0));  // particle count, set below
    }
    auto departingRank = [&d](ParticleId id) {
        const auto it = std::lower_bound(d.departingIds.begin(), d.departingIds.end(), std::make_pair(id, -1));
        return it != d.departingIds.end() && it->first == id ? it->second : -1;
    };
    // The histories of the departing particles' pairs go with them; this process keeps its
    // copies (the pair may remain here as an owned-ghost pair)
    if (!d.departingIds.empty()) {
        for (const PairHistory& h : pendingHistories_) {
            const int first = departingRank(h.firstId);
            const int second = departingRank(h.secondId);
            if (first >= 0) d.historiesTo[static_cast<std::size_t>(first)].push_back(h);
            if (second >= 0 && second != first) d.historiesTo[static_cast<std::size_t>(second)].push_back(h);
        }
    }
    // Descending indices: a removal moves the last owned particle, never a pending one
    d.ranks.clear();
    std::vector<std::size_t>& indices = nearInjectorBuffer_;  // (reused: free until the injection)
    indices.clear();
    for (const auto& entry : d.departingIds) {
        const std::int64_t index = particles_.indexOf(entry.first);
        if (index != noIndex) indices.push_back(static_cast<std::size_t>(index));  // else removed as a leaver
    }
    std::sort(indices.begin(), indices.end());
    for (std::size_t k = indices.size(); k-- > 0;) {
        const std::size_t i = indices[k];
        const int to = departingRank(particles_.id[i]);
        if (multiRateActive_ && particles_.freeFlight[i]) {
            throw std::logic_error("DEMSystem (decomposed): particle " + std::to_string(particles_.id[i]) +
                                   " left its domain while flying free (FreeFlight.hpp's domain clearance)");
        }
        std::vector<char>& out = d.send[static_cast<std::size_t>(to)];
        std::uint64_t count = 0;
        std::memcpy(&count, out.data(), sizeof(count));
        ++count;
        std::memcpy(out.data(), &count, sizeof(count));
        const ParticleStore& p = particles_;
        put(out, p.id[i]);
        putVec(out, p.position[i]);
        putVec(out, p.velocity[i]);
        putVec(out, p.angularVelocity[i]);
        putVec(out, p.kickVelocityChange[i]);
        putVec(out, p.externalForce[i]);
        putVec(out, p.externalImpulse[i]);
        putVec(out, p.referencePosition[i]);
        put(out, p.radius[i]);
        put(out, p.material[i]);
        put(out, p.freeFlight[i]);
        const WallContactSlot* slots = p.wallSlots(i);
        for (int s = 0; s < maxWallContactsPerParticle; ++s) {
            putVec(out, slots[s].normal);
            putVec(out, slots[s].tangentialDisplacement);
            put(out, static_cast<std::uint8_t>(slots[s].active));
        }
        d.payload.clear();
        d.callbacks.departing(particles_, i, to, d.payload);
        put(out, static_cast<std::uint64_t>(d.payload.size()));
        out.insert(out.end(), d.payload.begin(), d.payload.end());
        account_.departedCount += 1;
        account_.departedMass += p.mass[i];
        particles_.removeOwned(i);
    }
    activeListStale_ = true;
    for (std::size_t p = 0; p < ranks; ++p) {
        if (d.send[p].size() == sizeof(std::uint64_t) && d.historiesTo[p].empty()) {
            // nothing for p: no message (an exchange may carry messages to the neighbour
            // ranks only, DomainExchange.hpp)
            d.send[p].clear();
            continue;
        }
        put(d.send[p], static_cast<std::uint64_t>(d.historiesTo[p].size()));
        for (const PairHistory& h : d.historiesTo[p]) {
            put(d.send[p], h.firstId);
            put(d.send[p], h.secondId);
            putVec(d.send[p], h.tangentialDisplacement);
        }
    }
    d.send[static_cast<std::size_t>(d.rank)].clear();
    d.callbacks.exchange->exchangeBytes(d.send, d.received);
    d.receivedHistories.clear();
    for (std::size_t from = 0; from < ranks; ++from) {
        if (static_cast<int>(from) == d.rank || d.received[from].empty()) continue;
        ByteReader in(d.received[from]);
        const std::uint64_t count = in.get<std::uint64_t>();
        for (std::uint64_t k = 0; k < count; ++k) {
            const ParticleId id = in.get<ParticleId>();
            ParticleInit init;
            init.position = in.getVec();
            init.velocity = in.getVec();
            init.angularVelocity = in.getVec();
            const Vec3 kickVelocityChange = in.getVec();
            const Vec3 externalForce = in.getVec();
            const Vec3 externalImpulse = in.getVec();
            const Vec3 referencePosition = in.getVec();
            init.radius = in.get<double>();
            init.material = in.get<std::int32_t>();
            const std::uint8_t freeFlight = in.get<std::uint8_t>();
            const std::size_t i =
                particles_.addOwned(id, init, materials_.particleMaterial(init.material).density);
            particles_.kickVelocityChange[i] = kickVelocityChange;
            particles_.externalForce[i] = externalForce;
            particles_.externalImpulse[i] = externalImpulse;
            particles_.referencePosition[i] = referencePosition;
            particles_.freeFlight[i] = freeFlight;
            WallContactSlot* slots = particles_.wallSlots(i);
            for (int s = 0; s < maxWallContactsPerParticle; ++s) {
                slots[s].normal = in.getVec();
                slots[s].tangentialDisplacement = in.getVec();
                slots[s].active = in.get<std::uint8_t>() != 0;
            }
            const std::uint64_t payloadSize = in.get<std::uint64_t>();
            const char* payload = in.skip(payloadSize);
            account_.arrivedCount += 1;
            account_.arrivedMass += particles_.mass[i];
            largestRadius_ = std::max(largestRadius_, init.radius);
            d.callbacks.arrived(particles_, i, static_cast<int>(from), payload, payloadSize);
        }
        const std::uint64_t historyCount = in.get<std::uint64_t>();
        for (std::uint64_t k = 0; k < historyCount; ++k) {
            PairHistory h;
            h.firstId = in.get<ParticleId>();
            h.secondId = in.get<ParticleId>();
            h.tangentialDisplacement = in.getVec();
            d.receivedHistories.push_back(h);
        }
    }
    if (d.receivedHistories.empty()) return;
    // One history per pair: this process may hold the pair already (from its owned-ghost
    // pair), and two senders may send the same one; both copies evolved alike
    d.historyKeys.clear();
    for (const PairHistory& h : pendingHistories_) d.historyKeys.push_back(pairKey(h));
    std::sort(d.historyKeys.begin(), d.historyKeys.end());
    const std::size_t known = d.historyKeys.size();
    for (const PairHistory& h : d.receivedHistories) {
        const auto key = pairKey(h);
        if (std::binary_search(d.historyKeys.begin(), d.historyKeys.begin() + static_cast<std::ptrdiff_t>(known), key))
            continue;
        if (std::find(d.historyKeys.begin() + static_cast<std::ptrdiff_t>(known), d.historyKeys.end(), key) !=
            d.historyKeys.end())
            continue;
        d.historyKeys.push_back(key);
        pendingHistories_.push_back(h);
    }
}

void DEMSystem::sendGhosts()
{
    Decomposition& d = *decomposition_;
    const std::size_t ranks = static_cast<std::size_t>(d.processCount);
    for (std::size_t p = 0; p < ranks; ++p) {
        d.send[p].clear();
        d.ghostSends[p].clear();
    }
    const double extraReach = maxParticleRadius() + settings_.skin;
    const std::size_t owned = particles_.ownedCount();
    for (std::size_t i = 0; i < owned; ++i) {
        // (a particle flying free over a multi-rate outer step is clear of the other domains
        // by more than any contact reach there: FreeFlight.hpp; it sits at its end position)
        if (multiRateActive_ && particles_.freeFlight[i]) continue;
        d.ranks.clear();
        d.callbacks.ghostRanks(particles_.position[i], particles_.radius[i] + extraReach, d.ranks);
        if (d.ranks.empty()) continue;
        std::sort(d.ranks.begin(), d.ranks.end());
        d.ranks.erase(std::unique(d.ranks.begin(), d.ranks.end()), d.ranks.end());
        for (const int to : d.ranks) {
            if (to == d.rank) continue;
            if (to < 0 || to >= d.processCount) {
                throw std::logic_error("DEMSystem (decomposed): ghostRanks gave rank " + std::to_string(to));
            }
            d.ghostSends[static_cast<std::size_t>(to)].push_back(static_cast<std::uint32_t>(i));
            putGhost(d.send[static_cast<std::size_t>(to)], particles_, i);
        }
    }
    d.callbacks.exchange->exchangeBytes(d.send, d.received);
    receiveGhosts();
    d.ghostListsValid = true;
}

void DEMSystem::receiveGhosts()
{
    Decomposition& d = *decomposition_;
    for (std::size_t from = 0; from < d.received.size(); ++from) {
        d.ghostStart[from] = particles_.size();
        d.ghostCount[from] = 0;
        if (static_cast<int>(from) == d.rank) continue;
        ByteReader in(d.received[from]);
        while (!in.atEnd()) {
            const ParticleId id = in.get<ParticleId>();
            ParticleInit init;
            init.position = in.getVec();
            init.velocity = in.getVec();
            init.angularVelocity = in.getVec();
            const Vec3 kickVelocityChange = in.getVec();
            const Vec3 referencePosition = in.getVec();
            init.radius = in.get<double>();
            init.material = in.get<std::int32_t>();
            const std::size_t g = particles_.addGhost(id, init, materials_.particleMaterial(init.material).density);
            particles_.kickVelocityChange[g] = kickVelocityChange;
            particles_.referencePosition[g] = referencePosition;
            ++d.ghostCount[from];
        }
    }
}

bool DEMSystem::refreshGhosts(bool rebuildWanted)
{
    // The rebuild decision is global (a reduction of every process's wish); without a
    // rebuild, to every rank it sends ghosts to: the motion of the particles sent to it as
    // ghosts at the last rebuild, in the same order (no message to the others). A rebuild
    // discards the motion: it sends the ghosts afresh.
    Decomposition& d = *decomposition_;
    const bool wanted = rebuildWanted || !d.ghostListsValid;
    if (d.callbacks.exchange->anyOf(wanted)) return true;
    const std::size_t ranks = static_cast<std::size_t>(d.processCount);
    for (std::size_t p = 0; p < ranks; ++p) {
        d.send[p].clear();
        if (static_cast<int>(p) == d.rank) continue;
        for (const std::uint32_t i : d.ghostSends[p]) putGhostMotion(d.send[p], particles_, i);
    }
    d.callbacks.exchange->exchangeBytes(d.send, d.received);
    for (std::size_t from = 0; from < ranks; ++from) {
        if (static_cast<int>(from) == d.rank) continue;
        if (d.received[from].size() != d.ghostCount[from] * ghostMotionBytes) {
            throw std::logic_error("DEMSystem (decomposed): rank " + std::to_string(from) + " refreshed " +
                                   std::to_string(d.received[from].size() / ghostMotionBytes) + " ghosts, " +
                                   std::to_string(d.ghostCount[from]) + " expected");
        }
        if (d.ghostCount[from] == 0) continue;
        ByteReader in(d.received[from]);
        const std::size_t end = d.ghostStart[from] + d.ghostCount[from];
        for (std::size_t g = d.ghostStart[from]; g < end; ++g) {
            particles_.position[g] = in.getVec();
            particles_.velocity[g] = in.getVec();
            particles_.angularVelocity[g] = in.getVec();
            particles_.kickVelocityChange[g] = in.getVec();
        }
    }
    return false;
}

bool DEMSystem::injectDecomposed(double dt)
{
    Decomposition& d = *decomposition_;
    DomainExchange& exchange = *d.callbacks.exchange;
    d.created.clear();
    for (auto& injectorPointer : injectors_) {
        Injector& injector = *injectorPointer;
        if (!injector.particleDue(time_, dt)) {
            injector.inject(time_, dt, [](const Vec3&, double) { return false; }, createdBuffer_);
            continue;  // only accumulates mass
        }
        // The owned particles and ghosts near the injection plane and region
        const InjectionRegion& region = injector.region();
        const double reach = injector.sizes().maxRadius() + maxParticleRadius();
        nearInjectorBuffer_.clear();
        for (std::size_t i = 0; i < particles_.size(); ++i) {
            if (region.mayTouch(particles_.position[i], reach)) nearInjectorBuffer_.push_back(i);
        }
        createdBuffer_.clear();
        // The same answer everywhere: the rank that would own the candidate evaluates it
        // (its owned particles and ghosts hold every particle it could touch), the others
        // agree; the earlier particles of the step (every injector's) are known to all
        auto overlaps = [](const std::vector<ParticleInit>& created, const Vec3& centre, double radius) {
            for (const ParticleInit& other : created) {
                const double contact = radius + other.radius;
                if ((other.position - centre).squaredNorm() < contact * contact) return true;
            }
            return false;
        };
        auto isFree = [&](const Vec3& centre, double radius) {
            bool free = true;
            if (d.callbacks.injectionRank(centre) == d.rank) {
                for (std::size_t i : nearInjectorBuffer_) {
                    const double contact = radius + particles_.radius[i];
                    if ((particles_.position[i] - centre).squaredNorm() < contact * contact) {
                        free = false;
                        break;
                    }
                }
                free = free && !overlaps(d.created, centre, radius) && !overlaps(createdBuffer_, centre, radius) &&
                       clearOfWalls(centre, radius);
            }
            return !exchange.anyOf(!free);
        };
        injector.inject(time_, dt, isFree, createdBuffer_);
        d.created.insert(d.created.end(), createdBuffer_.begin(), createdBuffer_.end());
        createdBuffer_.clear();
    }
    return !d.created.empty();
}

void DEMSystem::addCreatedParticles()
{
    Decomposition& d = *decomposition_;
    for (const ParticleInit& init : d.created) {
        // The id on every process; the particle on the rank that owns its centre
        const ParticleId id = nextId_++;
        largestRadius_ = std::max(largestRadius_, init.radius);
        if (init.radius + settings_.skin > wallGridReach_) wallGridReach_ = 0.0;
        if (d.callbacks.injectionRank(init.position) != d.rank) continue;
        const std::size_t index = particles_.addOwned(id, init, materials_.particleMaterial(init.material).density);
        account_.injectedCount += 1;
        account_.injectedMass += particles_.mass[index];
    }
    d.created.clear();
    activeListStale_ = true;
}

void DEMSystem::writeDecompositionState(std::ostream& out) const
{
    if (!decomposition_) return;
    const Decomposition& d = *decomposition_;
    out << "decomposition " << d.rank << ' ' << d.processCount << ' ' << d.ghostListsValid << '\n';
    if (!d.ghostListsValid) return;
    for (const std::vector<std::uint32_t>& sends : d.ghostSends) {
        out << sends.size();
        for (const std::uint32_t i : sends) out << ' ' << particles_.id[i];
        out << '\n';
    }
}

void DEMSystem::readDecompositionState(std::istream& in)
{
    Decomposition& d = *decomposition_;
    const std::size_t ranks = static_cast<std::size_t>(d.processCount);
    bool valid = false;
    int rank = -1, count = 0;
    in >> rank >> count >> valid;
    if (!in || rank != d.rank || count != d.processCount) {
        throw std::runtime_error("DEMSystem::readState: the state is rank " + std::to_string(rank) + " of " +
                                 std::to_string(count) + ", the system rank " + std::to_string(d.rank) + " of " +
                                 std::to_string(d.processCount));
    }
    d.ghostListsValid = valid;
    for (std::size_t p = 0; p < ranks; ++p) {
        d.ghostSends[p].clear();
        if (!valid) continue;
        std::size_t count = 0;
        in >> count;
        for (std::size_t k = 0; k < count; ++k) {
            ParticleId id = 0;
            in >> id;
            const std::int64_t i = particles_.indexOf(id);
            if (!in || i == noIndex) throw std::runtime_error("DEMSystem::readState: ghost of an absent particle");
            d.ghostSends[p].push_back(static_cast<std::uint32_t>(i));
        }
    }
    if (!in) throw std::runtime_error("DEMSystem::readState: truncated decomposition record");
}

bool DEMSystem::restoreGhosts()
{
    Decomposition& d = *decomposition_;
    const std::size_t ranks = static_cast<std::size_t>(d.processCount);
    // The ghosts as they were (their reference positions reproduce the lists): the same
    // records, in the same order, as at the writing run's last rebuild
    for (std::size_t p = 0; p < ranks; ++p) {
        d.send[p].clear();
        for (const std::uint32_t i : d.ghostSends[p]) putGhost(d.send[p], particles_, i);
    }
    d.callbacks.exchange->exchangeBytes(d.send, d.received);
    receiveGhosts();
    return !d.callbacks.exchange->anyOf(!d.ghostListsValid);
}

} // namespace dem
} // namespace pneuBend
