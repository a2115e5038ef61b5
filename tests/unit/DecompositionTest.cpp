// Decomposed runs (DomainExchange.hpp): N "processes" are N threads, each stepping its own
// DEMSystem and meeting at every collective call (a barrier over shared buffers); the
// domains are half-spaces and boxes cut by planes. Every test compares the union of the
// processes' particles with one serial DEMSystem of the same configuration.
//
// Why the tolerances: a decomposed run computes every contact with the same operands as
// the serial run (the ghosts are bit copies, a pair's force is the same on either side of
// its orientation), so the only difference is the order in which a particle's contact
// forces are summed (its partners' indices differ): a round-off of 1e-16 relative per
// step, which a few contacts leave at that level (1e-12 m, 1e-10 m/s for the small
// scenes) and which a dense granular gas amplifies through its collisions (chaotic) over
// thousands of steps (1e-9 m and 1e-7 m/s, the brief's bound, with the measured worst case
// printed). Counts (particles, contacts, onsets) are exact.

#include "TestHelpers.hpp"

#include "pneuBendDEM/DecomposedState.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <atomic>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <set>
#include <sstream>
#include <thread>

using namespace demTest;

namespace {

// ---- N processes in one test: threads and a barrier ----

class ThreadHub {
public:
    explicit ThreadHub(int count) : flags(count), values(count), sends(count), count_(count) {}
    int count() const { return count_; }
    void barrier()
    {
        std::unique_lock<std::mutex> lock(mutex_);
        if (aborted_) throw std::runtime_error("another process failed");
        const std::uint64_t generation = generation_;
        if (++waiting_ == count_) {
            waiting_ = 0;
            ++generation_;
            wake_.notify_all();
        } else {
            wake_.wait(lock, [&] { return generation_ != generation || aborted_; });
        }
        if (aborted_) throw std::runtime_error("another process failed");
    }
    void abort()
    {
        std::lock_guard<std::mutex> lock(mutex_);
        aborted_ = true;
        wake_.notify_all();
    }

    std::vector<char> flags;
    std::vector<double> values;
    std::vector<const std::vector<std::vector<char>>*> sends;

private:
    int count_;
    std::mutex mutex_;
    std::condition_variable wake_;
    int waiting_ = 0;
    std::uint64_t generation_ = 0;
    bool aborted_ = false;
};

class ThreadExchange : public DomainExchange {
public:
    ThreadExchange(ThreadHub& hub, int rank) : hub_(hub), rank_(rank) {}
    int rank() const override { return rank_; }
    int processCount() const override { return hub_.count(); }
    bool anyOf(bool flag) override
    {
        hub_.flags[static_cast<std::size_t>(rank_)] = flag;
        hub_.barrier();
        bool any = false;
        for (const char f : hub_.flags) any = any || f;
        hub_.barrier();  // nobody writes the slots before all have read them
        return any;
    }
    double maxOf(double value) override
    {
        hub_.values[static_cast<std::size_t>(rank_)] = value;
        hub_.barrier();
        double result = value;
        for (const double v : hub_.values) result = std::max(result, v);
        hub_.barrier();
        return result;
    }
    void exchangeBytes(const std::vector<std::vector<char>>& send, std::vector<std::vector<char>>& received) override
    {
        if (send.size() != static_cast<std::size_t>(hub_.count()) || !send[static_cast<std::size_t>(rank_)].empty()) {
            throw std::logic_error("exchangeBytes: bad send buffers");
        }
        hub_.sends[static_cast<std::size_t>(rank_)] = &send;
        hub_.barrier();
        received.resize(send.size());
        for (std::size_t p = 0; p < send.size(); ++p) {
            if (static_cast<int>(p) == rank_) {
                received[p].clear();
            } else {
                received[p] = (*hub_.sends[p])[static_cast<std::size_t>(rank_)];
            }
        }
        hub_.barrier();
    }

private:
    ThreadHub& hub_;
    int rank_;
};

/// Domains: boxes [lower, upper) (infinite bounds allowed) that tile space.
struct Domains {
    std::vector<Eigen::AlignedBox3d> boxes;

    int rankOf(const Vec3& x) const
    {
        for (std::size_t r = 0; r < boxes.size(); ++r) {
            if ((x.array() >= boxes[r].min().array()).all() && (x.array() < boxes[r].max().array()).all()) {
                return static_cast<int>(r);
            }
        }
        throw std::logic_error("no domain holds the point");
    }
    double distance(int rank, const Vec3& x) const
    {
        const Eigen::AlignedBox3d& box = boxes[static_cast<std::size_t>(rank)];
        const Vec3 nearest = x.cwiseMax(box.min()).cwiseMin(box.max());
        return (x - nearest).norm();
    }
    /// Cut along x at the given planes.
    static Domains slabsX(const std::vector<double>& cuts)
    {
        Domains d;
        double lower = -infinity;
        for (std::size_t k = 0; k <= cuts.size(); ++k) {
            const double upper = k < cuts.size() ? cuts[k] : infinity;
            d.boxes.emplace_back(Vec3(lower, -infinity, -infinity), Vec3(upper, infinity, infinity));
            lower = upper;
        }
        return d;
    }
    /// Four quadrants around (x0, y0) in the x-y plane: a processor corner along z.
    static Domains quadrants(double x0, double y0)
    {
        Domains d;
        for (int k = 0; k < 4; ++k) {
            const Vec3 lower((k & 1) ? x0 : -infinity, (k & 2) ? y0 : -infinity, -infinity);
            const Vec3 upper((k & 1) ? infinity : x0, (k & 2) ? infinity : y0, infinity);
            d.boxes.emplace_back(lower, upper);
        }
        return d;
    }
};

using Configure = std::function<void(DEMSystem&)>;

/// N DEMSystems, one per thread, decomposed by `domains`.
class DecomposedRun {
public:
    DecomposedRun(const Domains& domains, const DEMSettings& settings, const Configure& configure)
        : domains_(domains), hub_(static_cast<int>(domains.boxes.size()))
    {
        for (int r = 0; r < hub_.count(); ++r) {
            exchanges_.push_back(std::make_unique<ThreadExchange>(hub_, r));
            systems_.push_back(std::make_unique<DEMSystem>(settings));
            configure(*systems_.back());
            systems_.back()->setDecomposition(callbacks(r));
        }
    }

    DecompositionCallbacks callbacks(int rank)
    {
        DecompositionCallbacks c;
        c.exchange = exchanges_[static_cast<std::size_t>(rank)].get();
        c.departures = [this, rank](const ParticleStore& p, std::vector<Departure>& out) {
            for (std::size_t i = 0; i < p.ownedCount(); ++i) {
                const int to = domains_.rankOf(p.position[i]);
                if (to != rank) out.push_back({i, to});
            }
        };
        // The adapter's payload: here the id, checked on arrival
        c.departing = [](const ParticleStore& p, std::size_t i, int, std::vector<char>& payload) {
            const char* bytes = reinterpret_cast<const char*>(&p.id[i]);
            payload.insert(payload.end(), bytes, bytes + sizeof(ParticleId));
        };
        c.arrived = [this](const ParticleStore& p, std::size_t i, int, const char* payload, std::size_t size) {
            ParticleId id = 0;
            if (size == sizeof(id)) std::memcpy(&id, payload, size);
            if (size != sizeof(id) || id != p.id[i]) ++payloadMismatches;
            ++arrivals;
        };
        c.ghostRanks = [this, rank](const Vec3& x, double reach, std::vector<int>& ranks) {
            for (int q = 0; q < hub_.count(); ++q) {
                if (q != rank && domains_.distance(q, x) <= reach) ranks.push_back(q);
            }
        };
        c.injectionRank = [this](const Vec3& centre) { return domains_.rankOf(centre); };
        return c;
    }

    int count() const { return hub_.count(); }
    DEMSystem& system(int rank) { return *systems_[static_cast<std::size_t>(rank)]; }
    std::vector<const DEMSystem*> systems() const
    {
        std::vector<const DEMSystem*> all;
        for (const auto& s : systems_) all.push_back(s.get());
        return all;
    }

    /// The manual particles: each added by its owner, its id skipped by the others.
    void addParticles(const std::vector<ParticleInit>& inits)
    {
        for (const ParticleInit& init : inits) {
            const int owner = domains_.rankOf(init.position);
            for (int r = 0; r < count(); ++r) {
                if (r == owner) {
                    system(r).addParticle(init);
                } else {
                    system(r).skipParticleId();
                }
            }
        }
    }

    /// body(rank, system) on every process at once (a failure in one stops all).
    void parallel(const std::function<void(int, DEMSystem&)>& body)
    {
        std::vector<std::thread> threads;
        std::vector<std::string> errors(static_cast<std::size_t>(count()));
        for (int r = 0; r < count(); ++r) {
            threads.emplace_back([&, r] {
                try {
                    body(r, system(r));
                } catch (const std::exception& e) {
                    errors[static_cast<std::size_t>(r)] = e.what();
                    hub_.abort();
                }
            });
        }
        for (std::thread& t : threads) t.join();
        for (int r = 0; r < count(); ++r) {
            if (!errors[static_cast<std::size_t>(r)].empty()) {
                throw std::runtime_error("rank " + std::to_string(r) + ": " + errors[static_cast<std::size_t>(r)]);
            }
        }
    }
    void run(double dt, std::size_t steps)
    {
        parallel([&](int, DEMSystem& dem) { dem.run(dt, steps); });
    }

    /// Fresh systems that read the processes' states (collective).
    void readStates(const std::vector<std::string>& states)
    {
        parallel([&](int r, DEMSystem& dem) {
            std::istringstream in(states[static_cast<std::size_t>(r)]);
            dem.readState(in);
        });
    }
    std::vector<std::string> writeStates() const
    {
        std::vector<std::string> states;
        for (const auto& s : systems_) {
            std::ostringstream out;
            s->writeState(out);
            states.push_back(out.str());
        }
        return states;
    }

    std::atomic<int> arrivals{0};
    std::atomic<int> payloadMismatches{0};

private:
    Domains domains_;
    ThreadHub hub_;
    std::vector<std::unique_ptr<ThreadExchange>> exchanges_;
    std::vector<std::unique_ptr<DEMSystem>> systems_;
};

// ---- comparison with the serial run ----

struct Deviation {
    double position = 0.0, velocity = 0.0, angularVelocity = 0.0;  // worst over the particles
    double wallHistory = 0.0;   // worst wall-slot spring difference [m]
    double pairHistory = 0.0;   // worst pair spring difference [m]
    std::size_t missing = 0, duplicated = 0, extra = 0, slotMismatches = 0, pairMismatches = 0;
    std::size_t pairsCompared = 0, particlesCompared = 0;
};

std::pair<ParticleId, ParticleId> canonical(const PairHistory& h, Vec3& displacement)
{
    displacement = h.firstId < h.secondId ? h.tangentialDisplacement : Vec3(-h.tangentialDisplacement);
    return {std::min(h.firstId, h.secondId), std::max(h.firstId, h.secondId)};
}

Deviation compare(const DEMSystem& serial, const std::vector<const DEMSystem*>& parts)
{
    Deviation d;
    std::map<ParticleId, std::pair<const ParticleStore*, std::size_t>> owned;
    for (const DEMSystem* part : parts) {
        const ParticleStore& p = part->particles();
        for (std::size_t i = 0; i < p.ownedCount(); ++i) {
            if (!owned.emplace(p.id[i], std::make_pair(&p, i)).second) ++d.duplicated;
        }
    }
    const ParticleStore& s = serial.particles();
    for (std::size_t i = 0; i < s.ownedCount(); ++i) {
        const auto it = owned.find(s.id[i]);
        if (it == owned.end()) {
            ++d.missing;
            continue;
        }
        const ParticleStore& p = *it->second.first;
        const std::size_t j = it->second.second;
        ++d.particlesCompared;
        d.position = std::max(d.position, (s.position[i] - p.position[j]).cwiseAbs().maxCoeff());
        d.velocity = std::max(d.velocity, (s.velocity[i] - p.velocity[j]).cwiseAbs().maxCoeff());
        d.angularVelocity = std::max(d.angularVelocity, (s.angularVelocity[i] - p.angularVelocity[j]).cwiseAbs().maxCoeff());
        for (int k = 0; k < maxWallContactsPerParticle; ++k) {
            const WallContactSlot& a = s.wallSlots(i)[k];
            const WallContactSlot& b = p.wallSlots(j)[k];
            if (a.active != b.active) ++d.slotMismatches;
            d.wallHistory = std::max(d.wallHistory, (a.tangentialDisplacement - b.tangentialDisplacement).cwiseAbs().maxCoeff());
        }
    }
    d.extra = owned.size() - d.particlesCompared;
    // Pair histories: every process that owns a member holds the serial run's spring
    std::map<std::pair<ParticleId, ParticleId>, Vec3> serialPairs;
    for (const PairHistory& h : serial.neighbourList().contactHistories(serial.particles())) {
        Vec3 displacement;
        const auto key = canonical(h, displacement);
        serialPairs[key] = displacement;
    }
    std::set<std::pair<ParticleId, ParticleId>> decomposedPairs;
    for (const DEMSystem* part : parts) {
        std::map<std::pair<ParticleId, ParticleId>, int> holders;
        for (const PairHistory& h : part->neighbourList().contactHistories(part->particles())) {
            Vec3 displacement;
            const auto key = canonical(h, displacement);
            decomposedPairs.insert(key);
            const auto it = serialPairs.find(key);
            if (it == serialPairs.end()) {
                ++d.pairMismatches;
                continue;
            }
            ++d.pairsCompared;
            d.pairHistory = std::max(d.pairHistory, (it->second - displacement).cwiseAbs().maxCoeff());
        }
    }
    if (decomposedPairs.size() != serialPairs.size()) d.pairMismatches += 1;
    return d;
}

std::ostream& operator<<(std::ostream& out, const Deviation& d)
{
    return out << "worst deviation: position " << d.position << " m, velocity " << d.velocity
               << " m/s, angular velocity " << d.angularVelocity << " rad/s, wall spring " << d.wallHistory
               << " m, pair spring " << d.pairHistory << " m (" << d.particlesCompared << " particles, "
               << d.pairsCompared << " pair copies)";
}

void expectSameParticles(const Deviation& d)
{
    EXPECT_EQ(d.missing, 0u);
    EXPECT_EQ(d.duplicated, 0u);
    EXPECT_EQ(d.extra, 0u);
    EXPECT_EQ(d.slotMismatches, 0u);
    EXPECT_EQ(d.pairMismatches, 0u);
}

DEMSettings quietSettings(const Vec3& gravity)
{
    DEMSettings settings = settingsWithGravity(gravity);
    settings.reserveParticles = 512;
    return settings;
}

void baseMaterials(DEMSystem& dem)
{
    setMaterials(dem, baseCase::particleParticle(), baseCase::particleWall());
}

} // namespace

// Two particles pressed together across the boundary x = 0 (an external force towards the
// plane) and sliding past each other: each process computes the pair for its particle from
// the other's ghost. Both copies of the pair's spring and the trajectories equal the serial
// run's to 1e-12 m, 1e-10 m/s (one contact per particle: no summation order at all, so in
// fact bitwise).
TEST(Decomposition, PairStraddlingTheBoundarySlidesAsInSerial)
{
    const double radius = 1.4e-3;
    const std::vector<ParticleInit> pair = [&] {
        ParticleInit a;
        a.position = Vec3(-radius + 5e-6, 0, 0);
        a.velocity = Vec3(0.02, 0.3, 0.0);
        a.angularVelocity = Vec3(0, 0, 40.0);
        a.radius = radius;
        ParticleInit b = a;
        b.position = Vec3(radius - 5e-6, 0, 0);
        b.velocity = Vec3(-0.02, -0.3, 0.05);
        b.angularVelocity = Vec3(10.0, 0, -20.0);
        return std::vector<ParticleInit>{a, b};
    }();
    const Configure configure = [](DEMSystem& dem) {
        baseMaterials(dem);
        dem.setExternalForceFunctor([](const ParticleStore& p, std::size_t i, double) {
            return Vec3(p.position[i].x() < 0.0 ? 2e-3 : -2e-3, 0, 0);  // pressed together [N]
        });
    };
    const DEMSettings settings = quietSettings(Vec3::Zero());
    DEMSystem serial(settings);
    configure(serial);
    serial.addParticles(pair);
    DecomposedRun run(Domains::slabsX({0.0}), settings, configure);
    run.addParticles(pair);
    const double dt = 1e-6;
    serial.run(dt, 3000);
    run.run(dt, 3000);

    const Deviation d = compare(serial, run.systems());
    std::cout << "straddling pair, " << d << '\n';
    expectSameParticles(d);
    EXPECT_LT(d.position, 1e-12);
    EXPECT_LT(d.velocity, 1e-10);
    EXPECT_LT(d.angularVelocity, 1e-7);
    // The pair is in contact at the end, with a spring, held by both processes
    ASSERT_EQ(serial.neighbourList().contactHistories(serial.particles()).size(), 1u);
    EXPECT_GT(serial.neighbourList().contactHistories(serial.particles())[0].tangentialDisplacement.norm(), 1e-8);
    EXPECT_EQ(d.pairsCompared, 2u);
    EXPECT_LT(d.pairHistory, 1e-15);
    EXPECT_EQ(run.system(0).particles().ownedCount(), 1u);
    EXPECT_EQ(run.system(1).particles().ownedCount(), 1u);
    // Recorded once over the processes: the onset and the contact-steps equal serial's
    std::uint64_t onsets = 0, contacts = 0;
    for (const DEMSystem* part : run.systems()) {
        onsets += part->contactStatistics().regions[0].ppOnsets;
        contacts += part->contactStatistics().regions[0].ppContacts;
    }
    EXPECT_EQ(onsets, serial.contactStatistics().regions[0].ppOnsets);
    EXPECT_EQ(contacts, serial.contactStatistics().regions[0].ppContacts);
    EXPECT_GT(contacts, 2000u);  // in contact most of the run
}

// A manual particle added between steps (its owner calls addParticle, the other process
// skipParticleId): the next step recomputes the forces and rebuilds on both, as serial
// recomputes them; it then hits the pair. 1e-12 m, 1e-10 m/s as above (at most two
// contacts per particle).
TEST(Decomposition, ManualParticleAddedBetweenStepsAsInSerial)
{
    const double radius = 1.4e-3;
    std::vector<ParticleInit> pair(2);
    pair[0].position = Vec3(-radius + 5e-6, 0, 0);
    pair[0].velocity = Vec3(0.0, 0.3, 0.0);
    pair[1].position = Vec3(radius - 5e-6, 0, 0);
    pair[1].velocity = Vec3(0.0, -0.3, 0.0);
    ParticleInit late;
    late.position = Vec3(0.5e-3, 3.5e-3, 0.0);  // in rank 1's half, above the pair
    late.velocity = Vec3(0.0, -1.5, 0.0);
    const Configure configure = [](DEMSystem& dem) {
        baseMaterials(dem);
        dem.setExternalForceFunctor([](const ParticleStore& p, std::size_t i, double) {
            return Vec3(p.position[i].x() < 0.0 ? 2e-3 : -2e-3, 0, 0);
        });
    };
    const DEMSettings settings = quietSettings(Vec3::Zero());
    DEMSystem serial(settings);
    configure(serial);
    serial.addParticles(pair);
    DecomposedRun run(Domains::slabsX({0.0}), settings, configure);
    run.addParticles(pair);
    const double dt = 1e-6;
    serial.run(dt, 500);
    run.run(dt, 500);
    serial.addParticle(late);
    run.addParticles({late});
    serial.run(dt, 3000);
    run.run(dt, 3000);

    const Deviation d = compare(serial, run.systems());
    std::cout << "manual particle between steps, " << d << '\n';
    expectSameParticles(d);
    EXPECT_EQ(d.particlesCompared, 3u);
    EXPECT_LT(d.position, 1e-12);
    EXPECT_LT(d.velocity, 1e-10);
    EXPECT_GE(serial.contactStatistics().regions[0].ppOnsets, 2u);  // it hit the pair
}

// A particle rolling without slipping down a floor (gravity tilted by 20 degrees) across
// the boundary x = 0: static friction holds it, so its wall contact's spring carries the
// load ((2/7) m g sin 20 deg) and must travel with it to the new owner. Trajectory and
// spring as in serial to 1e-12 m, 1e-10 m/s (one wall contact: no summation order).
TEST(Decomposition, WallHistoryMovesWithAParticleRollingAcrossTheBoundary)
{
    const double radius = 1.4e-3, speed = 0.5, tilt = 20.0 * pi / 180.0;
    ParticleInit roller;
    roller.position = Vec3(-1.0e-3, radius - 2e-8, 0.0);
    roller.velocity = Vec3(speed, 0.0, 0.0);
    roller.angularVelocity = Vec3(0.0, 0.0, -speed / radius);  // rolling: no slip at the contact
    roller.radius = radius;
    const Configure configure = [](DEMSystem& dem) {
        baseMaterials(dem);
        addSurface(dem, planeSurface(Vec3(-0.02, 0, -0.01), Vec3(0.04, 0, 0), Vec3(0, 0, 0.02), 8, 4, Vec3::UnitY()));
    };
    const DEMSettings settings = quietSettings(9.81 * Vec3(std::sin(tilt), -std::cos(tilt), 0.0));
    DEMSystem serial(settings);
    configure(serial);
    serial.addParticle(roller);
    DecomposedRun run(Domains::slabsX({0.0}), settings, configure);
    run.addParticles({roller});
    const double dt = 1e-6;
    serial.run(dt, 4000);
    run.run(dt, 4000);

    const Deviation d = compare(serial, run.systems());
    std::cout << "wall roller, " << d << '\n';
    expectSameParticles(d);
    EXPECT_EQ(run.system(1).particles().ownedCount(), 1u);  // it crossed
    EXPECT_GE(run.arrivals.load(), 1);
    EXPECT_EQ(run.payloadMismatches.load(), 0);
    EXPECT_LT(d.position, 1e-12);
    EXPECT_LT(d.velocity, 1e-10);
    EXPECT_LT(d.angularVelocity, 1e-7);
    EXPECT_LT(d.wallHistory, 1e-15);
    // still in contact, the spring holding the static friction
    const ParticleStore& p = run.system(1).particles();
    EXPECT_TRUE(p.wallSlots(0)[0].active);
    EXPECT_GT(p.wallSlots(0)[0].tangentialDisplacement.norm(), 1e-9);
}

// A cluster of four particles held together (a pull towards a moving centre) and spinning
// against each other crosses the corner where four domains meet: the particles migrate one
// by one and are ghosts on up to three other processes. 1e-12 m, 1e-10 m/s (three contacts
// per particle: the sums' order differs, round-off only).
TEST(Decomposition, ClusterThroughAProcessorCornerAsInSerial)
{
    const double radius = 1.2e-3;
    const Vec3 start(-2.5e-3, -2.0e-3, 0.0);
    const Vec3 velocity(1.0, 0.8, 0.1);
    std::vector<ParticleInit> cluster;
    const double a = 2.0 * radius * 0.999;  // tetrahedron edge: slight overlaps
    const Vec3 corners[4] = {Vec3(0, 0, 0), Vec3(a, 0, 0), Vec3(0.5 * a, std::sqrt(0.75) * a, 0),
                             Vec3(0.5 * a, std::sqrt(3.0) / 6.0 * a, std::sqrt(2.0 / 3.0) * a)};
    Vec3 centroid = Vec3::Zero();
    for (const Vec3& c : corners) centroid += 0.25 * c;
    for (int k = 0; k < 4; ++k) {
        ParticleInit init;
        init.position = start + corners[k] - centroid;
        init.velocity = velocity;
        init.angularVelocity = Vec3(30.0 * (k - 1.5), -20.0 * (k % 2), 15.0 * k);
        init.radius = radius;
        cluster.push_back(init);
    }
    const Configure configure = [start, velocity](DEMSystem& dem) {
        baseMaterials(dem);
        dem.setExternalForceFunctor([start, velocity](const ParticleStore& p, std::size_t i, double time) {
            return Vec3(-2.0 * (p.position[i] - (start + velocity * time)));  // [N/m] x [m]
        });
    };
    const DEMSettings settings = quietSettings(Vec3::Zero());
    DEMSystem serial(settings);
    configure(serial);
    serial.addParticles(cluster);
    DecomposedRun run(Domains::quadrants(0.0, 0.0), settings, configure);
    run.addParticles(cluster);
    const double dt = 1e-6;
    serial.run(dt, 5000);
    run.run(dt, 5000);

    const Deviation d = compare(serial, run.systems());
    std::cout << "cluster through a corner, " << d << ", " << run.arrivals.load() << " migrations\n";
    expectSameParticles(d);
    EXPECT_EQ(run.system(3).particles().ownedCount(), 4u);  // all in the x > 0, y > 0 quadrant
    EXPECT_GE(run.arrivals.load(), 4);
    EXPECT_EQ(run.payloadMismatches.load(), 0);
    EXPECT_LT(d.position, 1e-12);
    EXPECT_LT(d.velocity, 1e-10);
    EXPECT_LT(d.angularVelocity, 1e-6);
    EXPECT_LT(d.pairHistory, 1e-15);
    EXPECT_GE(serial.neighbourList().contactHistories(serial.particles()).size(), 4u);  // still a cluster
}

namespace {

// ---- the granular gas: a walled box with a drain, an injector under the lid ----

constexpr double boxWidth = 0.02, boxHeight = 0.03, boxDepth = 0.02;
constexpr double holeLower = 0.006, holeUpper = 0.014, chuteDepth = 0.012;

/// The box [0, W] x [0, H] x [0, D] with a square hole in its floor over a chute down to
/// y = -chuteDepth; fluid inside.
SurfaceMesh drainBox()
{
    SurfaceMesh s;
    const double w = boxWidth, h = boxHeight, d = boxDepth, a = holeLower, b = holeUpper, c = chuteDepth;
    s.append(planeSurface(Vec3(0, h, 0), Vec3(w, 0, 0), Vec3(0, 0, d), 4, 4, -Vec3::UnitY()));
    s.append(planeSurface(Vec3(0, 0, 0), Vec3(0, h, 0), Vec3(0, 0, d), 4, 4, Vec3::UnitX()));
    s.append(planeSurface(Vec3(w, 0, 0), Vec3(0, h, 0), Vec3(0, 0, d), 4, 4, -Vec3::UnitX()));
    s.append(planeSurface(Vec3(0, 0, 0), Vec3(w, 0, 0), Vec3(0, h, 0), 4, 4, Vec3::UnitZ()));
    s.append(planeSurface(Vec3(0, 0, d), Vec3(w, 0, 0), Vec3(0, h, 0), 4, 4, -Vec3::UnitZ()));
    // the floor around the hole
    s.append(planeSurface(Vec3(0, 0, 0), Vec3(w, 0, 0), Vec3(0, 0, a), 3, 1, Vec3::UnitY()));
    s.append(planeSurface(Vec3(0, 0, b), Vec3(w, 0, 0), Vec3(0, 0, d - b), 3, 1, Vec3::UnitY()));
    s.append(planeSurface(Vec3(0, 0, a), Vec3(a, 0, 0), Vec3(0, 0, b - a), 1, 2, Vec3::UnitY()));
    s.append(planeSurface(Vec3(b, 0, a), Vec3(w - b, 0, 0), Vec3(0, 0, b - a), 1, 2, Vec3::UnitY()));
    // the chute
    s.append(planeSurface(Vec3(a, -c, a), Vec3(0, c, 0), Vec3(0, 0, b - a), 2, 2, Vec3::UnitX()));
    s.append(planeSurface(Vec3(b, -c, a), Vec3(0, c, 0), Vec3(0, 0, b - a), 2, 2, -Vec3::UnitX()));
    s.append(planeSurface(Vec3(a, -c, a), Vec3(b - a, 0, 0), Vec3(0, c, 0), 2, 2, Vec3::UnitZ()));
    s.append(planeSurface(Vec3(a, -c, b), Vec3(b - a, 0, 0), Vec3(0, c, 0), 2, 2, -Vec3::UnitZ()));
    return s;
}

/// Per face of drainBox(): a face of the box (not of the chute).
const std::vector<bool>& boxFaces()
{
    static const std::vector<bool> flags = [] {
        const SurfaceMesh mesh = drainBox();
        std::vector<bool> box;
        for (const std::vector<int>& face : mesh.faces) {
            double lowest = infinity;
            for (const int k : face) lowest = std::min(lowest, mesh.points[static_cast<std::size_t>(k)].y());
            box.push_back(lowest > -1e-9);
        }
        return box;
    }();
    return flags;
}

void configureGas(DEMSystem& dem)
{
    // nearly elastic, so that the gas stays hot and keeps crossing the boundaries
    setMaterials(dem, interaction(0.9, 0.3, 0.02), interaction(0.9, 0.3, 0.02));
    addSurface(dem, drainBox());
    InjectorSettings injector;
    injector.name = "lid";
    injector.massFlowRate = 0.3;
    injector.velocity = Vec3(0.3, -1.5, -0.2);
    injector.seed = 77;
    dem.addInjector(injector, InjectionRegion::disc(Vec3(0.5 * boxWidth, boxHeight - 1e-4, 0.5 * boxDepth),
                                                    -Vec3::UnitY(), 0.007),
                    SizeDistribution::baseCaseTruncatedNormal());
    dem.addOutlet(Outlet::plane("drain", Vec3(0, -0.5 * chuteDepth, 0), -Vec3::UnitY()));
    // Regions: the box's two halves, the chute's upper part. A particle past the drain
    // outlet is removed at the next rebuild, and the decomposed run rebuilds at other steps
    // (migrations, injections) than serial: its contacts there (points below y = -3 mm: a
    // centre past the outlet at -6 mm is more than a radius away) are not counted
    dem.setContactRegionClassifier(3, [](const ContactPointInfo& c) {
        if (c.point.y() < -3e-3) return -1;
        // (no region border on a wall plane: the floor's contact points lie at y = 0 to round-off)
        return c.point.y() < -1e-3 ? 2 : (c.point.x() < 0.5 * boxWidth ? 0 : 1);
    });
    dem.contactStatistics().logOnsets = true;
}

/// A dense random gas: non-overlapping, radii 1.0-1.5 mm, velocities up to 4 m/s about a
/// mean of 2 m/s downwards (towards the drain).
std::vector<ParticleInit> randomGas(std::size_t count)
{
    std::mt19937_64 random(4242);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<ParticleInit> gas;
    while (gas.size() < count) {
        ParticleInit p;
        p.radius = 1.0e-3 + 0.5e-3 * unit(random);
        const double margin = p.radius + 1e-5;
        p.position = Vec3(margin + (boxWidth - 2 * margin) * unit(random),
                          margin + (boxHeight - 4e-3 - 2 * margin) * unit(random),
                          margin + (boxDepth - 2 * margin) * unit(random));
        bool free = true;
        for (const ParticleInit& q : gas) {
            if ((q.position - p.position).norm() < q.radius + p.radius + 1e-5) free = false;
        }
        if (!free) continue;
        p.velocity = Vec3(8.0 * unit(random) - 4.0, 8.0 * unit(random) - 6.0, 8.0 * unit(random) - 4.0);
        p.angularVelocity = Vec3(200.0 * unit(random) - 100.0, 0.0, 200.0 * unit(random) - 100.0);
        gas.push_back(p);
    }
    return gas;
}

/// Per-process quantities summed, for the comparison with the serial run.
struct Totals {
    MassAccount account;
    std::vector<RegionContactTotals> regions;
    std::multiset<std::tuple<long long, bool, ParticleId, ParticleId>> onsets;  // (step, wall, ids)
    std::uint64_t wallImpacts = 0;
    double wallImpactEnergy = 0.0;
    std::uint64_t outletExited = 0;
};

Totals totalsOf(const std::vector<const DEMSystem*>& systems, double dt)
{
    Totals t;
    t.regions.resize(systems.front()->contactStatistics().regions.size());
    for (const DEMSystem* dem : systems) {
        const MassAccount a = dem->massAccount();
        t.account.injectedCount += a.injectedCount;
        t.account.injectedMass += a.injectedMass;
        t.account.exitedCount += a.exitedCount;
        t.account.exitedMass += a.exitedMass;
        t.account.lostCount += a.lostCount;
        t.account.lostMass += a.lostMass;
        t.account.inDomainCount += a.inDomainCount;
        t.account.inDomainMass += a.inDomainMass;
        t.account.arrivedCount += a.arrivedCount;
        t.account.departedCount += a.departedCount;
        t.account.arrivedMass += a.arrivedMass;
        t.account.departedMass += a.departedMass;
        const ContactStatistics& s = dem->contactStatistics();
        for (std::size_t r = 0; r < s.regions.size(); ++r) {
            RegionContactTotals& sum = t.regions[r];
            const RegionContactTotals& x = s.regions[r];
            sum.ppContacts += x.ppContacts;
            sum.pwContacts += x.pwContacts;
            sum.ppOnsets += x.ppOnsets;
            sum.pwOnsets += x.pwOnsets;
            sum.ppNormalForceSum += x.ppNormalForceSum;
            sum.pwNormalForceSum += x.pwNormalForceSum;
            sum.ppTangentialForceSum += x.ppTangentialForceSum;
            sum.pwTangentialForceSum += x.pwTangentialForceSum;
            sum.ppOnsetSpeedSum += x.ppOnsetSpeedSum;
            sum.pwOnsetSpeedSum += x.pwOnsetSpeedSum;
        }
        for (const ContactOnsetEvent& e : s.onsets) {
            const ParticleId first = e.isWall ? e.particle : std::min(e.particle, e.partner);
            const ParticleId second = e.isWall ? e.partner : std::max(e.particle, e.partner);
            t.onsets.emplace(std::llround(e.time / dt), e.isWall, first, second);
        }
        // the wear of the box's faces (the chute's: particles past the outlet, see above)
        const std::vector<bool>& boxFace = boxFaces();
        for (std::size_t f = 0; f < dem->wallWear().size(); ++f) {
            if (!boxFace[f]) continue;
            t.wallImpacts += dem->wallWear()[f].impacts;
            t.wallImpactEnergy += dem->wallWear()[f].impactEnergy;
        }
        t.outletExited += dem->outlets()[0].exitedCount;
        EXPECT_TRUE(dem->checkState().healthy) << dem->checkState().summary();
    }
    return t;
}

void expectRelativelyNear(double serial, double decomposed, double relative, const char* what)
{
    EXPECT_NEAR(decomposed, serial, relative * std::max(std::abs(serial), 1e-300)) << what;
}

/// Totals and trajectories of the decomposed run equal serial's (gas tolerances).
void expectGasAgrees(const DEMSystem& serial, const std::vector<const DEMSystem*>& parts, double dt,
                     const char* label)
{
    const Deviation d = compare(serial, parts);
    std::cout << label << ", " << d << '\n';
    expectSameParticles(d);
    EXPECT_LT(d.position, 1e-9);
    EXPECT_LT(d.velocity, 1e-7);
    const Totals serialTotals = totalsOf({&serial}, dt);
    const Totals t = totalsOf(parts, dt);
    EXPECT_EQ(t.account.injectedCount, serialTotals.account.injectedCount);
    EXPECT_EQ(t.account.exitedCount, serialTotals.account.exitedCount);
    EXPECT_EQ(t.account.lostCount, serialTotals.account.lostCount);
    EXPECT_EQ(t.account.inDomainCount, serialTotals.account.inDomainCount);
    EXPECT_EQ(t.outletExited, serialTotals.outletExited);
    EXPECT_EQ(t.account.arrivedCount, t.account.departedCount);
    // sums of the same masses in another order: 1e-14 relative
    expectRelativelyNear(serialTotals.account.injectedMass, t.account.injectedMass, 1e-14, "injected mass");
    expectRelativelyNear(serialTotals.account.exitedMass, t.account.exitedMass, 1e-14, "exited mass");
    expectRelativelyNear(serialTotals.account.inDomainMass, t.account.inDomainMass, 1e-14, "mass in the domain");
    expectRelativelyNear(t.account.arrivedMass, t.account.departedMass, 1e-14, "migrated mass");
    EXPECT_EQ(t.account.lostMass, 0.0);
    ASSERT_EQ(t.regions.size(), serialTotals.regions.size());
    for (std::size_t r = 0; r < t.regions.size(); ++r) {
        const RegionContactTotals& a = serialTotals.regions[r];
        const RegionContactTotals& b = t.regions[r];
        EXPECT_EQ(b.ppContacts, a.ppContacts) << "region " << r;
        EXPECT_EQ(b.pwContacts, a.pwContacts) << "region " << r;
        EXPECT_EQ(b.ppOnsets, a.ppOnsets) << "region " << r;
        EXPECT_EQ(b.pwOnsets, a.pwOnsets) << "region " << r;
        // sums over thousands of contact-steps of forces that agree to the trajectories'
        // deviation: 1e-6 relative
        expectRelativelyNear(a.ppNormalForceSum, b.ppNormalForceSum, 1e-6, "pp normal force sum");
        expectRelativelyNear(a.pwNormalForceSum, b.pwNormalForceSum, 1e-6, "pw normal force sum");
        expectRelativelyNear(a.ppTangentialForceSum, b.ppTangentialForceSum, 1e-6, "pp tangential force sum");
        expectRelativelyNear(a.ppOnsetSpeedSum, b.ppOnsetSpeedSum, 1e-6, "pp onset speed sum");
        expectRelativelyNear(a.pwOnsetSpeedSum, b.pwOnsetSpeedSum, 1e-6, "pw onset speed sum");
    }
    EXPECT_TRUE(t.onsets == serialTotals.onsets) << "the onset events (step, kind, ids) differ";
    EXPECT_EQ(t.wallImpacts, serialTotals.wallImpacts);
    expectRelativelyNear(serialTotals.wallImpactEnergy, t.wallImpactEnergy, 1e-6, "wall impact energy");
    // the injectors' state is replicated: every process's equals serial's
    for (const DEMSystem* part : parts) {
        EXPECT_EQ(part->injector(0).injectedCount(), serial.injector(0).injectedCount());
        EXPECT_EQ(part->injector(0).massAccumulator(), serial.injector(0).massAccumulator());
        EXPECT_EQ(part->injector(0).nextRadius(), serial.injector(0).nextRadius());
    }
}

/// Both runs remove their leavers in the same step: removal waits for a rebuild, and the
/// decomposed run rebuilds at other steps (at migrations and injections) than serial.
void removeLeaversEverywhere(DEMSystem& serial, DecomposedRun& run, double dt)
{
    serial.wallsChanged();
    serial.step(dt);
    run.parallel([&](int, DEMSystem& dem) {
        dem.wallsChanged();
        dem.step(dt);
    });
}

constexpr std::size_t gasParticles = 220;
constexpr std::size_t gasSteps = 8000;

} // namespace

class DecomposedGas : public ::testing::TestWithParam<int> {};

// The dense gas in the drained box with the injector under the lid, on 2 and 3 slabs whose
// boundaries cut the injector, the hole and the gas: thousands of boundary crossings. Every
// particle (by id) as in serial to 1e-9 m, 1e-7 m/s; the account, contact statistics
// (contacts and onsets per region exact, every onset event by step and ids), wall impacts
// and the injectors' states equal serial's.
TEST_P(DecomposedGas, MatchesSerial)
{
    const int processes = GetParam();
    std::vector<double> cuts;
    for (int k = 1; k < processes; ++k) cuts.push_back(boxWidth * k / processes);
    const std::vector<ParticleInit> gas = randomGas(gasParticles);
    const DEMSettings settings = quietSettings(Vec3(0, -9.81, 0));
    DEMSystem serial(settings);
    configureGas(serial);
    serial.addParticles(gas);
    DecomposedRun run(Domains::slabsX(cuts), settings, configureGas);
    run.addParticles(gas);
    const double dt = 1e-6;
    serial.run(dt, gasSteps);
    // each process's state check every 1000 steps (its energy window included)
    std::vector<std::string> problems(static_cast<std::size_t>(processes));
    run.parallel([&](int r, DEMSystem& dem) {
        for (std::size_t done = 0; done < gasSteps; done += 1000) {
            dem.run(dt, 1000);
            const StateDiagnosis diagnosis = dem.checkState();
            if (!diagnosis.healthy) problems[static_cast<std::size_t>(r)] += diagnosis.summary() + "\n";
        }
    });
    for (int r = 0; r < processes; ++r) EXPECT_EQ(problems[static_cast<std::size_t>(r)], "") << "rank " << r;
    removeLeaversEverywhere(serial, run, dt);

    std::cout << processes << " processes: " << run.arrivals.load() << " migrations, "
              << serial.injector(0).injectedCount() << " injected by the injector, "
              << serial.massAccount().exitedCount << " exited\n";
    EXPECT_GT(run.arrivals.load(), 25 * processes);  // measured: 79 (2 processes), 148 (3)
    EXPECT_EQ(run.payloadMismatches.load(), 0);
    EXPECT_GT(serial.injector(0).injectedCount(), 10u);
    EXPECT_GT(serial.massAccount().exitedCount, 3u);
    expectGasAgrees(serial, run.systems(), dt, processes == 2 ? "gas on 2 processes" : "gas on 3 processes");
}

INSTANTIATE_TEST_SUITE_P(Decomposition, DecomposedGas, ::testing::Values(2, 3));

namespace {
/// Bitwise: the same particles with the same state on each process.
void expectIdenticalProcesses(DecomposedRun& reference, DecomposedRun& restarted, const char* label)
{
    for (int r = 0; r < reference.count(); ++r) {
        const ParticleStore& a = reference.system(r).particles();
        const ParticleStore& b = restarted.system(r).particles();
        ASSERT_EQ(a.ownedCount(), b.ownedCount()) << label;
        for (std::size_t i = 0; i < a.ownedCount(); ++i) {
            const std::int64_t j = b.indexOf(a.id[i]);
            ASSERT_NE(j, noIndex) << label;
            ASSERT_LT(static_cast<std::size_t>(j), b.ownedCount()) << label;
            EXPECT_EQ(a.position[i], b.position[static_cast<std::size_t>(j)]) << label << ", id " << a.id[i];
            EXPECT_EQ(a.velocity[i], b.velocity[static_cast<std::size_t>(j)]) << label << ", id " << a.id[i];
            EXPECT_EQ(a.angularVelocity[i], b.angularVelocity[static_cast<std::size_t>(j)]) << label << ", id " << a.id[i];
        }
        const MassAccount x = reference.system(r).massAccount(), y = restarted.system(r).massAccount();
        EXPECT_EQ(x.injectedMass, y.injectedMass) << label;
        EXPECT_EQ(x.inletCount, y.inletCount) << label;
        EXPECT_EQ(x.arrivedCount, y.arrivedCount) << label;
        EXPECT_EQ(x.departedMass, y.departedMass) << label;
        EXPECT_EQ(reference.system(r).injector(0).massAccumulator(), restarted.system(r).injector(0).massAccumulator())
            << label;
    }
}
} // namespace

// A decomposed run restarted from its processes' states (same decomposition) continues
// exactly as the uninterrupted one: tolerance 0 (text at max_digits10 is exact, the ghosts
// are sent again as at the last rebuild, so the lists and the sums' order are the same).
// Written twice: after ordinary steps, and right after a removal by the coupling on rank 0
// (that process has dropped its ghosts and rebuilds at the next step).
TEST(Decomposition, RestartOfTheProcessesIsExact)
{
    const Domains domains = Domains::slabsX({0.5 * boxWidth});
    const DEMSettings settings = quietSettings(Vec3(0, -9.81, 0));
    DecomposedRun reference(domains, settings, configureGas);
    reference.addParticles(randomGas(gasParticles));
    const double dt = 1e-6;
    reference.run(dt, 1500);
    // (the state holds the ghosts each process sends: the reader sends them again)
    for (int r = 0; r < reference.count(); ++r) ASSERT_GT(reference.system(r).particles().ghostCount(), 0u);
    const std::vector<std::string> ordinary = reference.writeStates();
    reference.run(dt, 700);
    const ParticleId removedId = reference.system(0).particles().id[0];
    ASSERT_TRUE(reference.system(0).removeByCoupling(removedId, true, "back through the inlet"));
    EXPECT_EQ(reference.system(0).particles().ghostCount(), 0u);
    const std::vector<std::string> afterRemoval = reference.writeStates();
    reference.run(dt, 800);

    DecomposedRun fromOrdinary(domains, settings, configureGas);
    fromOrdinary.readStates(ordinary);
    for (int r = 0; r < fromOrdinary.count(); ++r) ASSERT_GT(fromOrdinary.system(r).particles().ghostCount(), 0u);
    fromOrdinary.run(dt, 700);
    ASSERT_TRUE(fromOrdinary.system(0).removeByCoupling(removedId, true, "back through the inlet"));
    fromOrdinary.run(dt, 800);
    EXPECT_GT(fromOrdinary.arrivals.load(), 5);  // migrations after the restart
    expectIdenticalProcesses(reference, fromOrdinary, "restarted after ordinary steps");

    DecomposedRun fromRemoval(domains, settings, configureGas);
    fromRemoval.readStates(afterRemoval);
    fromRemoval.run(dt, 800);
    expectIdenticalProcesses(reference, fromRemoval, "restarted after a removal");

    // a serial system refuses a process's state, a decomposed one a serial state
    DEMSystem serial(settings);
    configureGas(serial);
    std::istringstream processState(ordinary[0]);
    EXPECT_THROW(serial.readState(processState), std::runtime_error);
    std::ostringstream serialState;
    serial.writeState(serialState);
    DecomposedRun other(domains, settings, configureGas);
    std::istringstream serialIn(serialState.str());
    EXPECT_THROW(other.system(0).readState(serialIn), std::runtime_error);  // (before any collective call)
}

// Serial run -> its state split over 2 processes -> a decomposed restart continues as the
// serial run (the gas tolerances: the split processes rebuild at their first step and sum
// in another order); and a decomposed run -> its states merged -> a serial restart
// continues as the decomposed run.
TEST(Decomposition, SplitAndMergedStatesContinueTheRun)
{
    const Domains domains = Domains::slabsX({0.5 * boxWidth});
    const DEMSettings settings = quietSettings(Vec3(0, -9.81, 0));
    const double dt = 1e-6;
    const std::vector<double> densities{baseCase::particleMaterial().density};
    {
        DEMSystem serial(settings);
        configureGas(serial);
        serial.addParticles(randomGas(gasParticles));
        serial.run(dt, 2000);
        std::ostringstream state;
        serial.writeState(state);
        const std::vector<std::string> parts = splitSerialState(
            state.str(), 2, [&](ParticleId, const Vec3& x) { return domains.rankOf(x); }, densities);
        ASSERT_EQ(parts.size(), 2u);
        DecomposedRun run(domains, settings, configureGas);
        run.readStates(parts);
        serial.run(dt, 2000);
        run.run(dt, 2000);
        // (the recorder restarts empty on reading: compare what both record from here)
        serial.resetContactStatistics();
        run.parallel([](int, DEMSystem& dem) { dem.resetContactStatistics(); });
        removeLeaversEverywhere(serial, run, dt);
        const Deviation d = compare(serial, run.systems());
        std::cout << "serial -> split -> decomposed, " << d << '\n';
        expectSameParticles(d);
        EXPECT_LT(d.position, 1e-9);
        EXPECT_LT(d.velocity, 1e-7);
        const Totals t = totalsOf(run.systems(), dt);
        EXPECT_EQ(t.account.injectedCount, serial.massAccount().injectedCount);
        EXPECT_EQ(t.account.exitedCount, serial.massAccount().exitedCount);
        expectRelativelyNear(serial.massAccount().injectedMass, t.account.injectedMass, 1e-14, "injected mass");
        for (int r = 0; r < 2; ++r) {
            EXPECT_EQ(run.system(r).injector(0).injectedCount(), serial.injector(0).injectedCount());
        }
    }
    {
        DecomposedRun run(domains, settings, configureGas);
        run.addParticles(randomGas(gasParticles));
        run.run(dt, 2000);
        const std::string merged = mergeDecomposedStates(run.writeStates());
        DEMSystem serial(settings);
        configureGas(serial);
        std::istringstream in(merged);
        serial.readState(in);
        serial.run(dt, 2000);
        run.run(dt, 2000);
        removeLeaversEverywhere(serial, run, dt);
        const Deviation d = compare(serial, run.systems());
        std::cout << "decomposed -> merged -> serial, " << d << '\n';
        expectSameParticles(d);
        EXPECT_LT(d.position, 1e-9);
        EXPECT_LT(d.velocity, 1e-7);
        const Totals t = totalsOf(run.systems(), dt);
        EXPECT_EQ(t.account.injectedCount, serial.massAccount().injectedCount);
        EXPECT_EQ(t.account.exitedCount, serial.massAccount().exitedCount);
        EXPECT_EQ(t.account.inDomainCount, serial.massAccount().inDomainCount);
        EXPECT_TRUE(serial.checkState().healthy) << serial.checkState().summary();
    }
}

// Multi-rate stepping decomposed: a dilute gas in the drained box (most particles fly free
// over an outer step of 50 sub-steps), on 2 and 3 slabs, against the serial multi-rate run.
// Free flight and sub-stepping integrate gravity alike (no external force here: Verlet is
// exact for a constant acceleration), so the runs differ at round-off although the
// decomposed run frees fewer particles (none within reach of another domain): the same
// tolerances as the dense gas. The decomposed run must free particles on the outer slabs
// and never more particle-steps in total than serial. (The middle one of 3 slabs, 6.7 mm
// wide, frees none: every centre in it is within 3.4 mm of a boundary, and the clearance
// from another domain is r_i + r_max + the reaches, at least 2.5 mm + 0.3 mm here.)
TEST(Decomposition, MultiRateGasMatchesSerial)
{
    for (const int processes : {2, 3}) {
        std::vector<double> cuts;
        for (int k = 1; k < processes; ++k) cuts.push_back(boxWidth * k / processes);
        const std::vector<ParticleInit> gas = randomGas(40);
        DEMSettings settings = quietSettings(Vec3(0, -9.81, 0));
        settings.multiRate.enabled = true;
        DEMSystem serial(settings);
        configureGas(serial);
        serial.addParticles(gas);
        DecomposedRun run(Domains::slabsX(cuts), settings, configureGas);
        run.addParticles(gas);
        const double dt = 1e-6;
        const std::size_t subSteps = 50, outerSteps = 80;
        for (std::size_t k = 0; k < outerSteps; ++k) serial.advance(dt, subSteps);
        run.parallel([&](int, DEMSystem& dem) {
            for (std::size_t k = 0; k < outerSteps; ++k) dem.advance(dt, subSteps);
        });
        removeLeaversEverywhere(serial, run, dt);
        std::uint64_t freeSteps = 0;
        for (int r = 0; r < processes; ++r) {
            const std::uint64_t steps = run.system(r).profile().freeParticleSteps;
            std::cout << "rank " << r << ": " << steps << " free particle-steps of "
                      << run.system(r).profile().particleSteps << '\n';
            if (r == 0 || r == processes - 1) {
                EXPECT_GT(steps, 0u) << "rank " << r;
            }
            freeSteps += steps;
        }
        std::cout << processes << " processes: " << freeSteps << " free particle-steps, serial "
                  << serial.profile().freeParticleSteps << " of " << serial.profile().particleSteps << '\n';
        EXPECT_LE(freeSteps, serial.profile().freeParticleSteps);
        EXPECT_GT(serial.profile().freeParticleSteps, serial.profile().particleSteps / 4);
        EXPECT_GT(run.arrivals.load(), 0);
        expectGasAgrees(serial, run.systems(), dt,
                        processes == 2 ? "multi-rate gas on 2 processes" : "multi-rate gas on 3 processes");
    }
}

// What a decomposed run refuses: a missing callback.
TEST(Decomposition, RefusesAMissingCallback)
{
    ThreadHub hub(1);
    ThreadExchange exchange(hub, 0);
    DEMSettings settings = quietSettings(Vec3::Zero());
    DecompositionCallbacks callbacks;
    callbacks.exchange = &exchange;
    callbacks.departures = [](const ParticleStore&, std::vector<Departure>&) {};
    callbacks.departing = [](const ParticleStore&, std::size_t, int, std::vector<char>&) {};
    callbacks.arrived = [](const ParticleStore&, std::size_t, int, const char*, std::size_t) {};
    callbacks.ghostRanks = [](const Vec3&, double, std::vector<int>&) {};
    callbacks.injectionRank = [](const Vec3&) { return 0; };
    DEMSystem missing(settings);
    DecompositionCallbacks incomplete = callbacks;
    incomplete.ghostRanks = nullptr;
    EXPECT_THROW(missing.setDecomposition(incomplete), InvalidParameter);
    DEMSystem fine(settings);
    fine.setDecomposition(callbacks);
    EXPECT_TRUE(fine.decomposed());
}
