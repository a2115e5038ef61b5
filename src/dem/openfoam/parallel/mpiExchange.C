/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

#include "mpiExchange.H"
#include "error.H"
#include "runProfile.H"

#include <sched.h>

#include <algorithm>
#include <limits>
#include <thread>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- An MPI call's error stops the run with MPI's own words (an MPI error
//  handler of MPI_ERRORS_RETURN on the DEM's communicator)
void checkMpi(const int code, const char* what)
{
    if (code != MPI_SUCCESS)
    {
        char text[MPI_MAX_ERROR_STRING];
        int length = 0;
        MPI_Error_string(code, text, &length);
        FatalErrorInFunction
            << "The DEM's " << what << " between the processors failed: "
            << std::string(text, std::size_t(length)).c_str()
            << Foam::abort(Foam::FatalError);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mpiExchange::mpiExchange()
:
    comm_(MPI_COMM_NULL),
    rank_(0),
    nProcs_(1),
    neighbours_(),
    useNeighbours_(false),
    exchanges_(0),
    reductions_(0),
    bytesSent_(0),
    seconds_(0)
{
    checkMpi(MPI_Comm_dup(MPI_COMM_WORLD, &comm_), "communicator");
    MPI_Comm_set_errhandler(comm_, MPI_ERRORS_RETURN);
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &nProcs_);
    const std::size_t n = std::size_t(nProcs_);
    sendSizes_.assign(n, 0);
    receiveSizes_.assign(n, 0);
    sendOffsets_.assign(n, 0);
    receiveOffsets_.assign(n, 0);
    isNeighbour_.setSize(nProcs_, false);
}


Foam::mpiExchange::~mpiExchange()
{
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized && comm_ != MPI_COMM_NULL)
    {
        MPI_Comm_free(&comm_);
    }
}


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

bool Foam::mpiExchange::threadMultiple()
{
    int level = MPI_THREAD_SINGLE;
    MPI_Query_thread(&level);
    return level == MPI_THREAD_MULTIPLE;
}


std::string Foam::mpiExchange::threadLevelName()
{
    int level = MPI_THREAD_SINGLE;
    MPI_Query_thread(&level);
    switch (level)
    {
        case MPI_THREAD_SINGLE: return "MPI_THREAD_SINGLE";
        case MPI_THREAD_FUNNELED: return "MPI_THREAD_FUNNELED";
        case MPI_THREAD_SERIALIZED: return "MPI_THREAD_SERIALIZED";
        case MPI_THREAD_MULTIPLE: return "MPI_THREAD_MULTIPLE";
    }
    return "level " + std::to_string(level);
}


int Foam::mpiExchange::availableCores()
{
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof(set), &set) == 0)
    {
        return CPU_COUNT(&set);
    }
    return int(std::max(1u, std::thread::hardware_concurrency()));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

int Foam::mpiExchange::processesOnThisHost() const
{
    MPI_Comm host = MPI_COMM_NULL;
    checkMpi
    (
        MPI_Comm_split_type
        (
            comm_, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &host
        ),
        "host query"
    );
    int size = 1;
    MPI_Comm_size(host, &size);
    MPI_Comm_free(&host);
    return size;
}


void Foam::mpiExchange::setNeighbours(const labelList& neighbours)
{
    isNeighbour_ = false;
    for (const label p : neighbours)
    {
        if (p < 0 || p >= nProcs_ || p == rank_)
        {
            FatalErrorInFunction
                << "Internal: neighbour " << p << " of processor " << rank_
                << " of " << nProcs_ << abort(FatalError);
        }
        isNeighbour_[p] = true;
    }
    // Symmetric: p lists q if and only if q lists p
    const std::size_t n = std::size_t(nProcs_);
    std::vector<char> mine(n, 0), all(n*n, 0);
    for (std::size_t q = 0; q < n; ++q)
    {
        mine[q] = isNeighbour_[label(q)] ? 1 : 0;
    }
    checkMpi
    (
        MPI_Allgather
        (
            mine.data(), nProcs_, MPI_CHAR, all.data(), nProcs_, MPI_CHAR,
            comm_
        ),
        "neighbour lists"
    );
    for (std::size_t p = 0; p < n; ++p)
    {
        for (std::size_t q = 0; q < n; ++q)
        {
            if (all[p*n + q] != all[q*n + p])
            {
                FatalErrorInFunction
                    << "Internal: processor " << label(p)
                    << (all[p*n + q] ? " lists " : " does not list ")
                    << label(q) << " as a DEM neighbour, but " << label(q)
                    << (all[q*n + p] ? " lists " : " does not list ")
                    << label(p) << abort(FatalError);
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
    requests_.assign(2*std::size_t(neighbours_.size()), MPI_REQUEST_NULL);
    useNeighbours_ = true;
}


int Foam::mpiExchange::rank() const
{
    return rank_;
}


int Foam::mpiExchange::processCount() const
{
    return nProcs_;
}


bool Foam::mpiExchange::anyOf(bool flag)
{
    const double start = runProfile::wallClock();
    int mine = flag ? 1 : 0, any = 0;
    checkMpi
    (
        MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_LOR, comm_), "reduction"
    );
    seconds_ += runProfile::wallClock() - start;
    ++reductions_;
    return any != 0;
}


double Foam::mpiExchange::maxOf(double value)
{
    const double start = runProfile::wallClock();
    double largest = value;
    checkMpi
    (
        MPI_Allreduce(&value, &largest, 1, MPI_DOUBLE, MPI_MAX, comm_),
        "reduction"
    );
    seconds_ += runProfile::wallClock() - start;
    ++reductions_;
    return largest;
}


void Foam::mpiExchange::exchangeBytes
(
    const std::vector<std::vector<char>>& send,
    std::vector<std::vector<char>>& received
)
{
    const double start = runProfile::wallClock();
    if (send.size() != std::size_t(nProcs_))
    {
        FatalErrorInFunction
            << "Internal: " << label(send.size()) << " send buffers for "
            << nProcs_ << " processes" << abort(FatalError);
    }
    if (useNeighbours_)
    {
        exchangeWithNeighbours(send, received);
        seconds_ += runProfile::wallClock() - start;
        return;
    }
    // The sizes first (all-to-all), then the bytes (all-to-all-v)
    const std::size_t total = setSendSizes(send);
    checkMpi
    (
        MPI_Alltoall
        (
            sendSizes_.data(), 1, MPI_INT, receiveSizes_.data(), 1, MPI_INT,
            comm_
        ),
        "message sizes"
    );
    const std::size_t n = std::size_t(nProcs_);
    sendBuffer_.resize(std::max<std::size_t>(total, 1));
    std::size_t offset = 0;
    for (std::size_t p = 0; p < n; ++p)
    {
        sendOffsets_[p] = int(offset);
        std::copy(send[p].begin(), send[p].end(), sendBuffer_.begin() + offset);
        offset += send[p].size();
    }
    std::size_t receiveTotal = 0;
    for (std::size_t p = 0; p < n; ++p)
    {
        receiveOffsets_[p] = int(receiveTotal);
        receiveTotal += std::size_t(receiveSizes_[p]);
    }
    if (receiveTotal > std::size_t(std::numeric_limits<int>::max()))
    {
        FatalErrorInFunction
            << "A DEM exchange of " << double(receiveTotal) << " bytes exceeds"
            << " MPI's int count" << abort(FatalError);
    }
    receiveBuffer_.resize(std::max<std::size_t>(receiveTotal, 1));
    checkMpi
    (
        MPI_Alltoallv
        (
            sendBuffer_.data(), sendSizes_.data(), sendOffsets_.data(),
            MPI_CHAR, receiveBuffer_.data(), receiveSizes_.data(),
            receiveOffsets_.data(), MPI_CHAR, comm_
        ),
        "particle data"
    );

    received.resize(n);
    for (std::size_t p = 0; p < n; ++p)
    {
        const char* begin = receiveBuffer_.data() + receiveOffsets_[p];
        received[p].assign(begin, begin + receiveSizes_[p]);
    }
    ++exchanges_;
    bytesSent_ += double(total);
    seconds_ += runProfile::wallClock() - start;
}


std::size_t Foam::mpiExchange::setSendSizes
(
    const std::vector<std::vector<char>>& send
)
{
    std::size_t total = 0;
    for (std::size_t p = 0; p < send.size(); ++p)
    {
        if (send[p].size() > std::size_t(std::numeric_limits<int>::max()))
        {
            FatalErrorInFunction
                << "A DEM exchange of " << double(send[p].size())
                << " bytes to processor " << label(p) << " exceeds MPI's int"
                << " count" << abort(FatalError);
        }
        sendSizes_[p] = int(send[p].size());
        total += send[p].size();
    }
    return total;
}


void Foam::mpiExchange::exchangeWithNeighbours
(
    const std::vector<std::vector<char>>& send,
    std::vector<std::vector<char>>& received
)
{
    const std::size_t n = std::size_t(nProcs_);
    // (one tag: on its own communicator, and every exchange completes
    // before the next starts)
    const int tag = 1912;
    for (std::size_t p = 0; p < n; ++p)
    {
        if (!send[p].empty() && !isNeighbour_[label(p)])
        {
            FatalErrorInFunction
                << "Internal: a DEM message of " << double(send[p].size())
                << " bytes from processor " << rank_ << " to processor "
                << label(p) << ", which is not a neighbour (the ghost reach"
                << " outgrew the neighbours' reach)" << abort(FatalError);
        }
        receiveSizes_[p] = 0;
    }
    const std::size_t total = setSendSizes(send);
    // Each neighbour's size, then the non-empty messages (non-blocking,
    // all completed here)
    int nRequests = 0;
    for (const label p : neighbours_)
    {
        checkMpi
        (
            MPI_Irecv
            (
                &receiveSizes_[std::size_t(p)], 1, MPI_INT, p, tag, comm_,
                &requests_[std::size_t(nRequests++)]
            ),
            "message sizes"
        );
    }
    for (const label p : neighbours_)
    {
        checkMpi
        (
            MPI_Isend
            (
                &sendSizes_[std::size_t(p)], 1, MPI_INT, p, tag, comm_,
                &requests_[std::size_t(nRequests++)]
            ),
            "message sizes"
        );
    }
    checkMpi
    (
        MPI_Waitall(nRequests, requests_.data(), MPI_STATUSES_IGNORE),
        "message sizes"
    );

    received.resize(n);
    for (std::size_t p = 0; p < n; ++p)
    {
        received[p].clear();
    }
    nRequests = 0;
    for (const label p : neighbours_)
    {
        const int size = receiveSizes_[std::size_t(p)];
        if (size > 0)
        {
            received[std::size_t(p)].resize(std::size_t(size));
            checkMpi
            (
                MPI_Irecv
                (
                    received[std::size_t(p)].data(), size, MPI_CHAR, p, tag,
                    comm_, &requests_[std::size_t(nRequests++)]
                ),
                "particle data"
            );
        }
    }
    for (const label p : neighbours_)
    {
        const int size = sendSizes_[std::size_t(p)];
        if (size > 0)
        {
            // (MPI_Isend takes a non-const buffer in MPI 2; it is not
            // written)
            checkMpi
            (
                MPI_Isend
                (
                    const_cast<char*>(send[std::size_t(p)].data()), size,
                    MPI_CHAR, p, tag, comm_,
                    &requests_[std::size_t(nRequests++)]
                ),
                "particle data"
            );
        }
    }
    checkMpi
    (
        MPI_Waitall(nRequests, requests_.data(), MPI_STATUSES_IGNORE),
        "particle data"
    );
    ++exchanges_;
    bytesSent_ += double(total);
}


// ************************************************************************* //
