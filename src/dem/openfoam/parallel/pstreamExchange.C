/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

#include "pstreamExchange.H"
#include "Pstream.H"
#include "PstreamReduceOps.H"
#include "runProfile.H"

#include <algorithm>
#include <limits>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::pstreamExchange::pstreamExchange()
:
    sendSizes_(Pstream::nProcs(), 0),
    receiveSizes_(Pstream::nProcs(), 0),
    sendCounts_(Pstream::nProcs(), 0),
    sendOffsets_(Pstream::nProcs(), 0),
    receiveCounts_(Pstream::nProcs(), 0),
    receiveOffsets_(Pstream::nProcs(), 0),
    neighbours_(),
    isNeighbour_(Pstream::nProcs(), false),
    useNeighbours_(false),
    exchanges_(0),
    reductions_(0),
    bytesSent_(0),
    seconds_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::pstreamExchange::setNeighbours(const labelList& neighbours)
{
    isNeighbour_ = false;
    for (const label p : neighbours)
    {
        if (p < 0 || p >= Pstream::nProcs() || p == Pstream::myProcNo())
        {
            FatalErrorInFunction
                << "Internal: neighbour " << p << " of processor "
                << Pstream::myProcNo() << " of " << Pstream::nProcs()
                << abort(FatalError);
        }
        isNeighbour_[p] = true;
    }
    // Symmetric: p lists q if and only if q lists p
    List<boolList> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = isNeighbour_;
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    forAll(all, p)
    {
        forAll(all, q)
        {
            if (all[p][q] != all[q][p])
            {
                FatalErrorInFunction
                    << "Internal: processor " << p << (all[p][q] ? " lists " : " does not list ")
                    << q << " as a DEM neighbour, but " << q
                    << (all[q][p] ? " lists " : " does not list ") << p
                    << abort(FatalError);
            }
        }
    }
    neighbours_.clear();
    forAll(isNeighbour_, p)
    {
        if (isNeighbour_[p])
        {
            neighbours_.append(p);
        }
    }
    useNeighbours_ = true;
}


int Foam::pstreamExchange::rank() const
{
    return Pstream::myProcNo();
}


int Foam::pstreamExchange::processCount() const
{
    return Pstream::nProcs();
}


bool Foam::pstreamExchange::anyOf(bool flag)
{
    const double start = runProfile::wallClock();
    const bool any = returnReduce(flag, orOp<bool>());
    seconds_ += runProfile::wallClock() - start;
    ++reductions_;
    return any;
}


double Foam::pstreamExchange::maxOf(double value)
{
    const double start = runProfile::wallClock();
    const double largest = returnReduce(value, maxOp<scalar>());
    seconds_ += runProfile::wallClock() - start;
    ++reductions_;
    return largest;
}


void Foam::pstreamExchange::exchangeBytes
(
    const std::vector<std::vector<char>>& send,
    std::vector<std::vector<char>>& received
)
{
    const double start = runProfile::wallClock();
    const label nProcs = Pstream::nProcs();
    if (label(send.size()) != nProcs)
    {
        FatalErrorInFunction
            << "Internal: " << send.size() << " send buffers for " << nProcs
            << " processes" << abort(FatalError);
    }
    if (useNeighbours_)
    {
        exchangeWithNeighbours(send, received);
        seconds_ += runProfile::wallClock() - start;
        return;
    }
    // The sizes first (all-to-all), then the bytes (all-to-all-v)
    const std::size_t total = setSendSizes(send);
    UPstream::allToAll(sendSizes_, receiveSizes_);

    sendBuffer_.resize(std::max<std::size_t>(total, 1));
    std::size_t offset = 0;
    for (label p = 0; p < nProcs; ++p)
    {
        sendOffsets_[p] = int(offset);
        sendCounts_[p] = int(send[p].size());
        std::copy(send[p].begin(), send[p].end(), sendBuffer_.begin() + offset);
        offset += send[p].size();
    }
    std::size_t receiveTotal = 0;
    for (label p = 0; p < nProcs; ++p)
    {
        receiveOffsets_[p] = int(receiveTotal);
        receiveCounts_[p] = int(receiveSizes_[p]);
        receiveTotal += std::size_t(receiveSizes_[p]);
    }
    if (receiveTotal > std::size_t(std::numeric_limits<int>::max()))
    {
        FatalErrorInFunction
            << "A DEM exchange of " << receiveTotal << " bytes exceeds MPI's"
            << " int count" << exit(FatalError);
    }
    receiveBuffer_.resize(std::max<std::size_t>(receiveTotal, 1));
    UPstream::allToAll
    (
        sendBuffer_.data(), sendCounts_, sendOffsets_,
        receiveBuffer_.data(), receiveCounts_, receiveOffsets_
    );

    received.resize(nProcs);
    for (label p = 0; p < nProcs; ++p)
    {
        const char* begin = receiveBuffer_.data() + receiveOffsets_[p];
        received[p].assign(begin, begin + receiveCounts_[p]);
    }
    ++exchanges_;
    bytesSent_ += double(total);
    seconds_ += runProfile::wallClock() - start;
}


std::size_t Foam::pstreamExchange::setSendSizes
(
    const std::vector<std::vector<char>>& send
)
{
    std::size_t total = 0;
    forAll(sendSizes_, p)
    {
        if (send[p].size() > std::size_t(std::numeric_limits<int>::max()))
        {
            FatalErrorInFunction
                << "A DEM exchange of " << send[p].size() << " bytes to"
                << " processor " << p << " exceeds MPI's int count"
                << exit(FatalError);
        }
        sendSizes_[p] = label(send[p].size());
        total += send[p].size();
    }
    return total;
}


void Foam::pstreamExchange::exchangeWithNeighbours
(
    const std::vector<std::vector<char>>& send,
    std::vector<std::vector<char>>& received
)
{
    const label nProcs = Pstream::nProcs();
    const int tag = UPstream::msgType() + 1912;
    for (label p = 0; p < nProcs; ++p)
    {
        if (!send[p].empty() && !isNeighbour_[p])
        {
            FatalErrorInFunction
                << "Internal: a DEM message of " << send[p].size()
                << " bytes from processor " << Pstream::myProcNo()
                << " to processor " << p << ", which is not a neighbour"
                << " (the ghost reach outgrew the neighbours' reach)"
                << abort(FatalError);
        }
        receiveSizes_[p] = 0;
    }
    const std::size_t total = setSendSizes(send);
    // Each neighbour's size, then the non-empty messages (non-blocking,
    // all completed here: nothing is left in flight for the gas's calls)
    label requests = UPstream::nRequests();
    for (const label p : neighbours_)
    {
        UIPstream::read
        (
            UPstream::commsTypes::nonBlocking, p,
            reinterpret_cast<char*>(&receiveSizes_[p]), sizeof(label), tag
        );
    }
    for (const label p : neighbours_)
    {
        UOPstream::write
        (
            UPstream::commsTypes::nonBlocking, p,
            reinterpret_cast<const char*>(&sendSizes_[p]), sizeof(label), tag
        );
    }
    UPstream::waitRequests(requests);

    received.resize(nProcs);
    for (label p = 0; p < nProcs; ++p)
    {
        received[p].clear();
    }
    requests = UPstream::nRequests();
    for (const label p : neighbours_)
    {
        if (receiveSizes_[p] > 0)
        {
            received[p].resize(std::size_t(receiveSizes_[p]));
            UIPstream::read
            (
                UPstream::commsTypes::nonBlocking, p,
                received[p].data(), receiveSizes_[p], tag
            );
        }
    }
    for (const label p : neighbours_)
    {
        if (sendSizes_[p] > 0)
        {
            UOPstream::write
            (
                UPstream::commsTypes::nonBlocking, p,
                send[p].data(), sendSizes_[p], tag
            );
        }
    }
    UPstream::waitRequests(requests);
    ++exchanges_;
    bytesSent_ += double(total);
}


// ************************************************************************* //
