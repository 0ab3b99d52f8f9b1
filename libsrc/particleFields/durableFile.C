#include "durableFile.H"

#include "dictionary.H"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace sph
{

namespace fs = std::filesystem;

std::string lastErrorCause() { return errno != 0 ? std::strerror(errno) : "unknown cause"; }

DurableFile::~DurableFile()
{
    if (fd_ >= 0) ::close(fd_);
}

void DurableFile::open()
{
    if (fd_ >= 0) return;
    errno = 0;
    fd_ = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) throw IOError(file_.string(), 0, "", "cannot open for writing: " + lastErrorCause());
}

void DurableFile::write(const std::string& content)
{
    const char* data = content.data();
    std::size_t left = content.size();
    while (left > 0)
    {
        errno = 0;
        const ssize_t written = ::write(fd_, data, left);
        if (written < 0 && errno == EINTR) continue;
        if (written <= 0)
            throw IOError(file_.string(), 0, "", "cannot write: " + (written == 0 ? std::string("no byte written") : lastErrorCause()));
        data += written;
        left -= static_cast<std::size_t>(written);
    }
}

void DurableFile::sync()
{
    errno = 0;
    if (::fsync(fd_) != 0) throw IOError(file_.string(), 0, "", "cannot flush to disk (fsync): " + lastErrorCause());
}

void DurableFile::close()
{
    if (fd_ < 0) return;
    errno = 0;
    const int status = ::close(fd_);
    fd_ = -1;
    if (status != 0) throw IOError(file_.string(), 0, "", "cannot close: " + lastErrorCause());
}

void writeFileDurably(const fs::path& file, const std::string& content)
{
    DurableFile f(file);
    f.open();
    f.write(content);
    f.sync();
    f.close();
}

void syncFolder(const fs::path& folder)
{
    errno = 0;
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) throw IOError(folder.string(), 0, "", "cannot open the folder to flush it to disk: " + lastErrorCause());
    errno = 0;
    const int status = ::fsync(fd);
    const int error = errno;
    const std::string cause = lastErrorCause();
    ::close(fd);
    // Some file systems cannot fsync a folder (EINVAL): their renames are as durable as they get.
    if (status != 0 && error != EINVAL) throw IOError(folder.string(), 0, "", "cannot flush the folder to disk (fsync): " + cause);
}

} // namespace sph
