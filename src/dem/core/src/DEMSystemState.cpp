// DEMSystem::writeState / readState: the full dynamic state as text at max_digits10
// (decimal round trip is exact for IEEE doubles), so a continued run is bitwise
// identical to an uninterrupted one. The neighbour list is rebuilt on reading from the
// stored reference positions, which reproduces the pair order of the writing run.
// DecomposedState.cpp parses this format too (merge / split): change both together.

#include "pneuBendDEM/DEMSystem.hpp"

#include <algorithm>
#include <istream>
#include <limits>
#include <ostream>

namespace pneuBend {
namespace dem {

namespace {
constexpr const char* stateMagic = "pneuBendDEMState";
constexpr int stateVersion = 1;

void writeVec(std::ostream& out, const Vec3& v)
{
    out << ' ' << v.x() << ' ' << v.y() << ' ' << v.z();
}

Vec3 readVec(std::istream& in)
{
    Vec3 v;
    in >> v.x() >> v.y() >> v.z();
    return v;
}

void expectKeyword(std::istream& in, const std::string& expected)
{
    std::string keyword;
    in >> keyword;
    if (!in || keyword != expected) {
        throw std::runtime_error("DEMSystem::readState: expected '" + expected + "', got '" + keyword + "'");
    }
}
} // namespace

void DEMSystem::writeState(std::ostream& out) const
{
    const auto oldPrecision = out.precision(std::numeric_limits<double>::max_digits10);
    out << stateMagic << ' ' << stateVersion << '\n';
    out << "time " << time_ << ' ' << stepCount_ << ' ' << nextId_ << ' ' << rebuildCounter_ << ' '
        << needsRebuild_ << ' ' << forcesValid_ << '\n';
    out << "largestRadius " << largestRadius_ << ' ' << neighbours_.appendedSinceBuild() << '\n';
    out << "account " << account_.injectedCount << ' ' << account_.injectedMass << ' ' << account_.exitedCount << ' '
        << account_.exitedMass << ' ' << account_.lostCount << ' ' << account_.lostMass << '\n';
    out << "inlet " << account_.inletCount << ' ' << account_.inletMass << '\n';
    out << "migration " << account_.arrivedCount << ' ' << account_.arrivedMass << ' ' << account_.departedCount << ' '
        << account_.departedMass << '\n';
    out << "outlets " << outlets_.size() << '\n';
    for (const Outlet& outlet : outlets_) out << outlet.exitedCount << ' ' << outlet.exitedMass << '\n';
    const ParticleStore& p = particles_;
    out << "particles " << p.ownedCount() << '\n';
    for (std::size_t i = 0; i < p.ownedCount(); ++i) {
        out << p.id[i] << ' ' << p.material[i] << ' ' << p.radius[i];
        writeVec(out, p.position[i]);
        writeVec(out, p.velocity[i]);
        writeVec(out, p.angularVelocity[i]);
        writeVec(out, p.contactForce[i]);
        writeVec(out, p.contactTorque[i]);
        out << ' ' << p.rollingTorqueMagnitude[i];
        writeVec(out, p.externalForce[i]);
        writeVec(out, p.externalImpulse[i]);
        writeVec(out, p.referencePosition[i]);
        const WallContactSlot* slots = p.wallSlots(i);
        for (int k = 0; k < maxWallContactsPerParticle; ++k) {
            out << ' ' << slots[k].active;
            writeVec(out, slots[k].normal);
            writeVec(out, slots[k].tangentialDisplacement);
        }
        out << '\n';
    }
    const std::vector<PairHistory> histories =
        historiesCaptured_ ? pendingHistories_ : neighbours_.contactHistories(particles_);
    out << "pairHistories " << histories.size() << '\n';
    for (const PairHistory& h : histories) {
        out << h.firstId << ' ' << h.secondId;
        writeVec(out, h.tangentialDisplacement);
        out << '\n';
    }
    out << "injectors " << injectors_.size() << '\n';
    for (const auto& injector : injectors_) injector->writeState(out);
    writeDecompositionState(out);
    out << "end\n";
    out.precision(oldPrecision);
}

void DEMSystem::readState(std::istream& in)
{
    prepare();
    std::string magic;
    int version = 0;
    in >> magic >> version;
    if (magic != stateMagic || version != stateVersion) {
        throw std::runtime_error("DEMSystem::readState: not a pneuBendDEMState version 1 stream");
    }
    expectKeyword(in, "time");
    in >> time_ >> stepCount_ >> nextId_ >> rebuildCounter_ >> needsRebuild_ >> forcesValid_;
    double largestRadius = 0.0;
    expectKeyword(in, "largestRadius");
    std::size_t appendedSinceBuild = 0;
    in >> largestRadius >> appendedSinceBuild;
    expectKeyword(in, "account");
    in >> account_.injectedCount >> account_.injectedMass >> account_.exitedCount >> account_.exitedMass >>
        account_.lostCount >> account_.lostMass;
    // (optional: a state written before the inlet account has none)
    std::string keyword;
    in >> keyword;
    account_.inletCount = 0;
    account_.inletMass = 0.0;
    if (keyword == "inlet") {
        in >> account_.inletCount >> account_.inletMass;
        in >> keyword;
    }
    account_.arrivedCount = account_.departedCount = 0;
    account_.arrivedMass = account_.departedMass = 0.0;
    if (keyword == "migration") {  // (optional as well)
        in >> account_.arrivedCount >> account_.arrivedMass >> account_.departedCount >> account_.departedMass;
        in >> keyword;
    }
    if (!in || keyword != "outlets") {
        throw std::runtime_error("DEMSystem::readState: expected 'outlets', got '" + keyword + "'");
    }
    std::size_t outletCount = 0;
    in >> outletCount;
    if (outletCount != outlets_.size()) {
        throw std::runtime_error("DEMSystem::readState: the state has " + std::to_string(outletCount) +
                                 " outlets, the system " + std::to_string(outlets_.size()));
    }
    for (Outlet& outlet : outlets_) in >> outlet.exitedCount >> outlet.exitedMass;
    expectKeyword(in, "particles");
    std::size_t count = 0;
    in >> count;
    particles_ = ParticleStore();
    largestRadius_ = 0.0;
    for (const auto& injector : injectors_) largestRadius_ = std::max(largestRadius_, injector->sizes().maxRadius());
    particles_.reserve(std::max(count, settings_.reserveParticles));
    for (std::size_t k = 0; k < count; ++k) {
        ParticleId id = 0;
        ParticleInit init;
        in >> id >> init.material >> init.radius;
        init.position = readVec(in);
        init.velocity = readVec(in);
        init.angularVelocity = readVec(in);
        if (!in) throw std::runtime_error("DEMSystem::readState: truncated particle record");
        const std::size_t i = particles_.addOwned(id, init, materials_.particleMaterial(init.material).density);
        largestRadius_ = std::max(largestRadius_, init.radius);
        particles_.contactForce[i] = readVec(in);
        particles_.contactTorque[i] = readVec(in);
        in >> particles_.rollingTorqueMagnitude[i];
        particles_.externalForce[i] = readVec(in);
        particles_.externalImpulse[i] = readVec(in);
        particles_.referencePosition[i] = readVec(in);
        WallContactSlot* slots = particles_.wallSlots(i);
        for (int s = 0; s < maxWallContactsPerParticle; ++s) {
            in >> slots[s].active;
            slots[s].normal = readVec(in);
            slots[s].tangentialDisplacement = readVec(in);
        }
    }
    expectKeyword(in, "pairHistories");
    std::size_t historyCount = 0;
    in >> historyCount;
    std::vector<PairHistory> histories(historyCount);
    for (PairHistory& h : histories) {
        in >> h.firstId >> h.secondId;
        h.tangentialDisplacement = readVec(in);
    }
    expectKeyword(in, "injectors");
    std::size_t injectorCount = 0;
    in >> injectorCount;
    if (injectorCount != injectors_.size()) {
        throw std::runtime_error("DEMSystem::readState: injector count differs from the configuration");
    }
    for (auto& injector : injectors_) injector->readState(in);
    in >> keyword;
    const bool decomposedState = keyword == "decomposition";
    if (decomposedState != decomposed()) {
        throw std::runtime_error(decomposedState
                                     ? "DEMSystem::readState: the state is one process's of a decomposed run "
                                       "(merge the processes' states, DecomposedState.hpp, or setDecomposition first)"
                                     : "DEMSystem::readState: a serial state in a decomposed run (split it, "
                                       "DecomposedState.hpp)");
    }
    if (decomposedState) {
        readDecompositionState(in);
        in >> keyword;
    }
    if (!in || keyword != "end") throw std::runtime_error("DEMSystem::readState: expected 'end', got '" + keyword + "'");
    largestRadius_ = std::max(largestRadius_, largestRadius);
    const bool pendingRebuild = needsRebuild_;
    wallGridReach_ = 0.0;
    ensureWallGrid(maxParticleRadius());
    // Rebuild the lists exactly as the writing run had them (from referencePosition).
    pendingHistories_ = histories;
    historiesCaptured_ = true;
    if (decomposedState && !restoreGhosts()) {
        // A writing process had dropped its ghosts (a removal after its last rebuild): the
        // next step rebuilds on every process, with the histories kept pending until then
        // (the other processes' lists lack its ghosts: built now, they would lose the
        // histories of those pairs)
        needsRebuild_ = true;
    } else {
        rebuildNeighbours(true, appendedSinceBuild);
        needsRebuild_ = pendingRebuild;
    }
    removed_.clear();
    wallContacts_.penetratedParticles().clear();
    recorder_.statistics().reset();
}

} // namespace dem
} // namespace pneuBend
