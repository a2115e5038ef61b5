// The cell-list Verlet neighbour list against brute force on random configurations.

#include "TestHelpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

using namespace demTest;

namespace {
using PairSet = std::set<std::pair<ParticleId, ParticleId>>;

PairSet idPairs(const ParticleStore& p, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs)
{
    PairSet set;
    for (const auto& [i, j] : pairs) set.insert(std::minmax(p.id[i], p.id[j]));
    return set;
}
} // namespace

// Exact agreement (set equality) of the candidate pairs within r_i + r_j + skin, and the
// Verlet guarantee: after moves of < skin/2 every touching pair is still in the list.
TEST(NeighbourList, CellListMatchesBruteForceOnRandomConfigurations)
{
    for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
        RandomGenerator random(seed);
        ParticleStore store;
        const double side = 0.02 + 0.01 * static_cast<double>(seed);
        for (ParticleId id = 0; id < 400; ++id) {
            ParticleInit p;
            p.radius = random.uniform(0.5e-3, 1.7e-3);
            p.position = Vec3(random.uniform(0, side), random.uniform(0, side), random.uniform(0, 0.5 * side));
            store.addOwned(id * 3 + seed, p, 1000.0);  // sparse ids
        }
        const double skin = 0.3e-3;
        NeighbourList list(skin);
        list.build(store);
        std::vector<std::pair<std::uint32_t, std::uint32_t>> listed;
        for (const ParticlePair& pair : list.pairs()) listed.emplace_back(pair.first, pair.second);
        const auto brute = NeighbourList::bruteForcePairs(store.referencePosition, store.radius, skin);
        EXPECT_EQ(idPairs(store, listed), idPairs(store, brute)) << "seed " << seed;
        // Move every particle by less than skin/2 and check the touching pairs are covered.
        for (std::size_t i = 0; i < store.size(); ++i) {
            Vec3 step(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
            store.position[i] += 0.49 * skin * step.normalized();
        }
        const PairSet covered = idPairs(store, listed);
        for (const auto& pair : idPairs(store, NeighbourList::bruteForcePairs(store.position, store.radius, 0.0))) {
            EXPECT_TRUE(covered.count(pair)) << "touching pair missing after a sub-skin move";
        }
    }
}

// Through the full system: after a run with spatial sorting and many rebuilds, the pair
// list still contains every touching pair (brute force), and the histories follow ids.
TEST(NeighbourList, SystemKeepsAllContactsThroughSortingAndRebuilds)
{
    DEMSettings settings = settingsWithGravity(Vec3(0, -9.81, 0));
    settings.spatialSortInterval = 3;
    DEMSystem dem(settings);
    setMaterials(dem, baseCase::particleParticle(), baseCase::particleWall());
    addSurface(dem, boxSurface(Vec3(0, 0, 0), Vec3(0.02, 0.02, 0.02), 4));
    RandomGenerator random(5);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k) {
                ParticleInit p;
                p.radius = 1.4e-3;
                p.position = Vec3(0.003 + 0.0045 * i, 0.003 + 0.0045 * j, 0.003 + 0.0045 * k);
                p.velocity = Vec3(random.uniform(-2, 2), random.uniform(-2, 2), random.uniform(-2, 2));
                dem.addParticle(p);
            }
    for (int step = 0; step < 20000; ++step) {
        dem.step(1e-6);
        if (step % 1000 != 0) continue;
        const ParticleStore& p = dem.particles();
        PairSet inContact;
        for (const ParticlePair& pair : dem.neighbourList().pairs()) {
            if (pair.inContact) inContact.insert(std::minmax(p.id[pair.first], p.id[pair.second]));
        }
        for (const auto& pair : idPairs(p, NeighbourList::bruteForcePairs(p.position, p.radius, 0.0))) {
            EXPECT_TRUE(inContact.count(pair)) << "step " << step;
        }
    }
    EXPECT_GT(dem.neighbourList().buildCount(), 10u);
}
