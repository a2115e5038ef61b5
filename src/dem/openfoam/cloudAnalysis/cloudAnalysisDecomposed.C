/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

// cloudAnalysis in a decomposed run: the window's sums gathered onto the
// master, and a particle's previous gas step carried to its new processor.

#include "cloudAnalysis.H"
#include "bytePacking.H"
#include "Pstream.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cloudAnalysis::gatherWindow()
{
    // Sums into the master (the others are zeroed: what they add from now
    // on is summed in at the next gather); maxima by max; the step counts
    // are the same on every processor
    const bool master = Pstream::master();
    const auto sumList = [master](std::vector<double>& v)
    {
        scalarList l(label(v.size()));
        std::copy(v.begin(), v.end(), l.begin());
        reduce(l, sumOp<scalarList>());
        if (master)
        {
            std::copy(l.begin(), l.end(), v.begin());
        }
        else
        {
            std::fill(v.begin(), v.end(), 0.0);
        }
    };
    const auto sumValue = [master](double& v)
    {
        const double total = returnReduce(v, sumOp<scalar>());
        v = master ? total : 0.0;
    };
    for (std::vector<double>& v : upCount_) sumList(v);
    for (std::vector<double>& v : downCount_) sumList(v);
    for (std::vector<double>& v : upMass_) sumList(v);
    sumList(exitHist_);
    sumValue(exitMass_);
    for (direction k = 0; k < 3; ++k)
    {
        sumValue(exitUn_[k]);
        sumValue(exitUm_[k]);
    }
    sumValue(exitMagN_);
    sumValue(exitMagM_);
    sumList(entCount_);
    sumList(entU_);
    sumList(entMag_);
    for (contactSums& c : contact_)
    {
        sumValue(c.onsets);
        sumValue(c.contacts);
        sumValue(c.normalForce);
        sumValue(c.tangentialForce);
        sumValue(c.onsetSpeedSum);
        c.onsetSpeedMax = returnReduce(c.onsetSpeedMax, maxOp<scalar>());
    }
    for (std::vector<double>& v : speedHist_) sumList(v);

    // The exit crossings' positions: appended to the master's lists
    List<scalarList> x(Pstream::nProcs()), z(Pstream::nProcs());
    x[Pstream::myProcNo()].setSize(label(exitX_.size()));
    std::copy(exitX_.begin(), exitX_.end(), x[Pstream::myProcNo()].begin());
    z[Pstream::myProcNo()].setSize(label(exitZ_.size()));
    std::copy(exitZ_.begin(), exitZ_.end(), z[Pstream::myProcNo()].begin());
    Pstream::gatherList(x);
    Pstream::gatherList(z);
    if (master)
    {
        for (label proci = 1; proci < Pstream::nProcs(); ++proci)
        {
            exitX_.insert(exitX_.end(), x[proci].begin(), x[proci].end());
            exitZ_.insert(exitZ_.end(), z[proci].begin(), z[proci].end());
        }
    }
    else
    {
        exitX_.clear();
        exitZ_.clear();
    }
}


void Foam::cloudAnalysis::pack
(
    const std::size_t id,
    std::vector<char>& payload
) const
{
    using namespace bytePacking;
    const char valid = id < prevValid_.size() ? prevValid_[id] : 0;
    appendBytes(payload, valid);
    for (std::size_t k = 0; k < 3; ++k)
    {
        appendBytes(payload, valid ? prevX_[3*id + k] : 0.0);
    }
    for (std::size_t k = 0; k < 3; ++k)
    {
        appendBytes(payload, valid ? prevU_[3*id + k] : 0.0);
    }
}


void Foam::cloudAnalysis::unpack
(
    const std::size_t id,
    const char*& cursor,
    const char* end
)
{
    using namespace bytePacking;
    if (id >= prevValid_.size())
    {
        const std::size_t size = std::max(2*id + 1, std::size_t(1024));
        prevValid_.resize(size, 0);
        prevX_.resize(3*size, 0.0);
        prevU_.resize(3*size, 0.0);
    }
    char valid = 0;
    readBytes(cursor, end, valid);
    prevValid_[id] = valid;
    for (std::size_t k = 0; k < 3; ++k)
    {
        readBytes(cursor, end, prevX_[3*id + k]);
    }
    for (std::size_t k = 0; k < 3; ++k)
    {
        readBytes(cursor, end, prevU_[3*id + k]);
    }
}


// ************************************************************************* //
