// DecomposedState: merge / split of DEMSystem states (the format of DEMSystemState.cpp).

#include "pneuBendDEM/DecomposedState.hpp"

#include "pneuBendDEM/ContactFormulas.hpp"
#include "pneuBendDEM/Results.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace pneuBend {
namespace dem {

namespace {

struct ParticleRecord {
    ParticleId id = 0;
    int material = 0;
    double radius = 0.0;
    Vec3 position = Vec3::Zero();
    std::string line;  // the record as written
};

struct HistoryRecord {
    ParticleId firstId = 0, secondId = 0;
    std::string line;
};

struct StateRecord {
    std::string magicLine;
    double time = 0.0;
    std::uint64_t stepCount = 0, nextId = 0, rebuildCounter = 0;
    bool needsRebuild = false, forcesValid = false;
    double largestRadius = 0.0;
    MassAccount account;
    std::vector<std::pair<std::uint64_t, double>> outlets;  // exited count, mass
    std::vector<ParticleRecord> particles;
    std::vector<HistoryRecord> histories;
    std::string injectors;  // "injectors n" and the injectors' states, verbatim
    bool decomposed = false;
    int rank = 0, processCount = 1;
};

[[noreturn]] void fail(const std::string& what)
{
    throw std::runtime_error("DecomposedState: " + what);
}

std::istringstream nextLine(std::istream& in, const std::string& keyword)
{
    std::string line;
    if (!std::getline(in, line)) fail("truncated state, expected '" + keyword + "'");
    std::istringstream fields(line);
    if (!keyword.empty()) {
        std::string word;
        fields >> word;
        if (word != keyword) fail("expected '" + keyword + "', got '" + line + "'");
    }
    return fields;
}

StateRecord parse(const std::string& text)
{
    StateRecord s;
    std::istringstream in(text);
    if (!std::getline(in, s.magicLine) || s.magicLine.rfind("pneuBendDEMState", 0) != 0) fail("not a DEM state");
    {
        auto f = nextLine(in, "time");
        f >> s.time >> s.stepCount >> s.nextId >> s.rebuildCounter >> s.needsRebuild >> s.forcesValid;
    }
    {
        auto f = nextLine(in, "largestRadius");
        f >> s.largestRadius;
    }
    {
        auto f = nextLine(in, "account");
        MassAccount& a = s.account;
        f >> a.injectedCount >> a.injectedMass >> a.exitedCount >> a.exitedMass >> a.lostCount >> a.lostMass;
    }
    std::string line, word;
    for (;;) {
        if (!std::getline(in, line)) fail("truncated state");
        std::istringstream f(line);
        f >> word;
        MassAccount& a = s.account;
        if (word == "inlet") {
            f >> a.inletCount >> a.inletMass;
        } else if (word == "migration") {
            f >> a.arrivedCount >> a.arrivedMass >> a.departedCount >> a.departedMass;
        } else if (word == "outlets") {
            std::size_t count = 0;
            f >> count;
            s.outlets.resize(count);
            for (auto& outlet : s.outlets) nextLine(in, "") >> outlet.first >> outlet.second;
            break;
        } else {
            fail("unexpected '" + line + "'");
        }
    }
    std::size_t count = 0;
    nextLine(in, "particles") >> count;
    s.particles.resize(count);
    for (ParticleRecord& p : s.particles) {
        if (!std::getline(in, p.line)) fail("truncated particle records");
        std::istringstream f(p.line);
        f >> p.id >> p.material >> p.radius >> p.position.x() >> p.position.y() >> p.position.z();
        if (!f) fail("bad particle record '" + p.line + "'");
    }
    nextLine(in, "pairHistories") >> count;
    s.histories.resize(count);
    for (HistoryRecord& h : s.histories) {
        if (!std::getline(in, h.line)) fail("truncated pair histories");
        std::istringstream(h.line) >> h.firstId >> h.secondId;
    }
    if (!std::getline(in, line) || line.rfind("injectors", 0) != 0) fail("expected 'injectors'");
    s.injectors = line + '\n';
    for (;;) {
        if (!std::getline(in, line)) fail("truncated state, expected 'end'");
        if (line == "end") break;
        if (line.rfind("decomposition", 0) == 0) {
            std::istringstream f(line);
            bool valid = false;
            f >> word >> s.rank >> s.processCount >> valid;
            s.decomposed = true;
            for (int p = 0; valid && p < s.processCount; ++p) nextLine(in, "");  // its ghosts: not needed
            continue;
        }
        s.injectors += line + '\n';
    }
    return s;
}

std::string write(const StateRecord& s)
{
    std::ostringstream out;
    out.precision(std::numeric_limits<double>::max_digits10);
    const MassAccount& a = s.account;
    out << s.magicLine << '\n';
    out << "time " << s.time << ' ' << s.stepCount << ' ' << s.nextId << ' ' << s.rebuildCounter << ' '
        << s.needsRebuild << ' ' << s.forcesValid << '\n';
    out << "largestRadius " << s.largestRadius << ' ' << 0 << '\n';
    out << "account " << a.injectedCount << ' ' << a.injectedMass << ' ' << a.exitedCount << ' ' << a.exitedMass
        << ' ' << a.lostCount << ' ' << a.lostMass << '\n';
    out << "inlet " << a.inletCount << ' ' << a.inletMass << '\n';
    out << "migration " << a.arrivedCount << ' ' << a.arrivedMass << ' ' << a.departedCount << ' ' << a.departedMass
        << '\n';
    out << "outlets " << s.outlets.size() << '\n';
    for (const auto& outlet : s.outlets) out << outlet.first << ' ' << outlet.second << '\n';
    out << "particles " << s.particles.size() << '\n';
    for (const ParticleRecord& p : s.particles) out << p.line << '\n';
    out << "pairHistories " << s.histories.size() << '\n';
    for (const HistoryRecord& h : s.histories) out << h.line << '\n';
    out << s.injectors;
    if (s.decomposed) out << "decomposition " << s.rank << ' ' << s.processCount << ' ' << 0 << '\n';
    out << "end\n";
    return out.str();
}

std::pair<ParticleId, ParticleId> pairKey(const HistoryRecord& h)
{
    return {std::min(h.firstId, h.secondId), std::max(h.firstId, h.secondId)};
}

} // namespace

std::string mergeDecomposedStates(const std::vector<std::string>& processStates)
{
    if (processStates.empty()) fail("no process states to merge");
    std::vector<StateRecord> states;
    for (const std::string& text : processStates) states.push_back(parse(text));
    StateRecord merged = states.front();
    merged.decomposed = false;
    merged.particles.clear();
    merged.histories.clear();
    merged.account = MassAccount();
    for (auto& outlet : merged.outlets) outlet = {0, 0.0};
    std::map<std::pair<ParticleId, ParticleId>, bool> pairsSeen;
    for (std::size_t r = 0; r < states.size(); ++r) {
        const StateRecord& s = states[r];
        if (!s.decomposed || s.rank != static_cast<int>(r) || s.processCount != static_cast<int>(states.size())) {
            fail("state " + std::to_string(r) + " is not rank " + std::to_string(r) + " of " +
                 std::to_string(states.size()) + " of a decomposed run");
        }
        if (s.stepCount != merged.stepCount || s.time != merged.time || s.outlets.size() != merged.outlets.size()) {
            fail("the states are not of the same time and configuration");
        }
        merged.needsRebuild = merged.needsRebuild || s.needsRebuild;
        merged.forcesValid = merged.forcesValid && s.forcesValid;
        merged.largestRadius = std::max(merged.largestRadius, s.largestRadius);
        merged.nextId = std::max(merged.nextId, s.nextId);
        MassAccount& a = merged.account;
        a.injectedCount += s.account.injectedCount;
        a.injectedMass += s.account.injectedMass;
        a.exitedCount += s.account.exitedCount;
        a.exitedMass += s.account.exitedMass;
        a.lostCount += s.account.lostCount;
        a.lostMass += s.account.lostMass;
        a.inletCount += s.account.inletCount;
        a.inletMass += s.account.inletMass;
        for (std::size_t o = 0; o < s.outlets.size(); ++o) {
            merged.outlets[o].first += s.outlets[o].first;
            merged.outlets[o].second += s.outlets[o].second;
        }
        merged.particles.insert(merged.particles.end(), s.particles.begin(), s.particles.end());
        for (const HistoryRecord& h : s.histories) {
            if (pairsSeen.emplace(pairKey(h), true).second) merged.histories.push_back(h);
        }
    }
    std::sort(merged.particles.begin(), merged.particles.end(),
              [](const ParticleRecord& a, const ParticleRecord& b) { return a.id < b.id; });
    for (std::size_t k = 1; k < merged.particles.size(); ++k) {
        if (merged.particles[k].id == merged.particles[k - 1].id) {
            fail("particle " + std::to_string(merged.particles[k].id) + " is owned by two processes");
        }
    }
    return write(merged);
}

std::vector<std::string> splitSerialState(const std::string& serialState, int processCount,
                                          const std::function<int(ParticleId id, const Vec3& position)>& ownerRank,
                                          const std::vector<double>& particleDensity)
{
    if (processCount < 1) throw InvalidParameter("processCount", processCount, "[1, inf)");
    const StateRecord serial = parse(serialState);
    if (serial.decomposed) fail("the state to split is one process's of a decomposed run");
    const std::size_t n = static_cast<std::size_t>(processCount);
    std::vector<StateRecord> parts(n, serial);
    std::map<ParticleId, int> owner;
    for (std::size_t r = 0; r < n; ++r) {
        StateRecord& s = parts[r];
        s.particles.clear();
        s.histories.clear();
        s.decomposed = true;
        s.rank = static_cast<int>(r);
        s.processCount = processCount;
        s.needsRebuild = true;  // the ghosts: sent at the next step's rebuild
        if (r != 0) {
            s.account = MassAccount();
            for (auto& outlet : s.outlets) outlet = {0, 0.0};
        }
    }
    for (const ParticleRecord& p : serial.particles) {
        const int rank = ownerRank(p.id, p.position);
        if (rank < 0 || rank >= processCount) {
            throw InvalidParameter("ownerRank", rank, "[0, " + std::to_string(processCount) + ")");
        }
        if (p.material < 0 || static_cast<std::size_t>(p.material) >= particleDensity.size()) {
            throw InvalidParameter("particleDensity", static_cast<double>(particleDensity.size()),
                                   "a density for material " + std::to_string(p.material));
        }
        owner[p.id] = rank;
        parts[static_cast<std::size_t>(rank)].particles.push_back(p);
        if (rank != 0) {
            // The same mass as ParticleStore's (formulas::sphereMass), so the balances close
            const double mass = formulas::sphereMass(p.radius, particleDensity[static_cast<std::size_t>(p.material)]);
            MassAccount& arrived = parts[static_cast<std::size_t>(rank)].account;
            arrived.arrivedCount += 1;
            arrived.arrivedMass += mass;
            parts[0].account.departedCount += 1;
            parts[0].account.departedMass += mass;
        }
    }
    for (const HistoryRecord& h : serial.histories) {
        const auto first = owner.find(h.firstId);
        const auto second = owner.find(h.secondId);
        if (first != owner.end()) parts[static_cast<std::size_t>(first->second)].histories.push_back(h);
        if (second != owner.end() && (first == owner.end() || second->second != first->second)) {
            parts[static_cast<std::size_t>(second->second)].histories.push_back(h);
        }
    }
    std::vector<std::string> texts;
    for (const StateRecord& s : parts) texts.push_back(write(s));
    return texts;
}

} // namespace dem
} // namespace pneuBend
