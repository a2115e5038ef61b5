#include "pneuBendDEM/Injector.hpp"

#include "pneuBendDEM/ContactFormulas.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <istream>
#include <limits>
#include <ostream>

namespace pneuBend {
namespace dem {

namespace {
void tangentBasis(const Vec3& normal, Vec3& a, Vec3& b)
{
    const Vec3 helper = std::abs(normal.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    a = normal.cross(helper).normalized();
    b = normal.cross(a);
}
} // namespace

InjectionRegion InjectionRegion::disc(const Vec3& centre, const Vec3& normal, double radius)
{
    requireFinite("injector.centre", centre);
    requirePositive("injector.radius", radius);
    if (!(normal.norm() > 0.0)) {
        throw InvalidParameter("injector.normal", "must be a non-zero vector");
    }
    InjectionRegion region;
    region.isDisc_ = true;
    region.centre_ = centre;
    region.normal_ = normal.normalized();
    tangentBasis(region.normal_, region.tangentA_, region.tangentB_);
    region.radius_ = radius;
    region.area_ = pi * radius * radius;
    region.outerRadius_ = radius;
    return region;
}

InjectionRegion InjectionRegion::fromFaces(const std::vector<Vec3>& points, const std::vector<std::vector<int>>& faces,
                                           bool normalsPointOutOfDomain)
{
    InjectionRegion region;
    region.isDisc_ = false;
    Vec3 areaVector = Vec3::Zero();
    Vec3 weightedCentre = Vec3::Zero();
    double total = 0.0;
    for (const auto& face : faces) {
        if (face.size() < 3) throw InvalidParameter("injector.faces", "a face has fewer than 3 vertices");
        for (int v : face) {
            if (v < 0 || static_cast<std::size_t>(v) >= points.size()) {
                throw InvalidParameter("injector.faces", "vertex index out of range");
            }
        }
        for (std::size_t k = 1; k + 1 < face.size(); ++k) {
            const Vec3& a = points[face[0]];
            const Vec3& b = points[face[k]];
            const Vec3& c = points[face[k + 1]];
            const Vec3 triangleArea = 0.5 * (b - a).cross(c - a);
            const double area = triangleArea.norm();
            if (area == 0.0) continue;
            areaVector += triangleArea;
            region.triangles_.insert(region.triangles_.end(), {a, b, c});
            total += area;
            region.cumulativeArea_.push_back(total);
            weightedCentre += area * (a + b + c) / 3.0;
        }
    }
    if (!(total > 0.0)) throw InvalidParameter("injector.faces", "the faces have zero total area");
    region.area_ = total;
    region.centre_ = weightedCentre / total;
    region.normal_ = (normalsPointOutOfDomain ? -1.0 : 1.0) * areaVector.normalized();
    tangentBasis(region.normal_, region.tangentA_, region.tangentB_);
    for (const Vec3& p : region.triangles_) {
        region.outerRadius_ = std::max(region.outerRadius_, (p - region.centre_).norm());
    }
    return region;
}

Vec3 InjectionRegion::samplePoint(RandomGenerator& random, double margin) const
{
    if (isDisc_) {
        const double usable = std::max(radius_ - margin, 0.0);
        const double r = usable * std::sqrt(random.uniform01());
        const double angle = 2.0 * pi * random.uniform01();
        return centre_ + r * (std::cos(angle) * tangentA_ + std::sin(angle) * tangentB_);
    }
    const double pick = random.uniform01() * area_;
    const std::size_t t = std::min<std::size_t>(
        static_cast<std::size_t>(std::upper_bound(cumulativeArea_.begin(), cumulativeArea_.end(), pick) -
                                 cumulativeArea_.begin()),
        cumulativeArea_.size() - 1);
    double u = random.uniform01();
    double v = random.uniform01();
    if (u + v > 1.0) {
        u = 1.0 - u;
        v = 1.0 - v;
    }
    const Vec3& a = triangles_[3 * t];
    return a + u * (triangles_[3 * t + 1] - a) + v * (triangles_[3 * t + 2] - a);
}

void InjectorSettings::validate() const
{
    requireNonNegative(name + ".massFlowRate", massFlowRate);
    requireFinite(name + ".velocity", velocity);
    requireFinite(name + ".angularVelocity", angularVelocity);
    requireInRange(name + ".maxAttemptsPerParticle", maxAttemptsPerParticle, 1, 1e9, true, true);
    if (!(endTime >= startTime)) throw InvalidParameter(name + ".endTime", endTime, ">= startTime");
    if (material < 0) throw InvalidParameter(name + ".material", material, "[0, number of materials)");
}

Injector::Injector(InjectorSettings settings, InjectionRegion region, SizeDistribution sizes, double particleDensity)
    : settings_(std::move(settings)),
      region_(std::move(region)),
      sizes_(std::move(sizes)),
      density_(particleDensity),
      random_(settings_.seed)
{
    settings_.validate();
    requirePositive(settings_.name + ".particleDensity", particleDensity);
    nextRadius_ = sizes_.sample(random_);
}

double Injector::activeTime(double time, double dt) const
{
    const double begin = std::max(time - dt, settings_.startTime);
    const double end = std::min(time, settings_.endTime);
    return std::max(end - begin, 0.0);
}

bool Injector::particleDue(double time, double dt) const
{
    return massAccumulator_ + settings_.massFlowRate * activeTime(time, dt) >=
           formulas::sphereMass(nextRadius_, density_);
}

std::size_t Injector::inject(double time, double dt, const FreeSpaceTest& isFree, std::vector<ParticleInit>& created)
{
    massAccumulator_ += settings_.massFlowRate * activeTime(time, dt);
    std::size_t count = 0;
    for (;;) {
        const double nextMass = formulas::sphereMass(nextRadius_, density_);
        if (massAccumulator_ < nextMass) break;
        bool placed = false;
        for (int attempt = 0; attempt < settings_.maxAttemptsPerParticle; ++attempt) {
            const Vec3 centre =
                region_.samplePoint(random_, nextRadius_) + (nextRadius_ * (1.0 + 1e-6)) * region_.normal();
            if (isFree(centre, nextRadius_)) {
                ParticleInit init;
                init.position = centre;
                init.velocity = settings_.velocity;
                init.angularVelocity = settings_.angularVelocity;
                init.radius = nextRadius_;
                init.material = settings_.material;
                created.push_back(init);
                placed = true;
                break;
            }
            ++failedAttempts_;
        }
        if (!placed) break;  // carry the mass over to the next step
        massAccumulator_ -= nextMass;
        injectedMass_ += nextMass;
        ++injectedCount_;
        ++count;
        nextRadius_ = sizes_.sample(random_);
    }
    return count;
}

void Injector::writeState(std::ostream& out) const
{
    out.precision(std::numeric_limits<double>::max_digits10);
    out << "injector " << settings_.name << '\n'
        << massAccumulator_ << ' ' << nextRadius_ << ' ' << injectedCount_ << ' ' << injectedMass_ << ' '
        << failedAttempts_ << '\n';
    random_.write(out);
    out << '\n';
}

void Injector::readState(std::istream& in)
{
    std::string keyword, name;
    in >> keyword >> name;
    if (keyword != "injector" || name != settings_.name) {
        throw std::runtime_error("Injector::readState: expected state of injector '" + settings_.name + "', got '" +
                                 keyword + " " + name + "'");
    }
    in >> massAccumulator_ >> nextRadius_ >> injectedCount_ >> injectedMass_ >> failedAttempts_;
    random_.read(in);
}

} // namespace dem
} // namespace pneuBend
