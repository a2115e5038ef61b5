/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

#include "cloudAnalysis.H"
#include "bytePacking.H"
#include "Pstream.H"
#include "PstreamReduceOps.H"
#include "dictionaryChecks.H"
#include "demCoreBridge.H"
#include "bendGeometry.H"
#include "pneuBendDEM/BendHalves.hpp"

#include "IOdictionary.H"
#include "OSspecific.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

void checkAnalysisKeywords(const dictionary& dict, const wordList& allowed)
{
    for (const entry& e : dict)
    {
        if (!allowed.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown keyword '" << e.keyword() << "' in "
                << dict.name() << nl << "    allowed keywords: " << allowed
                << exit(FatalIOError);
        }
    }
}


scalar scalarIn
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const scalar lo,
    const scalar hi,
    const bool loIncluded
)
{
    const scalar value =
        dict.found(key) ? dictionaryChecks::readNumber(dict, key) : deflt;
    if ( (loIncluded ? value < lo : value <= lo) || value > hi)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in " << dict.name() << " = " << value
            << " is outside the allowed range " << (loIncluded ? "[" : "(")
            << lo << ", " << hi << "]" << exit(FatalIOError);
    }
    return value;
}


label labelIn
(
    const dictionary& dict,
    const word& key,
    const label deflt,
    const label lo,
    const label hi
)
{
    const label value =
        dict.found(key) ? dictionaryChecks::readWholeNumber(dict, key) : deflt;
    if (value < lo || value > hi)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in " << dict.name() << " = " << value
            << " is outside the allowed range [" << lo << ", " << hi << "]"
            << exit(FatalIOError);
    }
    return value;
}


// Linear-interpolated quantile q of sorted values
double quantile(const std::vector<double>& sorted, const double q)
{
    if (sorted.empty())
    {
        return 0;
    }
    const double pos = q*double(sorted.size() - 1);
    const std::size_t i = std::size_t(pos);
    if (i + 1 >= sorted.size())
    {
        return sorted.back();
    }
    return sorted[i] + (pos - double(i))*(sorted[i + 1] - sorted[i]);
}


void meanStd(const std::vector<double>& v, double& mean, double& sd)
{
    mean = 0;
    sd = 0;
    if (v.empty())
    {
        return;
    }
    for (const double x : v)
    {
        mean += x;
    }
    mean /= double(v.size());
    for (const double x : v)
    {
        sd += (x - mean)*(x - mean);
    }
    sd = std::sqrt(sd/double(v.size()));
}


// Bin of s in [0, 1] (-1 outside, with a small tolerance)
label binOf(const double s, const label n)
{
    if (s < -1e-9 || s > 1 + 1e-9)
    {
        return -1;
    }
    return std::min(n - 1, std::max(label(0), label(std::floor(s*n))));
}

} // namespace


// * * * * * * * * * * * * * * * * Constructors * * * * * * * * * * * * * * //

Foam::cloudAnalysis::cloudAnalysis
(
    const fvMesh& mesh,
    const dictionary& dict,
    pneuBend::coupling::DEMCore& core
)
:
    mesh_(mesh),
    core_(core),
    D_(0), R_(0), r_(0), Lc_(0), xc_(0), yc_(0), LvByD_(0), yExit_(0),
    mitre_(false),
    name_("cloudAnalysis"),
    holdUpInterval_(1),
    windowStart_(0),
    windowEnd_(GREAT),
    nBins_(20),
    exitBins_(10),
    entranceBins_(10),
    speedBins_(30),
    speedMax_(15),
    contacts_(true),
    cellRegion_(mesh.nCells(), 0),
    steps_(0),
    windowSteps_(0),
    windowTime_(0),
    windowClosed_(false),
    exitMass_(0),
    exitMagN_(0),
    exitMagM_(0),
    contactSteps_(0)
{
    readGeometry();
    readSettings(dict);

    for (direction k = 0; k < 3; ++k)
    {
        exitUn_[k] = 0;
        exitUm_[k] = 0;
    }

    // Bend regions by cell zone
    const wordList zoneNames({"bendLower", "bendUpper"});
    forAll(zoneNames, zi)
    {
        const label zonei = mesh_.cellZones().findZoneID(zoneNames[zi]);
        if (zonei < 0)
        {
            FatalIOErrorInFunction(dict)
                << "The hold-up of " << dict.name() << " needs the cell zone '"
                << zoneNames[zi] << "'; the mesh has the cell zones "
                << mesh_.cellZones().names() << " (mesh by pneuBendMesh)"
                << exit(FatalIOError);
        }
        for (const label celli : mesh_.cellZones()[zonei])
        {
            cellRegion_[celli] = zi + 1;
        }
    }

    const std::size_t nPlanes = planes_.size();
    upCount_.assign(nPlanes, std::vector<double>(nBins_, 0.0));
    downCount_ = upCount_;
    upMass_ = upCount_;
    exitHist_.assign(exitBins_*exitBins_, 0.0);
    entCount_.assign(entranceBins_, 0.0);
    entU_.assign(3*entranceBins_, 0.0);
    entMag_.assign(entranceBins_, 0.0);
    contact_.assign(4, contactSums());
    speedHist_.assign(4, std::vector<double>(speedBins_, 0.0));

    if (contacts_)
    {
        const scalar xc = xc_, yc = yc_;
        core_.setContactRegions
        (
            2,
            [xc, yc](const double* p, bool)
            {
                return pneuBend::dem::bendHalf(p[0] - xc, yc - p[1]);
            },
            true
        );
        core_.resetContactStatistics();
    }

    dir_ =
        mesh_.time().globalPath()/"postProcessing"/name_
       /mesh_.time().timeName();
    if (Pstream::master())
    {
        mkDir(dir_);
        holdUpFile_.reset(new OFstream(dir_/"holdUp.dat"));
    }
    if (holdUpFile_.valid())
    {
        OFstream& os = *holdUpFile_;
        os.precision(10);
        os  << "# Particle hold-up in the bend (cell zones bendLower 0-45 deg,"
            << " bendUpper 45-90 deg, by the particle's cell), every "
            << holdUpInterval_ << " gas step(s)" << nl
            << "# time [s]  nLower  massLower [kg]  nUpper  massUpper [kg]"
            << "  nBend  massBend [kg]  nDomain  massDomain [kg]" << endl;
    }

    Info<< "cloudAnalysis " << name_ << ": output in " << dir_ << nl
        << "    D " << D_ << " m, R " << R_ << " m" << (mitre_ ? " (mitre)" : "")
        << "; exit plane y = " << yExit_ << " m, entrance plane x = "
        << (mitre_ ? -Lc_ : scalar(0))
        << "; window [" << windowStart_ << ", " << windowEnd_ << "] s; planes y/D "
        << planes_ << ", " << nBins_ << " x/D bins" << endl;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::cloudAnalysis::readGeometry()
{
    const bendGeometry geom(mesh_);
    D_ = geom.D;
    LvByD_ = geom.Lv/geom.D;
    r_ = geom.r;
    R_ = geom.R;
    mitre_ = geom.mitre;
    Lc_ = geom.Lc;
    xc_ = mitre_ ? -Lc_ : 0;
    yc_ = mitre_ ? Lc_ : R_;
    // The bend exit plane, wholly in the vertical pipe: y = R, where the
    // bend ends; mitre: y = Lc (bend angle 90 deg, the end of the zone
    // bendUpper), above the mitre cut x + y = 0, whose highest point is the
    // inner corner (-D/2, D/2) (Lc >= D/2, pneuBendMesh); the plane y = 0
    // of the mitre lies on the horizontal pipe's side of the cut for x < 0
    yExit_ = mitre_ ? Lc_ : R_;
    if (mitre_ && Lc_ < r_*(1 - 1e-9))
    {
        FatalErrorInFunction
            << "Entry 'cornerLengthByD' in " << geom.source << " = "
            << Lc_/D_ << ": the mitre's bend exit plane y = Lc must lie in"
            << " the vertical pipe, above the mitre cut: allowed >= 0.5"
            << exit(FatalError);
    }
}


void Foam::cloudAnalysis::readSettings(const dictionary& dict)
{
    checkAnalysisKeywords
    (
        dict,
        wordList
        ({
            "name", "holdUpInterval", "windowStart", "windowEnd", "planes",
            "nBins", "exitBins", "entranceBins", "contacts",
            "impactSpeedBins", "impactSpeedMax"
        })
    );
    name_ = dict.getOrDefault<word>("name", "cloudAnalysis");
    holdUpInterval_ = labelIn(dict, "holdUpInterval", 1, 1, labelMax);
    windowStart_ = scalarIn(dict, "windowStart", 0, 0, GREAT, true);
    windowEnd_ = scalarIn(dict, "windowEnd", GREAT, windowStart_, GREAT, false);
    planes_ = dict.getOrDefault<scalarList>("planes", scalarList({3, 5, 10, 15}));
    // (mitre: y/D >= 0.5, the plane wholly above the mitre cut x + y = 0)
    const scalar planeMin = mitre_ ? 0.5 : 0;
    forAll(planes_, i)
    {
        if
        (
            !(planes_[i] < LvByD_)
         || (mitre_ ? planes_[i] < planeMin : !(planes_[i] > 0))
        )
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'planes' in " << dict.name() << ": y/D = "
                << planes_[i] << " is outside the vertical pipe; allowed: "
                << (mitre_ ? "0.5 <= y/D" : "0 < y/D") << " < LvByD = "
                << LvByD_ << (mitre_ ? " (mitre: above the mitre cut)" : "")
                << exit(FatalIOError);
        }
    }
    nBins_ = labelIn(dict, "nBins", 20, 2, 1000);
    exitBins_ = labelIn(dict, "exitBins", 10, 2, 200);
    entranceBins_ = labelIn(dict, "entranceBins", 10, 2, 200);
    {
        const word c = dict.getOrDefault<word>("contacts", "on");
        if (c != "on" && c != "off")
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'contacts' in " << dict.name() << " = " << c
                << " is not one of the allowed values (on off)"
                << exit(FatalIOError);
        }
        contacts_ = c == "on";
    }
    speedBins_ = labelIn(dict, "impactSpeedBins", 30, 1, 10000);
    speedMax_ = scalarIn(dict, "impactSpeedMax", 15, 0, GREAT, false);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cloudAnalysis::update(const std::vector<label>& cellOfId)
{
    const Time& runTime = mesh_.time();
    const scalar t = runTime.value();
    const scalar dt = runTime.deltaTValue();
    const scalar eps = 1e-6*dt;
    const bool inWindow = t - dt >= windowStart_ - eps && t <= windowEnd_ + eps;
    ++steps_;

    const std::size_t n = core_.size();
    const std::uint64_t* ids = core_.ids();
    const double* X = core_.positions();
    const double* V = core_.velocities();
    const double* m = core_.masses();

    // 1. Hold-up
    if (steps_ % holdUpInterval_ == 0)
    {
        label count[3] = {0, 0, 0};
        double mass[3] = {0, 0, 0};
        for (std::size_t i = 0; i < n; ++i)
        {
            const label celli = ids[i] < cellOfId.size() ? cellOfId[ids[i]] : -1;
            const label region = celli >= 0 ? cellRegion_[celli] : 0;
            ++count[region];
            mass[region] += m[i];
        }
        if (Pstream::parRun())
        {
            for (label k = 0; k < 3; ++k)
            {
                reduce(count[k], sumOp<label>());
                reduce(mass[k], sumOp<scalar>());
            }
        }
        if (holdUpFile_.valid())
        {
            (*holdUpFile_)
                << t << ' ' << count[1] << ' ' << mass[1] << ' ' << count[2]
                << ' ' << mass[2] << ' ' << count[1] + count[2] << ' '
                << mass[1] + mass[2] << ' ' << count[0] + count[1] + count[2]
                << ' ' << mass[0] + mass[1] + mass[2] << endl;
        }
    }

    // 2, 3. Plane crossings
    if (inWindow)
    {
        ++windowSteps_;
        windowTime_ += dt;
        for (std::size_t i = 0; i < n; ++i)
        {
            const std::size_t id = ids[i];
            if (id >= prevValid_.size() || !prevValid_[id])
            {
                continue;
            }
            const double* x0 = &prevX_[3*id];
            const double* u0 = &prevU_[3*id];
            const double* x1 = X + 3*i;
            const double* u1 = V + 3*i;

            // Vertical pipe planes (and the exit plane, pi = -1)
            for (label pi = -1; pi < planes_.size(); ++pi)
            {
                const double yp = pi < 0 ? yExit_ : R_ + planes_[pi]*D_;
                const bool up = x0[1] < yp && x1[1] >= yp;
                const bool down = x0[1] >= yp && x1[1] < yp;
                if (!up && !down)
                {
                    continue;
                }
                const double f = (yp - x0[1])/(x1[1] - x0[1]);
                const double xc = x0[0] + f*(x1[0] - x0[0]);
                const double zc = x0[2] + f*(x1[2] - x0[2]);
                const double xByD = (xc - (R_ - r_))/D_;
                const double zByD = zc/D_;
                if (pi >= 0)
                {
                    const label b = binOf(xByD, nBins_);
                    if (b < 0)
                    {
                        continue;
                    }
                    if (up)
                    {
                        upCount_[pi][b] += 1;
                        upMass_[pi][b] += m[i];
                    }
                    else
                    {
                        downCount_[pi][b] += 1;
                    }
                }
                else if (up)
                {
                    const label bx = binOf(xByD, exitBins_);
                    const label bz = binOf(zByD + 0.5, exitBins_);
                    if (bx < 0 || bz < 0)
                    {
                        continue;
                    }
                    exitHist_[bx*exitBins_ + bz] += 1;
                    exitX_.push_back(xByD);
                    exitZ_.push_back(zByD);
                    exitMass_ += m[i];
                    double mag2 = 0;
                    for (direction k = 0; k < 3; ++k)
                    {
                        const double u = u0[k] + f*(u1[k] - u0[k]);
                        exitUn_[k] += u;
                        exitUm_[k] += m[i]*u;
                        mag2 += u*u;
                    }
                    exitMagN_ += std::sqrt(mag2);
                    exitMagM_ += m[i]*std::sqrt(mag2);
                }
            }

            // Entrance plane, crossed in +x
            const double xe = mitre_ ? -Lc_ : 0.0;
            if (x0[0] < xe && x1[0] >= xe)
            {
                const double f = (xe - x0[0])/(x1[0] - x0[0]);
                const double yc = x0[1] + f*(x1[1] - x0[1]);
                const label b = binOf((yc + r_)/D_, entranceBins_);
                if (b >= 0)
                {
                    entCount_[b] += 1;
                    double mag2 = 0;
                    for (direction k = 0; k < 3; ++k)
                    {
                        const double u = u0[k] + f*(u1[k] - u0[k]);
                        entU_[3*b + k] += u;
                        mag2 += u*u;
                    }
                    entMag_[b] += std::sqrt(mag2);
                }
            }
        }
    }

    // Current positions for the next step
    std::fill(prevValid_.begin(), prevValid_.end(), 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::size_t id = ids[i];
        if (id >= prevValid_.size())
        {
            const std::size_t size = std::max(2*id + 1, std::size_t(1024));
            prevValid_.resize(size, 0);
            prevX_.resize(3*size, 0.0);
            prevU_.resize(3*size, 0.0);
        }
        prevValid_[id] = 1;
        for (std::size_t k = 0; k < 3; ++k)
        {
            prevX_[3*id + k] = X[3*i + k];
            prevU_[3*id + k] = V[3*i + k];
        }
    }

    // 4. Contacts of the step's DEM sub-steps
    if (contacts_)
    {
        const std::vector<pneuBend::dem::ContactOnsetEvent> onsets =
            core_.takeContactOnsets();
        if (inWindow)
        {
            const pneuBend::dem::ContactStatistics& statistics =
                core_.contactStatistics();
            const std::vector<pneuBend::dem::RegionContactTotals>& totals =
                statistics.regions;
            contactSteps_ += double(statistics.steps);
            for (std::size_t region = 0; region < 2 && region < totals.size(); ++region)
            {
                const pneuBend::dem::RegionContactTotals& d = totals[region];
                contactSums& pp = contact_[2*region];
                contactSums& pw = contact_[2*region + 1];
                pp.onsets += double(d.ppOnsets);
                pp.contacts += double(d.ppContacts);
                pp.normalForce += d.ppNormalForceSum;
                pp.tangentialForce += d.ppTangentialForceSum;
                pp.onsetSpeedSum += d.ppOnsetSpeedSum;
                pp.onsetSpeedMax = std::max(pp.onsetSpeedMax, d.ppOnsetSpeedMax);
                pw.onsets += double(d.pwOnsets);
                pw.contacts += double(d.pwContacts);
                pw.normalForce += d.pwNormalForceSum;
                pw.tangentialForce += d.pwTangentialForceSum;
                pw.onsetSpeedSum += d.pwOnsetSpeedSum;
                pw.onsetSpeedMax = std::max(pw.onsetSpeedMax, d.pwOnsetSpeedMax);
            }
            for (const pneuBend::dem::ContactOnsetEvent& e : onsets)
            {
                if (e.region < 0 || e.region > 1)
                {
                    continue;
                }
                const label b = std::min
                (
                    speedBins_ - 1,
                    std::max(label(0), label(std::floor(e.approachSpeed/speedMax_*speedBins_)))
                );
                speedHist_[2*e.region + (e.isWall ? 1 : 0)][b] += 1;
            }
        }
        core_.resetContactStatistics();
    }

    // Window output
    const bool lastStep = t > runTime.endTime().value() - 0.5*dt;
    const bool closing = !windowClosed_ && t >= windowEnd_ - eps;
    if (closing)
    {
        windowClosed_ = true;
    }
    if (windowSteps_ > 0 && (runTime.writeTime() || lastStep || closing))
    {
        if (Pstream::parRun())
        {
            gatherWindow();
        }
        if (Pstream::master())
        {
            writeWindow();
        }
    }
}


void Foam::cloudAnalysis::writeWindow() const
{
    const double T = windowTime_;
    const double w0 = std::max(windowStart_, mesh_.time().startTime().value());
    OStringStream header;
    header
        << "# window [" << w0 << ", " << w0 + T << "] s (" << windowSteps_
        << " gas steps, " << T << " s)";
    const std::string windowLine = header.str();

    // Cross-sections
    {
        OFstream os(dir_/"crossSections.dat");
        os.precision(8);
        os  << "# Vertical pipe cross-sections: particle centres crossing the"
            << " plane y/D between consecutive gas steps, binned in x/D"
            << " (0 inner wall, 1 outer wall)" << nl
            << windowLine.c_str() << nl
            << "# area: exact area of the bin's circle strip [m^2];"
            << " perArea = count/area [1/m^2]; massFlux = massUp/area/window"
            << " [kg/m^2/s]" << nl
            << "# yByD bin xByDLow xByDHigh xByD countUp countDown massUp [kg]"
            << " area [m^2] countUpPerArea [1/m^2] massUpPerArea [kg/m^2]"
            << " massFluxUp [kg/m^2/s]" << nl;
        OFstream ds(dir_/"ropeDispersion.dat");
        ds.precision(8);
        ds  << "# Rope dispersion per plane: area-weighted standard deviation"
            << " of countUp/area over the x/D bins divided by its mean"
            << " (0: uniform flux; higher: roped)" << nl
            << windowLine.c_str() << nl
            << "# yByD countUp countDown massUp [kg] ropeDispersion"
            << " massDispersion" << nl;
        forAll(planes_, pi)
        {
            std::vector<double> area(nBins_);
            double up = 0, down = 0, mass = 0;
            for (label b = 0; b < nBins_; ++b)
            {
                const double lo = double(b)/nBins_, hi = double(b + 1)/nBins_;
                area[b] = stripArea(r_, (2*lo - 1)*r_, (2*hi - 1)*r_);
                os  << planes_[pi] << ' ' << b << ' ' << lo << ' ' << hi << ' '
                    << 0.5*(lo + hi) << ' ' << upCount_[pi][b] << ' '
                    << downCount_[pi][b] << ' ' << upMass_[pi][b] << ' '
                    << area[b] << ' ' << upCount_[pi][b]/area[b] << ' '
                    << upMass_[pi][b]/area[b] << ' '
                    << (T > 0 ? upMass_[pi][b]/area[b]/T : 0) << nl;
                up += upCount_[pi][b];
                down += downCount_[pi][b];
                mass += upMass_[pi][b];
            }
            ds  << planes_[pi] << ' ' << up << ' ' << down << ' ' << mass << ' '
                << dispersion(upCount_[pi], area) << ' '
                << dispersion(upMass_[pi], area) << nl;
        }
    }

    // Exit plane
    {
        OFstream os(dir_/"exitHistogram.dat");
        os  << "# Bend exit plane y = " << yExit_ << " m ("
            << (mitre_ ? "mitre: y = Lc" : "y = R")
            << "): upward crossings per cell of"
            << " x/D [0 1] (0 inner, 1 outer wall) x z/D [-0.5 0.5], "
            << exitBins_ << " x " << exitBins_ << nl
            << windowLine.c_str() << nl
            << "# i j xByD zByD count" << nl;
        for (label i = 0; i < exitBins_; ++i)
        {
            for (label j = 0; j < exitBins_; ++j)
            {
                os  << i << ' ' << j << ' ' << (i + 0.5)/exitBins_ << ' '
                    << (j + 0.5)/exitBins_ - 0.5 << ' '
                    << exitHist_[i*exitBins_ + j] << nl;
            }
        }

        std::vector<double> xs(exitX_), zs(exitZ_);
        std::sort(xs.begin(), xs.end());
        std::sort(zs.begin(), zs.end());
        double xm, xsd, zm, zsd;
        meanStd(xs, xm, xsd);
        meanStd(zs, zm, zsd);
        const double N = double(xs.size());
        const double nN = N > 0 ? 1/N : 0;
        const double nM = exitMass_ > 0 ? 1/exitMass_ : 0;
        OFstream ps(dir_/"exitPlane.dat");
        ps.precision(8);
        ps  << "# Bend exit plane y = " << yExit_ << " m ("
            << (mitre_ ? "mitre: y = Lc" : "y = R")
            << "), upward crossings: rope thickness in"
            << " x/D and spread in z/D (mean, standard deviation, 10th and"
            << " 90th percentile, width of the central 80 % = p90 - p10);"
            << nl << "# mean particle velocity at the crossing [m/s] by number"
            << " (UN: sum(u)/N) and by mass (UM: sum(m u)/sum(m))" << nl
            << windowLine.c_str() << nl
            << "# crossings mass [kg] xMean xStd x10 x90 x80width zMean zStd"
            << " z10 z90 z80width UNx UNy UNz magUN UMx UMy UMz magUM" << nl
            << N << ' ' << exitMass_ << ' ' << xm << ' ' << xsd << ' '
            << quantile(xs, 0.1) << ' ' << quantile(xs, 0.9) << ' '
            << quantile(xs, 0.9) - quantile(xs, 0.1) << ' ' << zm << ' '
            << zsd << ' ' << quantile(zs, 0.1) << ' ' << quantile(zs, 0.9)
            << ' ' << quantile(zs, 0.9) - quantile(zs, 0.1) << ' '
            << exitUn_[0]*nN << ' ' << exitUn_[1]*nN << ' ' << exitUn_[2]*nN
            << ' ' << exitMagN_*nN << ' ' << exitUm_[0]*nM << ' '
            << exitUm_[1]*nM << ' ' << exitUm_[2]*nM << ' ' << exitMagM_*nM
            << nl;
    }

    // Entrance plane
    {
        OFstream os(dir_/"entranceProfile.dat");
        os.precision(8);
        os  << "# Bend entrance plane " << (mitre_ ? "x = -Lc" : "x = 0")
            << ": crossings in +x binned along the vertical diameter,"
            << " yByD = (y + D/2)/D (0 bottom/outer, 1 top/inner wall);"
            << " velocity averaged by number [m/s]" << nl
            << windowLine.c_str() << nl
            << "# bin yByDLow yByDHigh yByD count Ux Uy Uz magU" << nl;
        for (label b = 0; b < entranceBins_; ++b)
        {
            const double c = entCount_[b];
            const double f = c > 0 ? 1/c : 0;
            os  << b << ' ' << double(b)/entranceBins_ << ' '
                << double(b + 1)/entranceBins_ << ' '
                << (b + 0.5)/entranceBins_ << ' ' << c << ' '
                << entU_[3*b]*f << ' ' << entU_[3*b + 1]*f << ' '
                << entU_[3*b + 2]*f << ' ' << entMag_[b]*f << nl;
        }
    }

    // Contacts
    if (contacts_)
    {
        const double steps = contactSteps_ > 0 ? contactSteps_ : 1;
        OFstream os(dir_/"contacts.dat");
        os.precision(8);
        os  << "# Bend contacts by the contact point's bend angle: lower"
            << " 0-45 deg, upper 45-90 deg; pp particle-particle,"
            << " pw particle-wall" << nl
            << windowLine.c_str() << ", " << contactSteps_ << " DEM steps" << nl
            << "# meanContacts: contacts at a time (time average);"
            << " meanNormalForce, meanTangentialForce: time average of the"
            << " sum of |Fn|, |Ft| over the region's contacts [N];"
            << " *PerContact: mean over contacts [N]; onset speed: approach"
            << " speed -v_n at onset [m/s]" << nl
            << "# region type onsets onsetRate [1/s] meanContacts"
            << " meanNormalForce [N] meanTangentialForce [N]"
            << " normalForcePerContact [N] tangentialForcePerContact [N]"
            << " meanOnsetSpeed [m/s] maxOnsetSpeed [m/s]" << nl;
        const char* regions[2] = {"lower", "upper"};
        const char* types[2] = {"pp", "pw"};
        for (label k = 0; k < 4; ++k)
        {
            const contactSums& s = contact_[k];
            const double perContact = s.contacts > 0 ? 1/s.contacts : 0;
            os  << regions[k/2] << ' ' << types[k % 2] << ' ' << s.onsets
                << ' ' << (T > 0 ? s.onsets/T : 0) << ' ' << s.contacts/steps
                << ' ' << s.normalForce/steps << ' '
                << s.tangentialForce/steps << ' ' << s.normalForce*perContact
                << ' ' << s.tangentialForce*perContact << ' '
                << (s.onsets > 0 ? s.onsetSpeedSum/s.onsets : 0) << ' '
                << s.onsetSpeedMax << nl;
        }

        OFstream hs(dir_/"impactSpeeds.dat");
        hs  << "# Histogram of the approach speed -v_n at contact onset, by"
            << " region (lower 0-45, upper 45-90 deg) and type (pp, pw); the"
            << " last bin also holds the onsets above its upper edge" << nl
            << windowLine.c_str() << nl
            << "# speedLow [m/s] speedHigh [m/s] lowerPP lowerPW upperPP"
            << " upperPW" << nl;
        for (label b = 0; b < speedBins_; ++b)
        {
            hs  << speedMax_*b/speedBins_ << ' '
                << speedMax_*(b + 1)/speedBins_;
            for (label k = 0; k < 4; ++k)
            {
                hs  << ' ' << speedHist_[k][b];
            }
            hs  << nl;
        }
    }
}


// ************************************************************************* //
