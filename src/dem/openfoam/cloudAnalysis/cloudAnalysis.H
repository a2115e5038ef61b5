/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::cloudAnalysis

Description
    Run analysis of the DEM cloud, evaluated once after every gas step's
    demCloud::evolve() (one call, demCloud::evolve's last statement).
    Configured by the optional sub-dictionary 'analysis' of
    constant/cloudProperties; the geometry (D, RbyD, LvByD, cornerLengthByD)
    comes from system/bendGeometryDict, with the conventions of
    applications/utilities/pneuBendMesh/bendGeometry.py:
        bend angle theta = atan2(x - xc, yc - y) [deg], (xc, yc) = (0, R)
            (mitre R = 0: (-Lc, Lc));
        vertical pipe: y/D = (y - R)/D, x/D = (x - (R - D/2))/D (0 inner
            wall, 1 outer wall), z/D = z/D;
        bend exit plane y = R, the end of the bend (mitre: y = Lc, bend
            angle 90 deg, the end of the zone bendUpper: wholly in the
            vertical pipe, above the mitre cut x + y = 0, whose highest
            point is the inner corner (-D/2, D/2); the mitre's y/D planes
            must be >= 0.5 for the same reason);
        bend entrance plane x = 0 (mitre: x = -Lc, bend angle 0);
        horizontal pipe: (y + D/2)/D, 0 bottom (outer) wall, 1 top (inner).

    Output, text with '#' headers, in postProcessing/<name>/<startTime>/:

    In a decomposed run every processor analyses its own particles (a
    particle moving to another processor takes its previous gas step's
    position along) and the master writes the sums over the processors
    into the case's postProcessing/.
      holdUp.dat          every holdUpInterval gas steps: time, particle
                          count and mass in the cell zones bendLower,
                          bendUpper, both, and in the whole domain (by the
                          particle's cell).

    Over the window [windowStart, windowEnd] (gas steps whose interval
    [t - dt, t] lies in it); files rewritten at every write time, when the
    window closes and at the end of the run:

      crossSections.dat   planes y/D (list 'planes') of the vertical pipe:
                          particles whose centre crossed the plane between
                          two consecutive gas steps (previous and current
                          position by particle id), binned in x/D (nBins):
                          upward count, downward count, upward mass, the
                          bin area (exact area of the circle strip), upward
                          count and mass per unit area [1/m^2, kg/m^2] and
                          the upward mass flux [kg/m^2/s].
      ropeDispersion.dat  per plane: upward crossings, mass, and the rope
                          dispersion = area-weighted standard deviation of
                          the count per unit area over the bins divided by
                          its mean (0 for a uniform flux, sqrt(1/a - 1) if
                          everything crosses one bin of area fraction a).
      exitHistogram.dat   bend exit plane y = R (mitre y = Lc): upward
                          crossings in
                          exitBins x exitBins cells of (x/D in [0 1],
                          z/D in [-0.5 0.5]).
      exitPlane.dat       the exit crossings: count, mass, mean, standard
                          deviation, 10th and 90th percentile and the
                          width of the central 80 % (p90 - p10) of x/D
                          (rope thickness) and of z/D (spread); mean
                          velocity at the crossing averaged by number and
                          by mass.
      entranceProfile.dat bend entrance plane x = 0 (mitre: x = -Lc),
                          crossings in +x binned in (y + D/2)/D
                          (entranceBins strips): count and the
                          number-averaged velocity (Ux Uy Uz |U|).
      contacts.dat        regions lower (contact point at bend angle
                          0-45 deg) and upper (45-90 deg), particle-particle
                          (pp) and particle-wall (pw): onsets, onset rate,
                          mean simultaneous contacts, time-averaged sums of
                          |Fn| and |Ft| over the region's contacts, their
                          means per contact, mean and maximum approach
                          speed at onset.
      impactSpeeds.dat    histogram of the approach speed -v_n at onset
                          (impactSpeedBins bins in [0 impactSpeedMax]; the
                          last bin holds the faster ones too) per region
                          and type.

    Crossing position and velocity: linear interpolation between the two
    gas steps' values at the plane.  A particle injected or removed within
    the step is not counted for that step.

Usage
    constant/cloudProperties:
    \verbatim
    analysis
    {
        name            cloudAnalysis;  // optional, postProcessing/<name>
        holdUpInterval  1;              // optional, gas steps (>= 1)
        windowStart     0.05;           // optional [s], default 0
        windowEnd       0.1;            // optional [s], default: no end
        planes          (3 5 10 15);    // optional, y/D in (0, LvByD)
                                        // (mitre: [0.5, LvByD))
        nBins           20;             // optional, x/D bins, 2..1000
        exitBins        10;             // optional, 2..200
        entranceBins    10;             // optional, 2..200
        contacts        on;             // optional, on | off
        impactSpeedBins 30;             // optional, 1..10000
        impactSpeedMax  15;             // optional [m/s] > 0
    }
    \endverbatim
    Every entry is checked (FatalIOError naming the dictionary, keyword and
    allowed values).

SourceFiles
    cloudAnalysis.C
    cloudAnalysisDecomposed.C
    cloudAnalysisStatistics.C

\*---------------------------------------------------------------------------*/

#ifndef cloudAnalysis_H
#define cloudAnalysis_H

#include "fvMesh.H"
#include "OFstream.H"
#include "autoPtr.H"

#include <cstdint>
#include <vector>

namespace pneuBend
{
namespace coupling
{
    class DEMCore;
}
}

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class cloudAnalysis Declaration
\*---------------------------------------------------------------------------*/

class cloudAnalysis
{
public:

    //- Accumulated contact totals of one region and type
    struct contactSums
    {
        double onsets = 0, contacts = 0, normalForce = 0,
            tangentialForce = 0, onsetSpeedSum = 0, onsetSpeedMax = 0;
    };


private:

    // Private data

        const fvMesh& mesh_;
        pneuBend::coupling::DEMCore& core_;

        // Geometry
        scalar D_, R_, r_, Lc_, xc_, yc_, LvByD_;

        //- The bend exit plane y = yExit_: R (mitre: Lc)
        scalar yExit_;
        bool mitre_;

        // Settings
        word name_;
        label holdUpInterval_;
        scalar windowStart_, windowEnd_;
        scalarList planes_;
        label nBins_, exitBins_, entranceBins_, speedBins_;
        scalar speedMax_;
        bool contacts_;

        fileName dir_;
        autoPtr<OFstream> holdUpFile_;

        //- 0: outside the bend, 1: bendLower, 2: bendUpper
        labelList cellRegion_;

        //- Previous gas step's position and velocity by particle id
        std::vector<double> prevX_, prevU_;
        std::vector<char> prevValid_;

        label steps_;
        label windowSteps_;
        scalar windowTime_;
        bool windowClosed_;

        // Cross-sections [plane][bin]
        std::vector<std::vector<double>> upCount_, downCount_, upMass_;

        // Exit plane
        std::vector<double> exitHist_;
        std::vector<double> exitX_, exitZ_;
        double exitMass_;
        double exitUn_[3], exitUm_[3], exitMagN_, exitMagM_;

        // Entrance plane [bin], velocity sums [3*bin]
        std::vector<double> entCount_, entU_, entMag_;

        // Contacts [region*2 + isWall]
        std::vector<contactSums> contact_;
        double contactSteps_;
        std::vector<std::vector<double>> speedHist_;


    // Private Member Functions

        void readSettings(const dictionary& dict);
        void readGeometry();
        void writeWindow() const;

        //- Decomposed run: moves the window's sums of every processor
        //  onto the master (which then holds the totals, the others zero:
        //  what they add later is summed in at the next gather)
        void gatherWindow();


public:

    // Constructors

        //- Construct from the 'analysis' dictionary; sets the core's
        //  contact-region classifier
        cloudAnalysis
        (
            const fvMesh& mesh,
            const dictionary& dict,
            pneuBend::coupling::DEMCore& core
        );

        cloudAnalysis(const cloudAnalysis&) = delete;
        void operator=(const cloudAnalysis&) = delete;


    // Member Functions

        //- Exact area of the strip of a circle of radius r between the
        //  chords at a and b (in [-r, r] from the centre) [m^2]
        static scalar stripArea(const scalar r, const scalar a, const scalar b);

        //- Normalised area-weighted standard deviation of count/area
        //  over bins (0 for count proportional to area)
        static scalar dispersion
        (
            const std::vector<double>& count,
            const std::vector<double>& area
        );

        //- After each gas step's evolve(): cellOfId = cell of each
        //  particle by DEM id
        void update(const std::vector<label>& cellOfId);

        //- A particle leaving for another processor (decomposed run):
        //  appends its previous gas step's position and velocity
        void pack(const std::size_t id, std::vector<char>& payload) const;

        //- The same arriving: reads what pack() wrote
        void unpack
        (
            const std::size_t id,
            const char*& cursor,
            const char* end
        );
};


} // End namespace Foam

#endif

// ************************************************************************* //
