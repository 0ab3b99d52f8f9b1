// sloshSPH: files and folders flushed to the disk before a rename publishes them, so that a crash of
// the machine (not only of the process) leaves either the old or the complete new file. No test can
// crash a machine: these are checked only for their errors (a full disk, an unwritable folder).
#pragma once

#include <filesystem>
#include <string>

namespace sph
{

// A file written with POSIX calls, so that it can be fsync'ed: open() creates or truncates it, write()
// writes all it is given, sync() flushes it to the disk. Every failure is an IOError naming the file and
// the cause (strerror: "No space left on device"); what was written before a failure stays written.
class DurableFile
{
public:
    explicit DurableFile(std::filesystem::path file) : file_(std::move(file)) {}
    ~DurableFile();
    DurableFile(const DurableFile&) = delete;
    DurableFile& operator=(const DurableFile&) = delete;

    const std::filesystem::path& path() const { return file_; }
    bool isOpen() const { return fd_ >= 0; }
    void open();
    void write(const std::string& content);
    void sync();
    void close();

private:
    std::filesystem::path file_;
    int fd_ = -1;
};

// Writes `content` to `file` and fsyncs it, so that it is on the disk before a rename publishes it.
// A failure is an IOError naming the file and the cause; the caller, who chose the (temporary) name,
// removes what was written.
void writeFileDurably(const std::filesystem::path& file, const std::string& content);

// fsyncs a folder, so that the names created or renamed in it are on the disk (a machine crash right
// after a rename could otherwise lose it). IOError naming the folder and the cause on failure.
void syncFolder(const std::filesystem::path& folder);

// The cause of the last failed system call (strerror of errno, "unknown cause" when errno is 0).
std::string lastErrorCause();

} // namespace sph
