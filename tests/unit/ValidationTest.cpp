// Bad input raises InvalidParameter naming the parameter and the range; unstable states
// are diagnosed; models are selected by name.

#include "TestHelpers.hpp"

#include <gtest/gtest.h>

#include <limits>

using namespace demTest;

namespace {
std::string messageOf(const std::function<void()>& action)
{
    try {
        action();
    } catch (const InvalidParameter& error) {
        return error.what();
    }
    return "";
}
} // namespace

TEST(Validation, BadMaterialAndInteractionValuesThrowWithNameAndRange)
{
    MaterialPairTable table;
    ParticleMaterial material = baseCase::particleMaterial();
    material.elastic.poissonRatio = 0.5;
    EXPECT_NE(messageOf([&] { table.addParticleMaterial(material); }).find("poissonRatio"), std::string::npos);
    EXPECT_NE(messageOf([&] { table.addParticleMaterial(material); }).find("(-1, 0.5)"), std::string::npos);
    material = baseCase::particleMaterial();
    material.density = -1.0;
    EXPECT_THROW(table.addParticleMaterial(material), InvalidParameter);
    material = baseCase::particleMaterial();
    material.elastic.shearModulus = 0.0;
    EXPECT_THROW(table.addParticleMaterial(material), std::invalid_argument);
    const int m = table.addParticleMaterial(baseCase::particleMaterial());
    for (double e : {0.0, -0.1, 1.5, std::numeric_limits<double>::quiet_NaN()}) {
        const std::string message = messageOf([&] { table.setParticleParticle(m, m, interaction(e, 0.3, 0.0)); });
        EXPECT_NE(message.find("restitution"), std::string::npos) << e;
        EXPECT_NE(message.find("(0, 1]"), std::string::npos) << message;
    }
    EXPECT_THROW(table.setParticleParticle(m, m, interaction(0.5, -0.1, 0.0)), InvalidParameter);
    EXPECT_THROW(table.setParticleParticle(m, 3, interaction(0.5, 0.1, 0.0)), InvalidParameter);
    EXPECT_THROW(table.finalise(), InvalidParameter);  // pair not set
    table.setParticleParticle(m, m, baseCase::particleParticle());
    EXPECT_NO_THROW(table.finalise());
}

TEST(Validation, BadParticlesAndSettingsThrow)
{
    DEMSystem dem(settingsWithGravity(Vec3::Zero()));
    setMaterials(dem, baseCase::particleParticle(), baseCase::particleWall());
    ParticleInit p;
    p.radius = -1e-3;
    EXPECT_NE(messageOf([&] { dem.addParticle(p); }).find("radius"), std::string::npos);
    p.radius = 1e-3;
    p.material = 5;
    EXPECT_THROW(dem.addParticle(p), InvalidParameter);
    p.material = 0;
    p.velocity = Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
    EXPECT_THROW(dem.addParticle(p), InvalidParameter);
    DEMSettings bad;
    bad.skin = 0.0;
    EXPECT_THROW(DEMSystem{bad}, InvalidParameter);
    bad = DEMSettings{};
    bad.contactModel.wallFeatureMergeAngleDeg = 120.0;
    EXPECT_THROW(DEMSystem{bad}, InvalidParameter);
    EXPECT_THROW(dem.step(-1e-6), InvalidParameter);
    EXPECT_THROW(InjectionRegion::disc(Vec3::Zero(), Vec3::Zero(), 0.01), InvalidParameter);
    WallMesh walls;
    EXPECT_THROW(walls.addSurface({Vec3::Zero(), Vec3::UnitX()}, {{0, 1, 2}}, {0}, true), InvalidParameter);
}

TEST(Validation, ModelsAreSelectedByName)
{
    EXPECT_EQ(rollingModelByName("constantDirectionalTorque"), RollingModel::constantDirectionalTorque);
    EXPECT_EQ(rollingModelByName("none"), RollingModel::none);
    EXPECT_EQ(normalTangentialModelByName("hertzMindlin"), NormalTangentialModel::hertzMindlin);
    const std::string message = messageOf([] { rollingModelByName("elasticPlastic"); });
    EXPECT_NE(message.find("constantDirectionalTorque"), std::string::npos) << message;
    EXPECT_EQ(nameOf(RollingModel::none), "none");
}

// An unstable state is diagnosed, never silently carried: NaN velocity, runaway speed.
TEST(Validation, CheckStateDiagnosesNaNAndRunawaySpeed)
{
    DEMSystem dem(settingsWithGravity(Vec3::Zero()));
    setMaterials(dem, baseCase::particleParticle(), baseCase::particleWall());
    ParticleInit p;
    p.radius = 1.4e-3;
    dem.addParticle(p);
    p.position = Vec3(0.01, 0, 0);
    p.velocity = Vec3(500, 0, 0);
    dem.addParticle(p);
    dem.step(1e-6);
    StateDiagnosis diagnosis = dem.checkState();
    EXPECT_FALSE(diagnosis.healthy);
    EXPECT_NE(diagnosis.summary().find("speed"), std::string::npos);
    dem.particles().velocity[0].x() = std::numeric_limits<double>::quiet_NaN();
    diagnosis = dem.checkState();
    EXPECT_NE(diagnosis.summary().find("NaN"), std::string::npos);
}

// Excessive overlap (time step far too large for the stiffness) is diagnosed.
TEST(Validation, CheckStateDiagnosesExcessiveOverlap)
{
    DEMSystem dem(settingsWithGravity(Vec3::Zero()));
    setMaterials(dem, baseCase::particleParticle(), baseCase::particleWall());
    ParticleInit a, b;
    a.radius = b.radius = 1.4e-3;
    a.position = Vec3(-1.5e-3, 0, 0);
    b.position = Vec3(1.5e-3, 0, 0);
    a.velocity = Vec3(40, 0, 0);
    b.velocity = Vec3(-40, 0, 0);
    dem.addParticle(a);
    dem.addParticle(b);
    bool diagnosed = false;
    for (int k = 0; k < 50 && !diagnosed; ++k) {
        dem.step(5e-6);
        diagnosed = dem.checkState().summary().find("overlap") != std::string::npos;
    }
    EXPECT_TRUE(diagnosed);
}

// Contact statistics per region: two particles resting side by side on a floor in
// region 0 and 1 of a classifier by x; onsets with their approach speed.
TEST(ContactStatistics, CountsPerRegionAndOnsets)
{
    DEMSystem dem(settingsWithGravity(Vec3(0, -9.81, 0)));
    setMaterials(dem, baseCase::particleParticle(), baseCase::particleWall());
    addSurface(dem, boxSurface(Vec3(-0.01, 0, -0.01), Vec3(0.01, 0.02, 0.01), 2));
    dem.setContactRegionClassifier(2, [](const ContactPointInfo& c) { return c.point.x() < 0.0 ? 0 : 1; });
    dem.contactStatistics().logOnsets = true;
    ParticleInit p;
    p.radius = 1.4e-3;
    p.position = Vec3(-0.004, 0.002, 0);
    p.velocity = Vec3(0, -0.5, 0);
    dem.addParticle(p);
    p.position = Vec3(0.004, 0.002, 0);
    dem.addParticle(p);
    dem.run(1e-6, 2000);
    // First onset: approach speed 0.5 m/s + g t (the drop of 0.6 mm takes ~1.2 ms).
    ASSERT_FALSE(dem.contactStatistics().onsets.empty());
    EXPECT_NEAR(dem.contactStatistics().onsets.front().approachSpeed, 0.51, 0.01);
    EXPECT_EQ(dem.contactStatistics().regions[0].pwOnsets, 1u);
    EXPECT_EQ(dem.contactStatistics().regions[1].pwOnsets, 1u);
    dem.run(1e-6, 200000);  // the bounces die out within ~0.1 s
    dem.resetContactStatistics();
    dem.run(1e-6, 10000);
    const auto& regions = dem.contactStatistics().regions;
    ASSERT_EQ(regions.size(), 2u);
    EXPECT_EQ(regions[0].pwContacts, 10000u);
    EXPECT_EQ(regions[1].pwContacts, 10000u);
    EXPECT_EQ(regions[0].ppContacts, 0u);
    EXPECT_EQ(dem.contactStatistics().steps, 10000u);
    // At rest the mean normal force per contact-step is m g (tolerance 1e-3).
    EXPECT_NEAR(regions[0].pwNormalForceSum / regions[0].pwContacts / (baseMass(1.4e-3) * 9.81), 1.0, 1e-3);
}
