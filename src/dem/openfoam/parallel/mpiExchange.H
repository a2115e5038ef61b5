/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::mpiExchange

Description
    The DEM core's view of the processes of a parallel run
    (pneuBend::coupling::ProcessExchange), over MPI on a communicator of its
    own (a duplicate of OpenFOAM's world communicator, made at
    construction): or- and max-reductions, and the exchange of byte buffers
    between processes.

    Until setNeighbours() the bytes go between every pair of processes (one
    all-to-all of the sizes, then one all-to-all-v of the bytes: a latency
    that grows with the number of processes).  With the neighbours set (the
    processes whose domains come within the DEM's reach, the same relation
    on both sides: cloudDecomposition), they go point to point between
    neighbours only (non-blocking: each neighbour's size, then the non-empty
    messages), and a message to any other process is an error: the cost of
    an exchange then depends on the number of neighbours, not of processes.

    Every call is collective over the processes.  It uses neither Pstream
    nor its request list, and its messages cannot meet OpenFOAM's (another
    communicator), so with concurrentDEM the DEM thread exchanges beside the
    gas solve's Pstream calls on the main thread; MPI must then provide
    MPI_THREAD_MULTIPLE (threadMultiple(): pneuBendFoam asks for it,
    mpiThreadSupport.C).

Usage
    No keywords: demCloud builds it in a parallel run.

SourceFiles
    mpiExchange.C

\*---------------------------------------------------------------------------*/

#ifndef mpiExchange_H
#define mpiExchange_H

#include "demCoreBridge.H"
#include "List.H"

#include <mpi.h>
#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class mpiExchange Declaration
\*---------------------------------------------------------------------------*/

class mpiExchange
:
    public pneuBend::coupling::ProcessExchange
{
    // Private Data

        //- The DEM's own communicator
        MPI_Comm comm_;

        int rank_;
        int nProcs_;

        //- Buffers of exchangeBytes, kept between calls
        std::vector<int> sendSizes_, receiveSizes_;
        std::vector<int> sendOffsets_, receiveOffsets_;
        std::vector<char> sendBuffer_, receiveBuffer_;
        //- The requests of a neighbour exchange
        std::vector<MPI_Request> requests_;

        //- The neighbour processes (ascending; empty: all-to-all)
        labelList neighbours_;
        //- Whether each process is a neighbour
        boolList isNeighbour_;
        bool useNeighbours_;

        //- Calls and bytes sent since the start, and the wall time in the
        //  collective calls (waiting for the others included)
        label exchanges_;
        label reductions_;
        double bytesSent_;
        double seconds_;


    // Private Member Functions

        //- sendSizes_ from the messages (checked against MPI's int count);
        //  their total
        std::size_t setSendSizes(const std::vector<std::vector<char>>& send);

        //- exchangeBytes between the neighbours only
        void exchangeWithNeighbours
        (
            const std::vector<std::vector<char>>& send,
            std::vector<std::vector<char>>& received
        );


public:

    // Constructors

        //- Collective: duplicates the world communicator
        mpiExchange();

        mpiExchange(const mpiExchange&) = delete;
        void operator=(const mpiExchange&) = delete;


    //- Destructor: frees the communicator
    ~mpiExchange();


    // Static Functions

        //- Whether MPI provides MPI_THREAD_MULTIPLE in this run
        static bool threadMultiple();

        //- The thread support MPI provides, as MPI names it
        static std::string threadLevelName();

        //- The cores this process may run on (its CPU affinity)
        static int availableCores();


    // Member Functions

        //- Exchange with these processes only from now on (collective: the
        //  relation must be symmetric, checked)
        void setNeighbours(const labelList& neighbours);

        const labelList& neighbours() const
        {
            return neighbours_;
        }

        //- The processes of the run on this process's host (collective)
        int processesOnThisHost() const;

        int rank() const override;
        int processCount() const override;
        bool anyOf(bool flag) override;
        double maxOf(double value) override;
        void exchangeBytes
        (
            const std::vector<std::vector<char>>& send,
            std::vector<std::vector<char>>& received
        ) override;

        label exchanges() const
        {
            return exchanges_;
        }

        double bytesSent() const
        {
            return bytesSent_;
        }

        label reductions() const
        {
            return reductions_;
        }

        double seconds() const
        {
            return seconds_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
