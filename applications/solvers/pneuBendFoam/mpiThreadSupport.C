/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Description
    A decomposed run asks MPI for MPI_THREAD_MULTIPLE.

    OpenFOAM v1912 starts MPI (UPstream::init) with MPI_THREAD_SINGLE unless
    its file handler writes on a thread of its own.  With concurrentDEM the
    DEM thread exchanges particles between the processors (over its own
    communicator, mpiExchange.H) while the main thread's gas solve makes
    OpenFOAM's Pstream calls, which MPI allows only at MPI_THREAD_MULTIPLE.
    This definition of MPI_Init_thread, in the solver itself, comes first in
    the dynamic symbol lookup, so it is the one libPstream calls: it passes
    the call to MPI's own (PMPI_Init_thread, MPI's profiling interface, made
    for such wrappers) asking for MPI_THREAD_MULTIPLE whatever was asked.
    What MPI provides is OpenFOAM's to report (UPstream::haveThreads) and
    demCloud's to check (mpiExchange::threadMultiple()) before it steps the
    DEM beside the gas.  A serial run never calls it.

SourceFiles
    mpiThreadSupport.C

\*---------------------------------------------------------------------------*/

#include <mpi.h>

extern "C" int MPI_Init_thread
(
    int* argc,
    char*** argv,
    int required,
    int* provided
)
{
    const int level =
        required > MPI_THREAD_MULTIPLE ? required : MPI_THREAD_MULTIPLE;
    return PMPI_Init_thread(argc, argv, level, provided);
}


// ************************************************************************* //
