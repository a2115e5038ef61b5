#pragma once
// DomainExchange: what a DEMSystem needs from the processes of a decomposed run (one
// DEMSystem per process, each owning the particles whose centre lies in its part of the
// mesh), and the adapter's callbacks that say where a particle belongs.
//
// The core knows no MPI: the adapter implements DomainExchange (MPI_Allreduce, messages
// between neighbour processes, or threads in the unit tests) and the callbacks (its mesh
// decomposition).
// Every DomainExchange call is collective: all processes make it at the same point of the
// same step; DEMSystem makes them in the same order on every process (DEMSystem.hpp, the
// decomposed step).
//
// What the callbacks must guarantee (the core cannot check it):
//   - ghostRanks(x, reach) returns every other rank that owns, or could own before the
//     next rebuild, a particle whose centre is within `reach` of x. With departures
//     reported every step an owned centre is inside its domain, and the ranks whose
//     domain comes within `reach` of x are enough; when the adapter reports departures
//     only on some steps, it must widen its domains by the distance a particle can stray
//     outside its domain between two reports.
//   - injectionRank(c) gives the same rank on every process for the same centre.
//   - Manual particles: every process calls DEMSystem::addParticle (the owner) or
//     DEMSystem::skipParticleId (the others) for each one, in the same order.

#include "pneuBendDEM/ParticleStore.hpp"
#include "pneuBendDEM/Types.hpp"

#include <cstddef>
#include <functional>
#include <vector>

namespace pneuBend {
namespace dem {

/// An owned particle that left this process's domain in the last drift.
struct Departure {
    std::size_t index = 0;  ///< owned index at the call of DecompositionCallbacks::departures
    int rank = -1;          ///< the rank whose domain holds its centre now
};

/// The processes of a decomposed run. Every call is collective: all processes make it at
/// the same point.
class DomainExchange {
public:
    virtual ~DomainExchange() = default;
    virtual int rank() const = 0;
    virtual int processCount() const = 0;
    /// Logical OR of `flag` over the processes.
    virtual bool anyOf(bool flag) = 0;
    /// Maximum of `value` over the processes.
    virtual double maxOf(double value) = 0;
    /// send.size() == processCount(), send[rank()] empty; on return received[p] holds what
    /// p sent here (received is resized to processCount(); received[rank()] empty). The
    /// core sends an empty message to every rank it has nothing for, and only the ranks of
    /// ghostRanks and of the departures get anything: an implementation may carry the
    /// messages between neighbour ranks only (the adapter's does: mpiExchange).
    virtual void exchangeBytes(const std::vector<std::vector<char>>& send,
                               std::vector<std::vector<char>>& received) = 0;
};

/// The adapter's side of a decomposed run (DEMSystem::setDecomposition validates that all
/// are set).
struct DecompositionCallbacks {
    DomainExchange* exchange = nullptr;  ///< not owned; must outlive the DEMSystem's use
    /// Once per step after the drift: append the owned particles whose centre left this
    /// domain (index, rank that holds it now). The adapter may append nothing on steps
    /// where it does not locate.
    std::function<void(const ParticleStore&, std::vector<Departure>&)> departures;
    /// Before a departing particle is removed here: the adapter appends its own
    /// per-particle bytes.
    std::function<void(const ParticleStore&, std::size_t index, int toRank, std::vector<char>& payload)> departing;
    /// A particle arrived from fromRank, now owned here at `index` (the index at the call:
    /// a later spatial sort moves it, key adapter data by id), with the sender's payload.
    std::function<void(const ParticleStore&, std::size_t index, int fromRank, const char* payload,
                       std::size_t size)>
        arrived;
    /// The other ranks whose domain comes within `reach` of `position` (ghost targets);
    /// append to ranks.
    std::function<void(const Vec3& position, double reach, std::vector<int>& ranks)> ghostRanks;
    /// The rank whose domain holds an injection candidate's centre.
    std::function<int(const Vec3& centre)> injectionRank;
};

} // namespace dem
} // namespace pneuBend
