#pragma once
// DecomposedState: the DEM states of a decomposed run (DEMSystem::writeState of each
// process, DomainExchange.hpp) merged into one serial state, and a serial state split
// into per-process states: what a reconstructPar / decomposePar of a case with a DEM
// state needs.
//
//   merge: the particles of all processes (by id), one history per particle pair (an
//          owned-ghost pair is held by both processes), the accounts and outlet counts
//          summed (the migrations cancel), the injectors of rank 0 (replicated: every
//          process runs every injector), the time and ids of rank 0.
//   split: each particle to ownerRank(id, position), to each process the histories of
//          the pairs with a member it owns, the injectors replicated; rank 0 keeps the
//          serial account and outlet counts, the others' particles enter their accounts
//          as arrived (rank 0's as departed), so each process's balance closes. The
//          processes' ghosts are not in a serial state: each split state asks for a
//          rebuild at its next step, which sends them.
// A serial run continued from a merged state, or a decomposed one from split states,
// follows the uninterrupted run to round-off (the force sums' order differs).
// The states are the text of DEMSystem::writeState; the functions parse what they
// combine and copy the rest verbatim (particle records, injector states).

#include "pneuBendDEM/Types.hpp"

#include <functional>
#include <string>
#include <vector>

namespace pneuBend {
namespace dem {

/// The serial state of the per-process states `processStates` (rank order) of one time.
std::string mergeDecomposedStates(const std::vector<std::string>& processStates);

/// `processCount` per-process states (rank order) of the serial state `serialState`;
/// particleDensity[m] is the density of particle material m [kg/m^3] (the accounts' masses).
std::vector<std::string> splitSerialState(const std::string& serialState, int processCount,
                                          const std::function<int(ParticleId id, const Vec3& position)>& ownerRank,
                                          const std::vector<double>& particleDensity);

} // namespace dem
} // namespace pneuBend
