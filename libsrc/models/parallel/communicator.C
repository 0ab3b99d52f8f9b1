#include "communicator.H"

#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <numeric>

namespace sph
{

Communicator::Communicator(int& argc, char**& argv)
{
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) MPI_Init(&argc, &argv);
    // A failed collective returns to the caller, which stops the job with a message (abort) instead
    // of MPI's default of aborting without one.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Communicator::~Communicator()
{
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (!finalised) MPI_Finalize();
}

void Communicator::maxAll(double* v, int n) const { MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD); }
void Communicator::minAll(double* v, int n) const { MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD); }

long Communicator::maxAll(long v) const
{
    MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_LONG, MPI_MAX, MPI_COMM_WORLD);
    return v;
}

long Communicator::sumAll(long v) const
{
    MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);  // integers: exact in any order
    return v;
}

void Communicator::sumInRankOrder(double* v, int n) const
{
    std::vector<double> all(master() ? static_cast<std::size_t>(n) * size_ : 0);
    MPI_Gather(v, n, MPI_DOUBLE, all.data(), n, MPI_DOUBLE, 0, MPI_COMM_WORLD);
    if (master())
    {
        for (int k = 0; k < n; ++k)
        {
            double sum = 0;
            for (int r = 0; r < size_; ++r) sum += all[static_cast<std::size_t>(r) * n + k];
            v[k] = sum;
        }
    }
    MPI_Bcast(v, n, MPI_DOUBLE, 0, MPI_COMM_WORLD);
}

void Communicator::broadcast(void* data, std::size_t bytes) const
{
    MPI_Bcast(data, static_cast<int>(bytes), MPI_BYTE, 0, MPI_COMM_WORLD);
}

namespace
{

std::vector<std::vector<char>> split(const std::vector<char>& all, const std::vector<int>& counts)
{
    std::vector<std::vector<char>> parts(counts.size());
    std::size_t at = 0;
    for (std::size_t r = 0; r < counts.size(); ++r)
    {
        parts[r].assign(all.begin() + static_cast<long>(at), all.begin() + static_cast<long>(at + counts[r]));
        at += static_cast<std::size_t>(counts[r]);
    }
    return parts;
}

std::vector<int> offsets(const std::vector<int>& counts)
{
    std::vector<int> o(counts.size(), 0);
    for (std::size_t r = 1; r < counts.size(); ++r) o[r] = o[r - 1] + counts[r - 1];
    return o;
}

} // namespace

std::vector<std::vector<char>> Communicator::allGather(const std::vector<char>& mine) const
{
    int n = static_cast<int>(mine.size());
    std::vector<int> counts(size_);
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    std::vector<char> all(static_cast<std::size_t>(std::accumulate(counts.begin(), counts.end(), 0L)));
    const std::vector<int> displ = offsets(counts);
    MPI_Allgatherv(mine.data(), n, MPI_BYTE, all.data(), counts.data(), displ.data(), MPI_BYTE, MPI_COMM_WORLD);
    return split(all, counts);
}

std::vector<std::vector<char>> Communicator::gather(const std::vector<char>& mine) const
{
    int n = static_cast<int>(mine.size());
    std::vector<int> counts(size_);
    MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::vector<char> all(master() ? static_cast<std::size_t>(std::accumulate(counts.begin(), counts.end(), 0L)) : 0);
    const std::vector<int> displ = offsets(counts);
    MPI_Gatherv(mine.data(), n, MPI_BYTE, all.data(), counts.data(), displ.data(), MPI_BYTE, 0, MPI_COMM_WORLD);
    if (!master()) return {};
    return split(all, counts);
}

std::vector<std::vector<char>> Communicator::exchange(const std::vector<std::vector<char>>& send) const
{
    std::vector<int> sendCounts(size_), recvCounts(size_);
    std::vector<char> out;
    for (int q = 0; q < size_; ++q)
    {
        sendCounts[q] = static_cast<int>(send[q].size());
        out.insert(out.end(), send[q].begin(), send[q].end());
    }
    MPI_Alltoall(sendCounts.data(), 1, MPI_INT, recvCounts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    const std::vector<int> sendDispl = offsets(sendCounts), recvDispl = offsets(recvCounts);
    std::vector<char> in(static_cast<std::size_t>(std::accumulate(recvCounts.begin(), recvCounts.end(), 0L)));
    MPI_Alltoallv(out.data(), sendCounts.data(), sendDispl.data(), MPI_BYTE, in.data(), recvCounts.data(),
                  recvDispl.data(), MPI_BYTE, MPI_COMM_WORLD);
    return split(in, recvCounts);
}

void Communicator::barrier() const { MPI_Barrier(MPI_COMM_WORLD); }

void Communicator::abort(const std::string& message, int code) const
{
    std::fprintf(stderr, "%s\n", message.c_str());
    std::fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, code);
    std::abort();
}

} // namespace sph
