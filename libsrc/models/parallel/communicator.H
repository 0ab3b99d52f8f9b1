// sloshSPH: the MPI communicator of a parallel run (sphFlow -parallel), wrapped so that no other file
// includes mpi.h. Every collective is over all processes; sums that must be reproducible are gathered
// to rank 0 and added there in rank order (sumInRankOrder), never left to MPI_Allreduce's order.
#pragma once

#include <cstddef>
#include <cstring>
#include <string>
#include <vector>

namespace sph
{

class Communicator
{
public:
    // MPI_Init (once per process); MPI_Finalize at destruction.
    Communicator(int& argc, char**& argv);
    ~Communicator();
    Communicator(const Communicator&) = delete;
    Communicator& operator=(const Communicator&) = delete;

    int rank() const { return rank_; }
    int size() const { return size_; }
    bool master() const { return rank_ == 0; }

    // In place, over every process: the largest, the smallest of each of n values.
    void maxAll(double* v, int n) const;
    void minAll(double* v, int n) const;
    double maxAll(double v) const { maxAll(&v, 1); return v; }
    long maxAll(long v) const;
    // The per-process values added in rank order on rank 0 and broadcast: the same bits on every
    // process and for every run with the same number of processes.
    void sumInRankOrder(double* v, int n) const;
    long sumAll(long v) const;
    // Rank 0's bytes to every process.
    void broadcast(void* data, std::size_t bytes) const;
    // Every process's bytes, in rank order, on every process (allgather) or on rank 0 only (gather;
    // empty elsewhere).
    std::vector<std::vector<char>> allGather(const std::vector<char>& mine) const;
    std::vector<std::vector<char>> gather(const std::vector<char>& mine) const;
    // send[q] to process q; returns what each process sent to this one, by rank.
    std::vector<std::vector<char>> exchange(const std::vector<std::vector<char>>& send) const;
    void barrier() const;
    // Stops every process of the job (MPI_Abort) after printing `message` on this process's stderr.
    [[noreturn]] void abort(const std::string& message, int code = 1) const;

private:
    int rank_ = 0, size_ = 1;
};

// Bytes of trivially copyable values, and back.
template<class T>
void appendBytes(std::vector<char>& bytes, const T& value)
{
    const char* p = reinterpret_cast<const char*>(&value);
    bytes.insert(bytes.end(), p, p + sizeof(T));
}
template<class T>
std::vector<T> fromBytes(const std::vector<char>& bytes)
{
    std::vector<T> v(bytes.size() / sizeof(T));
    if (!v.empty()) std::memcpy(v.data(), bytes.data(), v.size() * sizeof(T));
    return v;
}

} // namespace sph
